// The motion view of report.html: the subject's arms beside the NAO's, from the front and
// from the side, as a still at the worst moment (plain SVG) that a small inline script
// animates from the trajectory's human and command angles.
#include "obc/motion_view.hpp"

#include <algorithm>
#include <cmath>

#include "format.hpp"
#include "result_file.hpp"
#include "obc/body_model.hpp"
#include "obc/error.hpp"
#include "obc/input.hpp"
#include "obc/joints.hpp"
#include "obc/limb_error.hpp"
#include "obc/numbers.hpp"

namespace obc::plot {

namespace {

constexpr double kScale_px_m = 400.0;  // drawing scale
constexpr double kViewW = 440.0, kViewH = 300.0;
constexpr double kGround = 150.0;              // screen y of the torso origin
constexpr double kFigureX[2] = {110.0, 330.0};  // subject, NAO
constexpr double kStripW = 880.0, kStripH = 70.0;
constexpr double kPi = 3.14159265358979323846;
constexpr int kQuantum = 1800;  // angles travel as integer tenths of a degree: pi rad = 1800

JointVector half(const std::array<float, 16>& q, int which) {
    JointVector v;
    for (int j = 0; j < 8; ++j) v(j) = q[static_cast<std::size_t>(8 * which + j)];
    return v;
}

/// The arm points of one figure in the torso frame [m]: [side][point]; the subject's from its
/// limb directions with the NAO's segment lengths (shoulder, elbow, hand), the NAO's from its
/// forward chain (shoulder, elbow, wrist, hand).
std::array<std::vector<Vec3>, 2> figureArms(const JointVector& q, bool robot) {
    const auto nao = naoArmPoints(q);
    std::array<std::vector<Vec3>, 2> out;
    if (robot) {
        for (int s = 0; s < 2; ++s) out[s] = {nao[s].shoulder, nao[s].elbow, nao[s].wrist, nao[s].hand};
        return out;
    }
    const auto zero = naoArmPoints(JointVector::Zero());
    const double upper = (zero[0].elbow - zero[0].shoulder).norm();
    const double fore = (zero[0].hand - zero[0].elbow).norm();
    const auto dir = naoLimbDirections(q);
    for (int s = 0; s < 2; ++s) {
        const Vec3 elbow = nao[s].shoulder + upper * dir[2 * s];
        out[s] = {nao[s].shoulder, elbow, elbow + fore * dir[2 * s + 1]};
    }
    return out;
}

std::string px(double v) {
    return fixed(v, 1);
}

/// Screen point of a torso-frame point: front view (seen from ahead: the figure's left on the
/// viewer's right) or side view (seen from the figure's right: facing right).
std::string screen(const Vec3& p, bool side, double cx) {
    const double x = cx + kScale_px_m * (side ? p.x() : p.y());
    return px(x) + "," + px(kGround - kScale_px_m * p.z());
}

std::string viewSvg(const MotionTrack& tr, std::size_t at, bool side) {
    const char* name = side ? "side" : "front";
    std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"mv-view\" width=\"" + px(kViewW) +
                    "\" height=\"" + px(kViewH) + "\" viewBox=\"0 0 " + px(kViewW) + " " + px(kViewH) +
                    "\" role=\"img\" aria-label=\"" + name + " view\">\n";
    o += "<rect x=\"0\" y=\"0\" width=\"" + px(kViewW) + "\" height=\"" + px(kViewH) +
         "\" fill=\"#fafafa\" stroke=\"#ddd\"/>\n";
    o += std::string("<text x=\"8\" y=\"16\" font-size=\"12\" fill=\"#555\">") +
         (side ? "side (from the right, facing right)" : "front (facing the viewer)") + "</text>\n";
    const auto zero = naoArmPoints(JointVector::Zero());
    for (int f = 0; f < 2; ++f) {
        const double cx = kFigureX[f];
        const bool robot = f == 1;
        const char* colour = robot ? "#d9730d" : "#1f5fa0";
        // The body: shoulder line, spine, head (the same for both figures).
        const Vec3 neck(0.0, 0.0, 0.1265), hip(0.0, 0.0, -0.085);
        o += "<g stroke=\"#999\" stroke-width=\"3\" fill=\"none\" stroke-linecap=\"round\">";
        o += "<polyline points=\"" + screen(zero[0].shoulder, side, cx) + " " + screen(zero[1].shoulder, side, cx) +
             "\"/><polyline points=\"" + screen(neck, side, cx) + " " + screen(hip, side, cx) + "\"/>";
        o += "<circle cx=\"" + px(cx) + "\" cy=\"" + px(kGround - kScale_px_m * 0.175) + "\" r=\"" +
             px(kScale_px_m * 0.045) + "\"/></g>\n";
        o += "<text x=\"" + px(cx) + "\" y=\"" + px(kViewH - 10) + "\" font-size=\"12\" text-anchor=\"middle\" fill=\"" +
             colour + "\">" + (robot ? "NAO (command)" : "subject") + "</text>\n";
        const auto arms = figureArms(half(tr.q_rad[at], robot ? 1 : 0), robot);
        // In the side view the left arm is the far one: drawn first and lighter.
        for (int s = 0; s < 2; ++s) {
            std::string pts;
            for (const Vec3& p : arms[s]) pts += (pts.empty() ? "" : " ") + screen(p, side, cx);
            o += std::string("<polyline id=\"mv-") + name + "-" + (robot ? "r" : "s") + "-" + (s ? "R" : "L") +
                 "\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"5\" " +
                 "stroke-linecap=\"round\" stroke-linejoin=\"round\" stroke-opacity=\"" +
                 (side && s == 0 ? "0.45" : "1") + "\"/>\n";
        }
    }
    o += "</svg>\n";
    return o;
}

}  // namespace

MotionTrack readMotionTrack(const std::string& path, std::size_t max_frames) {
    max_frames = std::max<std::size_t>(max_frames, 2);
    MotionTrack tr;
    auto in = openResultFile(path);  // a regular file only, as the plots read it
    LineReader lines(*in);
    std::string_view line;
    if (!lines.next(line)) return tr;
    std::vector<std::string_view> f;
    splitFields(line, ',', f);
    std::vector<std::string> header;
    for (auto v : f) header.emplace_back(trim(v));
    auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : static_cast<int>(it - header.begin());
    };
    const int c_time = column("time");
    std::array<int, 16> col{};
    for (int j = 0; j < 8; ++j) {
        col[static_cast<std::size_t>(j)] = column(std::string(kArmJointNames[j]) + "_human");
        // the NAO plays the keys: J_played at the frame's time (J_command in a result of 0.1.0)
        int c = column(std::string(kArmJointNames[j]) + "_played");
        if (c < 0) c = column(std::string(kArmJointNames[j]) + "_command");
        col[static_cast<std::size_t>(8 + j)] = c;
    }
    if (c_time < 0 || std::any_of(col.begin(), col.end(), [](int c) { return c < 0; }))
        return tr;  // not a trajectory with both series: no view
    while (lines.next(line)) {
        if (trim(line).empty()) continue;
        if ((tr.rows & 4095) == 0) checkInterrupted();
        if (tr.rows++ % tr.stride != 0) continue;
        splitFields(line, ',', f);
        if (f.size() != header.size())
            throwDataError(in->name(), lines.lineNumber(), "row", std::to_string(f.size()) + " fields",
                           "must have " + std::to_string(header.size()) + " like the header");
        double t = 0.0;
        if (parseDouble(f[static_cast<std::size_t>(c_time)], t) != ParseStatus::ok || !std::isfinite(t)) continue;
        std::array<float, 16> q{};
        bool ok = true;
        for (std::size_t k = 0; k < 16 && ok; ++k) {
            double v = 0.0;
            ok = parseDouble(f[static_cast<std::size_t>(col[k])], v) == ParseStatus::ok && std::isfinite(v);
            q[k] = static_cast<float>(v);
        }
        if (!ok || (!tr.time_s.empty() && t <= tr.time_s.back())) continue;
        tr.time_s.push_back(t);
        tr.q_rad.push_back(q);
        if (tr.time_s.size() >= 2 * max_frames) {  // keep every other frame from here on
            std::size_t k = 0;
            for (std::size_t i = 0; i < tr.time_s.size(); i += 2, ++k) {
                tr.time_s[k] = tr.time_s[i];
                tr.q_rad[k] = tr.q_rad[i];
            }
            tr.time_s.resize(k);
            tr.q_rad.resize(k);
            tr.stride *= 2;
        }
    }
    return tr;
}

