// Helpers shared by the reader tests: look a format up, read a text or file into memory, catch
// the DataError a bad input must throw.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "obc/error.hpp"
#include "obc/input.hpp"
#include "obc/reader.hpp"

namespace obc::testing {

inline const FormatSpec& formatSpec(std::string_view name) {
    for (const FormatSpec& f : formats())
        if (f.name == name) return f;
    FAIL(std::string(name) + " is not registered");
    throw 0;
}

/// All frames of one read, and what the reader said about it.
struct Read {
    std::vector<Frame> frames;
    ReaderInfo info;
};

inline Read drain(FrameReader& r) {
    Read out;
    Frame f;
    while (r.next(f)) out.frames.push_back(f);
    out.info = r.info();
    return out;
}

inline Read drain(const FormatSpec& spec, InputFile& in, const ReaderOptions& o) {
    return drain(*spec.make(in, o));
}

/// A format under test, reading texts under the file name `file`.
struct FormatUnderTest {
    std::string format;
    std::string file;

    const FormatSpec& spec() const { return formatSpec(format); }
    Read read(InputFile& in, const ReaderOptions& o = {}) const {
        return drain(formatSpec(format), in, o);
    }
    Read read(const std::string& text, const ReaderOptions& o = {}) const {
        auto in = InputFile::fromMemory(text, file);
        return read(*in, o);
    }
    Read readFile(const std::string& path, const ReaderOptions& o = {}) const {
        auto in = InputFile::open(path);
        return read(*in, o);
    }
    /// Reads `in` as `obc fit` does, through openReader: its content must be recognised as
    /// this format.
    Read detect(InputFile& in, const ReaderOptions& o = {}) const {
        auto r = openReader(in, o);
        CHECK(r->info().detected_by == "content");
        Read out = drain(*r);
        CHECK(out.info.format == format);
        return out;
    }
    /// What the DataError of reading `text` says (the test fails when there is none).
    DataErrorInfo error(const std::string& text, const ReaderOptions& o = {}) const {
        try {
            read(text, o);
        } catch (const DataError& e) {
            return e.info();
        }
        FAIL("no DataError");
        return {};
    }
};

/// The header rostopic echo -p writes for a tf2_msgs/TFMessage of one transform.
inline const std::string kRosTfCsvHeader =
    "%time,field.transforms0.header.seq,field.transforms0.header.stamp,"
    "field.transforms0.header.frame_id,field.transforms0.child_frame_id,"
    "field.transforms0.transform.translation.x,field.transforms0.transform.translation.y,"
    "field.transforms0.transform.translation.z,field.transforms0.transform.rotation.x,"
    "field.transforms0.transform.rotation.y,field.transforms0.transform.rotation.z,"
    "field.transforms0.transform.rotation.w\n";

/// The bytes of a file of obc's sources ("tests/fuzz/corpus/c3d/intel-float.c3d").
inline std::string sourceFile(const std::string& relative) {
    std::ifstream f(std::string(OBC_SOURCE_DIR) + "/" + relative, std::ios::binary);
    if (!f) FAIL("cannot open " << relative);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

/// A format's sample for the registry's tests (test_registry.cpp: detection order, sniffers,
/// openReader): a small capture of `frames` frames that the format's sniffer takes and no
/// other's does. Each format registers exactly one, with OBC_FORMAT_SAMPLE at namespace scope
/// in its test file; the registry's tests fail for a format without one.
struct FormatSample {
    std::string format;
    std::string (*text)();
    int frames = 1;
};
std::vector<FormatSample>& formatSamples();  // (defined in test_registry.cpp)
struct SampleRegistration {
    SampleRegistration(const char* format, std::string (*text)(), int frames = 1) {
        formatSamples().push_back({format, text, frames});
    }
};
#define OBC_FORMAT_SAMPLE_NAME2(line) obc_format_sample_##line
#define OBC_FORMAT_SAMPLE_NAME(line) OBC_FORMAT_SAMPLE_NAME2(line)
/// OBC_FORMAT_SAMPLE("bvh", bvhSample) or OBC_FORMAT_SAMPLE("c3d", c3dSample, 3 /* frames */).
#define OBC_FORMAT_SAMPLE(...) \
    static const ::obc::testing::SampleRegistration OBC_FORMAT_SAMPLE_NAME(__LINE__)(__VA_ARGS__)

inline const Vec3& at(const Frame& f, Joint j) { return f.joints[static_cast<std::size_t>(j)]; }
inline double deg(double rad) { return rad * 180.0 / M_PI; }

}  // namespace obc::testing
