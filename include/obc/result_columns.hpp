// The columns of obc's CSV result files, named once for their writers and their readers.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace obc::columns {

/// The first column of trajectory.csv, commands.csv, limb_error.csv and `obc angles`.
inline constexpr std::string_view kTime = "time";

/// trajectory.csv: time, then per joint J (in kArmJointNames order) J_<curve> of each curve,
/// then J_played for each joint: the commands the robot plays (commands.csv's keys) at the
/// frame's time. J_persample is the per-sample clipped and speed-limited command (the plain
/// stage's commands; J_command in 0.1.0).
inline constexpr std::array<std::string_view, 4> kTrajectoryCurves = {"human", "composed", "regulated", "persample"};
inline constexpr std::string_view kPlayed = "played";
/// "LShoulderPitch_played" for joint 0.
std::string played(std::size_t joint);
/// "LShoulderPitch_human" for joint 0 and curve 0.
std::string trajectory(std::size_t joint, std::size_t curve);

/// weights.csv: window, start, end, samples, partial, joint, alpha_1..alpha_N, cost, rms_error,
/// condition, rank, status; one row per window and joint.
inline constexpr std::string_view kWindow = "window", kStart = "start", kEnd = "end", kSamples = "samples",
                                  kPartial = "partial", kJoint = "joint";
inline constexpr std::string_view kCost = "cost", kRmsError = "rms_error", kCondition = "condition",
                                  kRank = "rank", kStatus = "status";
/// "alpha_1" for i = 1.
std::string alpha(int i);

/// limb_error.csv: time and the frame's limb-direction error [deg] of each stage of kLimbStages.
/// With the safe command stage the fourth column is persample_deg (the per-sample commands')
/// and command_deg (the keys at the frame's time) follows it.
inline constexpr std::array<std::string_view, 4> kLimbErrors = {"floor_deg", "composed_deg", "regulated_deg",
                                                                "command_deg"};
inline constexpr std::string_view kPersampleDeg = "persample_deg";

/// The header lines, each ending in '\n'.
std::string trajectoryHeader();
/// commands.csv and `obc angles`: time and the eight joints.
std::string jointsHeader();
std::string weightsHeader(int primitives);
std::string limbErrorHeader();
/// The safe stage's: time,floor_deg,composed_deg,regulated_deg,persample_deg,command_deg.
std::string limbErrorHeaderSafe();

}  // namespace obc::columns
