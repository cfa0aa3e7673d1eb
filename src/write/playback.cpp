// The players' files: motion.motion (Webots), keyframes.json and keyframes.py
// (ALMotion.angleInterpolationBezier, Choregraphe's layout), trajectory.yaml (ROS 2).
#include <cmath>
#include <cstring>

#include "obc/error.hpp"
#include "obc/joints.hpp"
#include "obc/limits.hpp"
#include "obc/numbers.hpp"
#include "obc/playback.hpp"
#include "obc/writers.hpp"

namespace obc {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

ReducerSettings baseSettings(const PlaybackOptions& o, CurveKind kind, bool reduce) {
    ReducerSettings s;
    s.kind = kind;
    s.tolerance_rad = reduce ? o.keyframe_tolerance_deg / kRadToDeg : -1.0;
    for (int j = 0; j < kNumArmJoints; ++j) {
        s.lo_rad(j) = naoArmLimits()[static_cast<std::size_t>(j)].min_rad;
        s.hi_rad(j) = naoArmLimits()[static_cast<std::size_t>(j)].max_rad;
    }
    s.max_speed_rad_s = o.max_speed_rad_s;
    s.max_step_rad_s = o.accel_limit_rad_s2 * kNaoqiCycle_s;
    s.joints.fill(true);
    return s;
}

double worst(const JointVector& v) { return v.maxCoeff(); }

void checkFinite(double v, const char* what) {
    if (!std::isfinite(v)) nonFiniteResult(what, v);
}

}  // namespace

void appendFloatText(std::string& out, double v) {
    const std::size_t start = out.size();
    appendNumber(out, v);
    std::size_t e = out.find_first_of("eE", start);
    const bool has_point = out.find('.', start) != std::string::npos;
    if (!has_point) {
        if (e == std::string::npos) {
            out += ".0";
            return;
        }
        out.insert(e, ".0");
        e += 2;
    }
    if (e != std::string::npos && e + 1 < out.size() && out[e + 1] != '-' && out[e + 1] != '+')
        out.insert(e + 1, "+");
}

void appendWebotsTime(std::string& out, long long ms) {
    const long long minutes = ms / 60000, seconds = (ms / 1000) % 60, millis = ms % 1000;
    if (minutes < 10) out += '0';
    appendNumber(out, minutes);
    out += ':';
    out += static_cast<char>('0' + seconds / 10);
    out += static_cast<char>('0' + seconds % 10);
    out += ':';
    out += static_cast<char>('0' + millis / 100);
    out += static_cast<char>('0' + (millis / 10) % 10);
    out += static_cast<char>('0' + millis % 10);
}

// ---- keyframes: one reduction per joint, its lists spooled ----------------------------------

struct PlaybackWriter::Keyframes {
    struct Joint {
        std::unique_ptr<CurveReducer> reducer;
        std::unique_ptr<OutputFile> times, keys;
        bool have_pending = false;
        CurveKey pending;
        double prev_time_s = 0.0;  // the time of the key before the pending one (0 at first)
        long long written = 0;
    };
    std::array<Joint, kNumArmJoints> joints;

    void write(int j, const CurveKey& k, bool last, double next_time_s) {
        Joint& J = joints[static_cast<std::size_t>(j)];
        checkFinite(k.q(j), "a key of keyframes.json");
        const double before = (k.time_s - J.prev_time_s) / 3.0;
        const double after = last ? 0.0 : (next_time_s - k.time_s) / 3.0;
        const double d_before = J.written == 0 ? 0.0 : -k.slope_in(j) * before;
        const double d_after = last ? 0.0 : k.slope_out(j) * after;
        std::string& t = J.times->buf();
        if (J.written) t += ", ";
        appendFloatText(t, k.time_s);
        J.times->maybeFlush();
        std::string& b = J.keys->buf();
        if (J.written) b += ", ";
        b += '[';
        appendFloatText(b, k.q(j));
        b += ", [3, ";
        appendFloatText(b, -before);
        b += ", ";
        appendFloatText(b, d_before);
        b += "], [3, ";
        appendFloatText(b, after);
        b += ", ";
        appendFloatText(b, d_after);
        b += "]]";
        J.keys->maybeFlush();
        J.prev_time_s = k.time_s;
        ++J.written;
    }
    void key(int j, const CurveKey& k) {
        Joint& J = joints[static_cast<std::size_t>(j)];
        if (J.have_pending) write(j, J.pending, false, k.time_s);
        J.pending = k;
        J.have_pending = true;
    }
    void finish() {
        for (int j = 0; j < kNumArmJoints; ++j) {
            Joint& J = joints[static_cast<std::size_t>(j)];
            J.reducer->finish();
            if (J.have_pending) write(j, J.pending, true, 0.0);
            J.have_pending = false;
        }
    }
};

