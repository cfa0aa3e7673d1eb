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

namespace {

// keyframes.py's steps after its lists: Python 2.7 and 3 alike, and no __future__ import (a
// Choregraphe box's script may not begin with the file): no print, no division.
constexpr const char* kKeyframesPlayer = R"PY(

ARM_CHAINS = ["LArm", "RArm"]
DEG = 0.017453292519943295
IN_DEG = 57.29577951308232
STEP_S = 0.02


def say(msg):
    sys.stdout.write("keyframes.py: " + msg + "\n")
    sys.stdout.flush()


class Naoqi(object):
    """ALMotion and ALRobotPosture as ALProxy gives them (naoqi SDK, Choregraphe)."""

    def __init__(self, motion, posture):
        self.motion, self.posture = motion, posture

    def start(self):
        return self.motion.post.angleInterpolationBezier(names, times, keys)

    def running(self, task):
        return self.motion.isRunning(task)

    def stop(self, task):
        self.motion.stop(task)


class Qi(Naoqi):
    """The same as a qi.Session's services: the call with _async=True gives a future."""

    def start(self):
        return self.motion.angleInterpolationBezier(names, times, keys, _async=True)

    def running(self, task):
        if not task.isFinished():
            return True
        if task.hasError():
            raise RuntimeError(task.error())
        return False

    def stop(self, task):
        task.cancel()


def first_pose():
    """The arms' angles at the first keys: obc's keys start at the posture."""
    return [float(k[0][0]) for k in keys]


def pose_error(robot):
    measured = robot.motion.getAngles(names, True)
    for name, got, want in zip(names, measured, first_pose()):
        if abs(got - want) > 3.0 * DEG:
            return ("%s is at %.1f deg, the keys start at %.1f deg (more than 3 deg off): refusing "
                    "to play" % (name, got * IN_DEG, want * IN_DEG))
    return None


def prepare(robot):
    """Wake up, collision protection, stiffness, posture: None, or why not to play."""
    robot.motion.wakeUp()
    if not robot.motion.getCollisionProtectionEnabled("Arms"):
        say('collision protection of "Arms" is off: enabling it')
        robot.motion.setCollisionProtectionEnabled("Arms", True)
        if not robot.motion.getCollisionProtectionEnabled("Arms"):
            return 'collision protection of "Arms" cannot be enabled: refusing to play'
    robot.motion.setStiffnesses(ARM_CHAINS, 1.0)
    if POSTURE is None:
        return pose_error(robot)
    if not robot.posture.goToPosture(POSTURE, 0.5):
        return "goToPosture(%s) failed: refusing to play" % POSTURE
    return None


def quiet():
    try:  # outside the main thread (a Choregraphe box) there are no handlers to change
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    except ValueError:
        pass


def attempt(what, call):
    try:
        call()
    except Exception as e:
        say("%s failed: %s" % (what, e))


def stop_and_rest(robot, task):
    """Stops the arms at once, then slowly back to the first keys' pose, and rest."""
    quiet()
    attempt("killTasksUsingResources", lambda: robot.motion.killTasksUsingResources(names))
    if task is not None:
        attempt("stopping the task", lambda: robot.stop(task))
    attempt("the return", lambda: robot.motion.angleInterpolationWithSpeed(names, first_pose(), 0.1))
    attempt("rest", robot.motion.rest)


def play(robot, stop_asked=None):
    """The steps; stop_asked() true stops as Ctrl-C does. 0 played, 1 refused or failed, 130
    stopped."""
    if REFUSED is not None:
        say("error: " + REFUSED + ": refusing to play")
        return 1
    if POSTURE is None:
        why = pose_error(robot)
        if why:
            say("error: " + why)
            return 1
    task = None
    try:
        why = prepare(robot)
        if why:
            say("error: " + why)
            attempt("rest", robot.motion.rest)
            return 1
        task = robot.start()
        while robot.running(task):
            if stop_asked is not None and stop_asked():
                raise KeyboardInterrupt
            time.sleep(STEP_S)
    except KeyboardInterrupt:
        stop_and_rest(robot, task)
        say("stopped: the arms went back slowly, then rest")
        return 130
    except Exception as e:
        stop_and_rest(robot, task)
        say("error: NAOqi: %s: stopped, back, rest" % e)
        return 1
    quiet()
    if POSTURE is not None:
        attempt("goToPosture", lambda: robot.posture.goToPosture(POSTURE, 0.5))
    attempt("rest", robot.motion.rest)
    return 0


def on_signal(signum, frame):
    raise KeyboardInterrupt


def main():
    if REFUSED is not None:  # before connecting: nothing is sent
        say("error: " + REFUSED + ": refusing to play")
        return 1
    ip = sys.argv[1] if len(sys.argv) > 1 else "nao.local"
    port = int(sys.argv[2]) if len(sys.argv) > 2 else 9559
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    try:
        from naoqi import ALProxy
        robot = Naoqi(ALProxy("ALMotion", ip, port), ALProxy("ALRobotPosture", ip, port))
    except ImportError:
        import qi
        session = qi.Session()
        session.connect("tcp://%s:%d" % (ip, port))
        robot = Qi(session.service("ALMotion"), session.service("ALRobotPosture"))
    return play(robot)


if __name__ == "__main__" and "GeneratedClass" not in globals():  # not in a Choregraphe box
    sys.exit(main())
)PY";

}  // namespace

