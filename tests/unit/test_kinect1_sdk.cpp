// kinect1-sdk reader: Kinect v1 SDK order, one line per frame (UTKinect-Action3D).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/numbers.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;

namespace {

const testing::FormatUnderTest reader{"kinect1-sdk", "k1.txt"};

using testing::Read;

/// Joint i of the SDK order at (0.1 i + 0.01, 0.1 i + 0.02, 2 + 0.1 i) plus `shift` in x.
std::string line(long long frame, double shift = 0.0) {
    std::string s = std::to_string(frame);
    for (int i = 0; i < 20; ++i) {
        const double v[3] = {0.1 * i + 0.01 + shift, 0.1 * i + 0.02, 2.0 + 0.1 * i};
        for (double x : v) {
            s += "  ";
            appendNumber(s, x);
        }
    }
    return s + "  \n";
}

Vec3 expected(int sdk_index, double shift = 0.0) {
    // Kinect (x, y, z) -> canonical (z, x, y)
    return Vec3(2.0 + 0.1 * sdk_index, 0.1 * sdk_index + 0.01 + shift, 0.1 * sdk_index + 0.02);
}

using testing::at;

using testing::deg;

}  // namespace

TEST_CASE("kinect1-sdk maps the SDK joints and axes to the canonical skeleton", "[kinect1-sdk]") {
    const Read r = reader.read(line(190) + line(194));
    REQUIRE(r.frames.size() == 2);
    const Frame& f = r.frames[0];
    CHECK(f.time_s == 190.0 / 30.0);
    CHECK(r.frames[1].time_s == 194.0 / 30.0);
    CHECK(f.line == 1);
    CHECK(r.frames[1].line == 2);
    CHECK(f.present == kAllJointMask);
    CHECK(at(f, Joint::head) == expected(3));
    CHECK(at(f, Joint::neck) == expected(2));            // ShoulderCenter
    CHECK(at(f, Joint::torso) == expected(1));           // Spine
    CHECK(at(f, Joint::left_shoulder) == expected(4));
    CHECK(at(f, Joint::left_elbow) == expected(5));
    CHECK(at(f, Joint::left_hand) == expected(6));       // WristLeft by default
    CHECK(at(f, Joint::right_shoulder) == expected(8));
    CHECK(at(f, Joint::right_elbow) == expected(9));
    CHECK(at(f, Joint::right_hand) == expected(10));     // WristRight
    CHECK(at(f, Joint::left_hip) == expected(12));
    CHECK(at(f, Joint::left_knee) == expected(13));
    CHECK(at(f, Joint::left_foot) == expected(14));      // AnkleLeft
    CHECK(at(f, Joint::right_hip) == expected(16));
    CHECK(at(f, Joint::right_knee) == expected(17));
    CHECK(at(f, Joint::right_foot) == expected(18));     // AnkleRight

    CHECK(r.info.format == "kinect1-sdk");
    CHECK(r.info.units.find("30 Hz") != std::string::npos);
    CHECK(r.info.axes.find("(z,x,y)") != std::string::npos);
    REQUIRE(r.info.joint_map.size() == 15);
    CHECK(r.info.joint_map[5].first == "left_hand");
    CHECK(r.info.joint_map[5].second.find("WristLeft") != std::string::npos);
    CHECK(r.info.joint_map[11].second.find("AnkleLeft") != std::string::npos);
    CHECK(r.info.skipped.empty());
}

TEST_CASE("kinect1-sdk: --hand-joint hand and --rate", "[kinect1-sdk]") {
    ReaderOptions o;
    o.hand_joint = true;
    o.rate_hz = 15.0;
    const Read r = reader.read(line(30), o);
    REQUIRE(r.frames.size() == 1);
    CHECK(r.frames[0].time_s == 2.0);
    CHECK(at(r.frames[0], Joint::left_hand) == expected(7));    // HandLeft
    CHECK(at(r.frames[0], Joint::right_hand) == expected(11));  // HandRight
    CHECK(r.info.joint_map[8].second.find("HandRight") != std::string::npos);
    CHECK(r.info.units.find("15 Hz") != std::string::npos);
}

TEST_CASE("kinect1-sdk keeps the first of repeated frame numbers and counts them",
          "[kinect1-sdk]") {
    // frame numbers skip (190 -> 194) and repeat (194 twice: two estimates of one frame)
    const Read r = reader.read(line(190) + line(194) + line(194, 0.5) + line(200) + line(198));
    REQUIRE(r.frames.size() == 3);
    CHECK(r.frames[1].time_s == 194.0 / 30.0);
    CHECK(at(r.frames[1], Joint::head) == expected(3));  // the first estimate, not the shifted one
    CHECK(r.frames[2].time_s == 200.0 / 30.0);
    REQUIRE(r.info.skipped.size() == 2);
    long long repeated = 0, lower = 0;
    for (const auto& [reason, n] : r.info.skipped) {
        if (reason.find("repeated frame number") != std::string::npos) repeated = n;
        if (reason.find("lower") != std::string::npos) lower = n;
    }
    CHECK(repeated == 1);
    CHECK(lower == 1);
}

