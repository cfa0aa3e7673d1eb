// Tests of src/core/numbers.cpp: appendNumber(double) and parseDouble against the standard
// library's std::to_chars / std::from_chars, which are exact (shortest round trip, correctly
// rounded). Seeded property runs; OBC_TEST_CASES sizes them (default 200000 per kind).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "obc/numbers.hpp"

using namespace obc;

namespace {

long caseCount() {
    const char* env = std::getenv("OBC_TEST_CASES");
    return env ? std::max(1L, std::atol(env)) : 200000L;
}

std::uint64_t bitsOf(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

double fromBits(std::uint64_t b) {
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
}

std::string hexOf(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", v);
    return buf;
}

// What the previous implementation wrote: std::to_chars's shortest form, -0 as 0, NaN as nan.
std::string referenceText(double v) {
    if (std::isnan(v)) return "nan";
    if (v == 0.0) v = 0.0;
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// Significant digits of a decimal text: the mantissa's digits without leading and trailing zeros.
int significantDigits(const std::string& text) {
    std::string digits;
    for (char c : text) {
        if (c == 'e' || c == 'E') break;
        if (c >= '0' && c <= '9') digits += c;
    }
    const auto first = digits.find_first_not_of('0');
    if (first == std::string::npos) return 0;
    const auto last = digits.find_last_not_of('0');
    return static_cast<int>(last - first + 1);
}

// Counts failures of one property and keeps the first few for the report.
struct Failures {
    long count = 0;
    std::string examples;
    void add(const std::string& what) {
        if (count++ < 5) examples += what + "\n";
    }
};

// Properties (a) and (b) of appendNumber for one finite or special value:
// (a) the text reads back (std::from_chars) to the same double (-0 as +0);
// (b) it has exactly as many significant digits as std::to_chars's shortest output, and in
//     fact is the same text (the layout was kept), so it is never longer either.
void checkFormat(double v, Failures& roundTrip, Failures& digits, Failures& layout) {
    std::string text = "x";  // appends: what was there stays
    appendNumber(text, v);
    if (text[0] != 'x') {
        layout.add("overwrote the string for " + hexOf(v));
        return;
    }
    text.erase(0, 1);
    const std::string ref = referenceText(v);
    if (text != ref) layout.add(hexOf(v) + ": '" + text + "', std::to_chars '" + ref + "'");
    if (std::isnan(v)) {
        if (text != "nan") roundTrip.add("NaN written as '" + text + "'");
        return;
    }
    double back = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), back);
    const double expected = v == 0.0 ? 0.0 : v;
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() ||
        bitsOf(back) != bitsOf(expected))
        roundTrip.add(hexOf(v) + " -> '" + text + "' -> " + hexOf(back));
    if (std::isfinite(v) && significantDigits(text) != significantDigits(ref))
        digits.add(hexOf(v) + ": '" + text + "' vs '" + ref + "'");
}

// Property (c) for one text: parseDouble agrees with std::from_chars bit for bit, and on the
// status (out_of_range where from_chars says result_out_of_range).
void checkParse(const std::string& text, Failures& fails) {
    double expected = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), expected);
    double got = -12345.0;
    const ParseStatus st = parseDouble(text, got);
    if (r.ec == std::errc::result_out_of_range) {
        if (st != ParseStatus::out_of_range) fails.add("'" + text + "': expected out_of_range");
        return;
    }
    if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
        if (st != ParseStatus::not_a_number) fails.add("'" + text + "': expected not_a_number");
        return;
    }
    if (st != ParseStatus::ok || bitsOf(got) != bitsOf(expected))
        fails.add("'" + text + "': " + hexOf(got) + ", std::from_chars " + hexOf(expected));
}

struct FormatRun {
    Failures roundTrip, digits, layout, parseBack;
    long values = 0;

    void operator()(double v) {
        ++values;
        checkFormat(v, roundTrip, digits, layout);
        // parseDouble reads what appendNumber wrote (and what std::to_chars writes)
        if (!std::isnan(v)) checkParse(referenceText(v), parseBack);
    }

    void report(const char* what) {
        INFO(what << ": " << values << " values");
        INFO("round trip:\n" << roundTrip.examples);
        INFO("digit count:\n" << digits.examples);
        INFO("layout:\n" << layout.examples);
        INFO("parse back:\n" << parseBack.examples);
        CHECK(roundTrip.count == 0);
        CHECK(digits.count == 0);
        CHECK(layout.count == 0);
        CHECK(parseBack.count == 0);
    }
};

double nextUp(double v) {
    return std::nextafter(v, std::numeric_limits<double>::infinity());
}
double nextDown(double v) {
    return std::nextafter(v, -std::numeric_limits<double>::infinity());
}

}  // namespace

