// ntu-skeleton reader: NTU RGB+D .skeleton text (Kinect v2, 25 joints, several bodies).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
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

const testing::FormatUnderTest reader{"ntu-skeleton", "<ntu test>"};

using testing::Read;

struct Body {
    std::string id;
    double base = 0.0;  // joint j at (base + 0.01 j, 0.1 + 0.02 j, 2.5 + 0.001 j)
};

Vec3 kinect(const Body& b, int j) { return Vec3(b.base + 0.01 * j, 0.1 + 0.02 * j, 2.5 + 0.001 * j); }
Vec3 expected(const Body& b, int j) {
    const Vec3 k = kinect(b, j);
    return Vec3(k.z(), k.x(), k.y());
}

std::string ntu(const std::vector<std::vector<Body>>& frames, const char* eol = "\r\n") {
    std::string s = std::to_string(frames.size()) + eol;
    for (const auto& bodies : frames) {
        s += std::to_string(bodies.size()) + eol;
        for (const Body& b : bodies) {
            s += b.id + " 0 1 1 1 1 0 0.01119184 -0.256052 2" + eol + "25" + eol;
            for (int j = 0; j < 25; ++j) {
                const Vec3 k = kinect(b, j);
                for (int a = 0; a < 3; ++a) {
                    appendNumber(s, k(a));
                    s += ' ';
                }
                s += "336.5812 192.8021 1184.537 489.4118 -0.2218947 0.03421978 0.968875 "
                     "-0.1042736 2";
                s += eol;
            }
        }
    }
    return s;
}

using testing::at;

using testing::deg;

}  // namespace

TEST_CASE("ntu-skeleton maps Kinect v2 joints and axes", "[ntu-skeleton]") {
    const Body b{"72057594037932033", 0.3};
    const Read r = reader.read(ntu({{b}, {b}, {b}}));
    REQUIRE(r.frames.size() == 3);
    const Frame& f = r.frames[2];
    CHECK(r.frames[0].time_s == 0.0);
    CHECK(f.time_s == 2.0 / 30.0);
    CHECK(r.frames[0].line == 2);
    CHECK(r.frames[1].line == 2 + 28);
    CHECK(f.present == kAllJointMask);
    CHECK(at(f, Joint::head) == expected(b, 3));
    CHECK(at(f, Joint::neck) == expected(b, 20));  // SpineShoulder
    CHECK(at(f, Joint::torso) == expected(b, 1));  // SpineMid
    CHECK(at(f, Joint::left_shoulder) == expected(b, 4));
    CHECK(at(f, Joint::left_elbow) == expected(b, 5));
    CHECK(at(f, Joint::left_hand) == expected(b, 6));  // WristLeft
    CHECK(at(f, Joint::right_shoulder) == expected(b, 8));
    CHECK(at(f, Joint::right_elbow) == expected(b, 9));
    CHECK(at(f, Joint::right_hand) == expected(b, 10));  // WristRight
    CHECK(at(f, Joint::left_hip) == expected(b, 12));
    CHECK(at(f, Joint::left_knee) == expected(b, 13));
    CHECK(at(f, Joint::left_foot) == expected(b, 14));  // AnkleLeft
    CHECK(at(f, Joint::right_hip) == expected(b, 16));
    CHECK(at(f, Joint::right_knee) == expected(b, 17));
    CHECK(at(f, Joint::right_foot) == expected(b, 18));
    CHECK(r.info.format == "ntu-skeleton");
    CHECK(r.info.body.find("72057594037932033") == 0);
    CHECK(r.info.body.find("tracked longest") != std::string::npos);
    CHECK(r.info.joint_map[1].second.find("SpineShoulder") != std::string::npos);
    CHECK(r.info.units.find("30 Hz") != std::string::npos);

    ReaderOptions o;
    o.hand_joint = true;
    o.rate_hz = 10.0;
    const Read h = reader.read(ntu({{b}, {b}}, "\n"), o);
    REQUIRE(h.frames.size() == 2);
    CHECK(h.frames[1].time_s == 0.1);
    CHECK(at(h.frames[1], Joint::left_hand) == expected(b, 7));    // HandLeft
    CHECK(at(h.frames[1], Joint::right_hand) == expected(b, 11));  // HandRight
}