namespace {

// The player of the figures: the angles interpolated at the clock, drawn front and side.
constexpr const char* kMotionScript = R"JS((function () {
  'use strict';
  var D = JSON.parse(document.getElementById('mv-data').textContent);
  var n = D.dt.length, T = new Float64Array(n), ms = 0, i;
  for (i = 0; i < n; i++) { ms += D.dt[i]; T[i] = ms / 1000; }
  var dur = T[n - 1], K = Math.PI / 1800, S = 400, G = 150, FX = [110, 330];
  var dm = D.dims, upper = Math.hypot(dm[3], dm[4], dm[5]), fore = dm[6] + Math.hypot(dm[7], dm[8], dm[9]);
  var $ = function (id) { return document.getElementById(id); };
  var play = $('mv-play'), slider = $('mv-time'), speed = $('mv-speed'), clock = $('mv-clock');
  var label = $('mv-label'), cursor = $('mv-cursor');
  var lines = {};
  ['front', 'side'].forEach(function (v) { ['s', 'r'].forEach(function (f) { ['L', 'R'].forEach(function (a) {
    lines[v + f + a] = $('mv-' + v + '-' + f + '-' + a); }); }); });
  function anglesAt(t) {
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (T[mid] <= t) lo = mid; else hi = mid; }
    var u = hi > lo && T[hi] > T[lo] ? Math.min(1, Math.max(0, (t - T[lo]) / (T[hi] - T[lo]))) : 0, q = [];
    for (var k = 0; k < 16; k++) q.push(K * (D.q[16 * lo + k] * (1 - u) + D.q[16 * hi + k] * u));
    return q;
  }
  function mul(A, v) { return [A[0] * v[0] + A[1] * v[1] + A[2] * v[2], A[3] * v[0] + A[4] * v[1] + A[5] * v[2],
                               A[6] * v[0] + A[7] * v[1] + A[8] * v[2]]; }
  function add(a, b, s) { return [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]; }
  // One arm: Ry(pitch) Rz(roll) for the upper arm, then Rx(yaw) Rz(elbow roll) (conventions.md).
  function arm(q, o, side, robot) {
    var cp = Math.cos(q[o]), sp = Math.sin(q[o]), cr = Math.cos(q[o + 1]), sr = Math.sin(q[o + 1]);
    var cy = Math.cos(q[o + 2]), sy = Math.sin(q[o + 2]), ce = Math.cos(q[o + 3]), se = Math.sin(q[o + 3]);
    var U = [cp * cr, -cp * sr, sp, sr, cr, 0, -sp * cr, sp * sr, cp];
    var Y = [ce, -se, 0, cy * se, cy * ce, -sy, sy * se, sy * ce, cy], F = [];
    for (var r = 0; r < 3; r++) for (var c = 0; c < 3; c++)
      F.push(U[3 * r] * Y[c] + U[3 * r + 1] * Y[3 + c] + U[3 * r + 2] * Y[6 + c]);
    var out = side ? -1 : 1, sh = [dm[0], out * dm[1], dm[2]];
    if (!robot) {
      var e = add(sh, [U[0], U[3], U[6]], upper);
      return { pts: [sh, e, add(e, [F[0], F[3], F[6]], fore)], u: [U[0], U[3], U[6]], f: [F[0], F[3], F[6]] };
    }
    var el = add(sh, mul(U, [dm[3], out * dm[4], dm[5]]), 1), w = add(el, [F[0], F[3], F[6]], dm[6]);
    return { pts: [sh, el, w, add(w, mul(F, [dm[7], dm[8], dm[9]]), 1)], u: [U[0], U[3], U[6]], f: [F[0], F[3], F[6]] };
  }
  function angle(a, b) {
    var d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return Math.acos(Math.max(-1, Math.min(1, d))) * 180 / Math.PI;
  }
  function draw(t) {
    var q = anglesAt(t), err = 0;
    for (var side = 0; side < 2; side++) {
      var s = arm(q, 4 * side, side, false), r = arm(q, 8 + 4 * side, side, true);
      err += (angle(s.u, r.u) + angle(s.f, r.f)) / 4;
      [['s', s], ['r', r]].forEach(function (fig) {
        ['front', 'side'].forEach(function (v) {
          var cx = FX[fig[0] === 's' ? 0 : 1];
          lines[v + fig[0] + (side ? 'R' : 'L')].setAttribute('points', fig[1].pts.map(function (p) {
            return (cx + S * (v === 'side' ? p[0] : p[1])).toFixed(1) + ',' + (G - S * p[2]).toFixed(1);
          }).join(' '));
        });
      });
    }
    var x = dur > 0 ? t / dur * 880 : 0;
    cursor.setAttribute('x1', x.toFixed(1)); cursor.setAttribute('x2', x.toFixed(1));
    clock.textContent = (D.t0 + t).toFixed(2) + ' s';
    label.textContent = 't = ' + (D.t0 + t).toFixed(2) + ' s, limb-direction error ' + err.toFixed(1) +
      ' deg (subject against command)';
  }
  var playing = dur > 0, cur = 0, last = Date.now();
  play.textContent = playing ? 'Pause' : 'Play';
  play.addEventListener('click', function () { playing = !playing; play.textContent = playing ? 'Pause' : 'Play'; });
  slider.addEventListener('input', function () { cur = parseFloat(slider.value) || 0; draw(cur); });
  function tick() {
    var now = Date.now();
    if (playing) { cur += (now - last) / 1000 * (parseFloat(speed.value) || 1); if (cur > dur) cur = 0; slider.value = cur; draw(cur); }
    last = now;
  }
  draw(cur);
  setInterval(tick, 40);
})();
)JS";