TEST_CASE("appendNumber: fixed examples and special values", "[numbers]") {
    const auto f = [](double v) { return formatNumber(v); };
    CHECK(f(0.25) == "0.25");
    CHECK(f(-1.5) == "-1.5");
    CHECK(f(100) == "100");
    CHECK(f(0.001) == "0.001");
    CHECK(f(0.1) == "0.1");
    CHECK(f(2.5) == "2.5");
    CHECK(f(123456.789) == "123456.789");
    CHECK(f(1e-5) == "1e-05");
    CHECK(f(1e-7) == "1e-07");
    CHECK(f(1e5) == "1e+05");
    CHECK(f(123456) == "123456");
    CHECK(f(1.5e20) == "1.5e+20");
    CHECK(f(1e100) == "1e+100");
    CHECK(f(0.0) == "0");
    CHECK(f(-0.0) == "0");
    CHECK(f(std::nan("")) == "nan");
    CHECK(f(-std::nan("")) == "nan");
    CHECK(f(std::numeric_limits<double>::infinity()) == "inf");
    CHECK(f(-std::numeric_limits<double>::infinity()) == "-inf");
    CHECK(f(DBL_MAX) == "1.7976931348623157e+308");
    CHECK(f(-DBL_MAX) == "-1.7976931348623157e+308");
    CHECK(f(DBL_MIN) == "2.2250738585072014e-308");
    CHECK(f(std::numeric_limits<double>::denorm_min()) == "5e-324");
    CHECK(f(9007199254740993.0) == "9007199254740992");
    // Integers from 2^53 up written plain carry their exact digits, as std::to_chars writes
    // them (the same length as the shortest digits padded with zeros, and nearer).
    CHECK(f(1152921504606846976.0) == "1152921504606846976");
    CHECK(f(0x1p70) == "1180591620717411303424");
    // Between two shortest candidates equally near, the even digit.
    CHECK(f(1125899906842624.25) == "1125899906842624.2");

    std::string s = "a,";
    appendNumber(s, 0.5);
    appendNumber(s, -3LL);
    s += ',';
    appendNumber(s, std::numeric_limits<long long>::min());
    CHECK(s == "a,0.5-3,-9223372036854775808");
}

TEST_CASE("appendNumber: random bit patterns over the whole range", "[numbers]") {
    const long n = caseCount();
    std::mt19937_64 rng(0x6f6263);
    FormatRun run;
    for (long i = 0; i < n; ++i) {
        run(fromBits(rng()));  // all exponents, NaNs and infinities included
        // subnormals: a random fraction under the smallest exponent
        run(fromBits((rng() & ((std::uint64_t{1} << 52) - 1)) |
                     (rng() & (std::uint64_t{1} << 63))));
    }
    run.report("random bits");
}

TEST_CASE("writeNumber: the same text in place, within kMaxNumberChars", "[numbers]") {
    const long n = caseCount();
    std::mt19937_64 rng(0x776e);
    std::size_t longest = 0;
    long mismatches = 0, too_long = 0, scratch_overrun = 0;
    auto check = [&](double v) {
        char buf[kNumberRoom + 8];
        std::memset(buf, '#', sizeof buf);
        char* end = writeNumber(buf, v);
        const auto len = static_cast<std::size_t>(end - buf);
        std::string appended;
        appendNumber(appended, v);
        mismatches += std::string(buf, len) != appended;
        too_long += len > kMaxNumberChars;
        longest = std::max(longest, len);
        // nothing written past the room it asks for
        for (std::size_t i = kNumberRoom; i < sizeof buf; ++i) scratch_overrun += buf[i] != '#';
    };
    for (double v : {-2.2250738585072014e-308, -1.2345678901234567e-300, -4.9406564584124654e-324,
                     -1.2345678901234567e+21, -0.00012345678901234567, -DBL_MAX, 0.0, -0.0})
        check(v);
    for (long i = 0; i < n; ++i) check(fromBits(rng()));
    CHECK(mismatches == 0);
    CHECK(too_long == 0);
    CHECK(scratch_overrun == 0);
    CHECK(longest == kMaxNumberChars);  // the bound is reached: "-2.2250738585072014e-308"
}

TEST_CASE("appendNumber: random values in [-10, 10] and integers", "[numbers]") {
    const long n = caseCount();
    std::mt19937_64 rng(20240229);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    std::uniform_int_distribution<std::int64_t> small(-100000, 100000);
    FormatRun run;
    for (long i = 0; i < n; ++i) {
        run(u(rng));
        run(static_cast<double>(small(rng)));
        run(static_cast<double>(static_cast<std::int64_t>(rng() >> (rng() % 64))));  // to 2^64
    }
    run.report("uniform and integers");
}