void PlaybackWriter::writeKeyframesPython(OutputFile& out, const std::string& refusal) {
    const bool named = !opt_.posture.empty();
    std::string& b = out.buf();
    b += "#!/usr/bin/env python\n"
         "# -*- coding: utf-8 -*-\n"
         "\"\"\"Bezier keyframes of an obc result, in Choregraphe's layout, for NAOqi.\n"
         "\n"
         "    python keyframes.py [IP [PORT]]      (default nao.local 9559)\n"
         "\n"
         "Python 2.7 with the naoqi SDK (NAOqi 2.1 to 2.8), or Python 3 with NAOqi 2.9's qi. The file\n"
         "carries the steps of obc's scripts/play-on-nao and needs no other file:\n\n";
    b += "  0. refuse, before connecting, a result whose keys obc's checks did not pass (REFUSED below:\n"
         "     keys in collision with the body, keys not checked, --command-stage plain's commands);\n";
    if (!named)
        b += "     every arm joint within 3 deg of the first keys (the pose of --posture current:FILE),\n"
             "     else refuse: nothing is sent;\n";
    b += "  1. ALMotion.wakeUp(); the arms' collision protection on (refuse and rest when it cannot\n"
         "     be); the arms' stiffness 1;\n";
    b += named ? "  2. ALRobotPosture.goToPosture(\"" + opt_.posture + "\", 0.5);\n"
               : "  2. the pose checked again (refuse and rest);\n";
    b += "  3. ALMotion.post.angleInterpolationBezier(names, times, keys), waited for in 20 ms steps;\n";
    b += named ? "  4. goToPosture(\"" + opt_.posture + "\", 0.5) again; ALMotion.rest().\n"
               : "  4. ALMotion.rest().\n";
    b += "\n"
         "Ctrl-C or SIGTERM (in Choregraphe, the box's onStop) stops the arms within a step\n"
         "(killTasksUsingResources, then the task), brings them slowly back to the first keys' pose\n"
         "and rests. Each key is [angle, [3, -dt_before, dangle_before], [3, dt_after, dangle_after]]\n"
         "[rad, s] (man obc, keyframes.json). Tolerance: ";
    appendNumber(b, opt_.keyframe_tolerance_deg);
    b += " deg.\n"
         "\n"
         "In Choregraphe (NAOqi 2.8): paste the whole file at the top of a Python box's script,\n"
         "above `class MyClass(GeneratedClass):`, and give the class\n"
         "\n"
         "    def onLoad(self):\n"
         "        self.stop_asked = False\n"
         "\n"
         "    def onInput_onStart(self):\n"
         "        self.stop_asked = False\n"
         "        play(Naoqi(ALProxy(\"ALMotion\"), ALProxy(\"ALRobotPosture\")), lambda: self.stop_asked)\n"
         "        self.onStopped()\n"
         "\n"
         "    def onInput_onStop(self):\n"
         "        self.stop_asked = True\n"
         "\"\"\"\n\nimport signal\nimport sys\nimport time\n\n";
    b += named ? "POSTURE = \"" + opt_.posture + "\"\n" : "POSTURE = None  # the keys start from the robot's pose\n";
    // why obc's own checks say these keys must not be played (None: they passed)
    b += "REFUSED = ";
    if (refusal.empty()) b += "None\n";
    else appendJsonString(b, refusal), b += "\n";
    b += "\nnames = list()\ntimes = list()\nkeys = list()\n";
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
    out.buf() += kKeyframesPlayer;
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
