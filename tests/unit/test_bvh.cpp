// bvh reader: BVH files written here from known NAO angles (a hierarchy whose joint rotations
// put the segments where skeletonFromAngles puts them) in several channel orders, both naming
// dialects, prefixes, tabs and CRLF, read back to 1e-9.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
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

const testing::FormatUnderTest kFormat{"bvh", "test.bvh"};

const FormatSpec& bvhSpec() { return kFormat.spec(); }
Read readText(const std::string& text, ReaderOptions o = {}) { return kFormat.read(text, o); }
DataErrorInfo errorOf(const std::string& text, ReaderOptions o = {}) { return kFormat.error(text, o); }

// ---- a BVH writer ----

struct Spec {
    bool biovision = false;
    std::string prefix;      // "mixamorig:" ...
    bool crlf = false;
    bool tabs = false;       // tabs for indentation and between values
    bool all_positions = false;  // every joint has position channels (the offset's values)
    int up = 1;              // 1: Y up (BVH's default); 2: Z up (read with --up +z)
    bool backwards = false;  // at rest the character faces -z (the first frame still faces the camera)
    std::uint64_t seed = 1;  // the channel orders
};

struct TestJoint {
    std::string name;
    int parent;
    Vec3 body;        // rest position in the NAO body frame (x forward, y left, z up) [m]
    int role;         // 0 rigid torso, 1 shoulder, 2 elbow, 3 wrist
    int side;         // 0 left, 1 right
    std::vector<std::string> channels;
};

const char* const kOrders[6][3] = {{"X", "Y", "Z"}, {"X", "Z", "Y"}, {"Y", "X", "Z"},
                                   {"Y", "Z", "X"}, {"Z", "X", "Y"}, {"Z", "Y", "X"}};

std::vector<TestJoint> hierarchy(const Spec& s) {
    std::vector<TestJoint> j;
    auto add = [&](const std::string& name, int parent, Vec3 body, int role = 0, int side = 0) {
        j.push_back({s.prefix + name, parent, body, role, side, {}});
        return static_cast<int>(j.size() - 1);
    };
    const double half = 0.18;
    const int hips = add("Hips", -1, Vec3(0, 0, -0.5));
    int chest;
    if (s.biovision) {
        const int ab = add("Ab", hips, Vec3(0, 0, -0.4));
        chest = add("Chest", ab, Vec3(0, 0, -0.25));
    } else {
        const int spine = add("Spine", hips, Vec3(0, 0, -0.25));
        chest = add("Spine1", spine, Vec3(0, 0, -0.1));
    }
    const int neck = add("Neck", chest, Vec3(0, 0, 0.05));
    add("Head", neck, Vec3(0, 0, 0.30));
    for (int side = 0; side < 2; ++side) {
        const std::string S = side == 0 ? "Left" : "Right";
        const double y = side == 0 ? 1.0 : -1.0;
        const int clav = add(S + (s.biovision ? "Collar" : "Shoulder"), chest, Vec3(0, 0.05 * y, 0));
        const int sh = add(S + (s.biovision ? "Shoulder" : "Arm"), clav, Vec3(0, half * y, 0), 1, side);
        const int el = add(S + (s.biovision ? "Elbow" : "ForeArm"), sh, Vec3(0, (half + 0.28) * y, 0), 2, side);
        add(S + (s.biovision ? "Wrist" : "Hand"), el, Vec3(0, (half + 0.54) * y, 0), 3, side);
    }
    for (int side = 0; side < 2; ++side) {
        const std::string S = side == 0 ? "Left" : "Right";
        const double y = side == 0 ? 0.1 : -0.1;
        const int hip = add(S + (s.biovision ? "Hip" : "UpLeg"), hips, Vec3(0, y, -0.5));
        const int knee = add(S + (s.biovision ? "Knee" : "Leg"), hip, Vec3(0, y, -0.95));
        add(S + (s.biovision ? "Ankle" : "Foot"), knee, Vec3(0, y, -1.4));
    }
    std::mt19937_64 rng(s.seed);
    for (std::size_t i = 0; i < j.size(); ++i) {
        const auto* order = kOrders[rng() % 6];
        for (int k = 0; k < 3; ++k) j[i].channels.push_back(std::string(order[k]) + "rotation");
        if (i == 0 || s.all_positions) {
            const std::vector<std::string> pos = {"Xposition", "Yposition", "Zposition"};
            const bool first = rng() % 2 == 0;
            j[i].channels.insert(first ? j[i].channels.begin() : j[i].channels.end(), pos.begin(),
                                 pos.end());
        }
    }
    return j;
}

