// Tests of src/pipeline/prefetch_reader.cpp: reading ahead on a thread delivers exactly what
// the reader gives on one, errors included, at the same place, and stops when abandoned.
#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "obc/error.hpp"
#include "pipeline/prefetch_reader.hpp"

using namespace obc;

namespace {

// Frames numbered from 0; joint 0 is written on even frames only, so a frame filled again
// keeps the previous even frame's value there, as a reader may do with absent joints.
class CountingReader final : public FrameReader {
public:
    CountingReader(long frames, long fail_at) : frames_(frames), fail_at_(fail_at) {
        info_.format = "counting";
    }
    FrameKind kind() const override { return FrameKind::skeleton; }
    bool next(Frame& out) override {
        if (i_ == fail_at_) throw Error(ExitCode::data, "bad frame " + std::to_string(i_));
        if (i_ == frames_) return false;
        out.time_s = static_cast<double>(i_) / 30.0;
        out.line = i_ + 2;
        out.present = static_cast<unsigned>(i_ & 0xff);
        if (i_ % 2 == 0) out.joints[0] = Vec3(static_cast<double>(i_), 1.0, 2.0);
        ++i_;
        ++read_;
        return true;
    }
    const ReaderInfo& info() const override { return info_; }
    long framesRead() const { return read_.load(); }

private:
    long frames_, fail_at_;
    long i_ = 0;
    std::atomic<long> read_{0};
    ReaderInfo info_;
};

struct Delivered {
    std::vector<Frame> frames;
    std::string error;  // empty: none
};

Delivered drain(FrameReader& r) {
    Delivered d;
    Frame f;
    try {
        while (r.next(f)) d.frames.push_back(f);
    } catch (const Error& e) {
        d.error = e.what();
    }
    return d;
}

void requireSame(const Delivered& a, const Delivered& b) {
    REQUIRE(a.frames.size() == b.frames.size());
    CHECK(a.error == b.error);
    long differ = 0;
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        const Frame &x = a.frames[i], &y = b.frames[i];
        differ += x.time_s != y.time_s || x.line != y.line || x.present != y.present ||
                  x.joints[0] != y.joints[0];  // (the other joints are never written)
    }
    CHECK(differ == 0);
}

}  // namespace

TEST_CASE("PrefetchReader: the frames of one thread, in order, at every batch boundary",
          "[prefetch]") {
    const long b = static_cast<long>(PrefetchReader::kBatchFrames);
    for (long n : {0L, 1L, b - 1, b, b + 1, 5 * b + 17}) {
        CAPTURE(n);
        CountingReader direct(n, -1), inner(n, -1);
        const Delivered expected = drain(direct);
        PrefetchReader ahead(inner);
        CHECK(ahead.kind() == FrameKind::skeleton);
        requireSame(drain(ahead), expected);
        CHECK(ahead.info().format == "counting");  // read after the end: the thread is done
        Frame f;
        CHECK_FALSE(ahead.next(f));  // and it stays at the end
    }
}

TEST_CASE("PrefetchReader: an error comes after the frames before it", "[prefetch]") {
    const long b = static_cast<long>(PrefetchReader::kBatchFrames);
    for (long k : {0L, 1L, b - 1, b, b + 1, 3 * b + 5}) {
        CAPTURE(k);
        CountingReader direct(10 * b, k), inner(10 * b, k);
        const Delivered expected = drain(direct);
        REQUIRE(expected.error == "bad frame " + std::to_string(k));
        PrefetchReader ahead(inner);
        requireSame(drain(ahead), expected);
        Frame f;
        CHECK_THROWS_AS(ahead.next(f), Error);  // asked again, the same failure
    }
}

TEST_CASE("PrefetchReader: abandoned early, it stops reading and its thread ends", "[prefetch]") {
    const long many = 1000000;
    CountingReader inner(many, -1);
    {
        PrefetchReader ahead(inner);
        Frame f;
        for (int i = 0; i < 10; ++i) REQUIRE(ahead.next(f));
        CHECK(f.line == 11);
    }  // the destructor joins the thread
    const long bound = static_cast<long>((PrefetchReader::kMaxBatches + 3) * PrefetchReader::kBatchFrames);
    CHECK(inner.framesRead() <= bound);  // read ahead a bounded number, not the whole input
}
