// Tests of src/pipeline/composer.cpp: window membership, composition, PI and limits in order.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "obc/composer.hpp"
#include "obc/error.hpp"

using namespace obc;

namespace {
struct Recorder : WindowSink {
    std::vector<WindowResult> windows;
    std::vector<std::vector<SampleOut>> samples;
    std::vector<EmptyWindows> empty;
    void onWindow(const WindowResult& w, const std::vector<SampleOut>& s) override {
        windows.push_back(w);
        samples.push_back(s);
    }
    void onEmpty(const EmptyWindows& e) override { empty.push_back(e); }
};

AngleSample at(double t, double value = 0.3) {
    AngleSample s;
    s.time_s = 100.0 + t;
    s.t_s = t;
    s.human = JointVector::Constant(value);
    s.human(3) = -value;  // keep LElbowRoll on its side
    return s;
}
}  // namespace

TEST_CASE("window membership: a sample exactly at 5 s belongs to window 0", "[composer]") {
    PipelineOptions o;
    Recorder rec;
    Composer c(o, {&rec});
    for (double t : {0.0, 2.5, 5.0, 5.0 + 1e-9, 10.0, 10.5}) c.add(at(t));
    c.finish();
    REQUIRE(rec.windows.size() == 3);
    CHECK(rec.windows[0].samples == 3);  // 0, 2.5, 5.0
    CHECK(rec.windows[1].samples == 2);  // 5+, 10.0
    CHECK(rec.windows[2].samples == 1);  // 10.5
    CHECK(rec.windows[0].start_s == 0.0);
    CHECK(rec.windows[0].end_s == 5.0);
    CHECK_FALSE(rec.windows[0].partial);
    CHECK(rec.windows[2].partial);  // 10.5 < 15
    CHECK(rec.samples[0][2].time_s == 105.0);  // outputs keep the input's own time
}

TEST_CASE("a gap longer than a window gives one report of empty windows, never a solve", "[composer]") {
    PipelineOptions o;
    Recorder rec;
    Composer c(o, {&rec});
    for (double t : {0.0, 1.0, 2.0}) c.add(at(t));
    for (double t : {31.0, 32.0}) c.add(at(t));
    c.finish();
    REQUIRE(rec.windows.size() == 2);
    CHECK(rec.windows[1].index == 6);  // 30 < 31 <= 35
    REQUIRE(rec.empty.size() == 1);
    CHECK(rec.empty[0].first == 1);
    CHECK(rec.empty[0].last == 5);
    CHECK(rec.empty[0].start_s == 5.0);
    CHECK(rec.empty[0].end_s == 30.0);
    CHECK(c.totals().empty_windows == 5);
}

TEST_CASE("an enormous jump in time does not loop over every empty window", "[composer]") {
    PipelineOptions o;
    Recorder rec;
    Composer c(o, {&rec});
    c.add(at(0.0));
    c.add(at(1e15));
    c.finish();
    REQUIRE(rec.empty.size() == 1);
    CHECK(rec.windows.back().index == rec.empty[0].last + 1);
}

TEST_CASE("composition, PI, clipping and speed limit run in that order per sample", "[composer]") {
    PipelineOptions o;
    o.library.frequencies_rad_s = {0.0};  // a constant primitive: composed = the window's mean
    Recorder rec;
    Composer c(o, {&rec});
    for (int i = 0; i <= 10; ++i) c.add(at(0.1 * i, 0.5));
    c.finish();
    REQUIRE(rec.samples.size() == 1);
    const auto& s = rec.samples[0];
    CHECK(s[0].composed(0) == Approx(0.5));
    CHECK(s[0].regulated(0) == Approx(0.075));  // kp * 0.5
    CHECK(s[0].command(0) == s[0].regulated(0));  // c_0 = p_0
    // LElbowRoll: composed -0.5, regulated -0.075 stays within [-1.5446, -0.0349]
    CHECK(s[0].command(3) == Approx(-0.075));
    // RElbowRoll is 0.5; its first regulated value 0.075 is inside [0.0349, 1.5446]
    CHECK(s[1].regulated(0) == Approx(0.075 + 0.15 * (0.5 - 0.075) + 0.00001 * 0.5));
}

