// The greedy reduction of the commands to keys: Bezier keyframes (NAOqi, Choregraphe,
// ROS 2 with velocities) or straight lines (Webots' motion player).
//
// Why the Bezier curves keep the limits and the speed limit (V) between the commands.
// Between keys a and b (h = tb - ta, chord slope m = (qb - qa) / h, slopes sa, sb) the curve is
// the cubic Hermite, and its derivative is the quadratic Bezier of c0 = sa, c1 = 3m - sa - sb,
// c2 = sb in u = (t - ta) / h (SegmentShape). A Bezier lies in the hull of its control values:
//  - if sa, sb and c1 all have the sign of m (or are 0), the derivative never changes sign,
//    the curve is monotone and stays between qa and qb, which are commands inside the limits;
//  - with m > 0, r = V / m >= 1, sa = a m, sb = b m and a, b in [max(0, 3 - 2r), min(1.5, r)]
//    the curve is monotone (c1 = 3 - a - b >= 0) and |q'| <= V: the largest derivative
//    max_u p(u; a, b) is a maximum of functions linear in (a, b), hence convex, so over the box
//    it is largest at a corner; the corners give (3-2r, 3-2r): 1.5 - (3-2r)/2 <= r at u = 1/2,
//    (3-2r, r) and (r, r): control values all <= r; when r >= 1.5 the box is [0, 1.5]^2, and
//    (0, 0) peaks at 1.5, (0, 1.5) and (1.5, 1.5) have control values <= 1.5 <= r.
// So a command's slope is its three-point derivative clamped into the box of both its chords
// (clampedSlope), 0 at a turning point; the curve to either neighbour then keeps the limits and
// V whatever the neighbour's slope in its own box. The first and last commands' slopes are 0.
// The boxes of the two chords meet unless the speed changes abruptly between them (at a
// turning point both chords within 2V/3; at full speed within V/3 of each other): the commands
// of a low rate (10-15 Hz) do. There the slope is the speed the faster chord's box asks for, at
// most V and |m| h / 1 ms for either chord (m over h): still on the chords' side, but the curve
// to a neighbour may then be faster than V or overshoot. Such an interval gets keys between
// its commands (emitBetween): the speed ramps linearly from |sa| to W over tau, holds W, and
// ramps to |sb| over tau. A piece whose speed is linear is a Hermite cubic whose c1 is the mean
// of its end slopes, so it is monotone and no faster than its ends: with W in [0, V] the whole
// interval is monotone (inside the limits) and under V. The area
// W (h - tau) + tau s / 2 = |m| h (s = |sa + sb|) gives W = (|m| h - tau s / 2) / (h - tau),
// which tends to |m| < V as tau -> 0: W >= 0 for tau <= 2 |m| h / s and W <= V for
// tau <= h (V - |m|) / (V - s / 2). tau is the least of these and h / 2 over the joints that
// need keys (a ROS 2 point is shared by all joints); the other joints' curves are cut there
// unchanged. With end slopes of at most |m| h / 1 ms (the cap above), 2 |m| h / s >= 1 ms;
// tau is shorter only next to a chord within a few thousandths of V whose ends are slower, and
// such a chord's box asks both its ends for about V. The ramps are at least kMinRamp_s long,
// so that a ROS 2 point's nanosecond times stay apart. Only a chord at or above V with slower
// ends (the commands themselves as fast as that), or a ramp held at kMinRamp_s, can leave a
// curve over the speed limit; the report counts such segments and warns about them.
#include <algorithm>
#include <cmath>
#include <utility>

#include "obc/curve_reducer.hpp"

