// msr-action3d reader: 20 lines `x y z c` per frame, MSR Action3D's own joint order.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/numbers.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;

namespace {

const testing::FormatUnderTest reader{"msr-action3d", "msr.txt"};

using testing::Read;

/// Line k (0-based) of a frame: (0.1 k + frame, 0.1 k + 0.05, 2.5 + 0.01 k), confidence 0 for
/// even k.
std::string frameText(int frame) {
    std::string s;
    for (int k = 0; k < 20; ++k) {
        appendNumber(s, 0.1 * k + frame);
        s += ' ';
        appendNumber(s, 0.1 * k + 0.05);
        s += ' ';
        appendNumber(s, 2.5 + 0.01 * k);
        s += k % 2 == 0 ? " 0.000000\n" : " 1.000000\n";
    }
    return s;
}

Vec3 expected(int line_index, int frame) {
    return Vec3(2.5 + 0.01 * line_index, 0.1 * line_index + frame, 0.1 * line_index + 0.05);
}

using testing::at;

using testing::deg;

}  // namespace

TEST_CASE("msr-action3d maps MSR's joint order and the Kinect axes", "[msr-action3d]") {
    const Read r = reader.read(frameText(0) + frameText(1));
    REQUIRE(r.frames.size() == 2);
    const Frame& f = r.frames[1];
    CHECK(r.frames[0].time_s == 0.0);
    CHECK(f.time_s == 1.0 / 15.0);
    CHECK(r.frames[0].line == 1);
    CHECK(f.line == 21);
    CHECK(f.present == kAllJointMask);  // confidence 0 does not drop a joint
    // 1-based lines: 1 shoulder left, 2 shoulder right, 3 neck, 4 spine, 5/6 hips, 8/9 elbows,
    // 10/11 wrists, 12/13 hands, 14/15 knees, 16/17 ankles, 18/19 feet, 20 head
    CHECK(at(f, Joint::head) == expected(19, 1));
    CHECK(at(f, Joint::neck) == expected(2, 1));
    CHECK(at(f, Joint::torso) == expected(3, 1));
    CHECK(at(f, Joint::left_shoulder) == expected(0, 1));
    CHECK(at(f, Joint::right_shoulder) == expected(1, 1));
    CHECK(at(f, Joint::left_elbow) == expected(7, 1));
    CHECK(at(f, Joint::right_elbow) == expected(8, 1));
    CHECK(at(f, Joint::left_hand) == expected(9, 1));    // wrist left
    CHECK(at(f, Joint::right_hand) == expected(10, 1));  // wrist right
    CHECK(at(f, Joint::left_hip) == expected(4, 1));
    CHECK(at(f, Joint::right_hip) == expected(5, 1));
    CHECK(at(f, Joint::left_knee) == expected(13, 1));
    CHECK(at(f, Joint::right_knee) == expected(14, 1));
    CHECK(at(f, Joint::left_foot) == expected(15, 1));   // ankle left
    CHECK(at(f, Joint::right_foot) == expected(16, 1));  // ankle right
    CHECK(r.info.format == "msr-action3d");
    REQUIRE(r.info.joint_map.size() == 15);
    CHECK(r.info.joint_map[0].second == "head (line 20 of 20)");
    CHECK(r.info.joint_map[5].second == "wrist left (line 10 of 20)");
    CHECK(r.info.units.find("15 Hz") != std::string::npos);
}

TEST_CASE("msr-action3d: --hand-joint hand, --rate, CRLF and a blank last line",
          "[msr-action3d]") {
    std::string text = frameText(0);
    std::string crlf;
    for (char c : text) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    ReaderOptions o;
    o.hand_joint = true;
    o.rate_hz = 30.0;
    const Read r = reader.read(crlf + frameText(1) + "\n", o);
    REQUIRE(r.frames.size() == 2);
    CHECK(r.frames[1].time_s == 1.0 / 30.0);
    CHECK(at(r.frames[0], Joint::left_hand) == expected(11, 0));   // hand left
    CHECK(at(r.frames[0], Joint::right_hand) == expected(12, 0));  // hand right
}

TEST_CASE("msr-action3d rejects malformed input with the line", "[msr-action3d]") {
    SECTION("a frame cut off") {
        std::string second = frameText(1);
        std::size_t cut = 0;
        for (int k = 0; k < 17; ++k) cut = second.find('\n', cut) + 1;
        const auto e = reader.error(frameText(0) + second.substr(0, cut));
        CHECK(e.quantity == "frame 2");
        CHECK(e.value == "cut off after 17 of 20 joint lines");
        CHECK(e.line == 37);
    }
    SECTION("three numbers on a line") {
        std::string t = frameText(0);
        t.replace(t.find(" 1.000000\n"), 10, "\n");  // line 2 loses its confidence
        const auto e = reader.error(t);
        CHECK(e.line == 2);
        CHECK(e.value == "3");
    }
    SECTION("a bad number") {
        std::string t = frameText(0);
        const std::size_t l3 = t.find('\n', t.find('\n') + 1) + 1;
        t.replace(l3, 3, "1e999");
        const auto e = reader.error(t);
        CHECK(e.line == 3);
        CHECK(e.quantity == "x of joint line 3 of frame 1");
    }
    SECTION("infinity") {
        std::string t = frameText(0);
        t.replace(0, 1, "inf");
        const auto e = reader.error(t);
        CHECK(e.line == 1);
        CHECK(e.bound.find("finite") != std::string::npos);
    }
    SECTION("a Kinect v1 SDK line") {
        std::string l = "190";
        for (int i = 0; i < 60; ++i) l += " 0.5";
        const auto e = reader.error(l + "\n");
        CHECK(e.hint.find("kinect1-sdk") != std::string::npos);
    }
}

