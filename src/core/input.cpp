#include "obc/input.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>

#include "obc/error.hpp"
#include "obc/numbers.hpp"

namespace obc {

namespace {
constexpr std::size_t kBufferBytes = 2 * kMaxLineBytes;
constexpr std::size_t kReadBytes = 128 * 1024;
constexpr std::size_t kMapMinBytes = std::size_t{1} << 20;  // smaller files are read
constexpr std::size_t kReleaseBytes = std::size_t{2} << 20;  // let go of read pages this often

// Mapped files, for the SIGBUS handler: a file that shrinks under its mapping makes the
// system send SIGBUS on the first access past its new end. The handler puts zero pages there
// instead and marks the file, so that reading goes on, finds NUL bytes, and the reader
// reports the change as an error.
struct MapSlot {
    std::atomic<std::uintptr_t> begin{0}, end{0};  // [begin, end) page-rounded; 0: free
    std::atomic<bool> shrank{false};
};
constexpr int kMapSlots = 64;  // more files mapped at once are read instead
MapSlot g_map_slots[kMapSlots];
struct sigaction g_previous_sigbus;
std::once_flag g_sigbus_installed;
std::uintptr_t g_page_bytes = 4096;  // set before the handler is installed (sysconf is not for handlers)

void onSigbus(int sig, siginfo_t* info, void* context) {
    const auto addr = reinterpret_cast<std::uintptr_t>(info->si_addr);
    for (MapSlot& slot : g_map_slots) {
        const std::uintptr_t begin = slot.begin.load(std::memory_order_acquire);
        const std::uintptr_t end = slot.end.load(std::memory_order_acquire);
        if (begin == 0 || addr < begin || addr >= end) continue;
        const std::uintptr_t page = addr & ~(g_page_bytes - 1);
        ::mmap(reinterpret_cast<void*>(page), end - page, PROT_READ,
               MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
        slot.shrank.store(true, std::memory_order_release);
        return;  // the access is made again, and reads zeros
    }
    // Not one of ours: as it would have been without this handler.
    if (g_previous_sigbus.sa_flags & SA_SIGINFO) {
        if (g_previous_sigbus.sa_sigaction != nullptr) {
            g_previous_sigbus.sa_sigaction(sig, info, context);
            return;
        }
    } else if (g_previous_sigbus.sa_handler != SIG_DFL && g_previous_sigbus.sa_handler != SIG_IGN) {
        g_previous_sigbus.sa_handler(sig);
        return;
    }
    ::signal(SIGBUS, SIG_DFL);  // the access is made again and ends the process as usual
}

void installSigbusHandler() {
    g_page_bytes = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    struct sigaction sa {};
    sa.sa_sigaction = onSigbus;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGBUS, &sa, &g_previous_sigbus);
}

// Maps a regular file whole; false when it is small, or mapping is not possible (the file
// is then read with read(2)).
bool mapFile(int fd, std::uint64_t size, const char*& base, int& slot_index) {
    if (size < kMapMinBytes || size > static_cast<std::uint64_t>(SIZE_MAX / 2)) return false;
    const auto length = static_cast<std::size_t>(size);
    int free_slot = -1;
    for (int i = 0; i < kMapSlots && free_slot < 0; ++i) {
        std::uintptr_t expected = 0;
        if (g_map_slots[i].begin.compare_exchange_strong(expected, 1)) free_slot = i;  // reserved
    }
    if (free_slot < 0) return false;
    std::call_once(g_sigbus_installed, installSigbusHandler);
    void* m = ::mmap(nullptr, length, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
        g_map_slots[free_slot].begin.store(0);
        return false;
    }
    ::madvise(m, length, MADV_SEQUENTIAL);
    const std::uintptr_t page = g_page_bytes;
    MapSlot& slot = g_map_slots[free_slot];
    slot.shrank.store(false);
    slot.end.store((reinterpret_cast<std::uintptr_t>(m) + length + page - 1) & ~(page - 1));
    slot.begin.store(reinterpret_cast<std::uintptr_t>(m), std::memory_order_release);
    base = static_cast<const char*>(m);
    slot_index = free_slot;
    return true;
}

}  // namespace

std::unique_ptr<InputFile> InputFile::open(const std::string& path) {
    std::unique_ptr<InputFile> f(new InputFile());
    f->path_ = path;
    f->name_ = path == "-" ? "<stdin>" : path;
    std::uint64_t size = 0;  // [bytes] of a regular file
    if (path == "-") {
        f->fd_ = STDIN_FILENO;
    } else {
        f->fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (f->fd_ < 0)
            throw Error(ExitCode::no_input,
                        "cannot open input '" + path + "': " + std::strerror(errno));
        f->owns_fd_ = true;
        struct stat st {};
        if (::fstat(f->fd_, &st) == 0 && S_ISDIR(st.st_mode))
            throw Error(ExitCode::no_input, "cannot open input '" + path + "': it is a directory");
        f->regular_ = S_ISREG(st.st_mode);
        size = static_cast<std::uint64_t>(st.st_size);
    }
    f->cap_ = kBufferBytes;
    if (f->regular_ && mapFile(f->fd_, size, f->base_, f->map_slot_)) {
        f->map_size_ = static_cast<std::size_t>(size);
        return f;
    }
    f->buf_.reset(new char[f->cap_]);
    f->base_ = f->buf_.get();
    return f;
}

std::unique_ptr<InputFile> InputFile::fromMemory(std::string_view bytes, std::string name) {
    std::unique_ptr<InputFile> f(new InputFile());
    f->path_ = name;
    f->name_ = std::move(name);
    f->from_memory_ = true;
    f->memory_ = bytes;
    f->memory_all_ = bytes;
    // Smaller than a line may be long, yet larger than the whole input: never full.
    f->cap_ = std::min(kBufferBytes, bytes.size() + 1);
    f->buf_.reset(new char[f->cap_]);
    f->base_ = f->buf_.get();
    return f;
}

std::unique_ptr<InputFile> InputFile::reopen() const {
    if (from_memory_) return fromMemory(memory_all_, name_);
    if (isStdin()) return nullptr;
    struct stat st {};
    if (::stat(path_.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return nullptr;
    return open(path_);
}

InputFile::~InputFile() {
    if (map_slot_ >= 0) {
        MapSlot& slot = g_map_slots[map_slot_];
        const std::uintptr_t end = slot.end.exchange(0);  // the handler no longer matches it
        ::munmap(const_cast<char*>(base_), end - reinterpret_cast<std::uintptr_t>(base_));
        slot.begin.store(0, std::memory_order_release);  // free again
    }
    if (owns_fd_ && fd_ >= 0) ::close(fd_);
}

void InputFile::checkUnchanged() const {
    if (map_slot_ < 0) return;
    struct stat st {};
    const bool shrank = g_map_slots[map_slot_].shrank.load(std::memory_order_acquire) ||
                        (::fstat(fd_, &st) == 0 && static_cast<std::uint64_t>(st.st_size) < map_size_);
    if (shrank)
        throw Error(ExitCode::io, "cannot read '" + name_ + "': it shrank from " +
                                      std::to_string(map_size_) + " bytes while being read");
}

bool InputFile::fill() {
    if (eof_) return false;
    if (map_size_ > 0) {  // a mapped file: move the window's end on
        checkUnchanged();
        if (end_ - begin_ >= cap_) return false;  // full: the caller's line or token is too long
        if (begin_ - released_ >= kReleaseBytes) {  // let go of the pages read
            const std::size_t upto = begin_ & ~static_cast<std::size_t>(g_page_bytes - 1);
            ::madvise(const_cast<char*>(base_) + released_, upto - released_, MADV_DONTNEED);
            released_ = upto;
        }
        const std::size_t n = std::min({kReadBytes, map_size_ - end_, cap_ - (end_ - begin_)});
        if (n == 0) {
            eof_ = true;
            return false;
        }
        end_ += n;
        total_ += n;
        return true;
    }
    if (begin_ > 0) {
        std::memmove(buf_.get(), buf_.get() + begin_, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
    }
    if (end_ == cap_) return false;  // full: the caller's line or token is too long
    std::size_t room = cap_ - end_;
    if (from_memory_) {
        std::size_t n = std::min(room, memory_.size());
        std::memcpy(buf_.get() + end_, memory_.data(), n);
        memory_.remove_prefix(n);
        end_ += n;
        total_ += n;
        if (n == 0) eof_ = true;
        return n > 0;
    }
    for (;;) {
        // At most kReadBytes at a time: the bytes just read are parsed while still in the
        // processor's cache, and a pipe returns what it has anyway.
        ssize_t n = ::read(fd_, buf_.get() + end_, std::min(room, kReadBytes));
        if (n > 0) {
            end_ += static_cast<std::size_t>(n);
            total_ += static_cast<std::uint64_t>(n);
            return true;
        }
        if (n == 0) {
            eof_ = true;
            return false;
        }
        if (errno == EINTR) {
            checkInterrupted();
            continue;
        }
        throw Error(ExitCode::io, "cannot read '" + name_ + "': " + std::strerror(errno));
    }
}

std::string_view InputFile::peek(std::size_t n) {
    n = std::min(n, cap_);
    while (end_ - begin_ < n && fill()) {
    }
    return buffered().substr(0, std::min(n, end_ - begin_));
}

std::string_view InputFile::peekLines(std::size_t lines, std::size_t n) {
    n = std::min(n, cap_);
    auto enough = [&] {
        std::string_view b = buffered();
        if (b.size() >= n) return true;
        return static_cast<std::size_t>(std::count(b.begin(), b.end(), '\n')) >= lines;
    };
    while (!enough() && fill()) {
    }
    return buffered().substr(0, std::min(n, end_ - begin_));
}

bool LineReader::next(std::string_view& line) {
    for (;;) {
        std::string_view data = in_.buffered();
        const void* nl = std::memchr(data.data(), '\n', data.size());
        std::size_t len;
        if (nl != nullptr &&
            static_cast<std::size_t>(static_cast<const char*>(nl) - data.data()) <= kMaxLineBytes) {
            len = static_cast<std::size_t>(static_cast<const char*>(nl) - data.data());
            terminated_ = true;
        } else if (data.size() >= kMaxLineBytes) {
            in_.checkUnchanged();
            throwDataError(in_.name(), line_no_ + 1, "line",
                           "longer than " + std::to_string(kMaxLineBytes) + " bytes",
                           "the readers accept lines up to that length",
                           "is this a text file of the format given?");
        } else if (in_.fill()) {
            continue;
        } else {
            data = in_.buffered();  // end of input: what is left is an unterminated last line
            if (data.empty()) return false;
            len = data.size();
            terminated_ = false;
        }
        line = data.substr(0, len);
        in_.consume(terminated_ ? len + 1 : len);
        ++line_no_;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (!bom_checked_) {
            bom_checked_ = true;
            if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        }
        if (std::memchr(line.data(), '\0', line.size()) != nullptr) {
            in_.checkUnchanged();
            throwDataError(in_.name(), line_no_, "line", "binary data (a NUL byte)",
                           "expected text", "is this the right file?");
        }
        return true;
    }
}

void splitFields(std::string_view line, char sep, std::vector<std::string_view>& fields) {
    fields.clear();
    std::size_t start = 0;
    for (;;) {
        std::size_t pos = line.find(sep, start);
        if (pos == std::string_view::npos) {
            fields.push_back(line.substr(start));
            return;
        }
        fields.push_back(line.substr(start, pos - start));
        start = pos + 1;
    }
}

void splitBlanks(std::string_view line, std::vector<std::string_view>& fields) {
    fields.clear();
    std::size_t i = 0, n = line.size();
    while (i < n) {
        while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        std::size_t s = i;
        while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > s) fields.push_back(line.substr(s, i - s));
    }
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::string extensionOf(const std::string& path) {
    std::size_t slash = path.find_last_of('/');
    std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace obc
