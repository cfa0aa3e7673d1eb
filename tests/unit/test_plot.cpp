// Tests of src/plot: the joint plots, the weight heat map and the HTML report, read back with a
// strict XML parser (and python3's, where there is one) and checked against the data.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/joints.hpp"
#include "obc/limits.hpp"
#include "obc/numbers.hpp"
#include "obc/plot.hpp"
#include "plot/decimate.hpp"
#include "plot/format.hpp"
#include "plot/joint_plot.hpp"

namespace fs = std::filesystem;
using obc::plot::kDegPerRad;

namespace {

// ---------------------------------------------------------------------------------------------
// A small strict XML parser: elements, attributes, character data, comments, CDATA, processing
// instructions and a DOCTYPE without internal subset. It rejects anything not well-formed:
// mismatched or unclosed tags, unquoted or repeated attributes, '<' in attribute values, bare
// '&', unknown entities, text after the root element and invalid UTF-8.

struct Node {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attrs;
    std::vector<std::unique_ptr<Node>> children;
    std::string text;  // this element's own character data, entities decoded

    const std::string* attr(const std::string& n) const {
        for (const auto& a : attrs)
            if (a.first == n) return &a.second;
        return nullptr;
    }
    std::string attrOr(const std::string& n, const std::string& dflt = "") const {
        const std::string* a = attr(n);
        return a ? *a : dflt;
    }
    bool hasClass(const std::string& c) const {
        std::istringstream in(attrOr("class"));
        std::string w;
        while (in >> w)
            if (w == c) return true;
        return false;
    }
    std::string allText() const {
        std::string s = text;
        for (const auto& c : children) s += c->allText();
        return s;
    }
};

void findAll(const Node& n, const std::function<bool(const Node&)>& pred,
             std::vector<const Node*>& out) {
    if (pred(n)) out.push_back(&n);
    for (const auto& c : n.children) findAll(*c, pred, out);
}
std::vector<const Node*> findAll(const Node& n, const std::function<bool(const Node&)>& pred) {
    std::vector<const Node*> out;
    findAll(n, pred, out);
    return out;
}
std::vector<const Node*> byName(const Node& n, const std::string& name) {
    return findAll(n, [&](const Node& e) { return e.name == name; });
}
std::vector<const Node*> byClass(const Node& n, const std::string& cls) {
    return findAll(n, [&](const Node& e) { return e.hasClass(cls); });
}

bool validUtf8(const std::string& s) {
    std::size_t i = 0;
    while (i < s.size()) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        std::size_t n = c < 0x80         ? 1
                        : (c >> 5) == 6  ? 2
                        : (c >> 4) == 14 ? 3
                        : (c >> 3) == 30 ? 4
                                         : 0;
        if (n == 0 || i + n > s.size()) return false;
        if (n > 1 && c < 0xC2) return false;
        for (std::size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
        i += n;
    }
    return true;
}

class XmlParser {
  public:
    explicit XmlParser(const std::string& s) : s_(s) {}

