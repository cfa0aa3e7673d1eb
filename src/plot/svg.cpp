// The SVG pictures: one trajectory plot per joint and the heat map of the weights.
#include <algorithm>
#include <cmath>
#include <map>

#include "joint_plot.hpp"
#include "obc/joints.hpp"
#include "obc/numbers.hpp"
#include "weights_table.hpp"

namespace obc::plot {

namespace {

constexpr const char* kFont = "DejaVu Sans, Liberation Sans, Arial, Helvetica, sans-serif";

struct CurveStyle {
    const char* label;
    const char* colour;
    const char* width;
    const char* dash;  // "" for a solid line
};
// Indexed like kCurveNames.
constexpr CurveStyle kStyles[kNumCurves] = {
    {"human", "#222222", "1.6", ""},
    {"composed", "#ff7f0e", "1.3", ""},
    {"PI regulated", "#1f77b4", "2.6", ""},
    {"command", "#2ca02c", "1.3", "6 4"},
};
// Drawing order: the composed curve at the back, the command (dashed) in front.
constexpr int kDrawOrder[kNumCurves] = {1, 2, 0, 3};
constexpr const char* kLimitColour = "#d62728";
// Margins of a joint plot [px].
constexpr double kLeftMargin = 66.0, kRightMargin = 18.0, kBottomMargin = 46.0;
constexpr int kMinWidth = 320, kMinHeight = 200;

void num(std::string& out, double v) {
    appendFixed(out, v, 2);
}

void attr(std::string& out, const char* name, double v) {
    out += ' ';
    out += name;
    out += "=\"";
    num(out, v);
    out += '"';
}

// Estimated width of a text at 12 px in a sans-serif font [px].
double textWidth(std::string_view s, double font_px = 12.0) {
    double n = 0.0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) n += 1.0;
    return n * font_px * 0.58;
}

void text(std::string& out, double x, double y, std::string_view content, const char* extra = "") {
    out += "<text";
    attr(out, "x", x);
    attr(out, "y", y);
    if (*extra) {
        out += ' ';
        out += extra;
    }
    out += '>';
    out += escapeXml(content);
    out += "</text>\n";
}

void line(std::string& out, double x1, double y1, double x2, double y2, const char* extra) {
    out += "<line";
    attr(out, "x1", x1);
    attr(out, "y1", y1);
    attr(out, "x2", x2);
    attr(out, "y2", y2);
    out += ' ';
    out += extra;
    out += "/>\n";
}

void rect(std::string& out, double x, double y, double w, double h, const char* extra) {
    out += "<rect";
    attr(out, "x", x);
    attr(out, "y", y);
    attr(out, "width", std::max(w, 0.0));
    attr(out, "height", std::max(h, 0.0));
    out += ' ';
    out += extra;
    out += "/>\n";
}

std::string tickLabel(double v, int decimals) {
    return fixed(v, decimals);
}

// "every 5th" and so on.
std::string ordinalEvery(long long k) {
    std::string s = "every " + std::to_string(k);
    long long m100 = k % 100, m10 = k % 10;
    if (m100 >= 11 && m100 <= 13)
        s += "th";
    else if (m10 == 1)
        s += "st";
    else if (m10 == 2)
        s += "nd";
    else if (m10 == 3)
        s += "rd";
    else
        s += "th";
    return s;
}

}  // namespace

int plotAreaWidth(const PlotOptions& options) {
    return static_cast<int>(std::max(options.width_px, kMinWidth) - kLeftMargin - kRightMargin);
}