/// Canonical (x depth, y lateral, z up) to the BVH file's axes: the inverse of the rotation the
/// reader documents for a character that faces +z at rest and the camera in the first frame
/// (Y up: canonical = (-z, -x, y); Z up: canonical = (-x, -y, z)).
Mat3 canonicalToFile(int up, bool backwards = false) {
    Mat3 m;
    if (up == 1) m << 0, -1, 0, 0, 0, 1, -1, 0, 0;
    else m << -1, 0, 0, 0, -1, 0, 0, 0, 1;
    if (backwards) m = m * Mat3(Vec3(-1, -1, 1).asDiagonal());  // no half turn to undo
    return m;
}

Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

/// Channel values of one frame: the joints placed as skeletonFromAngles(q, heading, origin).
std::vector<double> frameValues(const std::vector<TestJoint>& js, const Spec& s,
                                const JointVector& q, double heading, const Vec3& origin) {
    const Frame target = skeletonFromAngles(q, heading, origin);
    const Mat3 M = canonicalToFile(s.up, s.backwards);
    const Mat3 D = Vec3(-1, -1, 1).asDiagonal();  // body at rest, facing the camera
    const Mat3 body_turn = rotZ(heading);
    auto restOffset = [&](std::size_t i) -> Vec3 {  // canonical, at rest
        const Vec3 parent = js[i].parent < 0 ? Vec3::Zero() : js[static_cast<std::size_t>(js[i].parent)].body;
        return D * (js[i].body - parent);
    };
    std::vector<Mat3> global(js.size());
    std::vector<Vec3> pos(js.size());
    for (std::size_t i = 0; i < js.size(); ++i) {
        const TestJoint& j = js[i];
        pos[i] = origin + body_turn * D * j.body;
        global[i] = body_turn;
        if (j.role == 1 || j.role == 2) {
            const Joint from = j.side == 0 ? (j.role == 1 ? Joint::left_shoulder : Joint::left_elbow)
                                           : (j.role == 1 ? Joint::right_shoulder : Joint::right_elbow);
            const Joint to = j.side == 0 ? (j.role == 1 ? Joint::left_elbow : Joint::left_hand)
                                         : (j.role == 1 ? Joint::right_elbow : Joint::right_hand);
            const Vec3 rest = restOffset(i + 1);  // the child's rest offset
            const Vec3 want = at(target, to) - at(target, from);
            global[i] = Eigen::Quaterniond::FromTwoVectors(rest, want).toRotationMatrix();
            pos[i] = at(target, from);
        } else if (j.role == 3) {
            pos[i] = at(target, j.side == 0 ? Joint::left_hand : Joint::right_hand);
            global[i] = Eigen::AngleAxisd(0.3 + heading, Vec3(1, 2, 3).normalized()).toRotationMatrix();
        }
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < js.size(); ++i) {
        const TestJoint& j = js[i];
        const Mat3 parent = j.parent < 0 ? Mat3::Identity() : global[static_cast<std::size_t>(j.parent)];
        const Mat3 local = M * (parent.transpose() * global[i]) * M.transpose();
        const Vec3 translation =
            M * (j.parent < 0 ? pos[i] : Vec3(parent.transpose() * (pos[i] - pos[static_cast<std::size_t>(j.parent)])));
        int axes[3] = {0, 1, 2}, n = 0;
        for (const std::string& c : j.channels)
            if (c[1] == 'r') axes[n++] = c[0] - 'X';
        const Vec3 e = local.eulerAngles(axes[0], axes[1], axes[2]);
        n = 0;
        for (const std::string& c : j.channels) {
            if (c[1] == 'r') v.push_back(e(n++) * 180.0 / M_PI);
            else v.push_back(translation(c[0] - 'X'));
        }
    }
    return v;
}