TEST_CASE("appendNumber: values with few digits", "[numbers]") {
    const long n = caseCount();
    std::mt19937_64 rng(314159);
    std::uniform_int_distribution<int> digits(1, 15), exponent(-30, 30);
    FormatRun run;
    for (double v : {0.1, 0.2, 0.3, 2.5, 1e-5, 123456.789, 0.033, 1.0 / 3.0, 299792458.0}) {
        run(v);
        run(-v);
    }
    for (long i = 0; i < n; ++i) {
        // a decimal with 1..15 digits, exactly as such a number is read from text
        std::uint64_t m = rng() % 1000000000000000u;
        const int keep = digits(rng);
        for (int d = 15; d > keep; --d) m /= 10;
        const std::string text = std::to_string(m) + "e" + std::to_string(exponent(rng));
        double v = 0;
        std::from_chars(text.data(), text.data() + text.size(), v);
        run(v);
    }
    run.report("few digits");
}

TEST_CASE("appendNumber: powers of two and ten, their neighbours, the extremes", "[numbers]") {
    FormatRun run;
    for (int e = -1074; e <= 1023; ++e) {  // every binade; the irregular spacing below 2^e
        const double p = std::ldexp(1.0, e);
        run(p);
        run(nextDown(p));
        run(nextUp(p));
        run(-p);
    }
    for (int e = -324; e <= 308; ++e) {
        const std::string text = "1e" + std::to_string(e);
        double p = 0;
        std::from_chars(text.data(), text.data() + text.size(), p);
        run(p);
        run(nextDown(p));
        run(nextUp(p));
        run(9 * p);
        run(nextDown(9.999999999999999 * p));
    }
    for (double v :
         {DBL_MAX, DBL_MIN, std::numeric_limits<double>::denorm_min(), nextDown(DBL_MAX),
          nextUp(DBL_MIN), nextDown(DBL_MIN), 2 * std::numeric_limits<double>::denorm_min(),
          9007199254740992.0, 9007199254740991.0, 4503599627370496.5}) {
        run(v);
        run(-v);
    }
    run.report("powers and extremes");
}

TEST_CASE("parseDouble: random digit strings agree with std::from_chars", "[numbers]") {
    const long n = caseCount();
    std::mt19937_64 rng(8675309);
    std::uniform_int_distribution<int> length(1, 25), exponent(-360, 330), coin(0, 3);
    Failures fails;
    long count = 0;
    for (long i = 0; i < n; ++i) {
        const int len = length(rng);
        std::string digits;
        for (int d = 0; d < len; ++d) digits += static_cast<char>('0' + rng() % 10);
        if (coin(rng) == 0) digits[0] = '0';  // some leading zeros
        std::string text = coin(rng) == 0 ? "-" : "";
        const int point = static_cast<int>(rng() % static_cast<unsigned>(len + 1));
        if (coin(rng) != 0) {  // a point somewhere, maybe first or last
            text += digits.substr(0, static_cast<std::size_t>(point)) + "." +
                    digits.substr(static_cast<std::size_t>(point));
        } else {
            text += digits;
        }
        switch (coin(rng)) {
            case 0:
                text += "e" + std::to_string(exponent(rng));
                break;
            case 1:
                text += (rng() & 1 ? "E+" : "e") + std::to_string(exponent(rng) / 20);
                break;
            default:
                break;
        }
        checkParse(text, fails);
        ++count;
        // the same digits as a 16-17 significant digit value near a double
        const double v = fromBits(rng());
        if (std::isfinite(v)) {
            checkParse(referenceText(v), fails);
            ++count;
        }
    }
    INFO(count << " texts\n" << fails.examples);
    CHECK(fails.count == 0);
}

TEST_CASE("parseDouble: near halfway between two doubles", "[numbers]") {
    // Decimal texts of the exact midpoints between neighbouring doubles, and one unit of the
    // last digit either side: the hardest inputs for rounding.
    const long n = caseCount() / 10 + 1;
    std::mt19937_64 rng(1618);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    Failures fails;
    for (long i = 0; i < n; ++i) {
        const double a = i % 2 == 0 ? u(rng) : fromBits(rng() & ~(std::uint64_t{1} << 63));
        const double b = nextUp(a);
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        // the midpoint is exact as a long decimal: print it with enough digits
        char buf[1200];
        std::snprintf(buf, sizeof buf, "%.800Le", (static_cast<long double>(a) + b) / 2);
        std::string text = buf;
        const auto e = text.find('e');
        std::string mantissa = text.substr(0, e), exp = text.substr(e);
        while (mantissa.size() > 3 && mantissa.back() == '0') mantissa.pop_back();
        checkParse(mantissa + exp, fails);
        for (const int keep : {17, 18, 19, 20, 25}) {
            if (static_cast<int>(mantissa.size()) > keep + 2)
                checkParse(mantissa.substr(0, static_cast<std::size_t>(keep + 2)) + exp, fails);
        }
    }
    INFO(fails.examples);
    CHECK(fails.count == 0);
}

