// Tests of src/write/playback.cpp: the number and time texts the players read, and
// the files of PlaybackWriter read back (nlohmann-json for keyframes.json, the rows by hand).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "obc/error.hpp"
#include "obc/joints.hpp"
#include "obc/limits.hpp"
#include "obc/playback.hpp"

using namespace obc;

namespace {
std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
std::string tempFile(const char* tag) {
    return "/tmp/obc-test-playback-" + std::string(tag) + "-" + std::to_string(::getpid());
}
std::string floatText(double v) {
    std::string s;
    appendFloatText(s, v);
    return s;
}
std::string webotsTime(long long ms) {
    std::string s;
    appendWebotsTime(s, ms);
    return s;
}
JointVector pose(double t) {
    JointVector q;
    q << 1.0 + 0.5 * std::sin(t), 0.3 + 0.2 * std::sin(2 * t), -1.0 + 0.4 * std::cos(t), -0.8 + 0.3 * std::sin(t),
        1.0 - 0.5 * std::sin(t), -0.3, 1.0, 0.8 - 0.3 * std::sin(1.5 * t);
    return q;
}
}  // namespace

TEST_CASE("playback: numbers every player reads as floats, and Webots row times", "[playback]") {
    CHECK(floatText(2.0) == "2.0");
    CHECK(floatText(-0.0) == "0.0");  // obc writes no negative zero
    CHECK(floatText(0.1) == "0.1");
    CHECK(floatText(1e-5) == "1.0e-05");
    CHECK(floatText(1.5e-7) == "1.5e-07");
    CHECK(floatText(1e21) == "1.0e+21");
    CHECK(std::stod(floatText(0.30000000000000004)) == 0.30000000000000004);
    CHECK(webotsTime(0) == "00:00:000");
    CHECK(webotsTime(33) == "00:00:033");
    CHECK(webotsTime(61234) == "01:01:234");
    CHECK(webotsTime(3600000) == "60:00:000");
    CHECK(webotsTime(6000001) == "100:00:001");
}

TEST_CASE("playback: Webots rows, ROS 2 points and Bezier keys of the same commands", "[playback]") {
    const std::string mpath = tempFile("motion"), rpath = tempFile("ros"), kpath = tempFile("keys");
    PlaybackOptions o;
    o.motion = o.keyframes = o.ros = true;
    o.max_speed_rad_s = maxSpeeds(SpeedLimit::nominal);
    o.posture = "StandInit";
    const bool reduce = GENERATE(false, true);
    o.reduce = reduce;
    auto mf = OutputFile::create(mpath);
    auto rf = OutputFile::create(rpath);
    PlaybackWriter w(o, PlaybackTargets{mf.get(), rf.get()});
    const int n = 500;
    // 50 Hz, and at the end the last pose again within the same millisecond
    for (int k = 0; k < n; ++k) w.command(0.02 * (k + 1), pose(0.02 * k));
    w.command(0.02 * n + 0.0004, pose(0.02 * (n - 1)));
    w.finish();
    mf->close();
    rf->close();
    auto kf = OutputFile::create(kpath);
    w.writeKeyframesJson(*kf);
    kf->close();

    std::istringstream motion(slurp(mpath));
    std::string line;
    std::getline(motion, line);
    CHECK(line == "#WEBOTS_MOTION,V1.0,LShoulderPitch,LShoulderRoll,LElbowYaw,LElbowRoll,RShoulderPitch,"
                  "RShoulderRoll,RElbowYaw,RElbowRoll");
    int rows = 0;
    long long last_ms = -1;
    while (std::getline(motion, line)) {
        ++rows;
        const long long ms = std::stoll(line.substr(0, 2)) * 60000 + std::stoll(line.substr(3, 2)) * 1000 +
                             std::stoll(line.substr(6, 3));
        CHECK(ms > last_ms);
        last_ms = ms;
        CHECK(line.substr(9, 6 + std::to_string(rows).size()) == ",Pose" + std::to_string(rows) + ",");
        // the row's values are the command at that millisecond, exactly
        const int k = static_cast<int>(ms / 20) - 1;
        std::istringstream vals(line.substr(line.find(',', 10) + 1));
        for (int j = 0; j < kNumArmJoints; ++j) {
            std::string v;
            std::getline(vals, v, ',');
            CHECK(std::stod(v) == pose(0.02 * k)(j));
        }
    }
    if (!reduce) CHECK(rows == n);  // the last command shares its millisecond
    if (reduce) CHECK(rows < n / 4);

    const std::string ros = slurp(rpath);
    CHECK(ros.rfind("header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\njoint_names: [LShoulderPitch, "
                    "LShoulderRoll, LElbowYaw, LElbowRoll, RShoulderPitch, RShoulderRoll, RElbowYaw, RElbowRoll]\n"
                    "points:\n- positions: [",
                    0) == 0);
    std::size_t points = 0;
    for (std::size_t at = ros.find("- positions"); at != std::string::npos; at = ros.find("- positions", at + 1))
        ++points;
    // every command, and before them the first command at rest at time 0
    if (!reduce) CHECK(points == static_cast<std::size_t>(n + 2));
    const std::size_t first = ros.find("- positions");
    CHECK(ros.find("  velocities: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n", first) == ros.find("  velocities", first));
    CHECK(ros.find("time_from_start:\n    sec: 0\n    nanosec: 0\n", first) == ros.find("time_from_start", first));
    if (!reduce) CHECK(ros.find("    sec: 0\n    nanosec: 20000000\n") != std::string::npos);  // the first command
    CHECK(ros.find("    sec: 10\n    nanosec: 400000\n") != std::string::npos);   // the last one

    const auto doc = nlohmann::json::parse(slurp(kpath));
    REQUIRE(doc["names"].size() == 8);
    CHECK(doc["names"][0] == "LShoulderPitch");
    CHECK(doc["toleranceDeg"] == kDefaultKeyframeToleranceDeg);
    for (int j = 0; j < kNumArmJoints; ++j) {
        const auto& times = doc["times"][static_cast<std::size_t>(j)];
        const auto& keys = doc["controlPoints"][static_cast<std::size_t>(j)];
        REQUIRE(times.size() == keys.size());
        REQUIRE(times.size() >= 2);
        CHECK(times.size() * 4 <= static_cast<std::size_t>(n));
        // handles a third of the way to the neighbours; the first key's from time 0, the last's none
        CHECK(keys[0][1][1].get<double>() == Approx(-times[0].get<double>() / 3));
        CHECK(keys[0][1][2].get<double>() == 0.0);
        const std::size_t last = keys.size() - 1;
        CHECK(keys[last][2][1].get<double>() == 0.0);
        for (std::size_t k = 0; k < last; ++k) {
            const double h = times[k + 1].get<double>() - times[k].get<double>();
            CHECK(keys[k][0].is_number_float());
            CHECK(keys[k][2][0] == 3);
            CHECK(keys[k][2][1].get<double>() == Approx(h / 3));
            CHECK(keys[k + 1][1][1].get<double>() == Approx(-h / 3));
        }
    }
    const std::string rep = w.reportJson();
    CHECK(rep.rfind("\"playback\": {\"commands\": 501, \"reduced\": ", 0) == 0);
    CHECK(nlohmann::json::parse("{" + rep + "}")["playback"]["keyframes"]["keys"].size() == 8);
    CHECK(w.reportText().find("keyframes.json, keyframes.py: keys LShoulderPitch ") != std::string::npos);
    CHECK(w.warnings().empty());
    ::unlink(mpath.c_str());
    ::unlink(rpath.c_str());
    ::unlink(kpath.c_str());
}
