// kinectron-json reader: Kinectron Kinect v2 body recordings (a JSON array of body frames).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;
using nlohmann::json;

namespace {

const testing::FormatUnderTest reader{"kinectron-json", "<kinectron test>"};

using testing::Read;

Vec3 kinect(double base, int j) { return Vec3(base + 0.01 * j, 0.1 + 0.02 * j, 2.3 + 0.001 * j); }
Vec3 expected(double base, int j) {
    const Vec3 k = kinect(base, j);
    return Vec3(k.z(), k.x(), k.y());
}

json body(const std::string& id, double ms, double base) {
    json joints = json::array();
    for (int j = 0; j < 25; ++j) {
        const Vec3 k = kinect(base, j);
        joints.push_back({{"depthX", 0.48}, {"depthY", 0.66}, {"colorX", 0.5}, {"colorY", 0.69},
                          {"cameraX", k.x()}, {"cameraY", k.y()}, {"cameraZ", k.z()},
                          {"orientationX", 0.0}, {"orientationY", 0.99}, {"orientationZ", 0.13},
                          {"orientationW", 0.04}});
    }
    return {{"bodyIndex", 0},      {"tracked", true},        {"trackingId", id},
            {"leftHandState", 1},  {"rightHandState", 1},    {"joints", joints},
            {"record_startime", 1518026639637LL}, {"record_timestamp", ms}};
}

using testing::at;

using testing::deg;

}  // namespace

TEST_CASE("kinectron-json maps the joints and axes, and times from record_timestamp",
          "[kinectron-json]") {
    const std::string id = "72057594037928243";
    const json doc = json::array({body(id, 11, 0.2), body(id, 178, 0.2), body(id, 212.5, 0.2)});
    const Read r = reader.read(doc.dump());
    REQUIRE(r.frames.size() == 3);
    CHECK(r.frames[0].time_s == 0.011);
    CHECK(r.frames[1].time_s == 0.178);
    CHECK(r.frames[2].time_s == 0.2125);
    const Frame& f = r.frames[1];
    CHECK(f.line == 1);
    CHECK(f.present == kAllJointMask);
    CHECK(at(f, Joint::head) == expected(0.2, 3));
    CHECK(at(f, Joint::neck) == expected(0.2, 20));
    CHECK(at(f, Joint::torso) == expected(0.2, 1));
    CHECK(at(f, Joint::left_shoulder) == expected(0.2, 4));
    CHECK(at(f, Joint::left_elbow) == expected(0.2, 5));
    CHECK(at(f, Joint::left_hand) == expected(0.2, 6));
    CHECK(at(f, Joint::right_shoulder) == expected(0.2, 8));
    CHECK(at(f, Joint::right_elbow) == expected(0.2, 9));
    CHECK(at(f, Joint::right_hand) == expected(0.2, 10));
    CHECK(at(f, Joint::left_foot) == expected(0.2, 14));
    CHECK(at(f, Joint::right_foot) == expected(0.2, 18));
    CHECK(r.info.format == "kinectron-json");
    CHECK(r.info.body.find(id + " (tracked longest, in 3 frames)") == 0);
    CHECK(r.info.units.find("record_timestamp") != std::string::npos);

    ReaderOptions o;
    o.hand_joint = true;
    const Read h = reader.read(doc.dump(2), o);  // pretty-printed: one frame per several lines
    REQUIRE(h.frames.size() == 3);
    CHECK(h.frames[1].line > 100);
    CHECK(at(h.frames[1], Joint::left_hand) == expected(0.2, 7));
    CHECK(at(h.frames[1], Joint::right_hand) == expected(0.2, 11));
}

TEST_CASE("kinectron-json: several people, --body, untracked and backward frames",
          "[kinectron-json]") {
    json doc = json::array({body("7", 0, 0.1), body("8", 0, 0.5), body("8", 33, 0.5),
                            body("7", 33, 0.1), body("8", 66, 0.5), body("8", 50, 0.5)});
    SECTION("the one tracked longest") {
        const Read r = reader.read(doc.dump());
        CHECK(r.info.body.find("8 (tracked longest, in 4 frames); also present: 7 (2)") == 0);
        REQUIRE(r.frames.size() == 3);  // the last one goes back in time
        CHECK(at(r.frames[0], Joint::head) == expected(0.5, 3));
        CHECK(r.frames[2].time_s == 0.066);
        CHECK(r.info.skipped.at("record_timestamp lower than the frame before") == 1);
    }
    SECTION("--body") {
        ReaderOptions o;
        o.body = "7";
        const Read r = reader.read(doc.dump(), o);
        REQUIRE(r.frames.size() == 2);
        CHECK(at(r.frames[1], Joint::head) == expected(0.1, 3));
        CHECK(r.frames[1].time_s == 0.033);
    }
    SECTION("tracked: false") {
        doc[2]["tracked"] = false;
        const Read r = reader.read(doc.dump());
        CHECK(r.info.body.find("8 (tracked longest, in 3 frames)") == 0);
        CHECK(r.info.skipped.at("body not tracked (tracked: false)") == 1);
        CHECK(r.frames.size() == 2);
    }
    SECTION("a numeric trackingId") {
        for (auto& b : doc) b["trackingId"] = std::stoll(b["trackingId"].get<std::string>());
        ReaderOptions o;
        o.body = "7";
        CHECK(reader.read(doc.dump(), o).frames.size() == 2);
    }
}