    std::unique_ptr<Node> parse() {
        if (!validUtf8(s_)) fail("not valid UTF-8");
        misc();
        if (starts("<!DOCTYPE")) {
            std::size_t e = s_.find('>', i_);
            if (e == std::string::npos) fail("unterminated DOCTYPE");
            if (s_.substr(i_, e - i_).find('[') != std::string::npos)
                fail("DTD subsets are not supported");
            i_ = e + 1;
            misc();
        }
        if (!starts("<")) fail("expected the root element");
        auto root = element();
        misc();
        if (i_ != s_.size()) fail("content after the root element");
        return root;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("XML not well-formed at byte " + std::to_string(i_) + ": " + what +
                                 " near '" + s_.substr(i_, 40) + "'");
    }
    bool starts(const char* t) const { return s_.compare(i_, std::strlen(t), t) == 0; }
    static bool isWs(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
    bool ws() {
        std::size_t b = i_;
        while (i_ < s_.size() && isWs(s_[i_])) ++i_;
        return i_ > b;
    }
    void misc() {
        for (;;) {
            ws();
            if (starts("<!--"))
                comment();
            else if (starts("<?"))
                pi();
            else
                return;
        }
    }
    void comment() {
        std::size_t e = s_.find("-->", i_ + 4);
        if (e == std::string::npos) fail("unterminated comment");
        if (s_.substr(i_ + 4, e - i_ - 4).find("--") != std::string::npos)
            fail("'--' inside a comment");
        i_ = e + 3;
    }
    void pi() {
        std::size_t e = s_.find("?>", i_ + 2);
        if (e == std::string::npos) fail("unterminated processing instruction");
        i_ = e + 2;
    }
    static bool nameStart(char c) {
        return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':';
    }
    static bool nameChar(char c) {
        return nameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
    }
    std::string name() {
        if (i_ >= s_.size() || !nameStart(s_[i_])) fail("expected a name");
        std::size_t b = i_;
        while (i_ < s_.size() && nameChar(s_[i_])) ++i_;
        return s_.substr(b, i_ - b);
    }
    std::string decode(const std::string& raw) {
        std::string out;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            char c = raw[k];
            if (c == '<') fail("'<' in character data or attribute value");
            if (c != '&') {
                out += c;
                continue;
            }
            std::size_t e = raw.find(';', k);
            if (e == std::string::npos) fail("bare '&'");
            std::string ent = raw.substr(k + 1, e - k - 1);
            if (ent == "amp")
                out += '&';
            else if (ent == "lt")
                out += '<';
            else if (ent == "gt")
                out += '>';
            else if (ent == "quot")
                out += '"';
            else if (ent == "apos")
                out += '\'';
            else if (ent.size() > 1 && ent[0] == '#') {
                unsigned long cp = 0;
                try {
                    cp = ent[1] == 'x' ? std::stoul(ent.substr(2), nullptr, 16)
                                       : std::stoul(ent.substr(1));
                } catch (...) {
                    fail("bad character reference &" + ent + ";");
                }
                if (cp == 0 || cp > 0x10FFFF || (cp < 0x20 && cp != 9 && cp != 10 && cp != 13))
                    fail("character reference to a character XML does not allow");
                if (cp < 0x80) {
                    out += static_cast<char>(cp);
                } else if (cp < 0x800) {
                    out += static_cast<char>(0xC0 | (cp >> 6));
                    out += static_cast<char>(0x80 | (cp & 0x3F));
                } else if (cp < 0x10000) {
                    out += static_cast<char>(0xE0 | (cp >> 12));
                    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                    out += static_cast<char>(0x80 | (cp & 0x3F));
                } else {
                    out += static_cast<char>(0xF0 | (cp >> 18));
                    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
                    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                    out += static_cast<char>(0x80 | (cp & 0x3F));
                }
            } else {
                fail("unknown entity &" + ent + ";");
            }
            k = e;
        }
        return out;
    }
    std::unique_ptr<Node> element() {
        auto node = std::make_unique<Node>();
        ++i_;  // '<'
        node->name = name();
        for (;;) {
            bool had_ws = ws();
            if (i_ >= s_.size()) fail("unterminated start tag");
            if (starts("/>")) {
                i_ += 2;
                return node;
            }
            if (s_[i_] == '>') {
                ++i_;
                break;
            }
            if (!had_ws) fail("attributes must be separated by white space");
            std::string an = name();
            ws();
            if (i_ >= s_.size() || s_[i_] != '=') fail("expected '=' after attribute " + an);
            ++i_;
            ws();
            if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\''))
                fail("attribute value not quoted");
            char q = s_[i_++];
            std::size_t e = s_.find(q, i_);
            if (e == std::string::npos) fail("unterminated attribute value");
            std::string value = decode(s_.substr(i_, e - i_));
            i_ = e + 1;
            if (node->attr(an)) fail("repeated attribute " + an);
            node->attrs.emplace_back(an, value);
        }
        for (;;) {
            if (i_ >= s_.size()) fail("element <" + node->name + "> is not closed");
            if (starts("</")) {
                i_ += 2;
                std::string n = name();
                if (n != node->name) fail("</" + n + "> closes <" + node->name + ">");
                ws();
                if (i_ >= s_.size() || s_[i_] != '>') fail("expected '>'");
                ++i_;
                return node;
            }
            if (starts("<!--")) {
                comment();
            } else if (starts("<![CDATA[")) {
                std::size_t e = s_.find("]]>", i_);
                if (e == std::string::npos) fail("unterminated CDATA");
                node->text += s_.substr(i_ + 9, e - i_ - 9);
                i_ = e + 3;
            } else if (starts("<?")) {
                pi();
            } else if (s_[i_] == '<') {
                node->children.push_back(element());
            } else {
                std::size_t e = s_.find('<', i_);
                if (e == std::string::npos) e = s_.size();
                std::string raw = s_.substr(i_, e - i_);
                if (raw.find("]]>") != std::string::npos) fail("']]>' in character data");
                node->text += decode(raw);
                i_ = e;
            }
        }
    }

    const std::string& s_;
    std::size_t i_ = 0;
};

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    REQUIRE(out.good());
}

std::unique_ptr<Node> parseXmlFile(const fs::path& p) {
    std::string text = readFile(p);
    try {
        return XmlParser(text).parse();
    } catch (const std::exception& e) {
        FAIL(p.string() << ": " << e.what());
    }
    return nullptr;
}

// Cross-check with python3's expat where python3 is installed.
void pythonParses(const std::vector<fs::path>& files) {
    const char* py = "/usr/bin/python3";
    if (::access(py, X_OK) != 0) {
        WARN("python3 not found: the XML check relies on the parser of this test only");
        return;
    }
    std::string cmd =
        std::string(py) +
        " -c 'import sys, xml.etree.ElementTree as E\nfor f in sys.argv[1:]: E.parse(f)'";
    for (const auto& f : files) cmd += " '" + f.string() + "'";
    INFO(cmd);
    CHECK(std::system(cmd.c_str()) == 0);
}

std::vector<double> numbers(const std::string& list) {
    std::vector<double> out;
    std::string tok;
    for (char c : list + " ") {
        if (c == ',' || c == ' ') {
            if (!tok.empty()) out.push_back(std::stod(tok));
            tok.clear();
        } else {
            tok += c;
        }
    }
    return out;
}

double attrNum(const Node& n, const std::string& a) {
    const std::string* v = n.attr(a);
    REQUIRE(v != nullptr);
    return std::stod(*v);
}

// ---------------------------------------------------------------------------------------------
// Synthetic result folders.

