// Tests of src/pipeline/angle_stream.cpp: time checks and the gap policies.
#include <catch2/catch.hpp>
#include <cmath>

#include "obc/angle_stream.hpp"
#include "obc/error.hpp"
#include "obc/ik.hpp"

using namespace obc;

namespace {
/// A reader of prepared frames.
struct ListReader : FrameReader {
    std::vector<Frame> frames;
    std::size_t i = 0;
    ReaderInfo inf;
    FrameKind kind() const override { return FrameKind::skeleton; }
    bool next(Frame& out) override {
        if (i == frames.size()) return false;
        out = frames[i++];
        return true;
    }
    const ReaderInfo& info() const override { return inf; }
};

JointVector pose(double a) {
    JointVector q;
    q << a, 0.3, 0.2, -0.5, a, -0.3, -0.2, 0.5;
    return q;
}

Frame frameAt(double t, double a, long line) {
    Frame f = skeletonFromAngles(pose(a));
    f.time_s = t;
    f.line = line;
    return f;
}

std::vector<AngleSample> drain(ListReader& r, PipelineOptions o = {}) {
    AngleStream s(r, "test", o);
    std::vector<AngleSample> out;
    AngleSample a;
    while (s.next(a)) out.push_back(a);
    return out;
}
}  // namespace

TEST_CASE("time going backwards is an error naming the line", "[stream]") {
    ListReader r;
    r.frames = {frameAt(0.0, 0.1, 2), frameAt(1.0, 0.1, 3), frameAt(0.5, 0.1, 4)};
    try {
        drain(r);
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().line == 4);
        CHECK(std::string(e.what()).find("backwards") != std::string::npos);
        CHECK(e.code() == ExitCode::data);
    }
}

TEST_CASE("a repeated timestamp drops the frame, warns and counts it", "[stream]") {
    ListReader r;
    r.frames = {frameAt(0.0, 0.1, 2), frameAt(0.0, 0.9, 3), frameAt(0.1, 0.1, 4)};
    AngleStream s(r, "test", PipelineOptions{});
    AngleSample a;
    int n = 0;
    while (s.next(a)) ++n;
    CHECK(n == 2);
    CHECK(s.stats().dropped.at("repeated timestamp") == 1);
    REQUIRE(s.stats().warnings.size() == 1);
    CHECK(s.stats().warnings[0].find("test:3") == 0);
}

TEST_CASE("interpolate: a dropout between two good frames is interpolated in angle space", "[stream]") {
    ListReader r;
    r.frames = {frameAt(0.0, 0.0, 2), frameAt(0.1, 0.5, 3), frameAt(0.2, 0.5, 4), frameAt(0.4, 1.0, 5)};
    for (int k : {1, 2}) r.frames[static_cast<std::size_t>(k)].joints[static_cast<int>(Joint::left_elbow)] = Vec3::Zero();
    PipelineOptions o;
    AngleStream s(r, "test", o);
    std::vector<AngleSample> out;
    AngleSample a;
    while (s.next(a)) out.push_back(a);
    REQUIRE(out.size() == 4);
    CHECK(out[1].human(0) == Approx(0.25).epsilon(1e-12));  // a quarter of the way from 0 to 1
    CHECK(out[2].human(0) == Approx(0.5).epsilon(1e-12));
    CHECK(out[1].repaired);
    CHECK(s.stats().repaired.at("interpolated") == 2);
    REQUIRE(s.stats().gap_runs.size() == 1);
    CHECK(s.stats().gap_runs[0].first_line == 3);
    CHECK(s.stats().gap_runs[0].last_line == 4);
    CHECK(s.stats().gap_runs[0].reason == "all-zero joint");
}

TEST_CASE("hold, drop and error policies", "[stream]") {
    auto make = [] {
        ListReader r;
        r.frames = {frameAt(0.0, 0.2, 2), frameAt(0.1, 0.5, 3), frameAt(0.2, 0.8, 4)};
        r.frames[1].joints[static_cast<int>(Joint::right_hand)].y() = std::nan("");
        return r;
    };
    PipelineOptions o;
    {
        ListReader r = make();
        o.gaps = GapPolicy::hold;
        auto out = drain(r, o);
        REQUIRE(out.size() == 3);
        CHECK(out[1].human(0) == Approx(0.2));
    }
    {
        ListReader r = make();
        o.gaps = GapPolicy::drop;
        auto out = drain(r, o);
        REQUIRE(out.size() == 2);
        CHECK(out[1].time_s == 0.2);
    }
    {
        ListReader r = make();
        o.gaps = GapPolicy::error;
        CHECK_THROWS_AS(drain(r, o), DataError);
    }
}

