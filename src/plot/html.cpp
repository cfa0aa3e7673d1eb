// The HTML report: one self-contained file (inline CSS and SVG, no fonts, no network, one
// inline script: the motion view's, whose still is plain SVG) that is also well-formed XML.
#include <cmath>

#include "obc/joints.hpp"
#include "report_data.hpp"

namespace obc::plot {

namespace {

constexpr const char* kCss = R"(
body{font-family:"DejaVu Sans","Liberation Sans",Arial,Helvetica,sans-serif;color:#222;background:#fff;margin:0 auto;max-width:1000px;padding:16px 20px 40px;line-height:1.4;font-size:14px}
h1{font-size:22px;margin:8px 0 2px}
h2{font-size:18px;margin:30px 0 8px;padding-bottom:4px;border-bottom:1px solid #ddd}
p.sub{margin:0 0 8px;color:#555}
nav{font-size:13px;margin:6px 0 0}
nav a{margin-right:14px;color:#1f5fa0;text-decoration:none}
table{border-collapse:collapse;font-size:13px;margin:4px 0}
th,td{padding:3px 8px;border:1px solid #dcdcdc;text-align:left;vertical-align:top}
th{background:#f2f2f2;font-weight:600}
td.num,th.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
.cols{display:flex;flex-wrap:wrap;gap:20px;align-items:flex-start}
.cols>table{flex:1 1 440px}
.cols table th{width:12em}
.explain{color:#555;font-size:13px;margin:4px 0 8px}
figure{margin:0 0 14px}
figcaption{font-size:12px;color:#555}
figcaption a{color:#1f5fa0}
svg{max-width:100%;height:auto;display:block}
ul.warnings li{margin:2px 0}
.none{color:#555;font-style:italic}
footer{margin-top:36px;font-size:12px;color:#777}
details summary{cursor:pointer;color:#1f5fa0;margin:8px 0}
)";

std::string esc(std::string_view s) {
    return escapeXml(s);
}

std::string deg(double rad) {
    return std::isfinite(rad) ? fixed(rad * kDegPerRad, 2) : "\u2013";
}

std::string count(double v) {
    if (!std::isfinite(v)) return "\u2013";
    return std::to_string(std::llround(v));
}

std::string baseName(const std::string& path) {
    std::size_t k = path.find_last_of('/');
    return k == std::string::npos ? path : path.substr(k + 1);
}

void kvTable(std::string& o, const char* caption,
             const std::vector<std::pair<std::string, std::string>>& rows) {
    o += "<table class=\"kv\">\n";
    o += "<tr><th colspan=\"2\">";
    o += caption;
    o += "</th></tr>\n";
    if (rows.empty()) o += "<tr><td colspan=\"2\" class=\"none\">not given</td></tr>\n";
    for (const auto& [k, v] : rows)
        o += "<tr><th>" + esc(k) + "</th><td>" + esc(v) + "</td></tr>\n";
    o += "</table>\n";
}

}  // namespace

std::string reportHtml(const ReportData& r, const WeightTable& weights,
                       const std::array<std::string, 8>& joint_svgs, const std::string& weights_svg,
                       const std::vector<std::string>& notes, const PlotOptions& options,
                       const std::string& limb_svg, const std::string& motion_html) {
    std::string o;
    o.reserve(1 << 20);
    std::string name = r.input_path.empty() ? std::string("result") : baseName(r.input_path);
    o += "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n";
    o += "<meta charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width, "
         "initial-scale=1\"/>\n";
    o += "<title>obc report: " + esc(name) + "</title>\n<style>" + std::string(kCss) +
         "</style>\n</head>\n<body>\n";

    // Heading and summary.
    o += "<header>\n<h1>obc result: " + esc(name) + "</h1>\n<p class=\"sub\">";
    std::string sub;
    if (!r.format.empty()) sub += r.format;
    if (std::isfinite(r.duration_s))
        sub += (sub.empty() ? "" : ", ") + fixed(r.duration_s, 1) + " s";
    if (!r.windows.empty())
        sub += (sub.empty() ? "" : ", ") + std::to_string(r.windows.size()) + " windows";
    if (!r.warnings.empty())
        sub += (sub.empty() ? "" : ", ") +
               std::to_string(r.warnings.size() + static_cast<std::size_t>(r.warnings_left_out)) +
               (r.warnings.size() == 1 ? " warning" : " warnings");
    o += esc(sub.empty() ? std::string("NAO arm joint angles composed from motion primitives")
                         : sub);
    o += "</p>\n<nav><a href=\"#summary\">Run</a>" +
         std::string(r.command_stage.empty() ? "" : "<a href=\"#command-stage\">Command stage</a>") +
         "<a href=\"#errors\">Errors</a>" +
         std::string(motion_html.empty() ? "" : "<a href=\"#motion\">Motion</a>") +
         "<a href=\"#plots\">Trajectories</a>"
         "<a href=\"#weights\">Weights</a><a href=\"#warnings\">Warnings</a></nav>\n</header>\n";

    o += "<section id=\"summary\">\n<h2>Run</h2>\n<div class=\"cols\">\n";
    kvTable(o, "Input", r.run);
    kvTable(o, "Settings", r.settings);
    o += "</div>\n</section>\n";

    // What the robot is given: the command stage.
    if (!r.command_stage.empty()) {
        o += "<section id=\"command-stage\">\n<h2>Command stage</h2>\n";
        o += "<p class=\"explain\">What the robot plays (commands.json's keys, commands.csv). The "
             "command rows of this page, the NAO of the motion view and the command curves are these "
             "keys at each frame's time (trajectory.csv's J_played); the per-sample commands "
             "(J_persample) are what the composition would give without the stage.</p>\n";
        o += "<div class=\"cols\">\n";
        kvTable(o, "Command stage", r.command_stage);
        o += "</div>\n</section>\n";
    }

    // Per-joint errors.
    o += "<section id=\"errors\">\n<h2>Error per joint</h2>\n";
    o +=
        "<p class=\"explain\">Composed, PI regulated and command angles against the captured human "
        "angle, in degrees: RMS and largest error, and jump, the largest step at a window boundary "
        "(the PI regulator smooths away the jumps of the composed trajectory: Figure 15 of the "
        "thesis). Clipped and speed-limited: samples the NAO limits held "
        "back. Cost: the sum of squared errors of the composed trajectory." +
        std::string(r.safe_stage ? " Command: what the robot plays, the command stage's keys at each frame's "
                                   "time (trajectory.csv's J_played); its jump is the per-sample commands' "
                                   "(J_persample)."
                                 : "") +
        "</p>\n";
    o += "<table class=\"errors\">\n<tr><th rowspan=\"2\">joint</th><th rowspan=\"2\" "
         "class=\"num\">NAO range [deg]</th>"
         "<th colspan=\"3\">composed</th><th colspan=\"3\">PI regulated</th><th "
         "colspan=\"3\">command</th>"
         "<th rowspan=\"2\" class=\"num\">cost<br/>[rad&#178;]</th><th rowspan=\"2\" "
         "class=\"num\">clipped</th>"
         "<th rowspan=\"2\" class=\"num\">speed-<br/>limited</th></tr>\n<tr>";
    for (int g = 0; g < 3; ++g)
        o += "<th class=\"num\">RMS</th><th class=\"num\">max</th><th class=\"num\">jump</th>";
    o += "</tr>\n";
    for (const JointReport& j : r.joints) {
        o += "<tr><th><a href=\"#plot-" + esc(j.name) + "\">" + esc(j.name) + "</a></th>";
        o += "<td class=\"num\">" + deg(j.min_rad) + " to " + deg(j.max_rad) + "</td>";
        for (std::size_t c = 0; c < 3; ++c)
            o += "<td class=\"num\">" + deg(j.rms_rad[c]) + "</td><td class=\"num\">" +
                 deg(j.max_err_rad[c]) + "</td><td class=\"num\">" + deg(j.jump_rad[c]) + "</td>";
        o += "<td class=\"num\">" + general(j.cost, 4) + "</td><td class=\"num\">" +
             count(j.clipped) + "</td><td class=\"num\">" + count(j.speed_limited) + "</td></tr>\n";
    }
    o += "</table>\n</section>\n";

    o += motion_html;

    // The limb-direction error over time.
    if (!limb_svg.empty()) {
        o += "<section id=\"limb-error\">\n<h2>Limb-direction error</h2>\n";
        o += "<p class=\"explain\">Per frame: the mean over both upper arms and forearms of the angle "
             "between the subject's limb and the NAO's, for the floor (the IK angles clipped to the "
             "NAO limits and speed-limited, without composition), the composed, PI regulated and "
             "command angles. Faint vertical lines: window boundaries.</p>\n";
        o += "<figure id=\"plot-limb-error\">\n" + limb_svg;
        o += "<figcaption><a href=\"plots/limb_error.svg\">plots/limb_error.svg</a></figcaption>\n</figure>\n";
        o += "</section>\n";
    }

    // Plots.
    o += "<section id=\"plots\">\n<h2>Trajectories</h2>\n";
    o += "<p class=\"explain\">Per joint: the captured human angle, the composed trajectory "
         "(weights of "
         "the window that holds each sample), its PI regulated version and the command sent to the "
         "robot (regulated, clipped to the NAO limits and speed-limited), all at capture time (the "
         "one-window delay of the robot removed, as in Figures 17 to 24 of the thesis). Shaded: "
         "beyond the NAO limits. Faint vertical lines: window boundaries.</p>\n";
    for (std::size_t j = 0; j < 8; ++j) {
        std::string jn(kArmJointNames[j]);
        o += "<figure id=\"plot-" + esc(jn) + "\">\n" + joint_svgs[j];
        o += "<figcaption><a href=\"plots/" + esc(jn) + ".svg\">plots/" + esc(jn) +
             ".svg</a></figcaption>\n</figure>\n";
    }
    o += "</section>\n";

    // Weights.
    o += "<section id=\"weights\">\n<h2>Weights per window</h2>\n";
    if (weights.windows.empty()) {
        o += "<p class=\"none\">No weights to show.</p>\n";
    } else {
        o += "<p class=\"explain\">The weight &#945; of each primitive cos(&#969;t) per window and "
             "joint "
             "(rows: joints, and in each the primitives by frequency &#969; [rad/s]; columns: "
             "windows). "
             "Colours saturate at the value marked on the scale; hover a column for the window's "
             "times.</p>\n";
        o += weights_svg;
        std::int64_t left_out =
            weights.windows_total - static_cast<std::int64_t>(weights.windows.size());
        if (left_out > 0)
            o += "<p class=\"explain\">The first " + std::to_string(weights.windows.size()) +
                 " of " + std::to_string(weights.windows_total) + " windows are shown; " +
                 std::to_string(left_out) +
                 " later windows are left out here (all are in weights.csv).</p>\n";
        o += "<details>\n<summary>Weights as numbers</summary>\n<table class=\"weights\">\n<tr><th "
             "class=\"num\">window</th>"
             "<th class=\"num\">start [s]</th><th class=\"num\">end [s]</th><th "
             "class=\"num\">samples</th><th>status</th>"
             "<th class=\"num\">condition</th><th>joint</th>";
        int n_prim = weights.primitives;
        for (const auto& w : weights.windows)
            for (const auto& a : w.alpha) n_prim = std::max(n_prim, static_cast<int>(a.size()));
        for (int k = 0; k < n_prim; ++k)
            o += "<th class=\"num\">&#945;" + std::to_string(k + 1) + "</th>";
        o += "<th class=\"num\">cost</th><th class=\"num\">RMS error [deg]</th></tr>\n";
        for (const auto& w : weights.windows) {
            bool first = true;
            for (std::size_t j = 0; j < 8; ++j) {
                if (w.alpha[j].empty() && !std::isfinite(w.cost[j])) continue;
                o += "<tr>";
                if (first) {
                    std::string st =
                        w.status + (w.partial ? (w.status.empty() ? "partial" : ", partial") : "");
                    o += "<td class=\"num\">" + std::to_string(w.index) +
                         "</td><td class=\"num\">" + fixed(w.start_s, 2) +
                         "</td><td class=\"num\">" + fixed(w.end_s, 2) + "</td><td class=\"num\">" +
                         (w.samples >= 0 ? std::to_string(w.samples) : std::string("\u2013")) +
                         "</td><td>" + esc(st) + "</td><td class=\"num\">" +
                         (std::isfinite(w.condition) || w.status.empty() ? general(w.condition, 3) : std::string("singular")) +
                         "</td>";
                    first = false;
                } else {
                    o += "<td></td><td></td><td></td><td></td><td></td><td></td>";
                }
                o += "<td>" + std::string(kArmJointNames[j]) + "</td>";
                for (int k = 0; k < n_prim; ++k)
                    o += "<td class=\"num\">" +
                         (k < static_cast<int>(w.alpha[j].size())
                              ? fixed(w.alpha[j][static_cast<std::size_t>(k)], 4)
                              : std::string("\u2013")) +
                         "</td>";
                o += "<td class=\"num\">" + general(w.cost[j], 4) + "</td><td class=\"num\">" +
                     deg(w.rms_rad[j]) + "</td></tr>\n";
            }
        }
        o += "</table>\n</details>\n";
    }
    o += "</section>\n";

    // Warnings and notes.
    o += "<section id=\"warnings\">\n<h2>Warnings</h2>\n";
    if (r.warnings.empty()) {
        o += "<p class=\"none\">No warnings.</p>\n";
    } else {
        o += "<ul class=\"warnings\">\n";
        for (const auto& w : r.warnings) o += "<li>" + esc(w) + "</li>\n";
        o += "</ul>\n";
        if (r.warnings_left_out > 0)
            o += "<p class=\"explain\">" + std::to_string(r.warnings_left_out) +
                 " more warnings are in report.json.</p>\n";
    }
    if (!notes.empty()) {
        o += "<h3>About this report</h3>\n<ul class=\"notes\">\n";
        for (const auto& n : notes) o += "<li>" + esc(n) + "</li>\n";
        o += "</ul>\n";
    }
    o += "</section>\n";
    o += "<footer>Drawn by obc" + (r.version.empty() ? std::string() : " " + esc(r.version)) +
         " from trajectory.csv, weights.csv and report.json; " + std::to_string(options.width_px) +
         " by " + std::to_string(options.height_px) + " px plots.</footer>\n</body>\n</html>\n";
    return o;
}

}  // namespace obc::plot