PlaybackWriter::PlaybackWriter(const PlaybackOptions& options, const PlaybackTargets& targets)
    : opt_(options), out_(targets) {
    if (opt_.motion) {
        ReducerSettings s = baseSettings(opt_, CurveKind::linear, opt_.reduce);
        motion_ = std::make_unique<CurveReducer>(s, [this](const CurveKey& k) { motionKey(k); });
        if (out_.motion) {
            std::string& b = out_.motion->buf();
            b += "#WEBOTS_MOTION,V1.0";
            for (auto name : kArmJointNames) {
                b += ',';
                b += name;
            }
            b += '\n';
        }
    }
    if (opt_.ros) {
        ReducerSettings s = baseSettings(opt_, CurveKind::bezier, opt_.reduce);
        s.corners = false;  // a JointTrajectoryPoint has one velocity per joint
        ros_ = std::make_unique<CurveReducer>(s, [this](const CurveKey& k) { rosKey(k); });
        if (out_.ros) {
            std::string& b = out_.ros->buf();
            b += "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\njoint_names: [";
            for (std::size_t j = 0; j < kArmJointNames.size(); ++j) {
                if (j) b += ", ";
                b += kArmJointNames[j];
            }
            b += "]\npoints:\n";
        }
    }
    if (opt_.keyframes) {
        keys_ = std::make_unique<Keyframes>();
        for (int j = 0; j < kNumArmJoints; ++j) {
            ReducerSettings s = baseSettings(opt_, CurveKind::bezier, true);
            s.joints.fill(false);
            s.joints[static_cast<std::size_t>(j)] = true;
            auto& J = keys_->joints[static_cast<std::size_t>(j)];
            J.times = OutputFile::spool();
            J.keys = OutputFile::spool();
            Keyframes* kf = keys_.get();
            J.reducer = std::make_unique<CurveReducer>(s, [kf, j](const CurveKey& k) { kf->key(j, k); });
        }
    }
}

PlaybackWriter::~PlaybackWriter() = default;

void PlaybackWriter::command(double time_s, const JointVector& q) {
    ++commands_;
    if (motion_) {
        // Webots counts whole milliseconds: a command in the same millisecond as the row
        // before it is left out.
        const long long ms = std::llround(time_s * 1000.0);
        if (ms > last_ms_) {
            last_ms_ = ms;
            motion_->add(static_cast<double>(ms) / 1000.0, q);
        } else {
            ++motion_dropped_;
        }
    }
    if (ros_) {
        // trajectory.yaml starts at rest where the commands start (the posture of the safe
        // stage), at time 0, and the lead-in follows as commands.json has it
        if (commands_ == 1 && time_s > 0.0) ros_->add(0.0, q);
        ros_->add(time_s, q);
    }
    if (keys_)
        for (auto& J : keys_->joints) J.reducer->add(time_s, q);
}

void PlaybackWriter::motionKey(const CurveKey& k) {
    ++motion_rows_;
    if (!out_.motion) return;
    std::string& b = out_.motion->buf();
    appendWebotsTime(b, std::llround(k.time_s * 1000.0));
    b += ",Pose";
    appendNumber(b, motion_rows_);
    for (int j = 0; j < kNumArmJoints; ++j) {
        checkFinite(k.q(j), "a row of motion.motion");
        b += ',';
        appendNumber(b, k.q(j));
    }
    b += '\n';
    if (out_.live)
        out_.motion->flush();
    else
        out_.motion->maybeFlush();
}

void PlaybackWriter::rosKey(const CurveKey& k) {
    ++ros_points_;
    if (!out_.ros) return;
    std::string& b = out_.ros->buf();
    b += "- positions: [";
    for (int j = 0; j < kNumArmJoints; ++j) {
        checkFinite(k.q(j), "a point of trajectory.yaml");
        if (j) b += ", ";
        appendFloatText(b, k.q(j));
    }
    b += "]\n  velocities: [";
    for (int j = 0; j < kNumArmJoints; ++j) {
        checkFinite(k.slope_out(j), "a velocity of trajectory.yaml");
        if (j) b += ", ";
        appendFloatText(b, k.slope_out(j));
    }
    double whole = std::floor(k.time_s);
    long long ns = std::llround((k.time_s - whole) * 1e9);
    if (ns >= 1000000000LL) {
        whole += 1.0;
        ns -= 1000000000LL;
    }
    b += "]\n  accelerations: []\n  effort: []\n  time_from_start:\n    sec: ";
    appendNumber(b, static_cast<long long>(whole));
    b += "\n    nanosec: ";
    appendNumber(b, ns);
    b += '\n';
    if (out_.live)
        out_.ros->flush();
    else
        out_.ros->maybeFlush();
}

