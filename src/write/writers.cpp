#include "obc/writers.hpp"

#include <cmath>
#include <cstring>

#include "obc/error.hpp"
#include "obc/numbers.hpp"
#include "obc/result_columns.hpp"

namespace obc {

void appendJsonString(std::string& out, std::string_view s) {
    out += '"';
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x80) {  // a UTF-8 sequence as it is; bytes that are not one become U+FFFD
            const std::size_t n = utf8SequenceLength(s, i);
            if (n == 0) {
                out += "\xEF\xBF\xBD";
            } else {
                out.append(s.substr(i, n));
                i += n - 1;
            }
            continue;
        }
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20 || c == 0x7f) {
                    static const char* hex = "0123456789abcdef";
                    out += "\\u00";
                    out += hex[c >> 4];
                    out += hex[c & 15];
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    out += '"';
}

void nonFiniteResult(const std::string& what, double value) {
    throw Error(ExitCode::software, "internal error: a non-finite number (" + formatNumber(value) +
                                        ") reached the results: " + what + "; nothing was written");
}

void appendJsonNumber(std::string& out, double v) {
    if (!std::isfinite(v)) nonFiniteResult("a number of a JSON result", v);
    appendNumber(out, v);
}

namespace {
void appendRowValues(std::string& b, const JointVector& v) {
    for (int j = 0; j < kNumArmJoints; ++j) {
        b += ',';
        appendNumber(b, v(j));
    }
}

// A number's text (at most kMaxNumberChars) copied in one fixed-size move: both ends have
// kNumberRoom bytes of room, and the source is read whole before the destination is written,
// so the two may overlap.
inline char* copyNumberText(char* to, const char* from, std::size_t n) {
    char tmp[32];
    static_assert(sizeof tmp >= kMaxNumberChars, "a number's text fits");
    std::memcpy(tmp, from, sizeof tmp);
    std::memcpy(to, tmp, sizeof tmp);
    return to + n;
}

}  // namespace

void WindowText::format(const std::vector<SampleOut>& samples) {
    // Room: each number and its separator, and kNumberRoom of scratch after the last.
    constexpr std::size_t kPerNumber = kMaxNumberChars + 1;
    const std::size_t n = samples.size();
    const bool traj = parts_.trajectory, csv = parts_.commands_csv, json = parts_.commands_json;
    // Without trajectory rows, each row is still formatted there, over the same place.
    char* const traj0 = traj_.start(traj ? n * 41 * kPerNumber + kNumberRoom : 41 * kPerNumber + kNumberRoom);
    const bool played = parts_.played_inline;
    char* t = traj0;
    char* c = csv_.start(csv ? n * 9 * kPerNumber + kNumberRoom : 0);
    char* times = times_.start(json ? n * kPerNumber + kNumberRoom : 0);
    std::array<char*, kNumArmJoints> a{};
    for (int j = 0; j < kNumArmJoints; ++j)
        a[static_cast<std::size_t>(j)] = angles_[static_cast<std::size_t>(j)].start(json ? n * kPerNumber + kNumberRoom : 0);

    // One sum over every number of the window: NaN or infinity anywhere makes it non-finite
    // (the values are angles and times, far from overflowing), checked once after the loop.
    double all = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const SampleOut& s = samples[i];
        all += s.time_s + s.t_s + s.human.sum() + s.composed.sum() + s.regulated.sum() + s.command.sum();
        if (!traj) t = traj0;
        const char* q = t;
        t = writeNumber(t, s.time_s);
        if (csv) c = copyNumberText(c, q, static_cast<std::size_t>(t - q));
        *t++ = ',';
        for (int j = 0; j < kNumArmJoints; ++j) {
            t = writeNumber(t, s.human(j));
            *t++ = ',';
            t = writeNumber(t, s.composed(j));
            *t++ = ',';
            q = t;
            t = writeNumber(t, s.regulated(j));
            std::size_t len = static_cast<std::size_t>(t - q);
            *t++ = ',';
            if (s.command(j) == s.regulated(j)) {  // the usual case: same value, same text
                t = copyNumberText(t, q, len);
                q = t - len;
            } else {
                q = t;
                t = writeNumber(t, s.command(j));
                len = static_cast<std::size_t>(t - q);
            }
            *t++ = j + 1 == kNumArmJoints && !played ? '\n' : ',';
            if (csv) {
                *c++ = ',';
                c = copyNumberText(c, q, len);
            }
            if (json) {
                char*& aj = a[static_cast<std::size_t>(j)];
                if (i) *aj++ = ',';
                aj = copyNumberText(aj, q, len);
            }
        }
        if (played) {  // the plain stage plays its per-sample commands: J_played is J_persample
            for (int j = 0; j < kNumArmJoints; ++j) {
                t = writeNumber(t, s.command(j));
                *t++ = j + 1 == kNumArmJoints ? '\n' : ',';
            }
        }
        if (csv) *c++ = '\n';
        if (json) {
            if (i) *times++ = ',';
            times = writeNumber(times, lead_in_s_ + s.t_s);
        }
    }
    if (!std::isfinite(all)) {
        for (const SampleOut& s : samples)
            for (const JointVector* v : {&s.human, &s.composed, &s.regulated, &s.command})
                if (!std::isfinite(s.time_s + s.t_s) || !v->allFinite())
                    nonFiniteResult("the sample at " + formatNumber(s.time_s) + " s (line " +
                                        std::to_string(s.line) + ")",
                                    std::isfinite(s.time_s + s.t_s) ? v->sum() : s.time_s + s.t_s);
        nonFiniteResult("a window's samples", all);
    }
    traj_.end(traj ? t : traj0);
    csv_.end(c);
    times_.end(times);
    for (int j = 0; j < kNumArmJoints; ++j) angles_[static_cast<std::size_t>(j)].end(a[static_cast<std::size_t>(j)]);
}