struct TempDir {
    fs::path path;
    TempDir() {
        std::string tmpl = (fs::temp_directory_path() / "obc-plot-test-XXXXXX").string();
        REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
        path = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

constexpr int kCurves = obc::plot::kNumCurves;

// The known angle of joint j, curve c at elapsed time e [rad].
double angle(int j, int c, double e) {
    const auto& lim = obc::naoArmLimits()[static_cast<std::size_t>(j)];
    double mid = 0.5 * (lim.min_rad + lim.max_rad), amp = 0.7 * (lim.max_rad - lim.min_rad);
    double h = mid + amp * std::sin(0.9 * e + j);
    int k = e <= 5.0 ? 0 : static_cast<int>(std::ceil(e / 5.0)) - 1;
    switch (c) {
        case 0:
            return h;
        case 1:
            return h + 0.05 * std::cos(k + j);
        case 2:
            return 0.9 * h + 0.1 * mid;
        default:
            return std::clamp(0.9 * h + 0.1 * mid, lim.min_rad, lim.max_rad);
    }
}

struct Synthetic {
    std::vector<double> times;
    double first_time = 0.0;
};

// Writes trajectory.csv, weights.csv and report.json: `rows` samples from `t0` every `dt`
// seconds, with an optional hole of `hole_s` seconds after row `hole_after`.
Synthetic writeResult(const fs::path& dir, int rows, double t0, double dt, int hole_after = -1,
                      double hole_s = 0.0, const std::vector<std::string>& warnings = {},
                      const std::string& input_path = "capture.csv") {
    Synthetic syn;
    syn.first_time = t0;
    std::string csv = "time";
    for (auto jn : obc::kArmJointNames)
        for (auto cn : obc::plot::kCurveNames) csv += "," + std::string(jn) + "_" + std::string(cn);
    csv += '\n';
    for (int i = 0; i < rows; ++i) {
        double t = t0 + i * dt + (hole_after >= 0 && i > hole_after ? hole_s : 0.0);
        syn.times.push_back(t);
        csv += obc::formatNumber(t);
        for (int j = 0; j < 8; ++j)
            for (int c = 0; c < kCurves; ++c) {
                csv += ',';
                obc::appendNumber(csv, angle(j, c, t - t0));
            }
        csv += '\n';
    }
    writeFile(dir / "trajectory.csv", csv);

    const double dur = syn.times.back() - t0;
    const int windows = std::max(1, static_cast<int>(std::ceil(dur / 5.0)));
    std::string w =
        "window,start,end,samples,partial,joint,alpha_1,alpha_2,alpha_3,alpha_4,alpha_5,cost,rms_"
        "error,condition,rank,status\n";
    nlohmann::json jw = nlohmann::json::array();
    for (int k = 0; k < windows; ++k) {
        nlohmann::json win = {{"index", k},
                              {"start_s", 5.0 * k},
                              {"end_s", 5.0 * (k + 1)},
                              {"samples", 50},
                              {"partial", k == windows - 1},
                              {"status", "solved"},
                              {"condition", 100.0},
                              {"rank", 5}};
        win["joints"] = nlohmann::json::array();
        for (int j = 0; j < 8; ++j) {
            std::vector<double> a;
            w += std::to_string(k) + "," + obc::formatNumber(5.0 * k) + "," +
                 obc::formatNumber(5.0 * (k + 1)) + ",50," + (k == windows - 1 ? "1" : "0") + "," +
                 std::string(obc::kArmJointNames[j]);
            for (int p = 0; p < 5; ++p) {
                a.push_back(0.1 * (p + 1) * std::sin(k + j + p));
                w += "," + obc::formatNumber(a.back());
            }
            w += ",0.5,0.01,100,5," + std::string(k % 2 ? "truncated" : "solved") + "\n";
            win["joints"].push_back({{"name", obc::kArmJointNames[j]},
                                     {"alpha", a},
                                     {"cost", 0.5},
                                     {"composed_rms_rad", 0.01}});
        }
        jw.push_back(win);
    }
    writeFile(dir / "weights.csv", w);

    nlohmann::json joints = nlohmann::json::array();
    for (int j = 0; j < 8; ++j) {
        const auto& lim = obc::naoArmLimits()[static_cast<std::size_t>(j)];
        joints.push_back(
            {{"name", lim.name},
             {"min_rad", lim.min_rad},
             {"max_rad", lim.max_rad},
             {"max_speed_rad_s", lim.max_speed_noload_rad_s},
             {"cost", 1.25},
             {"composed", {{"rms_rad", 0.1}, {"max_rad", 0.2}}},
             {"regulated", {{"rms_rad", 0.05}, {"max_rad", 0.1}}},
             {"command", {{"rms_rad", 0.05}, {"max_rad", 0.1}}},
             {"boundary_jump_rad", {{"composed", 0.3}, {"regulated", 0.02}, {"command", 0.02}}},
             {"clipped", 7},
             {"speed_limited", 2}});
    }
    nlohmann::json report = {{"obc", {{"version", "0.1.0"}}},
                             {"input",
                              {{"path", input_path},
                               {"format", "skeleton-csv"},
                               {"detected_by", "extension"},
                               {"axes", "canonical"},
                               {"units", "m"},
                               {"body", ""},
                               {"frames_read", rows},
                               {"frames_used", rows},
                               {"first_time_s", t0},
                               {"last_time_s", syn.times.back()},
                               {"duration_s", dur},
                               {"rate_hz", 1.0 / dt},
                               {"frames_dropped", {{"missing joint", 2}}},
                               {"frames_repaired", nlohmann::json::object()},
                               {"windows", windows},
                               {"empty_windows", 0}}},
                             {"settings",
                              {{"window_s", 5},
                               {"time_base", "absolute"},
                               {"frequencies_rad_s", {0.25, 0.5, 1, 2, 4}},
                               {"kp", 0.15},
                               {"ki", 1e-5},
                               {"speed_limit", "noload"},
                               {"mirror", false},
                               {"lead_in_s", 1},
                               {"gaps", "interpolate"},
                               {"max_condition", 1e12}}},
                             {"joints", joints},
                             {"windows", jw},
                             {"empty_windows", nlohmann::json::array()},
                             {"warnings", warnings}};
    writeFile(dir / "report.json", report.dump());
    return syn;
}

std::vector<fs::path> outputFiles(const fs::path& dir) {
    std::vector<fs::path> files;
    for (auto jn : obc::kArmJointNames) files.push_back(dir / "plots" / (std::string(jn) + ".svg"));
    files.push_back(dir / "report.html");
    return files;
}

// The inverse of jointSvg's axis transform, read from the SVG itself.
struct Axes {
    double ax, ay, aw, ah, t_min, t_max, t_off, y_min, y_max;
    explicit Axes(const Node& svg) {
        auto areas = byClass(svg, "plot-area");
        REQUIRE(areas.size() == 1);
        ax = attrNum(*areas[0], "x");
        ay = attrNum(*areas[0], "y");
        aw = attrNum(*areas[0], "width");
        ah = attrNum(*areas[0], "height");
        t_min = attrNum(svg, "data-t-min");
        t_max = attrNum(svg, "data-t-max");
        t_off = attrNum(svg, "data-t-offset");
        y_min = attrNum(svg, "data-y-min-deg");
        y_max = attrNum(svg, "data-y-max-deg");
    }
    double time(double x) const { return t_off + t_min + (x - ax) / aw * (t_max - t_min); }
    double degrees(double y) const { return y_max - (y - ay) / ah * (y_max - y_min); }
    // What 2-decimal rounding of a pixel coordinate can do.
    double timeTol() const { return 0.0051 / aw * (t_max - t_min) + 1e-9 * std::fabs(t_off); }
    double degTol() const { return 0.0051 / ah * (y_max - y_min); }
};

// The polylines of one curve.
std::vector<const Node*> curveLines(const Node& svg, const std::string& curve) {
    auto groups = findAll(svg, [&](const Node& n) { return n.attrOr("data-curve") == curve; });
    REQUIRE(groups.size() == 1);
    return byName(*groups[0], "polyline");
}

bool isOneTwoFive(double step) {
    double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    return std::fabs(m - 1) < 1e-6 || std::fabs(m - 2) < 1e-6 || std::fabs(m - 5) < 1e-6;
}

void checkTicks(const Node& svg, const std::string& axis) {
    auto labels =
        findAll(svg, [&](const Node& n) { return n.hasClass("tick-label") && n.hasClass(axis); });
    REQUIRE(labels.size() >= 3);
    std::vector<double> v;
    for (const Node* l : labels) v.push_back(std::stod(l->allText()));
    double step = v[1] - v[0];
    CHECK(step > 0);
    CHECK(isOneTwoFive(step));
    for (std::size_t i = 1; i < v.size(); ++i) CHECK(v[i] - v[i - 1] == Approx(step));
}

}  // namespace

// -------------------------------------------------------------------------------------------------

TEST_CASE("plot: joint SVGs are well-formed, labelled and plot every sample of a short run",
          "[plot]") {
    TempDir dir;
    Synthetic syn = writeResult(dir.path, 121, 100.0, 0.1);
    obc::PlotResult res = obc::writePlots(dir.path.string());
    // the eight joints, the limb-direction error (from trajectory.csv: there is no
    // limb_error.csv) and report.html
    CHECK(res.files.size() == 10);
    INFO("notes: " << res.notes.size());
    CHECK(res.notes.empty());
    pythonParses(outputFiles(dir.path));
    for (const auto& entry : fs::directory_iterator(dir.path / "plots"))
        CHECK(entry.path().filename().string().find("obc-tmp") == std::string::npos);

    for (int j = 0; j < 8; ++j) {
        const std::string jn(obc::kArmJointNames[static_cast<std::size_t>(j)]);
        INFO("joint " << jn);
        auto svg = parseXmlFile(dir.path / "plots" / (jn + ".svg"));
        REQUIRE(svg->name == "svg");
        CHECK(svg->attrOr("xmlns") == "http://www.w3.org/2000/svg");
        CHECK(svg->attrOr("data-joint") == jn);
        Axes axes(*svg);

        // Four curves, every sample, coordinates that map back to the data.
        for (int c = 0; c < kCurves; ++c) {
            const std::string cn(obc::plot::kCurveNames[static_cast<std::size_t>(c)]);
            INFO("curve " << cn);
            auto lines = curveLines(*svg, cn);
            REQUIRE(lines.size() == 1);
            std::vector<double> xy = numbers(lines[0]->attrOr("points"));
            REQUIRE(xy.size() == 2 * syn.times.size());
            for (std::size_t i = 0; i < syn.times.size(); ++i) {
                double t = axes.time(xy[2 * i]);
                double deg = axes.degrees(xy[2 * i + 1]);
                CHECK(t == Approx(syn.times[i]).margin(axes.timeTol()));
                CHECK(deg == Approx(angle(j, c, syn.times[i] - syn.first_time) * kDegPerRad)
                                 .margin(axes.degTol()));
            }
        }

        // Legend, axis labels with units.
        auto legend = byClass(*svg, "legend");
        REQUIRE(legend.size() == 1);
        std::string lt = legend[0]->allText();
        for (const char* label : {"human", "composed", "PI regulated", "command",
                                  "outside NAO limits", "window boundary"})
            CHECK(lt.find(label) != std::string::npos);
        std::vector<std::string> axis_labels;
        for (const Node* n : byClass(*svg, "axis-label")) axis_labels.push_back(n->allText());
        CHECK(std::count(axis_labels.begin(), axis_labels.end(), "time [s]") == 1);
        CHECK(std::count(axis_labels.begin(), axis_labels.end(), "angle [deg]") == 1);
        checkTicks(*svg, "x");
        checkTicks(*svg, "y");

        // Limit bands: above the maximum and below the minimum, bounded by the limits.
        const auto& lim = obc::naoArmLimits()[static_cast<std::size_t>(j)];
        auto bands = byClass(*svg, "limit-band");
        REQUIRE(bands.size() == 2);
        for (const Node* b : bands) {
            CHECK(attrNum(*b, "height") > 0.0);
            if (b->attrOr("data-limit") == "max") {
                double y = attrNum(*b, "y") + attrNum(*b, "height");
                CHECK(axes.degrees(y) == Approx(lim.max_rad * kDegPerRad).margin(axes.degTol()));
                CHECK(attrNum(*b, "y") == Approx(axes.ay));
            } else {
                CHECK(b->attrOr("data-limit") == "min");
                CHECK(axes.degrees(attrNum(*b, "y")) ==
                      Approx(lim.min_rad * kDegPerRad).margin(axes.degTol()));
            }
        }

        // Window boundaries at elapsed 0, 5 and 10 s (15 s lies beyond the last sample at 12 s).
        auto bounds = byClass(*svg, "window-boundary");
        REQUIRE(bounds.size() == 3);
        for (std::size_t k = 0; k < bounds.size(); ++k)
            CHECK(axes.time(attrNum(*bounds[k], "x1")) ==
                  Approx(100.0 + 5.0 * static_cast<double>(k)).margin(axes.timeTol()));
    }
}

TEST_CASE("plot: report.html is self-contained, well-formed and has every part", "[plot]") {
    TempDir dir;
    const std::vector<std::string> warnings = {
        "LShoulderRoll: human angle <beyond> the limit & \"clipped\"", "control \x01 character"};
    writeResult(dir.path, 121, 0.0, 0.1, -1, 0.0, warnings, "/captures/a <b> & 'c'.csv");
    obc::writePlots(dir.path.string());
    const std::string text = readFile(dir.path / "report.html");
    auto html = parseXmlFile(dir.path / "report.html");
    REQUIRE(html->name == "html");

    // No network, no external scripts, fonts or images: the motion view's two inline scripts
    // (its data and its player) are the only ones.
    std::size_t scripts = 0;
    for (std::size_t at = text.find("<script"); at != std::string::npos; at = text.find("<script", at + 1))
        ++scripts;
    CHECK(scripts == 2);
    CHECK(text.find("<script type=\"application/json\" id=\"mv-data\">") != std::string::npos);
    CHECK(text.find("@import") == std::string::npos);
    CHECK(text.find("url(http") == std::string::npos);
    for (const Node* n : findAll(*html, [](const Node&) { return true; })) {
        CHECK(n->attr("src") == nullptr);
        if (const std::string* href = n->attr("href")) {
            INFO("href " << *href);
            CHECK((href->rfind("#", 0) == 0 || href->rfind("plots/", 0) == 0));
        }
    }
    std::size_t pos = 0;
    while ((pos = text.find("http", pos)) != std::string::npos) {
        std::string uri = text.substr(pos, text.find('"', pos) - pos);
        CHECK((uri == "http://www.w3.org/2000/svg" || uri == "http://www.w3.org/1999/xhtml"));
        pos += 4;
    }

    // Summary, with the path escaped and read back intact.
    auto title = byName(*html, "title");
    REQUIRE(!title.empty());
    CHECK(title[0]->allText().find("a <b> & 'c'.csv") != std::string::npos);
    auto sections = byName(*html, "section");
    std::vector<std::string> ids;
    for (const Node* s : sections) ids.push_back(s->attrOr("id"));
    CHECK(ids == std::vector<std::string>{"summary", "errors", "motion", "limb-error", "plots", "weights", "warnings"});
    std::string summary = sections[0]->allText();
    for (const char* s :
         {"/captures/a <b> & 'c'.csv", "skeleton-csv", "12.00 s", "3", "Window", "5 s",
          "0.25, 0.5, 1, 2, 4 rad/s", "0.15", "1e-05", "noload", "interpolate", "missing joint 2"})
        CHECK(summary.find(s) != std::string::npos);

    // The error table: one row per joint, in degrees.
    auto tables = findAll(*sections[1], [](const Node& n) { return n.name == "table"; });
    REQUIRE(tables.size() == 1);
    auto rows = byName(*tables[0], "tr");
    REQUIRE(rows.size() == 2 + 8);
    for (int j = 0; j < 8; ++j) {
        auto cells = findAll(*rows[static_cast<std::size_t>(2 + j)],
                             [](const Node& n) { return n.name == "td" || n.name == "th"; });
        REQUIRE(cells.size() == 2 + 9 + 3);
        CHECK(cells[0]->allText() == obc::kArmJointNames[static_cast<std::size_t>(j)]);
        CHECK(cells[2]->allText() == "5.73");   // composed RMS 0.1 rad
        CHECK(cells[3]->allText() == "11.46");  // composed max 0.2 rad
        CHECK(cells[4]->allText() == "17.19");  // composed boundary jump 0.3 rad
        CHECK(cells[10]->allText() == "1.15");  // command jump 0.02 rad
        CHECK(cells[11]->allText() == "1.25");
        CHECK(cells[12]->allText() == "7");
        CHECK(cells[13]->allText() == "2");
    }

    // The eight plots inline, and the weight heat map with its numbers.
    auto plots = byClass(*html, "obc-plot");
    CHECK(plots.size() == 9);  // and the limb-direction error's
    auto heat = byClass(*html, "obc-weights");
    REQUIRE(heat.size() == 1);
    CHECK(heat[0]->attrOr("data-windows") == "3");
    CHECK(heat[0]->attrOr("data-primitives") == "5");
    auto weight_tables = byClass(*html, "weights");
    REQUIRE(weight_tables.size() == 1);
    CHECK(byName(*weight_tables[0], "tr").size() == 1 + 3 * 8);

    // Warnings, escaped and read back; a character XML does not allow replaced.
    auto items = findAll(*sections[6], [](const Node& n) { return n.name == "li"; });
    REQUIRE(items.size() == 2);
    CHECK(items[0]->allText() == warnings[0]);
    CHECK(items[1]->allText() == "control \xEF\xBF\xBD character");
}

TEST_CASE("plot: output is byte-identical for identical input", "[plot]") {
    TempDir a, b;
    writeResult(a.path, 300, 3.25, 1.0 / 30.0);
    writeResult(b.path, 300, 3.25, 1.0 / 30.0);
    obc::writePlots(a.path.string());
    obc::writePlots(b.path.string());
    obc::writePlots(b.path.string());  // again over its own output
    for (const auto& rel : outputFiles(fs::path()))
        CHECK(readFile(a.path / rel) == readFile(b.path / rel));
}

TEST_CASE("plot: a long run is thinned to a bounded size and keeps the envelope", "[plot]") {
    TempDir dir;
    // 40,000 samples at 50 Hz with two one-sample spikes in LShoulderPitch_human.
    const int rows = 40000;
    std::string csv = "time";
    for (auto jn : obc::kArmJointNames)
        for (auto cn : obc::plot::kCurveNames) csv += "," + std::string(jn) + "_" + std::string(cn);
    csv += '\n';
    for (int i = 0; i < rows; ++i) {
        double t = i * 0.02;
        csv += obc::formatFixed(t, 2);
        for (int s = 0; s < 32; ++s) {
            double v = 0.4 * std::sin(0.05 * t + s) + 0.05 * std::sin(7.0 * t);
            if (s == 0 && i == 12345) v = 1.5;
            if (s == 0 && i == 30001) v = -1.7;
            csv += ',' + obc::formatFixed(v, 4);
        }
        csv += '\n';
    }
    writeFile(dir.path / "trajectory.csv", csv);
    obc::PlotResult res = obc::writePlots(dir.path.string());  // no report.json, no weights.csv
    CHECK(!res.notes.empty());

    const fs::path svg_path = dir.path / "plots" / "LShoulderPitch.svg";
    CHECK(fs::file_size(svg_path) < 250000);
    auto svg = parseXmlFile(svg_path);
    Axes axes(*svg);
    auto lines = curveLines(*svg, "human");
    REQUIRE(lines.size() == 1);
    std::vector<double> xy = numbers(lines[0]->attrOr("points"));
    const int buckets = obc::plot::plotAreaWidth(obc::PlotOptions{});
    CHECK(xy.size() / 2 <= static_cast<std::size_t>(4 * buckets));
    CHECK(xy.size() / 2 > static_cast<std::size_t>(buckets));
    double lo = INFINITY, hi = -INFINITY, last_x = -INFINITY;
    for (std::size_t i = 0; i < xy.size(); i += 2) {
        CHECK(xy[i] >= last_x);
        last_x = xy[i];
        lo = std::min(lo, axes.degrees(xy[i + 1]));
        hi = std::max(hi, axes.degrees(xy[i + 1]));
    }
    CHECK(hi == Approx(1.5 * kDegPerRad).margin(axes.degTol()));
    CHECK(lo == Approx(-1.7 * kDegPerRad).margin(axes.degTol()));
    CHECK(axes.time(xy.front()) == Approx(0.0).margin(axes.timeTol()));
    CHECK(axes.time(xy[xy.size() - 2]) == Approx((rows - 1) * 0.02).margin(axes.timeTol()));
    CHECK(svg->allText().find("thinned") != std::string::npos);
}

TEST_CASE("plot: huge timestamps plot against an offset, holes break the lines", "[plot]") {
    TempDir dir;
    // 1.7e9 s timestamps; 60 samples, a 20 s hole, 60 more.
    Synthetic syn = writeResult(dir.path, 120, 1.7e9, 0.1, 59, 20.0);
    nlohmann::json report = nlohmann::json::parse(readFile(dir.path / "report.json"));
    report["empty_windows"] = {{{"first", 2}, {"last", 4}, {"start_s", 10.0}, {"end_s", 25.0}}};
    writeFile(dir.path / "report.json", report.dump());
    obc::writePlots(dir.path.string());
    auto svg = parseXmlFile(dir.path / "plots" / "RElbowRoll.svg");
    Axes axes(*svg);
    CHECK(axes.t_off == 1.7e9);
    bool offset_label = false;
    for (const Node* n : byClass(*svg, "axis-label"))
        if (n->allText() == "time [s] after 1700000000") offset_label = true;
    CHECK(offset_label);
    auto lines = curveLines(*svg, "human");
    REQUIRE(lines.size() == 2);
    std::vector<double> first = numbers(lines[0]->attrOr("points")),
                        second = numbers(lines[1]->attrOr("points"));
    CHECK(first.size() == 120);
    CHECK(second.size() == 120);
    CHECK(axes.time(second[0]) == Approx(syn.times[60]).margin(axes.timeTol()));
    CHECK(byClass(*svg, "empty-window").size() == 1);
    CHECK(byClass(*svg, "legend")[0]->allText().find("no data") != std::string::npos);
}

TEST_CASE("plot: missing and null fields fall back and say so", "[plot]") {
    TempDir dir;
    writeResult(dir.path, 50, 0.0, 0.1);
    SECTION("fields null or of the wrong type") {
        writeFile(
            dir.path / "report.json",
            R"({"obc": null, "input": null, "settings": {"window_s": null, "frequencies_rad_s": "x"},
                      "joints": [{"name": "LShoulderPitch", "min_rad": "low", "composed": 3}, 7, null],
                      "windows": [{"start_s": null}, 5], "empty_windows": {"a": 1}, "warnings": [1, "w", null]})");
        obc::PlotResult res = obc::writePlots(dir.path.string());
        CHECK(!res.notes.empty());
        for (const auto& f : outputFiles(dir.path)) parseXmlFile(f);
        std::string html = readFile(dir.path / "report.html");
        CHECK(html.find("no &#39;input&#39; section") != std::string::npos);
        CHECK(html.find("built-in NAO table") != std::string::npos);
    }
    SECTION("no report.json: the built-in limits") {
        fs::remove(dir.path / "report.json");
        obc::PlotResult res = obc::writePlots(dir.path.string());
        bool said = false;
        for (const auto& n : res.notes)
            said = said || n.find("report.json was not found") != std::string::npos;
        CHECK(said);
        auto svg = parseXmlFile(dir.path / "plots" / "LElbowRoll.svg");
        CHECK(byClass(*svg, "limit-band").size() == 2);
        auto html = parseXmlFile(dir.path / "report.html");
        CHECK(byClass(*html, "obc-weights").size() == 1);  // from weights.csv
    }
    SECTION("no weights.csv: the weights of report.json") {
        fs::remove(dir.path / "weights.csv");
        obc::writePlots(dir.path.string());
        auto html = parseXmlFile(dir.path / "report.html");
        auto heat = byClass(*html, "obc-weights");
        REQUIRE(heat.size() == 1);
        CHECK(heat[0]->attrOr("data-windows") == "1");
    }
    SECTION("columns missing from trajectory.csv") {
        std::string csv =
            "time,LShoulderPitch_human,LShoulderPitch_command\n0,0.1,0.2\n1,0.3,0.4\n";
        writeFile(dir.path / "trajectory.csv", csv);
        obc::PlotResult res = obc::writePlots(dir.path.string());
        CHECK(!res.notes.empty());
        auto svg = parseXmlFile(dir.path / "plots" / "LShoulderPitch.svg");
        CHECK(curveLines(*svg, "human").size() == 1);
        CHECK(findAll(*svg, [](const Node& n) {
                  return n.attrOr("data-curve") == "composed";
              }).empty());
        auto other = parseXmlFile(dir.path / "plots" / "RElbowYaw.svg");
        CHECK(byName(*other, "polyline").empty());
    }
}