namespace {

// Legend entries: curves that have a column, then the limits, window lines and empty spans.
struct LegendEntry {
    std::string label;
    int kind;  // 0..3 curve, 4 limits band, 5 window line, 6 no data
};

// Where everything of a joint plot goes: the ranges, the plot area and the mapping to pixels.
struct JointLayout {
    double W = 0, H = 0;
    double t_lo = 0, t_hi = 0, offset = 0, x_lo = 0, x_hi = 0;  // time [s], display units
    double y_lo = 0, y_hi = 0;                                   // angle [deg]
    bool have_data = false, have_empty = false, legend_own_row = false;
    double ax = 0, ay = 0, aw = 0, ah = 0, title_w = 0;
    Ticks xt, yt;
    std::vector<LegendEntry> entries;
    std::vector<double> bounds;  // window boundaries in the x range
    long long every = 1;         // every how many boundaries are drawn
    double px(double t) const { return ax + (t - offset - x_lo) / (x_hi - x_lo) * aw; }
    double py(double deg) const { return ay + (y_hi - deg) / (y_hi - y_lo) * ah; }
};

// X range, in display units (time column minus an offset when the timestamps are huge).
void layoutTime(const JointPlot& p, JointLayout& L) {
    L.t_lo = p.t_min;
    L.t_hi = p.t_max;
    if (!(std::isfinite(L.t_lo) && std::isfinite(L.t_hi))) {
        L.t_lo = 0.0;
        L.t_hi = 1.0;
    }
    L.offset = std::max(std::fabs(L.t_lo), std::fabs(L.t_hi)) >= 1e6 ? L.t_lo : 0.0;
    L.x_lo = L.t_lo - L.offset;
    L.x_hi = L.t_hi - L.offset;
    if (!(L.x_hi > L.x_lo)) {
        L.x_lo -= 0.5;
        L.x_hi += 0.5;
    }
}

// Y range [deg] before the ticks round it: the data, and the limits unless told otherwise.
std::pair<double, double> angleRange(const JointPlot& p, const PlotOptions& options, bool& have_data) {
    double d_lo = INFINITY, d_hi = -INFINITY;
    for (int c = 0; c < kNumCurves; ++c)
        for (const Point& pt : p.curves[static_cast<std::size_t>(c)])
            if (std::isfinite(pt.t) && std::isfinite(pt.v)) {
                d_lo = std::min(d_lo, pt.v * kDegPerRad);
                d_hi = std::max(d_hi, pt.v * kDegPerRad);
            }
    have_data = d_lo <= d_hi;
    double lo = d_lo, hi = d_hi;
    if (options.limits_in_range || !have_data) {
        for (double limit : {p.min_rad, p.max_rad})
            if (std::isfinite(limit)) {
                lo = std::min(lo, limit * kDegPerRad);
                hi = std::max(hi, limit * kDegPerRad);
            }
    }
    if (!(lo <= hi)) {
        lo = -1.0;
        hi = 1.0;
    }
    const double pad = std::max(0.06 * (hi - lo), 1.0);
    return {lo - pad, hi + pad};
}

// The plot area below the title and legend, and the ticks of both axes.
void layoutArea(const JointPlot& p, double lo, double hi, JointLayout& L) {
    for (const auto& e : p.empty)
        if (std::isfinite(e.first) && std::isfinite(e.second) && e.second > e.first) L.have_empty = true;
    double legend_w = 0.0;
    for (const LegendEntry& e : L.entries) legend_w += 28.0 + textWidth(e.label) + 16.0;
    legend_w += 28.0 + textWidth("every 100th window boundary") + 16.0;  // room for it
    if (L.have_empty) legend_w += 28.0 + textWidth("no data") + 16.0;
    L.title_w = textWidth(p.joint, 14.0) + 24.0;
    L.legend_own_row = kLeftMargin + L.title_w + legend_w > L.W - kRightMargin;
    const double top = L.legend_own_row ? 58.0 : 38.0;
    L.ax = kLeftMargin;
    L.ay = top;
    L.aw = L.W - kLeftMargin - kRightMargin;
    L.ah = L.H - top - kBottomMargin;

    L.yt = niceTicks(lo, hi, std::max(3, static_cast<int>(L.ah / 45.0)));
    L.y_lo = std::floor(lo / L.yt.step + 1e-9) * L.yt.step;
    L.y_hi = std::ceil(hi / L.yt.step - 1e-9) * L.yt.step;
    L.yt = niceTicks(L.y_lo, L.y_hi, std::max(3, static_cast<int>(L.ah / 45.0)));
    if (L.yt.values.size() >= 2) {
        L.y_lo = std::min(L.y_lo, L.yt.values.front());
        L.y_hi = std::max(L.y_hi, L.yt.values.back());
    }
    L.xt = niceTicks(L.x_lo, L.x_hi, std::max(2, static_cast<int>(L.aw / 100.0)));
}

// Window boundaries inside the x range, thinned to at least 8 px apart.
void layoutBoundaries(const JointPlot& p, JointLayout& L) {
    for (double b : p.boundaries)
        if (std::isfinite(b) && b >= L.t_lo - 1e-9 && b <= L.t_hi + 1e-9) L.bounds.push_back(b);
    std::sort(L.bounds.begin(), L.bounds.end());
    L.bounds.erase(std::unique(L.bounds.begin(), L.bounds.end()), L.bounds.end());
    if (L.bounds.size() >= 2) {
        std::vector<double> gaps;
        for (std::size_t i = 1; i < L.bounds.size(); ++i) gaps.push_back(L.bounds[i] - L.bounds[i - 1]);
        std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
        const double gap_px = gaps[gaps.size() / 2] / (L.x_hi - L.x_lo) * L.aw;
        if (gap_px > 0.0 && gap_px < 8.0) L.every = static_cast<long long>(niceStep(8.0 / gap_px));
    }
    if (!L.bounds.empty())
        L.entries.push_back(
            {L.every == 1 ? std::string("window boundary") : ordinalEvery(L.every) + " window boundary", 5});
    if (L.have_empty) L.entries.push_back({"no data", 6});
}

JointLayout layoutJoint(const JointPlot& p, const PlotOptions& options) {
    JointLayout L;
    L.W = std::max(options.width_px, kMinWidth);
    L.H = std::max(options.height_px, kMinHeight);
    for (int c = 0; c < kNumCurves; ++c)
        if (p.present[static_cast<std::size_t>(c)])
            L.entries.push_back({p.labels[static_cast<std::size_t>(c)].empty() ? std::string(kStyles[c].label)
                                                                               : p.labels[static_cast<std::size_t>(c)],
                                 c});
    if (std::isfinite(p.min_rad) || std::isfinite(p.max_rad)) L.entries.push_back({"outside NAO limits", 4});
    layoutTime(p, L);
    const auto [lo, hi] = angleRange(p, options, L.have_data);
    layoutArea(p, lo, hi, L);
    layoutBoundaries(p, L);
    return L;
}

// The svg element, its title and description, the clip path and the background.
void drawHead(std::string& o, const JointPlot& p, const JointLayout& L, const std::string& clip_id) {
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"obc-plot\" version=\"1.1\"";
    attr(o, "width", L.W);
    attr(o, "height", L.H);
    o += " viewBox=\"0 0 ";
    num(o, L.W);
    o += ' ';
    num(o, L.H);
    o += "\" font-family=\"";
    o += kFont;
    o += "\" font-size=\"12\" role=\"img\" data-joint=\"" + escapeXml(p.joint) + "\"";
    o += " data-t-min=\"" + formatNumber(L.x_lo) + "\" data-t-max=\"" + formatNumber(L.x_hi) +
         "\" data-t-offset=\"" + formatNumber(L.offset) + "\" data-y-min-deg=\"" + formatNumber(L.y_lo) +
         "\" data-y-max-deg=\"" + formatNumber(L.y_hi) + "\">\n";
    o += "<title>" + escapeXml(p.joint) +
         ": captured human angle, composed, PI regulated and command trajectories</title>\n";
    std::string desc = std::to_string(p.samples) + " samples";
    desc += p.decimated ? ", thinned to the first, lowest, highest and last sample per pixel column"
                        : ", every sample drawn";
    desc += ". Angles in degrees against time in seconds.";
    o += "<desc>" + escapeXml(desc) + "</desc>\n";
    o += "<defs><clipPath id=\"" + clip_id + "\">";
    rect(o, L.ax, L.ay, L.aw, L.ah, "");
    o.pop_back();  // the newline rect() added
    o += "</clipPath></defs>\n";
    rect(o, 0, 0, L.W, L.H, "class=\"background\" fill=\"#ffffff\"");
    rect(o, L.ax, L.ay, L.aw, L.ah, "class=\"plot-area\" fill=\"#ffffff\" stroke=\"none\"");
}

// Limits: shaded bands beyond them, a dashed line at them; their labels go to `labels`,
// drawn above the curves.
void drawLimits(std::string& o, std::string& labels, const JointPlot& p, const JointLayout& L) {
    o += "<g class=\"limits\">\n";
    auto band = [&](double limit_rad, bool is_max) {
        if (!std::isfinite(limit_rad)) return;
        const double deg = limit_rad * kDegPerRad;
        const double yl = std::clamp(L.py(deg), L.ay, L.ay + L.ah);
        const std::string ex = std::string("class=\"limit-band\" data-limit=\"") + (is_max ? "max" : "min") +
                               "\" fill=\"" + kLimitColour + "\" fill-opacity=\"0.10\"";
        if (is_max)
            rect(o, L.ax, L.ay, L.aw, yl - L.ay, ex.c_str());
        else
            rect(o, L.ax, yl, L.aw, L.ay + L.ah - yl, ex.c_str());
        const std::string lx = std::string("class=\"limit-line\" stroke=\"") + kLimitColour +
                               "\" stroke-opacity=\"0.55\" stroke-width=\"1\" stroke-dasharray=\"3 3\"";
        line(o, L.ax, yl, L.ax + L.aw, yl, lx.c_str());
        const std::string label = (is_max ? "max " : "min ") + fixed(deg, 1) + "\u00b0";
        const double ty = is_max ? yl - 4.0 : yl + 12.0;
        if (ty > L.ay + 10.0 && ty < L.ay + L.ah - 2.0) {
            const std::string tx = std::string("class=\"limit-label\" text-anchor=\"end\" font-size=\"10\" fill=\"") +
                                   kLimitColour + "\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"";
            text(labels, L.ax + L.aw - 4.0, ty, label, tx.c_str());
        }
    };
    band(p.max_rad, true);
    band(p.min_rad, false);
    o += "</g>\n";
}

// Spans without data, the grid and the window boundaries.
void drawBackdrop(std::string& o, const JointPlot& p, const JointLayout& L) {
    if (L.have_empty) {
        o += "<g class=\"empty-windows\" fill=\"#7f7f7f\" fill-opacity=\"0.14\">\n";
        for (const auto& e : p.empty) {
            if (!(std::isfinite(e.first) && std::isfinite(e.second) && e.second > e.first)) continue;
            const double x1 = std::clamp(L.px(e.first), L.ax, L.ax + L.aw),
                         x2 = std::clamp(L.px(e.second), L.ax, L.ax + L.aw);
            if (x2 > x1) rect(o, x1, L.ay, x2 - x1, L.ah, "class=\"empty-window\"");
        }
        o += "</g>\n";
    }
    o += "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n";
    for (double v : L.yt.values) line(o, L.ax, L.py(v), L.ax + L.aw, L.py(v), "");
    for (double v : L.xt.values) line(o, L.px(v + L.offset), L.ay, L.px(v + L.offset), L.ay + L.ah, "");
    o += "</g>\n";
    if (L.bounds.empty()) return;
    o += "<g class=\"windows\" stroke=\"#555555\" stroke-opacity=\"0.35\" stroke-width=\"1\">\n";
    // Count boundaries from the run's start so "every 5th" picks multiples of 5 windows.
    const double step_s = L.bounds.size() >= 2 ? (L.bounds[1] - L.bounds[0]) : 0.0;
    for (std::size_t i = 0; i < L.bounds.size(); ++i) {
        if (L.every > 1) {
            const long long k = step_s > 0.0 ? std::llround((L.bounds[i] - L.bounds[0]) / step_s)
                                             : static_cast<long long>(i);
            if (k % L.every != 0) continue;
        }
        const double x = L.px(L.bounds[i]);
        line(o, x, L.ay, x, L.ay + L.ah, "class=\"window-boundary\"");
    }
    o += "</g>\n";
}

// One curve as polylines, broken at missing samples and at gaps longer than `gap` [s]; a lone
// sample shows as a dot.
void drawCurve(std::string& o, const std::vector<Point>& pts, double gap, const JointLayout& L) {
    bool open = false;
    double last_t = kNaN;
    std::size_t in_segment = 0;
    std::string seg_first;
    auto close = [&]() {
        if (in_segment == 1) o += " " + seg_first;
        o += "\"/>\n";
        open = false;
    };
    for (const Point& pt : pts) {
        const bool brk = !std::isfinite(pt.t) || !std::isfinite(pt.v);
        if (!brk && open && pt.t - last_t > gap) close();
        if (brk) {
            if (open) close();
            continue;
        }
        std::size_t before = o.size();
        if (!open) {
            o += "<polyline points=\"";
            before = o.size();
            open = true;
            in_segment = 0;
        } else {
            o += ' ';
            ++before;
        }
        num(o, L.px(pt.t));
        o += ',';
        num(o, L.py(pt.v * kDegPerRad));
        if (in_segment == 0) seg_first = o.substr(before);
        ++in_segment;
        last_t = pt.t;
    }
    if (open) close();
}

void drawCurves(std::string& o, const JointPlot& p, const JointLayout& L, const std::string& clip_id) {
    o += "<g class=\"curves\" clip-path=\"url(#" + clip_id +
         ")\" fill=\"none\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    const double gap = std::isfinite(p.gap_s) && p.gap_s > 0.0 ? p.gap_s : INFINITY;
    for (int c : kDrawOrder) {
        if (!p.present[static_cast<std::size_t>(c)]) continue;
        const CurveStyle& st = kStyles[c];
        o += "<g class=\"curve\" data-curve=\"";
        o += kCurveNames[static_cast<std::size_t>(c)];
        o += "\" stroke=\"";
        o += st.colour;
        o += "\" stroke-width=\"";
        o += st.width;
        o += '"';
        if (*st.dash) {
            o += " stroke-dasharray=\"";
            o += st.dash;
            o += '"';
        }
        o += ">\n";
        drawCurve(o, p.curves[static_cast<std::size_t>(c)], gap, L);
        o += "</g>\n";
    }
    o += "</g>\n";
}

// Axes, ticks and labels.
void drawAxes(std::string& o, const JointPlot& p, const JointLayout& L) {
    const double ax = L.ax, ay = L.ay, aw = L.aw, ah = L.ah;
    o += "<g class=\"axes\" fill=\"#222222\">\n";
    line(o, ax, ay + ah, ax + aw, ay + ah, "stroke=\"#333333\" stroke-width=\"1\"");
    line(o, ax, ay, ax, ay + ah, "stroke=\"#333333\" stroke-width=\"1\"");
    for (double v : L.yt.values) {
        const double y = L.py(v);
        line(o, ax - 5, y, ax, y, "stroke=\"#333333\"");
        text(o, ax - 8, y + 4, tickLabel(v, L.yt.decimals), "class=\"tick-label y\" text-anchor=\"end\"");
    }
    for (double v : L.xt.values) {
        const double x = L.px(v + L.offset);
        line(o, x, ay + ah, x, ay + ah + 5, "stroke=\"#333333\"");
        text(o, x, ay + ah + 18, tickLabel(v, L.xt.decimals), "class=\"tick-label x\" text-anchor=\"middle\"");
    }
    std::string xlabel = "time [s]";
    if (L.offset != 0.0) xlabel += " after " + general(L.offset, 15);
    text(o, ax + aw / 2, L.H - 8, xlabel, "class=\"axis-label x\" text-anchor=\"middle\"");
    std::string tr = "class=\"axis-label y\" text-anchor=\"middle\" transform=\"rotate(-90 ";
    num(tr, 16.0);
    tr += ' ';
    num(tr, ay + ah / 2);
    tr += ")\"";
    text(o, 16.0, ay + ah / 2, p.y_label.empty() ? "angle [deg]" : p.y_label, tr.c_str());
    o += "</g>\n";
}

// Title and legend.
void drawLegend(std::string& o, const JointPlot& p, const JointLayout& L) {
    text(o, L.ax, 22, p.joint, "class=\"plot-title\" font-size=\"14\" font-weight=\"bold\" fill=\"#111111\"");
    o += "<g class=\"legend\" font-size=\"12\" fill=\"#222222\">\n";
    double lx = L.legend_own_row ? L.ax : L.ax + L.title_w;
    double ly = L.legend_own_row ? 42.0 : 22.0;
    for (const LegendEntry& e : L.entries) {
        const double w = 28.0 + textWidth(e.label) + 16.0;
        if (lx + w > L.W - kRightMargin && lx > L.ax) {
            lx = L.ax;
            ly += 16.0;
        }
        std::string item = "<g class=\"legend-item\" data-legend=\"";
        item += e.kind < kNumCurves ? std::string(kCurveNames[static_cast<std::size_t>(e.kind)])
                : e.kind == 4       ? std::string("limits")
                : e.kind == 5       ? std::string("windows")
                                    : std::string("empty");
        item += "\">\n";
        o += item;
        if (e.kind < kNumCurves) {
            const CurveStyle& st = kStyles[e.kind];
            std::string ex = std::string("stroke=\"") + st.colour + "\" stroke-width=\"" + st.width + "\"";
            if (*st.dash) ex += std::string(" stroke-dasharray=\"") + st.dash + "\"";
            line(o, lx, ly - 4, lx + 22, ly - 4, ex.c_str());
        } else if (e.kind == 4) {
            const std::string ex = std::string("fill=\"") + kLimitColour + "\" fill-opacity=\"0.18\" stroke=\"" +
                                   kLimitColour + "\" stroke-opacity=\"0.55\" stroke-dasharray=\"3 3\"";
            rect(o, lx, ly - 10, 22, 11, ex.c_str());
        } else if (e.kind == 5) {
            line(o, lx + 11, ly - 11, lx + 11, ly + 2, "stroke=\"#555555\" stroke-opacity=\"0.6\" stroke-width=\"1\"");
        } else {
            rect(o, lx, ly - 10, 22, 11, "fill=\"#7f7f7f\" fill-opacity=\"0.25\"");
        }
        text(o, lx + 28, ly, e.label);
        o += "</g>\n";
        lx += w;
    }
    o += "</g>\n</svg>\n";
}

}  // namespace

