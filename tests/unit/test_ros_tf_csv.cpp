// ros-tf-csv reader: `rostopic echo -p /tf` of openni_tracker output.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/numbers.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;

namespace {

const testing::FormatUnderTest reader{"ros-tf-csv", "tf.csv"};

using testing::Read;

const std::string kHeader = testing::kRosTfCsvHeader;

/// openni_tracker's publishing order (its names: left_* is the subject's right).
const char* const kTracker[15] = {"head",       "neck",           "torso",       "left_shoulder",
                                  "left_elbow", "left_hand",      "right_shoulder", "right_elbow",
                                  "right_hand", "left_hip",       "left_knee",   "left_foot",
                                  "right_hip",  "right_knee",     "right_foot"};

/// Tracker joint i of user u at (2 + 0.01 i + u, 0.1 i - 0.7, 0.05 i).
Vec3 pos(int i, int user) { return Vec3(2.0 + 0.01 * i + user, 0.1 * i - 0.7, 0.05 * i); }

std::string fields(const Vec3& p) {
    std::string s;
    for (int a = 0; a < 3; ++a) {
        s += ',';
        appendNumber(s, p(a));
    }
    return s;
}

std::string row(long long receipt_ns, long long stamp_ns, const std::string& child, const Vec3& p) {
    return std::to_string(receipt_ns) + ",17," + std::to_string(stamp_ns) +
           ",/openni_depth_frame," + child + fields(p) + ",0.5,0.5,0.5,0.5\n";
}

/// One tracker cycle for a user: 15 rows, stamp `stamp_ns`, joints `from`..`to`.
std::string cycle(int user, long long stamp_ns, int from = 0, int to = 15,
                  const std::string& prefix = "/", bool suffix = true) {
    std::string s;
    for (int i = from; i < to; ++i)
        s += row(stamp_ns + 1000 * (i + 1), stamp_ns,
                 prefix + kTracker[i] + (suffix ? "_" + std::to_string(user) : std::string()),
                 pos(i, user));
    return s;
}

using testing::at;

long long skippedWith(const ReaderInfo& info, const std::string& part) {
    for (const auto& [reason, n] : info.skipped)
        if (reason.find(part) != std::string::npos) return n;
    return 0;
}

}  // namespace

TEST_CASE("ros-tf-csv: frames of 15 joints, stamps in ns, sides exchanged", "[ros-tf-csv]") {
    const long long t0 = 1392140000123456789LL;
    const Read r = reader.read(kHeader + cycle(1, t0) + cycle(1, t0 + 33333333));
    REQUIRE(r.frames.size() == 2);
    const Frame& f = r.frames[0];
    CHECK(f.time_s == 1392140000.0 + 0.123456789);
    CHECK(r.frames[1].time_s == 1392140000.0 + 0.156790122);
    CHECK(f.line == 2);
    CHECK(r.frames[1].line == 17);
    CHECK(f.present == kAllJointMask);
    CHECK(at(f, Joint::head) == pos(0, 1));
    CHECK(at(f, Joint::neck) == pos(1, 1));
    CHECK(at(f, Joint::torso) == pos(2, 1));
    // the tracker's left_* frames are the subject's right side
    CHECK(at(f, Joint::right_shoulder) == pos(3, 1));
    CHECK(at(f, Joint::right_elbow) == pos(4, 1));
    CHECK(at(f, Joint::right_hand) == pos(5, 1));
    CHECK(at(f, Joint::left_shoulder) == pos(6, 1));
    CHECK(at(f, Joint::left_elbow) == pos(7, 1));
    CHECK(at(f, Joint::left_hand) == pos(8, 1));
    CHECK(at(f, Joint::right_hip) == pos(9, 1));
    CHECK(at(f, Joint::right_knee) == pos(10, 1));
    CHECK(at(f, Joint::right_foot) == pos(11, 1));
    CHECK(at(f, Joint::left_hip) == pos(12, 1));
    CHECK(at(f, Joint::left_knee) == pos(13, 1));
    CHECK(at(f, Joint::left_foot) == pos(14, 1));
    CHECK(r.info.format == "ros-tf-csv");
    CHECK(r.info.body == "user 1 (the first seen)");
    REQUIRE(r.info.joint_map.size() == 15);
    CHECK(r.info.joint_map[3] == std::make_pair(std::string("left_shoulder"),
                                                std::string("right_shoulder_N")));
    CHECK(r.info.joint_map[8] ==
          std::make_pair(std::string("right_hand"), std::string("left_hand_N")));
    CHECK(r.info.axes.find("exchanged") != std::string::npos);
    CHECK(r.info.skipped.empty());
    CHECK(r.info.warnings.empty());
}

