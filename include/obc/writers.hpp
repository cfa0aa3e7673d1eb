// Writing (layer 3, write): the result files, each streaming as windows close (a WindowSink, or a
// writer of a window's WindowText).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "obc/angle_stream.hpp"
#include "obc/output.hpp"
#include "obc/window_sink.hpp"

namespace obc {

/// A JSON string, always valid UTF-8: a byte that is not part of a UTF-8 sequence is written
/// as U+FFFD.
void appendJsonString(std::string& out, std::string_view s);
/// A result number in the shortest round-trip form: a non-finite one is a bug and throws
/// nonFiniteResult.
void appendJsonNumber(std::string& out, double v);
/// The last check before a result is written: Error(ExitCode::software), "internal error: ...
/// non-finite ...". The run then leaves no result folder (an earlier result stays intact).
[[noreturn]] void nonFiniteResult(const std::string& what, double value);

/// The text of a window's rows, every number formatted once and written straight into the
/// pieces the writers need (a command appears in trajectory.csv, commands.csv and
/// commands.json); `Parts` says which pieces to make. format() throws nonFiniteResult.
class WindowText {
public:
    struct Parts {
        bool trajectory = true;     ///< trajectory.csv rows
        bool commands_csv = true;   ///< commands.csv rows
        bool commands_json = true;  ///< commands.json lists: times and one per joint
        /// trajectory.csv rows end in J_played = J_persample (the plain stage); otherwise
        /// they end after the last J_persample and the safe stage's keys add J_played
        bool played_inline = true;
    };
    WindowText(double lead_in_s, Parts parts) : lead_in_s_(lead_in_s), parts_(parts) {}
    void format(const std::vector<SampleOut>& samples);

    /// The window's rows of trajectory.csv (time and J_human, J_composed, J_regulated,
    /// J_persample per joint, then J_played per joint when `played_inline`), each ending in '\n'.
    std::string_view trajectoryRows() const { return traj_.view(); }
    /// The window's rows of commands.csv (time and the eight commands).
    std::string_view commandRows() const { return csv_.view(); }
    /// The window's part of a commands.json list, comma-separated: the times (elapsed time
    /// plus the lead-in) or joint j's commands.
    std::string_view jsonTimes() const { return times_.view(); }
    std::string_view jsonAngles(int joint) const {
        return angles_[static_cast<std::size_t>(joint)].view();
    }

private:
    /// Storage that only grows, so it is zero-filled once, not per window.
    struct Piece {
        std::string storage;
        std::size_t used = 0;
        char* start(std::size_t bound) {
            if (storage.size() < bound) storage.resize(bound);
            used = 0;
            return storage.data();
        }
        void end(const char* p) { used = static_cast<std::size_t>(p - storage.data()); }
        std::string_view view() const { return {storage.data(), used}; }
    };
    double lead_in_s_;
    Parts parts_;
    Piece traj_, csv_, times_;
    std::array<Piece, kNumArmJoints> angles_;
};

/// trajectory.csv: time and J_human, J_composed, J_regulated, J_persample per joint, then
/// J_played per joint (the rows as WindowText formats them, or as PlayedFrames completes them).
class TrajectoryCsvWriter {
public:
    TrajectoryCsvWriter(OutputFile& out, bool flush_each_window);
    void write(const WindowText& text);

private:
    OutputFile& out_;
    bool live_;
};

/// commands.csv: time and the eight commands [rad].
class CommandsCsvWriter {
public:
    CommandsCsvWriter(OutputFile& out, bool flush_each_window);
    void write(const WindowText& text);

private:
    OutputFile& out_;
    bool live_;
};

/// weights.csv: one row per solved window and joint.
class WeightsCsvSink final : public WindowSink {
public:
    WeightsCsvSink(OutputFile& out, int primitives);
    void onWindow(const WindowResult& w, const std::vector<SampleOut>& samples) override;

private:
    OutputFile& out_;
};

/// The common part of every commands.json: `{"names": [...], "angleLists": [...],
/// "timeLists": [...], "isAbsolute": true` from spooled lists (joint j's angles, one list of
/// times for every joint); the caller adds the rest and the closing brace.
void writeAngleInterpolationLists(OutputFile& out, OutputFile& times,
                                  const std::array<std::unique_ptr<OutputFile>, kNumArmJoints>& angles);

/// commands.json for ALMotion.angleInterpolation(names, angleLists, timeLists, True).
/// The per-joint lists are spooled while the windows stream past, then joined.
class CommandsJsonWriter {
public:
    CommandsJsonWriter();
    CommandsJsonWriter(const CommandsJsonWriter&) = delete;
    CommandsJsonWriter& operator=(const CommandsJsonWriter&) = delete;
    void write(const WindowText& text);
    void writeTo(OutputFile& out);

private:
    std::unique_ptr<OutputFile> times_;
    std::array<std::unique_ptr<OutputFile>, kNumArmJoints> angles_;
    bool first_ = true;
};

/// `obc angles` output: time and the eight human angles [rad].
void writeAnglesHeader(OutputFile& out);
void writeAnglesRow(OutputFile& out, const AngleSample& s);

}  // namespace obc
