// Tests of src/write/keyframes.cpp: the greedy reduction to keys, checked with an independent
// evaluation of the curves (the Hermite basis, and the derivative sampled densely).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "obc/limits.hpp"
#include "obc/curve_reducer.hpp"

using namespace obc;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The cubic Hermite of values and slopes, in its own basis (not the Bezier form obc uses).
double hermite(double t0, double q0, double v0, double t1, double q1, double v1, double t) {
    const double h = t1 - t0, s = (t - t0) / h;
    return (2 * s * s * s - 3 * s * s + 1) * q0 + (s * s * s - 2 * s * s + s) * h * v0 +
           (-2 * s * s * s + 3 * s * s) * q1 + (s * s * s - s * s) * h * v1;
}
double dhermite(double t0, double q0, double v0, double t1, double q1, double v1, double t) {
    const double h = t1 - t0, s = (t - t0) / h;
    return ((6 * s * s - 6 * s) * q0 + (3 * s * s - 4 * s + 1) * h * v0 + (-6 * s * s + 6 * s) * q1 +
            (3 * s * s - 2 * s) * h * v1) / h;
}

ReducerSettings settings(CurveKind kind, double tol_deg, bool corners = true) {
    ReducerSettings s;
    s.kind = kind;
    s.tolerance_rad = tol_deg < 0 ? -1.0 : tol_deg * kDeg;
    s.joints.fill(true);
    for (int j = 0; j < kNumArmJoints; ++j) {
        s.lo_rad(j) = naoArmLimits()[static_cast<std::size_t>(j)].min_rad;
        s.hi_rad(j) = naoArmLimits()[static_cast<std::size_t>(j)].max_rad;
    }
    s.max_speed_rad_s = maxSpeeds(SpeedLimit::nominal);
    s.corners = corners;
    return s;
}

struct Stream {
    std::vector<double> t;
    std::vector<JointVector> q;
};

/// A seeded smooth motion inside the limits, moving no faster than `speed_fraction` of the
/// nominal speeds, sampled at `rate_hz` with a little jitter in time.
Stream motion(unsigned seed, double seconds, double rate_hz, double speed_fraction) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Stream s;
    const JointVector v = maxSpeeds(SpeedLimit::nominal);
    std::array<double, kNumArmJoints> w{}, ph{}, amp{}, mid{};
    for (int j = 0; j < kNumArmJoints; ++j) {
        const auto& L = naoArmLimits()[static_cast<std::size_t>(j)];
        w[static_cast<std::size_t>(j)] = 0.5 + 3.0 * U(rng);
        ph[static_cast<std::size_t>(j)] = 6.28 * U(rng);
        const double span = 0.45 * (L.max_rad - L.min_rad);
        amp[static_cast<std::size_t>(j)] = std::min(span, speed_fraction * v(j) / w[static_cast<std::size_t>(j)]);
        mid[static_cast<std::size_t>(j)] = 0.5 * (L.max_rad + L.min_rad);
    }
    const long long n = static_cast<long long>(seconds * rate_hz);
    for (long long k = 0; k < n; ++k) {
        const double t = (static_cast<double>(k) + 0.3 * U(rng)) / rate_hz;
        JointVector q;
        for (std::size_t j = 0; j < kNumArmJoints; ++j) q(static_cast<int>(j)) = mid[j] + amp[j] * std::sin(w[j] * t + ph[j]);
        s.t.push_back(t);
        s.q.push_back(q);
    }
    return s;
}

std::vector<CurveKey> reduce(const ReducerSettings& set, const Stream& s, ReducerStats* stats = nullptr) {
    std::vector<CurveKey> keys;
    CurveReducer r(set, [&](const CurveKey& k) { keys.push_back(k); });
    for (std::size_t i = 0; i < s.t.size(); ++i) r.add(s.t[i], s.q[i]);
    r.finish();
    if (stats) *stats = r.stats();
    return keys;
}

/// The curve of joint j at t from the keys: Hermite with out-slope of a and in-slope of b.
double curveAt(const std::vector<CurveKey>& k, int j, double t, CurveKind kind, std::size_t& seg) {
    while (seg + 2 < k.size() && t > k[seg + 1].time_s) ++seg;
    const CurveKey& a = k[seg];
    const CurveKey& b = k[seg + 1];
    if (kind == CurveKind::linear)
        return a.q(j) + (b.q(j) - a.q(j)) * (t - a.time_s) / (b.time_s - a.time_s);
    return hermite(a.time_s, a.q(j), a.slope_out(j), b.time_s, b.q(j), b.slope_in(j), t);
}

}  // namespace

