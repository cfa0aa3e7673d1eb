// The per-window part of report.json and report.txt, spooled as the windows close.
#include <array>
#include <cmath>
#include <memory>

#include "obc/numbers.hpp"
#include "obc/report.hpp"
#include "report_json.hpp"

namespace obc {

/// A window's entry of report.json, built once per run with every key and the joints' names;
/// each window only assigns its values through the pointers (an entry built anew for every
/// window cost more than writing it). The pointers stay valid: nothing is added after.
struct ReportWindowsSink::Entry {
    struct Joint {
        ReportJson *alpha, *cost, *composed_rms, *regulated_rms, *command_rms, *composed_max, *regulated_max,
            *command_max;
    };
    ReportJson json;
    ReportJson *index, *start, *end, *samples, *partial, *status, *condition, *rank;
    std::array<Joint, kNumArmJoints> joints;

    explicit Entry(Eigen::Index primitives) {
        ReportJson joint_list = ReportJson::array();
        for (int j = 0; j < kNumArmJoints; ++j)
            joint_list.push_back({{"name", std::string(kArmJointNames[static_cast<std::size_t>(j)])},
                                  {"alpha", ReportJson(static_cast<std::size_t>(primitives), 0.0)},
                                  {"cost", 0.0},
                                  {"composed_rms_rad", 0.0},
                                  {"regulated_rms_rad", 0.0},
                                  {"command_rms_rad", 0.0},
                                  {"composed_max_rad", 0.0},
                                  {"regulated_max_rad", 0.0},
                                  {"command_max_rad", 0.0}});
        json = {{"index", 0},     {"start_s", 0.0},   {"end_s", 0.0}, {"samples", 0},           {"partial", false},
                {"status", ""},   {"condition", 0.0}, {"rank", 0},    {"joints", std::move(joint_list)}};
        index = &json["index"];
        start = &json["start_s"];
        end = &json["end_s"];
        samples = &json["samples"];
        partial = &json["partial"];
        status = &json["status"];
        condition = &json["condition"];
        rank = &json["rank"];
        for (std::size_t j = 0; j < joints.size(); ++j) {
            ReportJson& o = json["joints"][j];
            joints[j] = {&o["alpha"],           &o["cost"],         &o["composed_rms_rad"], &o["regulated_rms_rad"],
                         &o["command_rms_rad"], &o["composed_max_rad"], &o["regulated_max_rad"], &o["command_max_rad"]};
        }
    }
    Eigen::Index primitives() const { return static_cast<Eigen::Index>(joints[0].alpha->size()); }
};

ReportWindowsSink::ReportWindowsSink() {
    json_ = OutputFile::spool();
    empty_json_ = OutputFile::spool();
    text_ = OutputFile::spool();
}

ReportWindowsSink::~ReportWindowsSink() = default;

void ReportWindowsSink::onWindow(const WindowResult& w, const std::vector<SampleOut>&) {
    if (!entry_ || entry_->primitives() != w.solution.alpha.cols())
        entry_ = std::make_unique<Entry>(w.solution.alpha.cols());
    Entry& e = *entry_;
    *e.index = w.index;
    *e.start = w.start_s;
    *e.end = w.end_s;
    *e.samples = w.samples;
    *e.partial = w.partial;
    *e.status = solveStatusName(w.solution.status);
    *e.condition = finiteOrNull(w.solution.condition);
    *e.rank = w.solution.rank;
    for (int j = 0; j < kNumArmJoints; ++j) {
        const JointWindowStats& js = w.joints[static_cast<std::size_t>(j)];
        const Entry::Joint& ej = e.joints[static_cast<std::size_t>(j)];
        for (Eigen::Index i = 0; i < w.solution.alpha.cols(); ++i)
            (*ej.alpha)[static_cast<std::size_t>(i)] = w.solution.alpha(j, i);
        *ej.cost = js.cost;
        *ej.composed_rms = js.rms_composed;
        *ej.regulated_rms = js.rms_regulated;
        *ej.command_rms = js.rms_command;
        *ej.composed_max = js.max_composed;
        *ej.regulated_max = js.max_regulated;
        *ej.command_max = js.max_command;
    }
    const ReportJson& window = e.json;
    json_->buf() += windows_ ? ",\n  " : "\n  ";
    appendReportJson(json_->buf(), window, "/windows/*");
    json_->maybeFlush();

    // report.txt: one line per window, the RMS error [deg] of the composed fit per joint
    std::string& t = text_->buf();
    auto pad = [&](std::string s, std::size_t width) {
        if (s.size() < width) t.append(width - s.size(), ' ');
        t += s;
    };
    pad(std::to_string(w.index), 6);
    pad(formatFixed(w.start_s, 1), 9);
    pad(formatFixed(w.end_s, 1), 9);
    pad(std::to_string(w.samples), 8);
    pad(std::isfinite(w.solution.condition) ? formatFixed(w.solution.condition, 0) : "singular", 12);
    pad(std::string(solveStatusName(w.solution.status)) + (w.partial ? "*" : ""), 11);
    for (int j = 0; j < kNumArmJoints; ++j)
        pad(formatFixed(w.joints[static_cast<std::size_t>(j)].rms_composed * 180.0 / M_PI, 2), 8);
    t += '\n';
    text_->maybeFlush();
    ++windows_;
}

void ReportWindowsSink::onEmpty(const EmptyWindows& e) {
    const ReportJson run = {{"first", e.first}, {"last", e.last}, {"start_s", e.start_s}, {"end_s", e.end_s}};
    empty_json_->buf() += empty_runs_ ? ",\n  " : "\n  ";
    appendReportJson(empty_json_->buf(), run, "/empty_windows/*");
    std::string& t = text_->buf();
    t += (e.first == e.last ? "  window " + std::to_string(e.first)
                            : "  windows " + std::to_string(e.first) + "-" + std::to_string(e.last)) +
         " (" + formatFixed(e.start_s, 1) + " s to " + formatFixed(e.end_s, 1) + " s): no samples, not solved\n";
    ++empty_runs_;
}

}  // namespace obc
