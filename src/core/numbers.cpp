#include "obc/numbers.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

#include "number_tables.hpp"

// Doubles are the bulk of obc's input and output, so both directions have their own
// implementation here, exact and locale-free; std::to_chars / std::from_chars remain as
// fallbacks for the inputs the fast paths leave undecided, and for nan/inf and malformed
// text, where they define the behaviour.
//
// Formatting (appendNumber) follows R. Giulietti's "Schubfach" method: for v = c * 2^q, pick
// k = floor(log10(2^q)) so that the rounding interval of v, scaled by 10^-k, is between 1 and
// 10 units wide; then the shortest decimal is the one multiple of 10 in that interval if there
// is one, else the nearer of floor(v * 10^-k) and that plus 1. The scaled values are computed
// with one 64x128-bit product each and kept "rounded to odd", which preserves every comparison
// with an even integer that the method makes. When a product's fraction is too small to tell
// whether the exact value is an integer, an exact divisibility test decides; if that is not
// enough (never seen in testing, but not excluded by the argument used here), the digits come
// from std::to_chars. The text layout is std::to_chars's (see writeLayout), so files do not
// change.
//
// Parsing (parseDouble): the common shapes (-?d.ddd with up to 19 digits, short fields, an
// optional short exponent) are read a machine word at a time; other well-formed decimals by
// a plain scan. Then Clinger's exact fast path (at most 15 digits and at most 22 powers of
// ten: one IEEE operation on exact operands rounds correctly), else the Eisel-Lemire method:
// the normalized decimal mantissa times the truncated 128-bit power of ten gives a 192-bit
// product whose error is below 2^64 units; the rounding is decided from it unless a carry out
// of the middle word could change it. Inputs with more than 19 significant digits are decided
// from the first 19 digits and those plus one, when both give the same double. Everything
// else (malformed text, nan/inf, undecided cases, and results outside the normal range:
// overflow, subnormals, underflow to zero) goes to std::from_chars, so the statuses and the
// values stay exactly what they were.
//
// The code avoids branches whose direction is a coin toss for real data (the sign, 16 or 17
// digits, |v| below 1, the rounding bit): there a misprediction costs more than the work.

