// The continuity stage of the IK (see include/obc/continuity.hpp).
#include "obc/continuity.hpp"

#include "obc/ik.hpp"

#include <algorithm>
#include <cmath>

#include "obc/limits.hpp"

namespace obc {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

/// a - b wrapped into [-pi, pi].
double wrapDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

}  // namespace

double softWeight(double measure_rad) {
    const double a = IkContinuity::kSoftStartDeg * kDegToRad, b = IkContinuity::kSoftEndDeg * kDegToRad;
    const double x = std::clamp((measure_rad - a) / (b - a), 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

JointVector IkContinuity::step(const JointVector& raw, ContinuityCounts& counts) {
    // The first frame has no history: its angles are only brought to one representative.
    const bool first = !has_last_;
    if (first) {
        has_last_ = true;
        last_ = raw;
    }
    JointVector out;
    for (int side = 0; side < 2; ++side) {
        const int k = 4 * side;
        const double p = raw(k), r = raw(k + 1), y = raw(k + 2), e = raw(k + 3);
        // The directions of the forward chain (docs/method.md §5.1), in the torso frame:
        // u = Ry(p) Rz(r) x, f = Ry(p) Rz(r) Rx(y) Rz(e) x.
        const double cp = std::cos(p), sp = std::sin(p), cr = std::cos(r), sr = std::sin(r);
        const double cy = std::cos(y), sy = std::sin(y), ce = std::cos(e), se = std::sin(e);
        const Vec3 g0(ce, cy * se, sy * se);                           // Rx(y) Rz(e) x
        const Vec3 g1(cr * g0.x() - sr * g0.y(), sr * g0.x() + cr * g0.y(), g0.z());  // Rz(r)
        const Vec3 f(cp * g1.x() + sp * g1.z(), g1.y(), -sp * g1.x() + cp * g1.z());  // Ry(p)
        const Vec3 u(cp * cr, sr, -sp * cr);

        // ShoulderPitch: undefined when the upper arm lies along the pitch axis (y).
        const double off_axis = std::atan2(std::hypot(u.x(), u.z()), std::abs(u.y()));
        const double wp = first ? 1.0 : softWeight(off_axis);
        if (wp < 1.0) ++counts.softened_shoulder_pitch;
        const double p_raw = std::atan2(-u.z(), u.x());
        const double p2 = last_(k) + wp * wrapDiff(p_raw, last_(k));
        // ShoulderRoll for that pitch: v = Ry(-p2) u = Rz(r) x.
        const double c2 = std::cos(p2), s2 = std::sin(p2);
        const Vec3 v(c2 * u.x() - s2 * u.z(), u.y(), s2 * u.x() + c2 * u.z());
        const double r2 = last_(k + 1) + wrapDiff(std::atan2(v.y(), v.x()), last_(k + 1));
        // The forearm in the upper arm's frame: g = Rz(-r2) Ry(-p2) f = Rx(y) Rz(e) x.
        const Vec3 fp(c2 * f.x() - s2 * f.z(), f.y(), s2 * f.x() + c2 * f.z());
        const double c3 = std::cos(r2), s3 = std::sin(r2);
        const Vec3 g(c3 * fp.x() + s3 * fp.y(), -s3 * fp.x() + c3 * fp.y(), fp.z());
        // ElbowYaw: undefined at a straight elbow. The elbow roll keeps its side's sign
        // (left negative, right positive), which fixes the branch of the yaw.
        const double bend = std::atan2(std::hypot(g.y(), g.z()), g.x());
        const double wy = first ? 1.0 : softWeight(bend);
        if (wy < 1.0) ++counts.softened_elbow_yaw;
        const double sgn = side == 0 ? -1.0 : 1.0;
        const double y_raw = (g.y() == 0.0 && g.z() == 0.0) ? last_(k + 2) : std::atan2(sgn * g.z(), sgn * g.y());
        const double y2 = last_(k + 2) + wy * wrapDiff(y_raw, last_(k + 2));
        // ElbowRoll for that yaw: h = Rx(-y2) g = Rz(e) x, up to what the eased yaw leaves.
        const double c4 = std::cos(y2), s4 = std::sin(y2);
        const double hy = c4 * g.y() + s4 * g.z();
        const double e2 = last_(k + 3) + wrapDiff(std::atan2(hy, g.x()), last_(k + 3));
        double q[4] = {p2, r2, y2, e2};
        const auto& lim = naoArmLimits();
        // ShoulderPitch stays continuous past the limits (an arm raised behind the back past
        // horizontal): within half a turn of the previous frame's pitch clipped to the limits,
        // so that the clipped target keeps the limit on the arm's side (shoulderPitchNear).
        const JointLimit& lp = lim[static_cast<std::size_t>(k)];
        q[0] = shoulderPitchNear(q[0], last_(k), lp.min_rad, lp.max_rad);
        for (int i = 0; i < 4; ++i) {
            // Nearest the previous frame, unless the angle is outside the limits: then the
            // representative nearest the limits, with a hysteresis against chatter where the
            // two are about equally far (the robot can follow neither beyond its limits).
            const JointLimit& l = lim[static_cast<std::size_t>(k + i)];
            const auto outside = [&](double a) { return std::max({l.min_rad - a, a - l.max_rad, 0.0}); };
            for (double turn : {-2.0 * M_PI, 2.0 * M_PI})
                if (i > 0 && outside(q[i] + turn) + kRepresentativeHysteresisRad < outside(q[i])) q[i] += turn;
            out(k + i) = q[i];
            if (std::abs(q[i] - raw(k + i)) > M_PI) ++counts.unwrapped;
        }
    }
    last_ = out;
    return out;
}

}  // namespace obc
