// Stages 1-2 glue: time checks, mirror, IK and the gap policy.
#include "obc/angle_stream.hpp"

#include <cmath>

#include "obc/error.hpp"
#include "obc/limits.hpp"
#include "obc/numbers.hpp"

namespace obc {

namespace {
constexpr const char* kTooCloseReason = "less than 0.001 s after the previous frame";
}  // namespace

const char* gapPolicyName(GapPolicy g) {
    switch (g) {
        case GapPolicy::drop: return "drop";
        case GapPolicy::hold: return "hold";
        case GapPolicy::interpolate: return "interpolate";
        case GapPolicy::error: return "error";
    }
    return "?";
}

const char* timeBaseName(TimeBase t) { return t == TimeBase::absolute ? "absolute" : "window"; }

AngleStream::AngleStream(FrameReader& reader, std::string input_name, const PipelineOptions& options)
    : reader_(reader), name_(std::move(input_name)), opt_(options) {}

void AngleStream::noteGap(const Frame& f, double t, const std::string& reason, const char* action) {
    if (!in_gap_) {
        in_gap_ = true;
        gap_ = GapRun{f.line, f.line, t, t, 0, reason, action};
    }
    gap_.last_line = f.line;
    gap_.last_time_s = t;
    gap_.action = action;  // a run that grows past a window is held from then on, and before
    ++gap_.frames;
}

void AngleStream::closeGap() {
    if (!in_gap_) return;
    in_gap_ = false;
    ++stats_.gap_runs_total;
    if (stats_.gap_runs.size() < kMaxListedGaps) stats_.gap_runs.push_back(gap_);
}

void AngleStream::flushPending(const JointVector* next_valid, double next_time) {
    // Pending frames lie between last_valid_ (if any) and the next valid sample. Without one
    // (the run grew longer than a window, or the input ended) they are held, and so is the run.
    if (next_valid == nullptr && in_gap_) gap_.action = "held";
    for (AngleSample& p : pending_) {
        if (next_valid != nullptr && have_valid_ && next_time > last_valid_.time_s) {
            const double a = (p.time_s - last_valid_.time_s) / (next_time - last_valid_.time_s);
            p.human = last_valid_.human + a * (*next_valid - last_valid_.human);
            ++stats_.repaired["interpolated"];
        } else {
            p.human = last_valid_.human;
            ++stats_.repaired["held"];
        }
        ready_.push_back(p);
    }
    pending_.clear();
}

bool AngleStream::readOne() {
    checkInterrupted();
    if (!reader_.next(frame_)) return false;
    ++stats_.frames_read;
    const double time = frame_.time_s;
    if (!std::isfinite(time))
        throwDataError(name_, frame_.line, "time", formatNumber(time), "must be finite");
    const bool first = !stats_.have_time;
    if (first) {
        stats_.have_time = true;
        stats_.first_time_s = time;
    } else if (time < prev_time_) {
        throwDataError(name_, frame_.line, "time", formatNumber(time) + " s",
                       "must not go backwards: the previous frame (line " +
                           std::to_string(prev_line_) + ") is at " + formatNumber(prev_time_) + " s",
                       "sort the frames by time");
    } else if (time == prev_time_) {
        if (stats_.dropped["repeated timestamp"]++ < 3)
            stats_.warnings.push_back(name_ + ":" + std::to_string(frame_.line) +
                                      ": dropped a frame repeating the time " + formatNumber(time) +
                                      " s of line " + std::to_string(prev_line_));
        return true;
    } else if (time - prev_time_ < kMinFrameStep_s * (1.0 - 1e-9)) {
        // Command times must grow by a step the robot can tell apart (a relative 1e-9 of
        // slack keeps a --rate 1000 grid, whose steps round to either side of 1 ms).
        if (stats_.dropped[kTooCloseReason]++ < 3)
            stats_.warnings.push_back(name_ + ":" + std::to_string(frame_.line) + ": dropped a frame at " +
                                      formatNumber(time) + " s, less than " + formatNumber(kMinFrameStep_s) +
                                      " s after line " + std::to_string(prev_line_) + " at " +
                                      formatNumber(prev_time_) + " s");
        return true;
    }
    if (time - stats_.first_time_s > kMaxElapsed_s)
        throwDataError(name_, frame_.line, "time", formatNumber(time) + " s",
                       "must be at most " + formatNumber(kMaxElapsed_s) + " s after the first frame (at " +
                           formatNumber(stats_.first_time_s) + " s)",
                       "check the time column's unit");
    if (!first) stats_.intervals.add(prev_time_, time);
    prev_time_ = time;
    prev_line_ = frame_.line;
    stats_.last_time_s = time;

    AngleSample s;
    s.time_s = time;
    s.t_s = time - stats_.first_time_s;
    s.line = frame_.line;
    std::string defect;
    if (reader_.kind() == FrameKind::skeleton) {
        if (opt_.mirror) mirrorSkeleton(frame_);
        const FrameDefect d = checkArmGeometry(frame_);
        if (d == FrameDefect::none) {
            IkFlags flags;
            s.human = armAngles(frame_, ik_, &flags);
            if (have_valid_)
                for (const int j : {0, 4}) {  // the ShoulderPitches, continuous past +-180 degrees
                    const JointLimit& l = naoArmLimits()[static_cast<std::size_t>(j)];
                    s.human(j) = shoulderPitchNear(s.human(j), last_valid_.human(j), l.min_rad, l.max_rad);
                }
            stats_.singular_yaw += flags.singular_yaw;
            stats_.singular_pitch += flags.singular_pitch;
            stats_.turned_away += flags.turned_away;
        } else {
            defect = defectName(d);
        }
    } else {
        s.human = frame_.angles;
        if (!s.human.allFinite()) defect = "NaN or missing angle";
        if (defect.empty() && opt_.mirror) s.human = mirrorAngles(s.human);
    }

    if (defect.empty()) {
        closeGap();
        if (!pending_.empty()) flushPending(&s.human, s.time_s);
        have_valid_ = true;
        last_valid_ = s;
        ready_.push_back(s);
        return true;
    }

    // A frame without usable arm joints.
    s.repaired = true;
    switch (opt_.gaps) {
        case GapPolicy::error:
            throwDataError(name_, frame_.line, "frame", "unusable (" + defect + ")",
                           "every frame needs the six arm joints with distinct positions",
                           "repair with --gaps interpolate, hold or drop");
        case GapPolicy::drop:
            noteGap(frame_, time, defect, "dropped");
            ++stats_.dropped[defect];
            return true;
        case GapPolicy::hold:
        case GapPolicy::interpolate:
            break;
    }
    if (!have_valid_) {  // nothing known yet: a leading dropout cannot be repaired
        noteGap(frame_, time, defect, "dropped (before the first usable frame)");
        ++stats_.dropped[defect + " (before the first usable frame)"];
        return true;
    }
    const bool interpolate = opt_.gaps == GapPolicy::interpolate &&
                             time - last_valid_.time_s <= opt_.window_s;
    noteGap(frame_, time, defect, interpolate ? "interpolated" : "held");
    if (interpolate) {
        pending_.push_back(s);
    } else {
        if (!pending_.empty()) flushPending(nullptr, 0.0);  // too long to interpolate: hold
        s.human = last_valid_.human;
        ++stats_.repaired["held"];
        ready_.push_back(s);
    }
    return true;
}

bool AngleStream::next(AngleSample& out) {
    try {
        return nextChecked(out);
    } catch (const DataError&) {
        reader_.checkInputUnchanged();  // a file changed while read: that, not its bytes
        throw;
    }
}

bool AngleStream::nextChecked(AngleSample& out) {
    while (ready_.empty()) {
        if (eof_ || !readOne()) {
            eof_ = true;
            if (!pending_.empty()) flushPending(nullptr, 0.0);  // a trailing dropout: hold
            closeGap();
            if (ready_.empty()) {
                if (stats_.frames_used == 0) {
                    if (stats_.frames_read == 0)
                        throwDataError(name_, 0, "file", "without frames",
                                       "expected at least one frame after the header");
                    throwDataError(name_, 0, "file",
                                   "without a usable frame (" + std::to_string(stats_.frames_read) +
                                       " read)",
                                   "at least one frame needs the six arm joints",
                                   "check the joint columns and the tracker's output");
                }
                return false;
            }
        }
    }
    out = ready_.front();
    ready_.pop_front();
    ++stats_.frames_used;
    return true;
}

}  // namespace obc
