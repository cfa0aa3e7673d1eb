// The primitive libraries beyond the thesis' cosines: Fourier and cubic B-spline bases over a
// window's span, and sampled curves read from a file.
#include <sys/stat.h>

#include <cmath>
#include <string_view>

#include "obc/error.hpp"
#include "obc/fit.hpp"
#include "obc/input.hpp"
#include "obc/numbers.hpp"

namespace obc {

int PrimitiveLibrary::size() const {
    switch (kind) {
        case PrimitiveKind::thesis: return static_cast<int>(frequencies_rad_s.size());
        case PrimitiveKind::fourier: return 1 + 2 * harmonics;
        case PrimitiveKind::bspline: return splines;
        case PrimitiveKind::file: return curves ? static_cast<int>(curves->columns.size()) : 0;
    }
    return 0;
}

std::string PrimitiveLibrary::describe() const {
    switch (kind) {
        case PrimitiveKind::thesis: return "thesis";
        case PrimitiveKind::fourier: return "fourier:" + std::to_string(harmonics);
        case PrimitiveKind::bspline:
            return "bspline:" + formatNumber(knot_spacing_s) + (smoothing > 0.0 ? ":" + formatNumber(smoothing) : "");
        case PrimitiveKind::file: return curves ? curves->path : std::string("file");
    }
    return "?";
}

double PrimitiveLibrary::penaltyPerWeight() const {
    return kind == PrimitiveKind::bspline && smoothing > 0.0 && splines > 0 ? smoothing / static_cast<double>(splines)
                                                                            : 0.0;
}

PrimVector PrimitiveLibrary::evaluate(double t_s, double a_s, double b_s) const {
    if (kind == PrimitiveKind::thesis) return evaluate(t_s);
    const int n = size();
    PrimVector r = PrimVector::Zero(n);
    const double span = b_s > a_s ? b_s - a_s : 1.0;
    const double u = std::clamp((t_s - a_s) / span, 0.0, 1.0);  // position in the span, 0 to 1
    switch (kind) {
        case PrimitiveKind::fourier: {
            // Period twice the span: the two ends of the window are not tied to one value.
            r(0) = 1.0;
            for (int k = 1; k <= harmonics; ++k) {
                const double phase = M_PI * static_cast<double>(k) * u;
                r(2 * k - 1) = std::cos(phase);
                r(2 * k) = std::sin(phase);
            }
            break;
        }
        case PrimitiveKind::bspline: {
            // Uniform cubic B-splines: n - 3 intervals over the span, the four splines that
            // are non-zero on an interval take the standard cubic pieces of x in [0, 1].
            const int intervals = n - 3;
            const double pos = u * static_cast<double>(intervals);
            const int m = std::clamp(static_cast<int>(std::floor(pos)), 0, intervals - 1);
            const double x = pos - static_cast<double>(m), x2 = x * x, x3 = x2 * x;
            const double w = 1.0 - x;
            r(m) = w * w * w / 6.0;
            r(m + 1) = (3.0 * x3 - 6.0 * x2 + 4.0) / 6.0;
            r(m + 2) = (-3.0 * x3 + 3.0 * x2 + 3.0 * x + 1.0) / 6.0;
            r(m + 3) = x3 / 6.0;
            break;
        }
        case PrimitiveKind::file: {
            for (int i = 0; i < n; ++i) {
                const auto& c = curves->columns[static_cast<std::size_t>(i)];
                const double pos = u * static_cast<double>(c.size() - 1);
                const std::size_t k = std::min(static_cast<std::size_t>(pos), c.size() - 2);
                const double f = pos - static_cast<double>(k);
                r(i) = f == 0.0 ? c[k] : c[k] + f * (c[k + 1] - c[k]);
            }
            break;
        }
        case PrimitiveKind::thesis: break;
    }
    return r;
}

namespace {

bool isName(std::string_view s) {
    if (s.empty()) return false;
    const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
    if (!alpha(s[0])) return false;
    for (char c : s)
        if (!alpha(c) && !(c >= '0' && c <= '9') && c != '-' && c != '.') return false;
    return true;
}

}  // namespace

std::shared_ptr<const SampledCurves> readPrimitiveFile(const std::string& path) {
    auto in = InputFile::open(path);
    LineReader lines(*in);
    auto curves = std::make_shared<SampledCurves>();
    curves->path = path;
    const std::string name = in->name();
    std::string_view line;
    std::vector<std::string_view> fields;
    auto column = [](std::size_t i) { return "column " + std::to_string(i + 1); };
    bool header = false;
    std::int64_t last_line = 0;
    while (lines.next(line)) {
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) continue;
        splitFields(line, ',', fields);
        const std::int64_t no = lines.lineNumber();
        last_line = no;
        if (!header) {
            header = true;
            for (std::size_t i = 0; i < fields.size(); ++i) {
                std::string_view f = fields[i];
                while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
                while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
                if (!isName(f))
                    throwDataError(name, no, column(i) + " of the header", quoteForMessage(f),
                                   "must be the name of a primitive (a letter or '_' first)",
                                   "the first line names the primitives, one column each");
                for (const std::string& seen : curves->names)
                    if (seen == f)
                        throwDataError(name, no, column(i) + " of the header", quoteForMessage(f),
                                       "names a primitive twice");
                curves->names.emplace_back(f);
            }
            if (curves->names.size() > static_cast<std::size_t>(kMaxPrimitives))
                throwDataError(name, no, "header", std::to_string(curves->names.size()) + " primitives",
                               "must be at most " + std::to_string(kMaxPrimitives));
            curves->columns.resize(curves->names.size());
            continue;
        }
        if (fields.size() != curves->names.size())
            throwDataError(name, no, "row", std::to_string(fields.size()) + " fields",
                           "must have " + std::to_string(curves->names.size()) +
                               " fields, one per primitive of the header",
                           fields.size() > curves->names.size()
                               ? "column " + std::to_string(curves->names.size() + 1) + " is one too many"
                               : "column " + std::to_string(fields.size() + 1) + " is missing");
        for (std::size_t i = 0; i < fields.size(); ++i) {
            double v = 0.0;
            const ParseStatus st = parseDouble(fields[i], v);
            if (st != ParseStatus::ok || !std::isfinite(v) || std::abs(v) > kMaxPrimitiveValue)
                throwDataError(name, no, column(i) + " ('" + curves->names[i] + "')",
                               quoteForMessage(fields[i]),
                               "must be a number from -" + formatNumber(kMaxPrimitiveValue) + " to " +
                                   formatNumber(kMaxPrimitiveValue),
                               "the weights scale a curve: its size does not matter, its shape does");
            curves->columns[i].push_back(v);
        }
    }
    if (!header) throwDataError(name, 0, "primitive file", "empty", "needs a header and at least two rows");
    if (curves->columns.empty() || curves->columns[0].size() < 2)
        throwDataError(name, last_line, "primitive file",
                       std::to_string(curves->columns.empty() ? 0 : curves->columns[0].size()) +
                           " sample rows",
                       "needs at least two rows: a curve is resampled onto each window");
    return curves;
}