TEST_CASE("ros-tf-csv: the subject's raised right arm reads as the right arm", "[ros-tf-csv]") {
    JointVector q;
    q << 1.5, 0.15, -0.4, -0.3, -1.2, -0.4, 0.6, 0.9;  // left hangs, right raised
    const Frame c = skeletonFromAngles(q, 0.2);
    std::string text = kHeader;
    for (int i = 0; i < 15; ++i) {
        // the tracker publishes the anatomical joint under the other side's name
        static const Joint anatomical[15] = {
            Joint::head,          Joint::neck,        Joint::torso,     Joint::right_shoulder,
            Joint::right_elbow,   Joint::right_hand,  Joint::left_shoulder, Joint::left_elbow,
            Joint::left_hand,     Joint::right_hip,   Joint::right_knee, Joint::right_foot,
            Joint::left_hip,      Joint::left_knee,   Joint::left_foot};
        text += row(100 + i, 100, std::string(kTracker[i]) + "_1",
                    c.joints[static_cast<std::size_t>(anatomical[i])]);
    }
    const Read r = reader.read(text);
    REQUIRE(r.frames.size() == 1);
    IkState s;
    REQUIRE(checkArmGeometry(r.frames[0]) == FrameDefect::none);
    const JointVector back = armAngles(r.frames[0], s);
    for (int i = 0; i < 8; ++i) CHECK(back(i) == Approx(q(i)).margin(1e-12));
    CHECK(back(4) < 0.0);  // RShoulderPitch: raised
    CHECK(std::abs(back(0) - M_PI / 2) < 0.2);  // LShoulderPitch: hanging
}

TEST_CASE("ros-tf-csv: users, camera frames and old unsuffixed names", "[ros-tf-csv]") {
    const std::string camera = row(5, 5, "/camera_link", Vec3(0, 0, 0)) +
                               row(6, 6, "/openni_rgb_optical_frame", Vec3(0, 0.02, 0));
    // two users interleaved cycle by cycle, camera frames in between
    const std::string text = kHeader + camera + cycle(2, 1000000000) + cycle(1, 1000000000) +
                             camera + cycle(2, 1033000000) + cycle(1, 1033000000);
    SECTION("the first user seen") {
        const Read r = reader.read(text);
        REQUIRE(r.frames.size() == 2);
        CHECK(at(r.frames[0], Joint::head) == pos(0, 2));
        CHECK(r.info.body == "user 2 (the first seen); other users seen: 1 (--user selects)");
        REQUIRE(r.info.warnings.size() == 1);
        CHECK(r.info.warnings[0] ==
              "4 transforms of other frames ignored (/camera_link, /openni_rgb_optical_frame)");
    }
    SECTION("--user 1") {
        ReaderOptions o;
        o.user = 1;
        const Read r = reader.read(text, o);
        REQUIRE(r.frames.size() == 2);
        CHECK(at(r.frames[1], Joint::head) == pos(0, 1));
        CHECK(r.frames[1].time_s == 1.0 + 0.033);
        CHECK(r.info.body.find("user 1 (--user)") == 0);
    }
    SECTION("--user 3: an error naming the users the file has") {
        ReaderOptions o;
        o.user = 3;
        const DataErrorInfo e = reader.error(text, o);
        CHECK(e.file == "tf.csv");
        CHECK(e.quantity == "user (--user)");
        CHECK(e.value == "3");
        CHECK(e.bound == "has no joints in the file");
        CHECK(e.hint == "its users are 1, 2");
        o.user = 99;
        CHECK(reader.error(kHeader + cycle(1, 1000000000), o).hint == "its user is 1");
        CHECK(reader.error(kHeader + camera, o).hint.find("no openni_tracker joints of any user") !=
              std::string::npos);
    }
    SECTION("no user suffix and no leading slash (older openni_tracker)") {
        const Read r = reader.read(kHeader + cycle(1, 5000, 0, 15, "", false) +
                                cycle(1, 6000, 0, 15, "/", false));
        REQUIRE(r.frames.size() == 2);
        CHECK(at(r.frames[1], Joint::right_hand) == pos(5, 1));
        CHECK(r.info.body == "user 1 (the first seen)");
    }
}