TEST_CASE("plot: unusable result files and outputs give the documented errors", "[plot]") {
    TempDir dir;
    writeResult(dir.path, 30, 0.0, 0.1);
    auto code = [&]() {
        try {
            obc::writePlots(dir.path.string());
        } catch (const obc::Error& e) {
            return e.code();
        }
        return obc::ExitCode::ok;
    };
    SECTION("no such folder") {
        CHECK_THROWS_MATCHES(obc::writePlots((dir.path / "nope").string()), obc::Error,
                             Catch::Predicate<obc::Error>([](const obc::Error& e) {
                                 return e.code() == obc::ExitCode::no_input;
                             }));
    }
    SECTION("no trajectory.csv") {
        fs::remove(dir.path / "trajectory.csv");
        CHECK(code() == obc::ExitCode::data);
    }
    SECTION("a value that is not a number") {
        std::string csv = readFile(dir.path / "trajectory.csv");
        std::size_t second_line = csv.find('\n', csv.find('\n') + 1) + 1;
        std::size_t comma = csv.find(',', second_line);
        csv.replace(comma + 1, 1, "x");
        writeFile(dir.path / "trajectory.csv", csv);
        try {
            obc::writePlots(dir.path.string());
            FAIL("no error");
        } catch (const obc::Error& e) {
            CHECK(e.code() == obc::ExitCode::data);
            CHECK(std::string(e.what()).find("trajectory.csv:3") != std::string::npos);
        }
    }
    SECTION("a short row") {
        writeFile(dir.path / "trajectory.csv", readFile(dir.path / "trajectory.csv") + "1,2,3\n");
        CHECK(code() == obc::ExitCode::data);
    }
    SECTION("no time column") {
        writeFile(dir.path / "trajectory.csv", "t,LShoulderPitch_human\n0,1\n");
        CHECK(code() == obc::ExitCode::data);
    }
    SECTION("malformed report.json") {
        writeFile(dir.path / "report.json", "{\"input\": {\"path\": \"x\"");
        CHECK(code() == obc::ExitCode::data);
    }
    SECTION("malformed weights.csv") {
        writeFile(dir.path / "weights.csv", "window,joint,alpha_1\nzero,LShoulderPitch,1\n");
        CHECK(code() == obc::ExitCode::data);
    }
    SECTION("plots is a file") {
        writeFile(dir.path / "plots", "not a folder");
        CHECK(code() == obc::ExitCode::cant_create);
        CHECK(!fs::exists(dir.path / "report.html"));
    }
    SECTION("report.html is a folder: nothing is half-written") {
        fs::create_directory(dir.path / "report.html");
        writeFile(dir.path / "report.html" / "keep", "x");
        CHECK(code() != obc::ExitCode::ok);
        CHECK(!fs::exists(dir.path / "plots" / "LShoulderPitch.svg"));
        for (const auto& e : fs::recursive_directory_iterator(dir.path))
            CHECK(e.path().filename().string().find("obc-tmp") == std::string::npos);
    }
}

