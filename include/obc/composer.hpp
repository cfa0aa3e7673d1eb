// Stages 3-5: windows, fit, composition, PI, clipping and speed limit.
#pragma once

#include <array>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "obc/angle_stream.hpp"
#include "obc/continuity.hpp"
#include "obc/fit.hpp"
#include "obc/limits.hpp"
#include "obc/options.hpp"
#include "obc/run_totals.hpp"
#include "obc/smooth.hpp"
#include "obc/window_sink.hpp"

namespace obc {

/// Each window is fitted over its own span widened by blend_s on both sides; with a blend,
/// the fits of neighbouring windows are cross-faded over the overlap, and a window is passed
/// on once the next window's fit is known. With a blend, a step of the composed curve that
/// touches a boundary's cross-fade zone (within blend_s of it) is at most the largest step of
/// the target clipped to the limits among the samples within blend_s of the later sample, so
/// the rounding of a corner between sparse samples never makes the curve step across a
/// boundary further than the target does; after the zone the curve returns to the fit by at
/// most the target's own largest step (unclipped) per sample beyond the fit's step.
class Composer {
public:
    /// `input_name` names the input in data errors.
    Composer(const PipelineOptions& options, std::vector<WindowSink*> sinks, std::string input_name = {});
    /// The regulator's output before the first sample: 0 (the thesis, whose robot started at
    /// zero angles) unless set here, before the first add(); the safe command stage sets the
    /// posture's angles, where the robot is.
    void startRegulatorAt(const JointVector& q_rad) { pi_.startAt(q_rad); }
    void add(const AngleSample& s);
    /// Closes the last window (partial when shorter than T).
    void finish();
    const RunTotals& totals() const { return totals_; }

private:
    struct Held {
        AngleSample s;          // human = the fit's target angles
        JointVector subject;    // the Appendix-A angles
        long long window = 0;
        PrimVector r;           // the primitives of its own window, once that is solved
    };
    struct Pending {
        long long index = 0;
        bool solved = false;
        double a_s = 0.0, b_s = 0.0;  // the span of the fit's samples
        WindowSolution solution;
    };
    void solve(Pending& w);
    void emit(bool last);
    /// Per-joint sums of squared errors of one window's samples [rad^2].
    struct ErrorSums {
        std::array<double, kNumArmJoints> composed{}, regulated{}, command{};
    };
    /// With a blend: sample i's composed angles cross-faded with the neighbours' fits and
    /// bounded in their steps (emit's first part for each sample).
    void blendSample(std::size_t i, SampleOut& o, const WindowResult& res, const Pending* before,
                     const Pending* next);
    /// Regulates, clips and limits sample `o`, and adds its errors to the window's figures.
    void finishSample(SampleOut& o, WindowResult& res, ErrorSums& sums);
    /// The window's per-joint figures and the run's totals, once its samples are done.
    void closeWindow(WindowResult& res, std::size_t count, const ErrorSums& sums);
    void advance(double t_s, long long next_window);
    PrimVector primitives(const Pending& w, double t_s) const;
    struct TargetStep {
        double t_s = 0.0;
        JointVector clipped, raw;  // |y_k - y_(k-1)| of the target clipped to the limits, and as it is
    };
    /// The target's steps at the samples of held_ up to `horizon_s`.
    void targetSteps(double horizon_s);
    /// The largest target steps per joint among the samples within the blend of `t_s`.
    TargetStep stepBound(double t_s) const;
    /// Whether the step from from_s to to_s touches a boundary's cross-fade zone.
    bool inCrossFade(double from_s, double to_s) const;
    double windowStart(long long k) const { return static_cast<double>(k) * opt_.window_s; }
    double windowEnd(long long k) const { return static_cast<double>(k + 1) * opt_.window_s; }

    PipelineOptions opt_;
    std::vector<WindowSink*> sinks_;
    std::string name_;
    WindowFitter fitter_;
    PiRegulator pi_;
    SpeedLimiter limiter_;
    IkContinuity continuity_;
    RunTotals totals_;
    long long window_ = 0;
    bool any_ = false;
    std::deque<Held> held_;        // samples of the windows not yet passed on, in time order
    std::deque<Pending> pending_;  // those windows, oldest first
    bool have_before_ = false;
    Pending before_;               // the window passed on last (for the cross-fade)
    std::vector<SampleOut> out_;
    bool have_prev_ = false;
    SampleOut prev_;  // the last sample of the previous non-empty window
    // With a blend: the target's step at each sample, of the samples passed on within the
    // blend of the last one, then of held_ (targetSteps).
    std::deque<TargetStep> past_steps_;
    std::vector<TargetStep> steps_;
    bool have_target_ = false;
    JointVector last_target_ = JointVector::Zero();  // the target of the last sample passed on
    JointVector prev_fit_ = JointVector::Zero();     // the cross-faded fit there, before the bound
};

}  // namespace obc
