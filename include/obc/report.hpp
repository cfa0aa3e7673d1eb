// Report (layer 5, report): report.json and report.txt from the run's statistics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "obc/angle_stream.hpp"
#include "obc/command_stage.hpp"
#include "obc/played_frames.hpp"
#include "obc/limb_metric.hpp"
#include "obc/options.hpp"
#include "obc/output.hpp"
#include "obc/frame.hpp"
#include "obc/run_totals.hpp"
#include "obc/window_sink.hpp"

namespace obc {

/// The per-window part of report.json and report.txt, spooled as windows close.
class ReportWindowsSink final : public WindowSink {
public:
    ReportWindowsSink();
    ~ReportWindowsSink() override;
    void onWindow(const WindowResult& w, const std::vector<SampleOut>& samples) override;
    void onEmpty(const EmptyWindows& e) override;
    OutputFile& json() { return *json_; }
    OutputFile& emptyJson() { return *empty_json_; }
    OutputFile& text() { return *text_; }
    long long windowsWritten() const { return windows_; }
    long long emptyRuns() const { return empty_runs_; }

private:
    struct Entry;  ///< one window's report.json entry, reused: only its values change
    std::unique_ptr<OutputFile> json_, empty_json_, text_;
    std::unique_ptr<Entry> entry_;
    long long windows_ = 0, empty_runs_ = 0;
};

/// Everything the report says about one run.
struct RunReport {
    std::string input_path;
    ReaderInfo reader;
    InputStats input;
    PipelineOptions options;
    RunTotals totals;
    LimbErrorSummary limb;  ///< the limb-direction error of each stage
    CommandOptions command;
    CommandStageStats command_stats;  ///< safe == false for the plain stage
    /// The safe stage's keys at the frames' times: the report's command rows. Without it
    /// (the plain stage) the command rows are the per-sample commands', which it plays.
    bool has_played = false;
    PlayedSummary played;
    /// The playback files' part (motion, keyframes, ros): report.json's `"playback": {...}`
    /// member, report.txt's lines and warnings; empty when none of them is written.
    std::string playback_json, playback_text;
    std::vector<std::string> playback_warnings;
};

/// The warnings of a run: the reader's, the input's and those the totals call for.
std::vector<std::string> collectWarnings(const RunReport& r);

void writeReportJson(OutputFile& out, const RunReport& r, ReportWindowsSink& windows);
void writeReportTxt(OutputFile& out, const RunReport& r, ReportWindowsSink& windows);

}  // namespace obc