TEST_CASE("plot: Decimator keeps every sample, then first/min/max/last per bucket", "[plot]") {
    using obc::plot::Decimator;
    using obc::plot::Point;
    SECTION("short: exact, with a break at NaN") {
        Decimator d(16, 2);
        for (int i = 0; i < 10; ++i) {
            double v[2] = {i * 1.0, i == 4 ? obc::plot::kNaN : -i * 1.0};
            d.add(i * 0.5, v);
        }
        CHECK(d.exact());
        auto a = d.points(0);
        REQUIRE(a.size() == 10);
        for (int i = 0; i < 10; ++i) {
            CHECK(a[static_cast<std::size_t>(i)].t == i * 0.5);
            CHECK(a[static_cast<std::size_t>(i)].v == i * 1.0);
        }
        auto b = d.points(1);
        REQUIRE(b.size() == 10);  // 9 samples and a break
        CHECK(std::isnan(b[4].t));
    }
    SECTION("long, length unknown in advance: buckets merge, the envelope stays") {
        Decimator d(50, 1);
        const int n = 100000;
        for (int i = 0; i < n; ++i) {
            double v = std::sin(i * 0.01) + (i == 77777 ? 5.0 : 0.0);
            d.add(i * 0.001, &v);
        }
        CHECK(!d.exact());
        auto p = d.points(0);
        CHECK(p.size() <= 4u * 50u);
        CHECK(p.front().t == 0.0);
        CHECK(p.back().t == (n - 1) * 0.001);
        double hi = -INFINITY, lo = INFINITY;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (i) CHECK(p[i].t >= p[i - 1].t);
            hi = std::max(hi, p[i].v);
            lo = std::min(lo, p[i].v);
        }
        CHECK(hi == std::sin(77777 * 0.01) + 5.0);
        CHECK(lo == Approx(-1.0).margin(1e-4));
    }
    SECTION("known range: one bucket per column, the last sample in the last bucket") {
        Decimator d(10, 1, std::make_pair(0.0, 1.0));
        for (int i = 0; i <= 1000; ++i) {
            double v = i;
            d.add(i * 0.001, &v);
        }
        auto p = d.points(0);
        CHECK(p.size() == 20);  // monotone: first and last of each bucket
        CHECK(p.back().v == 1000.0);
    }
}

