// mediapipe reader: MediaPipe Pose world landmarks as JSON (Lines, array, Tasks result) and
// wide CSV, checked by a round trip of known NAO angles through the forward chain.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "angle_testing.hpp"
#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/numbers.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;
using nlohmann::json;
using testing::at;
using testing::Read;

namespace {

const char* const kNames[33] = {
    "nose",           "left_eye_inner",  "left_eye",       "left_eye_outer", "right_eye_inner",
    "right_eye",      "right_eye_outer", "left_ear",       "right_ear",      "mouth_left",
    "mouth_right",    "left_shoulder",   "right_shoulder", "left_elbow",     "right_elbow",
    "left_wrist",     "right_wrist",     "left_pinky",     "right_pinky",    "left_index",
    "right_index",    "left_thumb",      "right_thumb",    "left_hip",       "right_hip",
    "left_knee",      "right_knee",      "left_ankle",     "right_ankle",    "left_heel",
    "right_heel",     "left_foot_index", "right_foot_index"};

/// Canonical joint of each landmark the reader maps (MediaPipe's own numbering, written out
/// independently of the reader's table).
int jointOfLandmark(int lm) {
    switch (lm) {
        case 0: return static_cast<int>(Joint::head);
        case 11: return static_cast<int>(Joint::left_shoulder);
        case 12: return static_cast<int>(Joint::right_shoulder);
        case 13: return static_cast<int>(Joint::left_elbow);
        case 14: return static_cast<int>(Joint::right_elbow);
        case 15: return static_cast<int>(Joint::left_hand);
        case 16: return static_cast<int>(Joint::right_hand);
        case 23: return static_cast<int>(Joint::left_hip);
        case 24: return static_cast<int>(Joint::right_hip);
        case 25: return static_cast<int>(Joint::left_knee);
        case 26: return static_cast<int>(Joint::right_knee);
        case 27: return static_cast<int>(Joint::left_foot);
        case 28: return static_cast<int>(Joint::right_foot);
        default: return -1;
    }
}

/// 33 world landmarks (x subject's left, y down, z away from the camera) of a canonical frame.
std::vector<Vec3> landmarksOf(const Frame& f) {
    std::vector<Vec3> lm(33);
    for (int i = 0; i < 33; ++i) {
        const int j = jointOfLandmark(i);
        // canonical (depth, lateral toward the camera's left, up) = (z, -x, -y)
        const Vec3 c = j >= 0 ? f.joints[static_cast<std::size_t>(j)] : Vec3(2.0, 0.01 * i, 1.2);
        lm[static_cast<std::size_t>(i)] = Vec3(-c.y(), -c.z(), c.x());
    }
    return lm;
}

json landmarkJson(const std::vector<Vec3>& lm, double visibility = 0.99) {
    json a = json::array();
    for (const Vec3& p : lm)
        a.push_back({{"x", p.x()}, {"y", p.y()}, {"z", p.z()}, {"visibility", visibility}, {"presence", 0.98}});
    return a;
}

struct Capture {
    std::vector<JointVector> angles;
    std::vector<std::vector<Vec3>> landmarks;
};

Capture makeCapture(std::uint64_t seed, int frames) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> heading(-0.6, 0.6);
    Capture c;
    for (int i = 0; i < frames; ++i) {
        const JointVector q = testing::randomAngles(rng);
        c.angles.push_back(q);
        c.landmarks.push_back(landmarksOf(skeletonFromAngles(q, heading(rng))));
    }
    return c;
}

Read readText(const std::string& text, ReaderOptions o = {}) {
    auto in = InputFile::fromMemory(text, "<mediapipe test>");
    return testing::FormatUnderTest{"mediapipe", "<mediapipe test>"}.detect(*in, o);
}

void checkRoundTrip(const Read& r, const Capture& c) {
    REQUIRE(r.frames.size() == c.angles.size());
    IkState state;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        const JointVector got = armAngles(r.frames[i], state);
        for (int j = 0; j < 8; ++j) CHECK(std::abs(got(j) - c.angles[i](j)) < 1e-9);
    }
}

DataErrorInfo errorOf(const std::string& text, ReaderOptions o = {}) {
    try {
        auto in = InputFile::fromMemory(text, "<mediapipe test>");
        testing::drain(testing::formatSpec("mediapipe"), *in, o);
    } catch (const DataError& e) {
        return e.info();
    }
    FAIL("no DataError");
    return {};
}