TEST_CASE("the time base 'window' evaluates primitives from each window's start", "[composer]") {
    PipelineOptions a, w;
    w.time_base = TimeBase::window;
    Recorder ra, rw;
    Composer ca(a, {&ra}), cw(w, {&rw});
    for (int i = 0; i <= 300; ++i) {
        AngleSample s = at(i / 30.0);
        s.human(0) = std::sin(1.5 * s.t_s);
        ca.add(s);
        cw.add(s);
    }
    ca.finish();
    cw.finish();
    REQUIRE(ra.windows.size() == 2);
    // window 0 is the same; window 1 differs because the primitives restart at 5 s
    CHECK((ra.windows[0].solution.alpha - rw.windows[0].solution.alpha).norm() == Approx(0.0).margin(1e-12));
    CHECK((ra.windows[1].solution.alpha - rw.windows[1].solution.alpha).norm() > 1e-3);
    // independently: window 1 with primitives at t - 5 is the fit of a fresh fitter on t - 5
    WindowFitter f(w.library, w.max_condition);
    for (int i = 151; i <= 300; ++i) {
        const double t = i / 30.0;
        JointVector h = JointVector::Constant(0.3);
        h(3) = -0.3;
        h(0) = std::sin(1.5 * t);
        f.add(w.library.evaluate(t - 5.0), h);
    }
    CHECK((f.solve().alpha - rw.windows[1].solution.alpha).norm() < 1e-9);
}

TEST_CASE("blended windows are continuous at the boundaries, bounded by the target's own step", "[composer]") {
    // A smooth motion over 20 s at 30 Hz; windows of 2 s fitted with B-splines over their span
    // widened by 0.5 s, cross-faded. Without the blend the same fit jumps at the boundaries.
    auto run = [](double blend) {
        PipelineOptions o;
        o.window_s = 2.0;
        o.blend_s = blend;
        o.regulator = false;
        parsePrimitives("bspline:1", o.window_s + 2.0 * blend, o.library);
        Recorder rec;
        Composer c(o, {&rec});
        for (int i = 0; i <= 600; ++i) {
            AngleSample s = at(i / 30.0);
            s.human(0) = std::sin(1.1 * s.t_s) + 0.5 * std::sin(3.7 * s.t_s);
            c.add(s);
        }
        c.finish();
        double worst_boundary = 0.0, largest_target_step = 0.0;
        for (std::size_t k = 0; k < rec.samples.size(); ++k) {
            const auto& w = rec.samples[k];
            for (std::size_t i = 1; i < w.size(); ++i)
                largest_target_step = std::max(largest_target_step, std::abs(w[i].human(0) - w[i - 1].human(0)));
            if (k > 0)
                worst_boundary = std::max(worst_boundary, std::abs(w.front().composed(0) - rec.samples[k - 1].back().composed(0)));
        }
        REQUIRE(rec.windows.size() == 10);
        if (blend == 0.0) CHECK(c.totals().blend_bounded == 0);  // no blend, no bound
        return std::make_pair(worst_boundary, largest_target_step);
    };
    const auto [blended, step] = run(0.5);
    const auto [plain, step2] = run(0.0);
    CHECK(blended <= step);
    CHECK(plain > 1.5 * step2);  // the same fit without the blend does jump
}

