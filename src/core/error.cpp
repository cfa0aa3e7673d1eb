#include "obc/error.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>

namespace obc {

namespace {
std::string composeMessage(const DataErrorInfo& i) {
    std::string m;
    if (!i.file.empty()) {
        m += i.file;
        if (i.line > 0) m += ":" + std::to_string(i.line);
        m += ": ";
    }
    m += i.quantity;
    if (!i.value.empty()) m += " is " + i.value;
    if (!i.bound.empty()) m += (i.quantity.empty() ? "" : ": ") + i.bound;
    if (!i.hint.empty()) m += "; " + i.hint;
    return m;
}

/// Start of the character that holds byte `i` (continuation bytes belong to the one before).
std::size_t charStart(std::string_view s, std::size_t i) {
    std::size_t k = i;
    while (k > 0 && i - k < 3 && (static_cast<unsigned char>(s[k]) & 0xC0u) == 0x80u) --k;
    return (static_cast<unsigned char>(s[k]) & 0xC0u) == 0x80u ? i : k;
}

void appendEscaped(std::string& out, std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const std::size_t n = utf8SequenceLength(s, i);
        if (n == 0 || c < 0x20 || c == 0x7f) {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
            ++i;
            continue;
        }
        out.append(s.substr(i, n));
        i += n;
    }
}

// The pending signal: set by the handler, read by every thread of the run (the readers', the
// fitting's and the writers'), so an atomic rather than a volatile sig_atomic_t, whose reads
// from other threads race; a lock-free atomic is safe in a signal handler.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

extern "C" void onSignal(int sig) { g_signal.store(sig, std::memory_order_relaxed); }
}  // namespace

std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
    auto at = [&](std::size_t k) -> unsigned { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
    auto cont = [&](std::size_t k) { return (at(k) & 0xC0u) == 0x80u; };
    const unsigned c = at(i), c1 = at(i + 1);
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) return cont(i + 1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF) {
        if (!cont(i + 1) || !cont(i + 2)) return 0;
        if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 > 0x9F)) return 0;  // overlong, surrogate
        return 3;
    }
    if (c >= 0xF0 && c <= 0xF4) {
        if (!cont(i + 1) || !cont(i + 2) || !cont(i + 3)) return 0;
        if ((c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 > 0x8F)) return 0;  // overlong, > U+10FFFF
        return 4;
    }
    return 0;
}

bool isValidUtf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8SequenceLength(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

std::string forTerminal(std::string_view m) {
    constexpr std::size_t kLongRun = 200, kHead = 120, kTail = 40;
    std::string out;
    out.reserve(std::min<std::size_t>(m.size(), 4096) + 16);
    std::size_t i = 0;
    while (i < m.size()) {
        std::size_t end = i;
        while (end < m.size() && m[end] != ' ') ++end;
        const std::string_view run = m.substr(i, end - i);
        if (run.size() > kLongRun) {
            appendEscaped(out, run.substr(0, charStart(run, kHead)));
            out += "...";
            appendEscaped(out, run.substr(charStart(run, run.size() - kTail)));
        } else {
            appendEscaped(out, run);
        }
        if (end < m.size()) out += ' ';
        i = end + 1;
    }
    return out;
}

DataError::DataError(DataErrorInfo info)
    : Error(ExitCode::data, composeMessage(info)), info_(std::move(info)) {}

void throwDataError(const std::string& file, std::int64_t line, std::string quantity,
                    std::string value, std::string bound, std::string hint) {
    throw DataError(DataErrorInfo{file, line, std::move(quantity), std::move(value),
                                  std::move(bound), std::move(hint)});
}

void installSignalHandlers() {
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a blocking read returns EINTR and the flag is seen
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);  // a closed pipe shows up as EPIPE on write
}

bool interruptRequested() { return g_signal.load(std::memory_order_relaxed) != 0; }

void checkInterrupted() {
    if (g_signal.load(std::memory_order_relaxed) != 0) throw Interrupted();
}

}  // namespace obc