namespace obc {

namespace {

using detail::kPow10LastExact;
using detail::kPow10Max;
using detail::kPow10Min;
using detail::Pow10Entry;

constexpr std::array<Pow10Entry, detail::table_gen::kCount> kPow10 =
    detail::table_gen::makePow10Table();

inline const Pow10Entry& pow10Entry(int n) {
    return kPow10[static_cast<std::size_t>(n - kPow10Min)];
}

// ---------------------------------------------------------------------------------------------
// Small integer helpers

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 Uint128;
#endif

// The 192-bit product of x and the 128-bit g: top, middle and low words. (With a 128-bit
// type the middle carry is an add-with-carry; written with a comparison, compilers have
// turned it into a branch, mispredicted half the time.)
struct Product192 {
    std::uint64_t top, mid, low;
};
inline Product192 mul64x128(std::uint64_t x, std::uint64_t gHi, std::uint64_t gLo) {
#if defined(__SIZEOF_INT128__)
    const Uint128 hi = static_cast<Uint128>(x) * gHi;
    const Uint128 lo = static_cast<Uint128>(x) * gLo;
    const Uint128 sum = hi + static_cast<std::uint64_t>(lo >> 64);
    return {static_cast<std::uint64_t>(sum >> 64), static_cast<std::uint64_t>(sum),
            static_cast<std::uint64_t>(lo)};
#else
    // Four 32x32-bit products per 64x64.
    const auto mul64x64 = [](std::uint64_t a, std::uint64_t b, std::uint64_t& hi,
                             std::uint64_t& lo) {
        const std::uint64_t aLo = a & 0xffffffffu, aHi = a >> 32;
        const std::uint64_t bLo = b & 0xffffffffu, bHi = b >> 32;
        const std::uint64_t ll = aLo * bLo, lh = aLo * bHi, hl = aHi * bLo, hh = aHi * bHi;
        const std::uint64_t mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
        lo = (mid << 32) | (ll & 0xffffffffu);
        hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
    };
    std::uint64_t hiHi, hiLo, loHi, loLo;
    mul64x64(x, gHi, hiHi, hiLo);
    mul64x64(x, gLo, loHi, loLo);
    const std::uint64_t mid = hiLo + loHi;
    return {hiHi + (mid < hiLo ? 1 : 0), mid, loLo};
#endif
}

// On x86-64, bsr and bsf leave their destination unchanged for a zero input, so the
// processor makes them wait for that register's previous value; zeroing it first removes
// the false dependency, which otherwise can chain one number's whole computation to the
// next one's (measured: twice the time per number). lzcnt/tzcnt, where enabled, have none.
inline int countLeadingZeros(std::uint64_t x) {  // x != 0
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(__LZCNT__)
    std::uint64_t index;
    __asm__("xorl %k0, %k0\n\tbsrq %1, %0" : "=&r"(index) : "r"(x) : "cc");
    return 63 - static_cast<int>(index);
#elif defined(__GNUC__) || defined(__clang__)
    return __builtin_clzll(x);
#else
    int n = 0;
    while ((x >> 63) == 0) {
        x <<= 1;
        ++n;
    }
    return n;
#endif
}

inline int countTrailingZeros(std::uint64_t x) {  // x != 0
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(__BMI__)
    std::uint64_t index;
    __asm__("xorl %k0, %k0\n\tbsfq %1, %0" : "=&r"(index) : "r"(x) : "cc");
    return static_cast<int>(index);
#elif defined(__GNUC__) || defined(__clang__)
    return __builtin_ctzll(x);
#else
    int n = 0;
    while ((x & 1) == 0) {
        x >>= 1;
        ++n;
    }
    return n;
#endif
}

constexpr std::uint64_t kPow10U64[20] = {1u,
                                         10u,
                                         100u,
                                         1000u,
                                         10000u,
                                         100000u,
                                         1000000u,
                                         10000000u,
                                         100000000u,
                                         1000000000u,
                                         10000000000u,
                                         100000000000u,
                                         1000000000000u,
                                         10000000000000u,
                                         100000000000000u,
                                         1000000000000000u,
                                         10000000000000000u,
                                         100000000000000000u,
                                         1000000000000000000u,
                                         10000000000000000000u};

// Number of decimal digits of d (d != 0).
inline int decimalLength(std::uint64_t d) {
    const int t = ((64 - countLeadingZeros(d)) * 1233) >> 12;  // about log10(2^bits)
    return t + 1 - (d < kPow10U64[t] ? 1 : 0);
}

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

inline void write2(char* p, std::uint32_t v) {
    std::memcpy(p, kDigitPairs + 2 * v, 2);
}
inline void write4(char* p, std::uint32_t v) {
    write2(p, v / 100);
    write2(p + 2, v % 100);
}
inline void write8(char* p, std::uint32_t v) {
    write4(p, v / 10000);
    write4(p + 4, v % 10000);
}

// Writes the n decimal digits of d (10^(n-1) <= d < 10^n, n <= 20) at p; returns p + n.
char* writeDigits(char* p, std::uint64_t d, int n) {
    char* const end = p + n;
    char* e = end;
    while (d >= 100000000u) {
        const std::uint64_t hi = d / 100000000u;
        write8(e - 8, static_cast<std::uint32_t>(d - hi * 100000000u));
        e -= 8;
        d = hi;
    }
    auto r = static_cast<std::uint32_t>(d);
    while (r >= 100) {
        e -= 2;
        write2(e, r % 100);
        r /= 100;
    }
    if (r >= 10) {
        write2(e - 2, r);
    } else {
        e[-1] = static_cast<char>('0' + r);
    }
    return end;
}

// ---------------------------------------------------------------------------------------------
// Formatting

// A decimal found for a double: digits * 10^exponent (the digits may end in zeros).
struct Decimal {
    std::uint64_t digits;
    int exponent;
};

constexpr std::uint64_t kPow5U64[24] = {1u,
                                        5u,
                                        25u,
                                        125u,
                                        625u,
                                        3125u,
                                        15625u,
                                        78125u,
                                        390625u,
                                        1953125u,
                                        9765625u,
                                        48828125u,
                                        244140625u,
                                        1220703125u,
                                        6103515625u,
                                        30517578125u,
                                        152587890625u,
                                        762939453125u,
                                        3814697265625u,
                                        19073486328125u,
                                        95367431640625u,
                                        476837158203125u,
                                        2384185791015625u,
                                        11920928955078125u};

// Is y * 2^q * 10^-k an integer? (q and k as in chooseShortest; k > 0 implies q > k.)
inline bool scaledIsInteger(std::uint64_t y, int q, int k) {
    if (k <= 0) return q - k + countTrailingZeros(y) >= 0;  // y * 5^-k * 2^(q-k)
    // y < 2^56 < 5^24, so for k >= 24 the odd factor 5^k cannot divide it.
    return k < 24 && y % kPow5U64[k] == 0;  // y * 2^(q-k) / 5^k
}

// x * g / 2^128 for the 64-bit x and 128-bit g: the integer part and the next 64 bits.
struct Scaled {
    std::uint64_t integer;
    std::uint64_t fraction;
};
inline Scaled mulScaled(const Pow10Entry& g, std::uint64_t x) {
    const Product192 p = mul64x128(x, g.hi, g.lo);
    return {p.top, p.mid};
}

// The value P = y * 2^q * 10^-k "rounded to odd" (its floor, with the lowest bit set when it
// is not an integer) from its estimate Q = x * g / 2^128, where x = y * 2^h, g = T(-k) + 1
// and h = q + B(-k) + 1 (see number_tables.hpp), y < 2^56 and h <= 4. Since
// 0 < Q - P < x / 2^128 < 2^-68: if the fraction of Q is at least 2^-64, P has the same floor
// and is no integer. Otherwise P is within 2^-64 of an integer, and the exact test says
// whether it is one; if it is not, the estimate cannot decide (false).
inline bool roundToOdd(Scaled est, std::uint64_t y, int q, int k, std::uint64_t& result) {
    if (est.fraction != 0) {
        result = est.integer | 1;
        return true;
    }
    result = est.integer;
    return scaledIsInteger(y, q, k);
}

// The choice among the candidates for the shortest decimal of c * 2^q (see chooseShortest):
// s = floor(v * 10^-k) or s + 1 (pickT), or when shorter, (s / 10 + upperIn) * 10.
struct Choice {
    std::uint64_t s;
    std::uint64_t s10;
    int k;
    unsigned pickT;
    unsigned upperIn;
    unsigned shorter;
};

// Shortest decimal of c * 2^q that reads back as this double; among the shortest, the one
// nearest the exact value (ties to an even last digit). `irregular`: c is 2^52 above the
// smallest binade, so the gap below is half the gap above. False when undecided (see above).
inline bool chooseShortest(std::uint64_t c, int q, bool irregular, Choice& ch) {
    const int k = irregular ? detail::floorLog10ThreeQuartersPow2(q) : detail::floorLog10Pow2(q);
    const int h = q + detail::floorLog2Pow10(-k) + 1;
    Pow10Entry g = pow10Entry(-k);
    g.lo += 1;
    if (g.lo == 0) g.hi += 1;

    // Units of 2^(q-2): v is 4c, the rounding interval is [4c - 2, 4c + 2] (or [4c - 1, ...]).
    const std::uint64_t cb = c << 2;
    const std::uint64_t cbl = cb - (irregular ? 1 : 2);
    const std::uint64_t cbr = cb + 2;
    const Scaled b = mulScaled(g, cb << h);
    const Scaled l = mulScaled(g, cbl << h);
    const Scaled r = mulScaled(g, cbr << h);
    std::uint64_t vb = b.integer | 1, vbl = l.integer | 1, vbr = r.integer | 1;
    if ((b.fraction == 0) | (l.fraction == 0) | (r.fraction == 0)) {  // exact or undecided
        if (!roundToOdd(b, cb, q, k, vb) || !roundToOdd(l, cbl, q, k, vbl) ||
            !roundToOdd(r, cbr, q, k, vbr))
            return false;
    }

    // Reading rounds ties to even: the interval ends belong to it only when c is even.
    const std::uint64_t open = c & 1;
    // The interval is at least one unit wide, so s = floor(v * 10^-k) or s + 1 lies in it;
    // when both do, take the nearer (quarter units above s, rounded to odd), ties to even.
    const std::uint64_t s = vb >> 2;
    const unsigned sIn = vbl + open <= (s << 2) ? 1 : 0;
    const unsigned tIn = ((s + 1) << 2) + open <= vbr ? 1 : 0;
    const std::uint64_t quarters = vb & 3;
    const unsigned nearerT = static_cast<unsigned>(quarters > 2) |
                             (static_cast<unsigned>(quarters == 2) & static_cast<unsigned>(s & 1));
    // It is under 10 units wide, so at most one multiple of 10 lies in it; if one does, that
    // is the shortest (when s >= 10: below, s and s + 1 have one digit each, as has 10).
    const std::uint64_t s10 = s / 10;
    const unsigned lowerIn = vbl + open <= s10 * 40 ? 1 : 0;
    const unsigned upperIn = (s10 + 1) * 40 + open <= vbr ? 1 : 0;
    // Bit operations rather than conditions: for full-precision data each choice is a coin
    // toss, and a mispredicted branch costs more than computing both sides.
    ch.s = s;
    ch.s10 = s10;
    ch.k = k;
    ch.pickT = tIn & ((sIn ^ 1) | nearerT);
    ch.upperIn = upperIn;
    ch.shorter = (s >= 10 ? 1 : 0) & (lowerIn ^ upperIn);
    return true;
}

inline Decimal chosenDecimal(const Choice& ch) {
    const std::uint64_t mask = 0 - static_cast<std::uint64_t>(ch.shorter);
    return {(((ch.s10 + ch.upperIn) * 10) & mask) | ((ch.s + ch.pickT) & ~mask), ch.k};
}

// Digits from std::to_chars, for the cases chooseShortest leaves undecided.
Decimal shortestDecimalFallback(double v) {
    char buf[40];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    Decimal dec{0, 0};
    const char* p = buf;
    int fracDigits = 0;
    bool afterPoint = false;
    for (; p != res.ptr && *p != 'e'; ++p) {
        if (*p == '.') {
            afterPoint = true;
        } else if (*p >= '0' && *p <= '9') {
            dec.digits = dec.digits * 10 + static_cast<std::uint64_t>(*p - '0');
            if (afterPoint) ++fracDigits;
        }
    }
    int exp10 = 0;
    std::from_chars(p + 1 + (p[1] == '+' ? 1 : 0), res.ptr, exp10);
    dec.exponent = exp10 - fracDigits;
    return dec;
}

// The exact decimal digits of c * 2^q (q > 0, value < 2^80), as printf("%.0f") would write.
char* writeExactInteger(char* p, std::uint64_t c, int q) {
    // Two 64-bit words; long division by 10^9 in 32-bit steps gives the digits in groups.
    std::uint64_t hi = q >= 64 ? c << (q - 64) : c >> (64 - q);
    std::uint64_t lo = q >= 64 ? 0 : c << q;
    std::uint32_t groups[4];
    int count = 0;
    while (hi != 0 || lo != 0) {
        std::uint64_t rem = 0;
        std::uint64_t parts[4] = {hi >> 32, hi & 0xffffffffu, lo >> 32, lo & 0xffffffffu};
        for (std::uint64_t& part : parts) {
            const std::uint64_t cur = (rem << 32) | part;
            part = cur / 1000000000u;
            rem = cur % 1000000000u;
        }
        hi = (parts[0] << 32) | parts[1];
        lo = (parts[2] << 32) | parts[3];
        groups[count++] = static_cast<std::uint32_t>(rem);
    }
    p = writeDigits(p, groups[count - 1], decimalLength(groups[count - 1]));
    for (int i = count - 2; i >= 0; --i) {
        std::memset(p, '0', 9);  // writeDigits writes only the digits the value has
        p = writeDigits(p, groups[i], 9);
    }
    return p;
}

inline void store8(char* p, std::uint64_t v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    v = __builtin_bswap64(v);
#endif
    std::memcpy(p, &v, 8);
}

// The eight digit characters of v < 10^8 (leading zeros included), first digit in the lowest
// byte: the two four-digit halves in 32-bit lanes, split into pairs in 16-bit lanes, then
// into digits in bytes. x * 10486 >> 20 is x / 100 for x < 10^4, and x * 103 >> 10 is x / 10
// for x < 100; no lane overflows into the next.
inline std::uint64_t eightDigits(std::uint32_t v) {
    // Each step "quotient | remainder << lane" written as (x << lane) - quotient * (divisor *
    // 2^lane - 1), the same value in fewer dependent steps.
    const std::uint64_t q4 = v / 10000;
    std::uint64_t y = (static_cast<std::uint64_t>(v) << 32) - q4 * ((10000ull << 32) - 1);
    std::uint64_t z = ((y * 10486) >> 20) & 0x0000007f0000007fu;
    y = (y << 16) - z * ((100u << 16) - 1);
    z = ((y * 103) >> 10) & 0x000f000f000f000fu;
    y = (y << 8) - z * ((10u << 8) - 1);
    return y + 0x3030303030303030u;
}

// The 64 bits of lo:hi (hi the more significant word) starting `bits` (0..63) up from lo's
// lowest bit; written so that bits == 0 needs no branch.
inline std::uint64_t funnel(std::uint64_t lo, std::uint64_t hi, int bits) {
    return (lo >> bits) | ((hi << 1) << (63 - bits));
}

// The 17 digit characters of d17 in [10^16, 10^17): the first, and two words of eight.
struct Digits17 {
    char first;
    std::uint64_t next8;
    std::uint64_t last8;
};

inline Digits17 digitsOf(std::uint64_t d17) {
    const std::uint64_t hi = d17 / 100000000u;  // these two in parallel: no chained divisions
    const std::uint64_t top = d17 / 10000000000000000u;
    return {static_cast<char>('0' + top),
            eightDigits(static_cast<std::uint32_t>(hi - top * 100000000u)),
            eightDigits(static_cast<std::uint32_t>(d17 - hi * 100000000u))};
}

#if defined(__GNUC__) || defined(__clang__)
#define OBC_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define OBC_ALWAYS_INLINE inline
#endif

// Lays out the digits (a string of 17, zeros after the significant ones), the first worth
// 10^x, as std::to_chars(double) does: plain decimal when that is not longer than scientific
// notation, else scientific with a signed exponent of at least two digits. With n significant
// digits, the last worth 10^e, and x = n - 1 + e (the scientific exponent): plain takes n + e
// characters for integers, n + 1 with the point inside, and n + 1 - x for 0.00ddd; scientific
// takes n, plus 1 for the point when n > 1, plus 4 (or 5 for |x| >= 100) for the exponent;
// the sign comes on top of either. So 100, 123456, 0.001, 0.25 and 1e+05, 1e-04, 1.5e+20,
// 5e-324. Integers from 2^53 up that come out plain (up to 10^22) are written with their
// exact digits, as std::to_chars does: the same length as the shortest digits padded with
// zeros, and the nearest string of that length.
//
// The string is held in registers and stored with fixed-size writes, without branches on the
// common paths; p needs 40 bytes of room, past the end of the text too. (Reading back
// characters just written, in pieces of other sizes, would stall the processor.)
OBC_ALWAYS_INLINE char* writeLayout(char* p, const Digits17& digits, int x, std::uint64_t c,
                                    int q) {
    const char first = digits.first;
    const std::uint64_t next8 = digits.next8, last8 = digits.last8;
    // n: 17 less the trailing '0' characters (the bytes at the top of last8, then next8).
    constexpr std::uint64_t kZeroChars = 0x3030303030303030u;
    const std::uint64_t lastNonZero = last8 ^ kZeroChars, nextNonZero = next8 ^ kZeroChars;
    const int zerosLast = lastNonZero != 0 ? countLeadingZeros(lastNonZero) >> 3 : 8;
    const int zerosNext = nextNonZero != 0 ? countLeadingZeros(nextNonZero) >> 3 : 8;
    const int n = 17 - (lastNonZero != 0 ? zerosLast : 8 + zerosNext);
    const int e = x - n + 1;

    const int plainLen = e >= 0 ? n + e : (x >= 0 ? n + 1 : n + 1 - x);
    const int sciLen = n + (n > 1 ? 1 : 0) + (x <= -100 || x >= 100 ? 5 : 4);
    if (plainLen <= sciLen) {
        if (e >= 0) {
            if (q > 0) return writeExactInteger(p, c, q);
            // An integer below 2^53, so at most 16 digits; the zeros are in the string.
            p[0] = first;
            store8(p + 1, next8);
            store8(p + 9, last8);
            return p + x + 1;
        }
        // d.ddd (the point after x + 1 <= 16 digits) or 0.ddd, 0.0ddd ... (here at most 3
        // zeros after the point: plainLen <= sciLen gives -x <= 4).
        // Positions by masks rather than conditions: compilers turn a chain of conditional
        // expressions back into branches, and whether |v| < 1 is a coin toss in real data.
        const int below1 = -static_cast<int>(x < 0);  // all ones or zero
        std::memcpy(p, "0.000000", 8);
        const int at = (1 - x) & below1;  // where the digit string goes
        p[at] = first;
        store8(p + at + 1, next8);
        store8(p + at + 9, last8);
        // The digits after the point, moved one place on: the string from `from` on.
        const int from = (x + 1) & ~below1;
        const int to = at | ((x + 2) & ~below1);
        const std::uint64_t w[5] = {static_cast<std::uint64_t>(first) | (next8 << 8),
                                    (next8 >> 56) | (last8 << 8), last8 >> 56, 0, 0};
        const int word = from >> 3, bits = (from & 7) * 8;
        store8(p + to, funnel(w[word], w[word + 1], bits));
        store8(p + to + 8, funnel(w[word + 1], w[word + 2], bits));
        p[(1 & below1) | ((x + 1) & ~below1)] = '.';
        return p + n + 1 - (x & below1);
    }
    p[0] = first;
    p[1] = '.';
    store8(p + 2, next8);
    store8(p + 10, last8);
    p += n > 1 ? n + 1 : 1;
    p[0] = 'e';
    p[1] = x < 0 ? '-' : '+';
    auto ax = static_cast<std::uint32_t>(x < 0 ? -x : x);
    if (ax >= 100) {
        p[2] = static_cast<char>('0' + ax / 100);
        write2(p + 3, ax % 100);
        return p + 5;
    }
    write2(p + 2, ax);
    return p + 4;
}

char* writeDecimal(char* p, Decimal dec, std::uint64_t c, int q) {
    // d17: the digits scaled into [10^16, 10^17); the first is worth 10^x.
    const int len = decimalLength(dec.digits);
    return writeLayout(p, digitsOf(dec.digits * kPow10U64[17 - len]), dec.exponent + len - 1, c, q);
}

// Writes the shortest round-trip text of v at p (at least 48 bytes); returns the end.
char* writeShortest(char* p, double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
    const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
    if (biased == 0x7ff) {
        if (fraction != 0) {
            std::memcpy(p, "nan", 3);
            return p + 3;
        }
        if ((bits >> 63) != 0) *p++ = '-';
        std::memcpy(p, "inf", 3);
        return p + 3;
    }
    if (biased == 0 && fraction == 0) {  // -0 too: it reads back equal and diffs stay quiet
        *p = '0';
        return p + 1;
    }
    *p = '-';
    p += bits >> 63;
    const std::uint64_t c = biased == 0 ? fraction : fraction | (std::uint64_t{1} << 52);
    const int q = biased == 0 ? -1074 : biased - 1075;
    Choice ch;
    if (!chooseShortest(c, q, fraction == 0 && biased > 1, ch))
        return writeDecimal(p, shortestDecimalFallback(std::fabs(v)), c, q);
    const Decimal dec = chosenDecimal(ch);
    if (biased == 0) return writeDecimal(p, dec, c, q);  // a subnormal's digits may be few
    // A normal double's decimal has 16 or 17 digits (s is in [2^52, 10 * 2^53)): scaling to
    // 17 is a selection, not a branch on a coin toss, nor a digit count.
    const std::uint64_t digits16 = dec.digits < kPow10U64[16] ? 1 : 0;
    return writeLayout(p, digitsOf(dec.digits * (1 + 9 * digits16)),
                       dec.exponent + 16 - static_cast<int>(digits16), c, q);
}

// ---------------------------------------------------------------------------------------------
// Parsing

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

inline std::string_view strip(std::string_view t) {
    while (!t.empty() && isBlank(t.front())) t.remove_prefix(1);
    while (!t.empty() && isBlank(t.back())) t.remove_suffix(1);
    return t;
}

inline bool isDigit(char c) {
    return static_cast<unsigned char>(c - '0') < 10;
}

// Eight bytes as a little-endian word: the first character in the lowest byte.
inline std::uint64_t load8(const char* p) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    v = __builtin_bswap64(v);
#endif
    return v;
}

inline std::uint64_t load4(const char* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    v = __builtin_bswap32(v);
#endif
    return v;
}

constexpr std::uint64_t kHighNibbles = 0xf0f0f0f0f0f0f0f0u;
constexpr std::uint64_t kThrees = 0x3030303030303030u;

// The value of eight digits given as byte values 0..9, the first in the lowest byte. First
// pairs: byte i becomes 10 d(i) + d(i+1), at most 99 (the even bytes are the pairs P0..P3).
// Then two products put P0 10^6 + P2 10^2 and P1 10^4 + P3 in bits 32..63, where they add
// up to the value (below 2^32; the low halves, P0 100 + P1, cannot carry into bit 32).
inline std::uint64_t eightDigitValues(std::uint64_t v) {
    v = v * 10 + (v >> 8);
    const std::uint64_t even = v & 0x000000ff000000ffu, odd = (v >> 16) & 0x000000ff000000ffu;
    return (even * (100 + (1000000ull << 32)) + odd * (1 + (10000ull << 32))) >> 32;
}

// All eight bytes in '0'..'9'?
inline bool allEightDigits(std::uint64_t v) {
    return ((v & kHighNibbles) | (((v + 0x0606060606060606u) & kHighNibbles) >> 4)) ==
           0x3333333333333333u;
}

// All ones when b, else zero: for selections that compilers would otherwise make branches.
inline std::uint64_t allOnesIf(bool b) {
    return 0 - static_cast<std::uint64_t>(b);
}

// The high nibble of each byte of v that is not a digit ('0'..'9'), zero for digits: a byte is
// a digit when its high nibble is 3 both as it is and after adding 6. (A carry out of a byte
// comes only from a byte >= 0xfa, not a digit, and only disturbs the bytes after it.)
inline std::uint64_t nonDigits(std::uint64_t v) {
    return ((v & kHighNibbles) ^ kThrees) | (((v + 0x0606060606060606u) & kHighNibbles) ^ kThrees);
}

constexpr std::uint64_t kLowNibbles = 0x0f0f0f0f0f0f0f0fu;

// All bytes from the (8 - k)-th on: the last k characters of a little-endian word (k <= 8).
inline std::uint64_t lastBytesMask(std::size_t k) {
    return (~std::uint64_t{0} << ((64 - 8 * k) & 63)) & allOnesIf(k != 0);
}

// The field's bytes as a little-endian word, for fields under 8 bytes (the rest zero), in
// two overlapping loads where it can.
inline std::uint64_t loadShortField(const char* b, std::size_t n) {
    if (n >= 4) return load4(b) | (load4(b + n - 4) << (8 * (n - 4)));  // shared bytes agree
    if (n == 0) return 0;
    const auto byte = [b](std::size_t i) {
        return static_cast<std::uint64_t>(static_cast<unsigned char>(b[i]));
    };
    return byte(0) | (byte(n / 2) << (8 * (n / 2))) | (byte(n - 1) << (8 * (n - 1)));
}

constexpr double kExactPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// w * 10^q correctly rounded, when that is a normal double and the 192-bit estimate decides
// it (see the top of the file). w != 0.
OBC_ALWAYS_INLINE bool eiselLemireInRange(std::uint64_t w, int q, bool negative, double& out) {
    const int lz = countLeadingZeros(w);
    const std::uint64_t wn = w << lz;  // in [2^63, 2^64)
    const Pow10Entry& t = pow10Entry(q);
    // Z = wn * T(q) = z2:z1:z0 (192 bits); the exact product E = wn * 10^q * 2^(127 - B(q))
    // satisfies Z <= E < Z + 2^64, and E == Z when T(q) is exact.
    const Product192 z = mul64x128(wn, t.hi, t.lo);
    const std::uint64_t z2 = z.top, z1 = z.mid, z0 = z.low;
    // Unless z1 is all ones, adding less than 2^64 cannot reach z2: the 53 bits, the rounding
    // bit and the sticky bits above z0 are those of E.
    if (z1 == ~std::uint64_t{0}) return false;
    const auto top = static_cast<int>(z2 >> 63);
    const int shift = 9 + top;  // keep 54 bits: 53 and the rounding bit
    const std::uint64_t m54 = z2 >> shift;
    std::uint64_t m = m54 >> 1;
    // Round up when the rounding bit is set and E is above the midpoint: some lower bit is set,
    // or T(q) is inexact (then E > Z), or z0 != 0; exactly on it, ties to even. Computed
    // without branches: the rounding bit is a coin toss.
    const std::uint64_t below = (z2 & ((std::uint64_t{1} << shift) - 1)) | z1 | z0;
    const unsigned inexactT =
        static_cast<unsigned>(q < 0) | static_cast<unsigned>(q > kPow10LastExact);
    const std::uint64_t up =
        (m54 & 1) & (static_cast<std::uint64_t>(below != 0) | inexactT | (m & 1));
    m += up;
    const std::uint64_t carry = m >> 53;  // rounded up to 2^53
    m >>= carry;
    const int biased = 2 + shift + detail::floorLog2Pow10(q) - lz + 1075 + static_cast<int>(carry);
    if (biased < 1 || biased > 2046) return false;  // subnormal, zero or overflow: the slow path
    const std::uint64_t bits = (static_cast<std::uint64_t>(biased) << 52) |
                               (m & ((std::uint64_t{1} << 52) - 1)) |
                               (static_cast<std::uint64_t>(negative) << 63);
    std::memcpy(&out, &bits, sizeof out);
    return true;
}

bool eiselLemire(std::uint64_t w, std::int64_t q, bool negative, double& out) {
    if (q < kPow10Min || q > 308) return false;
    return eiselLemireInRange(w, static_cast<int>(q), negative, out);
}

// w * 10^q for the exact decimal w (w != 0) of at most 19 digits.
OBC_ALWAYS_INLINE bool decimalToDouble(std::uint64_t w, std::int64_t q, int digits, bool negative,
                                       double& out) {
#if FLT_EVAL_METHOD == 0
    // Clinger: w and 10^|q| are exact doubles, and one IEEE operation rounds correctly.
    // (Only for at most 15 digits, so that the choice follows the data's kind rather than
    // each number's size.)
    if (digits <= 15 && q >= -22 && q <= 22) {
        auto d = static_cast<double>(w);
        d = q < 0 ? d / kExactPow10[-q] : d * kExactPow10[q];
        out = negative ? -d : d;
        return true;
    }
#else
    (void)digits;
#endif
    return q >= -19 && q <= 0 ? eiselLemireInRange(w, static_cast<int>(q), negative, out)
                              : eiselLemire(w, q, negative, out);
}

// The first 19 significant digits of the mantissa text [p, end) (digits and at most one '.'),
// the power of ten that goes with them, and whether a nonzero digit was left out.
void scanManyDigits(const char* p, const char* end, std::uint64_t& w, std::int64_t& exp10,
                    bool& truncated) {
    w = 0;
    exp10 = 0;
    truncated = false;
    int taken = 0;
    bool afterPoint = false;
    for (; p != end; ++p) {
        if (*p == '.') {
            afterPoint = true;
            continue;
        }
        const auto d = static_cast<std::uint64_t>(*p - '0');
        if (taken < 19) {
            if (afterPoint) --exp10;
            if (w == 0 && d == 0) continue;  // a leading zero
            w = w * 10 + d;
            ++taken;
        } else {
            if (!afterPoint) ++exp10;
            if (d != 0) truncated = true;
        }
    }
}

// Appends the digits at p to w (wrapping when there are more than 19; the caller rescans).
inline const char* scanDigits(const char* p, const char* end, std::uint64_t& w) {
    while (end - p >= 8) {
        const std::uint64_t v = load8(p);
        if (!allEightDigits(v)) break;
        w = w * 100000000u + eightDigitValues(v - kThrees);
        p += 8;
    }
    while (p != end && isDigit(*p)) {
        w = w * 10 + static_cast<std::uint64_t>(*p - '0');
        ++p;
    }
    return p;
}

// Any text of the form -?digits[.digits][(e|E)[+-]digits] (with at least one digit in the
// mantissa) whose value is a normal double or zero. False for anything else, which the
// caller hands to std::from_chars.
bool parseDoubleGeneral(const char* p, const char* end, double& out) {
    bool negative = false;
    if (p != end && *p == '-') {
        negative = true;
        ++p;
    }
    const char* const mantissa = p;
    std::uint64_t w = 0;
    p = scanDigits(p, end, w);
    std::int64_t digits = p - mantissa;
    std::int64_t fracDigits = 0;
    if (p != end && *p == '.') {
        ++p;
        const char* const frac = p;
        p = scanDigits(p, end, w);
        fracDigits = p - frac;
        digits += fracDigits;
    }
    if (digits == 0) return false;
    const char* const mantissaEnd = p;
    std::int64_t exp10 = 0;
    if (p != end && (*p == 'e' || *p == 'E')) {
        ++p;
        bool negExp = false;
        if (p != end && (*p == '+' || *p == '-')) {
            negExp = *p == '-';
            ++p;
        }
        if (p == end || !isDigit(*p)) return false;
        for (; p != end && isDigit(*p); ++p) {
            exp10 = exp10 * 10 + (*p - '0');
            if (exp10 > 100000000) return false;  // far outside the range (or absurdly long)
        }
        if (negExp) exp10 = -exp10;
    }
    if (p != end) return false;

    if (digits <= 19) {
        if (w == 0) {
            out = negative ? -0.0 : 0.0;
            return true;
        }
        return decimalToDouble(w, exp10 - fracDigits, static_cast<int>(digits), negative, out);
    }

    std::int64_t q = 0;
    bool truncated = false;
    scanManyDigits(mantissa, mantissaEnd, w, q, truncated);
    if (w == 0) {
        out = negative ? -0.0 : 0.0;
        return true;
    }
    q += exp10;
    if (!truncated) return eiselLemire(w, q, negative, out);
    // The value lies strictly between w * 10^q and (w + 1) * 10^q (w + 1 <= 10^19 < 2^64).
    double lower, upper;
    if (!eiselLemire(w, q, negative, lower) || !eiselLemire(w + 1, q, negative, upper))
        return false;
    if (lower != upper) return false;
    out = lower;
    return true;
}

// A mantissa in the common shapes: -?d{1,7}.d* in 9 or more bytes with at most 19 digits,
// or -?d*[.d*] in under 9 bytes; from a few whole-word loads, with few data-dependent
// branches. The value is w * 10^-fracDigits.
struct Mantissa {
    std::uint64_t w;
    int fracDigits;
    int digits;
};

inline bool parseMantissa(const char* b, std::size_t size, std::size_t neg, Mantissa& m) {
    if (size >= 9) {
        // The first word after the sign holds the integer digits, the point and the first
        // fraction digits. Moving the integer digits up one byte over the point leaves an
        // 8-digit string (a leading zero, then 7 digits); the rest of the field, from a fixed
        // offset, is more fraction digits. So no load waits for where the point is.
        // (Words are loaded for both places the sign may shift them to, and then chosen:
        // that saves waiting for the first byte before loading.)
        const std::uint64_t head = neg != 0 ? load8(b + 1) : load8(b);
        const std::uint64_t headNonDigits = nonDigits(head);
        if (headNonDigits == 0) return false;
        const int point = countTrailingZeros(headNonDigits) >> 3;
        if (point == 0 || ((head >> (8 * point)) & 0xff) != '.' ||
            (headNonDigits >> (8 * point) >> 8) != 0)
            return false;
        // The point's byte is 0x10 in headNonDigits: its lowest bit, 4 bits down, is the
        // lowest bit of the point's byte, and less 1 the mask of the bytes before it.
        const std::uint64_t intMask = ((headNonDigits & (0 - headNonDigits)) >> 4) - 1;
        const std::uint64_t joined = ((head & intMask) << 8) | (head & ~intMask & ~(intMask << 8));
        const std::size_t rest = size - neg - 8;  // digits after the first word
        if (rest > 12) return false;              // over 19 digits: the general path
        // The rest: a full word at a fixed offset when there are 8 or more, and the last
        // rest % 8 characters. (Masks, not conditions: the count varies from one number to
        // the next, and branches on it would be mispredicted.)
        const std::uint64_t useMid = allOnesIf(rest >= 8);
        const std::uint64_t tailMask = lastBytesMask(rest & 7);
        const std::uint64_t mid = neg != 0 ? load8(b + std::min<std::size_t>(9, size - 8))
                                           : load8(b + std::min<std::size_t>(8, size - 8));
        const std::uint64_t tail = load8(b + size - 8);
        if (((nonDigits(mid) & useMid) | (nonDigits(tail) & tailMask)) != 0) return false;
        m.w = eightDigitValues(joined & kLowNibbles) * kPow10U64[rest] +
              (eightDigitValues(mid & kLowNibbles) & useMid) * kPow10U64[(rest - 8) & useMid] +
              eightDigitValues(tail & kLowNibbles & tailMask);
        m.fracDigits = 7 - point + static_cast<int>(rest);
        m.digits = 7 + static_cast<int>(rest);
        return true;
    }
    // Under 9 bytes: the whole field in one word; digits, then maybe a point and digits.
    const std::uint64_t field = loadShortField(b, size) >> (8 * neg);
    const std::size_t len = size - neg;
    const std::uint64_t fieldNonDigits = nonDigits(field) & ~lastBytesMask(8 - len);
    std::size_t intDigits = len;
    std::size_t fracDigits = 0;
    std::uint64_t fraction = 0;
    if (fieldNonDigits != 0) {
        intDigits = static_cast<std::size_t>(countTrailingZeros(fieldNonDigits) >> 3);
        if (((field >> (8 * intDigits)) & 0xff) != '.') return false;
        fracDigits = len - intDigits - 1;
        fraction = intDigits + 1 < 8 ? field >> (8 * (intDigits + 1)) : 0;
        if ((nonDigits(fraction) & ~lastBytesMask(8 - fracDigits)) != 0) return false;
    }
    if (intDigits == 0 && fracDigits == 0) return false;
    m.w = eightDigitValues(((field & kLowNibbles) << ((64 - 8 * intDigits) & 63)) &
                           lastBytesMask(intDigits)) *
              kPow10U64[fracDigits] +
          eightDigitValues(((fraction & kLowNibbles) << ((64 - 8 * fracDigits) & 63)) &
                           lastBytesMask(fracDigits));
    m.fracDigits = static_cast<int>(fracDigits);
    m.digits = static_cast<int>(intDigits + fracDigits);
    return true;
}

// The bytes of v equal to c, as their top bit. (Exact for the lowest such byte; a borrow can
// mark a byte above a true match, which callers do not look at.)
inline std::uint64_t bytesEqual(std::uint64_t v, char c) {
    const std::uint64_t t = v ^ (0x0101010101010101u * static_cast<unsigned char>(c));
    return (t - 0x0101010101010101u) & ~t & 0x8080808080808080u;
}

// The common shapes: a mantissa as above, optionally with an exponent of at most three
// digits among the last 8 bytes (1e-05, 2.5e+20, 1E5). Anything else returns false, for
// parseDoubleGeneral.
inline bool parseDoubleCommon(const char* b, std::size_t size, double& out) {
    const std::size_t neg = b[0] == '-' ? 1 : 0;
    // Where the last 8 bytes (or the whole short field) hold an 'e' or 'E' (with the 0x20
    // bit set, 'E' reads as 'e' while digits, signs and the point do not change).
    const std::uint64_t last =
        size >= 8 ? load8(b + size - 8) : loadShortField(b, size) << (8 * (8 - size));
    const std::uint64_t es = bytesEqual(last | 0x2020202020202020u, 'e');
    std::size_t mantissaSize = size;
    int exp10 = 0;
    if (es != 0) {  // rare in most data, so a branch that predicts well
        const std::size_t at = size - 8 + static_cast<std::size_t>(countTrailingZeros(es) >> 3);
        std::size_t i = at + 1;
        const bool negExp = i < size && b[i] == '-';
        if (i < size && (b[i] == '-' || b[i] == '+')) ++i;
        if (i == size || size - i > 3) return false;
        for (; i < size; ++i) {
            if (!isDigit(b[i])) return false;
            exp10 = exp10 * 10 + (b[i] - '0');
        }
        if (negExp) exp10 = -exp10;
        mantissaSize = at;
        if (mantissaSize <= neg) return false;
    }
    Mantissa m;
    if (!parseMantissa(b, mantissaSize, neg, m)) return false;
    if (m.w == 0) {
        out = neg != 0 ? -0.0 : 0.0;
        return true;
    }
    return decimalToDouble(m.w, exp10 - m.fracDigits, m.digits, neg != 0, out);
}

ParseStatus parseDoubleSlow(std::string_view text, double& out) {
    const char* first = text.data();
    const char* last = first + text.size();
    auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
    if (ec == std::errc::result_out_of_range) return ParseStatus::out_of_range;
    if (ec != std::errc() || ptr != last) return ParseStatus::not_a_number;
    return ParseStatus::ok;
}

}  // namespace