TEST_CASE("parseDouble: statuses and the text around the number", "[numbers]") {
    double v = 0;
    CHECK(parseDouble("", v) == ParseStatus::empty);
    CHECK(parseDouble("  \t\r", v) == ParseStatus::empty);
    for (const char* bad :
         {"abc", "1.2.3", "1e", "1e+", "--1",  "+-1", "-+1", "++1",   "+",     "-",
          ".",   "1x",    "x1", "1 2", "0x10", "1,5", "e5",  "1e5.5", "1_000", "١"}) {
        INFO("'" << bad << "'");
        CHECK(parseDouble(bad, v) == ParseStatus::not_a_number);
    }
    for (const char* big : {"1e400", "-1e400", "1.7976931348623159e308", "2e308", "1e999999999"}) {
        INFO("'" << big << "'");
        CHECK(parseDouble(big, v) == ParseStatus::out_of_range);
    }
    // Underflow as std::from_chars reports it: a result that rounds to zero is out_of_range,
    // a subnormal one is ok.
    CHECK(parseDouble("1e-400", v) == ParseStatus::out_of_range);
    CHECK(parseDouble("2e-324", v) == ParseStatus::out_of_range);
    CHECK(parseDouble("-1e-330", v) == ParseStatus::out_of_range);
    REQUIRE(parseDouble("3e-324", v) == ParseStatus::ok);
    CHECK(v == std::numeric_limits<double>::denorm_min());
    REQUIRE(parseDouble("4.9406564584124654e-324", v) == ParseStatus::ok);
    CHECK(v == std::numeric_limits<double>::denorm_min());
    REQUIRE(parseDouble("1e-310", v) == ParseStatus::ok);
    CHECK(v == 1e-310);
    REQUIRE(parseDouble("2.2250738585072011e-308", v) == ParseStatus::ok);  // below DBL_MIN
    CHECK(v == nextDown(DBL_MIN));
    // A zero mantissa is zero whatever the exponent.
    REQUIRE(parseDouble("0e999", v) == ParseStatus::ok);
    CHECK(v == 0.0);
    REQUIRE(parseDouble("-0.000e-999", v) == ParseStatus::ok);
    CHECK((v == 0.0 && std::signbit(v)));

    REQUIRE(parseDouble(" \t+2.5\r ", v) == ParseStatus::ok);
    CHECK(v == 2.5);
    REQUIRE(parseDouble("-.5", v) == ParseStatus::ok);
    CHECK(v == -0.5);
    REQUIRE(parseDouble("5.", v) == ParseStatus::ok);
    CHECK(v == 5.0);
    REQUIRE(parseDouble("1E5", v) == ParseStatus::ok);
    CHECK(v == 1e5);
    REQUIRE(parseDouble("00012.50", v) == ParseStatus::ok);
    CHECK(v == 12.5);
    REQUIRE(parseDouble("1e0000000000000000000000005", v) == ParseStatus::ok);
    CHECK(v == 1e5);
    REQUIRE(parseDouble("1.7976931348623157e308", v) == ParseStatus::ok);
    CHECK(v == DBL_MAX);
    REQUIRE(parseDouble("-0", v) == ParseStatus::ok);
    CHECK((v == 0.0 && std::signbit(v)));
    REQUIRE(parseDouble("9007199254740993", v) == ParseStatus::ok);  // a tie: to even
    CHECK(v == 9007199254740992.0);
    REQUIRE(parseDouble("0.1000000000000000055511151231257827021181583404541015625", v) ==
            ParseStatus::ok);
    CHECK(v == 0.1);
    for (const char* text : {"nan", "NaN", "-nan", "+nan", "nan(123)"}) {
        INFO("'" << text << "'");
        REQUIRE(parseDouble(text, v) == ParseStatus::ok);
        CHECK(std::isnan(v));
    }
    for (const char* text : {"inf", "INF", "Infinity", "+inf", "-inf", "-Infinity"}) {
        INFO("'" << text << "'");
        REQUIRE(parseDouble(text, v) == ParseStatus::ok);
        CHECK(std::isinf(v));
        CHECK(std::signbit(v) == (text[0] == '-'));
    }
    // A field inside a longer line: nothing after the view is read as part of it.
    const std::string line = "12345678,2.5,9";
    REQUIRE(parseDouble(std::string_view(line).substr(9, 3), v) == ParseStatus::ok);
    CHECK(v == 2.5);
    REQUIRE(parseDouble(std::string_view(line).substr(0, 8), v) == ParseStatus::ok);
    CHECK(v == 12345678.0);
}
