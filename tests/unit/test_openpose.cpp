// openpose reader: folders of OpenPose --write_json BODY_25 files, checked by a round trip of
// known NAO angles through the forward chain.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "angle_testing.hpp"
#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;
using nlohmann::json;
using testing::at;
using testing::Read;

namespace {

/// BODY_25 keypoint of each canonical joint the reader maps, written out from OpenPose's
/// keypoint list (0 Nose, 1 Neck, 2-4 right arm, 5-7 left arm, 9-11 right leg, 12-14 left leg).
int keypointOf(Joint j) {
    switch (j) {
        case Joint::head: return 0;
        case Joint::neck: return 1;
        case Joint::right_shoulder: return 2;
        case Joint::right_elbow: return 3;
        case Joint::right_hand: return 4;
        case Joint::left_shoulder: return 5;
        case Joint::left_elbow: return 6;
        case Joint::left_hand: return 7;
        case Joint::right_hip: return 9;
        case Joint::right_knee: return 10;
        case Joint::right_foot: return 11;
        case Joint::left_hip: return 12;
        case Joint::left_knee: return 13;
        case Joint::left_foot: return 14;
        default: return -1;
    }
}

/// A scratch folder, removed with its files at the end.
struct Folder {
    std::string path;
    std::vector<std::string> files;
    Folder() {
        std::string tmpl = (std::getenv("TMPDIR") ? std::string(std::getenv("TMPDIR")) : "/tmp") +
                           "/obc-openpose-XXXXXX";
        REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
        path = tmpl;
    }
    ~Folder() {
        for (const auto& f : files) std::remove(f.c_str());
        ::rmdir(path.c_str());
    }
    void write(const std::string& name, const std::string& text) {
        const std::string p = path + "/" + name;
        std::ofstream(p) << text;
        files.push_back(p);
    }
};

std::string frameName(long long n) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "video_%012lld_keypoints.json", n);
    return buf;
}

/// 100 numbers of pose_keypoints_3d for a canonical frame, in camera axes (x right, y down,
/// z forward) scaled to millimetres, or in canonical axes when `canonical_axes`.
json keypoints3d(const Frame& f, bool canonical_axes, double confidence = 1.0) {
    json k = json::array();
    for (int i = 0; i < 25; ++i) {
        Vec3 c(3.0, 0.02 * i, 0.5);  // the keypoints the reader does not map
        for (int j = 0; j < kNumSkeletonJoints; ++j)
            if (keypointOf(static_cast<Joint>(j)) == i) c = f.joints[static_cast<std::size_t>(j)];
        const Vec3 p = canonical_axes ? c : Vec3(-c.y(), -c.z(), c.x()) * 1000.0;
        k.insert(k.end(), {p.x(), p.y(), p.z(), confidence});
    }
    return k;
}

json person(json k3) {
    json k2 = json::array();
    for (int i = 0; i < 75; ++i) k2.push_back(0.5 * i);
    return {{"person_id", {-1}}, {"pose_keypoints_2d", k2}, {"pose_keypoints_3d", k3},
            {"face_keypoints_2d", json::array()}, {"face_keypoints_3d", json::array()}};
}

std::string frameFile(std::vector<json> people) {
    return json{{"version", 1.3}, {"people", people}}.dump();
}

struct Capture {
    std::vector<long long> numbers;
    std::vector<JointVector> angles;
    std::vector<Frame> frames;
};

Capture makeCapture(std::uint64_t seed, std::vector<long long> numbers) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> heading(-0.6, 0.6);
    Capture c;
    c.numbers = numbers;
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        c.angles.push_back(testing::randomAngles(rng));
        c.frames.push_back(skeletonFromAngles(c.angles.back(), heading(rng)));
    }
    return c;
}

Read readFolder(const std::string& path, ReaderOptions o = {}) {
    auto in = InputFile::open(path, true);
    return testing::FormatUnderTest{"openpose", path}.detect(*in, o);
}