TrajectoryCsvWriter::TrajectoryCsvWriter(OutputFile& out, bool live) : out_(out), live_(live) {
    out_.buf() += columns::trajectoryHeader();
}

void TrajectoryCsvWriter::write(const WindowText& text) {
    out_.write(text.trajectoryRows());
    if (live_) out_.flush();
}

CommandsCsvWriter::CommandsCsvWriter(OutputFile& out, bool live) : out_(out), live_(live) {
    out_.buf() += columns::jointsHeader();
    if (live_) out_.flush();
}

void CommandsCsvWriter::write(const WindowText& text) {
    out_.write(text.commandRows());
    if (live_) out_.flush();
}

WeightsCsvSink::WeightsCsvSink(OutputFile& out, int primitives) : out_(out) {
    out_.buf() += columns::weightsHeader(primitives);
}

void WeightsCsvSink::onWindow(const WindowResult& w, const std::vector<SampleOut>&) {
    for (int j = 0; j < kNumArmJoints; ++j) {
        std::string& b = out_.buf();
        appendNumber(b, w.index);
        b += ',';
        appendNumber(b, w.start_s);
        b += ',';
        appendNumber(b, w.end_s);
        b += ',';
        appendNumber(b, w.samples);
        b += w.partial ? ",1," : ",0,";
        b += kArmJointNames[static_cast<std::size_t>(j)];
        for (int i = 0; i < w.solution.alpha.cols(); ++i) {
            b += ',';
            appendNumber(b, w.solution.alpha(j, i));
        }
        const JointWindowStats& js = w.joints[static_cast<std::size_t>(j)];
        if (!w.solution.alpha.row(j).allFinite() || !std::isfinite(js.cost + js.rms_composed))
            nonFiniteResult("the weights of window " + std::to_string(w.index),
                            w.solution.alpha.row(j).sum() + js.cost + js.rms_composed);
        b += ',';
        appendNumber(b, js.cost);
        b += ',';
        appendNumber(b, js.rms_composed);
        b += ',';
        // singular Psi: an infinite condition number, written as an empty field (null in report.json)
        if (std::isfinite(w.solution.condition)) appendNumber(b, w.solution.condition);
        b += ',';
        appendNumber(b, w.solution.rank);
        b += ',';
        b += solveStatusName(w.solution.status);
        b += '\n';
    }
    out_.maybeFlush();
}

CommandsJsonWriter::CommandsJsonWriter() {
    times_ = OutputFile::spool();
    for (auto& a : angles_) a = OutputFile::spool();
}

void CommandsJsonWriter::write(const WindowText& text) {
    if (text.jsonTimes().empty()) return;  // a window without samples
    auto add = [&](OutputFile& list, std::string_view part) {
        if (!first_) list.buf() += ',';
        list.write(part);
        list.maybeFlush();
    };
    add(*times_, text.jsonTimes());
    for (int j = 0; j < kNumArmJoints; ++j) add(*angles_[static_cast<std::size_t>(j)], text.jsonAngles(j));
    first_ = false;
}

void writeAngleInterpolationLists(OutputFile& out, OutputFile& times,
                                  const std::array<std::unique_ptr<OutputFile>, kNumArmJoints>& angles) {
    std::string& b = out.buf();
    b += "{\"names\": [";
    for (int j = 0; j < kNumArmJoints; ++j) {
        if (j) b += ", ";
        appendJsonString(b, kArmJointNames[static_cast<std::size_t>(j)]);
    }
    b += "],\n \"angleLists\": [\n";
    for (int j = 0; j < kNumArmJoints; ++j) {
        out.buf() += "  [";
        angles[static_cast<std::size_t>(j)]->copyTo(out);
        out.buf() += j + 1 < kNumArmJoints ? "],\n" : "]\n";
    }
    out.buf() += " ],\n \"timeLists\": [\n";
    for (int j = 0; j < kNumArmJoints; ++j) {
        out.buf() += "  [";
        times.copyTo(out);
        out.buf() += j + 1 < kNumArmJoints ? "],\n" : "]\n";
    }
    out.buf() += " ],\n \"isAbsolute\": true";
}

void CommandsJsonWriter::writeTo(OutputFile& out) {
    writeAngleInterpolationLists(out, *times_, angles_);
    out.buf() += "}\n";
}

void writeAnglesHeader(OutputFile& out) { out.buf() += columns::jointsHeader(); }

void writeAnglesRow(OutputFile& out, const AngleSample& s) {
    std::string& b = out.buf();
    appendNumber(b, s.time_s);
    appendRowValues(b, s.human);
    b += '\n';
    out.maybeFlush();
}

}  // namespace obc