// The error a person sees, per kept frame: subject against command [deg].
std::vector<double> frameErrors(const MotionTrack& tr) {
    std::vector<double> err(tr.time_s.size());
    for (std::size_t i = 0; i < err.size(); ++i)
        err[i] = limbErrorsBetween(naoLimbDirections(half(tr.q_rad[i], 0)), naoLimbDirections(half(tr.q_rad[i], 1)))
                     .meanDeg();
    return err;
}

// The explanation, the two figures at the worst moment, and the player's controls.
void appendFigures(std::string& o, const MotionTrack& tr, std::size_t worst, double err_worst) {
    const double t0 = tr.time_s.front(), dur = tr.time_s.back() - t0;
    o += "<p class=\"explain\">The subject's arms (blue, from the capture's limb directions in the "
         "IK's torso frame, drawn with the NAO's segment lengths) beside the NAO's (orange, the "
         "command angles through the forward chain with the NAO's dimensions), from the front "
         "and from the side. Without scripts the figures show the worst moment; with them they "
         "play at the capture's speed.";
    if (tr.stride > 1)
        o += " One frame in " + std::to_string(tr.stride) + " of trajectory.csv is shown, "
             "interpolated between.";
    o += "</p>\n<figure id=\"motion-view\">\n<div class=\"cols\">\n" + viewSvg(tr, worst, false) +
         viewSvg(tr, worst, true) + "</div>\n";
    o += "<figcaption id=\"mv-label\">Still: the worst moment, t = " + fixed(tr.time_s[worst], 2) +
         " s, limb-direction error " + fixed(err_worst, 1) + " deg (subject against command)</figcaption>\n";
    o += "<p class=\"mv-controls\"><button id=\"mv-play\" type=\"button\">Pause</button> "
         "<input id=\"mv-time\" type=\"range\" min=\"0\" max=\"" + formatNumber(dur) +
         "\" step=\"0.01\" value=\"" + formatNumber(tr.time_s[worst] - t0) + "\" aria-label=\"time\"/> "
         "<select id=\"mv-speed\" aria-label=\"speed\">";
    for (const char* s : {"0.25", "0.5", "1", "2", "4"})
        o += std::string("<option value=\"") + s + "\"" + (s[0] == '1' ? " selected=\"selected\"" : "") + ">" + s +
             "x</option>";
    o += "</select> <span id=\"mv-clock\">" + fixed(tr.time_s[worst], 2) + " s</span></p>\n";
}

