#include "obc/input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "obc/error.hpp"
#include "obc/numbers.hpp"

namespace obc {

namespace {
constexpr std::size_t kBufferBytes = 2 * kMaxLineBytes;
constexpr std::size_t kReadBytes = 128 * 1024;
}

std::unique_ptr<InputFile> InputFile::open(const std::string& path) {
    std::unique_ptr<InputFile> f(new InputFile());
    f->path_ = path;
    f->name_ = path == "-" ? "<stdin>" : path;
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
    }
    f->cap_ = kBufferBytes;
    f->buf_.reset(new char[f->cap_]);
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
    if (owns_fd_ && fd_ >= 0) ::close(fd_);
}

bool InputFile::fill() {
    if (eof_) return false;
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
        if (std::memchr(line.data(), '\0', line.size()) != nullptr)
            throwDataError(in_.name(), line_no_, "line", "binary data (a NUL byte)",
                           "expected text", "is this the right file?");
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
