// The limb-direction error of every stage, accumulated as the windows stream past.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "obc/limits.hpp"
#include "obc/output.hpp"
#include "obc/window_sink.hpp"

namespace obc {

/// Mean and 95th percentile of angles in [0, 180] deg with flat memory: a histogram of
/// 0.01-degree bins. The percentile is the upper edge of the bin that holds it (within
/// 0.01 deg above the exact value); the mean is exact.
class DegreeHistogram {
public:
    static constexpr double kBinDeg = 0.01;
    static constexpr int kBins = 18000;
    DegreeHistogram() : counts_(kBins + 1, 0) {}
    void add(double deg);
    long long count() const { return n_; }
    double mean() const { return n_ > 0 ? sum_ / static_cast<double>(n_) : 0.0; }
    /// The smallest bin edge e with at least q of the values <= e (0 when empty).
    double quantile(double q) const;

private:
    std::vector<std::uint32_t> counts_;
    long long n_ = 0;
    double sum_ = 0.0;
};

/// The stages the metric compares with the subject.
inline constexpr std::array<const char*, 4> kLimbStages = {"floor", "composed", "regulated", "command"};
/// The four limbs, in the order of LimbErrors, and the frame's mean of them.
inline constexpr std::array<const char*, 5> kLimbNames = {"left_upper_arm", "left_forearm", "right_upper_arm",
                                                         "right_forearm", "frame"};

/// What the report says: [stage][limb or frame].
struct LimbErrorSummary {
    std::array<std::array<double, 5>, 4> mean_deg{}, p95_deg{};
    long long samples = 0;
};

/// Computes per sample the limb-direction error (docs/method.md §9) of the floor (the subject's
/// Appendix-A angles clipped to the limits and speed limited, no composition), the composed,
/// regulated and command angles, against the subject's own limb directions. With a series
/// file, also writes per sample the time and the frame's error of each stage.
class PlayedFrames;  // obc/played_frames.hpp

class LimbErrorSink final : public WindowSink {
public:
    /// With `played` (the safe stage), the fourth stage is the per-sample commands'
    /// (persample_deg) and each series row goes to `played`, which adds command_deg.
    explicit LimbErrorSink(SpeedLimit speed_limit, OutputFile* series = nullptr, PlayedFrames* played = nullptr);
    void onWindow(const WindowResult& w, const std::vector<SampleOut>& samples) override;
    LimbErrorSummary summary() const;

private:
    SpeedLimiter floor_limiter_;
    OutputFile* series_;
    PlayedFrames* played_;
    std::string row_;
    std::array<std::array<DegreeHistogram, 5>, 4> hist_;
};

}  // namespace obc