void parsePrimitives(const std::string& spec, double span_s, PrimitiveLibrary& lib) {
    auto bad = [&](const std::string& why) {
        throw Error(ExitCode::usage, "--primitives " + quoteForMessage(spec) + ": " + why);
    };
    const std::size_t colon = spec.find(':');
    const std::string head = spec.substr(0, colon);
    const std::string arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
    if (spec.empty()) bad("the library is empty; use thesis, fourier:K, bspline:S[:L] or a CSV file");
    if (spec == "thesis") {
        lib.kind = PrimitiveKind::thesis;
        return;
    }
    if (colon != std::string::npos && (head == "fourier" || head == "bspline")) {
        // bspline:S:L, the smoothness penalty L after a second colon
        const std::size_t colon2 = head == "bspline" ? arg.find(':') : std::string::npos;
        const std::string num = arg.substr(0, colon2);
        double v = 0.0;
        if (parseOptionNumber(num, v) != ParseStatus::ok) bad(quoteForMessage(num) + " is not a plain decimal number");
        double smoothing = 0.0;
        if (colon2 != std::string::npos) {
            const std::string l = arg.substr(colon2 + 1);
            if (parseOptionNumber(l, smoothing) != ParseStatus::ok)
                bad("the smoothness penalty " + quoteForMessage(l) + " is not a plain decimal number");
            if (!(smoothing >= 0.0) || smoothing > kMaxSmoothing)
                bad("the smoothness penalty L must be 0 to " + formatNumber(kMaxSmoothing));
        }
        if (head == "fourier") {
            if (v != std::floor(v) || v < 0.0 || 1.0 + 2.0 * v > kMaxPrimitives)
                bad("K must be a whole number from 0 to " + std::to_string((kMaxPrimitives - 1) / 2));
            lib.kind = PrimitiveKind::fourier;
            lib.harmonics = static_cast<int>(v);
            return;
        }
        if (!(v > 0.0)) bad("the knot spacing S must be positive seconds");
        const double count = std::round(span_s / v) + 3.0;
        if (count > kMaxPrimitives)
            bad("knots every " + formatNumber(v) + " s over a fit of " + formatNumber(span_s) + " s give " +
                formatNumber(count) + " B-splines, more than " + std::to_string(kMaxPrimitives) +
                "; use S >= " + formatNumber(span_s / (kMaxPrimitives - 3.5)) + " or a shorter --window");
        lib.kind = PrimitiveKind::bspline;
        lib.knot_spacing_s = v;
        lib.smoothing = smoothing;
        lib.splines = std::max(4, static_cast<int>(count));
        return;
    }
    if (colon != std::string::npos && colon > 0 && spec.find('/') == std::string::npos &&
        spec.find('.') > colon)
        bad("unknown library '" + head + "'; use thesis, fourier:K, bspline:S[:L] or a CSV file");
    // A bare word (no '/', no '.') is a library's name unless a file of that name exists:
    // a misspelt "spline" or "fourier" without K is a usage error, not a missing input.
    struct stat st {};
    if (spec.find('/') == std::string::npos && spec.find('.') == std::string::npos &&
        ::stat(spec.c_str(), &st) != 0) {
        if (spec == "fourier" || spec == "bspline")
            bad("'" + spec + "' needs its number: " + (spec == "fourier" ? "fourier:K" : "bspline:S[:L]"));
        bad("unknown library '" + spec + "'; use thesis, fourier:K, bspline:S[:L] or a CSV file");
    }
    lib.kind = PrimitiveKind::file;
    lib.curves = readPrimitiveFile(spec);
}

}  // namespace obc
