// What the robot plays at each frame (layer 5, report): the safe command stage's keys
// interpolated linearly at each capture frame's key time. It completes trajectory.csv's rows
// with J_played and limb_error.csv's with command_deg, and measures the errors the report's
// "command" rows give.
#pragma once

#include <array>
#include <cstdio>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "obc/command_listener.hpp"
#include "obc/command_stage.hpp"
#include "obc/limb_metric.hpp"
#include "obc/output.hpp"
#include "obc/types.hpp"
#include "obc/window_result.hpp"

namespace obc {

class WindowText;

/// The keys' figures at the frames' times.
struct PlayedSummary {
    long long samples = 0;
    /// per joint: sum of squared and largest |J_played - J_human| [rad]
    std::array<double, kNumArmJoints> sumsq{}, max{};
    /// limb-direction error against the subject (as every stage's): mean and p95, per limb and frame
    std::array<double, 5> limb_mean_deg{}, limb_p95_deg{};
    /// against the human angles, per limb: the target (the regulated angles clipped to the
    /// limits) and the keys at the frame's time, means over the frames
    std::array<double, 4> target_deg{}, command_deg{};
};

/// Fed, in order: each window's rows and samples (window()), the frame's limb_error.csv row
/// without the played column (limbRow()), each frame's key time (the command stage's
/// SampleKeyTimes) and every key (a CommandListener). A frame is complete once a key at or
/// after its key time exists; finish() after the lead-out finds every frame complete. Frames
/// that wait long (with --tempo auto, the whole capture) go to a temporary file, so memory
/// stays bounded.
class PlayedFrames final : public CommandListener, public SampleKeyTimes {
public:
    /// `trajectory` and `limb_series` may be null; `live` flushes them as frames complete.
    PlayedFrames(OutputFile* trajectory, OutputFile* limb_series, bool live);
    ~PlayedFrames() override;
    PlayedFrames(const PlayedFrames&) = delete;
    PlayedFrames& operator=(const PlayedFrames&) = delete;
    void window(const WindowText* text, const std::vector<SampleOut>& samples);
    void limbRow(std::string_view row);
    void sampleAt(double key_time_s) override;
    void command(double time_s, const JointVector& q) override;
    void finish();
    PlayedSummary summary() const;

private:
    struct Frame {
        std::string row, limb;
        JointVector human, subject, target;
    };
    void resolve();
    void complete(Frame& f, const JointVector& q);
    /// The oldest frame waiting (with its limb row when there is a series), or null.
    Frame* oldest();
    void popOldest();
    /// The newest frames, all with their limb rows, to the temporary file; and back.
    void spill();
    void refill();

    OutputFile* traj_;
    OutputFile* limb_series_;
    bool live_;
    // Waiting frames, oldest first: head_, then the temporary file's, then tail_ (the newest).
    std::deque<Frame> head_, tail_;
    std::size_t limb_rows_ = 0;  ///< tail_ entries from the front that have their limb row
    std::FILE* spool_ = nullptr;
    long long spooled_ = 0;      ///< frames in the file not read back yet
    long read_at_ = 0, write_at_ = 0;
    std::deque<double> key_times_;
    bool have_a_ = false, have_b_ = false;
    double ta_ = 0.0, tb_ = 0.0;
    JointVector qa_ = JointVector::Zero(), qb_ = JointVector::Zero();
    long long samples_ = 0;
    std::array<double, kNumArmJoints> sumsq_{}, max_{};
    std::array<DegreeHistogram, 5> limb_;
    std::array<double, 4> target_sum_{}, command_sum_{};
};

}  // namespace obc
