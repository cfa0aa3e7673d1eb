#include "obc/per_joint.hpp"

#include "obc/error.hpp"
#include "obc/numbers.hpp"

namespace obc {

PerJoint parsePerJoint(std::string_view text, const char* option) {
    JointVector v;
    int n = 0;
    std::size_t at = 0;
    for (;;) {
        const std::size_t comma = text.find(',', at);
        const std::string_view field = text.substr(at, comma == std::string_view::npos ? text.npos : comma - at);
        double x = 0.0;
        if (n == kNumArmJoints || parseOptionNumber(field, x) != ParseStatus::ok)
            throw Error(ExitCode::usage,
                        std::string(option) + " is '" + std::string(text) +
                            "': must be one number, or eight separated by commas (one per arm joint, "
                            "LShoulderPitch to RElbowRoll)");
        v(n++) = x;
        if (comma == std::string_view::npos) break;
        at = comma + 1;
    }
    if (n == 1) return PerJoint(v(0));
    if (n != kNumArmJoints)
        throw Error(ExitCode::usage, std::string(option) + " gives " + std::to_string(n) +
                                         " values: must give one, or eight (one per arm joint)");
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