std::string writeBvh(const Spec& s, const std::vector<JointVector>& q, std::vector<double> headings,
                     const std::string& frames_line = "") {
    const auto js = hierarchy(s);
    const Mat3 M = canonicalToFile(s.up, s.backwards);
    const Mat3 D = Vec3(-1, -1, 1).asDiagonal();
    const std::string nl = s.crlf ? "\r\n" : "\n";
    const std::string sep = s.tabs ? "\t" : " ";
    auto indent = [&](std::size_t depth) { return std::string(depth, s.tabs ? '\t' : ' '); };
    std::string out = "HIERARCHY" + nl;
    // Preorder, as the joints are listed (so the channel values follow the same order).
    std::function<void(std::size_t, std::size_t)> emit = [&](std::size_t i, std::size_t d) {
        const TestJoint& j = js[i];
        const Vec3 parent_body =
            j.parent < 0 ? Vec3::Zero() : js[static_cast<std::size_t>(j.parent)].body;
        const Vec3 off = j.parent < 0 ? Vec3::Zero() : Vec3(M * D * (j.body - parent_body));
        out += indent(d) + (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + nl;
        out += indent(d) + "{" + nl + indent(d + 1) + "OFFSET";
        for (int k = 0; k < 3; ++k) {
            out += sep;
            appendNumber(out, off(k));
        }
        out += nl + indent(d + 1) + "CHANNELS" + sep + std::to_string(j.channels.size());
        for (const auto& c : j.channels) out += sep + c;
        out += nl;
        bool leaf = true;
        for (std::size_t k = i + 1; k < js.size(); ++k) {
            if (js[k].parent == static_cast<int>(i)) {
                leaf = false;
                emit(k, d + 1);
            }
        }
        if (leaf)
            out += indent(d + 1) + "End Site" + nl + indent(d + 1) + "{" + nl + indent(d + 2) +
                   "OFFSET" + sep + "0" + sep + "0.1" + sep + "0" + nl + indent(d + 1) + "}" + nl;
        out += indent(d) + "}" + nl;
    };
    emit(0, 0);
    out += "MOTION" + nl;
    out += frames_line.empty() ? "Frames:" + sep + std::to_string(q.size()) : frames_line;
    out += nl + "Frame Time:" + sep + "0.008333333" + nl;
    for (std::size_t f = 0; f < q.size(); ++f) {
        const Vec3 origin(2.5 + 0.1 * static_cast<double>(f), 0.05 * static_cast<double>(f), 1.0);
        const auto v = frameValues(js, s, q[f], headings[f], origin);
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (k) out += sep;
            appendNumber(out, v[k]);
        }
        out += nl;
    }
    return out;
}

void checkRoundTrip(const Spec& s, int frames, ReaderOptions o = {}) {
    std::mt19937_64 rng(s.seed * 7 + 3);
    std::uniform_real_distribution<double> turn(-0.6, 0.6);
    std::vector<JointVector> q;
    std::vector<double> heading;
    for (int f = 0; f < frames; ++f) {
        q.push_back(testing::randomAngles(rng));
        heading.push_back(turn(rng));
    }
    const std::string text = writeBvh(s, q, heading);
    CHECK(bvhSpec().sniff(text));
    const Read r = readText(text, o);
    REQUIRE(r.frames.size() == q.size());
    IkState state;
    for (std::size_t f = 0; f < q.size(); ++f) {
        const Frame& got = r.frames[f];
        CHECK(got.present == kAllJointMask);
        CHECK(got.time_s == Approx(0.008333333 * static_cast<double>(f)).margin(1e-15));
        const Vec3 origin(2.5 + 0.1 * static_cast<double>(f), 0.05 * static_cast<double>(f), 1.0);
        const Frame want = skeletonFromAngles(q[f], heading[f], origin);
        for (int j = 0; j < kNumSkeletonJoints; ++j)
            CHECK((got.joints[static_cast<std::size_t>(j)] - want.joints[static_cast<std::size_t>(j)])
                      .norm() < 1e-9);
        REQUIRE(checkArmGeometry(got) == FrameDefect::none);
        const JointVector back = armAngles(got, state);
        INFO("frame " << f << ": " << back.transpose() << " vs " << q[f].transpose());
        CHECK((back - q[f]).cwiseAbs().maxCoeff() < 1e-9);
    }
    CHECK(r.info.format == "bvh");
    CHECK(r.info.warnings.empty());
}

}  // namespace

TEST_CASE("bvh round-trips NAO angles through the CMU naming, any channel order", "[bvh]") {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        Spec s;
        s.seed = seed;
        INFO("seed " << seed);
        checkRoundTrip(s, 8);
    }
}

TEST_CASE("bvh round-trips through the Biovision naming", "[bvh]") {
    for (std::uint64_t seed = 11; seed <= 14; ++seed) {
        Spec s;
        s.biovision = true;
        s.seed = seed;
        checkRoundTrip(s, 8);
    }
}

TEST_CASE("bvh: prefixes, tabs, CRLF, position channels on every joint, --up +z", "[bvh]") {
    Spec s;
    s.prefix = "mixamorig:";
    s.tabs = true;
    checkRoundTrip(s, 5);
    s.prefix = "Character1:";
    s.crlf = true;
    s.all_positions = true;
    checkRoundTrip(s, 5);
    s.biovision = true;
    s.tabs = false;
    checkRoundTrip(s, 5);
    Spec back;
    back.backwards = true;
    checkRoundTrip(back, 5);
    Spec z;
    z.up = 2;
    z.seed = 5;
    ReaderOptions o;
    o.up = "+z";
    checkRoundTrip(z, 5, o);
}

