// mmpose-3d reader: MMPose 3D predictions written here as MMPose's demo and inferencer write
// them, from known NAO angles, read back to 1e-9.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "angle_testing.hpp"
#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/numbers.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;
using testing::at;
using testing::Read;

namespace {

const testing::FormatUnderTest kFormat{"mmpose-3d", "pred.json"};

const FormatSpec& mmSpec() { return kFormat.spec(); }
Read readText(const std::string& text, ReaderOptions o = {}) { return kFormat.read(text, o); }
DataErrorInfo errorOf(const std::string& text, ReaderOptions o = {}) { return kFormat.error(text, o); }

// Human3.6M keypoint of each canonical joint (head neck torso LS LE LH RS RE RH LHip LKnee LFoot
// RHip RKnee RFoot), from MMPose's h36m dataset description.
const int kH36m[15] = {10, 8, 7, 11, 12, 13, 14, 15, 16, 4, 5, 6, 1, 2, 3};

/// The lifter's camera coordinates (x right, y down, z forward) of a canonical point.
Vec3 cameraOf(const Vec3& c) { return Vec3(-c.y(), -c.z(), c.x()); }

/// What MMPose saves: keypoints[..., [0, 2, 1]], then x and z negated (z up).
Vec3 savedOf(const Vec3& c) {
    const Vec3 cam = cameraOf(c);
    return Vec3(-cam.x(), cam.z(), -cam.y());
}

std::string instance(const Frame& skeleton, bool raw_camera) {
    std::array<Vec3, 17> kp;
    for (auto& p : kp) p = Vec3(0.1, 0.2, 0.3);  // root and neck_base: not read
    for (int j = 0; j < 15; ++j) {
        const Vec3& c = skeleton.joints[static_cast<std::size_t>(j)];
        kp[static_cast<std::size_t>(kH36m[j])] = raw_camera ? cameraOf(c) : savedOf(c);
    }
    std::string s = "{\"keypoints\": [";
    for (std::size_t k = 0; k < 17; ++k) {
        s += k ? ", [" : "[";
        for (int a = 0; a < 3; ++a) {
            if (a) s += ", ";
            appendNumber(s, kp[k](a));
        }
        s += "]";
    }
    s += "], \"keypoint_scores\": [";
    for (int k = 0; k < 17; ++k) s += k ? ", 0.9" : "0.9";
    return s + "], \"bbox\": [[1, 2, 3, 4]], \"bbox_score\": 0.8}";
}

struct Made {
    std::vector<JointVector> q;
    std::vector<double> heading;
};

Made poses(std::uint64_t seed, int n) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> turn(-0.6, 0.6);
    Made m;
    for (int i = 0; i < n; ++i) {
        m.q.push_back(testing::randomAngles(rng));
        m.heading.push_back(turn(rng));
    }
    return m;
}

Frame skeletonOf(const Made& m, std::size_t f) {
    return skeletonFromAngles(m.q[f], m.heading[f], Vec3(2.5, 0.1 * static_cast<double>(f), 0.9));
}

/// The demo's document (frame_id from 1); `instances`: how many per frame (the one read first).
std::string demoDocument(const Made& m, int instances = 1, bool raw = false) {
    std::string s =
        "{\n\t\"meta_info\": {\"dataset_name\": \"h36m\", \"num_keypoints\": 17, "
        "\"keypoint_id2name\": {\"0\": \"root\"}},\n\t\"instance_info\": [\n";
    for (std::size_t f = 0; f < m.q.size(); ++f) {
        s += f ? ",\n\t\t{" : "\t\t{";
        s += "\"frame_id\": " + std::to_string(f + 1) + ", \"instances\": [";
        for (int i = 0; i < instances; ++i) {
            if (i) s += ", ";
            s += instance(skeletonOf(m, (f + static_cast<std::size_t>(i)) % m.q.size()), raw);
        }
        s += "]}";
    }
    return s + "\n\t]\n}\n";
}

void checkAngles(const Read& r, const Made& m, std::size_t shift = 0) {
    REQUIRE(r.frames.size() == m.q.size());
    IkState st;
    for (std::size_t f = 0; f < m.q.size(); ++f) {
        const std::size_t k = (f + shift) % m.q.size();
        const Frame want = skeletonOf(m, k);
        for (int j = 0; j < kNumSkeletonJoints; ++j)
            CHECK((r.frames[f].joints[static_cast<std::size_t>(j)] -
                   want.joints[static_cast<std::size_t>(j)])
                      .norm() < 1e-12);
        REQUIRE(checkArmGeometry(r.frames[f]) == FrameDefect::none);
        CHECK((armAngles(r.frames[f], st) - m.q[k]).cwiseAbs().maxCoeff() < 1e-9);
    }
}

}  // namespace

TEST_CASE("mmpose-3d round-trips NAO angles through the demo's saved predictions", "[mmpose-3d]") {
    const Made m = poses(21, 12);
    const std::string text = demoDocument(m);
    CHECK(mmSpec().sniff(text));
    const Read r = readText(text);
    checkAngles(r, m);
    CHECK(r.frames[0].time_s == 1.0 / 30.0);  // frame_id 1 at the default 30 Hz
    CHECK(r.frames[11].time_s == 12.0 / 30.0);
    CHECK(r.info.format == "mmpose-3d");
    CHECK(r.info.dialect == "Human3.6M 17 keypoints");
    CHECK(r.info.body.find("instance 0") == 0);
    REQUIRE(r.info.joint_map.size() == 15);
    CHECK(r.info.joint_map[1].second == "thorax (keypoint 8)");
    CHECK(r.info.joint_map[5].second == "left_wrist (keypoint 13)");
    CHECK(r.info.axes.find("mirror") != std::string::npos);
    CHECK(r.info.warnings.empty());
}

