// Where the safe command stage's keys go: commands.csv rows and commands.json's lists
// (layer 4, command).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "obc/joints.hpp"
#include "obc/output.hpp"
#include "obc/posture.hpp"
#include "obc/types.hpp"

namespace obc {

class CommandListener;  // obc/command_listener.hpp

/// Chunks of commands.json for a streaming player: a new chunk at every this many seconds.
inline constexpr double kChunkSeconds = 10.0;

/// Where the keys go: commands.csv rows, commands.json lists, or commands.csv on stdout.
class CommandKeyWriter {
public:
    /// `csv` may be null; `json` makes commands.json spools; `live` flushes csv per call to flush().
    CommandKeyWriter(OutputFile* csv, bool json, bool live);
    ~CommandKeyWriter();
    CommandKeyWriter(const CommandKeyWriter&) = delete;
    CommandKeyWriter& operator=(const CommandKeyWriter&) = delete;
    void key(double time_s, const JointVector& q);
    /// Live output: writes out what is buffered (per window), or only a full buffer.
    void flush();
    void maybeFlushLive();
    /// commands.json: names, angleLists, timeLists, isAbsolute, then posture and chunks.
    void writeJson(OutputFile& out, const Posture& posture, double dt_s);
    long long chunks() const { return static_cast<long long>(chunk_starts_.size()); }
    /// Also hands every key to `l` (the playback files), or to no one (null).
    void setListener(CommandListener* l) { listener_ = l; }
    /// Also hands every key, first, to `l` (trajectory.csv's J_played), or to no one (null).
    void setPlayed(CommandListener* l) { played_ = l; }

private:
    CommandListener* listener_ = nullptr;
    CommandListener* played_ = nullptr;
    OutputFile* csv_;
    bool live_;
    std::unique_ptr<OutputFile> times_;
    std::array<std::unique_ptr<OutputFile>, kNumArmJoints> angles_;
    std::vector<long long> chunk_starts_;
    long long keys_ = 0;
    std::string row_;
};

}  // namespace obc
