// WideCsv against an independent reading of each row: the fields split at their commas and
// judged one by one with parseDouble, as the format's rules say.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/input.hpp"
#include "obc/numbers.hpp"
#include "read/wide_csv.hpp"

using namespace obc;

namespace {

// Spellings a capture's field may have: plain numbers (the quick path) and everything that
// must take the long one (blanks, '+', empty, NaN spellings, garbage, out of range).
const std::vector<std::string> kOddFields = {
    "", " ", "  1.5", "2.5 ", "\t-3", "+4", "+-4", "nan", "NaN", "-nan", " nan ", "inf", "-inf", "infinity",
    "1e", "1e+", "1.5x", "x", ".", "-.", ".5", "5.", "-.5e-3", "1E+05", "1e999", "-1e999", "1e-999", "0x10",
    "--1", "1..2", "1 2", "\"1\"", "1,5"};

std::string randomField(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> kind(0, 3);
    if (kind(rng) == 0) return kOddFields[std::uniform_int_distribution<std::size_t>(0, kOddFields.size() - 1)(rng)];
    const double v = std::uniform_real_distribution<double>(-3.0, 3.0)(rng) *
                     std::pow(10.0, std::uniform_int_distribution<int>(-6, 6)(rng));
    return formatNumber(v);
}

/// The outcome of reading one row: values, or the error's quantity and value.
struct Outcome {
    bool ok = true;
    double time_s = 0.0;
    std::vector<double> slots;
    std::string quantity, value;
};

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Columns: time, a (converted), b (checked only), c (converted), x (unknown, ignored).
const std::vector<std::string> kColumns = {"time", "a", "b", "c", "x"};

Outcome reference(const std::string& row) {
    Outcome o;
    o.slots.assign(3, std::nan(""));
    std::vector<std::string> fields;
    std::size_t from = 0;
    for (;;) {
        const std::size_t comma = row.find(',', from);
        fields.push_back(row.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
        if (comma == std::string::npos) break;
        from = comma + 1;
    }
    auto fail = [&](const std::string& quantity, const std::string& value) {
        o.ok = false;
        o.quantity = quantity;
        o.value = value;
        return o;
    };
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
        // a row that ends at column c (no comma after it) is short, before its field is read
        if (c + 1 < kColumns.size() && c + 1 >= fields.size()) return fail("field count", std::to_string(c + 1));
        if (c + 1 == kColumns.size() && fields.size() > kColumns.size())
            return fail("field count", "more than " + std::to_string(kColumns.size()));
        const std::string& f = fields[c];
        const std::string shown = f.empty() ? "empty" : quoteForMessage(f);
        const std::string quantity = "field " + quoteForMessage(kColumns[c]);
        double v = 0.0;
        const ParseStatus st = parseDouble(f, v);
        if (kColumns[c] == "time") {
            if (st != ParseStatus::ok || !std::isfinite(v)) return fail(quantity, shown);
            o.time_s = v;
        } else if (kColumns[c] == "b") {
            const bool number = st == ParseStatus::empty || st == ParseStatus::out_of_range ||
                                (st == ParseStatus::ok && !std::isinf(v));
            if (!number) return fail(quantity, shown);
        } else if (kColumns[c] != "x") {
            if (st == ParseStatus::not_a_number || st == ParseStatus::out_of_range ||
                (st == ParseStatus::ok && std::isinf(v)))
                return fail(quantity, shown);
            o.slots[kColumns[c] == "a" ? 0 : 2] = st == ParseStatus::ok ? v : std::nan("");
        }
    }
    return o;
}

Outcome read(const std::string& row) {
    const std::string text = "time,a,b,c,x\n" + row + "\n";
    auto in = InputFile::fromMemory(text, "wide.csv");
    ReaderInfo info;
    WideCsv csv(*in, {{"a", "b", "c"}, {true, true, true}, {true, false, true}, "needed"}, info);
    Outcome o;
    o.slots.assign(3, 0.0);
    std::int64_t line = 0;
    bool row_read = false;
    try {
        row_read = csv.next(o.time_s, o.slots.data(), line);
    } catch (const DataError& e) {
        o.ok = false;
        o.quantity = e.info().quantity;
        o.value = e.info().value;
        CHECK(e.info().line == 2);
        return o;
    }
    REQUIRE(row_read);
    CHECK(line == 2);
    CHECK(std::isnan(o.slots[1]));  // a checked column's slot stays NaN
    return o;
}

}  // namespace

TEST_CASE("WideCsv reads each field as parseDouble judges it alone", "[wide_csv]") {
    std::mt19937_64 rng(20261215);
    std::uniform_int_distribution<int> count(3, 7);
    int errors = 0;
    for (int i = 0; i < 5000; ++i) {
        const int n = count(rng);  // mostly 5 fields; too few and too many too
        std::string row;
        for (int k = 0; k < n; ++k) row += (k ? "," : "") + randomField(rng);
        const Outcome want = reference(row), got = read(row);
        INFO("row: " << row);
        REQUIRE(got.ok == want.ok);
        if (!want.ok) {
            ++errors;
            CHECK(got.quantity == want.quantity);
            CHECK(got.value == want.value);
            continue;
        }
        CHECK(same(got.time_s, want.time_s));
        for (std::size_t s = 0; s < 3; ++s) CHECK(same(got.slots[s], want.slots[s]));
    }
    CHECK(errors > 500);  // both paths were taken often
    CHECK(errors < 4500);
}

TEST_CASE("WideCsv: a plain number ends at its comma; one glued to garbage is the whole field", "[wide_csv]") {
    CHECK(read("1,2,3,4,5").ok);
    const Outcome o = read("1,2x,3,4,5");
    CHECK_FALSE(o.ok);
    CHECK(o.quantity == "field 'a'");
    CHECK(o.value == "'2x'");
    const Outcome b = read("1,2,3e,4,5");
    CHECK(b.quantity == "field 'b'");
    CHECK(b.value == "'3e'");
    const Outcome more = read("1,2,3,4,5,6");
    CHECK(more.quantity == "field count");
    CHECK(more.value == "more than 5");
}