namespace obc {

namespace {

/// Speeds within this fraction above the limit, and angles within kLimitSlack_rad outside
/// the limits, count as within them (the rounding of the commands themselves).
constexpr double kSpeedSlack = 1e-9;
constexpr double kLimitSlack_rad = 1e-12;

/// The derivative of one joint's curve over a segment is the quadratic Bezier of c0, c1, c2
/// in u = (t - ta) / h: c0 = sa, c1 = 3m - sa - sb, c2 = sb, with m the chord's slope.
struct SegmentShape {
    double c0, c1, c2;
    double at(double u) const {
        const double v = 1.0 - u;
        return c0 * v * v + 2.0 * c1 * u * v + c2 * u * u;
    }
    /// The largest |derivative| over [0, 1].
    double maxAbs() const {
        double m = std::max(std::fabs(c0), std::fabs(c2));
        const double den = c0 - 2.0 * c1 + c2;
        if (den != 0.0) {
            const double u = (c0 - c1) / den;
            if (u > 0.0 && u < 1.0) m = std::max(m, std::fabs(at(u)));
        }
        return m;
    }
    /// The zeros of the derivative inside (0, 1), where the angle has its extremes.
    int zeros(double out[2]) const {
        const double a = c0 - 2.0 * c1 + c2, b = 2.0 * (c1 - c0), c = c0;
        int n = 0;
        auto keep = [&](double u) {
            if (u > 0.0 && u < 1.0) out[n++] = u;
        };
        const double scale = std::max({std::fabs(a), std::fabs(b), std::fabs(c)});
        if (scale == 0.0) return 0;
        if (std::fabs(a) <= 1e-12 * scale) {
            if (b != 0.0) keep(-c / b);
            return n;
        }
        const double disc = b * b - 4.0 * a * c;
        if (disc < 0.0) return 0;
        const double r = std::sqrt(disc);
        const double q = -0.5 * (b + (b >= 0.0 ? r : -r));  // no cancellation
        if (q != 0.0) {
            keep(q / a);
            keep(c / q);
        } else {
            keep(0.0);
        }
        return n;
    }
};

double bezierAt(double qa, double sa, double qb, double sb, double h, double u) {
    const double p1 = qa + sa * h / 3.0, p2 = qb - sb * h / 3.0, v = 1.0 - u;
    return qa * v * v * v + 3.0 * p1 * u * v * v + 3.0 * p2 * u * u * v + qb * u * u * u;
}

/// The shortest ramp of keys added between two commands [s]: keeps a ROS 2 point's
/// nanosecond times well apart (see the top of the file).
constexpr double kMinRamp_s = 1e-3;

/// A command's slope from its three-point derivative `desired` and its chords m1 (before, over
/// h1) and m2 (after, over h2): in the box of both (see the top of the file); where they do not
/// meet, the speed the faster chord's box asks for, at most V and |m| h / kMinRamp_s for either
/// chord; 0 where the chords differ in sign or one is 0.
double clampedSlope(double desired, double m1, double h1, double m2, double h2, double v) {
    if (!((m1 > 0.0 && m2 > 0.0) || (m1 < 0.0 && m2 < 0.0))) return 0.0;
    const double sg = m1 > 0.0 ? 1.0 : -1.0, a = std::fabs(m1), b = std::fabs(m2);
    const double hi = std::min({1.5 * a, 1.5 * b, v});
    const double need = std::max({0.0, 3.0 * a - 2.0 * v, 3.0 * b - 2.0 * v});
    if (need <= hi) return sg * std::clamp(sg * desired, need, hi);
    return sg * std::min({need, v, a * h1 / kMinRamp_s, b * h2 / kMinRamp_s});
}

}  // namespace

double curveValue(double ta, double qa, double sa, double tb, double qb, double sb, double t) {
    const double h = tb - ta;
    if (!(h > 0.0)) return qb;
    return bezierAt(qa, sa, qb, sb, h, std::clamp((t - ta) / h, 0.0, 1.0));
}

CurveReducer::CurveReducer(const ReducerSettings& settings, Emit emit)
    : set_(settings), emit_(std::move(emit)) {
    tol_ = set_.tolerance_rad < 0.0 ? -1.0 : set_.tolerance_rad * (1.0 - 1e-9);
    vmax_ = set_.max_speed_rad_s * (1.0 + kSpeedSlack);
    if (set_.max_span < 1) set_.max_span = 1;
    buf_.reserve(static_cast<std::size_t>(std::min(set_.max_span, kMaxKeySpan)) + 2);
}

void CurveReducer::add(double time_s, const JointVector& q) {
    if (!buf_.empty() && !(time_s > buf_.back().t)) return;  // a player needs increasing times
    ++stats_.samples;
    buf_.push_back({time_s, q, JointVector::Zero()});
    const std::size_t n = buf_.size();
    if (n >= 2) {
        // The slope at the command before this one: the three-point derivative of uneven
        // steps (one-sided at the very first command of the stream).
        Sample& s = buf_[n - 2];
        const Sample& next = buf_[n - 1];
        const JointVector m2 = (next.q - s.q) / (next.t - s.t);
        if (n >= 3) {
            const Sample& prev = buf_[n - 3];
            const double h1 = s.t - prev.t, h2 = next.t - s.t;
            const JointVector m1 = (s.q - prev.q) / h1;
            s.slope = (m1 * h2 + m2 * h1) / (h1 + h2);
            if (set_.kind == CurveKind::bezier) clampSlope(s, m1, h1, m2, h2);
        } else if (anchor_first_) {
            // an anchor after the first has its slope from before; the first starts at rest
            s.slope = set_.kind == CurveKind::bezier ? JointVector::Zero() : JointVector(m2);
        }
    }
    process(false);
}

void CurveReducer::clampSlope(Sample& s, const JointVector& m1, double h1, const JointVector& m2, double h2) const {
    for (int j = 0; j < kNumArmJoints; ++j)
        s.slope(j) = clampedSlope(s.slope(j), m1(j), h1, m2(j), h2, set_.max_speed_rad_s(j));
}

bool CurveReducer::stepsAllowed(std::size_t b, const JointVector& s0, const JointVector& s1) const {
    const double step = set_.max_step_rad_s * (1.0 + kSpeedSlack);
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (!set_.joints[static_cast<std::size_t>(j)]) continue;
        // the step at the anchor (the first key comes from rest), and at the end, where the
        // next segment leaves with the end's own slope unless it is a corner checked likewise
        const double in = anchor_first_ ? 0.0 : anchor_in_(j);
        if (std::fabs(s0(j) - in) > step || std::fabs(s1(j) - buf_[b].slope(j)) > step) return false;
    }
    return true;
}