TEST_CASE("mmpose-3d: the inferencer's bare array, --rate, --body, an empty frame",
          "[mmpose-3d]") {
    const Made m = poses(22, 6);
    std::string s = "[";
    for (std::size_t f = 0; f < m.q.size(); ++f) {
        s += f ? ",\n  {" : "\n  {";
        s += "\"frame_id\": " + std::to_string(f) + ", \"instances\": [" +
             instance(skeletonOf(m, f), false) + ", " +
             instance(skeletonOf(m, (f + 1) % m.q.size()), false) + "]}";
    }
    s += ",\n  {\"frame_id\": 6, \"instances\": []}\n]\n";
    CHECK(mmSpec().sniff(s));
    ReaderOptions o;
    o.rate_hz = 25.0;
    const Read r = readText(s, o);
    checkAngles(r, m);
    CHECK(r.frames[1].time_s == 1.0 / 25.0);
    CHECK(r.info.skipped.at("frames without an instance") == 1);
    o.body = "1";
    const Read r1 = readText(s, o);
    checkAngles(r1, m, 1);
    CHECK(r1.info.body == "instance 1 of each frame (--body)");
    o.body = "2";
    const auto e = errorOf(s, o);
    CHECK(e.quantity == "--body");
    CHECK(e.hint == "the most instances a frame has is 2");
    o.body = "left";
    CHECK(errorOf(s, o).bound.find("instance index") != std::string::npos);
}

TEST_CASE("mmpose-3d: --up reads right-handed camera coordinates", "[mmpose-3d]") {
    const Made m = poses(23, 5);
    ReaderOptions o;
    o.up = "-y";  // the lifter's own camera axes: y down
    const Read r = readText(demoDocument(m, 1, true), o);
    checkAngles(r, m);
    CHECK(r.info.axes.find("-y up") != std::string::npos);
}

TEST_CASE("mmpose-3d: an image's list of instances is one frame", "[mmpose-3d]") {
    const Made m = poses(24, 2);
    const std::string s = "{\"meta_info\": {}, \"instance_info\": [" +
                          instance(skeletonOf(m, 0), false) + ", " +
                          instance(skeletonOf(m, 1), false) + "]}";
    const Read r = readText(s);
    REQUIRE(r.frames.size() == 1);
    CHECK(r.frames[0].time_s == 0.0);
    CHECK((at(r.frames[0], Joint::left_hand) - at(skeletonOf(m, 0), Joint::left_hand)).norm() <
          1e-12);
    ReaderOptions o;
    o.body = "1";
    const Read r1 = readText(s, o);
    REQUIRE(r1.frames.size() == 1);
    CHECK((at(r1.frames[0], Joint::left_hand) - at(skeletonOf(m, 1), Joint::left_hand)).norm() <
          1e-12);
}

TEST_CASE("mmpose-3d rejects malformed predictions", "[mmpose-3d]") {
    const Made m = poses(25, 2);
    const std::string good = demoDocument(m);
    SECTION("2D keypoints") {
        std::string t = "[{\"frame_id\": 0, \"instances\": [{\"keypoints\": [";
        for (int k = 0; k < 17; ++k) t += k ? ", [1, 2]" : "[1, 2]";
        t += "]}]}]";
        const auto e = errorOf(t);
        CHECK(e.quantity == "instance_info[0] instances[0] keypoint 0");
        CHECK(e.hint.find("3D") != std::string::npos);
    }
    SECTION("16 keypoints") {
        std::string t = good;
        const std::size_t p = t.find("[0.1, 0.2, 0.3], ");  // the root keypoint of frame 1
        t.erase(p, 17);
        const auto e = errorOf(t);
        CHECK(e.value == "16 entries");
        CHECK(e.line == 4);
    }
    SECTION("a string for a coordinate") {
        std::string t = good;
        t.replace(t.find("[0.1, 0.2, 0.3]"), 15, "[0.1, \"a\", 0.3]");
        CHECK(errorOf(t).quantity == "instance_info[0] instances[0] keypoint 0 y");
    }
    SECTION("a float frame_id") {
        std::string t = good;
        t.replace(t.find("\"frame_id\": 1"), 13, "\"frame_id\": 1.5");
        CHECK(errorOf(t).quantity == "instance_info[0] frame_id");
    }
    SECTION("cut off") {
        CHECK_THROWS_AS(readText(good.substr(0, good.size() / 2)), DataError);
    }
}

TEST_CASE("mmpose-3d sniffs MMPose's layouts only", "[mmpose-3d]") {
    CHECK(mmSpec().sniff("{\"meta_info\": {\"dataset_name\": \"h36m\""));
    CHECK(mmSpec().sniff("[{\"frame_id\": 0, \"instances\": [{\"keypoints\": [[1,2,3]"));
    CHECK_FALSE(mmSpec().sniff("{\"frames\": [{\"time\": 0}]}"));
    CHECK_FALSE(mmSpec().sniff("[{\"joints\": [{\"cameraX\": 1}]}]"));
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string mmposeSample() {
    std::string kp;
    for (int k = 0; k < 17; ++k) kp += (k ? ", [" : "[") + std::to_string(k) + ", " + std::to_string(k * k) + ", 1]";
    return "{\"meta_info\": {\"dataset_name\": \"h36m\"}, \"instance_info\": [{\"frame_id\": 0, "
           "\"instances\": [{\"keypoints\": [" + kp + "]}]}]}";
}

}  // namespace
OBC_FORMAT_SAMPLE("mmpose-3d", mmposeSample);
