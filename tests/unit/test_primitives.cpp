// Tests of src/fit/primitives.cpp: the Fourier and B-spline bases and primitive files.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "obc/composer.hpp"
#include "obc/error.hpp"
#include "obc/fit.hpp"

using namespace obc;

namespace {

/// Least-squares fit of one target over samples t = a..b with a library laid over [a, b].
struct Fit {
    PrimVector alpha;
    double max_error = 0.0;
};
template <class F>
Fit fitOver(const PrimitiveLibrary& lib, double a, double b, int samples, F target) {
    WindowFitter fitter(lib, 1e12);
    std::vector<double> ts;
    for (int i = 0; i < samples; ++i) ts.push_back(a + (b - a) * i / (samples - 1));
    for (double t : ts) fitter.add(lib.evaluate(t, a, b), JointVector::Constant(target(t)));
    const WindowSolution s = fitter.solve();
    REQUIRE(s.status == SolveStatus::solved);
    Fit f;
    f.alpha = s.alpha.row(0).transpose();
    for (double t : ts) f.max_error = std::max(f.max_error, std::abs(s.alpha.row(0).dot(lib.evaluate(t, a, b)) - target(t)));
    return f;
}

std::string writeFile(const std::string& name, const std::string& text) {
    std::ofstream(name) << text;
    return name;
}

}  // namespace

TEST_CASE("B-splines: a partition of unity that reproduces constants and any cubic exactly", "[primitives]") {
    PrimitiveLibrary lib;
    parsePrimitives("bspline:0.5", 6.0, lib);
    REQUIRE(lib.size() == 15);  // round(6 / 0.5) + 3
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> coef(-2.0, 2.0);
    for (double t = 2.0; t <= 8.0; t += 0.037) CHECK(lib.evaluate(t, 2.0, 8.0).sum() == Approx(1.0).epsilon(1e-14));
    CHECK(fitOver(lib, 2.0, 8.0, 181, [](double) { return 0.7; }).max_error < 1e-12);
    for (int trial = 0; trial < 5; ++trial) {
        const double c0 = coef(rng), c1 = coef(rng), c2 = coef(rng), c3 = coef(rng);
        auto cubic = [&](double t) { const double x = t - 5.0; return c0 + c1 * x + c2 * x * x + c3 * x * x * x / 10.0; };
        CHECK(fitOver(lib, 2.0, 8.0, 181, cubic).max_error < 1e-9);
    }
    // ... and not a quartic: the test can fail
    CHECK(fitOver(lib, 2.0, 8.0, 181, [](double t) { return std::pow(t - 5.0, 4) / 20.0; }).max_error > 1e-6);
    // local: at most four splines are non-zero at any time
    for (double t = 2.0; t <= 8.0; t += 0.1) CHECK((lib.evaluate(t, 2.0, 8.0).array() != 0.0).count() <= 4);
}

TEST_CASE("Fourier basis: each of its own harmonics gets weight 1, the others 0", "[primitives]") {
    PrimitiveLibrary lib;
    parsePrimitives("fourier:3", 5.0, lib);
    REQUIRE(lib.size() == 7);
    const double a = 10.0, b = 15.0;
    for (int k = 0; k < lib.size(); ++k) {
        auto harmonic = [&](double t) {
            const double u = (t - a) / (b - a);
            if (k == 0) return 1.0;
            const int m = (k + 1) / 2;
            return k % 2 == 1 ? std::cos(M_PI * m * u) : std::sin(M_PI * m * u);  // independent formula
        };
        const Fit f = fitOver(lib, a, b, 101, harmonic);
        for (int i = 0; i < lib.size(); ++i) CHECK(f.alpha(i) == Approx(i == k ? 1.0 : 0.0).margin(1e-9));
        CHECK(f.max_error < 1e-12);
    }
}

TEST_CASE("primitive library names: unknown libraries and out-of-range values are usage errors", "[primitives]") {
    PrimitiveLibrary lib;
    CHECK_THROWS_WITH(parsePrimitives("fourir:3", 5.0, lib), Catch::Contains("unknown library 'fourir'"));
    CHECK_THROWS_WITH(parsePrimitives("spline", 5.0, lib),
                      Catch::Contains("unknown library 'spline'; use thesis, fourier:K, bspline:S[:L] or a CSV file"));
    CHECK_THROWS_WITH(parsePrimitives("fourier", 5.0, lib), Catch::Contains("'fourier' needs its number: fourier:K"));
    CHECK_THROWS_WITH(parsePrimitives("Thesis", 5.0, lib), Catch::Contains("unknown library 'Thesis'"));
    CHECK_THROWS_WITH(parsePrimitives("fourier:8", 5.0, lib), Catch::Contains("0 to 7"));
    CHECK_THROWS_WITH(parsePrimitives("fourier:1.5", 5.0, lib), Catch::Contains("whole number"));
    CHECK_THROWS_WITH(parsePrimitives("bspline:0", 5.0, lib), Catch::Contains("positive"));
    CHECK_THROWS_WITH(parsePrimitives("bspline:0.1", 5.0, lib), Catch::Contains("more than 16"));
    try {
        parsePrimitives("bspline:x", 5.0, lib);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::usage);
    }
    parsePrimitives("thesis", 5.0, lib);
    CHECK(lib.kind == PrimitiveKind::thesis);
    CHECK(lib.size() == 5);
}

