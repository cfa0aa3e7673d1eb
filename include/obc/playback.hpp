// Stage 6, writing for players: the commands as a Webots motion file (motion.motion), as
// Bezier keyframes for ALMotion.angleInterpolationBezier and Choregraphe (keyframes.json,
// keyframes.py) and as a ROS 2 trajectory_msgs/msg/JointTrajectory (trajectory.yaml), each
// optionally reduced to the fewest keys that stay within a tolerance of the commands
// (obc/curve_reducer.hpp). They take the commands as commands.json holds them (same times,
// lead-in included; obc/command_listener.hpp) and stream.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "obc/command_listener.hpp"
#include "obc/curve_reducer.hpp"
#include "obc/output.hpp"
#include "obc/types.hpp"

namespace obc {

/// NAOqi's motion cycle [s]: a key of keyframes.json changes slope by at most the acceleration
/// limit times this.
inline constexpr double kNaoqiCycle_s = 0.02;
/// The keyframe tolerance's bounds [deg].
inline constexpr double kMinKeyframeToleranceDeg = 0.001;
inline constexpr double kMaxKeyframeToleranceDeg = 90.0;
/// The default tolerance of keyframes.json when --keyframes is not given [deg].
inline constexpr double kDefaultKeyframeToleranceDeg = 1.0;

/// A number as text that every player reads as a floating-point number: the shortest
/// round-trip form, with ".0" added where it has no point ("2" -> "2.0", "1e-05" -> "1.0e-05").
void appendFloatText(std::string& out, double v);
/// Webots' time of a row: "MM:SS:mmm" (minutes as many digits as they need).
void appendWebotsTime(std::string& out, long long ms);

/// The playback files' settings.
struct PlaybackOptions {
    bool motion = false, keyframes = false, ros = false;
    double keyframe_tolerance_deg = kDefaultKeyframeToleranceDeg;
    bool reduce = false;                          ///< --keyframes given: reduce motion and ros too
    JointVector max_speed_rad_s = JointVector::Zero();  ///< the run's speed limit (finite)
    /// the run's acceleration limit [rad/s^2]: keyframes.json's keys change slope by at most
    /// this times NAOqi's 20 ms cycle
    double accel_limit_rad_s2 = 40.0;
    std::string posture;                          ///< StandInit, Crouch, or empty (keyframes.py)
};

/// Where the playback files go: a folder's files, or standard output (one artefact).
struct PlaybackTargets {
    OutputFile* motion = nullptr;     ///< motion.motion, written as the commands come
    OutputFile* ros = nullptr;        ///< trajectory.yaml, written as the commands come
    bool live = false;                ///< flush each row (standard output of a live input)
};

/// The writers of motion.motion, keyframes.json/.py and trajectory.yaml, fed the commands.
class PlaybackWriter final : public CommandListener {
public:
    PlaybackWriter(const PlaybackOptions& options, const PlaybackTargets& targets);
    ~PlaybackWriter() override;
    PlaybackWriter(const PlaybackWriter&) = delete;
    PlaybackWriter& operator=(const PlaybackWriter&) = delete;
    void command(double time_s, const JointVector& q) override;
    /// After the last command: the last keys and the ends of the streamed files.
    void finish();
    /// keyframes.json (angleInterpolationBezier's names, times, controlPoints).
    void writeKeyframesJson(OutputFile& out);
    /// keyframes.py (Choregraphe's names, times, keys lists, played through ALProxy). With a
    /// `refusal` (why the keys must not be played: keys in collision, keys not checked), the
    /// script says it and exits 1 before any call to the robot, as scripts/play-on-nao does.
    void writeKeyframesPython(OutputFile& out, const std::string& refusal = {});
    /// The report's "playback" member (`"playback": {...}`) and report.txt's lines.
    std::string reportJson() const;
    std::string reportText() const;
    /// Curves that could not keep to the speed limit or the joint limits (the commands
    /// themselves break them there).
    std::vector<std::string> warnings() const;

private:
    struct Keyframes;
    void motionKey(const CurveKey& k);
    void rosKey(const CurveKey& k);

    PlaybackOptions opt_;
    PlaybackTargets out_;
    std::unique_ptr<CurveReducer> motion_, ros_;
    std::unique_ptr<Keyframes> keys_;
    long long motion_rows_ = 0, ros_points_ = 0, commands_ = 0;
    long long last_ms_ = -1, motion_dropped_ = 0;
    bool finished_ = false;
};

}  // namespace obc