std::string csv(const Capture& c, bool by_name, const char* time_column) {
    std::string s;
    if (time_column) s += time_column;
    for (int i = 0; i < 33; ++i)
        for (const char* comp : {"_x", "_y", "_z", "_visibility"}) {
            if (!s.empty()) s += ",";
            s += (by_name ? std::string(kNames[i]) : std::to_string(i)) + comp;
        }
    s += "\n";
    for (std::size_t f = 0; f < c.landmarks.size(); ++f) {
        std::string row;
        if (time_column)
            row += std::string(time_column) == "timestamp_ms" ? std::to_string(40 * f)
                                                              : formatNumber(0.04 * static_cast<double>(f));
        for (const Vec3& p : c.landmarks[f]) {
            for (int a = 0; a < 3; ++a) row += (row.empty() ? "" : ",") + formatNumber(p(a));
            row += ",0.9";
        }
        s += row + "\n";
    }
    return s;
}

}  // namespace

TEST_CASE("mediapipe JSON Lines with timestamp_ms: known angles round-trip", "[mediapipe]") {
    const Capture c = makeCapture(11, 40);
    std::string text;
    for (std::size_t i = 0; i < c.landmarks.size(); ++i)
        text += json{{"timestamp_ms", 33 * i}, {"worldLandmarks", landmarkJson(c.landmarks[i])}}.dump() + "\n";
    const Read r = readText(text);
    checkRoundTrip(r, c);
    CHECK(r.frames[3].time_s == 0.099);
    CHECK(r.frames[0].present == (kAllJointMask & ~jointBit(Joint::neck) & ~jointBit(Joint::torso)));
    CHECK(r.info.units == "m; time = timestamp_ms [ms]");
    CHECK(r.info.axes.find("(z,-x,-y)") != std::string::npos);
    REQUIRE(r.info.joint_map.size() == 13);
    CHECK(r.info.joint_map[3].second == "left_wrist (landmark 15)");
    CHECK(r.info.body.find("JSON Lines of worldLandmarks (one pose per frame)") != std::string::npos);
    CHECK(r.info.warnings.empty());
}

TEST_CASE("mediapipe JSON array of pose_world_landmarks with time [s]", "[mediapipe]") {
    const Capture c = makeCapture(12, 25);
    json a = json::array();
    for (std::size_t i = 0; i < c.landmarks.size(); ++i)
        a.push_back({{"time", 0.5 * static_cast<double>(i)}, {"pose_world_landmarks", landmarkJson(c.landmarks[i])}});
    const Read r = readText(a.dump(2));
    checkRoundTrip(r, c);
    CHECK(r.frames[2].time_s == 1.0);
    CHECK(r.info.units == "m; time = time [s]");
    CHECK(r.info.body.find("a JSON array of pose_world_landmarks") != std::string::npos);
}

TEST_CASE("mediapipe Tasks result layout: a list of poses, --body, --rate", "[mediapipe]") {
    const Capture c = makeCapture(13, 20), other = makeCapture(14, 20);
    std::string text;
    for (std::size_t i = 0; i < c.landmarks.size(); ++i) {
        json image = json::array({json::array(), json::array()});
        text += json{{"landmarks", image},
                     {"worldLandmarks",
                      json::array({landmarkJson(other.landmarks[i]), landmarkJson(c.landmarks[i])})}}
                    .dump() +
                "\n";
    }
    ReaderOptions o;
    o.body = "1";
    o.rate_hz = 25.0;
    const Read r = readText(text, o);
    checkRoundTrip(r, c);
    CHECK(r.frames[5].time_s == 0.2);
    CHECK(r.info.units == "m; time = frame index / 25 Hz (--rate)");
    CHECK(r.info.body.find("pose 1 (--body)") == 0);
    CHECK(r.info.body.find("a list of poses per frame") != std::string::npos);
    SECTION("the first pose by default, 30 Hz") {
        const Read r0 = readText(text);
        checkRoundTrip(r0, other);
        CHECK(r0.frames[3].time_s == 0.1);
        CHECK(r0.info.units == "m; time = frame index / 30 Hz (default)");
    }
    SECTION("a pose index beyond the people of a frame is a gap") {
        o.body = "2";
        const Read r2 = readText(text, o);
        REQUIRE(r2.frames.size() == 20);
        CHECK(r2.frames[0].present == 0);
        REQUIRE(r2.info.warnings.size() == 1);
        CHECK(r2.info.warnings[0] == "20 frames without pose 2 (passed on as gaps, with no joints)");
    }
    SECTION("--body that is not an index") {
        o.body = "alice";
        auto in = InputFile::fromMemory(text, "<t>");
        CHECK_THROWS_AS(testing::drain(testing::formatSpec("mediapipe"), *in, o), Error);
    }
}

