// Tests of src/smooth/pi.cpp against hand-computed steps of the recurrence.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "obc/error.hpp"
#include "obc/options.hpp"
#include "obc/smooth.hpp"

using namespace obc;

TEST_CASE("PI regulator: the first three steps by hand", "[pi]") {
    PiRegulator pi(0.15, 0.00001);
    const JointVector d = JointVector::Constant(1.0);
    // step 1: error 1, integral 0 + 0 = 0, regulated 0 + 0.15*1 + 0 = 0.15
    CHECK(pi.step(d)(0) == Approx(0.15).epsilon(1e-15));
    // step 2: error 0.85, integral 0 + 1 = 1, regulated 0.15 + 0.1275 + 0.00001 = 0.27751
    CHECK(pi.step(d)(0) == Approx(0.27751).epsilon(1e-15));
    // step 3: error 0.72249, integral 1 + 0.85 = 1.85,
    //         regulated 0.27751 + 0.1083735 + 0.0000185 = 0.385902
    CHECK(pi.step(d)(3) == Approx(0.385902).epsilon(1e-14));
}

TEST_CASE("PI regulator: joints are independent and follow the scalar recurrence", "[pi]") {
    PiRegulator pi(0.15, 0.00001);
    JointVector d;
    d << 1, -1, 0.5, -0.5, 2, -2, 0, 0.25;
    // an independent scalar implementation, one joint at a time
    double reg[8] = {}, integral[8] = {}, last[8] = {};
    for (int i = 0; i < 500; ++i) {
        JointVector in = d * std::cos(0.01 * i);
        const JointVector r = pi.step(in);
        for (int j = 0; j < 8; ++j) {
            const double e = in(j) - reg[j];
            integral[j] += last[j];
            reg[j] += 0.15 * e + 0.00001 * integral[j];
            last[j] = e;
            REQUIRE(r(j) == reg[j]);
        }
    }
    CHECK(pi.regulated()(6) == 0.0);  // a zero input keeps its joint at exactly zero
}

TEST_CASE("PI regulator: gains per joint, each joint its own scalar recurrence", "[pi]") {
    const PerJoint kp = parsePerJoint("0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8", "--kp");
    const PerJoint ki = parsePerJoint("0,0.01,0.02,0.03,0.04,0.05,0.06,0.07", "--ki");
    PiRegulator pi(kp, ki);
    double reg[8] = {}, integral[8] = {}, last[8] = {};
    for (int i = 0; i < 300; ++i) {
        const JointVector in = JointVector::Constant(std::sin(0.02 * i));
        const JointVector r = pi.step(in);
        for (int j = 0; j < 8; ++j) {
            const double e = in(j) - reg[j];
            integral[j] += last[j];
            reg[j] += (0.1 * (j + 1)) * e + (0.01 * j) * integral[j];
            last[j] = e;
            REQUIRE(r(j) == Approx(reg[j]).margin(1e-15));
        }
    }
}

TEST_CASE("PI gains per joint: each joint's pair is checked, the refusal names the joint", "[pi]") {
    PipelineOptions o;
    o.kp = parsePerJoint("0.15,0.15,0.15,0.15,0.15,0.15,0.15,1.5", "--kp");
    try {
        validateOptions(o);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::usage);
        CHECK(std::string(e.what()).rfind("--kp 1.5 --ki 1e-05 for RElbowRoll: the PI regulator needs", 0) == 0);
    }
    o.kp = 1.5;  // the same gain for all: no joint named
    CHECK_THROWS_WITH(validateOptions(o), Catch::StartsWith("--kp 1.5 --ki 1e-05: the PI regulator needs"));
    o.kp = parsePerJoint("0.15,0.2,0.3,0.4,0.5,0.6,0.7,0.8", "--kp");
    CHECK_NOTHROW(validateOptions(o));
    CHECK(settingText(settingSpec("--kp"), o) == "PI kp 0.15,0.2,0.3,0.4,0.5,0.6,0.7,0.8");
    CHECK(std::get<double>(settingValue(settingSpec("--ki"), o)) == 0.00001);
}

namespace {

// The scalar recurrence of docs/method.md §7.1 run directly for a constant desired value 1:
// returns the errors e_1..e_steps (e_n = 1 - regulated before step n).
std::vector<double> simulateErrors(double kp, double ki, int steps) {
    std::vector<double> e;
    double reg = 0.0, integral = 0.0, last = 0.0;
    for (int n = 0; n < steps; ++n) {
        const double err = 1.0 - reg;
        e.push_back(err);
        integral += last;
        reg += kp * err + ki * integral;
        last = err;
        if (!std::isfinite(reg) || std::fabs(reg) > 1e12) break;
    }
    return e;
}

enum class Outcome { converges, diverges, undecided };

Outcome classify(double kp, double ki, int steps) {
    const std::vector<double> e = simulateErrors(kp, ki, steps);
    const double last = std::fabs(e.back());
    if (static_cast<int>(e.size()) < steps || last > 1e6) return Outcome::diverges;
    if (last < 1e-9) return Outcome::converges;
    return Outcome::undecided;
}

// A sample whose error has the sign opposite to both neighbours: the output flips every step.
bool flipsEverySample(const std::vector<double>& e) {
    const double tiny = 1e-12;
    for (std::size_t i = 1; i + 1 < e.size(); ++i) {
        if (std::fabs(e[i - 1]) < tiny || std::fabs(e[i]) < tiny || std::fabs(e[i + 1]) < tiny) continue;
        if ((e[i] > 0) != (e[i - 1] > 0) && (e[i] > 0) != (e[i + 1] > 0)) return true;
    }
    return false;
}

}  // namespace

