// The greedy reduction of a stream of commands to the fewest keys that stay within a
// tolerance of them (src/write/keyframes.cpp): Bezier keys (NAOqi, Choregraphe, ROS 2 with
// velocities) or straight lines (Webots' motion player).
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <vector>

#include "obc/types.hpp"

namespace obc {

/// At most this many command samples between two keys (bounds memory and time per key).
inline constexpr int kMaxKeySpan = 512;

/// A key of a reduced curve. The curve between keys a and b is the cubic Bezier whose handles
/// lie one third of the interval after a and before b, with slopes slope_out(a) and
/// slope_in(b) [rad/s]: in time it is the cubic Hermite of those values and slopes.
struct CurveKey {
    double time_s = 0.0;
    /// index of the command it is (0 = the first command); -1 for a key added between two
    /// neighbouring commands (see CurveReducer)
    long long sample = 0;
    JointVector q = JointVector::Zero();
    JointVector slope_in = JointVector::Zero(), slope_out = JointVector::Zero();
};

enum class CurveKind {
    bezier,  ///< cubic Bezier / Hermite between keys (NAOqi, Choregraphe, ROS 2 with velocities)
    linear,  ///< straight lines between keys (Webots' motion player)
};

struct ReducerSettings {
    CurveKind kind = CurveKind::bezier;
    std::array<bool, kNumArmJoints> joints{};  ///< the joints checked; they share the keys
    double tolerance_rad = -1.0;               ///< < 0: every command is a key
    JointVector lo_rad = JointVector::Zero(), hi_rad = JointVector::Zero();  ///< joint limits
    JointVector max_speed_rad_s = JointVector::Zero();
    /// bezier: a key may have different slopes before and after it (a corner), used where no
    /// smooth curve fits; without, every key has one slope.
    bool corners = true;
    /// bezier with corners: the largest change of slope a corner may make at a key [rad/s]
    /// (the acceleration limit over one 20 ms cycle of NAOqi); smooth keys make none.
    double max_step_rad_s = std::numeric_limits<double>::infinity();
    int max_span = kMaxKeySpan;
};

/// What a reduction did, for the report.
struct ReducerStats {
    long long samples = 0, keys = 0;
    JointVector max_deviation_rad = JointVector::Zero();  ///< |curve - command| at the commands
    JointVector max_speed_rad_s = JointVector::Zero();     ///< the fastest the curve moves
    long long segments_over_speed = 0;   ///< segments faster than the limit somewhere
    long long segments_over_limits = 0;  ///< segments leaving the joint limits somewhere
    long long corners = 0;               ///< segments drawn straight because no smooth one fitted
    long long keys_between = 0;          ///< keys added between neighbouring commands (bezier)
};

/// The greedy reduction of a stream of commands: from each key, the curve is stretched over as
/// many commands as it can while it stays within the tolerance of every command it passes (for
/// every joint of the set), inside the joint limits and no faster than the speed limit (both
/// checked on the curve itself, between the commands too); the last command where it still
/// did becomes the next key. Holds at most max_span + 1 commands.
///
/// bezier: each command's slope is its three-point derivative clamped so that the curve
/// between it and either neighbour is monotone (so inside the limits) and under the speed
/// limit, and the first and last commands' slopes are 0 (src/write/keyframes.cpp gives the
/// argument). Where the commands change speed too abruptly for any such slope, the curve
/// between two neighbouring commands gets one or two keys between them (`sample` -1) whose
/// speeds ramp like a trapezoid, again monotone and under the speed limit. Corners are
/// allowed only where they change the slope by at most max_step_rad_s.
class CurveReducer {
public:
    using Emit = std::function<void(const CurveKey&)>;
    CurveReducer(const ReducerSettings& settings, Emit emit);
    void add(double time_s, const JointVector& q);
    /// Emits the remaining keys (the last with slope_out 0 when corners are allowed).
    void finish();
    const ReducerStats& stats() const { return stats_; }

private:
    struct Sample {
        double t;
        JointVector q, slope;
    };
    enum class Mode { smooth, straight };
    void process(bool final);
    bool test(std::size_t b, Mode mode) const;
    void emitSegment(std::size_t b, Mode mode);
    void segmentSlopes(std::size_t b, Mode mode, JointVector& s0, JointVector& s1) const;
    bool stepsAllowed(std::size_t b, const JointVector& s0, const JointVector& s1) const;
    void clampSlope(Sample& s, const JointVector& m1, double h1, const JointVector& m2, double h2) const;
    double countJoint(int j, double ta, double qa, double sa, double tb, double qb, double sb, bool& over_speed,
                      bool& over_limits) const;
    void countPiece(double ta, const JointVector& qa, const JointVector& sa, double tb, const JointVector& qb,
                    const JointVector& sb, bool& over_speed, bool& over_limits);
    bool emitBetween(const JointVector& s0, const JointVector& s1, bool& over_speed, bool& over_limits);

    ReducerSettings set_;
    Emit emit_;
    ReducerStats stats_;
    std::vector<Sample> buf_;  // buf_[0] is the anchor key
    std::size_t next_ = 1;     // the next candidate end
    std::size_t best_ = 0;     // the farthest end found acceptable (0: none yet)
    Mode best_mode_ = Mode::smooth;
    long long anchor_sample_ = 0;
    JointVector anchor_in_ = JointVector::Zero();
    bool anchor_first_ = true;
    double tol_ = 0.0;
    JointVector vmax_ = JointVector::Zero();
};

/// The value of one joint's curve between keys a and b at time t (the cubic Bezier with
/// handles at one third of the interval).
double curveValue(double ta, double qa, double sa, double tb, double qb, double sb, double t);

}  // namespace obc