std::string jointSvg(const JointPlot& p, const PlotOptions& options) {
    const JointLayout L = layoutJoint(p, options);
    const std::string clip_id = "obc-clip-" + escapeXml(p.joint);
    std::string o;
    o.reserve(1 << 16);
    drawHead(o, p, L, clip_id);
    std::string limit_labels;  // drawn above the curves
    drawLimits(o, limit_labels, p, L);
    drawBackdrop(o, p, L);
    drawCurves(o, p, L, clip_id);
    o += limit_labels;
    if (!L.have_data)
        text(o, L.ax + L.aw / 2, L.ay + L.ah / 2, "no data",
             "class=\"no-data\" text-anchor=\"middle\" font-size=\"16\" fill=\"#777777\"");
    drawAxes(o, p, L);
    drawLegend(o, p, L);
    return o;
}

namespace {

// Diverging colour for a level in [-kLevels, kLevels]: blue (negative), white, red (positive).
constexpr int kLevels = 8;
std::string levelColour(int level) {
    const double white[3] = {247, 247, 247};
    const double neg[3] = {33, 102, 172};
    const double pos[3] = {178, 24, 43};
    const double* end = level < 0 ? neg : pos;
    double f = std::fabs(static_cast<double>(level)) / kLevels;
    char buf[8];
    static const char* hex = "0123456789abcdef";
    buf[0] = '#';
    for (int k = 0; k < 3; ++k) {
        int c = static_cast<int>(std::lround(white[k] + (end[k] - white[k]) * f));
        c = std::clamp(c, 0, 255);
        buf[1 + 2 * k] = hex[c >> 4];
        buf[2 + 2 * k] = hex[c & 15];
    }
    return std::string(buf, 7);
}

}  // namespace