void CurveReducer::segmentSlopes(std::size_t b, Mode mode, JointVector& s0, JointVector& s1) const {
    const Sample& a = buf_[0];
    const Sample& e = buf_[b];
    if (mode == Mode::straight || set_.kind == CurveKind::linear) {
        s0 = (e.q - a.q) / (e.t - a.t);
        s1 = s0;
    } else {
        s0 = a.slope;
        s1 = e.slope;
    }
}

bool CurveReducer::test(std::size_t b, Mode mode) const {
    if (tol_ < 0.0) return b == 1;
    if (b > static_cast<std::size_t>(set_.max_span)) return false;
    JointVector s0, s1;
    segmentSlopes(b, mode, s0, s1);
    if (set_.kind == CurveKind::bezier && mode == Mode::straight && !stepsAllowed(b, s0, s1)) return false;
    const Sample& a = buf_[0];
    const Sample& e = buf_[b];
    const double h = e.t - a.t;
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (!set_.joints[static_cast<std::size_t>(j)]) continue;
        const double m = (e.q(j) - a.q(j)) / h;
        const SegmentShape d{s0(j), 3.0 * m - s0(j) - s1(j), s1(j)};
        if (d.maxAbs() > vmax_(j)) return false;
        double u[2];
        const int nz = d.zeros(u);
        for (int k = 0; k < nz; ++k) {
            const double v = bezierAt(a.q(j), s0(j), e.q(j), s1(j), h, u[k]);
            if (v > set_.hi_rad(j) + kLimitSlack_rad || v < set_.lo_rad(j) - kLimitSlack_rad) return false;
        }
        for (std::size_t i = 1; i < b; ++i) {
            const double v = bezierAt(a.q(j), s0(j), e.q(j), s1(j), h, (buf_[i].t - a.t) / h);
            if (!(std::fabs(v - buf_[i].q(j)) <= tol_)) return false;
        }
    }
    return true;
}