TEST_CASE("ntu-skeleton follows the body tracked longest or --body and leaves gaps",
          "[ntu-skeleton]") {
    // Two ids that a float parse would merge (both round to 7.2057594037932032e16).
    const Body a{"72057594037932033", 0.1}, b{"72057594037932032", -0.4};
    const std::string text = ntu({{b}, {a, b}, {a}, {}, {b, a}});
    SECTION("default: the one in most frames") {
        const Read r = reader.read(text);
        REQUIRE(r.frames.size() == 5);
        // a and b are both in 3 frames (a float parse would see one body in 6): the first
        // seen, b, wins the tie
        CHECK(r.info.body.find("72057594037932032 (tracked longest, in 3 frames)") == 0);
        CHECK(r.info.body.find("72057594037932033 (3)") != std::string::npos);
        CHECK(at(r.frames[0], Joint::head) == expected(b, 3));
        CHECK(r.frames[2].present == 0);
    }
    SECTION("--body picks a person, frames without it are gaps") {
        ReaderOptions o;
        o.body = "72057594037932033";
        const Read r = reader.read(text, o);
        REQUIRE(r.frames.size() == 5);
        CHECK(r.frames[0].present == 0);
        CHECK(r.frames[0].time_s == 0.0);
        CHECK(r.frames[1].present == kAllJointMask);
        CHECK(at(r.frames[1], Joint::head) == expected(a, 3));
        CHECK(at(r.frames[2], Joint::head) == expected(a, 3));
        CHECK(r.frames[3].present == 0);
        CHECK(at(r.frames[4], Joint::head) == expected(a, 3));  // second in its frame
        CHECK(r.frames[4].time_s == 4.0 / 30.0);
        CHECK(r.info.body.find("chosen by --body") != std::string::npos);
        bool warned = false;
        for (const auto& w : r.info.warnings) warned |= w.find("2 frames without body") == 0;
        CHECK(warned);
    }
    SECTION("--body with an id that is not there") {
        ReaderOptions o;
        o.body = "72057594037932034";
        const auto e = reader.error(text, o);
        CHECK(e.quantity == "--body");
        CHECK(e.hint.find("72057594037932033") != std::string::npos);
    }
}

TEST_CASE("ntu-skeleton: the first seen wins a tie", "[ntu-skeleton]") {
    const Body a{"111", 0.1}, b{"222", 0.9};
    const Read r = reader.read(ntu({{b, a}, {a, b}}));
    REQUIRE(r.frames.size() == 2);
    CHECK(r.info.body.find("222") == 0);
    CHECK(at(r.frames[0], Joint::head) == expected(b, 3));
    CHECK(at(r.frames[1], Joint::head) == expected(b, 3));
}