TEST_CASE("kinectron-json rejects malformed frames", "[kinectron-json]") {
    const json good = json::array({body("1", 0, 0.1), body("1", 33, 0.1)});
    SECTION("24 joints") {
        json d = good;
        d[1]["joints"].erase(d[1]["joints"].begin());
        const auto e = reader.error(d.dump());
        CHECK(e.quantity == "frame 1 joints");
        CHECK(e.value == "24 entries");
    }
    SECTION("no record_timestamp") {
        json d = good;
        d[0].erase("record_timestamp");
        const auto e = reader.error(d.dump());
        CHECK(e.quantity == "frame 0 record_timestamp");
        CHECK(e.value == "missing");
    }
    SECTION("a coordinate that is a string") {
        json d = good;
        d[1]["joints"][4]["cameraY"] = "0.5";
        const auto e = reader.error(d.dump());
        CHECK(e.quantity == "frame 1 joint 4 cameraY");
    }
    SECTION("a missing coordinate") {
        json d = good;
        d[0]["joints"][2].erase("cameraZ");
        const auto e = reader.error(d.dump());
        CHECK(e.quantity == "frame 0 joint 2 cameraZ");
    }
    SECTION("a frame that is not an object") {
        const auto e = reader.error("[" + good[0].dump() + ", [5]]");
        CHECK(e.quantity == "frame 1");
    }
    SECTION("invalid JSON inside a frame, with its line") {
        std::string t = good.dump(1);
        const std::size_t p = t.find("\"cameraZ\"", t.find("record_timestamp"));
        t.replace(p + 10, 1, "-x");
        const auto e = reader.error(t);
        std::int64_t line = 1;
        for (std::size_t i = 0; i < p; ++i) line += t[i] == '\n';
        CHECK(e.line == line);
        CHECK(e.quantity == "frame 1 JSON");
    }
    SECTION("a number beyond the range of a double") {
        std::string t = good.dump();
        const std::size_t p = t.rfind("\"cameraX\":") + 10;
        t.replace(p, t.find(',', p) - p, "1e999");
        const auto e = reader.error(t);
        CHECK(e.quantity == "frame 1 JSON");
        CHECK(e.bound.find("number overflow") != std::string::npos);
    }
    SECTION("cut off") {
        const std::string t = good.dump();
        const auto e = reader.error(t.substr(0, t.size() - 40));
        CHECK(e.bound.find("ends") != std::string::npos);
    }
}

TEST_CASE("kinectron-json sniffs arrays of frames with cameraX joints", "[kinectron-json]") {
    const auto& spec = reader.spec();
    const std::string t = json::array({body("1", 0, 0.1)}).dump();
    CHECK(spec.sniff(t));
    CHECK(spec.sniff(t.substr(0, 2000)));
    CHECK_FALSE(spec.sniff("{\"frames\": [{\"timestamp_usec\": 1, \"bodies\": []}]}"));
    CHECK_FALSE(spec.sniff("[{\"t\": 0, \"head\": [1, 2, 3]}]"));
    CHECK(spec.extensions == std::vector<std::string>{"json"});
}

TEST_CASE("kinectron-json: a skeleton made from NAO angles gives those angles back",
          "[kinectron-json]") {
    JointVector q;
    q << -1.0, 0.8, 1.5, -0.2, 1.6, -0.05, -1.9, 1.4;
    const Frame c = skeletonFromAngles(q, 0.6);
    json b = body("1", 0, 0.0);
    auto put = [&](int k, Joint j) {
        const Vec3& p = c.joints[static_cast<std::size_t>(j)];
        b["joints"][k]["cameraX"] = p.y();
        b["joints"][k]["cameraY"] = p.z();
        b["joints"][k]["cameraZ"] = p.x();
    };
    put(4, Joint::left_shoulder);
    put(5, Joint::left_elbow);
    put(6, Joint::left_hand);
    put(8, Joint::right_shoulder);
    put(9, Joint::right_elbow);
    put(10, Joint::right_hand);
    const Read r = reader.read(json::array({b}).dump());
    REQUIRE(r.frames.size() == 1);
    IkState s;
    REQUIRE(checkArmGeometry(r.frames[0]) == FrameDefect::none);
    const JointVector back = armAngles(r.frames[0], s);
    for (int i = 0; i < 8; ++i) CHECK(back(i) == Approx(q(i)).margin(1e-12));
}

