// Tests of src/pipeline/job.cpp: a run on threads writes what a run on one thread writes, and
// fails with the same error; the names of result folders.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "obc/ik.hpp"
#include "obc/job.hpp"
#include "obc/joints.hpp"
#include "obc/output.hpp"

using obc::parseSynthSeed;
using obc::resultFolders;
using obc::synthSeedProblem;
using V = std::vector<std::string>;

namespace {

std::string readAll(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// The files of a result folder, by name, with their bytes.
std::map<std::string, std::string> folderFiles(const std::string& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename().string()] = readAll(e.path());
    return files;
}

// The error of runFit(job), or "" when it succeeds.
std::string errorOf(const obc::FitJob& job) {
    try {
        obc::runFit(job);
    } catch (const obc::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("job: on threads, the same result files and the same errors as on one thread", "[job]") {
    const std::string dir = "/tmp/obc-test-job-" + std::to_string(::getpid());
    obc::removeTree(dir);
    std::filesystem::create_directories(dir);
    obc::SynthOptions synth;
    synth.duration_s = 150;  // 4500 frames: many batches read ahead, 30 windows
    synth.noise_m = 0.01;
    synth.output = dir + "/capture.csv";
    obc::runSynth(synth);
    for (auto stage : {obc::CommandStageKind::safe, obc::CommandStageKind::plain}) {
        obc::FitJob job;
        job.input = synth.output;
        job.command.stage = stage;
        job.output_dir = dir + "/one";
        obc::runFit(job);
        job.overlap = true;
        job.output_dir = dir + "/threads";
        obc::runFit(job);
        const auto one = folderFiles(dir + "/one"), threads = folderFiles(dir + "/threads");
        CHECK(one.size() >= 7);
        CHECK(one == threads);
        obc::removeTree(dir + "/one");
        obc::removeTree(dir + "/threads");
    }
    // A bad line at the start, after some batches of frames, near the end: the same message,
    // and no result folder. Then a frame that goes back in time, found after reading, a few
    // lines before a line the reader rejects: the frames read before a reader's error are
    // still checked first.
    std::vector<std::string> lines;
    {
        std::istringstream in(readAll(synth.output));
        for (std::string l; std::getline(in, l);) lines.push_back(l);
    }
    for (std::size_t bad : {std::size_t(2), std::size_t(1500), lines.size() - 3, std::size_t(0)}) {
        CAPTURE(bad);
        const std::size_t cut = bad != 0 ? bad : 1600, back = bad != 0 ? 0 : cut - 5;
        {
            std::ofstream f(dir + "/bad.csv", std::ios::binary);
            for (std::size_t i = 0; i < lines.size(); ++i) {
                if (i + 1 == cut)
                    f << lines[i].substr(0, lines[i].size() / 2) << ",x\n";
                else if (i + 1 == back)
                    f << "0.5" << lines[i].substr(lines[i].find(',')) << '\n';
                else
                    f << lines[i] << '\n';
            }
        }
        obc::FitJob job;
        job.input = dir + "/bad.csv";
        job.output_dir = dir + "/bad";
        const std::string one = errorOf(job);
        CHECK(one.find("bad.csv:" + std::to_string(bad != 0 ? cut : back) + ": ") != std::string::npos);
        job.overlap = true;
        CHECK(errorOf(job) == one);
        CHECK_FALSE(std::filesystem::exists(job.output_dir));
    }
    obc::removeTree(dir);
}

TEST_CASE("job: result folders of one input", "[job]") {
    CHECK(resultFolders({"data/capture.csv"}, "") == V{"capture.obc"});
    CHECK(resultFolders({"-"}, "live") == V{"live"});
    CHECK(resultFolders({"a/b.x.csv"}, "out") == V{"out"});
    // a trailing slash, ".", ".." name the parent
    CHECK(resultFolders({"a/b.csv"}, "out/") == V{"out/b"});
    CHECK(resultFolders({"a/b.csv"}, "out//") == V{"out/b"});
    CHECK(resultFolders({"a/b.csv"}, ".") == V{"./b"});
    CHECK(resultFolders({"a/b.csv"}, "x/..") == V{"x/../b"});
    CHECK(resultFolders({"a/b.csv"}, "/") == V{"/b"});
    CHECK(resultFolders({"a/b.csv"}, "x.") == V{"x."});
}

TEST_CASE("job: repeated names are numbered per name, before .obc", "[job]") {
    CHECK(resultFolders({"na/x.csv", "p.csv", "nb/x.csv"}, "multi") == V{"multi/x", "multi/p", "multi/x-2"});
    CHECK(resultFolders({"na/x.csv", "p.csv", "nb/x.csv"}, "") == V{"x.obc", "p.obc", "x-2.obc"});
    CHECK(resultFolders({"a/x.csv", "x-2.csv", "b/x.csv"}, "") == V{"x.obc", "x-2.obc", "x-3.obc"});
    // an input whose own name is free keeps it, whatever comes before it
    CHECK(resultFolders({"a/x.csv", "b/x.csv", "x-2.csv"}, "") == V{"x.obc", "x-3.obc", "x-2.obc"});
    CHECK(resultFolders({"a/x.csv", "b/x.csv", "c/x-2.csv"}, "res/") == V{"res/x", "res/x-3", "res/x-2"});
    CHECK(resultFolders({"a/x.csv", "c/x-2.csv", "b/x.csv"}, "res/") == V{"res/x", "res/x-2", "res/x-3"});
    CHECK(resultFolders({"b/x-2.csv", "a/x.csv", "c/x-2.csv", "d/x.csv"}, "") ==
          V{"x-2.obc", "x.obc", "x-2-2.obc", "x-3.obc"});
    CHECK(resultFolders({"-", "b/stdin.csv"}, "o/") == V{"o/stdin", "o/stdin-2"});
}

TEST_CASE("synth: a seed is an unsigned 64-bit integer in plain digits", "[job][synth]") {
    CHECK(parseSynthSeed("0") == 0ull);
    CHECK(parseSynthSeed("007") == 7ull);
    CHECK(parseSynthSeed("18446744073709551615") == 18446744073709551615ull);
    for (const char* bad : {"", "-1", "+1", "18446744073709551616", "99999999999999999999", "1e23", "1.0", "0x1", " 1"})
        CHECK_FALSE(parseSynthSeed(bad));
    CHECK(synthSeedProblem("7").empty());
    CHECK(synthSeedProblem("-1") ==
          "'-1' is not a seed: a seed is a whole number from 0 to 18446744073709551615, written as plain digits");
}

TEST_CASE("job: result folders are distinct for any names (seeded)", "[job]") {
    std::mt19937 g(15);
    const V names{"x", "x-2", "x-3", "y", "x-2-2", "stdin", "-"};
    for (int round = 0; round < 200; ++round) {
        V inputs;
        const int n = 1 + static_cast<int>(g() % 12);
        for (int i = 0; i < n; ++i) {
            std::string name = names[g() % names.size()];
            inputs.push_back(name == "-" ? name : "d" + std::to_string(g() % 3) + "/" + name + ".csv");
        }
        for (const std::string& o : {std::string(), std::string("out"), std::string("out/")}) {
            const V f = resultFolders(inputs, o);
            REQUIRE(f.size() == inputs.size());
            CHECK(std::set<std::string>(f.begin(), f.end()).size() == f.size());
            if (n > 1 || o != "out") {
                // the first input of each name keeps the name itself
                std::set<std::string> seen;
                for (std::size_t i = 0; i < inputs.size(); ++i) {
                    std::string base = inputs[i] == "-" ? "stdin" : inputs[i].substr(3, inputs[i].size() - 7);
                    const std::string plain = o.empty() ? base + ".obc" : "out/" + base;
                    // the first input of each name keeps it; the others take numbered names
                    // that are no input's own name
                    if (seen.insert(base).second) CHECK(f[i] == plain);
                    else CHECK(f[i] != plain);
                }
            }
        }
    }
}

TEST_CASE("job: an arm swung behind the back past horizontal keeps its ShoulderPitch keys on its side",
          "[job]") {
    // both arms' ShoulderPitch from 150 degrees (hanging back) to 210 and back twice a second for
    // 6 s (the IK's atan2 wraps at 180), through the forward chain into a skeleton CSV
    const std::string dir = "/tmp/obc-test-job-behind-" + std::to_string(::getpid());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream csv(dir + "/behind.csv");
    const obc::Joint arm[6] = {obc::Joint::left_shoulder,  obc::Joint::left_elbow,  obc::Joint::left_hand,
                               obc::Joint::right_shoulder, obc::Joint::right_elbow, obc::Joint::right_hand};
    csv << "time";
    for (obc::Joint j : arm)
        for (const char* a : {"_x", "_y", "_z"}) csv << ',' << obc::kSkeletonJointNames[static_cast<std::size_t>(j)] << a;
    csv << '\n';
    csv.precision(17);
    for (int i = 0; i <= 180; ++i) {
        obc::JointVector q;
        const double pitch = (180.0 - 30.0 * std::cos(2.0 * M_PI * i / 15.0)) * M_PI / 180.0;
        q << pitch, 0.3, 0.2, -0.5, pitch, -0.3, -0.2, 0.5;
        const obc::Frame f = obc::skeletonFromAngles(q);
        csv << i / 30.0;
        for (obc::Joint j : arm)
            for (int a = 0; a < 3; ++a) csv << ',' << f.joints[static_cast<std::size_t>(j)](a);
        csv << '\n';
    }
    csv.close();
    for (const char* preset : {"thesis", "fidelity"}) {
        INFO(preset);
        obc::FitJob job;
        job.options = obc::presetOptions(preset);
        job.input = dir + "/behind.csv";
        job.output_dir = dir + "/out-" + preset;
        obc::runFit(job);
        const auto json = readAll(job.output_dir + "/commands.json");
        // the keys of each ShoulderPitch: once past +1.5 rad they never go below -1.5 (or back)
        const auto c = nlohmann::json::parse(json);
        for (int j : {0, 4}) {
            bool above = false, below = false;
            for (const auto& v : c["angleLists"][j]) {
                const double x = v.get<double>();
                above = above || x > 1.5;
                below = below || x < -1.5;
            }
            CHECK(above);
            CHECK_FALSE(below);
        }
    }
    std::filesystem::remove_all(dir);
}
