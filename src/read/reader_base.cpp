// The readers' shared rules: frames, rate, options, message lists, numbers in fields, sniffing.
#include "reader_base.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "obc/numbers.hpp"

namespace obc::dataset {

void clearFrame(Frame& f) {
    f.time_s = 0.0;
    f.line = 0;
    for (auto& p : f.joints) p = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    f.present = 0;
    f.angles = JointVector::Zero();
}

double rateOrDefault(const ReaderOptions& o, double default_hz) {
    if (std::isfinite(o.rate_hz) && o.rate_hz > 0.0) return o.rate_hz;
    return default_hz;
}

std::string frameCountUnits(const char* counter, double rate_hz, const ReaderOptions& o) {
    return std::string("m; time = ") + counter + " / " + formatNumber(rate_hz) + " Hz" +
           (o.rate_hz > 0.0 ? " (--rate)" : " (default)");
}

void warnUnusedOptions(const ReaderOptions& o, ReaderInfo& info, bool uses_rate, bool uses_user,
                       bool uses_body, bool uses_hand_joint) {
    if (!uses_rate && o.rate_hz > 0.0)
        info.warnings.push_back("--rate ignored: " + info.format + " files carry timestamps");
    if (!uses_user && o.user >= 0)
        info.warnings.push_back("--user ignored: it applies to ros-tf-csv and rosbag only");
    if (o.topic != "/tf" && info.format != "rosbag")
        info.warnings.push_back("--topic ignored: it applies to rosbag only");
    if (!uses_body && !o.body.empty())
        info.warnings.push_back("--body ignored: " + info.format + " files hold one person");
    if (!o.joint_map.empty() && info.format != "bvh")
        info.warnings.push_back("--joint-map ignored: it applies to bvh only");
    if (!o.marker_map.empty() && info.format != "c3d")
        info.warnings.push_back("--marker-map ignored: it applies to c3d only");
    if (!uses_hand_joint && o.hand_joint)
        info.warnings.push_back("--hand-joint ignored: " + info.format +
                                " has no separate wrist and hand joints");
}

std::string joinList(const std::vector<std::string>& items, std::size_t max_items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i == max_items) {
            s += ", ...";
            break;
        }
        if (i > 0) s += ", ";
        s += items[i];
    }
    return s;
}

namespace {

/// parseReal() with `dropout` (NaN allowed), parseFiniteReal() without.
double parseRealField(std::string_view text, const std::string& file, std::int64_t line,
                      const std::string& quantity, bool dropout) {
    double v = 0.0;
    switch (parseDouble(text, v)) {
        case ParseStatus::ok:
            if (std::isinf(v) || (!dropout && std::isnan(v)))
                throwDataError(file, line, quantity, quoteForMessage(text),
                               dropout ? "must be a finite number (nan marks a dropout)"
                                       : "must be a finite number");
            return v;
        case ParseStatus::empty:
            throwDataError(file, line, quantity, "empty", "must be a number");
        case ParseStatus::out_of_range:
            throwDataError(file, line, quantity, quoteForMessage(text),
                           "is beyond the range of a double");
        case ParseStatus::not_a_number: break;
    }
    throwDataError(file, line, quantity, quoteForMessage(text), "must be a number");
}

}  // namespace

double parseReal(std::string_view text, const std::string& file, std::int64_t line,
                 const std::string& quantity) {
    return parseRealField(text, file, line, quantity, true);
}

double parseFiniteReal(std::string_view text, const std::string& file, std::int64_t line,
                       const std::string& quantity) {
    return parseRealField(text, file, line, quantity, false);
}

long long parseInteger(std::string_view text, const std::string& file, std::int64_t line,
                       const std::string& quantity) {
    long long v = 0;
    switch (parseInt(text, v)) {
        case ParseStatus::ok: return v;
        case ParseStatus::empty: throwDataError(file, line, quantity, "empty", "must be an integer");
        case ParseStatus::out_of_range:
            throwDataError(file, line, quantity, quoteForMessage(text),
                           "must fit a 64-bit signed integer");
        case ParseStatus::not_a_number: break;
    }
    throwDataError(file, line, quantity, quoteForMessage(text), "must be an integer");
}

double ticksToSeconds(long long ticks, long long per_second) {
    return static_cast<double>(ticks / per_second) +
           static_cast<double>(ticks % per_second) / static_cast<double>(per_second);
}

std::string_view stripBom(std::string_view head) {
    if (head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
    return head;
}

std::vector<std::string_view> headLines(std::string_view head, std::size_t max_lines) {
    constexpr std::size_t kSniffBytes = 64 * 1024;
    const bool whole = head.size() < kSniffBytes;
    head = stripBom(head);
    std::vector<std::string_view> lines;
    while (!head.empty() && lines.size() < max_lines) {
        std::size_t nl = head.find('\n');
        std::string_view line;
        if (nl == std::string_view::npos) {
            if (!whole) break;
            line = head;
            head = {};
        } else {
            line = head.substr(0, nl);
            head.remove_prefix(nl + 1);
        }
        line = trim(line);
        if (!line.empty()) lines.push_back(line);
    }
    return lines;
}

bool allNumbers(const std::vector<std::string_view>& fields) {
    for (std::string_view f : fields) {
        double v = 0.0;
        if (parseDouble(f, v) != ParseStatus::ok) return false;
    }
    return true;
}

std::string_view firstLine(std::string_view head) {
    head = stripBom(head);
    std::string_view line = head.substr(0, head.find('\n'));
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

bool headerHasField(std::string_view header, std::string_view name) {
    std::vector<std::string_view> fields;
    splitFields(header, ',', fields);
    return std::any_of(fields.begin(), fields.end(),
                       [&](std::string_view f) { return trim(f) == name; });
}

}  // namespace obc::dataset