namespace {

std::string realFile() {
    return std::string(OBC_REAL_DATA_DIR) + "/kinectron_kinect2_json/recorded_skeleton.json";
}

struct Stats {
    int n = 0;
    double sum[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    double max_pitch = -1e9, min_pitch = 1e9;  // over both arms
    double mean(int j) const { return n > 0 ? sum[j] / n : 0.0; }
};

}  // namespace

TEST_CASE("kinectron-json reads the real Kinectron recording", "[kinectron-json][real]") {
    if (!std::filesystem::exists(realFile())) {
        WARN("skipped: no real recording at " << realFile());
        return;
    }
    auto in = InputFile::open(realFile());
    CHECK(reader.spec().sniff(in->peek(64 * 1024)));
    const Read r = reader.read(*in, {});
    REQUIRE(r.frames.size() == 286);
    CHECK(r.frames.front().time_s == 0.011);
    CHECK(r.frames.back().time_s == 9.611);
    CHECK(r.info.body.find("72057594037928243") == 0);
    // the person faces the camera about 2.3 m away; left shoulder at Kinect x ~ -0.20
    CHECK(at(r.frames[0], Joint::left_shoulder).y() == Approx(-0.20).margin(0.05));
    CHECK(at(r.frames[0], Joint::torso).x() == Approx(2.3).margin(0.2));

    auto window = [&](double t0, double t1) {
        Stats s;
        IkState st;
        for (const Frame& f : r.frames) {
            if (checkArmGeometry(f) != FrameDefect::none) continue;
            const JointVector q = armAngles(f, st);
            if (f.time_s < t0 || f.time_s > t1) continue;
            ++s.n;
            for (int j = 0; j < 8; ++j) s.sum[j] += deg(q(j));
            s.max_pitch = std::max({s.max_pitch, deg(q(0)), deg(q(4))});
            s.min_pitch = std::min({s.min_pitch, deg(q(0)), deg(q(4))});
        }
        return s;
    };
    {
        const Stats s = window(0.0, 0.4);  // arms hang down
        INFO("0-0.4 s: ShoulderPitch " << s.min_pitch << ".." << s.max_pitch << " deg");
        REQUIRE(s.n >= 8);
        CHECK(s.min_pitch > 90.0 - 35.0);
        CHECK(s.max_pitch < 90.0 + 35.0);
    }
    {
        const Stats s = window(7.3, 7.6);  // both hands above the head
        INFO("7.3-7.6 s: ShoulderPitch " << s.min_pitch << ".." << s.max_pitch << " deg");
        REQUIRE(s.n >= 8);
        CHECK(s.max_pitch < -45.0);
    }
    {
        const Stats s = window(3.1, 3.4);  // T-pose: both arms out sideways
        INFO("3.1-3.4 s: mean ShoulderRoll L " << s.mean(1) << ", R " << s.mean(5) << " deg");
        CHECK(s.mean(1) > 60.0);
        CHECK(s.mean(5) < -60.0);
    }
    {
        const Stats s = window(4.4, 4.7);  // the left arm out
        INFO("4.4-4.7 s: mean ShoulderRoll L " << s.mean(1) << ", R " << s.mean(5) << " deg");
        CHECK(s.mean(1) > 55.0);
        CHECK(s.mean(1) > std::abs(s.mean(5)) + 10.0);
    }
    {
        const Stats s = window(5.4, 5.7);  // the right arm out
        INFO("5.4-5.7 s: mean ShoulderRoll L " << s.mean(1) << ", R " << s.mean(5) << " deg");
        CHECK(s.mean(5) < -55.0);
        CHECK(std::abs(s.mean(5)) > s.mean(1) + 10.0);
    }
    {
        const Stats s = window(9.0, 9.7);  // arms back down by the sides
        INFO("9.0-9.7 s: ShoulderPitch " << s.min_pitch << ".." << s.max_pitch << " deg");
        CHECK(s.min_pitch > 90.0 - 35.0);
        CHECK(s.max_pitch < 90.0 + 35.0);
    }
}

TEST_CASE("kinectron-json: a key given twice in a frame is a data error", "[kinectron-json]") {
    const std::string id = "72057594037928243";
    std::string t = json::array({body(id, 11, 0.2), body(id, 50, 0.2)}).dump();
    const std::string key = "\"record_timestamp\":50";
    const std::size_t at = t.find(key);
    REQUIRE(at != std::string::npos);
    t.insert(at, "\"record_timestamp\":40,");
    const DataErrorInfo e = reader.error(t);
    CHECK(e.file == "<kinectron test>");
    CHECK(e.quantity == "key 'record_timestamp'");
    CHECK(e.value == "given twice in one object");
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string kinectronSample() {
    std::string joints;
    for (int j = 0; j < 25; ++j)
        joints += std::string(j ? "," : "") + "{\"cameraX\":0." + std::to_string(10 + j) +
                  ",\"cameraY\":0.2,\"cameraZ\":2.2}";
    return "[{\"bodyIndex\":0,\"tracked\":true,\"trackingId\":\"1\",\"joints\":[" + joints +
           "],\"record_startime\":1518026639637,\"record_timestamp\":11}]";
}

}  // namespace
OBC_FORMAT_SAMPLE("kinectron-json", kinectronSample);