void checkRoundTrip(const Read& r, const Capture& c, double rate_hz) {
    REQUIRE(r.frames.size() == c.angles.size());
    IkState state;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        CHECK(r.frames[i].time_s == static_cast<double>(c.numbers[i]) / rate_hz);
        const JointVector got = armAngles(r.frames[i], state);
        for (int j = 0; j < 8; ++j) CHECK(std::abs(got(j) - c.angles[i](j)) < 1e-9);
    }
}

DataErrorInfo folderError(const std::string& path, ReaderOptions o = {}) {
    try {
        readFolder(path, o);
    } catch (const DataError& e) {
        return e.info();
    }
    FAIL("no DataError");
    return {};
}

}  // namespace

TEST_CASE("openpose folder of 3-D keypoints: known angles round-trip, in frame-number order",
          "[openpose]") {
    const Capture c = makeCapture(21, {0, 1, 2, 5, 9, 10, 11, 30, 31, 100});
    Folder dir;
    // written out of order: the reader orders by the frame number
    for (std::size_t k = c.numbers.size(); k-- > 0;)
        dir.write(frameName(c.numbers[k]), frameFile({person(keypoints3d(c.frames[k], false))}));
    dir.write("notes.txt", "not a frame");
    const Read r = readFolder(dir.path);
    checkRoundTrip(r, c, 30.0);
    CHECK(r.frames[3].line == 5);
    CHECK(r.info.axes.find("-y up: (x,y,z) -> (z,-x,-y) (default)") != std::string::npos);
    CHECK(r.info.units.find("frame number of the file name / 30 Hz (default)") != std::string::npos);
    CHECK(r.info.body.find("person 0 of each frame's people (the first); 10 files video_<frame number>"
                           "_keypoints.json, frames 0 to 100") == 0);
    REQUIRE(r.info.joint_map.size() == 14);
    CHECK(r.info.joint_map[2].second == "LShoulder (BODY_25 5)");
    REQUIRE(r.info.warnings.size() == 1);
    CHECK(r.info.warnings[0].find("1 other entries") == 0);
    // a point by hand: camera (x right, y down, z forward) -> (z, -x, -y)
    CHECK(at(r.frames[0], Joint::left_hand).isApprox(c.frames[0].joints[5] * 1000.0, 1e-12));
}

TEST_CASE("openpose: --body, --rate, --up, a folder given as dir/", "[openpose]") {
    const Capture c = makeCapture(22, {3, 4, 5, 6}), other = makeCapture(23, {3, 4, 5, 6});
    Folder dir;
    for (std::size_t k = 0; k < c.numbers.size(); ++k)
        dir.write(frameName(c.numbers[k]), frameFile({person(keypoints3d(other.frames[k], true)),
                                                      person(keypoints3d(c.frames[k], true))}));
    ReaderOptions o;
    o.body = "1";
    o.rate_hz = 60.0;
    o.up = "+z";
    const Read r = readFolder(dir.path + "/", o);
    checkRoundTrip(r, c, 60.0);
    CHECK(r.info.axes.find("+z up: (x,y,z) -> (x,y,z) (--up)") != std::string::npos);
    CHECK(r.info.body.find("person 1 of each frame's people (--body)") == 0);
    SECTION("a person beyond the people of a frame is a gap") {
        o.body = "2";
        const Read r2 = readFolder(dir.path, o);
        REQUIRE(r2.frames.size() == 4);
        CHECK(r2.frames[0].present == 0);
        bool warned = false;
        for (const auto& w : r2.info.warnings) warned |= w == "4 frames without person 2 (passed on as gaps, with no joints)";
        CHECK(warned);
    }
}

TEST_CASE("openpose: confidence 0 is a dropout; a frame without 3-D after others is a gap",
          "[openpose]") {
    const Capture c = makeCapture(24, {0, 1});
    Folder dir;
    json k = keypoints3d(c.frames[0], false);
    k[4 * 7 + 3] = 0.0;  // left wrist not reconstructed
    dir.write(frameName(0), frameFile({person(k)}));
    dir.write(frameName(1), frameFile({person(json::array())}));
    const Read r = readFolder(dir.path);
    REQUIRE(r.frames.size() == 2);
    CHECK((r.frames[0].present & jointBit(Joint::left_hand)) != 0);
    CHECK(std::isnan(at(r.frames[0], Joint::left_hand).x()));
    CHECK(std::isfinite(at(r.frames[0], Joint::left_elbow).x()));
    CHECK(r.frames[1].present == 0);
}

