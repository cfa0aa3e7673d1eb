// skeleton-json reader: what it says of inputs that are not its frames (MediaPipe's landmarks
// written as a bare array, a document with a large member besides "frames").
#include <catch2/catch.hpp>

#include <string>

#include "obc/error.hpp"
#include "obc/input.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;

namespace {

const testing::FormatUnderTest kFormat{"skeleton-json", "frames.json"};

/// The DataError of reading `text` as `obc fit` does, without --format.
DataErrorInfo detectedError(const std::string& text) {
    try {
        auto in = InputFile::fromMemory(text, "frames.json");
        auto r = openReader(*in, {});
        CHECK(r->info().format == "skeleton-json");
        Frame f;
        while (r->next(f)) {
        }
    } catch (const DataError& e) {
        return e.info();
    }
    FAIL("no DataError");
    return {};
}

std::string landmarks(double x0) {
    std::string s = "[";
    for (int i = 0; i < 33; ++i)
        s += std::string(i ? "," : "") + "{\"x\":" + std::to_string(x0 + 0.01 * i) +
             ",\"y\":" + std::to_string(0.1 + 0.02 * i) + ",\"z\":-0.05,\"visibility\":0.97}";
    return s + "]";
}

const std::string kFrame = R"({"time": 0, "left_shoulder": [2, 0.2, 1.4], "left_elbow": [2, 0.3, 1.2]})";

}  // namespace

TEST_CASE("skeleton-json: MediaPipe's image landmarks without --format get a hint", "[skeleton-json]") {
    const DataErrorInfo e = detectedError("[" + landmarks(0.4) + ",\n" + landmarks(0.41) + "]\n");
    CHECK(e.quantity == "frame");
    CHECK(e.value == "array");
    CHECK(e.bound == "must be a JSON object");
    CHECK_THAT(e.hint, Catch::Contains("looks like MediaPipe Pose's normalized image landmarks"));
    CHECK_THAT(e.hint, Catch::Contains("obc needs its world landmarks (pose_world_landmarks, metres)"));
    CHECK_THAT(e.hint, Catch::EndsWith("read with --format mediapipe"));
    // another array is told only that a frame is an object
    CHECK(detectedError("[[1, 2, 3]]").hint.empty());
}

TEST_CASE("skeleton-json: a member besides \"frames\" over the bound is named as one",
          "[skeleton-json]") {
    const std::string big = "{\"blob\": \"" + std::string(std::size_t{3} << 19, 'a') + "\"}";
    SECTION("before the frames") {
        const DataErrorInfo e =
            kFormat.error("{\"meta\": " + big + ",\n\"frames\": [" + kFrame + "]}\n");
        CHECK(e.quantity == "JSON value in the first object");
        CHECK(e.value == "longer than 1048576 bytes");
        CHECK(e.bound == "a frame, and a top-level member other than \"frames\" (even one obc "
                         "ignores), must be smaller than that");
        CHECK(e.line == 1);
    }
    SECTION("after the frames") {
        const DataErrorInfo e =
            kFormat.error("{\"frames\": [" + kFrame + "],\n\"meta\": " + big + "}\n");
        CHECK(e.quantity == "JSON value in the document");
        CHECK(e.line == 2);
    }
    SECTION("a small member is ignored") {
        const auto r = kFormat.read("{\"meta\": {\"blob\": \"abc\"}, \"frames\": [" + kFrame + "]}\n");
        CHECK(r.frames.size() == 1);
    }
    SECTION("a frame over the bound keeps its message") {
        const std::string long_frame = "{\"time\": 0, \"x\": \"" + std::string(std::size_t{3} << 19, 'a') + "\"}";
        const DataErrorInfo e = kFormat.error("[" + long_frame + "]");
        CHECK(e.quantity == "JSON value");
        CHECK(e.bound == "one frame must be smaller than that");
    }
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string skeletonJsonSample() {
    return R"({"time": 0, "left_shoulder": [2.5, -0.17, 1], "left_elbow": [2.4, -0.4, 1], )"
           R"("left_hand": [2.2, -0.5, 1.1], "right_shoulder": [2.4, 0.17, 1], )"
           R"("right_elbow": [2.4, 0.4, 1], "right_hand": [2.2, 0.5, 1.1]})"
           "\n";
}

}  // namespace
OBC_FORMAT_SAMPLE("skeleton-json", skeletonJsonSample);