TEST_CASE("bvh states its dialect, axes, units and joint map", "[bvh]") {
    Spec s;
    s.prefix = "mixamorig:";
    std::mt19937_64 rng(3);
    const std::string text = writeBvh(s, {testing::randomAngles(rng)}, {0.0});
    const Read r = readText(text);
    CHECK(r.info.dialect ==
          "CMU / MotionBuilder / Mixamo naming (LeftShoulder is the clavicle), prefix 'mixamorig:'");
    CHECK(r.info.axes == "+y up: (x,y,z) -> (z,x,y), then a half turn about the vertical so that "
                         "the first frame faces the camera: (x,y,z) -> (-z,-x,y)");
    CHECK(r.info.units.find("unitless") != std::string::npos);
    REQUIRE(r.info.joint_map.size() == 15);
    CHECK(r.info.joint_map[3].first == "left_shoulder");
    CHECK(r.info.joint_map[3].second == "mixamorig:LeftArm");
    CHECK(r.info.joint_map[5].second == "mixamorig:LeftHand");
    Spec b;
    b.biovision = true;
    const Read rb = readText(writeBvh(b, {testing::randomAngles(rng)}, {0.0}));
    CHECK(rb.info.dialect == "Biovision naming (LeftCollar is the clavicle)");
    CHECK(rb.info.joint_map[3].second == "LeftShoulder");
    CHECK(rb.info.joint_map[5].second == "LeftWrist");
    CHECK(rb.info.joint_map[2].second == "Chest");
}

TEST_CASE("bvh: a character that faces the camera in the file is not turned", "[bvh]") {
    Spec s;
    s.backwards = true;
    std::mt19937_64 rng(8);
    const Read r = readText(writeBvh(s, {testing::randomAngles(rng)}, {0.2}));
    CHECK(r.info.axes == "+y up: (x,y,z) -> (z,x,y); the first frame faces the camera");
}

TEST_CASE("bvh: Euler angles apply in the listed order", "[bvh]") {
    // One joint below the root, a child at (1,0,0): with Z 90 then X 90 the child goes to
    // Rz Rx (1,0,0) = (0,1,0); with X 90 then Z 90 to Rx Rz (1,0,0) = (0,0,1).
    auto text = [](const char* channels) {
        return std::string("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 ") + channels +
               "\nJOINT LeftArm\n{\nOFFSET 1 0 0\nCHANNELS 0\nJOINT LeftForeArm\n{\nOFFSET 1 0 "
               "0\nCHANNELS 0\nJOINT LeftHand\n{\nOFFSET 1 0 0\nCHANNELS 0\n}\n}\n}\nJOINT "
               "RightArm\n{\nOFFSET -1 0 0\nCHANNELS 0\nJOINT RightForeArm\n{\nOFFSET -1 0 "
               "0\nCHANNELS 0\nJOINT RightHand\n{\nOFFSET -1 0 0\nCHANNELS 0\n}\n}\n}\n}\nMOTION\n"
               "Frames: 1\nFrame Time: 0.1\n90 90 0\n";
    };
    ReaderOptions o;
    o.up = "+z";  // canonical = (-x, -y, z)
    const Read zx = readText(text("Zrotation Xrotation Yrotation"), o);
    const Read xz = readText(text("Xrotation Zrotation Yrotation"), o);
    CHECK((at(zx.frames[0], Joint::left_shoulder) - Vec3(0, -1, 0)).norm() < 1e-12);
    CHECK((at(xz.frames[0], Joint::left_shoulder) - Vec3(0, 0, 1)).norm() < 1e-12);
    CHECK((at(zx.frames[0], Joint::left_hand) - Vec3(0, -3, 0)).norm() < 1e-12);
}

TEST_CASE("bvh: a Frames: count that disagrees with the lines warns; --rate", "[bvh]") {
    Spec s;
    std::mt19937_64 rng(9);
    const std::vector<JointVector> q = {testing::randomAngles(rng), testing::randomAngles(rng),
                                        testing::randomAngles(rng)};
    const std::string text = writeBvh(s, q, {0, 0, 0}, "Frames: 2") + "\n\n";
    ReaderOptions o;
    o.rate_hz = 50.0;
    const Read r = readText(text, o);
    REQUIRE(r.frames.size() == 3);
    CHECK(r.frames[2].time_s == 2.0 / 50.0);
    REQUIRE(r.info.warnings.size() == 2);
    CHECK(r.info.warnings[0].find("--rate 50 Hz used") != std::string::npos);
    CHECK(r.info.warnings[1] == "test.bvh: Frames: says 2, the file has 3 frame lines: all 3 read");
}