TEST_CASE("mediapipe wide CSV: index and name columns, timestamp_ms, time, --rate", "[mediapipe]") {
    const Capture c = makeCapture(15, 30);
    SECTION("index columns, timestamp_ms") {
        const Read r = readText(csv(c, false, "timestamp_ms"));
        checkRoundTrip(r, c);
        CHECK(r.frames[2].time_s == 0.08);
        CHECK(r.info.units == "m; time = timestamp_ms [ms]");
        CHECK(r.info.body == "one pose per row (wide CSV, columns named by landmark index)");
    }
    SECTION("name columns, time") {
        const Read r = readText(csv(c, true, "time"));
        checkRoundTrip(r, c);
        CHECK(r.frames[2].time_s == 0.08);
        CHECK(r.info.units == "m; time = time [s]");
        CHECK(r.info.body == "one pose per row (wide CSV, columns named by landmark name)");
    }
    SECTION("name columns, no time: --rate") {
        ReaderOptions o;
        o.rate_hz = 50.0;
        const Read r = readText(csv(c, true, nullptr), o);
        checkRoundTrip(r, c);
        CHECK(r.frames[4].time_s == 0.08);
        CHECK(r.info.units == "m; time = frame index / 50 Hz (--rate)");
    }
    SECTION("--body and --rate ignored, with warnings") {
        ReaderOptions o;
        o.body = "1";
        o.rate_hz = 50.0;
        const Read r = readText(csv(c, true, "time"), o);
        checkRoundTrip(r, c);
        REQUIRE(r.info.warnings.size() == 2);
        CHECK(r.info.warnings[0] == "--rate ignored: mediapipe files carry timestamps");
        CHECK(r.info.warnings[1] == "--body ignored: a mediapipe CSV holds one pose a row");
    }
}

TEST_CASE("mediapipe wide CSV: a time that is not a finite number is refused", "[mediapipe]") {
    const Capture c = makeCapture(15, 3);
    for (const char* column : {"timestamp_ms", "time"}) {
        const std::string good = csv(c, true, column);
        for (const char* bad : {"nan", "inf", "-inf"}) {
            INFO(column << " " << bad);
            std::string t = good;
            const std::size_t row = t.find('\n', t.find('\n') + 1) + 1;  // the second row
            t.replace(row, t.find(',', row) - row, bad);
            const DataErrorInfo e = errorOf(t);
            CHECK(e.line == 3);
            CHECK(e.quantity == column);
            CHECK(e.value == std::string("'") + bad + "'");
            CHECK(e.bound == "must be a finite number");
        }
    }
}

TEST_CASE("mediapipe: landmarks below --min-visibility are dropouts", "[mediapipe]") {
    const Capture c = makeCapture(16, 2);
    json lm = landmarkJson(c.landmarks[0]);
    lm[15]["visibility"] = 0.3;   // left wrist
    lm[12]["presence"] = 0.2;     // right shoulder
    const std::string text = json{{"worldLandmarks", lm}}.dump() + "\n";
    const Read r = readText(text);
    REQUIRE(r.frames.size() == 1);
    CHECK((r.frames[0].present & jointBit(Joint::left_hand)) != 0);
    CHECK(std::isnan(at(r.frames[0], Joint::left_hand).x()));
    CHECK(std::isnan(at(r.frames[0], Joint::right_shoulder).x()));
    CHECK(std::isfinite(at(r.frames[0], Joint::left_elbow).x()));
    ReaderOptions o;
    o.min_visibility = 0.1;
    const Read r2 = readText(text, o);
    CHECK(std::isfinite(at(r2.frames[0], Joint::left_hand).x()));
    CHECK(std::isfinite(at(r2.frames[0], Joint::right_shoulder).x()));
}

TEST_CASE("mediapipe: a landmark by hand, and MessageToDict's {\"landmark\": [...]}", "[mediapipe]") {
    json lm = json::array();
    for (int i = 0; i < 33; ++i) lm.push_back({{"x", 0.0}, {"y", 0.0}, {"z", 0.0}});
    lm[15] = {{"x", 0.64}, {"y", -0.49}, {"z", -0.17}};  // left wrist out to the subject's left
    const Read r = readText(json{{"pose_world_landmarks", {{"landmark", lm}}}}.dump());
    REQUIRE(r.frames.size() == 1);
    // depth = z, lateral (toward the camera's left, the subject's right) = -x, up = -y
    CHECK(at(r.frames[0], Joint::left_hand) == Vec3(-0.17, -0.64, 0.49));
}

TEST_CASE("mediapipe: detection against obc's own formats", "[mediapipe]") {
    const auto& spec = testing::formatSpec("mediapipe");
    CHECK(spec.sniff("time,left_shoulder_x,left_wrist_x,left_wrist_visibility\n0,1,2,3\n"));
    CHECK(spec.sniff("15_x,15_y,15_z\n"));
    CHECK(spec.sniff("{\"worldLandmarks\": []}"));
    CHECK(spec.sniff("[{\"pose_world_landmarks\": []}]"));
    CHECK_FALSE(spec.sniff("time,left_shoulder_x,left_hand_x\n"));
    CHECK_FALSE(spec.sniff("{\"time\": 0, \"left_shoulder\": [1, 2, 3]}"));
    CHECK_FALSE(testing::formatSpec("skeleton-csv").sniff("time,left_shoulder_x,left_wrist_x\n"));
    CHECK(testing::formatSpec("skeleton-csv").sniff("time,left_shoulder_x,left_hand_x\n"));
}