TEST_CASE("ros-tf-csv: incomplete frames", "[ros-tf-csv]") {
    SECTION("joints before the first head are skipped") {
        const Read r = reader.read(kHeader + cycle(1, 1000, 6, 15) + cycle(1, 2000));
        REQUIRE(r.frames.size() == 1);
        CHECK(r.frames[0].time_s == 2e-6);
        CHECK(skippedWith(r.info, "before the first head") == 1);
    }
    SECTION("a joint missing: the next head closes the frame without it") {
        const std::string c = cycle(1, 1000);
        std::string without;  // drop the tracker's right_elbow (the subject's left elbow)
        std::size_t p = 0;
        for (int i = 0; i < 15; ++i) {
            const std::size_t e = c.find('\n', p) + 1;
            if (i != 7) without += c.substr(p, e - p);
            p = e;
        }
        const Read r = reader.read(kHeader + without + cycle(1, 2000));
        REQUIRE(r.frames.size() == 2);
        CHECK(r.frames[0].present == (kAllJointMask & ~jointBit(Joint::left_elbow)));
        CHECK(std::isnan(at(r.frames[0], Joint::left_elbow).x()));
        CHECK(checkArmGeometry(r.frames[0]) == FrameDefect::missing_joint);
        CHECK(r.frames[1].present == kAllJointMask);
        REQUIRE(r.info.warnings.size() == 1);
        CHECK(r.info.warnings[0].find("1 frames lacked some joints") == 0);
    }
    SECTION("a lost head: a repeated joint starts the next frame") {
        const Read r = reader.read(kHeader + cycle(1, 1000, 0, 10) + cycle(1, 2000, 1, 15));
        REQUIRE(r.frames.size() == 2);
        CHECK(r.frames[0].time_s == 1e-6);
        CHECK(r.frames[1].time_s == 2e-6);
        CHECK((r.frames[1].present & jointBit(Joint::head)) == 0);
        CHECK(at(r.frames[1], Joint::neck) == pos(1, 1));
    }
    SECTION("the file ends inside a frame") {
        const Read r = reader.read(kHeader + cycle(1, 1000) + cycle(1, 2000, 0, 5));
        REQUIRE(r.frames.size() == 2);
        // the tracker's first five: head, neck, torso, left_shoulder, left_elbow (the subject's
        // right shoulder and elbow)
        CHECK(r.frames[1].present == (jointBit(Joint::head) | jointBit(Joint::neck) |
                                      jointBit(Joint::torso) | jointBit(Joint::right_shoulder) |
                                      jointBit(Joint::right_elbow)));
    }
}