TEST_CASE("msr-action3d: nan marks a dropout and is passed on", "[msr-action3d]") {
    std::string t = frameText(0);
    t.replace(0, 1, "nan");
    const Read r = reader.read(t);
    REQUIRE(r.frames.size() == 1);
    CHECK(std::isnan(at(r.frames[0], Joint::left_shoulder).y()));
    CHECK(checkArmGeometry(r.frames[0]) == FrameDefect::nonfinite_joint);
}

TEST_CASE("msr-action3d sniffs 4 numbers a line", "[msr-action3d]") {
    const auto& spec = reader.spec();
    CHECK(spec.sniff(frameText(0)));
    CHECK(spec.sniff(frameText(0).substr(0, 50)));  // a short head that is the whole file
    CHECK_FALSE(spec.sniff("190 0.1 0.2\n"));
    CHECK_FALSE(spec.sniff("x y z c\n"));
    CHECK_FALSE(spec.sniff("1,2,3,4\n"));
}

namespace {

std::string realDir() { return std::string(OBC_REAL_DATA_DIR) + "/msr_action3d"; }

struct Motion {
    std::vector<JointVector> q;     // angles of the frames without defects
    double left_path = 0.0;         // path length of the left hand [m]
    double right_path = 0.0;
    std::size_t frames = 0;
};

Motion readReal(const std::string& action) {
    auto in = InputFile::open(realDir() + "/" + action + "_s01_e01_skeleton3D.txt");
    CHECK(reader.spec().sniff(in->peek(64 * 1024)));
    const Read r = reader.read(*in, {});
    Motion m;
    m.frames = r.frames.size();
    IkState s;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        const Frame& f = r.frames[i];
        if (i > 0) {
            m.left_path += (at(f, Joint::left_hand) - at(r.frames[i - 1], Joint::left_hand)).norm();
            m.right_path +=
                (at(f, Joint::right_hand) - at(r.frames[i - 1], Joint::right_hand)).norm();
        }
        if (checkArmGeometry(f) == FrameDefect::none) m.q.push_back(armAngles(f, s));
    }
    return m;
}

double minOf(const std::vector<JointVector>& q, int j) {
    double v = 1e9;
    for (const auto& x : q) v = std::min(v, deg(x(j)));
    return v;
}
double maxOf(const std::vector<JointVector>& q, int j) {
    double v = -1e9;
    for (const auto& x : q) v = std::max(v, deg(x(j)));
    return v;
}

}  // namespace

TEST_CASE("msr-action3d reads the real MSR Action3D recordings", "[msr-action3d][real]") {
    if (!std::filesystem::exists(realDir())) {
        WARN("skipped: no real recordings at " << realDir());
        return;
    }
    const std::pair<const char*, std::size_t> files[] = {{"a01", 54}, {"a02", 34}, {"a05", 44},
                                                         {"a07", 43}, {"a09", 38}, {"a10", 36},
                                                         {"a11", 44}, {"a12", 49}};
    for (const auto& [action, frames] : files) {
        const Motion m = readReal(action);
        INFO(action);
        CHECK(m.frames == frames);
        CHECK(m.q.size() == frames);
    }
    {
        // a01 high arm wave: the right arm goes overhead, the left hangs
        const Motion m = readReal("a01");
        INFO("a01: right hand path " << m.right_path << " m, left " << m.left_path
                                     << " m; RShoulderPitch min " << minOf(m.q, 4)
                                     << ", LShoulderPitch " << minOf(m.q, 0) << ".."
                                     << maxOf(m.q, 0));
        CHECK(m.right_path > 3.0 * m.left_path);
        CHECK(minOf(m.q, 4) < 0.0);
        CHECK(minOf(m.q, 0) > 55.0);
        CHECK(maxOf(m.q, 0) < 125.0);
        CHECK(std::abs(deg(m.q.front()(0)) - 90.0) < 35.0);  // both arms hang at the start
        CHECK(std::abs(deg(m.q.front()(4)) - 90.0) < 35.0);
    }
    for (const char* one_arm : {"a02", "a05", "a07", "a09"}) {
        // horizontal wave, punch, draw X, draw circle: all with the right arm
        const Motion m = readReal(one_arm);
        INFO(one_arm << ": right hand path " << m.right_path << " m, left " << m.left_path
                     << " m");
        CHECK(m.right_path > 2.0 * m.left_path);
        CHECK(minOf(m.q, 4) < minOf(m.q, 0));
    }
    {
        // a11 two hand wave: both arms overhead
        const Motion m = readReal("a11");
        INFO("a11: ShoulderPitch min L " << minOf(m.q, 0) << ", R " << minOf(m.q, 4));
        CHECK(minOf(m.q, 0) < -30.0);
        CHECK(minOf(m.q, 4) < -30.0);
        CHECK(std::abs(deg(m.q.front()(0)) - 90.0) < 35.0);
        CHECK(std::abs(deg(m.q.front()(4)) - 90.0) < 35.0);
    }
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string msrSample() {
    std::string s;
    for (int i = 0; i < 20; ++i) s += "-0.371736 0.3710" + std::to_string(10 + i) + " 2.674849 0.000000\n";
    return s;
}

}  // namespace
OBC_FORMAT_SAMPLE("msr-action3d", msrSample);
