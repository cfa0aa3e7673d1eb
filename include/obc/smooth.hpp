// Smoothing (layer 1, stages): the PI regulator that removes the jumps between windows.
#pragma once

#include "obc/per_joint.hpp"
#include "obc/types.hpp"

namespace obc {

/// The PI regulator of Section 4.4.1, one step per sample, per joint.
///   error = desired - regulated; integral += last_error;
///   regulated += kp*error + ki*integral; last_error = error.
class PiRegulator {
public:
    /// Gains per joint (a number: the same for all).
    PiRegulator(const PerJoint& kp, const PerJoint& ki) : kp_(kp), ki_(ki) {}
    JointVector step(const JointVector& desired);
    /// The output before the first step (0 unless set: the thesis' robot started at zero
    /// angles); the integral and the last error stay 0.
    void startAt(const JointVector& regulated) { regulated_ = regulated; }
    const JointVector& regulated() const { return regulated_; }

private:
    PerJoint kp_, ki_;
    JointVector regulated_ = JointVector::Zero();
    JointVector integral_ = JointVector::Zero();
    JointVector last_error_ = JointVector::Zero();
};

/// The gains the regulator accepts. For a constant desired value d the error e_n = d - r_(n-1)
/// of the recurrence above obeys
///   e_(n+2) = (2 - kp) e_(n+1) - (1 - kp + ki) e_n,
/// with the characteristic polynomial z^2 - (2 - kp) z + (1 - kp + ki).
/// piGainsStable: both roots strictly inside the unit circle (Jury: ki > 0, ki < kp,
/// ki > 2 kp - 4), or ki = 0 and 0 < kp < 2 (a P regulator: the integral's root z = 1 never
/// reaches the output, which follows r_n = r_(n-1) + kp (d - r_(n-1))).
/// piGainsAccepted: stable, and no root with a negative real part, whose part of the response
/// changes sign every one or two samples (bang-bang on a robot): 0 <= ki < kp < 2 and
/// ki >= kp - 1.
bool piGainsStable(double kp, double ki);
bool piGainsAccepted(double kp, double ki);
/// The accepted region in words, for messages and the documentation.
inline constexpr const char* kPiGainsRegion = "0 <= KI < KP < 2 and KI >= KP - 1";

}  // namespace obc