TEST_CASE("plot: nice ticks, fixed numbers and XML escaping", "[plot]") {
    using namespace obc::plot;
    for (auto [lo, hi] : std::vector<std::pair<double, double>>{
             {0, 12}, {-134, 134}, {0.001, 0.0047}, {3.2e9, 3.2e9 + 7}, {5, 5}}) {
        Ticks t = niceTicks(lo, hi, 6);
        INFO(lo << " .. " << hi);
        CHECK(isOneTwoFive(t.step));
        REQUIRE(t.values.size() >= 2);
        CHECK(t.values.size() <= 13);
        CHECK(t.values.front() >= std::min(lo, hi) - 0.5 - t.step);
        CHECK(t.values.back() <= std::max(lo, hi) + 0.5 + t.step);
    }
    CHECK(niceTicks(-134, 134, 6).step == 50);
    CHECK(niceTicks(0, 12, 6).step == 2);
    CHECK(niceTicks(0, 1, 5).decimals == 1);
    CHECK(fixed(-0.001, 2) == "0.00");
    CHECK(fixed(12.345678, 2) == "12.35");
    CHECK(fixed(-3.5, 1) == "-3.5");
    CHECK(escapeXml("<a href=\"x\">&'</a>") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
    CHECK(escapeXml("caf\xC3\xA9 \xE2\x82\xAC") == "caf\xC3\xA9 \xE2\x82\xAC");
    CHECK(escapeXml("a\x01"
                    "b\xC0\xAF"
                    "c") ==
          "a\xEF\xBF\xBD"
          "b\xEF\xBF\xBD\xEF\xBF\xBD"
          "c");
    CHECK(escapeXml("\xED\xA0\x80") == "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
}