TEST_CASE("bvh rejects malformed input with line, quantity and bound", "[bvh]") {
    Spec s;
    std::mt19937_64 rng(4);
    const std::string good = writeBvh(s, {testing::randomAngles(rng)}, {0.0});
    const std::size_t motion = good.find("MOTION");
    const std::int64_t first_data_line = 3 + std::count(good.begin(), good.begin() + static_cast<long>(motion), '\n') + 1;
    SECTION("a value missing") {
        std::string t = good;
        t.erase(t.rfind(' '));
        const auto e = errorOf(t + "\n");
        CHECK(e.line == first_data_line);
        CHECK(e.quantity == "number of values");
        CHECK(e.bound == "the hierarchy has 60 channels");
    }
    SECTION("a bad number names its channel and joint") {
        std::string t = good;
        const std::size_t last = t.rfind(' ');
        t.replace(last + 1, t.size() - last - 1, "abc\n");
        const auto e = errorOf(t);
        CHECK(e.line == first_data_line);
        CHECK(e.quantity.find("of 'RightFoot' (value 60)") != std::string::npos);
    }
    SECTION("arm joints missing") {
        std::string t = good;
        for (std::size_t p; (p = t.find("LeftForeArm")) != std::string::npos;) t.replace(p, 11, "LeftFore");
        const auto e = errorOf(t);
        CHECK(e.quantity == "arm joints");
        CHECK(e.value == "LeftForeArm missing");
    }
    SECTION("cut inside the hierarchy") {
        const auto e = errorOf(good.substr(0, good.find("JOINT LeftArm")));
        CHECK(e.value == "end of file");
    }
    SECTION("an unknown channel") {
        std::string t = good;
        t.replace(t.find("Zrotation"), 9, "Wrotation");
        CHECK(errorOf(t).bound.find("Xposition") != std::string::npos);
    }
    SECTION("a channel count beyond 6") {
        std::string t = good;
        const std::size_t c = t.find("CHANNELS ") + 9;
        t.replace(c, 1, "7");
        CHECK(errorOf(t).bound == "0 to 6");
    }
    SECTION("a hierarchy without channels") {
        const auto e = errorOf(
            "HIERARCHY\r\nROOT Hips\r\n{\r\nOFFSET 0 0 0\r\n}\r\nMOTION\r\nFrames: 1\r\n"
            "Frame Time: 0.1\r\n0\r\n");
        CHECK(e.quantity == "CHANNELS");
        CHECK(e.value == "none in the hierarchy");
        CHECK(e.line == 8);  // the header's last line, Frame Time
    }
    SECTION("no HIERARCHY") {
        CHECK(errorOf("MOTION\n").bound == "a BVH file starts with HIERARCHY");
    }
    SECTION("a Frame Time of 0") {
        std::string t = good;
        t.replace(t.find("0.008333333"), 11, "0");
        const auto e = errorOf(t);
        CHECK(e.quantity == "Frame Time");
        CHECK(e.hint.find("--rate") != std::string::npos);
        t.replace(t.find("Frame Time: 0"), 13, "Frame Time: 1e300");
        CHECK(errorOf(t).bound == "must be 0.001 s to 100 s (1000 Hz to 0.01 Hz, the range of --rate)");
    }
    SECTION("deep nesting is bounded") {
        std::string t = "HIERARCHY\nROOT a\n{\n";
        for (int i = 0; i < 300; ++i) t += "JOINT j" + std::to_string(i) + "\n{\n";
        CHECK(errorOf(t).quantity == "hierarchy depth");
    }
}

TEST_CASE("bvh sniffs HIERARCHY", "[bvh]") {
    CHECK(bvhSpec().sniff("HIERARCHY\nROOT Hips\n"));
    CHECK(bvhSpec().sniff("\xEF\xBB\xBFHIERARCHY\r\nROOT Hips\r\n"));
    CHECK_FALSE(bvhSpec().sniff("HIERARCHYX\n"));
    CHECK_FALSE(bvhSpec().sniff("ROOT Hips\n"));
}

TEST_CASE("bvh reads the Biovision boxer", "[bvh][real]") {
    const std::string path = std::string(OBC_REAL_DATA_DIR) + "/bvh/Boxing_Toes.bvh";
    if (!std::filesystem::exists(path)) {
        WARN("skipped: no real recordings at " << path);
        return;
    }
    auto in = InputFile::open(path);
    CHECK(bvhSpec().sniff(in->peek(64 * 1024)));
    const Read r = testing::drain(bvhSpec(), *in, {});
    CHECK(r.frames.size() == 3070);
    CHECK(r.info.dialect == "Biovision naming (LeftCollar is the clavicle)");
    REQUIRE(r.info.warnings.size() == 1);
    CHECK(r.info.warnings[0].find("Frames: says 3069, the file has 3070") != std::string::npos);
    CHECK(r.frames[1].time_s == Approx(0.01));
    IkState st;
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        const Frame& f = r.frames[i];
        REQUIRE(checkArmGeometry(f) == FrameDefect::none);
        const double p = armAngles(f, st)(4);
        lo = std::min(lo, p);
        hi = std::max(hi, p);
        if (i < 2000) {  // standing (he is knocked down near the end): Y is up
            CHECK(at(f, Joint::head).z() > at(f, Joint::left_shoulder).z());
            CHECK(at(f, Joint::left_foot).z() < at(f, Joint::left_hip).z() - 50.0);
        }
    }
    CHECK(testing::deg(hi - lo) > 40.0);  // RShoulderPitch moves by tens of degrees
}