const char* skipDigits(const char* p, const char* end) {
    while (end - p >= 8 && allEightDigits(load8(p))) p += 8;
    while (p != end && isDigit(*p)) ++p;
    return p;
}

ParseStatus parseDouble(std::string_view text, double& out) {
    text = strip(text);
    if (text.empty()) return ParseStatus::empty;
    if (text.front() == '+') {
        text.remove_prefix(1);
        if (text.empty() || text.front() == '-' || text.front() == '+')
            return ParseStatus::not_a_number;
    }
    const char* const first = text.data();
    const char* const last = first + text.size();
    if (parseDoubleCommon(first, text.size(), out) || parseDoubleGeneral(first, last, out))
        return ParseStatus::ok;
    return parseDoubleSlow(text, out);
}

ParseStatus parseInt(std::string_view text, long long& out) {
    text = strip(text);
    if (text.empty()) return ParseStatus::empty;
    if (text.front() == '+') text.remove_prefix(1);
    const char* first = text.data();
    const char* last = first + text.size();
    auto [ptr, ec] = std::from_chars(first, last, out);
    if (ec == std::errc::result_out_of_range) return ParseStatus::out_of_range;
    if (ec != std::errc() || ptr != last) return ParseStatus::not_a_number;
    return ParseStatus::ok;
}

char* writeNumber(char* at, double value) {
    return writeShortest(at, value);
}

void appendNumber(std::string& out, double value) {
    char buf[kNumberRoom];
    const char* end = writeShortest(buf, value);
    out.append(buf, static_cast<std::size_t>(end - buf));
}

void appendNumber(std::string& out, long long value) {
    char buf[24];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, ptr);
}

std::string formatNumber(double value) {
    std::string s;
    appendNumber(s, value);
    return s;
}

std::string formatFixed(double value, int decimals) {
    if (std::isnan(value)) return "nan";
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "-0.000"
    char buf[64];
    auto [ptr, ec] =
        std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    if (ec != std::errc()) return formatNumber(value);
    return std::string(buf, ptr);
}

std::string quoteForMessage(std::string_view text, std::size_t max_len) {
    std::string q = "'";
    std::size_t n = 0;
    for (unsigned char c : text) {
        if (n++ == max_len) {
            q += "...";
            break;
        }
        if (c >= 0x20 && c < 0x7f && c != '\'' && c != '\\') {
            q += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            q += buf;
        }
    }
    q += "'";
    return q;
}

}  // namespace obc
