// Tests of src/pipeline/overlap.cpp: the window queue between the fitting and the writing
// thread. Windows formatted by the fitting side while the writers lag are the same text as
// windows formatted by the writers, and come out in order.
#include <catch2/catch.hpp>

#include <chrono>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "obc/error.hpp"
#include "pipeline/overlap.hpp"

using namespace obc;

namespace {

std::vector<SampleOut> windowSamples(int w) {
    std::vector<SampleOut> v(150);
    for (std::size_t i = 0; i < v.size(); ++i) {
        SampleOut& s = v[i];
        s.t_s = 5.0 * w + static_cast<double>(i) / 30.0;
        s.time_s = 100.0 + s.t_s;
        for (int j = 0; j < kNumArmJoints; ++j) {
            s.human(j) = std::sin(0.37 * (j + 1) * s.t_s);
            s.composed(j) = s.human(j) * 0.9 + 1e-3 * j;
            s.regulated(j) = s.composed(j) / 3.0;
            s.command(j) = (i + static_cast<std::size_t>(j)) % 3 == 0 ? s.regulated(j) : s.regulated(j) * 0.5;
        }
    }
    return v;
}

void requireSameText(const WindowText& a, const WindowText& b) {
    CHECK(a.trajectoryRows() == b.trajectoryRows());
    CHECK(a.commandRows() == b.commandRows());
    CHECK(a.jsonTimes() == b.jsonTimes());
    for (int j = 0; j < kNumArmJoints; ++j) CHECK(a.jsonAngles(j) == b.jsonAngles(j));
}

// Waits (at most a generous bound, so that a broken queue fails rather than hangs).
template <class Pred>
bool waitFor(Pred pred) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!pred()) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

}  // namespace

TEST_CASE("WindowQueue: windows formatted ahead while the writers lag are the same text",
          "[overlap]") {
    WindowText::Parts parts;
    WindowText writers_text(0.5, parts);
    WindowQueue queue(&writers_text);
    const int windows = 20;
    std::thread producer([&] {
        for (int w = 0; w < windows; ++w) {
            WindowResult r;
            r.index = w;
            queue.onWindow(r, windowSamples(w));
        }
        queue.finish(nullptr);
    });
    // The writers take nothing yet: the queue fills, and the reading side formats the windows
    // waiting in it instead of waiting itself.
    REQUIRE(waitFor([&] { return queue.formattedAhead() >= WindowQueue::kMaxWindows; }));
    WindowPacket p;
    int got = 0, ready = 0;
    while (queue.pop(p)) {
        REQUIRE(!p.empty_run);
        CHECK(p.window.index == got);
        WindowText reference(0.5, parts);
        reference.format(windowSamples(got));
        if (p.state == WindowPacket::Text::ready) {
            ++ready;
            writers_text.swap(*p.text);
            queue.recycle(std::move(p.text));
        } else {
            writers_text.format(p.samples);
        }
        requireSameText(writers_text, reference);
        ++got;
    }
    producer.join();
    CHECK(got == windows);
    CHECK(ready >= static_cast<int>(WindowQueue::kMaxWindows));
    CHECK(queue.failure() == nullptr);
}

TEST_CASE("WindowQueue: nothing is formatted ahead when no writer reads the text", "[overlap]") {
    WindowQueue queue(nullptr);
    std::thread producer([&] {
        for (int w = 0; w < 12; ++w) queue.onWindow(WindowResult{}, windowSamples(w));
        queue.finish(nullptr);
    });
    WindowPacket p;
    int got = 0;
    while (queue.pop(p)) {
        CHECK(p.state == WindowPacket::Text::pending);
        ++got;
    }
    producer.join();
    CHECK(got == 12);
    CHECK(queue.formattedAhead() == 0);
}

TEST_CASE("WindowQueue: when the writers fail, the reading side stops", "[overlap]") {
    WindowText::Parts parts;
    WindowText writers_text(0.0, parts);
    WindowQueue queue(&writers_text);
    bool interrupted = false;
    std::thread producer([&] {
        try {
            for (int w = 0; w < 1000; ++w) queue.onWindow(WindowResult{}, windowSamples(w % 3));
        } catch (const Interrupted&) {
            interrupted = true;
        }
        queue.finish(nullptr);
    });
    REQUIRE(waitFor([&] { return queue.formattedAhead() >= WindowQueue::kMaxWindows; }));
    queue.stop();  // what the writing side does when a write fails
    producer.join();
    CHECK(interrupted);
}
