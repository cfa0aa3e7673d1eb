#!/usr/bin/env python3
"""Checks the players' files of a result folder against its commands, independently of obc.

Usage: check_playback.py DIR [--tol DEG] [--speed nominal|noload] [--max-key-fraction F]
                         [--accel RAD_S2]

DIR holds commands.json and any of motion.motion, keyframes.json (with keyframes.py) and
trajectory.yaml. --tol: the --keyframes tolerance the result was made with (without it the
files must hold every command). --accel: the run's acceleration limit (report.json's when DIR
has one, else 40): no key of keyframes.json may change slope by more than it times 20 ms.
Prints one line per violated rule and exits 1 when there is any, else prints a summary line
per file.

The Bezier curves of keyframes.json are evaluated here as NAOqi defines them (general
handles: the time of a handle is solved for, not assumed to be a third of the interval).
trajectory.yaml's cubic segments are evaluated at 1 ms steps (and at their ends): inside the
joint limits, no faster than the speed limit; its first point is the first command at rest at
time 0, its last at rest, and without --tol every command is one of its points.
"""
import json
import math
import os
import runpy
import sys
import types

import yaml

NAMES = ["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
         "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll"]
LO = [-2.0857, -0.3142, -2.0857, -1.5446, -2.0857, -1.3265, -2.0857, 0.0349]
HI = [2.0857, 1.3265, 2.0857, -0.0349, 2.0857, 0.3142, 2.0857, 1.5446]
NOMINAL = [6.14, 5.33, 6.14, 5.33, 6.14, 5.33, 6.14, 5.33]
NOLOAD = [8.268, 7.194, 8.268, 7.194, 8.268, 7.194, 8.268, 7.194]
DEG = math.pi / 180
EPS = 1e-9


def bezier(p0, p1, p2, p3, u):
    v = 1 - u
    return p0 * v * v * v + 3 * p1 * u * v * v + 3 * p2 * u * u * v + p3 * u * u * u


def dbezier(p0, p1, p2, p3, u):
    v = 1 - u
    return 3 * ((p1 - p0) * v * v + 2 * (p2 - p1) * u * v + (p3 - p2) * u * u)


class Segment:
    """One Bezier segment in the (time, angle) plane between two keys."""

    def __init__(self, t0, k0, t1, k1):
        self.x = (t0, t0 + k0[2][1], t1 + k1[1][1], t1)
        self.y = (k0[0], k0[0] + k0[2][2], k1[0] + k1[1][2], k1[0])

    def u_at(self, t):
        lo, hi = 0.0, 1.0
        for _ in range(60):  # x(u) increases: bisection
            mid = 0.5 * (lo + hi)
            if bezier(*self.x, mid) < t:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def value(self, t):
        return bezier(*self.y, self.u_at(t))

    def speed_and_range(self, n=200):
        vmax, ymin, ymax = 0.0, float("inf"), -float("inf")
        for i in range(n + 1):
            u = i / n
            dx = dbezier(*self.x, u)
            dy = dbezier(*self.y, u)
            if dx > 0:
                vmax = max(vmax, abs(dy / dx))
            y = bezier(*self.y, u)
            ymin, ymax = min(ymin, y), max(ymax, y)
        return vmax, ymin, ymax


def hermite(t0, q0, v0, t1, q1, v1, t):
    h = t1 - t0
    s = (t - t0) / h
    return ((2 * s ** 3 - 3 * s ** 2 + 1) * q0 + (s ** 3 - 2 * s ** 2 + s) * h * v0 +
            (-2 * s ** 3 + 3 * s ** 2) * q1 + (s ** 3 - s ** 2) * h * v1)


def dhermite(t0, q0, v0, t1, q1, v1, t):
    h = t1 - t0
    s = (t - t0) / h
    return ((6 * s ** 2 - 6 * s) * q0 + (3 * s ** 2 - 4 * s + 1) * h * v0 + (-6 * s ** 2 + 6 * s) * q1 +
            (3 * s ** 2 - 2 * s) * h * v1) / h


def ros_segments(ts, pts, vlim):
    """trajectory.yaml's segments at 1 ms steps: (outside the limits, over speed, largest
    speed / limit, largest distance past a limit [rad])."""
    outside = over = 0
    ratio = past = 0.0
    for s in range(len(pts) - 1):
        a, b = pts[s], pts[s + 1]
        t0, t1 = ts[s], ts[s + 1]
        steps = max(1, int(math.ceil((t1 - t0) / 0.001)))
        bad_lim = bad_speed = False
        for j in range(8):
            q0, v0, q1, v1 = a["positions"][j], a["velocities"][j], b["positions"][j], b["velocities"][j]
            for k in range(steps + 1):
                t = min(t0 + 0.001 * k, t1)
                y = hermite(t0, q0, v0, t1, q1, v1, t)
                dy = abs(dhermite(t0, q0, v0, t1, q1, v1, t))
                ratio = max(ratio, dy / vlim[j])
                out = max(LO[j] - y, y - HI[j])
                past = max(past, out)
                # ROS times are whole nanoseconds: 1e-6 of the speed limit is their rounding
                bad_speed = bad_speed or dy > vlim[j] * (1 + 1e-6)
                bad_lim = bad_lim or out > 1e-9
        outside += bad_lim
        over += bad_speed
    return outside, over, ratio, past