void PlaybackWriter::finish() {
    if (finished_) return;
    finished_ = true;
    if (motion_) motion_->finish();
    if (ros_) ros_->finish();
    if (keys_) keys_->finish();
    if (out_.motion) out_.motion->flush();
    if (out_.ros) out_.ros->flush();
}

void PlaybackWriter::writeKeyframesJson(OutputFile& out) {
    std::string& b = out.buf();
    b += "{\"names\": [";
    for (std::size_t j = 0; j < kArmJointNames.size(); ++j) {
        if (j) b += ", ";
        appendJsonString(b, kArmJointNames[j]);
    }
    b += "],\n \"times\": [";
    for (int j = 0; j < kNumArmJoints; ++j) {
        out.buf() += j ? ",\n  [" : "\n  [";
        keys_->joints[static_cast<std::size_t>(j)].times->copyTo(out);
        out.buf() += "]";
    }
    out.buf() += "],\n \"controlPoints\": [";
    for (int j = 0; j < kNumArmJoints; ++j) {
        out.buf() += j ? ",\n  [" : "\n  [";
        keys_->joints[static_cast<std::size_t>(j)].keys->copyTo(out);
        out.buf() += "]";
    }
    out.buf() += "],\n \"toleranceDeg\": ";
    appendJsonNumber(out.buf(), opt_.keyframe_tolerance_deg);
    out.buf() += "}\n";
}

void PlaybackWriter::writeKeyframesPython(OutputFile& out) {
    std::string& b = out.buf();
    b += "#!/usr/bin/env python\n"
         "# -*- coding: utf-8 -*-\n"
         "\"\"\"Bezier keyframes of an obc result, in Choregraphe's layout, for NAOqi.\n"
         "\n"
         "    python keyframes.py [IP [PORT]]      (NAOqi's Python SDK; default nao.local 9559)\n"
         "\n"
         "Wakes the robot up, ";
    if (!opt_.posture.empty()) b += "goes to " + opt_.posture + ", ";
    b += "plays every joint's keys with\nALMotion.angleInterpolationBezier(names, times, keys), ";
    if (!opt_.posture.empty()) b += "goes to " + opt_.posture + " again ";
    b += "and rests.\nEach key is [angle, [3, -dt_before, dangle_before], [3, dt_after, dangle_after]] [rad, s]:\n"
         "the handles lie one third of the way to the neighbouring keys. Tolerance: ";
    appendNumber(b, opt_.keyframe_tolerance_deg);
    b += " deg.\n\"\"\"\n\nimport sys\n\nnames = list()\ntimes = list()\nkeys = list()\n";
    for (int j = 0; j < kNumArmJoints; ++j) {
        auto& J = keys_->joints[static_cast<std::size_t>(j)];
        out.buf() += "\nnames.append(\"";
        out.buf() += kArmJointNames[static_cast<std::size_t>(j)];
        out.buf() += "\")\ntimes.append([";
        J.times->copyTo(out);
        out.buf() += "])\nkeys.append([";
        J.keys->copyTo(out);
        out.buf() += "])\n";
        out.maybeFlush();
    }
    std::string& e = out.buf();
    e += "\n\ndef main():\n"
         "    from naoqi import ALProxy\n"
         "    ip = sys.argv[1] if len(sys.argv) > 1 else \"nao.local\"\n"
         "    port = int(sys.argv[2]) if len(sys.argv) > 2 else 9559\n"
         "    motion = ALProxy(\"ALMotion\", ip, port)\n";
    if (!opt_.posture.empty()) e += "    posture = ALProxy(\"ALRobotPosture\", ip, port)\n";
    e += "    motion.wakeUp()\n";
    if (!opt_.posture.empty()) e += "    posture.goToPosture(\"" + opt_.posture + "\", 0.5)\n";
    e += "    try:\n"
         "        motion.angleInterpolationBezier(names, times, keys)\n"
         "    finally:\n";
    if (!opt_.posture.empty()) e += "        posture.goToPosture(\"" + opt_.posture + "\", 0.5)\n";
    e += "        motion.rest()\n"
         "\n\nif __name__ == \"__main__\":\n"
         "    main()\n";
}

