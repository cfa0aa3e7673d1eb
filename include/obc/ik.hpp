// IK (layer 1, stages): Appendix A of the thesis, skeleton positions to the eight NAO arm angles.
#pragma once

#include <cmath>

#include "obc/frame.hpp"
#include "obc/types.hpp"

namespace obc {

/// Why a skeleton frame cannot give angles (the gap policy then repairs or drops it).
enum class FrameDefect {
    none,
    missing_joint,     ///< an arm joint is absent from the source
    nonfinite_joint,   ///< an arm joint is NaN or infinite (tracking dropout)
    zero_joint,        ///< an arm joint is exactly (0,0,0) (OpenNI's lost-person output)
    zero_bone,         ///< upper arm or forearm of zero length (elbow on shoulder, ...)
    shoulders_coincide ///< both shoulders at one point: the body's heading is undefined
};
const char* defectName(FrameDefect d);

/// Per-sequence IK state: angles that a singular pose leaves undefined keep their last value.
struct IkState {
    JointVector last = JointVector::Zero();
    bool has_last = false;
};

/// What the IK noticed about one frame.
struct IkFlags {
    bool singular_yaw = false;    ///< straight elbow: ElbowYaw held from the previous frame
    bool singular_pitch = false;  ///< upper arm straight sideways: ShoulderPitch held
    bool turned_away = false;     ///< the shoulder line says the subject faces away (|heading| > 90 deg)
};

/// Checks that a frame has the six arm joints with usable geometry.
FrameDefect checkArmGeometry(const Frame& frame);

/// Appendix A: angles [rad] of the eight NAO arm joints from a frame without defects.
/// Undefined angles at singular poses are taken from `state` (0 for the first frame).
JointVector armAngles(const Frame& frame, IkState& state, IkFlags* flags = nullptr);

/// ShoulderPitch across +-180 degrees (an arm raised behind the back past horizontal, where
/// atan2 wraps): the representative of `q_rad` (the same pose, whole turns apart) within the
/// limits [min_rad, max_rad] when there is one; else the one within half a turn of the previous
/// frame's pitch clipped to the limits, so that the clipped target keeps the limit on the
/// arm's side instead of flipping to the other one, and the angle never drifts by turns.
/// It changes side only where the other limit is nearer by more than this (90 degrees: within
/// 15 degrees of the NAO's other limit), so that an arm swung around horizontal behind the back
/// stays on its side and one held just beyond the other limit is clipped there.
double shoulderPitchNear(double q_rad, double previous_rad, double min_rad, double max_rad);
inline constexpr double kShoulderPitchSideHysteresis_rad = M_PI / 2.0;

/// The forward chain of docs/method.md §5.1: arm points for the given angles [rad], with the body
/// turned by `heading` [rad] about the vertical and shoulders at `shoulder_width` [m]. Used to
/// make test and reference skeletons, and the exact inverse of armAngles().
Frame skeletonFromAngles(const JointVector& angles, double heading_rad = 0.0,
                         const Vec3& origin = Vec3(2.5, 0.0, 1.0), double upper_arm_m = 0.28,
                         double forearm_m = 0.26, double shoulder_width_m = 0.36);

/// Mirror image: exchange the sides and negate the lateral axis (in place).
void mirrorSkeleton(Frame& frame);
/// The same mirror applied to NAO angles: L and R exchanged, roll and yaw negated.
JointVector mirrorAngles(const JointVector& angles);

}  // namespace obc