TEST_CASE("ros-tf-csv: stamps, receipt times and several transforms a row", "[ros-tf-csv]") {
    SECTION("a zero stamp falls back to %time") {
        std::string t = kHeader;
        for (int i = 0; i < 15; ++i)
            t += row(7000000000LL + i, 0, std::string("/") + kTracker[i] + "_1", pos(i, 1));
        const Read r = reader.read(t);
        REQUIRE(r.frames.size() == 1);
        CHECK(r.frames[0].time_s == 7.0);
    }
    SECTION("time going back drops the frame") {
        const Read r = reader.read(kHeader + cycle(1, 2000) + cycle(1, 1000) + cycle(1, 3000));
        REQUIRE(r.frames.size() == 2);
        CHECK(r.frames[1].time_s == 3e-6);
        CHECK(skippedWith(r.info, "time lower") == 1);
    }
    SECTION("two transforms a row") {
        std::string header = kHeader.substr(0, kHeader.size() - 1);
        std::string second = header.substr(header.find(',') + 1);
        for (std::size_t p; (p = second.find("transforms0")) != std::string::npos;)
            second.replace(p, 11, "transforms1");
        std::string t = header + "," + second + "\n";
        for (int i = 0; i < 15; i += 2) {
            std::string r1 = row(100, 100, std::string(kTracker[i]) + "_1", pos(i, 1));
            r1.pop_back();
            if (i + 1 < 15) {
                std::string r2 = row(100, 100, std::string(kTracker[i + 1]) + "_1", pos(i + 1, 1));
                r1 += r2.substr(r2.find(','));
            } else {
                r1 += "\n";
            }
            t += r1;
            if (t.back() != '\n') t += "\n";
        }
        const Read r = reader.read(t);
        REQUIRE(r.frames.size() == 1);
        CHECK(r.frames[0].present == kAllJointMask);
        CHECK(at(r.frames[0], Joint::left_foot) == pos(14, 1));
        CHECK(at(r.frames[0], Joint::left_hip) == pos(12, 1));
    }
}

TEST_CASE("ros-tf-csv rejects malformed input with the line", "[ros-tf-csv]") {
    SECTION("no header") {
        const auto e = reader.error(cycle(1, 1000));
        CHECK(e.line == 1);
        CHECK(e.quantity == "header");
    }
    SECTION("a header without translation columns") {
        const auto e = reader.error("%time,field.transforms0.child_frame_id\n");
        CHECK(e.line == 1);
        CHECK(e.value == "'field.transforms0.transform.translation.x'");
    }
    SECTION("a translation that is not a number") {
        std::string t = kHeader + cycle(1, 1000);
        const std::size_t l4 = t.find("/torso_1,") + 9;
        t.replace(l4, 1, "abc");
        const auto e = reader.error(t);
        CHECK(e.line == 4);
        CHECK(e.quantity == "column 'field.transforms0.transform.translation.x'");
    }
    SECTION("a line cut short") {
        std::string t = kHeader + cycle(1, 1000);
        t = t.substr(0, t.rfind(",/openni_depth_frame")) + "\n";
        const auto e = reader.error(t);
        CHECK(e.line == 16);
        CHECK(e.quantity == "number of fields");
    }
    SECTION("a stamp that is not an integer") {
        std::string t = kHeader + row(1, 1, "/head_1", pos(0, 1));
        t.replace(t.find(",17,1,") + 4, 1, "1.5");
        const auto e = reader.error(t);
        CHECK(e.line == 2);
        CHECK(e.quantity == "column 'field.transforms0.header.stamp' [ns]");
    }
    SECTION("a user id beyond 64 bits") {
        const auto e = reader.error(kHeader + row(1, 1, "/head_99999999999999999999", pos(0, 1)));
        CHECK(e.line == 2);
    }
    SECTION("an empty file") {
        const auto e = reader.error("");
        CHECK(e.quantity == "header");
    }
}

TEST_CASE("ros-tf-csv sniffs the rostopic header", "[ros-tf-csv]") {
    const auto& spec = reader.spec();
    CHECK(spec.sniff(kHeader + cycle(1, 1000)));
    CHECK(spec.sniff("\xEF\xBB\xBF" + kHeader));
    CHECK_FALSE(spec.sniff("time,head_x,head_y\n"));
    CHECK_FALSE(spec.sniff("%time,field.data\n1,2\n"));
    CHECK(spec.extensions.empty());
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string rosSample() {
    std::string s = obc::testing::kRosTfCsvHeader;
    const char* names[15] = {"head",       "neck",      "torso",      "left_shoulder",
                             "left_elbow", "left_hand", "right_shoulder", "right_elbow",
                             "right_hand", "left_hip",  "left_knee",  "left_foot",
                             "right_hip",  "right_knee", "right_foot"};
    for (int i = 0; i < 15; ++i)
        s += "1000,1,1000,/openni_depth_frame,/" + std::string(names[i]) + "_1,2.0,0." +
             std::to_string(10 + i) + ",0.5,0,0,0,1\n";
    return s;
}

}  // namespace
OBC_FORMAT_SAMPLE("ros-tf-csv", rosSample);