// The error strip: the largest error of each pixel column, the worst moment marked.
void appendErrorStrip(std::string& o, const MotionTrack& tr, const std::vector<double>& err, std::size_t worst) {
    const std::size_t n = tr.time_s.size();
    const double t0 = tr.time_s.front(), dur = tr.time_s.back() - t0;
    const double e_top = std::max(5.0, std::ceil(err[worst] / 5.0) * 5.0);
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"mv-strip\" width=\"" + px(kStripW) + "\" height=\"" +
         px(kStripH + 16) + "\" viewBox=\"0 0 " + px(kStripW) + " " + px(kStripH + 16) +
         "\" role=\"img\" aria-label=\"limb-direction error over time\">\n";
    o += "<rect x=\"0\" y=\"0\" width=\"" + px(kStripW) + "\" height=\"" + px(kStripH) +
         "\" fill=\"#fafafa\" stroke=\"#ddd\"/>\n";
    auto xAt = [&](double t) { return dur > 0.0 ? (t - t0) / dur * kStripW : 0.0; };
    auto yAt = [&](double e) { return kStripH - std::min(e, e_top) / e_top * (kStripH - 4.0); };
    std::string pts;
    const auto cols = static_cast<std::size_t>(kStripW);
    std::vector<double> col_max(cols, -1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = std::min(cols - 1, static_cast<std::size_t>(xAt(tr.time_s[i])));
        col_max[c] = std::max(col_max[c], err[i]);
    }
    for (std::size_t c = 0; c < cols; ++c)
        if (col_max[c] >= 0.0) pts += (pts.empty() ? "" : " ") + px(static_cast<double>(c) + 0.5) + "," + px(yAt(col_max[c]));
    o += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"#d9730d\" stroke-width=\"1.2\"/>\n";
    const std::string wx = px(xAt(tr.time_s[worst]));
    o += "<line id=\"mv-cursor\" x1=\"" + wx + "\" y1=\"0\" x2=\"" + wx + "\" y2=\"" + px(kStripH) +
         "\" stroke=\"#222\" stroke-width=\"1.5\"/>\n";
    o += "<text x=\"2\" y=\"" + px(kStripH + 13) + "\" font-size=\"11\" fill=\"#555\">" + fixed(t0, 1) +
         " s</text><text x=\"" + px(kStripW - 2) + "\" y=\"" + px(kStripH + 13) +
         "\" font-size=\"11\" fill=\"#555\" text-anchor=\"end\">" + fixed(t0 + dur, 1) + " s</text>";
    o += "<text x=\"4\" y=\"12\" font-size=\"11\" fill=\"#555\">error, top " + fixed(e_top, 0) +
         " deg</text>\n</svg>\n</figure>\n";
}