double CurveReducer::countJoint(int j, double ta, double qa, double sa, double tb, double qb, double sb,
                                bool& over_speed, bool& over_limits) const {
    const double h = tb - ta, m = (qb - qa) / h;
    const SegmentShape d{sa, 3.0 * m - sa - sb, sb};
    const double vm = d.maxAbs();
    over_speed = over_speed || vm > vmax_(j);
    double u[2];
    const int nz = d.zeros(u);
    for (int k = 0; k < nz; ++k) {
        const double v = bezierAt(qa, sa, qb, sb, h, u[k]);
        over_limits = over_limits || v > set_.hi_rad(j) + kLimitSlack_rad || v < set_.lo_rad(j) - kLimitSlack_rad;
    }
    return vm;
}

void CurveReducer::countPiece(double ta, const JointVector& qa, const JointVector& sa, double tb,
                              const JointVector& qb, const JointVector& sb, bool& over_speed, bool& over_limits) {
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (!set_.joints[static_cast<std::size_t>(j)]) continue;
        const double vm = countJoint(j, ta, qa(j), sa(j), tb, qb(j), sb(j), over_speed, over_limits);
        stats_.max_speed_rad_s(j) = std::max(stats_.max_speed_rad_s(j), vm);
    }
}

bool CurveReducer::emitBetween(const JointVector& s0, const JointVector& s1, bool& over_speed, bool& over_limits) {
    const Sample& a = buf_[0];
    const Sample& e = buf_[1];
    const double h = e.t - a.t;
    std::array<bool, kNumArmJoints> ramp{};
    bool any = false;
    double tau = 0.5 * h;
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (!set_.joints[static_cast<std::size_t>(j)]) continue;
        const double m = (e.q(j) - a.q(j)) / h;
        bool fast = false, outside = false;
        countJoint(j, a.t, a.q(j), s0(j), e.t, e.q(j), s1(j), fast, outside);
        if (!fast && !outside) continue;
        const double v = set_.max_speed_rad_s(j), sg = m >= 0.0 ? 1.0 : -1.0, mm = std::fabs(m);
        const double sum = sg * (s0(j) + s1(j));
        // ramps need end slopes from 0 to V on the chord's side and a chord under V
        if (!(mm > 0.0 && mm < v) || sg * s0(j) < 0.0 || sg * s1(j) < 0.0 || sg * s0(j) > v || sg * s1(j) > v)
            continue;
        ramp[static_cast<std::size_t>(j)] = any = true;
        if (sum > 0.0) tau = std::min(tau, 2.0 * mm * h / sum);                // W >= 0
        if (sum < 2.0 * v) tau = std::min(tau, h * (v - mm) / (v - 0.5 * sum));  // W <= V
    }
    if (!any) return false;
    tau = std::max(tau, std::min(0.5 * h, kMinRamp_s));
    const bool two = tau < 0.5 * h;
    CurveKey k1, k2;
    k1.time_s = a.t + tau;
    k2.time_s = e.t - tau;
    k1.sample = k2.sample = -1;
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (ramp[static_cast<std::size_t>(j)]) {
            const double w = (e.q(j) - a.q(j) - 0.5 * tau * (s0(j) + s1(j))) / (h - tau);
            k1.q(j) = a.q(j) + 0.5 * tau * (s0(j) + w);
            k2.q(j) = two ? e.q(j) - 0.5 * tau * (w + s1(j)) : k1.q(j);
            k1.slope_out(j) = k2.slope_out(j) = w;
        } else {  // the same curve, cut at the keys' times
            const double m = (e.q(j) - a.q(j)) / h;
            const SegmentShape d{s0(j), 3.0 * m - s0(j) - s1(j), s1(j)};
            const double u1 = tau / h, u2 = 1.0 - tau / h;
            k1.q(j) = bezierAt(a.q(j), s0(j), e.q(j), s1(j), h, u1);
            k2.q(j) = bezierAt(a.q(j), s0(j), e.q(j), s1(j), h, u2);
            k1.slope_out(j) = d.at(u1);
            k2.slope_out(j) = d.at(u2);
        }
    }
    k1.slope_in = k1.slope_out;
    k2.slope_in = k2.slope_out;
    countPiece(a.t, a.q, s0, k1.time_s, k1.q, k1.slope_out, over_speed, over_limits);
    if (two) countPiece(k1.time_s, k1.q, k1.slope_out, k2.time_s, k2.q, k2.slope_out, over_speed, over_limits);
    const CurveKey& last = two ? k2 : k1;
    countPiece(last.time_s, last.q, last.slope_out, e.t, e.q, s1, over_speed, over_limits);
    emit_(k1);
    if (two) emit_(k2);
    const long long added = two ? 2 : 1;
    stats_.keys += added;
    stats_.keys_between += added;
    return true;
}

