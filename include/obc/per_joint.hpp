// A setting with one value per arm joint: one number for all eight, or eight in the order of
// kArmJointNames. A uniform value is a plain number everywhere (the option, report.json,
// report.txt), so a setting made per joint keeps every output of its old runs.
#pragma once

#include <string>
#include <string_view>

#include "obc/types.hpp"

namespace obc {

struct PerJoint {
    JointVector value = JointVector::Zero();  ///< one per arm joint, kArmJointNames' order

    PerJoint() = default;
    PerJoint(double v) : value(JointVector::Constant(v)) {}  // NOLINT: a uniform value
    explicit PerJoint(const JointVector& v) : value(v) {}

    double operator[](int joint) const { return value(joint); }
    /// The same value for every joint.
    bool uniform() const { return (value.array() == value(0)).all(); }

    /// Each joint's value times x's (the regulator's `kp * error`); a hidden friend, so that
    /// `double * JointVector` never converts its number to a PerJoint.
    friend JointVector operator*(const PerJoint& g, const JointVector& x) { return g.value.cwiseProduct(x); }
};

/// An option's text: one number ("0.15") or eight separated by commas, each a plain decimal
/// number (parseOptionNumber). Throws Error(usage) naming `option` and the field that is not a
/// number, or the count when it is neither one nor eight.
PerJoint parsePerJoint(std::string_view text, const char* option);
/// "0.15" for a uniform value, else the eight numbers separated by commas.
std::string formatPerJoint(const PerJoint& v);

}  // namespace obc
