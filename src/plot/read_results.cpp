// Reading a result folder for the pictures: trajectory.csv (streamed into a Decimator),
// weights.csv (the first windows kept) and report.json (every field optional).
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "joint_plot.hpp"
#include "obc/body_model.hpp"
#include "obc/error.hpp"
#include "obc/input.hpp"
#include "obc/limb_error.hpp"
#include "obc/joints.hpp"
#include "obc/limits.hpp"
#include "obc/numbers.hpp"
#include "obc/options.hpp"
#include "obc/result_columns.hpp"
#include "report_data.hpp"
#include "result_file.hpp"

namespace obc::plot {

bool regularResultFile(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return false;
    if (S_ISREG(st.st_mode)) return true;
    const char* what = fileKindName(st.st_mode);
    throw Error(ExitCode::no_input, "'" + path + "' is not a regular file (it is " + std::string(what) +
                                        "; is this a folder written by obc fit?)");
}

std::unique_ptr<InputFile> openResultFile(const std::string& path) {
    regularResultFile(path);
    try {
        return InputFile::open(path);
    } catch (const Error& e) {
        throw Error(ExitCode::data,
                    e.what() + std::string(" (is this a folder written by obc fit?)"));
    }
}

namespace {

using nlohmann::json;


// Reads the header line of a result CSV file.
std::vector<std::string> readHeader(LineReader& lines, const std::string& name) {
    std::string_view line;
    if (!lines.next(line))
        throwDataError(name, 1, "header", "", "the file is empty",
                       "is this a folder written by obc fit?");
    std::vector<std::string_view> f;
    splitFields(line, ',', f);
    std::vector<std::string> out;
    for (auto v : f) out.emplace_back(trim(v));
    return out;
}

int columnOf(const std::vector<std::string>& header, std::string_view name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

// A number field: NaN for an empty field, "nan" or an infinity; a data error for anything else
// that is not a number.
double numberField(const std::string& file, std::int64_t line, std::string_view field,
                   const std::string& column) {
    double v = kNaN;
    ParseStatus st = parseDouble(field, v);
    if (st == ParseStatus::empty) return kNaN;
    if (st != ParseStatus::ok)
        throwDataError(file, line, "column '" + column + "'", quoteForMessage(field),
                       "must be a number");
    return std::isfinite(v) ? v : kNaN;
}

// --- report.json field access: a missing, null or mistyped field gives the fallback. ---

const json* member(const json& o, const char* key) {
    if (!o.is_object()) return nullptr;
    auto it = o.find(key);
    if (it == o.end() || it->is_null()) return nullptr;
    return &*it;
}
double getNum(const json& o, const char* key) {
    const json* v = member(o, key);
    return v && v->is_number() ? v->get<double>() : kNaN;
}
std::string getStr(const json& o, const char* key) {
    const json* v = member(o, key);
    return v && v->is_string() ? v->get<std::string>() : std::string();
}

// Display text of any JSON value; long lists and objects show their first entries.
std::string display(const json& v) {
    constexpr std::size_t kMaxEntries = 6;
    if (v.is_null()) return "\u2013";
    if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
    if (v.is_number()) return general(v.get<double>(), 6);
    if (v.is_string()) return v.get<std::string>().empty() ? "\u2013" : v.get<std::string>();
    std::string s;
    std::size_t n = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++n) {
        if (n == kMaxEntries) {
            s += " and " + std::to_string(v.size() - kMaxEntries) + " more";
            break;
        }
        if (!s.empty()) s += ", ";
        if (v.is_object()) s += it.key() + ": ";
        s += it->is_structured()
                 ? (it->is_array() ? "[" + display(*it) + "]" : "{" + display(*it) + "}")
                 : display(*it);
    }
    return s.empty() ? "none" : s;
}

// A readable label for a key obc plot does not know: "ik_singular_elbow_yaw" gives
// "IK singular elbow yaw", "gap_s" gives "Gap [s]".
std::string labelOf(const std::string& key) {
    std::string k = key, unit;
    struct Suffix {
        const char* suffix;
        const char* unit;
    };
    static const Suffix kUnits[] = {
        {"_rad_s", " [rad/s]"}, {"_hz", " [Hz]"}, {"_rad", " [rad]"}, {"_s", " [s]"}};
    for (const Suffix& u : kUnits) {
        std::string_view sfx = u.suffix;
        if (k.size() > sfx.size() && k.compare(k.size() - sfx.size(), sfx.size(), sfx) == 0) {
            k.resize(k.size() - sfx.size());
            unit = u.unit;
            break;
        }
    }
    for (char& c : k)
        if (c == '_') c = ' ';
    if (k == "ik" || k.rfind("ik ", 0) == 0) {
        k[0] = 'I';
        k[1] = 'K';
    } else if (!k.empty() && k[0] >= 'a' && k[0] <= 'z') {
        k[0] = static_cast<char>(k[0] - 'a' + 'A');
    }
    return k + unit;
}

std::string withUnit(const json& o, const char* key, const char* unit) {
    const json* v = member(o, key);
    if (!v) return "not given";
    std::string s = display(*v);
    if (v->is_number() || v->is_array()) s += unit;
    return s;
}

std::string clock(double s) {
    if (!std::isfinite(s) || s < 60.0) return {};
    long long total = std::llround(s);
    long long h = total / 3600, m = (total / 60) % 60, sec = total % 60;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", h, m, sec);
    return buf;
}

std::string countsText(const json& o, const char* key) {
    const json* v = member(o, key);
    if (!v) return "not given";
    if (!v->is_object()) return display(*v);
    long long total = 0;
    std::string parts;
    for (auto it = v->begin(); it != v->end(); ++it) {
        if (!it->is_number()) continue;
        long long n = std::llround(it->get<double>());
        total += n;
        if (!parts.empty()) parts += ", ";
        parts += it.key() + " " + std::to_string(n);
    }
    if (total == 0) return "none";
    return std::to_string(total) + " (" + parts + ")";
}

void fillWindow(const json& w, WindowWeights& ww) {
    double idx = getNum(w, "index");
    ww.index = std::isfinite(idx) ? static_cast<std::int64_t>(idx) : 0;
    ww.start_s = getNum(w, "start_s");
    ww.end_s = getNum(w, "end_s");
    double n = getNum(w, "samples");
    ww.samples = std::isfinite(n) ? static_cast<std::int64_t>(n) : -1;
    const json* part = member(w, "partial");
    ww.partial = part && part->is_boolean() && part->get<bool>();
    ww.status = getStr(w, "status");
    ww.condition = getNum(w, "condition");
    ww.rank = getNum(w, "rank");
    const json* joints = member(w, "joints");
    if (!joints || !joints->is_array()) return;
    std::size_t pos = 0;
    for (const auto& j : *joints) {
        std::optional<int> k = armJointFromName(getStr(j, "name"));
        std::size_t ji = k ? static_cast<std::size_t>(*k) : pos;
        ++pos;
        if (ji >= 8) continue;
        const json* a = member(j, "alpha");
        if (a && a->is_array()) {
            ww.alpha[ji].clear();
            for (const auto& e : *a) ww.alpha[ji].push_back(e.is_number() ? e.get<double>() : kNaN);
        }
        ww.cost[ji] = getNum(j, "cost");
        ww.rms_rad[ji] = getNum(j, "composed_rms_rad");
    }
}

// The next row of a result CSV that is not blank, split into `f`; it must have as many
// fields as the header. False at the end of the file.
bool nextRow(LineReader& lines, const std::string& file, std::size_t fields, std::vector<std::string_view>& f) {
    std::string_view line;
    while (lines.next(line)) {
        if (trim(line).empty()) continue;
        if ((lines.lineNumber() & 4095) == 0) checkInterrupted();
        splitFields(line, ',', f);
        if (f.size() != fields)
            throwDataError(file, lines.lineNumber(), "row", std::to_string(f.size()) + " fields",
                           "must have " + std::to_string(fields) + " like the header");
        return true;
    }
    return false;
}

}  // namespace

WeightTable readWeights(const std::string& path, int max_windows) {
    WeightTable t;
    if (!regularResultFile(path) || ::access(path.c_str(), R_OK) != 0) {
        t.notes.push_back("weights.csv was not found; the weights come from report.json");
        return t;
    }
    auto in = openResultFile(path);
    LineReader lines(*in);
    const std::vector<std::string> header = readHeader(lines, in->name());
    using namespace columns;
    const int c_window = columnOf(header, kWindow), c_joint = columnOf(header, kJoint);
    if (c_window < 0 || c_joint < 0)
        throwDataError(in->name(), 1, "header", quoteForMessage(header.empty() ? "" : header[0]),
                       "must have the columns 'window' and 'joint'",
                       "is this a weights.csv written by obc fit?");
    std::vector<int> c_alpha;
    for (int k = 1;; ++k) {
        int c = columnOf(header, alpha(k));
        if (c < 0) break;
        c_alpha.push_back(c);
    }
    t.primitives = static_cast<int>(c_alpha.size());
    const int c_start = columnOf(header, kStart), c_end = columnOf(header, kEnd),
              c_samples = columnOf(header, kSamples), c_partial = columnOf(header, kPartial),
              c_cost = columnOf(header, kCost), c_rms = columnOf(header, kRmsError),
              c_cond = columnOf(header, kCondition), c_rank = columnOf(header, kRank),
              c_status = columnOf(header, kStatus);
    if (c_alpha.empty())
        t.notes.push_back("weights.csv has no alpha_1 column; no weights are shown");

    std::vector<std::string_view> f;
    bool have_last = false;
    long long last_window = 0;
    std::set<std::string> unknown_joints;
    while (nextRow(lines, in->name(), header.size(), f)) {
        long long win = 0;
        if (parseInt(f[static_cast<std::size_t>(c_window)], win) != ParseStatus::ok)
            throwDataError(in->name(), lines.lineNumber(), "column 'window'",
                           quoteForMessage(f[static_cast<std::size_t>(c_window)]),
                           "must be a whole number");
        auto num = [&](int c, std::string_view name) {
            return c < 0 ? kNaN
                         : numberField(in->name(), lines.lineNumber(),
                                       f[static_cast<std::size_t>(c)], std::string(name));
        };
        if (!have_last || win != last_window) {
            have_last = true;
            last_window = win;
            ++t.windows_total;
            t.spans.emplace_back(num(c_start, kStart), num(c_end, kEnd));
            if (static_cast<std::int64_t>(t.windows.size()) < max_windows) {
                WindowWeights w;
                w.index = win;
                w.start_s = t.spans.back().first;
                w.end_s = t.spans.back().second;
                double n = num(c_samples, kSamples);
                w.samples = std::isfinite(n) ? static_cast<std::int64_t>(n) : -1;
                w.partial = num(c_partial, kPartial) == 1.0;
                w.condition = num(c_cond, kCondition);
                w.rank = num(c_rank, kRank);
                t.windows.push_back(std::move(w));
            } else {
                continue;
            }
        } else if (static_cast<std::int64_t>(t.windows.size()) >= max_windows ||
                   t.windows.back().index != win) {
            continue;
        }
        WindowWeights& w = t.windows.back();
        std::string_view jname = trim(f[static_cast<std::size_t>(c_joint)]);
        std::optional<int> j = armJointFromName(jname);
        if (!j) {
            if (unknown_joints.size() < 8) unknown_joints.insert(std::string(jname));
            continue;
        }
        std::size_t ji = static_cast<std::size_t>(*j);
        w.alpha[ji].clear();
        for (std::size_t k = 0; k < c_alpha.size(); ++k)
            w.alpha[ji].push_back(num(c_alpha[k], alpha(static_cast<int>(k) + 1)));
        w.cost[ji] = num(c_cost, kCost);
        w.rms_rad[ji] = num(c_rms, kRmsError);
        if (c_status >= 0) {
            std::string st(trim(f[static_cast<std::size_t>(c_status)]));
            if (w.status.empty() || st == "truncated") w.status = st;
        }
    }
    for (const auto& u : unknown_joints)
        t.notes.push_back("weights.csv names an unknown joint " + quoteForMessage(u) +
                          "; its rows are left out");
    t.present = true;
    return t;
}

namespace {

/// Joint j's command column in a trajectory.csv of obc 0.1.0 (its per-sample commands), read
/// where J_played is missing.
std::string legacyCommandColumn(std::size_t j) { return std::string(kArmJointNames[j]) + "_command"; }

/// The limb-direction plot of `dec`'s four curves (floor, then the stages: with the safe stage
/// the PI regulated, the per-sample commands and the keys; else composed, regulated, command).
JointPlot limbErrorPlot(const Decimator& dec, bool safe, const std::array<bool, kNumCurves>& present) {
    JointPlot p;
    p.joint = "Limb-direction error";
    p.t_min = dec.samples() ? dec.tMin() : kNaN;
    p.t_max = dec.samples() ? dec.tMax() : kNaN;
    p.samples = dec.samples();
    p.decimated = !dec.exact();
    p.labels = safe ? std::array<std::string, 4>{"floor", "PI regulated", "per-sample command", "command (the keys)"}
                    : std::array<std::string, 4>{"floor", "composed", "PI regulated", "command"};
    p.y_label = "error [deg]";
    for (int c = 0; c < kNumCurves; ++c) {
        p.present[static_cast<std::size_t>(c)] = present[static_cast<std::size_t>(c)];
        if (present[static_cast<std::size_t>(c)]) p.curves[static_cast<std::size_t>(c)] = dec.points(c);
    }
    return p;
}

}  // namespace

std::optional<JointPlot> readLimbErrors(const std::string& path, int buckets,
                                        std::optional<std::pair<double, double>> range) {
    if (!regularResultFile(path)) return std::nullopt;
    auto in = openResultFile(path);
    LineReader lines(*in);
    const std::vector<std::string> header = readHeader(lines, in->name());
    // With the safe stage the keys' error (command_deg) is drawn beside the per-sample
    // commands' (persample_deg), in place of the composed curve.
    const bool safe = columnOf(header, columns::kPersampleDeg) >= 0;
    const std::array<std::string_view, 4> names =
        safe ? std::array<std::string_view, 4>{columns::kLimbErrors[0], columns::kLimbErrors[2], columns::kPersampleDeg,
                                               columns::kLimbErrors[3]}
             : columns::kLimbErrors;
    const int c_time = columnOf(header, columns::kTime);
    int col[kNumCurves];
    for (int c = 0; c < kNumCurves; ++c) col[c] = columnOf(header, names[static_cast<std::size_t>(c)]);
    if (c_time < 0)
        throwDataError(in->name(), 1, "header", quoteForMessage(header.empty() ? "" : header[0]),
                       "must have a 'time' column", "is this a limb_error.csv written by obc fit?");
    Decimator dec(buckets, kNumCurves, range);
    std::vector<std::string_view> f;
    double values[kNumCurves];
    while (nextRow(lines, in->name(), header.size(), f)) {
        const double t = numberField(in->name(), lines.lineNumber(), f[static_cast<std::size_t>(c_time)], std::string(columns::kTime));
        if (!std::isfinite(t)) continue;
        for (int c = 0; c < kNumCurves; ++c)
            values[c] = col[c] < 0 ? kNaN
                                   : numberField(in->name(), lines.lineNumber(), f[static_cast<std::size_t>(col[c])],
                                                 std::string(names[static_cast<std::size_t>(c)])) / kDegPerRad;
        dec.add(t, values);
    }
    JointPlot p = limbErrorPlot(dec, safe, {col[0] >= 0, col[1] >= 0, col[2] >= 0, col[3] >= 0});
    return p;
}

std::array<JointPlot, 8> readTrajectory(const std::string& path, int buckets,
                                        std::optional<std::pair<double, double>> range,
                                        std::vector<std::string>& notes) {
    auto in = openResultFile(path);
    LineReader lines(*in);
    const std::vector<std::string> header = readHeader(lines, in->name());
    const int c_time = columnOf(header, columns::kTime);
    if (c_time < 0)
        throwDataError(in->name(), 1, "header", quoteForMessage(header.empty() ? "" : header[0]),
                       "must have a 'time' column", "is this a trajectory.csv written by obc fit?");
    // Column of each series (joint * 4 + curve), -1 when absent.
    std::array<int, 8 * kNumCurves> col{};
    int found = 0;
    std::string missing;
    int missing_count = 0;
    for (std::size_t j = 0; j < 8; ++j)
        for (std::size_t c = 0; c < static_cast<std::size_t>(kNumCurves); ++c) {
            // the command curve is what the robot plays, J_played; a result of obc 0.1.0 has
            // only J_command (the per-sample commands)
            std::string name = c == 3 ? columns::played(j) : columns::trajectory(j, c);
            int k = columnOf(header, name);
            if (k < 0 && c == 3) {
                const std::string old_name = legacyCommandColumn(j);
                if ((k = columnOf(header, old_name)) >= 0) name = old_name;
            }
            col[j * kNumCurves + c] = k;
            if (k >= 0) {
                ++found;
            } else {
                if (missing_count < 6) missing += (missing.empty() ? "" : ", ") + name;
                ++missing_count;
            }
        }
    if (found == 0)
        throwDataError(in->name(), 1, "header", quoteForMessage(header.size() > 1 ? header[1] : ""),
                       "must have columns like LShoulderPitch_human",
                       "is this a trajectory.csv written by obc fit?");
    if (missing_count > 0)
        notes.push_back(
            "trajectory.csv has no column " + missing +
            (missing_count > 6 ? " and " + std::to_string(missing_count - 6) + " more" : "") +
            "; those curves are not drawn");

    Decimator dec(buckets, 8 * kNumCurves, range);
    std::vector<std::string_view> f;
    double values[8 * kNumCurves];
    long long bad_time = 0;
    while (nextRow(lines, in->name(), header.size(), f)) {
        double t = numberField(in->name(), lines.lineNumber(), f[static_cast<std::size_t>(c_time)],
                               std::string(columns::kTime));
        if (!std::isfinite(t)) {
            ++bad_time;
            continue;
        }
        for (std::size_t s = 0; s < col.size(); ++s)
            values[s] = col[s] < 0 ? kNaN
                                   : numberField(in->name(), lines.lineNumber(),
                                                 f[static_cast<std::size_t>(col[s])],
                                                 header[static_cast<std::size_t>(col[s])]);
        dec.add(t, values);
    }
    if (bad_time > 0)
        notes.push_back("trajectory.csv has " + std::to_string(bad_time) +
                        " rows without a finite time; they are not drawn");
    if (dec.samples() == 0) notes.push_back("trajectory.csv has no rows; the plots are empty");

    std::array<JointPlot, 8> plots;
    for (std::size_t j = 0; j < 8; ++j) {
        JointPlot& p = plots[j];
        p.joint = std::string(kArmJointNames[j]);
        p.t_min = dec.samples() ? dec.tMin() : kNaN;
        p.t_max = dec.samples() ? dec.tMax() : kNaN;
        p.samples = dec.samples();
        p.decimated = !dec.exact();
        for (std::size_t c = 0; c < static_cast<std::size_t>(kNumCurves); ++c) {
            p.present[c] = col[j * kNumCurves + c] >= 0;
            if (p.present[c]) p.curves[c] = dec.points(static_cast<int>(j * kNumCurves + c));
        }
    }
    return plots;
}

std::optional<JointPlot> limbErrorsFromTrajectory(const std::string& path, int buckets,
                                                  std::optional<std::pair<double, double>> range,
                                                  SpeedLimit speed_limit, bool safe) {
    if (!regularResultFile(path)) return std::nullopt;
    auto in = openResultFile(path);
    LineReader lines(*in);
    const std::vector<std::string> header = readHeader(lines, in->name());
    const int c_time = columnOf(header, columns::kTime);
    // per joint: human, composed, regulated, persample, played (J_command in 0.1.0)
    std::array<std::array<int, 5>, 8> col{};
    for (std::size_t j = 0; j < 8; ++j) {
        for (std::size_t c = 0; c < 4; ++c) col[j][c] = columnOf(header, columns::trajectory(j, c));
        col[j][4] = columnOf(header, columns::played(j));
        if (col[j][4] < 0) col[j][4] = columnOf(header, legacyCommandColumn(j));
        if (col[j][3] < 0) col[j][3] = col[j][4];
        for (int c : col[j])
            if (c < 0) return std::nullopt;
    }
    if (c_time < 0) return std::nullopt;
    SpeedLimiter floor_limiter(maxSpeeds(speed_limit));
    Decimator dec(buckets, kNumCurves, range);
    std::vector<std::string_view> f;
    while (nextRow(lines, in->name(), header.size(), f)) {
        const auto field = [&](int c) {
            return numberField(in->name(), lines.lineNumber(), f[static_cast<std::size_t>(c)],
                               header[static_cast<std::size_t>(c)]);
        };
        const double t = field(c_time);
        if (!std::isfinite(t)) continue;
        std::array<JointVector, 5> q;
        for (std::size_t j = 0; j < 8; ++j)
            for (std::size_t c = 0; c < 5; ++c) q[c](static_cast<int>(j)) = field(col[j][c]);
        const JointVector floor = floor_limiter.step(t, clipToLimits(q[0]));
        const std::array<Vec3, 4> subject = naoLimbDirections(q[0]);
        auto err = [&](const JointVector& v) {
            return v == q[0] ? 0.0 : limbErrorsBetween(subject, naoLimbDirections(v)).meanDeg();
        };
        double values[kNumCurves];
        const std::array<const JointVector*, 4> stage =
            safe ? std::array<const JointVector*, 4>{&floor, &q[2], &q[3], &q[4]}
                 : std::array<const JointVector*, 4>{&floor, &q[1], &q[2], &q[4]};
        for (std::size_t k = 0; k < 4; ++k) values[k] = err(*stage[k]) / kDegPerRad;
        dec.add(t, values);
    }
    JointPlot p = limbErrorPlot(dec, safe, {true, true, true, true});
    return p;
}

namespace {

constexpr int kMaxWarningsRead = 1000;

// The document without its windows: they are read one at a time into `r` and dropped as soon
// as they are read, so a long run does not build a large JSON tree. `warnings_seen` counts the
// warnings, of which the first kMaxWarningsRead are kept.
json parseReport(std::ifstream& file, const std::string& path, int max_windows, ReportData& r,
                 std::int64_t& warnings_seen) {
    std::string top_key;
    auto callback = [&](int depth, json::parse_event_t event, json& parsed) -> bool {
        if (event == json::parse_event_t::key && depth == 1) {
            top_key = parsed.is_string() ? parsed.get<std::string>() : std::string();
            return true;
        }
        if (depth == 2 && top_key == "windows" && event == json::parse_event_t::object_end) {
            r.windows.emplace_back(getNum(parsed, "start_s"), getNum(parsed, "end_s"));
            if (static_cast<std::int64_t>(r.weights.windows.size()) < max_windows) {
                WindowWeights w;
                fillWindow(parsed, w);
                for (const auto& a : w.alpha)
                    r.weights.primitives = std::max(r.weights.primitives, static_cast<int>(a.size()));
                r.weights.windows.push_back(std::move(w));
            }
            ++r.weights.windows_total;
            r.weights.spans.push_back(r.windows.back());
            return false;
        }
        if (depth == 2 && top_key == "warnings" &&
            (event == json::parse_event_t::value || event == json::parse_event_t::object_end ||
             event == json::parse_event_t::array_end)) {
            ++warnings_seen;
            if (warnings_seen > kMaxWarningsRead) return false;
        }
        return true;
    };
    json doc;
    try {
        doc = json::parse(file, callback);
    } catch (const json::exception& e) {
        throw Error(ExitCode::data, path + ": malformed JSON: " + e.what());
    }
    if (!doc.is_object()) throw Error(ExitCode::data, path + ": malformed report: the top level is not an object");
    return doc;
}

// The report's "Run" rows: the input section and the summary's windows.
void readRunRows(const json& doc, const json& in, ReportData& r) {
    const json empty_obj = json::object();
    r.input_path = getStr(in, "path");
    r.format = getStr(in, "format");
    r.first_time_s = getNum(in, "first_time_s");
    r.last_time_s = getNum(in, "last_time_s");
    r.duration_s = getNum(in, "duration_s");
    std::string fmt = r.format.empty() ? "not given" : r.format;
    std::string by = getStr(in, "detected_by");
    if (!by.empty()) fmt += " (detected by " + by + ")";
    r.run.emplace_back("Input", r.input_path.empty() ? "not given" : r.input_path);
    r.run.emplace_back("Format", fmt);
    for (const char* key : {"axes", "units", "body"})
        if (member(in, key) && !getStr(in, key).empty()) {
            std::string label = key;
            label[0] = static_cast<char>(label[0] - 'a' + 'A');
            r.run.emplace_back(label, getStr(in, key));
        }
    r.run.emplace_back("Frames", withUnit(in, "frames_read", " read") + ", " +
                                     withUnit(in, "frames_used", " used"));
    r.run.emplace_back("Dropped frames", countsText(in, "frames_dropped"));
    r.run.emplace_back("Repaired frames", countsText(in, "frames_repaired"));
    std::string span =
        std::isfinite(r.first_time_s) && std::isfinite(r.last_time_s)
            ? general(r.first_time_s, 10) + " s to " + general(r.last_time_s, 10) + " s"
            : std::string("not given");
    r.run.emplace_back("Time stamps", span);
    std::string dur = std::isfinite(r.duration_s) ? fixed(r.duration_s, 2) + " s" : "not given";
    if (!clock(r.duration_s).empty()) dur += " (" + clock(r.duration_s) + ")";
    r.run.emplace_back("Duration", dur);
    r.run.emplace_back("Rate", withUnit(in, "rate_hz", " Hz"));
    // Windows: "6 fitted (1 truncated, 0 partial), 2 empty", from the summary where it has them.
    const json* psum = member(doc, "summary");
    const json& sum = psum && psum->is_object() ? *psum : empty_obj;
    std::string wins =
        member(sum, "windows") ? display(*member(sum, "windows")) : withUnit(in, "windows", "");
    if (member(sum, "windows_truncated") || member(sum, "windows_partial")) {
        wins += " fitted (";
        wins += member(sum, "windows_truncated") ? display(*member(sum, "windows_truncated")) : "?";
        wins += " truncated, ";
        wins += member(sum, "windows_partial") ? display(*member(sum, "windows_partial")) : "?";
        wins += " partial)";
    }
    if (member(in, "empty_windows"))
        wins += ", " + display(*member(in, "empty_windows")) + " empty";
    r.run.emplace_back("Windows", wins);
    if (std::isfinite(getNum(sum, "max_condition")))
        r.run.emplace_back("Worst condition number", general(getNum(sum, "max_condition"), 6));
    // Anything else the input section carries, as it is.
    static const std::set<std::string> known_in = {
        "path",           "format",          "detected_by",
        "axes",           "units",           "body",
        "frames_read",    "frames_used",     "first_time_s",
        "last_time_s",    "duration_s",      "rate_hz",
        "frames_dropped", "frames_repaired", "windows",
        "empty_windows"};
    for (auto it = in.begin(); it != in.end(); ++it)
        if (!known_in.count(it.key())) r.run.emplace_back(labelOf(it.key()), display(it.value()));
    if (!r.version.empty()) r.run.emplace_back("obc version", r.version);

}

// Settings that do not apply say so rather than 0 or none; the speed limit says what it limits.
void notUsed(const json& st, ReportData& r) {
    for (const char* key : {"frequencies_rad_s", "rate_hz", "speed_limit"}) {
        const json* v = member(st, key);
        if (!v) continue;
        std::string want = labelOf(key);
        for (const SettingSpec& s : pipelineSettings())
            if (s.label != nullptr && s.json_key != nullptr && std::string(s.json_key) == key) want = s.label;
        for (auto& [label, text] : r.settings) {
            if (label != want) continue;
            const std::string k = key;
            if (k == "frequencies_rad_s" && v->is_array() && v->empty())
                text = "not used (the primitives are not the thesis' cosines)";
            else if (k == "rate_hz" && v->is_number() && v->get<double>() == 0.0)
                text = "not used (the input's own timestamps)";
            else if (k == "speed_limit")
                label += " (per-sample commands, J_persample)";
        }
    }
}

// The settings rows, and the window length and frequencies the pictures need.
void readSettingsRows(const json& st, bool have_settings, ReportData& r) {
    // The settings with a label in their table (options.hpp), in its order, then the others.
    std::set<std::string> known_st;
    for (const SettingSpec& s : pipelineSettings()) {
        if (s.label == nullptr || s.json_key == nullptr) continue;
        known_st.insert(s.json_key);
        if (member(st, s.json_key) || have_settings)
            r.settings.emplace_back(s.label, withUnit(st, s.json_key, s.unit));
    }
    for (auto it = st.begin(); it != st.end(); ++it)
        if (!known_st.count(it.key()))
            r.settings.emplace_back(labelOf(it.key()), display(it.value()));
    notUsed(st, r);
    r.window_s = getNum(st, "window_s");
    r.speed_limit = getStr(st, "speed_limit");
    if (const json* fr = member(st, "frequencies_rad_s"); fr && fr->is_array())
        for (const auto& e : *fr) r.frequencies.push_back(e.is_number() ? e.get<double>() : kNaN);

}

// The command stage's rows: its settings and what each limit changed.
void readCommandStage(const json& doc, ReportData& r) {
    const json* pc = member(doc, "command_stage");
    if (!pc || !pc->is_object()) return;
    const json& c = *pc;
    const std::string stage = getStr(c, "stage");
    auto& rows = r.command_stage;
    const std::string not_used = "not used";
    if (stage != "safe") {
        rows.emplace_back("Stage", stage.empty() ? "not given" : stage + ": the per-sample clipped and speed-limited "
                                                                      "commands at the input's times (J_persample)");
        for (const char* k : {"Posture", "Acceleration limit", "Tempo", "Self-collision"})
            rows.emplace_back(k, not_used + " (--command-stage " + stage + ")");
        return;
    }
    r.safe_stage = true;
    auto num = [&](const char* key) {
        const json* v = member(c, key);
        return v ? display(*v) : std::string("not given");
    };
    rows.emplace_back("Stage", "safe: keys on a grid from and back to the posture, within the limits");
    rows.emplace_back("Posture", num("posture"));
    rows.emplace_back("Key rate", num("rate_hz") + " Hz (a key every " + num("time_step_s") + " s)");
    rows.emplace_back("Speed limit", num("speed_limit") + " (every key, lead-in and lead-out included)");
    rows.emplace_back("Acceleration limit", num("accel_limit_rad_s2") + " rad/s² (every key)");
    const std::string tempo = getStr(c, "tempo");
    rows.emplace_back("Tempo", tempo == "auto" ? "auto: factor " + num("tempo_factor") + " (target speed / limit " +
                                                     num("tempo_speed_ratio") + ", acceleration / limit " +
                                                     num("tempo_accel_ratio") + ")"
                                               : "factor " + num("tempo_factor") + " (given; auto's ratios not used)");
    rows.emplace_back("Lead-in", num("lead_in_s") + " s (the time of the capture's first key)");
    rows.emplace_back("Lead-out", num("lead_out_s") + " s");
    rows.emplace_back("Keys", num("keys") + " (" + num("capture_keys") + " of the capture), " + num("duration_s") +
                                  " s, " + num("chunks") + " chunks");
    if (const json* p = member(c, "pauses_shortened"); p && p->is_number() && p->get<double>() > 0)
        rows.emplace_back("Pauses shortened", display(*p));
    auto perJoint = [&](const char* key) {
        std::string s;
        long long total = 0;
        if (const json* js = member(c, "joints"); js && js->is_array())
            for (const auto& j : *js) {
                const double v = getNum(j, key);
                if (std::isfinite(v) && v > 0) {
                    s += (s.empty() ? "" : ", ") + getStr(j, "name") + " " + display(*member(j, key));
                    total += static_cast<long long>(v);
                }
            }
        return std::to_string(total) + (s.empty() ? "" : ": " + s);
    };
    rows.emplace_back("Keys the speed limit changed", perJoint("speed_limited"));
    rows.emplace_back("Keys the acceleration limit changed", perJoint("accel_limited"));
    rows.emplace_back("ElbowYaw held (straight elbow)", num("elbow_yaw_guarded_keys") + " keys");
    const std::string sc = getStr(c, "self_collision");
    rows.emplace_back("Self-collision", sc.empty() ? "not given" : sc);
    if (sc == "off") {
        rows.emplace_back("Collisions and repairs", not_used + " (--self-collision off)");
    } else {
        rows.emplace_back("Collisions and repairs",
                          num("keys_repaired") + " targets repaired (" + num("repairs_failed") + " failed), " +
                              num("keys_steered") + " keys steered out, " + num("keys_colliding") +
                              " keys in collision; smallest distance " +
                              (std::isfinite(getNum(c, "min_distance_m"))
                                   ? fixed(getNum(c, "min_distance_m") * 1000.0, 1) + " mm"
                                   : std::string("not given")));
        if (const json* col = member(c, "colliding"); col && col->is_array() && !col->empty()) {
            std::string s;
            for (const auto& k : *col)
                s += (s.empty() ? "" : "; ") + std::string("key ") + display(*member(k, "key")) + " at " +
                     fixed(getNum(k, "time_s"), 2) + " s: " + getStr(k, "pair");
            rows.emplace_back("Keys in collision", s);
        }
    }
    if (const json* l = member(c, "limb_error_deg"); l && l->is_object())
        rows.emplace_back("Limb-direction error (frames)", "target " + fixed(getNum(*l, "target"), 2) +
                                                             " deg, the keys " + fixed(getNum(*l, "command"), 2) +
                                                             " deg: the limits cost " + fixed(getNum(*l, "cost"), 2));
}

// Joints: limits and errors; the built-in NAO table where the report lacks a joint's limits.
void readJoints(const json& doc, ReportData& r) {
    const auto& table = naoArmLimits();
    std::array<bool, 8> seen{};
    if (const json* joints = member(doc, "joints"); joints && joints->is_array()) {
        std::size_t pos = 0;
        for (const auto& j : *joints) {
            std::optional<int> k = armJointFromName(getStr(j, "name"));
            std::size_t ji = k ? static_cast<std::size_t>(*k) : pos;
            ++pos;
            if (ji >= 8 || seen[ji]) continue;
            seen[ji] = true;
            JointReport& jr = r.joints[ji];
            jr.min_rad = getNum(j, "min_rad");
            jr.max_rad = getNum(j, "max_rad");
            jr.max_speed_rad_s = getNum(j, "max_speed_rad_s");
            jr.cost = getNum(j, "cost");
            const char* kinds[3] = {"composed", "regulated", "command"};
            for (std::size_t c = 0; c < 3; ++c) {
                if (const json* e = member(j, kinds[c])) {
                    jr.rms_rad[c] = getNum(*e, "rms_rad");
                    jr.max_err_rad[c] = getNum(*e, "max_rad");
                }
                if (const json* b = member(j, "boundary_jump_rad"))
                    // the command's jump is the per-sample commands' (named so with the safe stage)
                    jr.jump_rad[c] = getNum(*b, c == 2 && member(*b, "persample") ? "persample" : kinds[c]);
            }
            jr.clipped = getNum(j, "clipped");
            jr.speed_limited = getNum(j, "speed_limited");
        }
    } else {
        r.notes.push_back("report.json has no 'joints' list; the error table is empty");
    }
    bool fallback_limits = false;
    for (std::size_t j = 0; j < 8; ++j) {
        JointReport& jr = r.joints[j];
        jr.name = std::string(kArmJointNames[j]);
        if (!std::isfinite(jr.min_rad) || !std::isfinite(jr.max_rad)) {
            jr.min_rad = table[j].min_rad;
            jr.max_rad = table[j].max_rad;
            fallback_limits = true;
        }
    }
    if (fallback_limits && member(doc, "joints"))
        r.notes.push_back(
            "report.json lacks the limits of some joints; the built-in NAO table is used for them");

}

// The empty windows and the warnings.
void readLists(const json& doc, std::int64_t warnings_seen, ReportData& r) {
    if (!member(doc, "windows")) r.notes.push_back("report.json has no 'windows' list");
    if (const json* e = member(doc, "empty_windows"); e && e->is_array())
        for (const auto& w : *e) r.empty.emplace_back(getNum(w, "start_s"), getNum(w, "end_s"));
    if (const json* w = member(doc, "warnings"); w && w->is_array())
        for (const auto& s : *w)
            r.warnings.push_back(s.is_string() ? s.get<std::string>() : s.dump());
    r.warnings_left_out = warnings_seen > kMaxWarningsRead ? warnings_seen - kMaxWarningsRead : 0;
}

}  // namespace

ReportData readReport(const std::string& path, int max_windows) {
    ReportData r;
    std::ifstream file;
    if (regularResultFile(path)) file.open(path, std::ios::binary);
    if (!file.is_open()) {
        r.notes.push_back(
            "report.json was not found; the summary and error table are empty and "
            "the NAO limits are the built-in table");
        for (std::size_t j = 0; j < 8; ++j) {
            r.joints[j].name = std::string(kArmJointNames[j]);
            r.joints[j].min_rad = naoArmLimits()[j].min_rad;
            r.joints[j].max_rad = naoArmLimits()[j].max_rad;
        }
        return r;
    }
    std::int64_t warnings_seen = 0;
    const json doc = parseReport(file, path, max_windows, r, warnings_seen);
    r.present = true;
    r.weights.present = !r.weights.windows.empty();

    const json empty_obj = json::object();
    const json* pin = member(doc, "input");
    const json* pset = member(doc, "settings");
    if (!pin) r.notes.push_back("report.json has no 'input' section");
    if (!pset) r.notes.push_back("report.json has no 'settings' section");
    const json& in = pin && pin->is_object() ? *pin : empty_obj;
    const json& st = pset && pset->is_object() ? *pset : empty_obj;
    if (const json* o = member(doc, "obc")) r.version = getStr(*o, "version");
    readRunRows(doc, in, r);
    readSettingsRows(st, pset != nullptr, r);
    readJoints(doc, r);
    readCommandStage(doc, r);
    readLists(doc, warnings_seen, r);
    return r;
}

}  // namespace obc::plot
