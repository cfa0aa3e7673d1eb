// The registry of formats and detection: names, order, sniffers, and how a format was told.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;

std::vector<testing::FormatSample>& testing::formatSamples() {
    static std::vector<FormatSample> all;
    return all;
}

namespace {

// The samples of the formats without a test file of their own (obc's CSV formats, read by
// WideCsv; the ROS bag reader, tested by tests/cli/t_rosbag.sh); every other format's test
// file registers its own.
std::string skeletonCsvSample() {
    std::string s = "time";
    for (const char* j : {"left_shoulder", "left_elbow", "left_hand", "right_shoulder",
                          "right_elbow", "right_hand"})
        for (const char* a : {"_x", "_y", "_z"}) s += std::string(",") + j + a;
    s += "\n0";
    for (int i = 0; i < 18; ++i) s += ",0." + std::to_string(10 + i);
    return s + "\n";
}

std::string anglesSample() {
    return "time,LShoulderPitch,LShoulderRoll,LElbowYaw,LElbowRoll,RShoulderPitch,"
           "RShoulderRoll,RElbowYaw,RElbowRoll\n0,0.5,0.4,-0.1,-0.3,1,-0.6,0.4,0.8\n";
}

/// A bag of one message holding one frame's 15 transforms (python3-rosbag wrote it).
std::string rosbagSample() { return testing::sourceFile("tests/fuzz/corpus/rosbag/one_frame.bag"); }

}  // namespace
OBC_FORMAT_SAMPLE("skeleton-csv", skeletonCsvSample);
OBC_FORMAT_SAMPLE("angles-csv", anglesSample);
OBC_FORMAT_SAMPLE("rosbag", rosbagSample);

namespace {

struct Sample {
    std::string format;
    std::string text;
    int frames = 1;  ///< how many frames the sample holds
};

/// The registered sample of each format, in the registry's order; the test fails for a format
/// with no sample or two.
std::vector<Sample> samples() {
    std::vector<Sample> out;
    for (const FormatSpec& f : formats()) {
        int found = 0;
        for (const testing::FormatSample& s : testing::formatSamples())
            if (s.format == f.name) {
                out.push_back({s.format, s.text(), s.frames});
                ++found;
            }
        INFO("the samples registered for " << f.name << " (OBC_FORMAT_SAMPLE in its test file)");
        REQUIRE(found == 1);
    }
    REQUIRE(out.size() == testing::formatSamples().size());  // no sample of an unknown format
    return out;
}

/// The registered sample of `format`.
std::string sampleOf(const std::string& format) {
    for (const testing::FormatSample& s : testing::formatSamples())
        if (s.format == format) return s.text();
    FAIL("no sample of " << format);
    return {};
}

}  // namespace

TEST_CASE("the formats are registered in detection order, with one-line summaries",
          "[registry]") {
    const auto& list = formats();
    const std::vector<Sample> all = samples();
    REQUIRE(list.size() == all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        INFO(all[i].format);
        CHECK(list[i].name == all[i].format);
        CHECK(!list[i].summary.empty());
        CHECK(list[i].summary.find('\n') == std::string::npos);
        CHECK(list[i].summary.size() <= 80);
        CHECK(list[i].sniff);
        CHECK(list[i].make);
    }
}

TEST_CASE("each sample is sniffed by its own format only (skeleton-json, last, takes any JSON)",
          "[registry]") {
    for (const Sample& s : samples()) {
        const bool json = s.text[0] == '{' || s.text[0] == '[';
        for (const FormatSpec& f : formats()) {
            INFO("sample " << s.format << ", sniffer " << f.name);
            CHECK(f.sniff(s.text) == (f.name == s.format || (json && f.name == "skeleton-json")));
        }
    }
}

TEST_CASE("openReader detects each format by content, says so in its info, and reads a frame",
          "[registry]") {
    for (const Sample& s : samples()) {
        INFO(s.format);
        auto in = InputFile::fromMemory(s.text, "<sample>");
        auto r = openReader(*in, ReaderOptions{});
        Frame f;
        for (int k = 0; k < s.frames; ++k) {
            REQUIRE(r->next(f));
            if (r->kind() == FrameKind::skeleton)
                CHECK((f.present & kArmJointMask) == kArmJointMask);
        }
        CHECK_FALSE(r->next(f));
        CHECK(r->info().format == s.format);
        CHECK(r->info().detected_by == "content");
    }
}

TEST_CASE("openReader says when the format came from --format or from the extension",
          "[registry]") {
    const std::string text = sampleOf("msr-action3d");  // fromMemory does not copy
    ReaderOptions o;
    o.format = "msr-action3d";
    auto given = InputFile::fromMemory(text, "<sample>");
    auto r = openReader(*given, o);
    CHECK(r->info().detected_by == "--format");
    // no sniffer knows this text: a .txt file goes to the first format with that extension
    const std::string headless = "nothing a sniffer knows\n";
    auto by_ext = InputFile::fromMemory(headless, "capture.txt");
    auto r_ext = openReader(*by_ext, ReaderOptions{});
    CHECK(r_ext->info().format == "kinect1-sdk");
    CHECK(r_ext->info().detected_by == "extension");
    auto unknown = InputFile::fromMemory(headless, "capture.obc-test-unknown");
    CHECK_THROWS_AS(openReader(*unknown, ReaderOptions{}), DataError);
    o.format = "msr-action4d";
    CHECK_THROWS_AS(openReader(*given, o), Error);
}

TEST_CASE("a dataset reader chosen by --format fails on another format with a DataError",
          "[registry]") {
    ReaderOptions o;
    o.format = "msr-action3d";
    const std::string text = sampleOf("kinect1-sdk");  // fromMemory does not copy
    auto in = InputFile::fromMemory(text, "<sample>");
    auto r = openReader(*in, o);
    Frame f;
    try {
        r->next(f);
        FAIL("no DataError");
    } catch (const DataError& e) {
        CHECK(e.info().line == 1);
        CHECK(e.info().hint.find("kinect1-sdk") != std::string::npos);
    }
}

TEST_CASE("options a format ignores are reported", "[registry]") {
    ReaderOptions o;
    o.user = 1;  // the sample's user: used, not ignored
    o.body = "7";
    o.joint_map = "left_shoulder=x";
    o.marker_map = "left_shoulder=LSHO";
    o.rate_hz = 20;
    o.hand_joint = true;
    const std::string text = sampleOf("ros-tf-csv");
    auto in = InputFile::fromMemory(text, "<sample>");
    auto r = openReader(*in, o);
    Frame f;
    while (r->next(f)) {
    }
    const auto& w = r->info().warnings;
    auto has = [&](const char* s) {
        for (const auto& x : w)
            if (x.find(s) == 0) return true;
        return false;
    };
    CHECK(has("--rate ignored"));
    CHECK(has("--body ignored"));
    CHECK(has("--hand-joint ignored"));
    CHECK_FALSE(has("--user ignored"));
    CHECK(has("--joint-map ignored: it applies to bvh only"));
    CHECK(has("--marker-map ignored: it applies to c3d only"));
}