void CurveReducer::emitSegment(std::size_t b, Mode mode) {
    JointVector s0, s1;
    segmentSlopes(b, mode, s0, s1);
    const Sample& a = buf_[0];
    const Sample& e = buf_[b];
    const double h = e.t - a.t;
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (!set_.joints[static_cast<std::size_t>(j)]) continue;
        for (std::size_t i = 1; i < b; ++i) {
            const double v = bezierAt(a.q(j), s0(j), e.q(j), s1(j), h, (buf_[i].t - a.t) / h);
            stats_.max_deviation_rad(j) = std::max(stats_.max_deviation_rad(j), std::fabs(v - buf_[i].q(j)));
        }
    }
    if (set_.kind == CurveKind::bezier && mode == Mode::straight) ++stats_.corners;
    CurveKey k;
    k.time_s = a.t;
    k.sample = anchor_sample_;
    k.q = a.q;
    k.slope_in = anchor_first_ ? s0 : anchor_in_;
    k.slope_out = s0;
    emit_(k);
    ++stats_.keys;
    // Between neighbouring commands where the one curve is too fast: keys between them.
    bool over_speed = false, over_limits = false;
    if (!(b == 1 && set_.kind == CurveKind::bezier && mode == Mode::smooth &&
          emitBetween(s0, s1, over_speed, over_limits)))
        countPiece(a.t, a.q, s0, e.t, e.q, s1, over_speed, over_limits);
    stats_.segments_over_speed += over_speed;
    stats_.segments_over_limits += over_limits;
    anchor_first_ = false;
    anchor_in_ = s1;
    anchor_sample_ += static_cast<long long>(b);
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(b));
    next_ = 1;
    best_ = 0;
}

void CurveReducer::process(bool final) {
    for (;;) {
        const std::size_t avail = final ? buf_.size() : (buf_.empty() ? 0 : buf_.size() - 1);
        if (next_ >= avail) {
            if (final && best_ > 0) {
                emitSegment(best_, best_mode_);
                continue;
            }
            return;
        }
        const std::size_t b = next_;
        Mode mode = set_.kind == CurveKind::linear ? Mode::straight : Mode::smooth;
        bool ok = test(b, mode);
        if (!ok && tol_ >= 0.0 && set_.kind == CurveKind::bezier && set_.corners) {
            mode = Mode::straight;
            ok = test(b, mode);
        }
        if (ok) {
            best_ = b;
            best_mode_ = mode;
            ++next_;
            continue;
        }
        if (b == 1) {
            // Nothing fits between two neighbouring commands: the smooth curve, with keys
            // between them where it is too fast (emitSegment), or Webots' straight line.
            emitSegment(1, set_.kind == CurveKind::bezier ? Mode::smooth : Mode::straight);
            continue;
        }
        emitSegment(best_, best_mode_);
    }
}

void CurveReducer::finish() {
    if (buf_.empty()) return;
    // The last command's slope: 0 (the curve ends at rest), one-sided for straight lines.
    const std::size_t n = buf_.size();
    if (n >= 2) {
        Sample& s = buf_[n - 1];
        s.slope = set_.kind == CurveKind::bezier ? JointVector::Zero()
                                                  : JointVector((s.q - buf_[n - 2].q) / (s.t - buf_[n - 2].t));
    }
    process(true);
    const Sample& last = buf_[0];
    CurveKey k;
    k.time_s = last.t;
    k.sample = anchor_sample_;
    k.q = last.q;
    k.slope_in = anchor_first_ ? JointVector::Zero() : anchor_in_;
    k.slope_out = set_.corners || set_.kind == CurveKind::linear ? JointVector::Zero() : k.slope_in;
    emit_(k);
    ++stats_.keys;
    buf_.clear();
}

}  // namespace obc
