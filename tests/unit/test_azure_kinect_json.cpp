// azure-kinect-json reader: Azure Kinect Body Tracking offline_processor JSON.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const testing::FormatUnderTest reader{"azure-kinect-json", "<azure test>"};

using testing::Read;

std::vector<std::string> jointNames(const char* navel) {
    return {"PELVIS",        navel,            "SPINE_CHEST",    "NECK",        "CLAVICLE_LEFT",
            "SHOULDER_LEFT", "ELBOW_LEFT",     "WRIST_LEFT",     "HAND_LEFT",   "HANDTIP_LEFT",
            "THUMB_LEFT",    "CLAVICLE_RIGHT", "SHOULDER_RIGHT", "ELBOW_RIGHT", "WRIST_RIGHT",
            "HAND_RIGHT",    "HANDTIP_RIGHT",  "THUMB_RIGHT",    "HIP_LEFT",    "KNEE_LEFT",
            "ANKLE_LEFT",    "FOOT_LEFT",      "HIP_RIGHT",      "KNEE_RIGHT",  "ANKLE_RIGHT",
            "FOOT_RIGHT",    "HEAD",           "NOSE",           "EYE_LEFT",    "EAR_LEFT",
            "EYE_RIGHT",     "EAR_RIGHT"};
}

/// Joint k of a body at (base + 10 k, -300 + 20 k, 2000 + k) mm in Azure camera axes.
Vec3 azure(double base, int k) { return Vec3(base + 10.0 * k, -300.0 + 20.0 * k, 2000.0 + k); }
Vec3 expected(double base, int k) {
    const Vec3 a = azure(base, k);
    return Vec3(a.z() / 1000.0, -a.x() / 1000.0, -a.y() / 1000.0);
}

json body(long long id, double base, int joints = 32) {
    json pos = json::array(), ori = json::array();
    for (int k = 0; k < joints; ++k) {
        const Vec3 a = azure(base, k);
        pos.push_back({a.x(), a.y(), a.z()});
        ori.push_back({1.0, 0.0, 0.0, 0.0});
    }
    return {{"body_id", id}, {"joint_positions", pos}, {"joint_orientations", ori}};
}

json frame(long long usec, std::vector<json> bodies) {
    return {{"frame_id", 0},
            {"num_bodies", bodies.size()},
            {"timestamp_usec", usec},
            {"bodies", bodies}};
}

/// As the offline_processor writes it (nlohmann's sorted keys: frames before joint_names).
std::string document(const std::vector<json>& frames, const char* navel = "SPINE_NAVAL") {
    json d;
    d["k4abt_sdk_version"] = "1.1.2";
    d["source_file"] = "capture.mkv";
    d["start_offset_usec"] = 0;
    d["bone_list"] = json::array({json::array({"SPINE_CHEST", "SPINE_NAVAL"})});
    d["frames"] = frames;
    d["joint_names"] = jointNames(navel);
    return d.dump(4);
}

/// Warnings other than the note that an in-memory input was copied to be read twice.
std::vector<std::string> warningsOf(const ReaderInfo& info) {
    std::vector<std::string> w;
    for (const auto& s : info.warnings)
        if (s.find("temporary file") == std::string::npos) w.push_back(s);
    return w;
}

using testing::at;

void checkMapped(const Frame& f, double base, bool hand = false) {
    CHECK(f.present == kAllJointMask);
    CHECK(at(f, Joint::head) == expected(base, 26));
    CHECK(at(f, Joint::neck) == expected(base, 3));
    CHECK(at(f, Joint::torso) == expected(base, 1));  // SPINE_NAVEL / SPINE_NAVAL
    CHECK(at(f, Joint::left_shoulder) == expected(base, 5));
    CHECK(at(f, Joint::left_elbow) == expected(base, 6));
    CHECK(at(f, Joint::left_hand) == expected(base, hand ? 8 : 7));
    CHECK(at(f, Joint::right_shoulder) == expected(base, 12));
    CHECK(at(f, Joint::right_elbow) == expected(base, 13));
    CHECK(at(f, Joint::right_hand) == expected(base, hand ? 15 : 14));
    CHECK(at(f, Joint::left_hip) == expected(base, 18));
    CHECK(at(f, Joint::left_knee) == expected(base, 19));
    CHECK(at(f, Joint::left_foot) == expected(base, 20));
    CHECK(at(f, Joint::right_hip) == expected(base, 22));
    CHECK(at(f, Joint::right_knee) == expected(base, 23));
    CHECK(at(f, Joint::right_foot) == expected(base, 24));
}

}  // namespace

