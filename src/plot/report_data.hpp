// What report.json says, for the pictures, and the HTML report drawn around them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "format.hpp"
#include "obc/plot.hpp"
#include "weights_table.hpp"

namespace obc::plot {

/// What report.json says, with every field optional: missing ones stay NaN or empty.
struct JointReport {
    std::string name;
    double min_rad = kNaN, max_rad = kNaN, max_speed_rad_s = kNaN, cost = kNaN;
    std::array<double, 3> rms_rad{kNaN, kNaN, kNaN};      ///< composed, regulated, command
    std::array<double, 3> max_err_rad{kNaN, kNaN, kNaN};  ///< against the human angle
    std::array<double, 3> jump_rad{kNaN, kNaN, kNaN};     ///< largest jump at a window bound
    double clipped = kNaN, speed_limited = kNaN;          ///< sample counts
};
struct ReportData {
    bool present = false;
    std::string version, input_path, format;
    std::vector<std::pair<std::string, std::string>> run;       ///< display rows: label, text
    std::vector<std::pair<std::string, std::string>> settings;  ///< display rows
    /// report.json's command_stage: what the robot is given, display rows ("not used" where a
    /// setting does not apply); empty when the report has none
    std::vector<std::pair<std::string, std::string>> command_stage;
    bool safe_stage = false;
    std::string speed_limit;  ///< settings.speed_limit: the floor's (and J_persample's) limit
    std::array<JointReport, 8> joints;
    std::vector<std::pair<double, double>> windows;  ///< solved windows [start, end], elapsed
    std::vector<std::pair<double, double>> empty;    ///< spans of empty windows, elapsed
    double first_time_s = kNaN, last_time_s = kNaN, duration_s = kNaN, window_s = kNaN;
    std::vector<double> frequencies;
    std::vector<std::string> warnings;
    std::int64_t warnings_left_out = 0;
    WeightTable weights;  ///< windows[].joints[].alpha, the first max_windows windows
    std::vector<std::string> notes;
};
/// Reads report.json. A missing file gives present = false and a note; malformed JSON throws
/// Error(data).
ReportData readReport(const std::string& path, int max_windows);

/// The self-contained HTML report. `limb_svg`: the limb-direction error plot ("" : none).
std::string reportHtml(const ReportData& report, const WeightTable& weights,
                       const std::array<std::string, 8>& joint_svgs, const std::string& weights_svg,
                       const std::vector<std::string>& notes, const PlotOptions& options,
                       const std::string& limb_svg = "",
                       const std::string& motion_html = {});

}  // namespace obc::plot