std::string PlaybackWriter::reportJson() const {
    std::string b = "\"playback\": {\"commands\": ";
    appendNumber(b, commands_);
    b += ", \"reduced\": ";
    b += opt_.reduce ? "true" : "false";
    b += ", \"tolerance_deg\": ";
    appendJsonNumber(b, opt_.keyframe_tolerance_deg);
    auto common = [&](const ReducerStats& s) {
        b += ", \"max_deviation_deg\": ";
        appendJsonNumber(b, worst(s.max_deviation_rad) * kRadToDeg);
        b += ", \"segments_over_speed\": ";
        appendNumber(b, s.segments_over_speed);
        b += ", \"segments_over_limits\": ";
        appendNumber(b, s.segments_over_limits);
    };
    if (motion_) {
        b += ",\n  \"motion\": {\"file\": \"motion.motion\", \"rows\": ";
        appendNumber(b, motion_rows_);
        b += ", \"same_millisecond_left_out\": ";
        appendNumber(b, motion_dropped_);
        common(motion_->stats());
        b += "}";
    }
    if (keys_) {
        b += ",\n  \"keyframes\": {\"files\": [\"keyframes.json\", \"keyframes.py\"], \"keys\": {";
        long long total = 0;
        JointVector dev = JointVector::Zero();
        ReducerStats all;
        for (int j = 0; j < kNumArmJoints; ++j) {
            const ReducerStats& s = keys_->joints[static_cast<std::size_t>(j)].reducer->stats();
            if (j) b += ", ";
            appendJsonString(b, kArmJointNames[static_cast<std::size_t>(j)]);
            b += ": ";
            appendNumber(b, s.keys);
            total += s.keys;
            dev(j) = s.max_deviation_rad(j);
            all.segments_over_speed += s.segments_over_speed;
            all.segments_over_limits += s.segments_over_limits;
            all.corners += s.corners;
            all.keys_between += s.keys_between;
        }
        b += "}, \"keys_total\": ";
        appendNumber(b, total);
        b += ", \"max_deviation_deg_per_joint\": {";
        for (int j = 0; j < kNumArmJoints; ++j) {
            if (j) b += ", ";
            appendJsonString(b, kArmJointNames[static_cast<std::size_t>(j)]);
            b += ": ";
            appendJsonNumber(b, dev(j) * kRadToDeg);
        }
        b += "}, \"corners\": ";
        appendNumber(b, all.corners);
        b += ", \"keys_between_commands\": ";
        appendNumber(b, all.keys_between);
        all.max_deviation_rad = dev;
        common(all);
        b += "}";
    }
    if (ros_) {
        b += ",\n  \"ros\": {\"file\": \"trajectory.yaml\", \"points\": ";
        appendNumber(b, ros_points_);
        b += ", \"points_between_commands\": ";
        appendNumber(b, ros_->stats().keys_between);
        common(ros_->stats());
        b += "}";
    }
    b += "}";
    return b;
}

std::string PlaybackWriter::reportText() const {
    std::string b = "Playback (";
    appendNumber(b, commands_);
    b += " commands";
    if (opt_.reduce || keys_) b += ", keys within " + formatNumber(opt_.keyframe_tolerance_deg) + " deg";
    b += "):\n";
    auto dev = [](const ReducerStats& s) { return formatFixed(worst(s.max_deviation_rad) * kRadToDeg, 3); };
    if (motion_)
        b += "  motion.motion: " + std::to_string(motion_rows_) + " rows, largest deviation " +
             dev(motion_->stats()) + " deg\n";
    if (keys_) {
        b += "  keyframes.json, keyframes.py: keys";
        double worst_deg = 0.0;
        for (int j = 0; j < kNumArmJoints; ++j) {
            const ReducerStats& s = keys_->joints[static_cast<std::size_t>(j)].reducer->stats();
            b += ' ';
            b += kArmJointNames[static_cast<std::size_t>(j)];
            b += ' ' + std::to_string(s.keys);
            worst_deg = std::max(worst_deg, s.max_deviation_rad(j) * kRadToDeg);
        }
        b += ", largest deviation " + formatFixed(worst_deg, 3) + " deg\n";
    }
    if (ros_)
        b += "  trajectory.yaml: " + std::to_string(ros_points_) + " points, largest deviation " +
             dev(ros_->stats()) + " deg\n";
    return b;
}

std::vector<std::string> PlaybackWriter::warnings() const {
    std::vector<std::string> w;
    auto check = [&](const ReducerStats& s, const std::string& file) {
        auto segments = [](long long n) { return std::to_string(n) + (n == 1 ? " segment" : " segments"); };
        if (s.segments_over_speed > 0)
            w.push_back(file + ": " + segments(s.segments_over_speed) +
                        " between keys faster than the speed limit (as the commands there are)");
        if (s.segments_over_limits > 0)
            w.push_back(file + ": " + segments(s.segments_over_limits) + " between keys outside the joint limits");
    };
    if (motion_) check(motion_->stats(), "motion.motion");
    if (keys_) {
        ReducerStats all;
        for (const auto& J : keys_->joints) {
            all.segments_over_speed += J.reducer->stats().segments_over_speed;
            all.segments_over_limits += J.reducer->stats().segments_over_limits;
        }
        check(all, "keyframes.json");
    }
    if (ros_) check(ros_->stats(), "trajectory.yaml");
    return w;
}

void PlainCommandFeed::onWindow(const WindowResult&, const std::vector<SampleOut>& samples) {
    for (const SampleOut& s : samples) to_.command(lead_in_s_ + s.t_s, s.command);
}

}  // namespace obc