TEST_CASE("mediapipe: bad input is a DataError naming the quantity", "[mediapipe]") {
    const Capture c = makeCapture(17, 1);
    SECTION("image landmarks only") {
        const auto e = errorOf("{\"landmarks\": [[]]}\n");
        CHECK(e.quantity == "frame 0 landmarks");
        CHECK(e.bound == "obc needs the world landmarks (metres)");
    }
    SECTION("32 landmarks") {
        json lm = landmarkJson(c.landmarks[0]);
        lm.erase(lm.begin());
        const auto e = errorOf(json{{"worldLandmarks", lm}}.dump());
        CHECK(e.value == "32 landmarks");
        CHECK(e.line == 1);
    }
    SECTION("a coordinate that is text") {
        json lm = landmarkJson(c.landmarks[0]);
        lm[13]["y"] = "up";
        const auto e = errorOf("\n" + json{{"worldLandmarks", lm}}.dump());
        CHECK(e.quantity == "frame 0 landmark 13 y");
        CHECK(e.line == 2);
    }
    SECTION("timestamp_ms missing after the first frame") {
        const std::string text = json{{"timestamp_ms", 0}, {"worldLandmarks", landmarkJson(c.landmarks[0])}}.dump() +
                                 "\n" + json{{"worldLandmarks", landmarkJson(c.landmarks[0])}}.dump() + "\n";
        const auto e = errorOf(text);
        CHECK(e.quantity == "frame 1 timestamp_ms");
        CHECK(e.line == 2);
    }
    SECTION("a CSV without the right wrist") {
        const auto e = errorOf("left_shoulder_x,left_shoulder_y,left_shoulder_z,left_wrist_x\n");
        CHECK(e.quantity == "column");
        CHECK(e.value.find("right_shoulder_x") == 0);
    }
    SECTION("a CSV row of the wrong width") {
        std::string text = csv(c, false, "time");
        text += "1,2\n";
        const auto e = errorOf(text);
        CHECK(e.line == 3);
        CHECK(e.value == "2 fields");
    }
    SECTION("a CSV field that is not a number") {
        std::string text = csv(c, true, "time");
        text.replace(text.rfind("0.9"), 3, "abc");
        const auto e = errorOf(text);
        CHECK(e.quantity == "column 'right_foot_index_visibility'");
    }
}

namespace {
/// MediaPipe's normalized image landmarks of a pose as `results.pose_landmarks` lists them:
/// x and y fractions of the image, z of about the same scale.
json imageLandmarks(double shift) {
    json a = json::array();
    for (int i = 0; i < 33; ++i)
        a.push_back({{"x", 0.3 + 0.01 * i + shift}, {"y", 0.2 + 0.02 * i}, {"z", -0.1 + 0.005 * i},
                     {"visibility", 0.9}});
    return a;
}
}  // namespace

TEST_CASE("mediapipe: a bare array of image landmarks is named for what it is", "[mediapipe]") {
    const std::string text = json::array({imageLandmarks(0.0), imageLandmarks(0.01)}).dump();
    const auto e = errorOf(text);
    CHECK(e.quantity == "frame 0");
    CHECK(e.bound == "must be a JSON object");
    CHECK_THAT(e.hint, Catch::StartsWith("an array of 33 landmarks {x, y, z, visibility} with x and y "
                                         "in [0, 1] looks like MediaPipe Pose's normalized image "
                                         "landmarks"));
    CHECK_THAT(e.hint, Catch::Contains("obc needs its world landmarks (pose_world_landmarks, metres)"));
    // world landmarks without their frame object: metres about the hips, some negative
    const Capture c = makeCapture(18, 1);
    const auto w = errorOf(json::array({landmarkJson(c.landmarks[0])}).dump());
    CHECK_THAT(w.hint, Catch::StartsWith("an array of 33 landmarks {x, y, z, visibility} looks like "
                                         "MediaPipe Pose landmarks without their frame"));
    // anything else keeps the general hint
    CHECK(errorOf("[[1, 2, 3]]").hint ==
          "a MediaPipe frame is an object with worldLandmarks or pose_world_landmarks");
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string mediapipeSample() {
    std::string lm;
    for (int j = 0; j < 33; ++j)
        lm += std::string(j ? "," : "") + "{\"x\":" + std::to_string(0.01 * j) + ",\"y\":-0.3,\"z\":0.1,\"visibility\":0.9}";
    return "{\"timestamp_ms\":0,\"worldLandmarks\":[" + lm + "]}\n";
}

}  // namespace
OBC_FORMAT_SAMPLE("mediapipe", mediapipeSample);
