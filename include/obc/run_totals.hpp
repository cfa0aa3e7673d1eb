// The Composer's totals over a whole run, per joint.
#pragma once

#include <array>

#include "obc/continuity.hpp"
#include "obc/types.hpp"

namespace obc {

/// Totals of one joint.
struct JointTotals {
    double cost = 0.0;
    double sumsq_composed = 0.0, sumsq_regulated = 0.0, sumsq_command = 0.0;
    double max_composed = 0.0, max_regulated = 0.0, max_command = 0.0;
    double jump_composed = 0.0, jump_regulated = 0.0, jump_command = 0.0;  ///< largest boundary jump [rad]
    long long clipped = 0, speed_limited = 0;
};

struct RunTotals {
    long long samples = 0;
    long long windows = 0, windows_truncated = 0, windows_partial = 0;
    long long empty_windows = 0;
    double max_condition = 0.0;
    long long blend_bounded = 0;  ///< joint-samples that --blend's step bound moved off the fit
    std::array<JointTotals, kNumArmJoints> joints{};
    ContinuityCounts continuity;  ///< with --ik-continuity
};

}  // namespace obc