TEST_CASE("a leading dropout is dropped, a trailing one held; no usable frame is an error", "[stream]") {
    ListReader r;
    r.frames = {frameAt(0.0, 0.2, 2), frameAt(0.1, 0.5, 3), frameAt(0.2, 0.8, 4)};
    r.frames[0].present = 0;
    r.frames[2].joints[static_cast<int>(Joint::left_shoulder)] = r.frames[2].joints[static_cast<int>(Joint::right_shoulder)];
    auto out = drain(r);
    REQUIRE(out.size() == 2);
    CHECK(out[0].time_s == 0.1);
    CHECK(out[0].t_s == Approx(0.1));  // elapsed time still counts from the first frame read
    CHECK(out[1].human(0) == Approx(0.5));

    ListReader none;
    none.frames = {frameAt(0.0, 0.2, 2)};
    none.frames[0].present = 0;
    CHECK_THROWS_AS(drain(none), DataError);
}

TEST_CASE("frames less than 1 ms after the previous used one are dropped, warned and counted", "[stream]") {
    ListReader r;
    // 0, then three frames within 1 ms of it, then 1 ms after 0 (kept), then 1.5 ms
    // (0.5 ms after the kept one: dropped), then 2.0005 ms (1.0005 ms after: kept)
    r.frames = {frameAt(0.0, 0.1, 2),    frameAt(1e-17, 0.1, 3),   frameAt(5e-4, 0.1, 4),
                frameAt(9.99e-4, 0.1, 5), frameAt(1e-3, 0.1, 6),   frameAt(1.5e-3, 0.1, 7),
                frameAt(2.0005e-3, 0.1, 8)};
    PipelineOptions o;
    AngleStream s(r, "close.csv", o);
    std::vector<double> t;
    AngleSample a;
    while (s.next(a)) t.push_back(a.t_s);
    REQUIRE(t.size() == 3);
    CHECK(t[0] == 0.0);
    CHECK(t[1] == 1e-3);
    CHECK(t[2] == 2.0005e-3);
    CHECK(s.stats().dropped.at("less than 0.001 s after the previous frame") == 4);
    REQUIRE(s.stats().warnings.size() == 3);  // the first three, with their lines
    CHECK(s.stats().warnings[0] ==
          "close.csv:3: dropped a frame at 1e-17 s, less than 0.001 s after line 2 at 0 s");
    CHECK(s.stats().intervals.count() == 2);
}

TEST_CASE("a --rate 1000 grid keeps every frame though its steps round below 1 ms", "[stream]") {
    ListReader r;
    for (int i = 0; i < 2000; ++i) r.frames.push_back(frameAt(i * (1.0 / 1000.0), 0.1, i + 2));
    CHECK(drain(r).size() == 2000);
}

TEST_CASE("a frame more than 1e9 s after the first is an error naming its line", "[stream]") {
    ListReader r;
    r.frames = {frameAt(5.0, 0.1, 2), frameAt(5.0 + 1e9, 0.1, 3), frameAt(5.0 + 2e9, 0.1, 4)};
    try {
        drain(r);
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().line == 4);
        CHECK(e.info().file == "test");
        CHECK(e.info().bound == "must be at most 1e+09 s after the first frame (at 5 s)");
    }
}

TEST_CASE("ShoulderPitch is continuous across +-180 degrees: an arm swung behind the back", "[stream]") {
    // ShoulderPitch from 150 to 210 degrees and back, 30 Hz: past horizontal behind the back,
    // where the IK's atan2 wraps to -180
    ListReader r;
    for (int i = 0; i <= 120; ++i) {
        const double a = (180.0 + 30.0 * std::sin(2.0 * M_PI * i / 60.0)) * M_PI / 180.0;
        r.frames.push_back(frameAt(i / 30.0, a, i + 2));
    }
    const auto out = drain(r);
    REQUIRE(out.size() == 121);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double want = (180.0 + 30.0 * std::sin(2.0 * M_PI * static_cast<double>(i) / 60.0)) * M_PI / 180.0;
        for (const int j : {0, 4}) {
            INFO("frame " << i << " joint " << j);
            // the same angle up to whole turns (the first frame, at 180 exactly, picks a side) ...
            const double turns = (out[i].human(j) - want) / (2.0 * M_PI);
            CHECK(std::abs(turns - std::round(turns)) < 1e-9);
            // ... and continuous: no step of a turn, no flip from one limit's side to the other
            if (i > 0) CHECK(std::abs(out[i].human(j) - out[i - 1].human(j)) < 0.1);
        }
    }
    // within the limits, the representative there; outside, the one within half a turn of the
    // previous pitch clipped to the limits: no drift by whole turns
    CHECK(shoulderPitchNear(-3.0, 2.0, -2.0857, 2.0857) == Approx(2.0 * M_PI - 3.0));
    CHECK(shoulderPitchNear(-3.0, -2.0, -2.0857, 2.0857) == Approx(-3.0));
    CHECK(shoulderPitchNear(-3.0, 9.0, -2.0857, 2.0857) == Approx(2.0 * M_PI - 3.0));
    CHECK(shoulderPitchNear(1.7, -1.7, -2.0857, 2.0857) == Approx(1.7));  // reachable: as it is
    CHECK(shoulderPitchNear(1.7 + 2.0 * M_PI, 0.0, -2.0857, 2.0857) == Approx(1.7));
}