def key_steps(keys, limit):
    """keyframes.json's slope steps at one joint's keys: (keys over the limit, largest step);
    the first key comes from rest and the last one ends there."""
    over, worst = 0, 0.0
    for k in keys:
        before = k[1][2] / k[1][1] if k[1][1] != 0 else 0.0
        after = k[2][2] / k[2][1] if k[2][1] != 0 else 0.0
        step = abs(after - before)
        worst = max(worst, step)
        over += step > limit * (1 + 1e-6)
    return over, worst


def main():
    args = sys.argv[1:]
    folder = args[0]
    tol_deg, speed, max_fraction, accel = None, "nominal", None, None
    i = 1
    while i < len(args):
        if args[i] == "--tol":
            tol_deg = float(args[i + 1])
        elif args[i] == "--speed":
            speed = args[i + 1]
        elif args[i] == "--max-key-fraction":
            max_fraction = float(args[i + 1])
        elif args[i] == "--accel":
            accel = float(args[i + 1])
        i += 2
    if accel is None:
        accel = 40.0
        rpath = os.path.join(folder, "report.json")
        if os.path.exists(rpath):
            with open(rpath) as f:
                accel = json.load(f).get("command_stage", {}).get("accel_limit_rad_s2", accel)
    step_limit = accel * 0.02
    vlim = NOMINAL if speed == "nominal" else NOLOAD
    tol = (tol_deg if tol_deg is not None else 0.0) * DEG
    bad = []

    # the commands as commands.json holds them: the time origin of every player's file
    with open(os.path.join(folder, "commands.json")) as f:
        cmds = json.load(f)
    if cmds["names"] != NAMES:
        bad.append("commands.json: names %s" % cmds["names"])
    cmd_t = [float(t) for t in cmds["timeLists"][0]]
    cmd_q = [[float(cmds["angleLists"][j][k]) for j in range(8)] for k in range(len(cmd_t))]
    n = len(cmd_t)

    # ---- keyframes.json and keyframes.py
    kpath = os.path.join(folder, "keyframes.json")
    if os.path.exists(kpath):
        with open(kpath) as f:
            doc = json.load(f)
        if doc.get("names") != NAMES:
            bad.append("keyframes.json: names %s" % doc.get("names"))
        ktol = doc.get("toleranceDeg")
        if tol_deg is not None and ktol != tol_deg:
            bad.append("keyframes.json: toleranceDeg %s, not %s" % (ktol, tol_deg))
        ktol = (ktol if isinstance(ktol, (int, float)) else 0.0) * DEG
        worst = 0.0
        counts = []
        steps_over, step_worst = 0, 0.0
        for j, name in enumerate(NAMES):
            times, keys = doc["times"][j], doc["controlPoints"][j]
            counts.append(len(keys))
            o, w = key_steps(keys, step_limit)
            steps_over += o
            step_worst = max(step_worst, w)
            if o:
                bad.append("keyframes.json: %s: %d keys change slope by more than %.4g rad/s (up to %.4f)"
                           % (name, o, step_limit, w))
            if len(times) != len(keys) or not keys:
                bad.append("keyframes.json: %s has %d times and %d keys" % (name, len(times), len(keys)))
                continue
            if any(b <= a for a, b in zip(times, times[1:])) or times[0] <= 0:
                bad.append("keyframes.json: %s's times are not positive and increasing" % name)
            for t, k in zip(times, keys):
                if not (len(k) == 3 and k[1][0] == 3 and k[2][0] == 3 and isinstance(k[0], float)):
                    bad.append("keyframes.json: %s: key %s is not [angle, [3, dt, da], [3, dt, da]]" % (name, k))
                    break
                if not LO[j] - EPS <= k[0] <= HI[j] + EPS:
                    bad.append("keyframes.json: %s: key %r outside the limits" % (name, k[0]))
            segs = [Segment(times[s], keys[s], times[s + 1], keys[s + 1]) for s in range(len(keys) - 1)]
            for s in segs:
                v, ymin, ymax = s.speed_and_range()
                if v > vlim[j] * (1 + 1e-6):
                    bad.append("keyframes.json: %s: %.6f rad/s between keys at %.4f s" % (name, v, s.x[0]))
                if ymin < LO[j] - 1e-9 or ymax > HI[j] + 1e-9:
                    bad.append("keyframes.json: %s: the curve leaves the limits at %.4f s" % (name, s.x[0]))
            si = 0
            for t, q in zip(cmd_t, cmd_q):
                if t < times[0] or t > times[-1]:
                    bad.append("keyframes.json: %s: command at %.4f s outside the keys" % (name, t))
                    continue
                while si + 1 < len(segs) and t > times[si + 1]:
                    si += 1
                y = keys[0][0] if not segs else segs[si].value(t)
                d = abs(y - q[j])
                worst = max(worst, d)
                if d > ktol + 1e-9:
                    bad.append("keyframes.json: %s: %.6f deg from the command at %.4f s" % (name, d / DEG, t))
            if max_fraction is not None and len(keys) > max_fraction * n:
                bad.append("keyframes.json: %s: %d keys for %d commands" % (name, len(keys), n))
        # keyframes.py: the same lists, played through a NAOqi stand-in
        calls = []

        # (collision protection on, postures reached, the robot at the first keys, a posted
        # call done at once: tests/cli/nao_standin.py stands in for the rest of NAOqi)
        replies = {"getCollisionProtectionEnabled": True, "goToPosture": True, "isRunning": False,
                   "getAngles": [k[0][0] for k in doc["controlPoints"]]}

        class Proxy:
            def __init__(self, module, ip, port):
                self.module = module
                self.post = self

            def __getattr__(self, method):
                return lambda *a: calls.append((self.module, method, a)) or replies.get(method)

        fake = types.ModuleType("naoqi")
        fake.ALProxy = Proxy
        sys.modules["naoqi"] = fake
        script = runpy.run_path(os.path.join(folder, "keyframes.py"), run_name="obc_check")
        if script["names"] != NAMES or script["times"] != doc["times"] or script["keys"] != doc["controlPoints"]:
            bad.append("keyframes.py: its lists differ from keyframes.json")
        sys.argv = ["keyframes.py", "192.0.2.1"]
        status = script["main"]()
        if script.get("REFUSED") is not None:
            # obc's checks did not pass (keys in collision or not checked, the plain stage):
            # refused before any call
            if status != 1 or calls:
                bad.append("keyframes.py: REFUSED is set, yet it did not refuse before any call")
        else:
            played = [c for c in calls if c[1] == "angleInterpolationBezier"]
            if len(played) != 1 or played[0][2] != (NAMES, doc["times"], doc["controlPoints"]):
                bad.append("keyframes.py: angleInterpolationBezier(names, times, keys) was not called once with the lists")
            if not calls or calls[-1][1] != "rest":
                bad.append("keyframes.py: does not end with rest()")
        print("keyframes.json: keys %s for %d commands, largest deviation %.4f deg, "
              "%d keys changing slope by more than %.4g rad/s, largest step %.4f rad/s"
              % (counts, n, worst / DEG, steps_over, step_limit, step_worst))

    # ---- motion.motion
    mpath = os.path.join(folder, "motion.motion")
    if os.path.exists(mpath):
        with open(mpath) as f:
            lines = f.read().split("\n")
        if lines[-1] != "":
            bad.append("motion.motion: no final newline")
        lines = lines[:-1]
        head = lines[0].split(",")
        if head[:2] != ["#WEBOTS_MOTION", "V1.0"] or head[2:] != NAMES:
            bad.append("motion.motion: header %s" % head)
        ms, vals = [], []
        for k, line in enumerate(lines[1:]):
            if len(line) >= 4096:
                bad.append("motion.motion: row %d longer than Webots' line buffer" % (k + 1))
            f = line.split(",")
            mm, ss, mmm = f[0].split(":")
            if len(ss) != 2 or len(mmm) != 3 or int(ss) >= 60:
                bad.append("motion.motion: time %s" % f[0])
            ms.append(int(mm) * 60000 + int(ss) * 1000 + int(mmm))
            if f[1] != "Pose%d" % (k + 1):
                bad.append("motion.motion: pose name %s" % f[1])
            vals.append([float(x) for x in f[2:]])
            if len(f) != 10:
                bad.append("motion.motion: row %d has %d fields" % (k + 1, len(f)))
        if any(b <= a for a, b in zip(ms, ms[1:])):
            bad.append("motion.motion: times not strictly increasing")
        # every row is a command: the one whose time rounds to its millisecond
        by_ms = {}
        for t, q in zip(cmd_t, cmd_q):
            by_ms.setdefault(int(math.floor(t * 1000 + 0.5)), q)
        for m, v in zip(ms, vals):
            if by_ms.get(m) != v:
                bad.append("motion.motion: the row at %d ms is not the command there" % m)
                break
        if tol_deg is None and len(ms) != len(by_ms):
            bad.append("motion.motion: %d rows for %d commands" % (len(ms), len(by_ms)))
        # Webots interpolates linearly between rows: within the tolerance at every command
        worst, r = 0.0, 0
        for m in sorted(by_ms):
            q = by_ms[m]
            while r + 1 < len(ms) - 1 and m > ms[r + 1]:
                r += 1
            if len(ms) == 1 or m <= ms[0]:
                y = vals[0]
            else:
                a = (m - ms[r]) / (ms[r + 1] - ms[r])
                y = [vals[r][j] + a * (vals[r + 1][j] - vals[r][j]) for j in range(8)]
            d = max(abs(y[j] - q[j]) for j in range(8))
            worst = max(worst, d)
            if d > tol + 1e-9:
                bad.append("motion.motion: %.6f deg from the command at %d ms" % (d / DEG, m))
                break
        print("motion.motion: %d rows, largest deviation %.4f deg" % (len(ms), worst / DEG))

    # ---- trajectory.yaml
    ypath = os.path.join(folder, "trajectory.yaml")
    if os.path.exists(ypath):
        with open(ypath) as f:
            msg = yaml.safe_load(f)
        if msg["header"] != {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}:
            bad.append("trajectory.yaml: header %s" % msg["header"])
        if msg["joint_names"] != NAMES:
            bad.append("trajectory.yaml: joint_names %s" % msg["joint_names"])
        pts = msg["points"]
        ts = []
        for p in pts:
            if set(p) != {"positions", "velocities", "accelerations", "effort", "time_from_start"}:
                bad.append("trajectory.yaml: point fields %s" % sorted(p))
                break
            tf = p["time_from_start"]
            if not (isinstance(tf["sec"], int) and isinstance(tf["nanosec"], int) and 0 <= tf["nanosec"] < 10 ** 9):
                bad.append("trajectory.yaml: time_from_start %s" % tf)
            ts.append(tf["sec"] + tf["nanosec"] * 1e-9)
            for key in ("positions", "velocities"):
                if len(p[key]) != 8 or not all(isinstance(x, float) for x in p[key]):
                    bad.append("trajectory.yaml: %s %s are not eight floats" % (key, p[key]))
            if any(not LO[j] - EPS <= p["positions"][j] <= HI[j] + EPS for j in range(8)):
                bad.append("trajectory.yaml: a point outside the limits at %.4f s" % ts[-1])
        if any(b <= a for a, b in zip(ts, ts[1:])):
            bad.append("trajectory.yaml: times not strictly increasing")
        if not pts or ts[0] != 0 or pts[0]["positions"] != cmd_q[0] or any(pts[0]["velocities"]):
            bad.append("trajectory.yaml: the first point is not the first command at rest at time 0")
        if pts and any(pts[-1]["velocities"]):
            bad.append("trajectory.yaml: the last point is not at rest")
        if tol_deg is None:
            at = {round(t * 1e9): p["positions"] for t, p in zip(ts, pts)}
            missing = [t for t, q in zip(cmd_t, cmd_q) if at.get(round(t * 1e9)) != q]
            if missing:
                bad.append("trajectory.yaml: %d commands are not points (the first at %.4f s)"
                           % (len(missing), missing[0]))
        outside, over, ratio, past = ros_segments(ts, pts, vlim)
        if outside:
            bad.append("trajectory.yaml: %d segments leave the limits (by up to %.6f deg)" % (outside, past / DEG))
        if over:
            bad.append("trajectory.yaml: %d segments faster than the speed limit (up to %.6f of it)" % (over, ratio))
        worst, s = 0.0, 0
        for t, q in zip(cmd_t, cmd_q):
            while s + 1 < len(pts) - 1 and t > ts[s + 1] + 5e-10:
                s += 1
            if len(pts) == 1:
                y = pts[0]["positions"]
            else:
                a, b = pts[s], pts[s + 1]
                tt = min(max(t, ts[s]), ts[s + 1])
                y = [hermite(ts[s], a["positions"][j], a["velocities"][j], ts[s + 1], b["positions"][j],
                             b["velocities"][j], tt) for j in range(8)]
            d = max(abs(y[j] - q[j]) for j in range(8))
            worst = max(worst, d)
            # nanosecond times: a curve moving at 8 rad/s moves 8e-9 rad in a rounding
            if d > tol + 1e-7:
                bad.append("trajectory.yaml: %.6f deg from the command at %.4f s" % (d / DEG, t))
                break
        print("trajectory.yaml: %d points, largest deviation %.4f deg, %d segments outside the limits, "
              "%d over speed at 1 ms steps, largest speed %.6f of the limit"
              % (len(pts), worst / DEG, outside, over, ratio))

    for b in bad[:30]:
        print(b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