namespace {

/// The text with each joint renamed: "JOINT from" (or ROOT) becomes "JOINT to".
std::string renameJoints(std::string text, const std::vector<std::pair<std::string, std::string>>& names) {
    for (const auto& [from, to] : names)
        for (const char* kw : {"JOINT ", "ROOT "}) {
            const std::string a = kw + from + "\n", b = kw + to + "\n";
            for (std::size_t p; (p = text.find(a)) != std::string::npos;) text.replace(p, a.size(), b);
        }
    return text;
}

/// The CMU names of hierarchy() and their Bandai Namco names (Hips, Spine, Neck and Head are
/// the same in both; the chest is Spine1 in one, Chest in the other).
const std::vector<std::pair<std::string, std::string>> kCmuToBandai = {
    {"Spine1", "Chest"},          {"LeftShoulder", "Shoulder_L"},  {"LeftArm", "UpperArm_L"},
    {"LeftForeArm", "LowerArm_L"}, {"LeftHand", "Hand_L"},         {"RightShoulder", "Shoulder_R"},
    {"RightArm", "UpperArm_R"},   {"RightForeArm", "LowerArm_R"},  {"RightHand", "Hand_R"},
    {"LeftUpLeg", "UpperLeg_L"},  {"LeftLeg", "LowerLeg_L"},       {"LeftFoot", "Foot_L"},
    {"RightUpLeg", "UpperLeg_R"}, {"RightLeg", "LowerLeg_R"},      {"RightFoot", "Foot_R"}};

std::vector<JointVector> anglesOf(const Read& r) {
    std::vector<JointVector> q;
    IkState state;
    for (const Frame& f : r.frames) {
        REQUIRE(checkArmGeometry(f) == FrameDefect::none);
        q.push_back(armAngles(f, state));
    }
    return q;
}

/// A CMU-named file of `frames` random poses and headings.
std::string cmuFile(std::uint64_t seed, int frames, std::vector<JointVector>* angles = nullptr) {
    Spec s;
    s.seed = seed;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> turn(-0.6, 0.6);
    std::vector<JointVector> q;
    std::vector<double> heading;
    for (int f = 0; f < frames; ++f) {
        q.push_back(testing::randomAngles(rng));
        heading.push_back(turn(rng));
    }
    if (angles) *angles = q;
    return writeBvh(s, q, heading);
}

Error usageErrorOf(const std::string& text, ReaderOptions o) {
    try {
        readText(text, o);
    } catch (const DataError&) {
        FAIL("a DataError, not a usage error");
    } catch (const Error& e) {
        return e;
    }
    FAIL("no error");
    return Error(ExitCode::ok, "");
}

}  // namespace