TEST_CASE("keyframes: Bezier keys stay within the tolerance at every sample, in the limits and under the speed limit",
          "[keyframes]") {
    const double tol_deg = GENERATE(0.2, 1.0, 4.0);
    const unsigned seed = GENERATE(1u, 2u, 3u);
    const Stream s = motion(seed, 30.0, 50.0, 0.9);
    for (int j = 0; j < kNumArmJoints; ++j) {
        ReducerSettings set = settings(CurveKind::bezier, tol_deg);
        set.joints.fill(false);
        set.joints[static_cast<std::size_t>(j)] = true;
        ReducerStats st;
        const auto keys = reduce(set, s, &st);
        REQUIRE(keys.size() >= 2);
        CHECK(keys.front().time_s == s.t.front());
        CHECK(keys.back().time_s == s.t.back());
        CHECK(static_cast<long long>(keys.size()) == st.keys);
        CHECK(keys.size() * 4 <= s.t.size());
        std::size_t seg = 0;
        double worst = 0.0;
        for (std::size_t i = 0; i < s.t.size(); ++i)
            worst = std::max(worst, std::fabs(curveAt(keys, j, s.t[i], CurveKind::bezier, seg) - s.q[i](j)));
        CHECK(worst <= tol_deg * kDeg);
        CHECK(st.max_deviation_rad(j) == Approx(worst).margin(1e-12));
        const auto& L = naoArmLimits()[static_cast<std::size_t>(j)];
        const double v = maxSpeeds(SpeedLimit::nominal)(j);
        for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
            const CurveKey& a = keys[k];
            const CurveKey& b = keys[k + 1];
            CHECK(b.time_s > a.time_s);
            if (a.sample >= 0) CHECK(a.q(j) == s.q[static_cast<std::size_t>(a.sample)](j));  // keys are commands
            for (int m = 0; m <= 64; ++m) {
                const double t = a.time_s + (b.time_s - a.time_s) * m / 64.0;
                const double y = hermite(a.time_s, a.q(j), a.slope_out(j), b.time_s, b.q(j), b.slope_in(j), t);
                const double dy = dhermite(a.time_s, a.q(j), a.slope_out(j), b.time_s, b.q(j), b.slope_in(j), t);
                if (std::fabs(dy) > v * (1 + 1e-6) || y < L.min_rad - 1e-9 || y > L.max_rad + 1e-9) {
                    FAIL_CHECK("joint " << j << " segment " << k << " at " << t << ": " << y << ", " << dy);
                    break;
                }
            }
        }
        CHECK(st.segments_over_speed == 0);
        CHECK(st.segments_over_limits == 0);
    }
}

TEST_CASE("keyframes: keys shared by all joints (ROS 2, Webots) hold for every joint", "[keyframes]") {
    const Stream s = motion(7, 20.0, 30.0, 0.8);
    for (CurveKind kind : {CurveKind::bezier, CurveKind::linear}) {
        ReducerStats st;
        const auto keys = reduce(settings(kind, 1.0, false), s, &st);
        CHECK(keys.size() < s.t.size() / 2);
        for (int j = 0; j < kNumArmJoints; ++j) {
            std::size_t seg = 0;
            for (std::size_t i = 0; i < s.t.size(); ++i)
                REQUIRE(std::fabs(curveAt(keys, j, s.t[i], kind, seg) - s.q[i](j)) <= 1.0 * kDeg);
        }
        if (kind == CurveKind::bezier)  // one slope per key
            for (const CurveKey& k : keys) CHECK(k.slope_in == k.slope_out);
    }
}

TEST_CASE("keyframes: without a tolerance every command is a key, with its three-point slope where it is safe",
          "[keyframes]") {
    const Stream s = motion(4, 3.0, 40.0, 0.5);
    const auto keys = reduce(settings(CurveKind::bezier, -1.0, false), s);
    REQUIRE(keys.size() == s.t.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        CHECK(keys[i].time_s == s.t[i]);
        CHECK(keys[i].q == s.q[i]);
        CHECK(keys[i].sample == static_cast<long long>(i));
    }
    // an inner key's slope: the derivative of the parabola through it and its neighbours
    const std::size_t i = 10;
    const double t0 = s.t[i - 1], t1 = s.t[i], t2 = s.t[i + 1];
    const double q0 = s.q[i - 1](0), q1 = s.q[i](0), q2 = s.q[i + 1](0);
    const double parabola = q0 * (t1 - t2) / ((t0 - t1) * (t0 - t2)) + q1 * (2 * t1 - t0 - t2) / ((t1 - t0) * (t1 - t2)) +
                            q2 * (t1 - t0) / ((t2 - t0) * (t2 - t1));
    CHECK(keys[i].slope_out(0) == Approx(parabola).epsilon(1e-9));
}