std::string weightsSvg(const WeightTable& table, const std::vector<double>& frequencies,
                       const PlotOptions& options) {
    const int n_win = static_cast<int>(table.windows.size());
    int n_prim = table.primitives;
    for (const auto& w : table.windows)
        for (const auto& a : w.alpha) n_prim = std::max(n_prim, static_cast<int>(a.size()));
    if (n_win == 0 || n_prim == 0) return {};

    const double W = std::max(options.width_px, 320);
    const double left = 170.0, right = 110.0, top = 16.0, bottom = 44.0;
    const double cw = std::min(40.0, (W - left - right) / n_win);
    const double grid_w = cw * n_win;
    const double rh = std::clamp(400.0 / (8.0 * n_prim), 3.0, 14.0);
    const double group_gap = 4.0;
    bool any_flag = false;
    for (const auto& w : table.windows)
        if (w.partial || w.status == "truncated") any_flag = true;
    const double strip_h = any_flag ? 8.0 : 0.0;
    const double gy0 = top + (any_flag ? strip_h + 6.0 : 0.0);
    const double grid_h = 8.0 * n_prim * rh + 7.0 * group_gap;
    const double H = gy0 + grid_h + bottom;

    // Colour saturation: the 95th percentile of |alpha|, rounded up to a 1-2-5 value.
    std::vector<double> mags;
    for (const auto& w : table.windows)
        for (const auto& a : w.alpha)
            for (double v : a)
                if (std::isfinite(v)) mags.push_back(std::fabs(v));
    double sat = 1.0;
    if (!mags.empty()) {
        std::size_t k = std::min(mags.size() - 1,
                                 static_cast<std::size_t>(0.95 * static_cast<double>(mags.size())));
        std::nth_element(mags.begin(), mags.begin() + static_cast<long>(k), mags.end());
        if (mags[k] > 0.0) sat = niceStep(mags[k]);
    }

    auto rowY = [&](int joint, int prim) {
        return gy0 + joint * (n_prim * rh + group_gap) + prim * rh;
    };

    std::string o;
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"obc-weights\" version=\"1.1\"";
    attr(o, "width", W);
    attr(o, "height", H);
    o += " viewBox=\"0 0 ";
    num(o, W);
    o += ' ';
    num(o, H);
    o += "\" font-family=\"";
    o += kFont;
    o += "\" font-size=\"11\" role=\"img\" data-windows=\"" + std::to_string(n_win) +
         "\" data-primitives=\"" + std::to_string(n_prim) + "\" data-saturation=\"" +
         formatNumber(sat) + "\">\n";
    o += "<title>Weights alpha of the primitives per window and joint</title>\n";
    rect(o, 0, 0, W, H, "fill=\"#ffffff\"");

    // Cells, one path per colour level.
    std::map<int, std::string> paths;  // level -> path data; kLevels + 1 = missing
    for (int wi = 0; wi < n_win; ++wi) {
        const auto& w = table.windows[static_cast<std::size_t>(wi)];
        for (int j = 0; j < 8; ++j) {
            const auto& a = w.alpha[static_cast<std::size_t>(j)];
            for (int k = 0; k < n_prim; ++k) {
                double v = k < static_cast<int>(a.size()) ? a[static_cast<std::size_t>(k)] : kNaN;
                int level = kLevels + 1;
                if (std::isfinite(v))
                    level = static_cast<int>(std::clamp(std::lround(v / sat * kLevels),
                                                        -static_cast<long>(kLevels),
                                                        static_cast<long>(kLevels)));
                std::string& d = paths[level];
                d += 'M';
                num(d, left + wi * cw);
                d += ' ';
                num(d, rowY(j, k));
                d += 'h';
                num(d, cw);
                d += 'v';
                num(d, rh);
                d += 'h';
                num(d, -cw);
                d += 'z';
            }
        }
    }
    o += "<g class=\"cells\" stroke=\"none\">\n";
    for (const auto& [level, d] : paths) {
        std::string colour = level > kLevels ? std::string("#cccccc") : levelColour(level);
        o += "<path data-level=\"" + std::to_string(level) + "\" fill=\"" + colour + "\" d=\"" + d +
             "\"/>\n";
    }
    o += "</g>\n";

    // Status strip: truncated (badly conditioned) and partial windows.
    if (any_flag) {
        o += "<g class=\"status\">\n";
        for (int wi = 0; wi < n_win; ++wi) {
            const auto& w = table.windows[static_cast<std::size_t>(wi)];
            if (w.status == "truncated")
                rect(o, left + wi * cw, top, cw, strip_h, "fill=\"#e6550d\"");
            else if (w.partial)
                rect(o, left + wi * cw, top, cw, strip_h, "fill=\"#bdbdbd\"");
        }
        o += "</g>\n";
    }

    // Hover text per window.
    o += "<g class=\"window-columns\" fill=\"#ffffff\" fill-opacity=\"0\">\n";
    for (int wi = 0; wi < n_win; ++wi) {
        const auto& w = table.windows[static_cast<std::size_t>(wi)];
        rect(o, left + wi * cw, gy0, cw, grid_h, "");
        o.pop_back();
        o.pop_back();
        o.pop_back();  // "/>\n"
        std::string t = "window " + std::to_string(w.index) + ": " + fixed(w.start_s, 2) + " to " +
                        fixed(w.end_s, 2) + " s";
        if (!w.status.empty()) t += ", " + w.status;
        if (w.partial) t += ", partial";
        if (std::isfinite(w.condition)) t += ", condition " + general(w.condition, 3);
        else if (!w.status.empty()) t += ", singular";  // an empty condition field: Psi is singular
        o += "><title>" + escapeXml(t) + "</title></rect>\n";
    }
    o += "</g>\n";

    // Row labels.
    o += "<g class=\"row-labels\" fill=\"#222222\">\n";
    const bool use_freq = static_cast<int>(frequencies.size()) == n_prim;
    for (int j = 0; j < 8; ++j) {
        double gy = rowY(j, 0), gh = n_prim * rh;
        text(o, 6, gy + gh / 2 + 4, kArmJointNames[static_cast<std::size_t>(j)],
             "font-size=\"11\" font-weight=\"bold\"");
        if (rh >= 8.0) {
            for (int k = 0; k < n_prim; ++k) {
                std::string lab =
                    use_freq ? "\u03c9 " + general(frequencies[static_cast<std::size_t>(k)], 3)
                             : "\u03b1" + std::to_string(k + 1);
                std::string ex =
                    "text-anchor=\"end\" font-size=\"" + fixed(std::min(rh - 1.0, 10.0), 1) + "\"";
                text(o, left - 4, rowY(j, k) + rh - 1.5, lab, ex.c_str());
            }
        }
    }
    o += "</g>\n";

    // Window axis.
    o += "<g class=\"axes\" fill=\"#222222\">\n";
    double every = niceStep(std::max(1.0, 40.0 / cw));
    for (int wi = 0; wi < n_win; ++wi) {
        if (wi % static_cast<int>(every) != 0 && wi != 0) continue;
        double x = left + (wi + 0.5) * cw;
        line(o, x, gy0 + grid_h, x, gy0 + grid_h + 4, "stroke=\"#333333\"");
        text(o, x, gy0 + grid_h + 16,
             std::to_string(table.windows[static_cast<std::size_t>(wi)].index),
             "text-anchor=\"middle\"");
    }
    text(o, left + grid_w / 2, H - 8, "window",
         "class=\"axis-label\" text-anchor=\"middle\" font-size=\"12\"");
    o += "</g>\n";

    // Colour scale.
    o += "<g class=\"colour-scale\" fill=\"#222222\">\n";
    const double sx = left + grid_w + 24.0, sh = std::min(grid_h, 170.0), sy = gy0;
    const double step_h = sh / (2 * kLevels + 1);
    for (int l = kLevels; l >= -kLevels; --l) {
        std::string ex = "fill=\"" + levelColour(l) + "\"";
        rect(o, sx, sy + (kLevels - l) * step_h, 14, step_h + 0.3, ex.c_str());
    }
    text(o, sx + 20, sy + 8, "+" + general(sat, 3), "font-size=\"10\"");
    text(o, sx + 20, sy + sh / 2 + 4, "0", "font-size=\"10\"");
    text(o, sx + 20, sy + sh, "-" + general(sat, 3), "font-size=\"10\"");
    text(o, sx, sy + sh + 16, "\u03b1 [rad]", "font-size=\"11\"");
    double ny = sy + sh + 32;
    rect(o, sx, ny - 9, 14, 10, "fill=\"#cccccc\"");
    text(o, sx + 20, ny, "no weights", "font-size=\"10\"");
    if (any_flag) {
        ny += 16;
        rect(o, sx, ny - 9, 14, 10, "fill=\"#e6550d\"");
        text(o, sx + 20, ny, "truncated", "font-size=\"10\"");
        ny += 16;
        rect(o, sx, ny - 9, 14, 10, "fill=\"#bdbdbd\"");
        text(o, sx + 20, ny, "partial", "font-size=\"10\"");
    }
    o += "</g>\n</svg>\n";
    return o;
}

}  // namespace obc::plot