TEST_CASE("openpose: 2D keypoints alone are an error that says how to get 3-D", "[openpose]") {
    Folder dir;
    for (int n = 0; n < 3; ++n) dir.write(frameName(n), frameFile({person(json::array())}));
    const auto e = folderError(dir.path);
    CHECK(e.file == dir.path + "/" + frameName(0));
    CHECK(e.quantity == "person 0 pose_keypoints_3d");
    CHECK(e.bound.find("obc needs 3-D keypoints and this capture has only pose_keypoints_2d") == 0);
    CHECK(e.hint.find("--3d") != std::string::npos);
}

TEST_CASE("openpose: bad folders and files", "[openpose]") {
    const Capture c = makeCapture(25, {0});
    const std::string good = frameFile({person(keypoints3d(c.frames[0], false))});
    SECTION("two captures in one folder") {
        Folder dir;
        dir.write(frameName(0), good);
        dir.write("other_000000000001_keypoints.json", good);
        const auto e = folderError(dir.path);
        CHECK(e.bound.find("belongs to another capture") == 0);
    }
    SECTION("a name without a frame number") {
        Folder dir;
        dir.write("video_keypoints.json", good);
        CHECK(folderError(dir.path).bound == "must end in a frame number and _keypoints.json");
    }
    SECTION("COCO's 18 keypoints") {
        Folder dir;
        json k = json::array();
        for (int i = 0; i < 72; ++i) k.push_back(1.0);
        dir.write(frameName(0), frameFile({person(k)}));
        const auto e = folderError(dir.path);
        CHECK(e.value == "72 numbers");
    }
    SECTION("not JSON") {
        Folder dir;
        dir.write(frameName(0), "{\"people\": [");
        CHECK_THROWS_AS(readFolder(dir.path), DataError);
    }
    SECTION("a folder without keypoints files is not a capture") {
        Folder dir;
        dir.write("notes.txt", "x");
        auto in = InputFile::open(dir.path, true);
        try {
            openReader(*in, ReaderOptions{});
            FAIL("no error");
        } catch (const DataError&) {
            FAIL("a DataError");
        } catch (const Error& e) {
            CHECK(e.code() == ExitCode::no_input);
            CHECK(std::string(e.what()).find("it is a directory") != std::string::npos);
        }
    }
    SECTION("a folder is refused where it is not allowed") {
        Folder dir;
        CHECK_THROWS_AS(InputFile::open(dir.path), Error);
    }
}

TEST_CASE("openpose: one keypoints file as the input", "[openpose]") {
    const Capture c = makeCapture(26, {12});
    const std::string text = frameFile({person(keypoints3d(c.frames[0], false))});
    auto in = InputFile::fromMemory(text, "video_000000000012_keypoints.json");
    auto r = openReader(*in, ReaderOptions{});
    CHECK(r->info().detected_by == "content");
    CHECK(r->info().format == "openpose");
    Frame f;
    REQUIRE(r->next(f));
    CHECK(f.time_s == 12.0 / 30.0);
    IkState st;
    const JointVector got = armAngles(f, st);
    for (int j = 0; j < 8; ++j) CHECK(std::abs(got(j) - c.angles[0](j)) < 1e-9);
    CHECK_FALSE(r->next(f));
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string openposeSample() {
    std::string k;
    for (int j = 0; j < 25; ++j) k += std::string(j ? "," : "") + std::to_string(10 * j) + ",-300,2000,0.9";
    return "{\"version\":1.3,\"people\":[{\"person_id\":[-1],\"pose_keypoints_3d\":[" + k + "]}]}\n";
}

}  // namespace
OBC_FORMAT_SAMPLE("openpose", openposeSample);