TEST_CASE("a primitive file that holds the target gives it weight 1 and zero error", "[primitives]") {
    // The target over one 5 s window at 20 Hz (101 samples), the file sampled at the same points.
    auto target = [](double t) { return 0.4 * std::sin(1.3 * t) + 0.1 * t; };
    std::string text = "wave,bias\n";
    for (int i = 0; i <= 100; ++i) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", target(0.05 * i), std::cos(0.05 * i));
        text += buf;
    }
    const std::string path = writeFile("test_primitives_target.csv", text);
    PipelineOptions o;
    parsePrimitives(path, o.window_s, o.library);
    REQUIRE(o.library.kind == PrimitiveKind::file);
    REQUIRE(o.library.size() == 2);
    struct Rec : WindowSink {
        std::vector<WindowResult> w;
        std::vector<SampleOut> s;
        void onWindow(const WindowResult& r, const std::vector<SampleOut>& x) override {
            w.push_back(r);
            s.insert(s.end(), x.begin(), x.end());
        }
    } rec;
    Composer c(o, {&rec});
    for (int i = 0; i <= 100; ++i) {
        AngleSample s;
        s.t_s = s.time_s = 0.05 * i;
        s.human = JointVector::Constant(target(s.t_s));
        c.add(s);
    }
    c.finish();
    REQUIRE(rec.w.size() == 1);
    for (int j = 0; j < kNumArmJoints; ++j) {
        CHECK(rec.w[0].solution.alpha(j, 0) == Approx(1.0).epsilon(1e-12));
        CHECK(rec.w[0].solution.alpha(j, 1) == Approx(0.0).margin(1e-12));
        CHECK(rec.w[0].joints[static_cast<std::size_t>(j)].cost == Approx(0.0).margin(1e-20));
    }
    for (const SampleOut& s : rec.s) CHECK(s.composed(0) == Approx(s.human(0)).margin(1e-12));
    std::remove(path.c_str());
}

TEST_CASE("bad primitive files are data errors naming file, line and column", "[primitives]") {
    struct Case {
        const char* text;
        std::int64_t line;
        const char* where;
    };
    const Case cases[] = {
        {"a,b\n1,2\n3\n", 3, "column 2 is missing"},                 // ragged
        {"a,b\n1,2\n3,4,5\n", 3, "column 3 is one too many"},        // ragged
        {"a,b\n1,2\n3,nan\n", 3, "column 2 ('b')"},                  // NaN
        {"a,b\n1,2\n3,x\n", 3, "column 2 ('b')"},                    // not a number
        {"a,b\n1,2\n", 2, "at least two rows"},                      // one sample
        {"a,2\n1,2\n3,4\n", 1, "column 2 of the header"},            // not a name
        {"a,a\n1,2\n3,4\n", 1, "names a primitive twice"},
    };
    for (const Case& c : cases) {
        const std::string path = writeFile("test_primitives_bad.csv", c.text);
        try {
            readPrimitiveFile(path);
            FAIL("accepted: " << c.text);
        } catch (const DataError& e) {
            CHECK(e.info().file == path);
            CHECK(e.info().line == c.line);
            CHECK_THAT(std::string(e.what()), Catch::Contains(c.where));
        }
        std::remove(path.c_str());
    }
}

TEST_CASE("bspline:S:L: the smoothness penalty is parsed, described and checked", "[primitives]") {
    PrimitiveLibrary lib;
    parsePrimitives("bspline:0.5:0.25", 6.0, lib);
    CHECK(lib.kind == PrimitiveKind::bspline);
    CHECK(lib.size() == 15);
    CHECK(lib.smoothing == 0.25);
    CHECK(lib.penaltyPerWeight() == Approx(0.25 / 15.0).epsilon(1e-15));
    CHECK(lib.describe() == "bspline:0.5:0.25");
    parsePrimitives(lib.describe(), 6.0, lib);  // the description parses back to the same library
    CHECK(lib.smoothing == 0.25);
    parsePrimitives("bspline:0.5", 6.0, lib);  // without L: no penalty
    CHECK(lib.smoothing == 0.0);
    CHECK(lib.penaltyPerWeight() == 0.0);
    CHECK(lib.describe() == "bspline:0.5");
    parsePrimitives("fourier:2", 6.0, lib);
    CHECK(lib.penaltyPerWeight() == 0.0);
    CHECK_THROWS_WITH(parsePrimitives("bspline:0.5:-1", 6.0, lib), Catch::Contains("L must be 0 to 1e+06"));
    CHECK_THROWS_WITH(parsePrimitives("bspline:0.5:2e6", 6.0, lib), Catch::Contains("L must be 0 to 1e+06"));
    CHECK_THROWS_WITH(parsePrimitives("bspline:0.5:x", 6.0, lib), Catch::Contains("penalty 'x' is not a plain decimal number"));
    CHECK_THROWS_WITH(parsePrimitives("fourier:2:1", 6.0, lib), Catch::Contains("'2:1' is not a plain decimal number"));
}
