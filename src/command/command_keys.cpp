// commands.csv and commands.json: the keys as the safe command stage makes them.
#include "obc/command_keys.hpp"

#include "obc/command_listener.hpp"
#include "obc/numbers.hpp"
#include "obc/result_columns.hpp"
#include "obc/writers.hpp"

namespace obc {

CommandKeyWriter::CommandKeyWriter(OutputFile* csv, bool json, bool live) : csv_(csv), live_(live) {
    if (csv_) {
        csv_->buf() += columns::jointsHeader();
        if (live_) csv_->flush();
    }
    if (json) {
        times_ = OutputFile::spool();
        for (auto& a : angles_) a = OutputFile::spool();
    }
}

CommandKeyWriter::~CommandKeyWriter() = default;

void CommandKeyWriter::key(double time_s, const JointVector& q) {
    if (played_) played_->command(time_s, q);
    // Each number is formatted once, into the CSV row, after its comma; commands.json's lists
    // take it from there with that comma (but the first key's).
    char row[(1 + kNumArmJoints) * (kNumberRoom + 1) + 1];
    const char* from[1 + kNumArmJoints];  // each number, from its comma (the time: no comma)
    const char* to[1 + kNumArmJoints];
    char* p = row;
    for (int i = 0; i <= kNumArmJoints; ++i) {
        from[i] = p;
        if (i) *p++ = ',';
        p = writeNumber(p, i ? q(i - 1) : time_s);
        to[i] = p;
    }
    *p++ = '\n';
    if (csv_) {
        csv_->buf().append(row, static_cast<std::size_t>(p - row));
        if (!live_) csv_->maybeFlush();
    }
    if (times_) {
        if (chunk_starts_.empty() ||
            time_s >= kChunkSeconds * static_cast<double>(chunk_starts_.size()))
            chunk_starts_.push_back(keys_);
        auto add = [&](OutputFile& f, int i) {
            std::string& b = f.buf();
            if (i == 0 && keys_) b += ',';
            const char* text = from[i] + (i && !keys_ ? 1 : 0);
            b.append(text, static_cast<std::size_t>(to[i] - text));
            f.maybeFlush();
        };
        add(*times_, 0);
        for (int j = 0; j < kNumArmJoints; ++j) add(*angles_[static_cast<std::size_t>(j)], j + 1);
    }
    ++keys_;
    if (listener_) listener_->command(time_s, q);
}

void CommandKeyWriter::flush() {
    if (csv_ && live_) csv_->flush();
}

void CommandKeyWriter::maybeFlushLive() {
    if (csv_ && live_) csv_->maybeFlush();
}

void CommandKeyWriter::writeJson(OutputFile& out, const Posture& posture, double dt_s) {
    writeAngleInterpolationLists(out, *times_, angles_);
    std::string& t = out.buf();
    t += ",\n \"posture\": ";
    appendJsonString(t, posture.name.rfind("current:", 0) == 0 ? std::string("current") : posture.name);
    t += ", \"postureAngles\": [";
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (j) t += ", ";
        appendJsonNumber(t, posture.angles_rad(j));
    }
    t += "],\n \"timeStep\": ";
    appendJsonNumber(t, dt_s);
    t += ", \"chunkSeconds\": ";
    appendJsonNumber(t, kChunkSeconds);
    t += ", \"chunkStarts\": [";
    for (std::size_t i = 0; i < chunk_starts_.size(); ++i) {
        if (i) t += ", ";
        appendNumber(t, chunk_starts_[i]);
    }
    t += "]}\n";
}

}  // namespace obc