TEST_CASE("azure-kinect-json converts millimetres and camera axes with names after the frames",
          "[azure-kinect-json]") {
    const std::string text = document({frame(233366, {body(1, -100.0)}),
                                       frame(266733, {body(1, -100.0)})});
    const Read r = reader.read(text);
    REQUIRE(r.frames.size() == 2);
    CHECK(r.frames[0].time_s == 0.233366);
    CHECK(r.frames[1].time_s == 0.266733);
    checkMapped(r.frames[1], -100.0);
    // a point by hand: x right, y down, z forward [mm] -> (depth, left of camera, up) [m]
    CHECK(at(r.frames[0], Joint::neck).isApprox(Vec3(2.003, 0.07, 0.24), 1e-15));
    CHECK(r.info.format == "azure-kinect-json");
    CHECK(r.info.axes.find("(z,-x,-y)") != std::string::npos);
    CHECK(r.info.body.find("1 (tracked longest, in 2 frames)") == 0);
    REQUIRE(r.info.joint_map.size() == 15);
    CHECK(r.info.joint_map[2].second == "SPINE_NAVAL (index 1)");
    CHECK(r.info.joint_map[5].second == "WRIST_LEFT (index 7)");
    CHECK(r.info.joint_map[11].second == "ANKLE_LEFT (index 20)");
    CHECK(warningsOf(r.info).empty());
}

TEST_CASE("azure-kinect-json: SPINE_NAVEL, names before the frames, --hand-joint hand",
          "[azure-kinect-json]") {
    ordered_json d;
    d["joint_names"] = jointNames("SPINE_NAVEL");
    d["frames"] = json::array({frame(1000, {body(3, 50.0)})});
    ReaderOptions o;
    o.hand_joint = true;
    const Read r = reader.read(d.dump(), o);
    REQUIRE(r.frames.size() == 1);
    checkMapped(r.frames[0], 50.0, true);
    CHECK(r.info.joint_map[2].second == "SPINE_NAVEL (index 1)");
    CHECK(r.info.joint_map[8].second == "HAND_RIGHT (index 15)");
}

TEST_CASE("azure-kinect-json: the body tracked longest, --body, gaps", "[azure-kinect-json]") {
    const std::string text =
        document({frame(0, {body(1, 0.0)}), frame(33333, {body(2, 500.0), body(1, 0.0)}),
                  frame(66666, {}), frame(100000, {body(2, 500.0)}),
                  frame(133333, {body(2, 500.0)})});
    SECTION("default") {
        const Read r = reader.read(text);
        CHECK(r.info.body.find("2 (tracked longest, in 3 frames); also present: 1 (2)") == 0);
        REQUIRE(r.frames.size() == 5);
        CHECK(r.frames[0].present == 0);  // body 2 absent: a gap, not invented data
        CHECK(r.frames[0].time_s == 0.0);
        checkMapped(r.frames[1], 500.0);
        CHECK(r.frames[2].present == 0);
        checkMapped(r.frames[4], 500.0);
        bool warned = false;
        for (const auto& w : r.info.warnings) warned |= w.find("2 frames without body 2") == 0;
        CHECK(warned);
    }
    SECTION("--body 1") {
        ReaderOptions o;
        o.body = "1";
        const Read r = reader.read(text, o);
        REQUIRE(r.frames.size() == 5);
        checkMapped(r.frames[0], 0.0);
        checkMapped(r.frames[1], 0.0);
        CHECK(r.frames[3].present == 0);
    }
    SECTION("--body that is not there") {
        ReaderOptions o;
        o.body = "9";
        const auto e = reader.error(text, o);
        CHECK(e.quantity == "--body");
        CHECK(e.hint == "the ids are 1, 2");
    }
}

TEST_CASE("azure-kinect-json: no joint_names means the SDK order", "[azure-kinect-json]") {
    json d;
    d["frames"] = json::array({frame(5, {body(1, 0.0)})});
    const Read r = reader.read(d.dump());
    REQUIRE(r.frames.size() == 1);
    checkMapped(r.frames[0], 0.0);
    const auto w = warningsOf(r.info);
    REQUIRE(w.size() == 1);
    CHECK(w[0].find("joint order is assumed") != std::string::npos);
}

TEST_CASE("azure-kinect-json: timestamps that go back are skipped", "[azure-kinect-json]") {
    const Read r = reader.read(document({frame(100, {body(1, 0.0)}), frame(50, {body(1, 0.0)}),
                                      frame(200, {body(1, 0.0)})}));
    REQUIRE(r.frames.size() == 2);
    CHECK(r.frames[1].time_s == 0.0002);
    CHECK(r.info.skipped.at("timestamp_usec lower than the frame before") == 1);
}