TEST_CASE("kinect1-sdk accepts CRLF, tabs and blank lines", "[kinect1-sdk]") {
    std::string a = line(10), b = line(12);
    a.insert(a.size() - 1, "\r");
    for (char& c : b)
        if (c == ' ') c = '\t';
    const Read r = reader.read("\n" + a + "\n" + b);
    REQUIRE(r.frames.size() == 2);
    CHECK(r.frames[0].line == 2);
    CHECK(r.frames[1].line == 4);
    CHECK(at(r.frames[1], Joint::head) == expected(3));
}

TEST_CASE("kinect1-sdk rejects malformed lines with their line number", "[kinect1-sdk]") {
    SECTION("too few fields") {
        std::string l = line(12);
        l = l.substr(0, l.rfind("  ", l.size() - 4)) + "\n";  // drop the last value
        const auto e = reader.error(line(10) + l);
        CHECK(e.line == 2);
        CHECK(e.value == "60");
        CHECK(e.bound.find("61") != std::string::npos);
    }
    SECTION("a value that is not a number") {
        std::string l = line(12);
        l.replace(4, 4, "abc");  // the first value, HipCenter x
        const auto e = reader.error(line(10) + l);
        CHECK(e.line == 2);
        CHECK(e.quantity == "column 2 (HipCenter x)");
        CHECK(e.value == "'abc'");
    }
    SECTION("a frame number that is not an integer") {
        std::string l = line(12);
        l.replace(0, 2, "1.5");
        const auto e = reader.error(l);
        CHECK(e.line == 1);
        CHECK(e.quantity == "frame number");
    }
    SECTION("a negative frame number") {
        const auto e = reader.error(line(-3));
        CHECK(e.line == 1);
        CHECK(e.bound == "must be >= 0");
    }
    SECTION("an MSR file given as kinect1-sdk") {
        const auto e = reader.error("0.1 0.2 2.5 1.0\n");
        CHECK(e.hint.find("msr-action3d") != std::string::npos);
    }
    SECTION("binary data") {
        const auto e = reader.error(line(1) + std::string("12\0 3\n", 6));
        CHECK(e.line == 2);
    }
}

TEST_CASE("kinect1-sdk sniffs 61 numbers a line", "[kinect1-sdk]") {
    const auto& spec = reader.spec();
    CHECK(spec.sniff(line(190) + line(194)));
    CHECK(spec.sniff("\xEF\xBB\xBF" + line(190)));
    CHECK_FALSE(spec.sniff("0.1 0.2 2.5 1.0\n0.1 0.2 2.5 1.0\n"));
    CHECK_FALSE(spec.sniff("time,head_x\n1,2\n"));
    CHECK_FALSE(spec.sniff("s01_e01\nwalk: 252 390\n"));
    CHECK_FALSE(spec.sniff(""));
    CHECK(spec.extensions == std::vector<std::string>{"txt"});
}

TEST_CASE("kinect1-sdk: a skeleton made from NAO angles gives those angles back",
          "[kinect1-sdk]") {
    JointVector q;
    q << 0.4, 0.3, -0.7, -0.9, -0.5, -0.2, 1.1, 0.6;
    const Frame c = skeletonFromAngles(q, 0.3);
    auto k = [&](Joint j) {  // canonical -> Kinect camera space (x, y, z) = (lateral, up, depth)
        const Vec3& p = c.joints[static_cast<std::size_t>(j)];
        return Vec3(p.y(), p.z(), p.x());
    };
    const Vec3 sdk[20] = {
        k(Joint::torso),          k(Joint::torso),       k(Joint::neck),
        k(Joint::head),           k(Joint::left_shoulder), k(Joint::left_elbow),
        k(Joint::left_hand),      k(Joint::left_hand) + Vec3(0.05, 0, 0),
        k(Joint::right_shoulder), k(Joint::right_elbow), k(Joint::right_hand),
        k(Joint::right_hand) + Vec3(0.05, 0, 0), k(Joint::left_hip), k(Joint::left_knee),
        k(Joint::left_foot),      k(Joint::left_foot),   k(Joint::right_hip),
        k(Joint::right_knee),     k(Joint::right_foot),  k(Joint::right_foot)};
    std::string text = "7";
    for (const Vec3& p : sdk)
        for (int a = 0; a < 3; ++a) {
            text += ' ';
            appendNumber(text, p(a));
        }
    const Read r = reader.read(text + "\n");
    REQUIRE(r.frames.size() == 1);
    IkState s;
    REQUIRE(checkArmGeometry(r.frames[0]) == FrameDefect::none);
    const JointVector back = armAngles(r.frames[0], s);
    for (int i = 0; i < 8; ++i) CHECK(back(i) == Approx(q(i)).margin(1e-12));
}

