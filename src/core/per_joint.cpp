#include "obc/per_joint.hpp"

#include <algorithm>

#include "obc/error.hpp"
#include "obc/numbers.hpp"

namespace obc {

PerJoint parsePerJoint(std::string_view text, const char* option) {
    const auto count = static_cast<int>(std::count(text.begin(), text.end(), ',')) + 1;
    JointVector v = JointVector::Zero();
    std::size_t at = 0;
    for (int n = 0; n < count; ++n) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string_view field = text.substr(at, comma - at);
        double x = 0.0;
        if (parseOptionNumber(field, x) != ParseStatus::ok)
            throw Error(ExitCode::usage, std::string(option) + ": " + quoteForMessage(field) +
                                             " is not a plain decimal number (digits, an optional point and "
                                             "exponent)" +
                                             (count > 1 ? " in " + quoteForMessage(text) : std::string()));
        if (n < kNumArmJoints) v(n) = x;
        at = comma + 1;
    }
    if (count == 1) return PerJoint(v(0));
    if (count != kNumArmJoints)
        throw Error(ExitCode::usage, std::string(option) + " gives " + std::to_string(count) +
                                         " values: must give one, or eight (one per arm joint, LShoulderPitch to "
                                         "RElbowRoll)");
    return PerJoint(v);
}

std::string formatPerJoint(const PerJoint& v) {
    std::string out;
    for (int j = 0; j < (v.uniform() ? 1 : kNumArmJoints); ++j) {
        if (j > 0) out += ',';
        appendNumber(out, v[j]);
    }
    return out;
}

}  // namespace obc