TEST_CASE("keyframes: a straight motion needs two keys, a pause is cut at the span's bound", "[keyframes]") {
    Stream line;
    for (int k = 0; k <= 300; ++k) {
        JointVector q = JointVector::Constant(0.1);
        q(3) = -0.5;
        q(7) = 0.5;
        q(0) = 0.002 * k;
        line.t.push_back(0.02 * k);
        line.q.push_back(q);
    }
    CHECK(reduce(settings(CurveKind::linear, 0.5), line).size() == 2);
    CHECK(reduce(settings(CurveKind::bezier, 0.5), line).size() == 2);
    Stream still;
    for (int k = 0; k < 2000; ++k) {
        still.t.push_back(0.02 * k);
        still.q.push_back(line.q[0]);
    }
    // 1999 intervals in spans of at most kMaxKeySpan samples
    CHECK(reduce(settings(CurveKind::bezier, 0.5), still).size() ==
          static_cast<std::size_t>((1999 + kMaxKeySpan - 1) / kMaxKeySpan + 1));
    // a time that does not increase is left out
    Stream dup = line;
    dup.t[5] = dup.t[4];
    ReducerStats st;
    reduce(settings(CurveKind::linear, 0.5), dup, &st);
    CHECK(st.samples == static_cast<long long>(line.t.size()) - 1);
}

TEST_CASE("keyframes: where no smooth curve keeps the speed limit, Bezier keys get a corner", "[keyframes]") {
    // from rest, a step at the full nominal speed: a smooth curve through the samples
    // overshoots the speed, a straight one does not
    const double v = maxSpeeds(SpeedLimit::nominal)(0);
    Stream s;
    double q = 0.0;
    for (int k = 0; k < 40; ++k) {
        if (k >= 10 && k < 20) q += v * 0.02;
        JointVector p = JointVector::Zero();
        p(0) = q - 0.5;
        p(3) = -0.5;
        p(7) = 0.5;
        s.t.push_back(0.02 * k);
        s.q.push_back(p);
    }
    ReducerSettings set = settings(CurveKind::bezier, 0.01);
    set.joints.fill(false);
    set.joints[0] = true;
    ReducerStats st;
    const auto keys = reduce(set, s, &st);
    CHECK(st.corners > 0);
    CHECK(st.segments_over_speed == 0);
    CHECK(st.max_speed_rad_s(0) <= v * (1 + 1e-9));
    std::size_t seg = 0;
    for (std::size_t i = 0; i < s.t.size(); ++i)
        CHECK(std::fabs(curveAt(keys, 0, s.t[i], CurveKind::bezier, seg) - s.q[i](0)) <= 0.01 * kDeg);
}

TEST_CASE("keyframes: curveValue is the Hermite of the keys' values and slopes", "[keyframes]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-2.0, 2.0);
    for (int k = 0; k < 100; ++k) {
        const double ta = U(rng), h = 0.1 + std::fabs(U(rng)), qa = U(rng), qb = U(rng), sa = U(rng), sb = U(rng);
        const double t = ta + h * (0.5 + 0.25 * U(rng));
        CHECK(curveValue(ta, qa, sa, ta + h, qb, sb, t) == Approx(hermite(ta, qa, sa, ta + h, qb, sb, t)).margin(1e-12));
    }
    CHECK(curveValue(1.0, 0.3, 5.0, 2.0, -0.4, 7.0, 1.0) == 0.3);
    CHECK(curveValue(1.0, 0.3, 5.0, 2.0, -0.4, 7.0, 2.0) == Approx(-0.4).margin(1e-15));
}

