// PerJoint (include/obc/per_joint.hpp): the option's text, its printed form, and a per-joint
// setting of the table through checkRange, settingValue and settingText.
#include <catch2/catch.hpp>

#include <variant>
#include <vector>

#include "obc/error.hpp"
#include "obc/options.hpp"
#include "obc/per_joint.hpp"

using namespace obc;

namespace {

std::string usageMessage(std::string_view text) {
    try {
        parsePerJoint(text, "--gain");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::usage);
        return e.what();
    }
    return "";
}

PerJoint g_value;  // the value of the test's setting
PerJoint* testValue(PipelineOptions&) { return &g_value; }

SettingSpec perJointSpec() {
    SettingSpec s;
    s.option = "--gain";
    s.ranged = true;
    s.lo = 0.0;
    s.hi = 2.0;
    s.joints = testValue;
    s.json_key = "gain";
    s.text = "gain";
    return s;
}

}  // namespace

TEST_CASE("parsePerJoint takes one number for all joints or eight in joint order", "[per_joint]") {
    const PerJoint one = parsePerJoint("0.15", "--gain");
    CHECK(one.uniform());
    CHECK(one.value == JointVector::Constant(0.15));
    const PerJoint eight = parsePerJoint("1,2,3,4,5,6,7,8e-1", "--gain");
    CHECK_FALSE(eight.uniform());
    for (int j = 0; j < kNumArmJoints; ++j) CHECK(eight[j] == (j < 7 ? j + 1.0 : 0.8));
    CHECK(parsePerJoint("2,2,2,2,2,2,2,2", "--gain").uniform());
    CHECK(formatPerJoint(one) == "0.15");
    CHECK(formatPerJoint(eight) == "1,2,3,4,5,6,7,0.8");
    CHECK(formatPerJoint(parsePerJoint(formatPerJoint(eight), "--gain")).compare("1,2,3,4,5,6,7,0.8") == 0);
    // a joint's value times a vector, joint by joint
    JointVector x = JointVector::Constant(2.0);
    CHECK((eight * x)(2) == 6.0);
    CHECK((one * x)(7) == 0.3);
}

TEST_CASE("parsePerJoint refuses what is not one or eight plain numbers", "[per_joint]") {
    const std::string nan = "--gain: 'nan' is not a plain decimal number (digits, an optional point and exponent)";
    CHECK(usageMessage("nan") == nan);
    CHECK(usageMessage("1,nan,2,3,4,5,6,7") == nan + " in '1,nan,2,3,4,5,6,7'");
    CHECK(usageMessage("").rfind("--gain: '' is not a plain decimal number", 0) == 0);
    for (const char* bad : {",", "1,", ",1", "1,,2", "inf", "0x1", " 1", "a", "1e"}) {
        INFO(bad);
        CHECK(usageMessage(bad).find("is not a plain decimal number") != std::string::npos);
    }
    const std::string count = " values: must give one, or eight (one per arm joint, LShoulderPitch to RElbowRoll)";
    CHECK(usageMessage("1,2") == "--gain gives 2" + count);
    CHECK(usageMessage("1,2,3,4,5,6,7") == "--gain gives 7" + count);
    CHECK(usageMessage("1,2,3,4,5,6,7,8,9") == "--gain gives 9" + count);
}

TEST_CASE("a per-joint setting: its range per joint, its report value and words", "[per_joint]") {
    const SettingSpec s = perJointSpec();
    PipelineOptions o;
    g_value = PerJoint(1.5);
    CHECK_NOTHROW(checkRange(s, o));
    CHECK(std::get<double>(settingValue(s, o)) == 1.5);
    CHECK(settingText(s, o) == "gain 1.5");
    g_value = parsePerJoint("1,1,1,1,1,1,1,3", "--gain");
    try {
        checkRange(s, o);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::usage);
        CHECK(std::string(e.what()) == "--gain is 3: for RElbowRoll it must be from 0 to 2");
    }
    g_value = PerJoint(-1.0);
    CHECK_THROWS_WITH(checkRange(s, o), "--gain is -1: must be from 0 to 2");
    g_value = parsePerJoint("0,0.5,1,1.5,2,0,0,0", "--gain");
    CHECK_NOTHROW(checkRange(s, o));
    CHECK(std::get<std::vector<double>>(settingValue(s, o)) == std::vector<double>{0, 0.5, 1, 1.5, 2, 0, 0, 0});
    CHECK(settingText(s, o) == "gain 0,0.5,1,1.5,2,0,0,0");
}