// The data: times as steps in ms, angles in tenths of a degree; the dimensions of the arms.
std::string trackJson(const MotionTrack& tr) {
    const std::size_t n = tr.time_s.size();
    const double t0 = tr.time_s.front();
    const auto zero = naoArmPoints(JointVector::Zero());
    std::string d = "{\"t0\":" + formatNumber(t0) + ",\"dims\":[";
    const Vec3 elbow = zero[0].elbow - zero[0].shoulder, hand = zero[0].hand - zero[0].wrist;
    const double fore = (zero[0].wrist - zero[0].elbow).norm();
    for (double v : {zero[0].shoulder.x(), zero[0].shoulder.y(), zero[0].shoulder.z(), elbow.x(), elbow.y(),
                     elbow.z(), fore, hand.x(), hand.y(), hand.z()})
        d += formatNumber(v) + ",";
    d.back() = ']';
    d += ",\"dt\":[";
    long long prev_ms = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const long long ms = std::llround((tr.time_s[i] - t0) * 1000.0);
        appendNumber(d, ms - prev_ms);
        d += ',';
        prev_ms = ms;
    }
    d.back() = ']';
    d += ",\"q\":[";
    for (std::size_t i = 0; i < n; ++i)
        for (float v : tr.q_rad[i]) {
            appendNumber(d, std::llround(v / kPi * kQuantum));
            d += ',';
        }
    d.back() = ']';
    d += "}";
    return d;
}

}  // namespace

std::string motionViewSection(const MotionTrack& tr) {
    if (tr.time_s.empty()) return {};
    const std::vector<double> err = frameErrors(tr);
    const std::size_t worst =
        static_cast<std::size_t>(std::max_element(err.begin(), err.end()) - err.begin());
    std::string o = "<section id=\"motion\">\n<h2>Motion</h2>\n";
    appendFigures(o, tr, worst, err[worst]);
    appendErrorStrip(o, tr, err, worst);
    o += "<script type=\"application/json\" id=\"mv-data\">" + trackJson(tr) + "</script>\n";
    o += "<script>//<![CDATA[\n";
    o += kMotionScript;
    o += "//]]></script>\n</section>\n";
    return o;
}

}  // namespace obc::plot