namespace {

/// Samples one joint's curve at 1 ms steps (and at every key) from the keys, independently of
/// the reducer: the largest |speed| / V, the farthest past a limit [rad], and the largest
/// change of slope at a key (the first key comes from rest, the last ends there).
struct Sampled {
    double speed_ratio = 0.0, past_limit = -1e9, step = 0.0;
};
Sampled sampleCurve(const std::vector<CurveKey>& k, int j, double v, bool from_rest) {
    const auto& L = naoArmLimits()[static_cast<std::size_t>(j)];
    Sampled r;
    for (std::size_t i = 0; i + 1 < k.size(); ++i) {
        const CurveKey& a = k[i];
        const CurveKey& b = k[i + 1];
        const int steps = std::max(1, static_cast<int>(std::ceil((b.time_s - a.time_s) / 0.001)));
        for (int m = 0; m <= steps; ++m) {
            const double t = std::min(a.time_s + 0.001 * m, b.time_s);
            const double y = hermite(a.time_s, a.q(j), a.slope_out(j), b.time_s, b.q(j), b.slope_in(j), t);
            const double dy = dhermite(a.time_s, a.q(j), a.slope_out(j), b.time_s, b.q(j), b.slope_in(j), t);
            r.speed_ratio = std::max(r.speed_ratio, std::fabs(dy) / v);
            r.past_limit = std::max({r.past_limit, y - L.max_rad, L.min_rad - y});
        }
    }
    for (std::size_t i = 0; i < k.size(); ++i) {
        const double in = i == 0 && from_rest ? 0.0 : k[i].slope_in(j);
        const double out = i + 1 == k.size() && from_rest ? 0.0 : k[i].slope_out(j);
        r.step = std::max(r.step, std::fabs(out - in));
    }
    return r;
}

/// One joint (LShoulderPitch, V = 6.14 rad/s) at `rate_hz`: at rest, up at full speed, a
/// reversal as fast as 40 rad/s^2 allows from one command to the next, down at full speed,
/// and to rest: the commands keep V and the acceleration limit in the safe stage's discrete
/// sense (chords), which no cubic through them with their three-point slopes does.
Stream reversal(double rate_hz) {
    const double v = maxSpeeds(SpeedLimit::nominal)(0), dt = 1.0 / rate_hz, a = 40.0;
    Stream s;
    double q = -1.0, speed = 0.0;
    std::vector<double> target;
    for (int k = 0; k < 3; ++k) target.push_back(0.0);
    for (double w = a * dt; w < v; w += a * dt) target.push_back(w);
    for (int k = 0; k < 3; ++k) target.push_back(v);
    for (double w = v - a * dt; w > -v; w -= a * dt) target.push_back(w);
    for (int k = 0; k < 3; ++k) target.push_back(-v);
    for (double w = -v + a * dt; w < 0.0; w += a * dt) target.push_back(w);
    for (int k = 0; k < 3; ++k) target.push_back(0.0);
    for (std::size_t k = 0; k < target.size(); ++k) {
        JointVector p = JointVector::Zero();
        p(3) = -0.5;
        p(7) = 0.5;
        p(0) = q;
        s.t.push_back(dt * static_cast<double>(k + 1));
        s.q.push_back(p);
        speed = target[k];
        q += speed * dt;
    }
    return s;
}

/// One joint (LShoulderRoll, V = 5.33) driven into its upper limit at 0.9 V and clipped there
/// for a few commands, then down as fast into its lower limit, clipped there too: the keys at
/// the limits have neighbours that move fast (the clipping stops them within one command), and
/// the curve through them must not cross the limits.
Stream atLimit(double rate_hz) {
    const auto& L = naoArmLimits()[1];
    const double v = 0.9 * maxSpeeds(SpeedLimit::nominal)(1), dt = 1.0 / rate_hz;
    Stream s;
    double q = L.max_rad - 0.6;
    for (int k = 0; k < 40; ++k) {
        const double t = dt * (k + 1);
        JointVector p = JointVector::Zero();
        p(3) = -0.5;
        p(7) = 0.5;
        p(1) = std::clamp(q, L.min_rad, L.max_rad);
        s.t.push_back(t);
        s.q.push_back(p);
        q += (k < 18 ? v : -v) * dt;
        if (k == 18) q = L.max_rad;
    }
    return s;
}

}  // namespace