TEST_CASE("PI gains: the default is accepted, the reported bang-bang and NaN gains are not", "[pi]") {
    CHECK(piGainsAccepted(0.15, 0.00001));
    CHECK(piGainsStable(0.15, 0.00001));
    for (auto [kp, ki] : {std::pair{5.0, 0.00001}, {100.0, 0.00001}, {1e300, 0.00001}, {0.15, 1e300},
                          {-1.0, 0.00001}, {0.15, 1.0}, {0.15, -0.001}}) {
        INFO("kp " << kp << " ki " << ki);
        CHECK_FALSE(piGainsAccepted(kp, ki));
        CHECK_FALSE(piGainsStable(kp, ki));
        CHECK(classify(kp, ki, 5000) == Outcome::diverges);
    }
    // kp = ki = 0: the output never moves (a double root at z = 1)
    CHECK_FALSE(piGainsStable(0.0, 0.0));
    CHECK(simulateErrors(0.0, 0.0, 100).back() == 1.0);
    CHECK_FALSE(piGainsAccepted(std::nan(""), 0.0));
    CHECK_FALSE(piGainsStable(0.15, INFINITY));
    // a P regulator: ki = 0 converges for 0 < kp < 2, accepted up to kp = 1 (no overshoot)
    CHECK(piGainsAccepted(1.0, 0.0));
    CHECK_FALSE(piGainsAccepted(1.5, 0.0));
    CHECK(piGainsStable(1.5, 0.0));
    CHECK(flipsEverySample(simulateErrors(1.5, 0.0, 50)));
}

TEST_CASE("PI gains: the stable region's edges against a direct simulation", "[pi]") {
    // The triangle of Jury's conditions: ki > 0, ki < kp, ki > 2 kp - 4, corners (0,0), (2,0), (4,4).
    // Points a little inside each edge converge, a little outside diverge.
    const double d = 0.02;
    struct Edge {
        double kp, ki;      // a point on the edge
        double nkp, nki;    // the inward normal
    };
    for (double s : {0.2, 0.5, 0.8}) {
        for (Edge g : {Edge{4.0 * s, 0.0, 0.0, 1.0},                         // ki = 0 (0 < kp < 4)
                       Edge{4.0 * s, 4.0 * s, 0.7071, -0.7071},              // ki = kp
                       Edge{2.0 + 2.0 * s, 4.0 * s, -0.8944, 0.4472}}) {     // ki = 2 kp - 4
            if (g.ki == 0.0 && g.kp >= 2.0) continue;  // beyond kp = 2 the edge ki = 0 is outside
            const double in_kp = g.kp + d * g.nkp, in_ki = g.ki + d * g.nki;
            const double out_kp = g.kp - d * g.nkp, out_ki = g.ki - d * g.nki;
            INFO("edge point kp " << g.kp << " ki " << g.ki);
            CHECK(piGainsStable(in_kp, in_ki));
            CHECK(classify(in_kp, in_ki, 200000) == Outcome::converges);
            CHECK_FALSE(piGainsStable(out_kp, out_ki));
            CHECK(classify(out_kp, out_ki, 200000) == Outcome::diverges);
        }
    }
}

TEST_CASE("PI gains: seeded random gains, the region against a direct simulation", "[pi]") {
    std::mt19937_64 rng(20261215);
    std::uniform_real_distribution<double> ukp(-1.0, 5.0), uki(-1.0, 5.0);
    int decided = 0, accepted = 0;
    for (int i = 0; i < 3000; ++i) {
        const double kp = ukp(rng), ki = uki(rng);
        const Outcome o = classify(kp, ki, 20000);
        if (o == Outcome::undecided) continue;  // too close to the edge for 20000 steps
        ++decided;
        INFO("kp " << kp << " ki " << ki);
        CHECK(piGainsStable(kp, ki) == (o == Outcome::converges));
        if (piGainsAccepted(kp, ki)) {
            ++accepted;
            CHECK(o == Outcome::converges);
            CHECK_FALSE(flipsEverySample(simulateErrors(kp, ki, 2000)));
        }
    }
    CHECK(decided > 2900);
    CHECK(accepted > 50);
    // the gains accepted but for the sign flips: stable, and some of them flip every sample
    int flipping = 0;
    for (int i = 0; i < 2000; ++i) {
        const double kp = 4.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        const double ki = kp * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        if (!piGainsStable(kp, ki) || piGainsAccepted(kp, ki)) continue;
        flipping += flipsEverySample(simulateErrors(kp, ki, 2000));
    }
    CHECK(flipping > 100);
}