TEST_CASE("ntu-skeleton reads a file on disk twice (body pre-scan by re-opening)",
          "[ntu-skeleton]") {
    const Body a{"5", 0.1}, b{"6", 0.2};
    const std::string text = ntu({{a}, {b}, {b}});
    char path[] = "/tmp/obc-ntu-test-XXXXXX";
    const int fd = mkstemp(path);
    REQUIRE(fd >= 0);
    struct Remove {
        const char* p;
        ~Remove() { std::remove(p); }
    } remove_at_end{path};
    REQUIRE(write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
    close(fd);
    {
        auto in = InputFile::open(path);
        const Read r = reader.read(*in, {});
        REQUIRE(r.frames.size() == 3);
        CHECK(r.info.body.find("6 (tracked longest, in 2 frames)") == 0);
        CHECK(r.frames[0].present == 0);
        CHECK(at(r.frames[1], Joint::head) == expected(b, 3));
        for (const auto& w : r.info.warnings) CHECK(w.find("temporary file") == std::string::npos);
    }
}

TEST_CASE("ntu-skeleton reads standard input from a pipe (copied for the pre-scan)",
          "[ntu-skeleton]") {
    const Body a{"5", 0.1}, b{"6", 0.2};
    const std::string text = ntu({{a}, {b}, {b}});
    REQUIRE(text.size() < 16384);  // fits the pipe's buffer: no writer thread needed
    int fds[2];
    REQUIRE(pipe(fds) == 0);
    REQUIRE(write(fds[1], text.data(), text.size()) == static_cast<ssize_t>(text.size()));
    close(fds[1]);
    const int saved = dup(0);
    REQUIRE(saved >= 0);
    REQUIRE(dup2(fds[0], 0) == 0);
    close(fds[0]);
    Read r;
    try {
        auto in = InputFile::open("-");
        r = reader.read(*in, {});
    } catch (...) {
        dup2(saved, 0);
        close(saved);
        throw;
    }
    dup2(saved, 0);
    close(saved);
    REQUIRE(r.frames.size() == 3);
    CHECK(r.info.body.find("6 (tracked longest, in 2 frames)") == 0);
    CHECK(at(r.frames[2], Joint::head) == expected(b, 3));
    bool noted = false;
    for (const auto& w : r.info.warnings)
        noted |= w.find("<stdin> was copied to a temporary file") == 0;
    CHECK(noted);
}

TEST_CASE("ntu-skeleton: zero frames and frames with no one", "[ntu-skeleton]") {
    CHECK(reader.read("0\r\n").frames.empty());
    const Read r = reader.read(ntu({{}, {}}));
    REQUIRE(r.frames.size() == 2);
    CHECK(r.frames[1].present == 0);
    CHECK(r.info.body.find("none") == 0);
}

TEST_CASE("ntu-skeleton rejects malformed input with the line", "[ntu-skeleton]") {
    const Body a{"72057594037932033", 0.1};
    const std::string good = ntu({{a}, {a}}, "\n");
    auto lineStart = [&](const std::string& t, int line) {
        std::size_t p = 0;
        for (int i = 1; i < line; ++i) p = t.find('\n', p) + 1;
        return p;
    };
    SECTION("cut off inside a frame") {
        const std::string t = good.substr(0, lineStart(good, 40));
        const auto e = reader.error(t);
        CHECK(e.line == 39);
        CHECK(e.quantity.find("of frame 2 of 2") != std::string::npos);
        CHECK(e.bound == "the file ends inside the frame");
    }
    SECTION("a body id that is a float") {
        std::string t = good;
        t.replace(lineStart(t, 3), 17, "7.205759403793e16");
        const auto e = reader.error(t);
        CHECK(e.line == 3);
        CHECK(e.quantity == "body id of body 1, frame 1 of 2");
    }
    SECTION("24 joints") {
        std::string t = good;
        t.replace(lineStart(t, 4), 2, "24");
        const auto e = reader.error(t);
        CHECK(e.line == 4);
        CHECK(e.value == "24");
    }
    SECTION("seven bodies") {
        std::string t = good;
        t.replace(lineStart(t, 2), 1, "7");
        const auto e = reader.error(t);
        CHECK(e.line == 2);
        CHECK(e.bound.find("0 to 6") != std::string::npos);
    }
    SECTION("a bad coordinate") {
        std::string t = good;
        t.replace(lineStart(t, 10), 1, "x");
        const auto e = reader.error(t);
        CHECK(e.line == 10);
        CHECK(e.quantity == "joint 5 x of body 1, frame 1 of 2");
    }
    SECTION("more frames than the count says") {
        std::string t = good;
        t.replace(0, 1, "1");
        const auto e = reader.error(t);
        CHECK(e.line == 30);
        CHECK(e.quantity == "data after the last frame");
    }
    SECTION("fewer frames than the count says") {
        std::string t = good;
        t.replace(0, 1, "3");
        const auto e = reader.error(t);
        CHECK(e.quantity == "body count of frame 3 of 3");
        CHECK(e.value == "missing");
    }
    SECTION("an empty file") {
        const auto e = reader.error("");
        CHECK(e.quantity == "frame count");
    }
    SECTION("a token too long") {
        const auto e = reader.error("1\n" + std::string(1000, '7') + "\n");
        CHECK(e.line == 2);
    }
}

TEST_CASE("ntu-skeleton sniffs the nested counts", "[ntu-skeleton]") {
    const auto& spec = reader.spec();
    const Body a{"72057594037932033", 0.1};
    CHECK(spec.sniff(ntu({{a}})));
    CHECK(spec.sniff(ntu({{}, {a}})));
    CHECK_FALSE(spec.sniff(ntu({{}})));
    CHECK_FALSE(spec.sniff("1\n2\n3\n"));
    CHECK_FALSE(spec.sniff("0.1 0.2 2.5 1.0\n"));
    CHECK(spec.extensions == std::vector<std::string>{"skeleton"});
}

TEST_CASE("ntu-skeleton: a skeleton made from NAO angles gives those angles back",
          "[ntu-skeleton]") {
    JointVector q;
    q << 1.2, 0.1, -0.3, -1.2, 0.2, -0.9, 0.5, 0.3;
    const Frame c = skeletonFromAngles(q, -0.4);
    auto k = [&](Joint j) {
        const Vec3& p = c.joints[static_cast<std::size_t>(j)];
        return Vec3(p.y(), p.z(), p.x());
    };
    std::vector<Vec3> v2(25, k(Joint::torso));
    v2[3] = k(Joint::head);
    v2[20] = k(Joint::neck);
    v2[4] = k(Joint::left_shoulder);
    v2[5] = k(Joint::left_elbow);
    v2[6] = k(Joint::left_hand);
    v2[7] = k(Joint::left_hand) + Vec3(0.1, 0.1, 0.1);
    v2[8] = k(Joint::right_shoulder);
    v2[9] = k(Joint::right_elbow);
    v2[10] = k(Joint::right_hand);
    v2[11] = k(Joint::right_hand) + Vec3(0.1, 0.1, 0.1);
    std::string s = "1\n1\n42 0 1 1 1 1 0 0 0 2\n25\n";
    for (const Vec3& p : v2) {
        for (int a = 0; a < 3; ++a) {
            appendNumber(s, p(a));
            s += ' ';
        }
        s += "0 0 0 0 0 0 0 0 2\n";
    }
    const Read r = reader.read(s);
    REQUIRE(r.frames.size() == 1);
    IkState st;
    REQUIRE(checkArmGeometry(r.frames[0]) == FrameDefect::none);
    const JointVector back = armAngles(r.frames[0], st);
    for (int i = 0; i < 8; ++i) CHECK(back(i) == Approx(q(i)).margin(1e-12));
}

namespace {

std::string realDir() { return std::string(OBC_REAL_DATA_DIR) + "/ntu_rgbd"; }

Read readReal(const std::string& name, ReaderOptions o = {}) {
    auto in = InputFile::open(realDir() + "/" + name);
    CHECK(reader.spec().sniff(in->peek(64 * 1024)));
    return reader.read(*in, o);
}

}  // namespace

TEST_CASE("ntu-skeleton reads the real NTU RGB+D recordings", "[ntu-skeleton][real]") {
    if (!std::filesystem::exists(realDir())) {
        WARN("skipped: no real recordings at " << realDir());
        return;
    }
    {
        // A003 brushing hair: the right hand goes up to the head, the left arm hangs
        const Read r = readReal("S002C001P003R001A003.skeleton");
        REQUIRE(r.frames.size() == 100);
        CHECK(r.info.body.find("72057594037932033") == 0);
        IkState s;
        double min_r = 1e9, min_l = 1e9, max_l = -1e9, rh_lo = 1e9, rh_hi = -1e9;
        for (const Frame& f : r.frames) {
            REQUIRE(checkArmGeometry(f) == FrameDefect::none);
            const JointVector q = armAngles(f, s);
            min_r = std::min(min_r, deg(q(4)));
            min_l = std::min(min_l, deg(q(0)));
            max_l = std::max(max_l, deg(q(0)));
            rh_lo = std::min(rh_lo, at(f, Joint::right_hand).z());
            rh_hi = std::max(rh_hi, at(f, Joint::right_hand).z());
        }
        INFO("A003: RShoulderPitch min " << min_r << " deg; LShoulderPitch " << min_l << ".."
                                         << max_l << " deg; right wrist height range "
                                         << rh_hi - rh_lo << " m");
        CHECK(min_r < 20.0);
        CHECK(min_l > 90.0 - 35.0);
        CHECK(max_l < 90.0 + 35.0);
        CHECK(rh_hi - rh_lo > 0.3);
        // the right shoulder is nearer the camera (the body is turned about 25 degrees)
        const Frame& f = r.frames.front();
        CHECK(at(f, Joint::right_shoulder).x() < at(f, Joint::left_shoulder).x());
    }
    {
        // A058 handshaking: two people in every frame, in the same order
        const Read r = readReal("S001C003P008R002A058.skeleton");
        REQUIRE(r.frames.size() == 70);
        CHECK(r.info.body.find("72057594037944738 (tracked longest, in 70 frames)") == 0);
        CHECK(r.info.body.find("72057594037944734 (70)") != std::string::npos);
        CHECK(at(r.frames[0], Joint::torso).x() > 3.2);  // z ~ 3.4 m
        ReaderOptions o;
        o.body = "72057594037944734";
        const Read other = readReal("S001C003P008R002A058.skeleton", o);
        REQUIRE(other.frames.size() == 70);
        CHECK(at(other.frames[0], Joint::torso).x() < 3.2);  // z ~ 2.9 m
        CHECK(at(other.frames[0], Joint::torso).y() < 0.0);  // x ~ -0.2
        for (const Frame& f : other.frames) CHECK(f.present == kAllJointMask);
    }
    {
        // A034 rubbing two hands: after about 0.6 s the hands are together in front of the
        // body, elbows bent
        const Read r = readReal("S003C001P015R001A034.skeleton");
        REQUIRE(r.frames.size() == 71);
        IkState s;
        int rubbing = 0, together = 0, bent = 0;
        for (const Frame& f : r.frames) {
            REQUIRE(checkArmGeometry(f) == FrameDefect::none);
            const JointVector q = armAngles(f, s);
            if (f.time_s < 0.65) continue;
            ++rubbing;
            const double torso = at(f, Joint::torso).x();
            if ((at(f, Joint::left_hand) - at(f, Joint::right_hand)).norm() < 0.25 &&
                at(f, Joint::left_hand).x() < torso - 0.1 &&
                at(f, Joint::right_hand).x() < torso - 0.1)
                ++together;
            if (deg(q(3)) < -45.0 && deg(q(7)) > 45.0) ++bent;
        }
        INFO("A034: hands together in front in " << together << ", elbows bent in " << bent
                                                 << " of " << rubbing << " frames after 0.65 s");
        CHECK(together >= rubbing * 9 / 10);
        CHECK(bent >= rubbing * 9 / 10);
        CHECK((at(r.frames[0], Joint::left_hand) - at(r.frames[0], Joint::right_hand)).norm() >
              0.3);
    }
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string ntuSample() {
    std::string s = "1\r\n1\r\n72057594037932033 0 1 1 1 1 0 0.01 -0.25 2\r\n25\r\n";
    for (int j = 0; j < 25; ++j)
        s += "0.72 0." + std::to_string(10 + j) + " 3.56 336.5 192.8 1184.5 489.4 0 0 0 0 2\r\n";
    return s;
}

}  // namespace
OBC_FORMAT_SAMPLE("ntu-skeleton", ntuSample);