TEST_CASE("keyframes: a fast reversal and keys at a joint limit keep the limits and the speed limit at 1 ms steps",
          "[keyframes]") {
    const double rate = GENERATE(50.0, 15.0, 10.0);
    const int joint = GENERATE(0, 1);
    const Stream s = joint == 0 ? reversal(rate) : atLimit(rate);
    const double v = maxSpeeds(SpeedLimit::nominal)(joint);
    // every command a point (trajectory.yaml at the command rate), reduced to 1 deg with one
    // slope per key (trajectory.yaml thinned) and with corners (keyframes.json)
    struct Case {
        double tol_deg;
        bool corners;
    };
    for (const Case c : {Case{-1.0, false}, Case{1.0, false}, Case{1.0, true}}) {
        ReducerSettings set = settings(CurveKind::bezier, c.tol_deg, c.corners);
        set.max_step_rad_s = 40.0 * 0.02;
        if (c.corners) {
            set.joints.fill(false);
            set.joints[static_cast<std::size_t>(joint)] = true;
        }
        ReducerStats st;
        const auto keys = reduce(set, s, &st);
        INFO("rate " << rate << " joint " << joint << " tolerance " << c.tol_deg << " corners " << c.corners);
        const Sampled r = sampleCurve(keys, joint, v, c.corners);
        CHECK(r.speed_ratio <= 1.0 + 1e-9);
        CHECK(r.past_limit <= 1e-12);
        if (c.corners) CHECK(r.step <= 0.8 * (1.0 + 1e-9));
        CHECK(st.segments_over_speed == 0);
        CHECK(st.segments_over_limits == 0);
        // every command is a key, or within the tolerance of the curve
        std::size_t seg = 0;
        double worst = 0.0;
        for (std::size_t i = 0; i < s.t.size(); ++i)
            worst = std::max(worst, std::fabs(curveAt(keys, joint, s.t[i], CurveKind::bezier, seg) - s.q[i](joint)));
        CHECK(worst <= std::max(c.tol_deg, 0.0) * kDeg + 1e-12);
        // the curve starts and ends at rest; keys between commands only where needed
        CHECK(keys.front().slope_out(joint) == 0.0);
        CHECK(keys.back().slope_in(joint) == 0.0);
        long long between = 0;
        for (const CurveKey& k : keys) between += k.sample < 0;
        CHECK(between == st.keys_between);
        if (joint == 0 && rate == 50.0) CHECK(between == 0);  // the 50 Hz reversal's slopes suffice
    }
}

TEST_CASE("keyframes: a stop at a limit within one command needs keys between commands", "[keyframes]") {
    // at 10 Hz the clipped joint goes from 4.8 rad/s to rest within one command: the slope at
    // the limit is 0, and no slope before it makes the one cubic keep V, so keys are added
    // there, and the curve still passes every command exactly
    const Stream s = atLimit(10.0);
    ReducerStats st;
    const auto keys = reduce(settings(CurveKind::bezier, -1.0, false), s, &st);
    CHECK(st.keys_between > 0);
    CHECK(static_cast<long long>(keys.size()) == static_cast<long long>(s.t.size()) + st.keys_between);
    std::size_t i = 0;
    for (const CurveKey& k : keys) {
        if (k.sample < 0) continue;
        REQUIRE(i < s.t.size());
        CHECK(k.time_s == s.t[i]);
        CHECK(k.q == s.q[i]);
        CHECK(k.sample == static_cast<long long>(i));
        ++i;
    }
    CHECK(i == s.t.size());
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) CHECK(keys[k + 1].time_s - keys[k].time_s >= 1e-3);
    // the joints that need no keys between keep their curves: cut, not changed
    for (std::size_t k = 0; k < keys.size(); ++k)
        for (int j : {0, 2, 3}) CHECK(keys[k].q(j) == Approx(s.q[0](j)).margin(1e-12));
    const Sampled r = sampleCurve(keys, 1, maxSpeeds(SpeedLimit::nominal)(1), false);
    CHECK(r.speed_ratio <= 1.0 + 1e-9);
    CHECK(r.past_limit <= 1e-12);
}

TEST_CASE("keyframes: corners change the slope by at most the step allowed", "[keyframes]") {
    // the motion of the corner test above: with the step bounded the keys are smooth where a
    // corner would jump, and within the tolerance
    const Stream s = motion(5, 10.0, 50.0, 0.95);
    for (double step : {0.8, 0.05}) {
        ReducerSettings set = settings(CurveKind::bezier, 1.0);
        set.max_step_rad_s = step;
        set.joints.fill(false);
        set.joints[2] = true;
        ReducerStats st;
        const auto keys = reduce(set, s, &st);
        const Sampled r = sampleCurve(keys, 2, maxSpeeds(SpeedLimit::nominal)(2), true);
        CHECK(r.step <= step * (1.0 + 1e-9));
        CHECK(r.speed_ratio <= 1.0 + 1e-9);
        std::size_t seg = 0;
        for (std::size_t i = 0; i < s.t.size(); ++i)
            CHECK(std::fabs(curveAt(keys, 2, s.t[i], CurveKind::bezier, seg) - s.q[i](2)) <= 1.0 * kDeg);
    }
}
