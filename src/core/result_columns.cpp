#include "obc/result_columns.hpp"

#include "obc/joints.hpp"

namespace obc::columns {

std::string trajectory(std::size_t joint, std::size_t curve) {
    return std::string(kArmJointNames[joint]) + "_" + std::string(kTrajectoryCurves[curve]);
}

std::string played(std::size_t joint) { return std::string(kArmJointNames[joint]) + "_" + std::string(kPlayed); }

std::string alpha(int i) { return "alpha_" + std::to_string(i); }

std::string trajectoryHeader() {
    std::string h(kTime);
    for (std::size_t j = 0; j < kArmJointNames.size(); ++j)
        for (std::size_t c = 0; c < kTrajectoryCurves.size(); ++c) h += "," + trajectory(j, c);
    for (std::size_t j = 0; j < kArmJointNames.size(); ++j) h += "," + played(j);
    return h + "\n";
}

std::string jointsHeader() {
    std::string h(kTime);
    for (auto name : kArmJointNames) h += "," + std::string(name);
    return h + "\n";
}

std::string weightsHeader(int primitives) {
    std::string h;
    for (auto c : {kWindow, kStart, kEnd, kSamples, kPartial, kJoint}) h += std::string(c) + ",";
    for (int i = 1; i <= primitives; ++i) h += alpha(i) + ",";
    for (auto c : {kCost, kRmsError, kCondition, kRank}) h += std::string(c) + ",";
    return h + std::string(kStatus) + "\n";
}

std::string limbErrorHeader() {
    std::string h(kTime);
    for (auto c : kLimbErrors) h += "," + std::string(c);
    return h + "\n";
}

std::string limbErrorHeaderSafe() {
    std::string h(kTime);
    for (std::size_t i = 0; i + 1 < kLimbErrors.size(); ++i) h += "," + std::string(kLimbErrors[i]);
    return h + "," + std::string(kPersampleDeg) + "," + std::string(kLimbErrors.back()) + "\n";
}

}  // namespace obc::columns
