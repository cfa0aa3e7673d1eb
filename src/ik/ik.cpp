// Appendix A of the thesis, written from its description: square the body up with the
// shoulder line, then peel off pitch, roll, yaw and elbow roll one rotation at a time.
#include "obc/ik.hpp"

#include <algorithm>
#include <cmath>

namespace obc {

namespace {

// Below this length (relative to the bone) a direction is taken as undefined.
constexpr double kSingularRel = 1e-9;

struct Arm {
    Vec3 shoulder, elbow, hand;
};

/// Components of a vector in (depth, lateral, height).
struct Dlh {
    double d, l, h;
};

Dlh rotateAboutVertical(const Vec3& v, double c, double s) {
    // the transpose of a rotation by the heading: brings the body square to the camera
    return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}

/// One arm's four angles. `left` selects the sign convention of ElbowYaw.
void armChain(const Arm& arm, double c, double s, bool left, double* out, const double* last,
              IkFlags* flags) {
    const Vec3 bicep_cam = arm.elbow - arm.shoulder;
    const Vec3 forearm_cam = arm.hand - arm.elbow;
    const Dlh b = rotateAboutVertical(bicep_cam, c, s);
    const Dlh f = rotateAboutVertical(forearm_cam, c, s);
    const double bicep_len = bicep_cam.norm();
    const double forearm_len = forearm_cam.norm();

    // Shoulder pitch from the upper arm's depth and height.
    // (The cosine and sine of an angle just found by atan2(y, x) are x/r and y/r: no trig.)
    double pitch, cp, sp;
    const double r_pitch = std::hypot(b.h, b.d);
    if (r_pitch <= kSingularRel * bicep_len) {
        pitch = last[0];
        cp = std::cos(pitch);
        sp = std::sin(pitch);
        if (flags) flags->singular_pitch = true;
    } else {
        pitch = std::atan2(-b.h, -b.d);
        cp = -b.d / r_pitch;
        sp = -b.h / r_pitch;
    }
    // Un-pitch: rotate about the lateral axis.
    const double b_d_up = cp * b.d + sp * b.h;
    const double f_d_up = cp * f.d + sp * f.h;
    const double f_h_up = -sp * f.d + cp * f.h;

    // Shoulder roll from what is left in lateral against depth.
    const double roll = std::atan2(-b.l, -b_d_up);  // b_d_up < 0 whenever the arm has length
    const double r_roll = std::hypot(b.l, b_d_up);     // > 0: the upper arm has length
    const double cr = -b_d_up / r_roll, sr = -b.l / r_roll;
    // Un-roll the forearm about the vertical.
    const double f_d_ur = cr * f_d_up + sr * f.l;
    const double f_l_ur = -sr * f_d_up + cr * f.l;

    // Elbow yaw: the two arms turn with opposite signs.
    double yaw, cy, sy;
    const double r_yaw = std::hypot(f_h_up, f_l_ur);
    if (r_yaw <= kSingularRel * forearm_len) {
        yaw = last[2];
        cy = std::cos(yaw);
        sy = std::sin(yaw);
        if (flags) flags->singular_yaw = true;
    } else {
        const double y = left ? -f_h_up : f_h_up, x = left ? f_l_ur : -f_l_ur;
        yaw = std::atan2(y, x);
        cy = x / r_yaw;
        sy = y / r_yaw;
    }
    // Un-yaw about the depth axis.
    const double f_l_uy = cy * f_l_ur - sy * f_h_up;

    // Elbow roll.
    const double elbow_roll = std::atan2(-f_l_uy, -f_d_ur);

    out[0] = pitch;
    out[1] = roll;
    out[2] = yaw;
    out[3] = elbow_roll;
}

bool isZero(const Vec3& v) { return v.x() == 0.0 && v.y() == 0.0 && v.z() == 0.0; }

}  // namespace

const char* defectName(FrameDefect d) {
    switch (d) {
        case FrameDefect::none: return "none";
        case FrameDefect::missing_joint: return "missing joint";
        case FrameDefect::nonfinite_joint: return "NaN or infinite joint";
        case FrameDefect::zero_joint: return "all-zero joint";
        case FrameDefect::zero_bone: return "zero-length bone";
        case FrameDefect::shoulders_coincide: return "shoulders at one point";
    }
    return "?";
}

FrameDefect checkArmGeometry(const Frame& frame) {
    if ((frame.present & kArmJointMask) != kArmJointMask) return FrameDefect::missing_joint;
    for (Joint j : kArmSkeletonJoints) {
        if (!frame.joints[static_cast<int>(j)].allFinite()) return FrameDefect::nonfinite_joint;
    }
    for (Joint j : kArmSkeletonJoints) {
        if (isZero(frame.joints[static_cast<int>(j)])) return FrameDefect::zero_joint;
    }
    auto at = [&](Joint j) -> const Vec3& { return frame.joints[static_cast<int>(j)]; };
    const Vec3 shoulders = at(Joint::right_shoulder) - at(Joint::left_shoulder);
    const double scale = std::max({at(Joint::left_shoulder).norm(), at(Joint::right_shoulder).norm(), 1e-300});
    if (std::hypot(shoulders.x(), shoulders.y()) <= 1e-9 * scale)
        return FrameDefect::shoulders_coincide;
    const Joint chains[2][3] = {{Joint::left_shoulder, Joint::left_elbow, Joint::left_hand},
                                {Joint::right_shoulder, Joint::right_elbow, Joint::right_hand}};
    for (const auto& ch : chains) {
        if ((at(ch[1]) - at(ch[0])).norm() <= 1e-9 * scale) return FrameDefect::zero_bone;
        if ((at(ch[2]) - at(ch[1])).norm() <= 1e-9 * scale) return FrameDefect::zero_bone;
    }
    return FrameDefect::none;
}

JointVector armAngles(const Frame& frame, IkState& state, IkFlags* flags) {
    auto at = [&](Joint j) -> const Vec3& { return frame.joints[static_cast<int>(j)]; };
    // Heading of the body: the shoulder line, right minus left, against the lateral axis.
    // heading = atan2(-dx, dy); only its cosine and sine are needed
    const Vec3 sh = at(Joint::right_shoulder) - at(Joint::left_shoulder);
    const double r_head = std::hypot(sh.x(), sh.y());  // > 0: checkArmGeometry saw to that
    const double c = sh.y() / r_head, s = -sh.x() / r_head;
    if (flags) flags->turned_away = c < 0.0;  // |heading| > 90 deg

    JointVector q;
    const Arm left{at(Joint::left_shoulder), at(Joint::left_elbow), at(Joint::left_hand)};
    const Arm right{at(Joint::right_shoulder), at(Joint::right_elbow), at(Joint::right_hand)};
    armChain(left, c, s, true, q.data(), state.last.data(), flags);
    armChain(right, c, s, false, q.data() + 4, state.last.data() + 4, flags);
    state.last = q;
    state.has_last = true;
    return q;
}

namespace {
Mat3 rotY(double a) {
    Mat3 m;
    m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return m;
}
Mat3 rotZ(double a) {
    Mat3 m;
    m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
}
Mat3 rotX(double a) {
    Mat3 m;
    m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
    return m;
}
}  // namespace

Frame skeletonFromAngles(const JointVector& q, double heading, const Vec3& origin,
                         double upper_arm, double forearm, double shoulder_width) {
    // NAO torso frame (x forward, y left, z up) to camera (depth, lateral, height) for a
    // subject facing the camera: depth = -x, lateral = -y, height = z; then the body turns
    // by `heading` about the vertical.
    Mat3 body_to_cam;
    body_to_cam << -1, 0, 0, 0, -1, 0, 0, 0, 1;
    const Mat3 turn = rotZ(heading);
    const Mat3 to_cam = turn * body_to_cam;
    const Vec3 x(1, 0, 0);

    Frame f;
    f.present = kAllJointMask;
    auto put = [&](Joint j, const Vec3& body_point) {
        f.joints[static_cast<int>(j)] = origin + to_cam * body_point;
    };
    const double half = shoulder_width / 2;
    const Vec3 ls(0, half, 0.0), rs(0, -half, 0.0);
    for (int side = 0; side < 2; ++side) {
        const double p = q(4 * side + 0), r = q(4 * side + 1), y = q(4 * side + 2),
                     e = q(4 * side + 3);
        const Mat3 upper = rotY(p) * rotZ(r);
        const Vec3 s = side == 0 ? ls : rs;
        const Vec3 el = s + upper_arm * (upper * x);
        const Vec3 ha = el + forearm * (upper * rotX(y) * rotZ(e) * x);
        put(side == 0 ? Joint::left_shoulder : Joint::right_shoulder, s);
        put(side == 0 ? Joint::left_elbow : Joint::right_elbow, el);
        put(side == 0 ? Joint::left_hand : Joint::right_hand, ha);
    }
    put(Joint::neck, Vec3(0, 0, 0.05));
    put(Joint::head, Vec3(0, 0, 0.30));
    put(Joint::torso, Vec3(0, 0, -0.25));
    put(Joint::left_hip, Vec3(0, 0.1, -0.5));
    put(Joint::right_hip, Vec3(0, -0.1, -0.5));
    put(Joint::left_knee, Vec3(0, 0.1, -0.95));
    put(Joint::right_knee, Vec3(0, -0.1, -0.95));
    put(Joint::left_foot, Vec3(0, 0.1, -1.4));
    put(Joint::right_foot, Vec3(0, -0.1, -1.4));
    return f;
}

void mirrorSkeleton(Frame& frame) {
    static const std::pair<Joint, Joint> pairs[] = {
        {Joint::left_shoulder, Joint::right_shoulder}, {Joint::left_elbow, Joint::right_elbow},
        {Joint::left_hand, Joint::right_hand},         {Joint::left_hip, Joint::right_hip},
        {Joint::left_knee, Joint::right_knee},         {Joint::left_foot, Joint::right_foot}};
    for (auto [a, b] : pairs) {
        std::swap(frame.joints[static_cast<int>(a)], frame.joints[static_cast<int>(b)]);
        const bool pa = frame.present & jointBit(a), pb = frame.present & jointBit(b);
        frame.present &= ~(jointBit(a) | jointBit(b));
        if (pa) frame.present |= jointBit(b);
        if (pb) frame.present |= jointBit(a);
    }
    for (auto& p : frame.joints) p.y() = -p.y();
}

JointVector mirrorAngles(const JointVector& q) {
    JointVector m;
    for (int side = 0; side < 2; ++side) {
        const int from = 4 * (1 - side), to = 4 * side;
        m(to + 0) = q(from + 0);
        m(to + 1) = -q(from + 1);
        m(to + 2) = -q(from + 2);
        m(to + 3) = -q(from + 3);
    }
    return m;
}

double shoulderPitchNear(double q_rad, double previous_rad, double min_rad, double max_rad) {
    const double turn = 2.0 * M_PI;
    const double wrapped = std::remainder(q_rad, turn);  // [-pi, pi]
    if (wrapped >= min_rad && wrapped <= max_rad) return wrapped;
    // The arm's side: within half a turn of the previous pitch clipped to the limits; the other
    // side once the angle is much nearer its limit (a pose held beyond the other limit).
    const double reference = std::clamp(previous_rad, min_rad, max_rad);
    const double side = reference + std::remainder(wrapped - reference, turn);
    const double other = side + (side > 0.0 ? -turn : turn);
    const auto beyond = [&](double a) { return std::max(min_rad - a, a - max_rad); };
    return beyond(other) + kShoulderPitchSideHysteresis_rad < beyond(side) ? other : side;
}

}  // namespace obc
