// Tests of src/write/writers.cpp: the result files read back with an independent CSV parser
// (fast-cpp-csv-parser) and checked against the thesis' recurrences.
// fast-cpp-csv-parser is third-party code: its own warnings are not ours
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>
#include <nlohmann/json.hpp>
#include <fstream>

#include "obc/job.hpp"
#include "obc/limits.hpp"
#include "obc/output.hpp"
#include "obc/posture.hpp"
#include "obc/writers.hpp"

using namespace obc;

namespace {
std::string tempDir(const char* tag) {
    std::string d = "/tmp/obc-test-writers-" + std::string(tag) + "-" + std::to_string(::getpid());
    removeTree(d);
    return d;
}
}  // namespace

TEST_CASE("trajectory.csv and weights.csv obey the composition, the PI recurrence and the limits", "[writers]") {
    // the safe stage's regulator starts at the posture (StandInit), the plain stage's at 0
    const auto stage = GENERATE(CommandStageKind::safe, CommandStageKind::plain);
    const double start = stage == CommandStageKind::safe ? namedPosture("StandInit").angles_rad(0) : 0.0;
    const std::string dir = tempDir("traj");
    FitJob job;
    job.input = std::string(OBC_SOURCE_DIR) + "/data/wave.csv";
    job.output_dir = dir;
    job.command.stage = stage;
    job.options.speed_limit = SpeedLimit::off;  // then command = clip(regulated) exactly
    runFit(job);

    // weights of LShoulderPitch per window
    std::map<long, std::array<double, 5>> alpha;
    {
        io::CSVReader<7> w(dir + "/weights.csv");
        w.read_header(io::ignore_extra_column, "window", "joint", "alpha_1", "alpha_2", "alpha_3", "alpha_4", "alpha_5");
        long k;
        std::string joint;
        std::array<double, 5> a;
        while (w.read_row(k, joint, a[0], a[1], a[2], a[3], a[4]))
            if (joint == "LShoulderPitch") alpha[k] = a;
    }
    REQUIRE(alpha.size() == 4);

    io::CSVReader<5> t(dir + "/trajectory.csv");
    t.read_header(io::ignore_extra_column, "time", "LShoulderPitch_human", "LShoulderPitch_composed",
                  "LShoulderPitch_regulated", "LShoulderPitch_persample");
    double time, human, composed, regulated, command;
    double t0 = NAN, reg = start, integral = 0, last_error = 0;
    const double w[5] = {0.25, 0.5, 1, 2, 4};
    const auto& lim = naoArmLimits()[0];
    int rows = 0;
    while (t.read_row(time, human, composed, regulated, command)) {
        if (rows++ == 0) t0 = time;
        const double el = time - t0;
        const long k = el <= 5.0 ? 0 : static_cast<long>(std::ceil(el / 5.0)) - 1;
        double c = 0;
        for (int i = 0; i < 5; ++i) c += alpha.at(k)[static_cast<std::size_t>(i)] * std::cos(w[i] * el);
        REQUIRE(composed == Approx(c).margin(1e-12));
        const double e = composed - reg;  // the thesis' PI, from the file's own composed column
        integral += last_error;
        reg += 0.15 * e + 0.00001 * integral;
        last_error = e;
        REQUIRE(regulated == Approx(reg).margin(1e-12));
        REQUIRE(command == Approx(std::clamp(regulated, lim.min_rad, lim.max_rad)).margin(1e-15));
        REQUIRE(std::isfinite(human));
    }
    CHECK(rows == 601);
    removeTree(dir);
}

TEST_CASE("commands.csv and commands.json hold the same commands, times after the lead-in", "[writers]") {
    const std::string dir = tempDir("cmd");
    FitJob job;
    job.input = std::string(OBC_SOURCE_DIR) + "/data/wave-angles.csv";
    job.output_dir = dir;
    job.command.stage = CommandStageKind::plain;  // the per-sample writers (the safe stage's: test_command_stage.cpp)
    job.options.lead_in_s = 2.5;
    runFit(job);
    std::ifstream jf(dir + "/commands.json");
    const nlohmann::json j = nlohmann::json::parse(jf);
    io::CSVReader<9> c(dir + "/commands.csv");
    c.read_header(io::ignore_no_column, "time", "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
                  "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll");
    double t, q[8], t0 = NAN;
    std::size_t i = 0;
    while (c.read_row(t, q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7])) {
        if (i == 0) t0 = t;
        for (std::size_t k = 0; k < 8; ++k) {
            // fast-cpp-csv-parser rounds its own way in the last bit: compare to 1e-15
            REQUIRE(j["angleLists"][k][i].get<double>() == Approx(q[k]).margin(1e-15));
            REQUIRE(j["timeLists"][k][i].get<double>() == Approx(2.5 + (t - t0)).margin(1e-12));
        }
        ++i;
    }
    CHECK(i == j["angleLists"][0].size());
    CHECK(j["isAbsolute"].get<bool>());
    removeTree(dir);
}

TEST_CASE("appendJsonString writes valid UTF-8 JSON for any bytes", "[writers]") {
    auto json = [](std::string_view s) {
        std::string out;
        appendJsonString(out, s);
        return out;
    };
    CHECK(json("b\xff.csv") == "\"b\xEF\xBF\xBD.csv\"");
    CHECK(json("caf\xc3\xa9") == "\"caf\xc3\xa9\"");
    CHECK(json("\xe2\x82") == "\"\xEF\xBF\xBD\xEF\xBF\xBD\"");  // a cut sequence
    CHECK(json("q\"\\\x01") == "\"q\\\"\\\\\\u0001\"");
    std::mt19937 g(7);
    for (int round = 0; round < 300; ++round) {
        std::string s(g() % 200, '\0');
        for (char& c : s) c = static_cast<char>(g() % 256);
        const std::string out = json(s);
        // nlohmann parses it (it rejects invalid UTF-8) into a string
        const auto parsed = nlohmann::json::parse(out, nullptr, false);
        REQUIRE_FALSE(parsed.is_discarded());
        CHECK(parsed.is_string());
    }
}

TEST_CASE("a non-finite number about to be written is an internal error", "[writers]") {
    auto sample = [](double t) {
        SampleOut s;
        s.time_s = s.t_s = t;
        s.line = static_cast<std::int64_t>(10 * t) + 2;
        s.human = s.subject = s.composed = s.regulated = s.command = JointVector::Constant(0.1);
        return s;
    };
    std::vector<SampleOut> window{sample(0.0), sample(0.1), sample(0.2)};
    WindowText text(1.0, WindowText::Parts{});
    text.format(window);  // finite: fine
    for (double bad : {NAN, INFINITY, -INFINITY}) {
        for (int where = 0; where < 5; ++where) {
            std::vector<SampleOut> w = window;
            if (where == 0) w[1].time_s = bad;
            if (where == 1) w[1].human(2) = bad;
            if (where == 2) w[1].composed(7) = bad;
            if (where == 3) w[1].regulated(0) = bad;
            if (where == 4) w[1].command(4) = bad;
            try {
                text.format(w);
                FAIL("no error for " << bad << " at " << where);
            } catch (const Error& e) {
                CHECK(e.code() == ExitCode::software);
                const std::string m = e.what();
                CHECK(m.rfind("internal error: a non-finite number (", 0) == 0);
                CHECK(m.find("the sample at ") != std::string::npos);
                CHECK(m.find("(line 3)") != std::string::npos);
            }
        }
    }
    std::string b;
    CHECK_THROWS_AS(appendJsonNumber(b, NAN), Error);
}