TEST_CASE("bvh: the Bandai Namco naming gives the angles of the same motion with CMU names",
          "[bvh]") {
    std::vector<JointVector> q;
    const std::string cmu = cmuFile(21, 12, &q);
    const std::string bandai = renameJoints(cmu, kCmuToBandai);
    REQUIRE(bandai.find("JOINT UpperArm_L\n") != std::string::npos);
    REQUIRE(bandai.find("LeftArm") == std::string::npos);
    const Read a = readText(cmu), b = readText(bandai);
    CHECK(b.info.dialect == "Bandai Namco naming (Shoulder_L is the clavicle)");
    CHECK(b.info.warnings.empty());
    REQUIRE(b.info.joint_map.size() == 15);
    CHECK(b.info.joint_map[2].second == "Spine");
    CHECK(b.info.joint_map[3].second == "UpperArm_L");
    CHECK(b.info.joint_map[4].second == "LowerArm_L");
    CHECK(b.info.joint_map[5].second == "Hand_L");
    CHECK(b.info.joint_map[8].second == "Hand_R");
    CHECK(b.info.joint_map[11].second == "Foot_L");
    const auto qa = anglesOf(a), qb = anglesOf(b);
    REQUIRE(qa.size() == q.size());
    REQUIRE(qb.size() == q.size());
    for (std::size_t f = 0; f < q.size(); ++f) {
        INFO("frame " << f);
        CHECK((qa[f] - qb[f]).cwiseAbs().maxCoeff() < 1e-12);
        CHECK((qb[f] - q[f]).cwiseAbs().maxCoeff() < 1e-9);
    }
    // with a prefix too, and as detection sees it
    const Read p = readText(renameJoints(cmu, {{"LeftArm", "bn:UpperArm_L"}, {"LeftForeArm", "bn:LowerArm_L"},
                                               {"LeftHand", "bn:Hand_L"}, {"RightArm", "bn:UpperArm_R"},
                                               {"RightForeArm", "bn:LowerArm_R"}, {"RightHand", "bn:Hand_R"}}));
    CHECK(p.info.dialect == "Bandai Namco naming (Shoulder_L is the clavicle), prefix 'bn:'");
    const auto qp = anglesOf(p);
    for (std::size_t f = 0; f < q.size(); ++f) CHECK((qa[f] - qp[f]).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("bvh --joint-map names the joints of any naming", "[bvh]") {
    std::vector<JointVector> q;
    const std::string cmu = cmuFile(22, 6, &q);
    const std::string own = renameJoints(cmu, {{"LeftArm", "arm.L"}, {"LeftForeArm", "forearm.L"},
                                               {"LeftHand", "hand.L"}, {"RightArm", "arm.R"},
                                               {"RightForeArm", "forearm.R"}, {"RightHand", "hand.R"}});
    SECTION("without it, the arm joints are missing and the hint names the option") {
        const auto e = errorOf(own);
        CHECK(e.quantity == "arm joints");
        CHECK(e.hint.find("--joint-map left_shoulder=NAME") != std::string::npos);
    }
    SECTION("with it, the angles of the CMU file") {
        ReaderOptions o;
        o.joint_map = "left_shoulder=arm.L, left_elbow=forearm.L,left_hand=HAND.l,"
                      "right_shoulder=arm.R,right_elbow=forearm.R,right_hand=hand.R";
        const Read r = readText(own, o);
        CHECK(r.info.dialect == "--joint-map");
        auto mapped = [&](const char* joint) {
            for (const auto& [j, name] : r.info.joint_map)
                if (j == joint) return name;
            return std::string();
        };
        CHECK(mapped("left_shoulder") == "arm.L");
        CHECK(mapped("left_hand") == "hand.L");  // case aside
        CHECK(mapped("right_elbow") == "forearm.R");
        CHECK(mapped("head") == "Head");  // the rest from a known naming
        const auto qa = anglesOf(readText(cmu)), qr = anglesOf(r);
        for (std::size_t f = 0; f < q.size(); ++f) CHECK((qa[f] - qr[f]).cwiseAbs().maxCoeff() < 1e-12);
    }
    SECTION("one joint mapped over a known naming") {
        ReaderOptions o;
        o.joint_map = "torso=Hips";
        const Read r = readText(cmu, o);
        CHECK(r.info.dialect == "CMU / MotionBuilder / Mixamo naming (LeftShoulder is the clavicle) "
                                "with --joint-map");
        CHECK(r.info.joint_map[2].second == "Hips");
    }
    SECTION("bad maps are usage errors naming the option and the value") {
        ReaderOptions o;
        o.joint_map = "left_sholder=LeftArm";
        Error e = usageErrorOf(cmu, o);
        CHECK(e.code() == ExitCode::usage);
        CHECK_THAT(std::string(e.what()),
                   Catch::StartsWith("--joint-map 'left_sholder=LeftArm': unknown joint 'left_sholder'"));
        o.joint_map = "left_shoulder=NoSuchJoint";
        e = usageErrorOf(cmu, o);
        CHECK_THAT(std::string(e.what()), Catch::Contains("test.bvh has no joint 'NoSuchJoint' (its joints: Hips"));
        o.joint_map = "left_shoulder=LeftArm,left_shoulder=LeftForeArm";
        e = usageErrorOf(cmu, o);
        CHECK_THAT(std::string(e.what()), Catch::Contains("joint 'left_shoulder' given twice"));
        o.joint_map = " , ";
        e = usageErrorOf(cmu, o);
        CHECK_THAT(std::string(e.what()), Catch::Contains("--joint-map ' , '"));
        o.joint_map = "left_shoulder";
        CHECK_THAT(std::string(usageErrorOf(cmu, o).what()), Catch::Contains("is not JOINT=NAME"));
        o.joint_map = "left_shoulder=";
        CHECK_THAT(std::string(usageErrorOf(cmu, o).what()), Catch::Contains("empty joint name"));
    }
}

TEST_CASE("bvh: a frame rate beyond --rate's range is refused", "[bvh]") {
    const std::string good = cmuFile(23, 2);
    std::string t = good;
    t.replace(t.find("0.008333333"), 11, "1e-9");
    auto e = errorOf(t);
    CHECK(e.quantity == "Frame Time");
    CHECK(e.value == "1e-09 s");
    CHECK(e.bound == "must be 0.001 s to 100 s (1000 Hz to 0.01 Hz, the range of --rate)");
    t = good;
    t.replace(t.find("0.008333333"), 11, "0.001");  // 1000 Hz: the bound itself
    CHECK(readText(t).frames.size() == 2);
    t.replace(t.find("0.001"), 5, "100.5");
    CHECK(errorOf(t).value == "100.5 s");
    ReaderOptions o;
    o.rate_hz = 100.0;  // --rate instead of the file's
    t = good;
    t.replace(t.find("0.008333333"), 11, "1e-9");
    CHECK(readText(t, o).frames.size() == 2);
}

TEST_CASE("bvh: a non-finite Frame Time or OFFSET is refused, even with --rate", "[bvh]") {
    const std::string good = cmuFile(23, 2);
    ReaderOptions o;
    o.rate_hz = 100.0;
    for (const char* bad : {"nan", "inf", "-nan"}) {
        INFO(bad);
        std::string t = good;
        t.replace(t.find("0.008333333"), 11, bad);
        for (const ReaderOptions& with : {ReaderOptions{}, o}) {
            const auto e = errorOf(t, with);
            CHECK(e.quantity == "Frame Time");
            CHECK(e.value == std::string("'") + bad + "'");
            CHECK(e.bound == "must be a finite number");
        }
        t = good;
        const std::size_t v = t.find_first_not_of(" \t", t.find("OFFSET") + 6);
        t.replace(v, t.find_first_of(" \t", v) - v, bad);
        const auto e = errorOf(t);
        CHECK(e.quantity == "OFFSET value");
        CHECK(e.bound == "must be a finite number");
    }
    // a channel value of nan in the motion stays a dropout
    std::string t = good;
    const std::size_t last = t.find_last_not_of("\r\n");
    const std::size_t value = t.find_last_of(" \t", last) + 1;
    t.replace(value, last + 1 - value, "nan");
    CHECK(readText(t).frames.size() == 2);
}

TEST_CASE("bvh: a vertical that disagrees with the body's is warned about", "[bvh]") {
    std::vector<JointVector> q;
    const std::string y_up = cmuFile(24, 40, &q);
    ReaderOptions o;
    o.up = "+z";
    const Read r = readText(y_up, o);
    REQUIRE(r.info.warnings.size() == 1);
    CHECK_THAT(r.info.warnings[0],
               Catch::StartsWith("test.bvh: the body's vertical (hips to shoulders, over the first 30 "
                                 "frames) is 90 degrees from --up +z (more than 45)"));
    CHECK_THAT(r.info.warnings[0], Catch::EndsWith("the body seems to stand along +y; give --up +y if "
                                                   "that is the file's up"));
    o.up = "+y";
    CHECK(readText(y_up, o).info.warnings.empty());
    o.up = "-y";  // upside down: 180 degrees
    CHECK(readText(y_up, o).info.warnings.at(0).find("is 180 degrees from --up -y") != std::string::npos);
    // a Z-up file read with BVH's default
    Spec z;
    z.up = 2;
    const std::string z_up = writeBvh(z, {q[0], q[1]}, {0.1, 0.2});
    const Read d = readText(z_up);
    REQUIRE(d.info.warnings.size() == 1);
    CHECK_THAT(d.info.warnings[0], Catch::Contains("over the first 2 frames) is 90 degrees from BVH's "
                                                   "default up +y"));
    CHECK_THAT(d.info.warnings[0], Catch::Contains("seems to stand along +z"));
}

TEST_CASE("bvh says where it puts the camera, for the turned-away warning", "[bvh]") {
    const Read r = readText(cmuFile(25, 1));
    CHECK(r.info.viewpoint ==
          "the camera obc places in front of the first frame (a BVH file has none)");
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string bvhSample() {
    std::string s = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (const char* side : {"Left", "Right"}) {
        const std::string x = side[0] == 'L' ? "1" : "-1";
        s += std::string("JOINT ") + side + "Arm\n{\nOFFSET " + x + " 0 0\nCHANNELS 0\nJOINT " + side +
             "ForeArm\n{\nOFFSET " + x + " 0 0\nCHANNELS 0\nJOINT " + side + "Hand\n{\nOFFSET " + x +
             " 0 0\nCHANNELS 0\n}\n}\n}\n";
    }
    return s + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n10 20 30\n";
}

}  // namespace
OBC_FORMAT_SAMPLE("bvh", bvhSample);