TEST_CASE("azure-kinect-json rejects malformed documents", "[azure-kinect-json]") {
    SECTION("31 joints against 32 names") {
        const auto e = reader.error(document({frame(0, {body(1, 0.0, 31)})}));
        CHECK(e.quantity == "joint_names");
        CHECK(e.value == "32 names");
        CHECK(e.bound == "the bodies have 31 joint_positions each");
    }
    SECTION("bodies with different joint counts") {
        json d;
        d["frames"] = json::array({frame(0, {body(1, 0.0, 32)}), frame(1, {body(1, 0.0, 30)})});
        const auto e = reader.error(d.dump());
        CHECK(e.quantity == "frame 1 body 0 joint_positions");
        CHECK(e.value == "30 joints");
    }
    SECTION("a float body id") {
        json f = frame(0, {body(1, 0.0)});
        f["bodies"][0]["body_id"] = 1.5;
        const auto e = reader.error(document({f}));
        CHECK(e.quantity == "frame 0 body 0 body_id");
        CHECK(e.bound == "must be an integer or a string");
    }
    SECTION("a joint with two coordinates") {
        json f = frame(0, {body(1, 0.0)});
        f["bodies"][0]["joint_positions"][6] = json::array({1.0, 2.0});
        const auto e = reader.error(document({f}));
        CHECK(e.quantity == "frame 0 body 0 joint 6");
    }
    SECTION("a coordinate that is text") {
        json f = frame(0, {body(1, 0.0)});
        f["bodies"][0]["joint_positions"][6][2] = "z";
        const auto e = reader.error(document({f}));
        CHECK(e.quantity == "frame 0 body 0 joint 6 z");
    }
    SECTION("no timestamp") {
        json f = frame(0, {body(1, 0.0)});
        f.erase("timestamp_usec");
        const auto e = reader.error(document({f}));
        CHECK(e.quantity == "frame 0 timestamp_usec");
    }
    SECTION("joint_names that are not strings") {
        json d;
        d["frames"] = json::array({frame(0, {body(1, 0.0)})});
        d["joint_names"] = json::array({1, 2});
        const auto e = reader.error(d.dump());
        CHECK(e.quantity == "joint_names entry");
    }
    SECTION("bad JSON in a frame, with its line") {
        std::string t = document({frame(0, {body(1, 0.0)}), frame(1, {body(1, 0.0)})});
        const std::size_t p = t.rfind("\"timestamp_usec\": 1");
        t.replace(p + 18, 1, "1,,");
        std::int64_t line = 1;
        for (std::size_t i = 0; i < p; ++i) line += t[i] == '\n';
        const auto e = reader.error(t);
        CHECK(e.line == line);
        CHECK(e.quantity == "frame 1 JSON");
    }
}

TEST_CASE("azure-kinect-json sniffs its keys", "[azure-kinect-json]") {
    const auto& spec = reader.spec();
    CHECK(spec.sniff(document({frame(0, {body(1, 0.0)})})));
    CHECK(spec.sniff(document({frame(0, {body(1, 0.0)})}).substr(0, 300)));
    CHECK_FALSE(spec.sniff("[{\"joints\": [{\"cameraX\": 1}]}]"));
    CHECK_FALSE(spec.sniff("{\"frames\": [{\"t\": 0, \"head\": [1, 2, 3]}]}"));
    CHECK(spec.extensions == std::vector<std::string>{"json"});
}

TEST_CASE("azure-kinect-json: a skeleton made from NAO angles gives those angles back",
          "[azure-kinect-json]") {
    JointVector q;
    q << 0.9, 1.0, -1.2, -0.6, 0.1, -0.7, 0.4, 0.9;
    const Frame c = skeletonFromAngles(q, -0.8);
    json b = body(1, 0.0);
    auto put = [&](int k, Joint j) {  // canonical [m] -> Azure camera [mm]
        const Vec3& p = c.joints[static_cast<std::size_t>(j)];
        b["joint_positions"][k] = json::array({-p.y() * 1000.0, -p.z() * 1000.0, p.x() * 1000.0});
    };
    put(5, Joint::left_shoulder);
    put(6, Joint::left_elbow);
    put(7, Joint::left_hand);
    put(12, Joint::right_shoulder);
    put(13, Joint::right_elbow);
    put(14, Joint::right_hand);
    const Read r = reader.read(document({frame(0, {b})}));
    REQUIRE(r.frames.size() == 1);
    IkState s;
    REQUIRE(checkArmGeometry(r.frames[0]) == FrameDefect::none);
    const JointVector back = armAngles(r.frames[0], s);
    for (int i = 0; i < 8; ++i) CHECK(back(i) == Approx(q(i)).margin(1e-9));
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string azureSample() {
    std::string pos;
    for (int j = 0; j < 32; ++j) pos += std::string(j ? "," : "") + "[" + std::to_string(j) + ",-300,2000]";
    return "{\"frames\":[{\"bodies\":[{\"body_id\":1,\"joint_positions\":[" + pos +
           "]}],\"frame_id\":0,\"num_bodies\":1,\"timestamp_usec\":233366}]}";
}

}  // namespace
OBC_FORMAT_SAMPLE("azure-kinect-json", azureSample);