TEST_CASE("blended fits of sparse, irregular samples step no further than the target itself (seeded)", "[composer]") {
    // UTKinect-like: frames 0.13 to 0.27 s apart, an elbow that jitters by tenths of a radian
    // from frame to frame and an ElbowYaw that flips by 3 rad between two frames. The
    // fidelity preset's penalised B-splines round such corners, which made the curve step
    // further between two samples than the target did (0.399 against 0.389 rad on
    // joints_s01_e01). With the blend, every step that touches a boundary's cross-fade zone
    // (kT - b to kT + b) is at most the clipped target's largest step among the samples
    // within the blend of the later sample.
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> dt(0.13, 0.27), jitter(-0.25, 0.25);
        PipelineOptions o = presetOptions("fidelity");
        o.ik_continuity = false;  // the angles below are the fit's targets as they are
        Recorder rec;
        Composer c(o, {&rec});
        std::vector<AngleSample> in;
        double t = 0.0;
        for (int i = 0; t < 30.0; ++i, t += dt(rng)) {
            AngleSample s = at(t);
            s.human(3) = -0.8 + 0.3 * std::sin(0.9 * t) + jitter(rng);        // LElbowRoll
            s.human(2) = (std::fmod(t, 3.1) < 1.6 ? 1.5 : -1.5) + 0.3 * jitter(rng);  // LElbowYaw
            s.human(4) = 1.0 + 1.5 * std::sin(2.3 * t);  // RShoulderPitch, beyond the limits at times
            in.push_back(s);
            c.add(s);
        }
        c.finish();
        std::vector<SampleOut> out;
        for (const auto& w : rec.samples) out.insert(out.end(), w.begin(), w.end());
        REQUIRE(out.size() == in.size());
        double excess = -1.0, sq = 0.0;
        int zone_steps = 0;
        for (std::size_t i = 1; i < out.size(); ++i) {
            sq += (out[i].composed(3) - in[i].human(3)) * (out[i].composed(3) - in[i].human(3));
            bool zone = false;
            for (int k = 1; k <= 20; ++k)
                zone |= in[i - 1].t_s <= k * o.window_s + o.blend_s && in[i].t_s >= k * o.window_s - o.blend_s;
            if (!zone) continue;
            ++zone_steps;
            for (int j = 0; j < kNumArmJoints; ++j) {
                double own = 0.0;  // computed here from the inputs, as scripts/fidelity does
                for (std::size_t k = 1; k < in.size(); ++k)
                    if (std::abs(in[k].t_s - in[i].t_s) <= o.blend_s)
                        own = std::max(own, std::abs(clipToLimits(in[k].human)(j) - clipToLimits(in[k - 1].human)(j)));
                excess = std::max(excess, std::abs(out[i].composed(j) - out[i - 1].composed(j)) - own);
            }
        }
        INFO("seed " << seed);
        CHECK(zone_steps > 40);
        CHECK(excess <= 0.0);
        // the bound acted (these fits overshoot), and the report counts where
        CHECK(c.totals().blend_bounded > 0);
        CHECK(c.totals().blend_bounded < static_cast<long long>(out.size()) * kNumArmJoints);
        // ... and still follows the target (not a curve that stands still).
        CHECK(std::sqrt(sq / static_cast<double>(out.size())) < 0.01);
    }
}

TEST_CASE("with a blend, every sample is passed on once, in order, windows as without", "[composer]") {
    PipelineOptions o;
    o.blend_s = 1.0;
    Recorder rec;
    Composer c(o, {&rec});
    std::vector<double> ts;
    for (double t = 0.0; t < 9.0; t += 0.25) ts.push_back(t);
    for (double t = 31.0; t < 33.0; t += 0.25) ts.push_back(t);  // after a gap
    for (double t : ts) c.add(at(t));
    c.finish();
    std::vector<double> seen;
    for (const auto& w : rec.samples)
        for (const auto& s : w) seen.push_back(s.t_s);
    CHECK(seen == ts);
    REQUIRE(rec.windows.size() == 3);
    CHECK(rec.windows[2].index == 6);
    REQUIRE(rec.empty.size() == 1);
    CHECK(rec.empty[0].first == 2);
    CHECK(rec.empty[0].last == 5);
}

TEST_CASE("a sample too far from the first frame for the window names the input and line", "[composer]") {
    PipelineOptions o;
    o.window_s = 1e-9;  // below the option's bound: only the library can ask for it
    Recorder rec;
    Composer c(o, {&rec}, "far.csv");
    c.add(at(0.0));
    AngleSample s = at(1e12);
    s.line = 7;
    try {
        c.add(s);
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().file == "far.csv");
        CHECK(e.info().line == 7);
        CHECK(std::string(e.what()).rfind("far.csv:7: time is ", 0) == 0);
    }
}
