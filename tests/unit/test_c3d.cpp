// c3d reader: files written here in every variant (processor types, int16 and float32 points,
// LABELS2, subject prefixes, missing points, analog data, long trials, each marker set,
// --marker-map), read back to the known NAO angles they were made from.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "angle_testing.hpp"
#include "obc/error.hpp"
#include "obc/ik.hpp"
#include "obc/reader.hpp"
#include "reader_testing.hpp"

using namespace obc;
using testing::at;
using testing::Read;

namespace {

// ---- a C3D writer, from the C3D.ORG user guide ----

struct C3dFile {
    int processor = 84;          // 84 Intel, 85 DEC, 86 MIPS
    double scale = 0.5;          // POINT:SCALE; < 0: float32 points
    double rate_hz = 100.0;
    std::vector<std::string> labels;
    /// frames[f][p]: the point in file units; NaN x: missing (residual -1)
    std::vector<std::vector<Vec3>> frames;
    int analog_channels = 0, analog_per_frame = 1;
    std::string units = "mm", y_screen = "+Z";
    long long first_frame = 1;
    bool trial_fields = false;   // TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD
    int param_block = 2;
    long long header_frames = -1;  // the frame count the header gives (-1: the real one)
    bool pad = true;               // the last block filled up with zeros
};

class Bytes {
public:
    explicit Bytes(int processor) : proc_(processor) {}
    std::string out;
    void u8(int v) { out.push_back(static_cast<char>(v & 0xFF)); }
    void u16(unsigned v) {
        if (proc_ == 86) {
            u8(static_cast<int>(v >> 8));
            u8(static_cast<int>(v));
        } else {
            u8(static_cast<int>(v));
            u8(static_cast<int>(v >> 8));
        }
    }
    void i16(int v) { u16(static_cast<unsigned>(v) & 0xFFFFu); }
    void f32(double value) {
        float f = static_cast<float>(proc_ == 85 ? value * 4.0 : value);
        std::uint32_t bits = 0;
        std::memcpy(&bits, &f, sizeof bits);
        if (proc_ == 85) {  // VAX F: the word with sign and exponent first, each little-endian
            u16(bits >> 16);
            u16(bits & 0xFFFFu);
        } else if (proc_ == 86) {
            for (int s = 24; s >= 0; s -= 8) u8(static_cast<int>(bits >> s));
        } else {
            for (int s = 0; s <= 24; s += 8) u8(static_cast<int>(bits >> s));
        }
    }
    void text(const std::string& s) { out += s; }
    void padTo(std::size_t n) { out.resize(n, '\0'); }

private:
    int proc_;
};

struct ParamValue {
    int group;
    std::string name;
    int type;
    std::vector<int> dims;
    std::string data;  // already encoded
};

std::string writeC3d(const C3dFile& c) {
    const int proc = c.processor;
    auto enc = [&](auto fill) {
        Bytes b(proc);
        fill(b);
        return b.out;
    };
    const std::size_t points = c.labels.size();
    const long long count = static_cast<long long>(c.frames.size());
    const long long last = c.first_frame + (c.header_frames >= 0 ? c.header_frames : count) - 1;
    std::vector<ParamValue> params;
    auto chars = [&](int g, const std::string& name, const std::vector<std::string>& items,
                     int len) {
        std::string d;
        for (const std::string& s : items) d += s + std::string(static_cast<std::size_t>(len) - s.size(), ' ');
        params.push_back({g, name, -1, {len, static_cast<int>(items.size())}, d});
    };
    auto int1 = [&](int g, const std::string& name, int v) {
        params.push_back({g, name, 2, {}, enc([&](Bytes& b) { b.i16(v); })});
    };
    auto float1 = [&](int g, const std::string& name, double v) {
        params.push_back({g, name, 4, {}, enc([&](Bytes& b) { b.f32(v); })});
    };
    int1(1, "USED", static_cast<int>(points));
    float1(1, "SCALE", c.scale);
    float1(1, "RATE", c.rate_hz);
    int1(1, "FRAMES", static_cast<int>(count & 0xFFFF));
    for (std::size_t k = 0; k * 255 < points; ++k) {
        const std::vector<std::string> part(c.labels.begin() + static_cast<long>(k * 255),
                                            c.labels.begin() + static_cast<long>(std::min(points, k * 255 + 255)));
        chars(1, k == 0 ? "LABELS" : "LABELS" + std::to_string(k + 1), part, 16);
    }
    chars(1, "UNITS", {c.units}, 4);
    chars(1, "X_SCREEN", {"+X"}, 2);
    if (!c.y_screen.empty()) chars(1, "Y_SCREEN", {c.y_screen}, 2);
    int1(2, "USED", c.analog_channels);
    float1(2, "RATE", c.rate_hz * c.analog_per_frame);
    if (c.trial_fields) {
        auto field = [&](const char* name, long long v) {
            params.push_back({3, name, 2, {2}, enc([&](Bytes& b) {
                                  b.u16(static_cast<unsigned>(v & 0xFFFF));
                                  b.u16(static_cast<unsigned>(v >> 16));
                              })});
        };
        field("ACTUAL_START_FIELD", c.first_frame);
        field("ACTUAL_END_FIELD", last);
    }

    // the parameter section, then DATA_START once its length is known
    Bytes sec(proc);
    auto group = [&](int id, const std::string& name) {
        sec.u8(static_cast<int>(name.size()));
        sec.u8(-id);
        sec.text(name);
        sec.i16(3);  // offset field, description length, no description
        sec.u8(0);
    };
    group(1, "POINT");
    group(2, "ANALOG");
    group(3, "TRIAL");
    std::size_t data_start_at = 0;
    params.push_back({1, "DATA_START", 2, {}, enc([&](Bytes& b) { b.i16(0); })});
    for (const ParamValue& p : params) {
        sec.u8(-static_cast<int>(p.name.size()));  // locked: negative name length
        sec.u8(p.group);
        sec.text(p.name);
        const int rest = 2 + 1 + 1 + static_cast<int>(p.dims.size()) + static_cast<int>(p.data.size()) + 1;
        sec.i16(rest);
        sec.u8(p.type);
        sec.u8(static_cast<int>(p.dims.size()));
        for (int d : p.dims) sec.u8(d);
        if (p.name == "DATA_START") data_start_at = sec.out.size();
        sec.text(p.data);
        sec.u8(0);
    }
    sec.u8(0);
    sec.u8(0);
    const std::size_t blocks = (sec.out.size() + 4 + 511) / 512;
    const int data_block = c.param_block + static_cast<int>(blocks);
    {
        Bytes ds(proc);
        ds.i16(data_block);
        sec.out.replace(data_start_at, 2, ds.out);
    }

    Bytes f(proc);
    // header
    f.u8(c.param_block);
    f.u8(0x50);
    f.u16(static_cast<unsigned>(points));
    f.u16(static_cast<unsigned>(c.analog_channels * c.analog_per_frame));
    f.u16(static_cast<unsigned>(std::min<long long>(c.first_frame, 65535)));
    f.u16(static_cast<unsigned>(std::min<long long>(last, 65535)));
    f.u16(10);
    f.f32(c.scale);
    f.u16(static_cast<unsigned>(data_block));
    f.u16(static_cast<unsigned>(c.analog_per_frame));
    f.f32(c.rate_hz);
    f.padTo(512 * static_cast<std::size_t>(c.param_block - 1));
    f.u8(1);
    f.u8(0x50);
    f.u8(static_cast<int>(blocks));
    f.u8(proc);
    f.text(sec.out);
    f.padTo(512 * static_cast<std::size_t>(data_block - 1));
    const bool floats = c.scale < 0;
    for (std::size_t k = 0; k < c.frames.size(); ++k) {
        for (const Vec3& p : c.frames[k]) {
            const bool missing = std::isnan(p.x());
            for (int a = 0; a < 3; ++a) {
                const double v = missing ? 0.0 : p[a];
                if (floats)
                    f.f32(v);
                else
                    f.i16(static_cast<int>(std::lround(v / c.scale)));
            }
            if (floats)
                f.f32(missing ? -1.0 : 0.25);
            else
                f.i16(missing ? -1 : 3);
        }
        for (int a = 0; a < c.analog_channels * c.analog_per_frame; ++a) {
            if (floats)
                f.f32(1000.0 + a);
            else
                f.i16(-1 - a);  // negative analog values, unlike residuals, mean nothing
        }
    }
    if (c.pad) f.padTo((f.out.size() + 511) / 512 * 512);
    return f.out;
}

// ---- skeletons on the file's grid ----

const double kA = std::atan2(3.0, 4.0), kB = std::atan2(4.0, 3.0);  // cos, sin in fifths

/// Angles whose sines and cosines are multiples of 1/5 (3-4-5 triangles): with an upper arm
/// a multiple of 25 and a forearm a multiple of 625 grid units, every point is on the grid, so
/// int16 points hold it exactly.
JointVector gridAngles(std::mt19937_64& rng) {
    const std::vector<double> pitch = {0, kA, -kA, kB, -kB}, roll = {kA, kB},
                              yaw = {0, kA, -kA, kB, -kB, M_PI / 2, -M_PI / 2},
                              elbow = {kA, kB};
    auto pick = [&](const std::vector<double>& v) {
        return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
    };
    JointVector q;
    q << pick(pitch), pick(roll), pick(yaw), -pick(elbow), pick(pitch), -pick(roll), pick(yaw),
        pick(elbow);
    return q;
}

constexpr double kGridMm = 0.5;

/// The canonical skeleton [mm] for `q`, on the 0.5 mm grid when `grid`.
Frame skeletonMm(const JointVector& q, bool grid) {
    Frame f = skeletonFromAngles(q, 0.0, Vec3(2500.0, 0.0, 1000.0), 25 * 20 * kGridMm,
                                 625 * kGridMm, 360.0);
    // the joints off the arms at the same places as skeletonFromAngles's, in mm
    const Vec3 origin(2500.0, 0.0, 1000.0);
    const std::pair<Joint, Vec3> body[] = {
        {Joint::neck, {0, 0, 50}},          {Joint::head, {0, 0, 300}},
        {Joint::torso, {0, 0, -250}},       {Joint::left_hip, {0, -100, -500}},
        {Joint::right_hip, {0, 100, -500}}, {Joint::left_knee, {0, -100, -950}},
        {Joint::right_knee, {0, 100, -950}}, {Joint::left_foot, {0, -100, -1400}},
        {Joint::right_foot, {0, 100, -1400}}};
    for (const auto& [j, p] : body) f.joints[static_cast<std::size_t>(j)] = origin + p;
    if (grid)
        for (Vec3& p : f.joints)
            for (int a = 0; a < 3; ++a) {
                const double r = std::round(p[a] / kGridMm) * kGridMm;
                REQUIRE(std::abs(r - p[a]) < 1e-9);
                p[a] = r;
            }
    return f;
}

/// Canonical point [mm] in a lab whose vertical is `up` ("+z" or "+y").
Vec3 toLab(const Vec3& c, const std::string& up) {
    if (up == "+y") return Vec3(c.y(), c.z(), c.x());  // inverse of (x,y,z) -> (z,x,y)
    return c;
}

using Points = std::map<std::string, Vec3>;

/// The markers of a set for one canonical skeleton [mm].
Points markers(const Frame& s, const std::string& set) {
    auto j = [&](Joint k) { return at(s, k); };
    const Vec3 d(0, 0, 15.0);  // the two wrist markers either side of the wrist
    if (set == "art")
        return {{"HEAD", j(Joint::head)},          {"NECK", j(Joint::neck)},
                {"LTSP", j(Joint::torso)},         {"LSHO", j(Joint::neck)},
                {"LUAR", j(Joint::left_shoulder)}, {"LLAR", j(Joint::left_elbow)},
                {"LHAN", j(Joint::left_hand)},     {"RUAR", j(Joint::right_shoulder)},
                {"RLAR", j(Joint::right_elbow)},   {"RHAN", j(Joint::right_hand)},
                {"LULE", j(Joint::left_hip)},      {"RULE", j(Joint::right_hip)}};
    if (set == "pig")
        return {{"C7", j(Joint::neck) + Vec3(50, 0, 0)}, {"CLAV", j(Joint::neck) - Vec3(50, 0, 0)},
                {"STRN", j(Joint::torso)},
                {"LSHO", j(Joint::left_shoulder)},       {"LELB", j(Joint::left_elbow)},
                {"LWRA", j(Joint::left_hand) + d},       {"LWRB", j(Joint::left_hand) - d},
                {"RSHO", j(Joint::right_shoulder)},      {"RELB", j(Joint::right_elbow)},
                {"RWRA", j(Joint::right_hand) + d},      {"RWRB", j(Joint::right_hand) - d},
                {"LASI", j(Joint::left_hip)},            {"RASI", j(Joint::right_hip)}};
    if (set == "ma")
        return {{"LSHO", j(Joint::left_shoulder)}, {"LELB", j(Joint::left_elbow)},
                {"LWRI", j(Joint::left_hand)},     {"RSHO", j(Joint::right_shoulder)},
                {"RELB", j(Joint::right_elbow)},   {"RWRI", j(Joint::right_hand)},
                {"LASI", j(Joint::left_hip)},      {"RASI", j(Joint::right_hip)}};
    // a set of the user's own, arms only
    return {{"SH_L", j(Joint::left_shoulder)}, {"EL_L", j(Joint::left_elbow)},
            {"WR_L1", j(Joint::left_hand) + d}, {"WR_L2", j(Joint::left_hand) - d},
            {"SH_R", j(Joint::right_shoulder)}, {"EL_R", j(Joint::right_elbow)},
            {"WR_R", j(Joint::right_hand)}};
}

/// A file of `angles.size()` frames of marker set `set`, labels with `prefix`, `extra` filler
/// points first (to push the markers into LABELS2).
C3dFile capture(const std::vector<JointVector>& angles, const std::string& set, bool grid,
                const std::string& up = "+z", const std::string& prefix = "",
                std::size_t extra = 0) {
    C3dFile c;
    c.y_screen = up == "+y" ? "+Y" : "+Z";
    std::vector<std::string> names;
    for (const auto& [name, p] : markers(skeletonMm(angles[0], grid), set)) names.push_back(name);
    for (std::size_t k = 0; k < extra; ++k) c.labels.push_back(prefix + "X" + std::to_string(k));
    for (const std::string& n : names) c.labels.push_back(prefix + n);
    for (const JointVector& q : angles) {
        const Points m = markers(skeletonMm(q, grid), set);
        std::vector<Vec3> frame(extra, Vec3(1.0, 2.0, 3.0));
        for (const std::string& n : names) frame.push_back(toLab(m.at(n), up));
        c.frames.push_back(frame);
    }
    return c;
}

Read readC3d(const std::string& bytes, ReaderOptions o = {}) {
    auto in = InputFile::fromMemory(bytes, "t.c3d");
    return testing::drain(testing::formatSpec("c3d"), *in, o);
}

/// Largest difference of the frames' arm angles from `angles`.
double angleError(const Read& r, const std::vector<JointVector>& angles) {
    REQUIRE(r.frames.size() == angles.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < angles.size(); ++k) {
        REQUIRE(checkArmGeometry(r.frames[k]) == FrameDefect::none);
        IkState state;
        const JointVector q = armAngles(r.frames[k], state);
        worst = std::max(worst, (q - angles[k]).cwiseAbs().maxCoeff());
    }
    return worst;
}

std::vector<JointVector> gridPoses(std::uint64_t seed, int n) {
    std::mt19937_64 rng(seed);
    std::vector<JointVector> v;
    for (int k = 0; k < n; ++k) v.push_back(gridAngles(rng));
    return v;
}

bool hasWarning(const Read& r, const std::string& text) {
    for (const std::string& w : r.info.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

std::string joint(const Read& r, const char* name) {
    for (const auto& [j, s] : r.info.joint_map)
        if (j == name) return s;
    return "";
}

}  // namespace

TEST_CASE("c3d: the grid skeletons invert exactly before any file", "[c3d]") {
    for (const JointVector& q : gridPoses(1, 50)) {
        Frame f = skeletonMm(q, true);
        IkState state;
        CHECK((armAngles(f, state) - q).cwiseAbs().maxCoeff() < 1e-12);
    }
}

TEST_CASE("c3d round-trips NAO angles: every processor type, int16 and float32 points",
          "[c3d]") {
    const auto poses = gridPoses(2, 40);
    for (int proc : {84, 85, 86})
        for (double scale : {kGridMm, -1.0}) {
            CAPTURE(proc, scale);
            C3dFile c = capture(poses, "pig", true);
            c.processor = proc;
            c.scale = scale;
            const Read r = readC3d(writeC3d(c));
            CHECK(angleError(r, poses) < 1e-9);
            CHECK(r.frames[0].time_s == 0.0);
            CHECK(r.frames[3].time_s == 3.0 / 100.0);
            CHECK(r.frames[3].line == 4);
            CHECK(r.info.format == "c3d");
            CHECK(r.info.units.find(proc == 84 ? "Intel" : proc == 85 ? "DEC" : "MIPS") !=
                  std::string::npos);
            CHECK(r.info.units.find(scale < 0 ? "float32" : "int16 points x 0.5") !=
                  std::string::npos);
            CHECK(r.info.units.find("Plug-in Gait") != std::string::npos);
            CHECK(r.info.warnings.empty());
            // the Plug-in Gait wrist is the middle of LWRA and LWRB; metres
            const Frame s = skeletonMm(poses[0], true);
            CHECK((at(r.frames[0], Joint::left_hand) - at(s, Joint::left_hand) / 1000).norm() < 1e-12);
            CHECK((at(r.frames[0], Joint::neck) - at(s, Joint::neck) / 1000).norm() < 1e-12);
            CHECK(joint(r, "left_hand") == "LWRA+LWRB (middle; points 6, 7)");
        }
}

TEST_CASE("c3d float32 points of arbitrary poses: to the float's precision", "[c3d]") {
    // float32 keeps 24 bits: coordinates up to about 3 m in mm are off by up to 1.2e-4 mm,
    // about 5e-7 of a forearm; the angles then agree to 1e-5 rad for elbows bent 5 deg or more
    std::mt19937_64 rng(3);
    std::vector<JointVector> poses;
    while (poses.size() < 200) {
        const JointVector q = testing::randomAngles(rng);
        if (std::abs(q(3)) >= 5 * M_PI / 180 && std::abs(q(7)) >= 5 * M_PI / 180 &&
            std::abs(std::abs(q(0)) - M_PI / 2) > 0.1 && std::abs(std::abs(q(4)) - M_PI / 2) > 0.1)
            poses.push_back(q);
    }
    for (int proc : {84, 85, 86}) {
        C3dFile c = capture(poses, "ma", false);
        c.processor = proc;
        c.scale = -1.0;
        CHECK(angleError(readC3d(writeC3d(c)), poses) < 1e-5);
    }
}

TEST_CASE("c3d marker sets: ART segment points, Motion Analysis, --marker-map", "[c3d]") {
    const auto poses = gridPoses(4, 10);
    SECTION("ART") {
        const Read r = readC3d(writeC3d(capture(poses, "art", true, "+z", "Human1:")));
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(r.info.units.find("ART segment points") != std::string::npos);
        CHECK(joint(r, "left_shoulder").find("Human1:LUAR") == 0);
        CHECK(joint(r, "left_hand").find("Human1:LHAN") == 0);
        CHECK(r.info.body == "Human1");
    }
    SECTION("Motion Analysis") {
        const Read r = readC3d(writeC3d(capture(poses, "ma", true)));
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(r.info.units.find("Motion Analysis") != std::string::npos);
        CHECK(joint(r, "right_hand").find("RWRI") == 0);
    }
    SECTION("--marker-map, a middle of two markers, case and prefix ignored") {
        ReaderOptions o;
        o.marker_map = "left_shoulder=SH_L, left_elbow=el_l,left_hand=WR_L1+WR_L2,"
                       "right_shoulder=S1:SH_R,right_elbow=EL_R,right_hand=WR_R";
        const Read r = readC3d(writeC3d(capture(poses, "own", true, "+z", "S1:")), o);
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(r.info.units.find("marker set --marker-map") != std::string::npos);
        CHECK(joint(r, "left_hand") == "S1:WR_L1+S1:WR_L2 (middle; points 5, 6)");
        CHECK((r.frames[0].present & ~kArmJointMask) == 0);
    }
    SECTION("--marker-map overrides one joint of a known set") {
        ReaderOptions o;
        o.marker_map = "left_hand=LWRA";
        const Read r = readC3d(writeC3d(capture(poses, "pig", true)), o);
        CHECK(joint(r, "left_hand").find("LWRA (point") == 0);
        CHECK(r.info.units.find("Plug-in Gait with --marker-map") != std::string::npos);
    }
    SECTION("an unknown set names the labels and the option") {
        CHECK_THROWS_WITH(readC3d(writeC3d(capture(poses, "own", true))),
                          Catch::Contains("marker set is unknown") && Catch::Contains("SH_L") &&
                              Catch::Contains("--marker-map"));
    }
}

TEST_CASE("c3d --marker-map errors: unknown joint is usage, absent marker is bad data", "[c3d]") {
    const std::string bytes = writeC3d(capture(gridPoses(5, 2), "pig", true));
    auto code = [&](const std::string& map) {
        ReaderOptions o;
        o.marker_map = map;
        try {
            readC3d(bytes, o);
        } catch (const Error& e) {
            return std::make_pair(e.code(), std::string(e.what()));
        }
        return std::make_pair(ExitCode::ok, std::string());
    };
    auto [c1, m1] = code("left_wrist=LWRA");
    CHECK(c1 == ExitCode::usage);
    CHECK(m1.find("unknown joint 'left_wrist'") != std::string::npos);
    auto [c2, m2] = code("left_hand=LFIN");
    CHECK(c2 == ExitCode::data);
    CHECK(m2.find("LFIN") != std::string::npos);
    CHECK(m2.find("left_hand") != std::string::npos);
    auto [c3, m3] = code("head=TOPH");  // a joint off the arms too
    CHECK(c3 == ExitCode::data);
    CHECK(m3.find("marker 'TOPH' (--marker-map head)") != std::string::npos);
    CHECK(code("left_hand").first == ExitCode::usage);
    CHECK(code("left_hand=LWRA+").first == ExitCode::usage);
    CHECK(code("left_hand=LWRA,left_hand=LWRB").first == ExitCode::usage);
}

TEST_CASE("c3d: LABELS2 for more than 255 points, subject prefixes and --body", "[c3d]") {
    const auto poses = gridPoses(6, 5);
    SECTION("LABELS2") {
        for (double scale : {kGridMm, -1.0}) {
            C3dFile c = capture(poses, "pig", true, "+z", "", 300);
            c.scale = scale;
            const Read r = readC3d(writeC3d(c));
            CHECK(angleError(r, poses) < 1e-9);
            CHECK(joint(r, "left_shoulder").find("(point 305)") != std::string::npos);
        }
    }
    SECTION("two subjects: the first with a whole set, or --body") {
        C3dFile a = capture(poses, "pig", true, "+z", "Ann:");
        const auto other = gridPoses(7, 5);
        const C3dFile b = capture(other, "pig", true, "+z", "Bob:");
        a.labels.insert(a.labels.end(), b.labels.begin(), b.labels.end());
        for (std::size_t k = 0; k < a.frames.size(); ++k)
            a.frames[k].insert(a.frames[k].end(), b.frames[k].begin(), b.frames[k].end());
        const std::string bytes = writeC3d(a);
        const Read first = readC3d(bytes);
        CHECK(first.info.body == "Ann");
        CHECK(angleError(first, poses) < 1e-9);
        ReaderOptions o;
        o.body = "Bob";
        const Read bob = readC3d(bytes, o);
        CHECK(bob.info.body == "Bob");
        CHECK(angleError(bob, other) < 1e-9);
        o.body = "Cy";
        CHECK_THROWS_WITH(readC3d(bytes, o), Catch::Contains("Ann, Bob"));
    }
}

TEST_CASE("c3d: a missing point (residual < 0) is a dropout of its joint", "[c3d]") {
    const auto poses = gridPoses(8, 4);
    for (double scale : {kGridMm, -1.0})
        for (int proc : {84, 85, 86}) {
            C3dFile c = capture(poses, "pig", true);
            c.scale = scale;
            c.processor = proc;
            // LELB is label 3 (alphabetical: C7 CLAV LASI LELB ...), LWRB label 6
            REQUIRE(c.labels[3] == "LELB");
            REQUIRE(c.labels[6] == "LWRB");
            c.frames[1][3] = Vec3::Constant(NAN);
            c.frames[2][6] = Vec3::Constant(NAN);
            const Read r = readC3d(writeC3d(c));
            REQUIRE(r.frames.size() == 4);
            CHECK(r.frames[1].present == r.frames[0].present);
            CHECK(std::isnan(at(r.frames[1], Joint::left_elbow).x()));
            CHECK(at(r.frames[1], Joint::right_elbow).allFinite());
            CHECK(std::isnan(at(r.frames[2], Joint::left_hand).x()));  // the middle of two
            CHECK(checkArmGeometry(r.frames[1]) == FrameDefect::nonfinite_joint);
            CHECK(at(r.frames[3], Joint::left_elbow).allFinite());
        }
}

TEST_CASE("c3d: analog data skipped, long trials, the frame count", "[c3d]") {
    const auto poses = gridPoses(9, 6);
    SECTION("analog samples after each frame's points") {
        for (double scale : {kGridMm, -1.0}) {
            C3dFile c = capture(poses, "pig", true);
            c.scale = scale;
            c.analog_channels = 3;
            c.analog_per_frame = 4;
            CHECK(angleError(readC3d(writeC3d(c)), poses) < 1e-9);
        }
    }
    SECTION("TRIAL:ACTUAL_START_FIELD beyond 16 bits") {
        C3dFile c = capture(poses, "pig", true);
        c.first_frame = 70000;
        c.trial_fields = true;
        c.processor = 86;
        const Read r = readC3d(writeC3d(c));
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(r.frames[0].line == 70000);
        CHECK(r.frames[5].line == 70005);
        CHECK(r.frames[5].time_s == 70004.0 / 100.0);
    }
    SECTION("fewer frames than the header says: a warning") {
        // (in a file padded to whole blocks, the zeros of the padding are read as frames)
        C3dFile c = capture(poses, "pig", true);
        c.header_frames = 600;
        c.pad = false;
        const Read r = readC3d(writeC3d(c));
        CHECK(r.frames.size() == 6);
        CHECK(hasWarning(r, "the data ends after 6 frames where the header and parameters give 600"));
    }
    SECTION("a frame cut off: bad data at its byte") {
        C3dFile c = capture(poses, "pig", true);
        c.pad = false;
        const std::string bytes = writeC3d(c);  // frames of 13 points x 4 int16
        CHECK(readC3d(bytes).frames.size() == 6);
        CHECK_THROWS_WITH(readC3d(bytes.substr(0, bytes.size() - 13 * 8 + 20)),
                          Catch::Contains("frame 6 is cut off after 20 bytes: a frame is 104 bytes"));
    }
    SECTION("--rate overrides POINT:RATE") {
        ReaderOptions o;
        o.rate_hz = 50.0;
        const Read r = readC3d(writeC3d(capture(poses, "pig", true)), o);
        CHECK(r.frames[2].time_s == 2.0 / 50.0);
        CHECK(r.info.units.find("50 Hz (--rate)") != std::string::npos);
    }
}

TEST_CASE("c3d vertical: the body's, POINT:Y_SCREEN, --up", "[c3d]") {
    const auto poses = gridPoses(10, 5);
    SECTION("a Y-up lab") {
        const Read r = readC3d(writeC3d(capture(poses, "pig", true, "+y")));
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(r.info.axes.find("+y up") == 0);
        CHECK(r.info.warnings.empty());
    }
    SECTION("Y_SCREEN that disagrees with the body: the body's, with a warning") {
        C3dFile c = capture(poses, "pig", true, "+y");
        c.y_screen = "+Z";
        const Read r = readC3d(writeC3d(c));
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(hasWarning(r, "POINT:Y_SCREEN is +z but the body stands along +y"));
    }
    SECTION("arms only: Y_SCREEN; --up overrides") {
        ReaderOptions o;
        o.marker_map = "left_shoulder=SH_L,left_elbow=EL_L,left_hand=WR_L1+WR_L2,"
                       "right_shoulder=SH_R,right_elbow=EL_R,right_hand=WR_R";
        const std::string bytes = writeC3d(capture(poses, "own", true, "+y"));
        const Read r = readC3d(bytes, o);
        CHECK(angleError(r, poses) < 1e-9);
        CHECK(r.info.axes == "+y up: (x,y,z) -> (z,x,y) (POINT:Y_SCREEN)");
        o.up = "+y";
        CHECK(readC3d(bytes, o).info.axes == "+y up: (x,y,z) -> (z,x,y) (--up)");
        o.up = "+z";
        const Read wrong = readC3d(bytes, o);
        CHECK(at(wrong.frames[0], Joint::left_shoulder).z() ==
              at(r.frames[0], Joint::left_shoulder).x());
    }
}

TEST_CASE("c3d hostile input: bad data with the byte offset", "[c3d]") {
    const std::string good = writeC3d(capture(gridPoses(11, 3), "pig", true));
    auto fails = [&](std::string bytes, const std::string& text) {
        CAPTURE(text);
        try {
            readC3d(bytes);
            FAIL("no error");
        } catch (const DataError& e) {
            CHECK_THAT(std::string(e.what()), Catch::Contains(text));
        }
    };
    std::string b = good;
    b[1] = 0x51;
    fails(b, "byte 1: the C3D key is 81: must be 80");
    b = good;
    b[512 + 3] = 90;
    fails(b, "byte 515: the processor type is 90");
    b = good;
    b[0] = 1;
    fails(b, "byte 0: the first parameter block is 1");
    fails(good.substr(0, 300), "the C3D header is cut off after 300 bytes");
    b = good;
    b[16] = 1;
    b[17] = 0;
    fails(b, "byte 16: the first data block is 1");
    b = good;
    b[512 + 4 + 2 + 5 + 2] = 7;  // the first group's offset field: now it runs past the section
    b[512 + 4 + 2 + 5 + 3] = 0x70;
    CHECK_THROWS_AS(readC3d(b), DataError);
    fails(good.substr(0, 1024 + 10), "is the file complete?");
}

TEST_CASE("c3d sniffing", "[c3d]") {
    const FormatSpec& spec = testing::formatSpec("c3d");
    for (int proc : {84, 85, 86}) {
        C3dFile c = capture(gridPoses(12, 2), "pig", true);
        c.processor = proc;
        CHECK(spec.sniff(writeC3d(c)));
    }
    CHECK_FALSE(spec.sniff("time,left_shoulder_x\n0,1\n"));
    CHECK_FALSE(spec.sniff(std::string("\x02\x50", 2)));
    CHECK(std::find(spec.extensions.begin(), spec.extensions.end(), "c3d") != spec.extensions.end());
}

TEST_CASE("c3d: a frame rate beyond --rate's range is refused", "[c3d]") {
    C3dFile c = capture(gridPoses(30, 3), "pig", true);
    c.rate_hz = 1e6;
    try {
        readC3d(writeC3d(c));
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().quantity == "the frame rate (POINT:RATE)");
        CHECK(e.info().value == "1e+06 Hz");
        CHECK(e.info().bound == "must be 0.01 Hz to 1000 Hz (the range of --rate)");
        CHECK(e.info().hint == "give --rate HZ");
    }
    ReaderOptions o;
    o.rate_hz = 100.0;
    CHECK(readC3d(writeC3d(c), o).frames.size() == 3);
    c.rate_hz = 0.005;
    CHECK_THROWS_AS(readC3d(writeC3d(c)), DataError);
    c.rate_hz = 1000.0;
    CHECK(readC3d(writeC3d(c)).frames.size() == 3);
}

TEST_CASE("c3d: a --up that disagrees with the body's vertical is warned about", "[c3d]") {
    const auto poses = gridPoses(31, 4);
    const std::string z_lab = writeC3d(capture(poses, "pig", true, "+z"));
    ReaderOptions o;
    o.up = "+y";
    const Read r = readC3d(z_lab, o);
    CHECK(hasWarning(r, "t.c3d: the body's vertical (hips to shoulders, over the first 4 frames) is "
                        "90 degrees from --up +y (more than 45): the body seems to stand along +z"));
    o.up = "+z";
    const Read ok = readC3d(z_lab, o);
    CHECK(ok.info.warnings.empty());
    CHECK(angleError(ok, poses) < 1e-9);
    // a Y-up lab read with --up +z
    o.up = "+z";
    CHECK(hasWarning(readC3d(writeC3d(capture(poses, "pig", true, "+y")), o),
                     "seems to stand along +y"));
    // what the report's turned-away warning says of a C3D's camera
    CHECK(ok.info.viewpoint == "a camera looking along the file's +x axis (a C3D file has none)");
}

// The registry's sample of the format (test_registry.cpp).
namespace {

std::string c3dSample() { return obc::testing::sourceFile("tests/fuzz/corpus/c3d/intel-float.c3d"); }

}  // namespace
OBC_FORMAT_SAMPLE("c3d", c3dSample, 3);