namespace {

std::string realDir() { return std::string(OBC_REAL_DATA_DIR) + "/utkinect_action3d"; }

struct Segment {
    long long first, last;
};

/// In a waveHands segment both hands go above the shoulders, and both upper arms are raised
/// (ShoulderPitch below 0) while they are.
void checkWaveHands(const std::string& file, Segment seg, std::size_t rows_expected,
                    std::size_t duplicates_expected) {
    const Read r = reader.readFile(realDir() + "/" + file);
    long long skipped = 0;
    for (const auto& kv : r.info.skipped) skipped += kv.second;
    CHECK(r.frames.size() + static_cast<std::size_t>(skipped) == rows_expected);
    CHECK(static_cast<std::size_t>(skipped) == duplicates_expected);
    IkState s;
    int in_segment = 0, both_up = 0;
    double sum_l = 0.0, sum_r = 0.0;
    for (const Frame& f : r.frames) {
        const double frame = f.time_s * 30.0;
        if (frame < static_cast<double>(seg.first) - 0.5 ||
            frame > static_cast<double>(seg.last) + 0.5)
            continue;
        if (checkArmGeometry(f) != FrameDefect::none) continue;
        const JointVector q = armAngles(f, s);
        ++in_segment;
        const double top =
            std::max(at(f, Joint::left_shoulder).z(), at(f, Joint::right_shoulder).z());
        if (at(f, Joint::left_hand).z() > top && at(f, Joint::right_hand).z() > top) {
            ++both_up;
            sum_l += deg(q(0));
            sum_r += deg(q(4));
        }
    }
    const double mean_l = both_up > 0 ? sum_l / both_up : 0.0;
    const double mean_r = both_up > 0 ? sum_r / both_up : 0.0;
    INFO(file << ": " << both_up << " of " << in_segment
              << " waveHands frames with both hands above the shoulders; mean ShoulderPitch then "
                 "L "
              << mean_l << " deg, R " << mean_r << " deg");
    CHECK(in_segment > 15);
    CHECK(both_up >= in_segment / 3);
    CHECK(mean_l < 0.0);
    CHECK(mean_r < 0.0);
}

}  // namespace

TEST_CASE("kinect1-sdk reads the real UTKinect-Action3D recordings", "[kinect1-sdk][real]") {
    if (!std::filesystem::exists(realDir())) {
        WARN("skipped: no real recordings at " << realDir());
        return;
    }
    const auto& spec = reader.spec();
    {
        auto in = InputFile::open(realDir() + "/joints_s01_e01.txt");
        CHECK(spec.sniff(in->peek(64 * 1024)));
        auto lab = InputFile::open(realDir() + "/actionLabel.txt");
        CHECK_FALSE(spec.sniff(lab->peek(64 * 1024)));
    }
    // README: 560 rows with 15 duplicate frame numbers; waveHands 1834-2064
    checkWaveHands("joints_s01_e01.txt", {1834, 2064}, 560, 15);
    // README: 597 rows with 10 duplicates; waveHands 2668-2830
    checkWaveHands("joints_s02_e01.txt", {2668, 2830}, 597, 10);

    const Read r = reader.readFile(realDir() + "/joints_s01_e01.txt");
    REQUIRE(!r.frames.empty());
    CHECK(r.frames.front().time_s == 190.0 / 30.0);
    CHECK(r.frames.back().time_s == 2290.0 / 30.0);
    for (std::size_t i = 1; i < r.frames.size(); ++i)
        REQUIRE(r.frames[i].time_s > r.frames[i - 1].time_s);
    // the labels: Left has a smaller Kinect x than Right = a smaller canonical y
    const Frame& f = r.frames.front();
    CHECK(at(f, Joint::left_shoulder).y() < at(f, Joint::right_shoulder).y());
    CHECK(at(f, Joint::head).z() > at(f, Joint::torso).z());
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string kinect1Sample() {
    std::string s = "190";
    for (int i = 0; i < 60; ++i) s += "  0." + std::to_string(10 + i);
    return s + "  \n";
}

}  // namespace
OBC_FORMAT_SAMPLE("kinect1-sdk", kinect1Sample);
