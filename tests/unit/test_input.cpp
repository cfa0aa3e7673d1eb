// Tests of src/core/input.cpp: the bounded line reader, over memory, read files and mapped files.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "obc/input.hpp"

using namespace obc;

namespace {
std::vector<std::string> lines(const std::string& bytes, std::vector<bool>* terminated = nullptr) {
    auto in = InputFile::fromMemory(bytes, "mem");
    LineReader r(*in);
    std::vector<std::string> out;
    std::string_view l;
    while (r.next(l)) {
        out.emplace_back(l);
        if (terminated) terminated->push_back(r.lastLineTerminated());
    }
    return out;
}

// A file in the temporary folder, removed at the end of the test.
struct TempFile {
    std::string path;
    explicit TempFile(const std::string& bytes) {
        const char* dir = std::getenv("TMPDIR");
        path = std::string(dir && *dir ? dir : "/tmp") + "/obc-test-input-XXXXXX";
        const int fd = ::mkstemp(path.data());
        REQUIRE(fd >= 0);
        REQUIRE(::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size()));
        ::close(fd);
    }
    ~TempFile() { ::unlink(path.c_str()); }
};

std::vector<std::string> fileLines(const std::string& path) {
    auto in = InputFile::open(path);
    LineReader r(*in);
    std::vector<std::string> out;
    std::string_view l;
    while (r.next(l)) out.emplace_back(l);
    return out;
}

std::string numberedLines(int n) {
    std::string big;
    for (int i = 0; i < n; ++i) big += std::to_string(i) + ",xxxxxxxxxxxxxxxxxxxx\n";
    return big;
}
}  // namespace

TEST_CASE("line reader: LF, CRLF, BOM and a last line without newline", "[input]") {
    std::vector<bool> term;
    CHECK(lines("a,b\nc\r\n\xEF\xBB\xBFnot-a-bom\nlast", &term) ==
          std::vector<std::string>{"a,b", "c", "\xEF\xBB\xBFnot-a-bom", "last"});
    CHECK(term == std::vector<bool>{true, true, true, false});
    CHECK(lines("\xEF\xBB\xBFtime\r\n1\r\n") == std::vector<std::string>{"time", "1"});
    CHECK(lines("").empty());
    CHECK(lines("\n\n") == std::vector<std::string>{"", ""});
}

TEST_CASE("line reader: lines across buffer refills keep their numbers", "[input]") {
    std::string big;
    for (int i = 0; i < 200000; ++i) big += std::to_string(i) + ",xxxxxxxxxxxxxxxxxxxx\n";
    auto in = InputFile::fromMemory(big, "mem");
    LineReader r(*in);
    std::string_view l;
    int n = 0;
    while (r.next(l)) {
        REQUIRE(l == std::to_string(n) + ",xxxxxxxxxxxxxxxxxxxx");
        ++n;
        REQUIRE(r.lineNumber() == n);
    }
    CHECK(n == 200000);
}

TEST_CASE("line reader: NUL bytes and over-long lines are data errors with the line", "[input]") {
    try {
        lines(std::string("ok\nbad\0line\n", 12));
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().line == 2);
        CHECK(std::string(e.what()).find("NUL") != std::string::npos);
    }
    std::string longline = "ok\n" + std::string(kMaxLineBytes + 10, 'x') + "\n";
    try {
        lines(longline);
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().line == 2);
    }
    // exactly at the limit is fine
    CHECK(lines(std::string(kMaxLineBytes, 'y') + "\n").size() == 1);
}

TEST_CASE("field splitting helpers", "[input]") {
    std::vector<std::string_view> f;
    splitFields("a,,b,", ',', f);
    CHECK(f == std::vector<std::string_view>{"a", "", "b", ""});
    splitBlanks("  1   2\t3  ", f);
    CHECK(f == std::vector<std::string_view>{"1", "2", "3"});
    CHECK(trim(" \tx y \r") == "x y");
    CHECK(extensionOf("dir.v2/file.JSONL") == "jsonl");
    CHECK(extensionOf("dir.v2/file") == "");
}

TEST_CASE("a missing input is exit status 66", "[input]") {
    try {
        InputFile::open("/no/such/file.csv");
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::no_input);
    }
}

TEST_CASE("input files: small (read) and large (mapped) give the lines of the same bytes in memory",
          "[input]") {
    for (int n : {10, 40000, 200000}) {  // about 0.3 KB, 1.1 MB and 5.6 MB
        CAPTURE(n);
        std::string bytes = numberedLines(n);
        bytes += "last line without newline";
        TempFile f(bytes);
        const std::vector<std::string> expected = lines(bytes);
        CHECK(fileLines(f.path) == expected);
    }
    // the longest line accepted, and one byte more, in a mapped file
    std::string ok = numberedLines(50000) + std::string(kMaxLineBytes, 'y') + "\nz\n";
    CHECK(fileLines(TempFile(ok).path).size() == 50002);
    TempFile too_long(numberedLines(50000) + std::string(kMaxLineBytes + 1, 'y') + "\n");
    try {
        fileLines(too_long.path);
        FAIL("no error");
    } catch (const DataError& e) {
        CHECK(e.info().line == 50001);
    }
}

TEST_CASE("input files: a mapped file that shrinks while it is read is an error, not a crash",
          "[input]") {
    const std::string bytes = numberedLines(200000);  // 5.6 MB
    SECTION("cut while read: past the new end, reading stops with an I/O error") {
        TempFile f(bytes);
        auto in = InputFile::open(f.path);
        LineReader r(*in);
        std::string_view l;
        for (int i = 0; i < 1000; ++i) REQUIRE(r.next(l));
        REQUIRE(::truncate(f.path.c_str(), 1500000) == 0);  // the pages past it are gone
        long n = 1000;
        try {
            while (r.next(l)) ++n;
            FAIL("no error");
        } catch (const DataError&) {
            FAIL("reported as bad data");
        } catch (const Error& e) {
            CHECK(e.code() == ExitCode::io);
            CHECK(std::string(e.what()).find("shrank") != std::string::npos);
        }
        CHECK(n < 200000);
    }
    SECTION("cut inside the part already in view: the pages past the end fault, and are caught") {
        TempFile f(bytes);
        auto in = InputFile::open(f.path);
        LineReader r(*in);
        std::string_view l;
        for (int i = 0; i < 1000; ++i) REQUIRE(r.next(l));  // about 27 KB of the first 128 KiB in view
        REQUIRE(::truncate(f.path.c_str(), 30000) == 0);  // the pages from 32 KiB on raise SIGBUS
        try {
            while (r.next(l)) {
            }
            FAIL("no error");
        } catch (const DataError&) {
            FAIL("reported as bad data");
        } catch (const Error& e) {
            CHECK(e.code() == ExitCode::io);
            CHECK(std::string(e.what()).find("shrank from 5488890 bytes") != std::string::npos);
        }
    }
    SECTION("emptied before the first read") {
        TempFile f(bytes);
        auto in = InputFile::open(f.path);
        REQUIRE(::truncate(f.path.c_str(), 0) == 0);
        LineReader r(*in);
        std::string_view l;
        CHECK_THROWS_AS(r.next(l), Error);
    }
    SECTION("the next file mapped after one that shrank is read as usual") {
        {
            TempFile f(bytes);
            auto in = InputFile::open(f.path);
            REQUIRE(::truncate(f.path.c_str(), 4096) == 0);
            LineReader r(*in);
            std::string_view l;
            CHECK_THROWS_AS([&] { while (r.next(l)) {} }(), Error);
        }
        TempFile g(bytes);
        CHECK(fileLines(g.path).size() == 200000);
    }
}
