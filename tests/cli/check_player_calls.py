"""Checks the calls nao_standin.py recorded against the sequence play-on-nao (or keyframes.py)
documents, reading the result's files on its own:

    check_player_calls.py LOG RESULT MODE API [--keyframes [--box]] [--ip IP] [--port PORT]
                          [--stiffness S] [--chunks N] [--min-chunks N]

MODE: ok, enabled (protection off, then enabled), stuck (protection cannot be enabled: rest),
pose (a current posture more than 3 deg off: only getAngles), nothing (no call at all),
interrupted and failed (stopped while playing). API: naoqi or qi. For the player the chunks
must join up to exactly commands.json's keys, absolute, with float times, and every join must
fall where each joint moves at most 5% of its speed limit (report.json's, or the no-load speed
when it has none); for keyframes.py the one call carries keyframes.json's lists. Prints the
number of chunks and the largest speed at a join; exit 1 with the differences.
"""
import argparse
import json
import os
import sys

ARMS = ["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
        "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll"]
NOLOAD = [8.268, 7.194] * 4
problems = []


def expect(cond, what):
    if not cond:
        problems.append(what)
    return cond


def main():
    p = argparse.ArgumentParser()
    p.add_argument("log")
    p.add_argument("result")
    p.add_argument("mode", choices=["ok", "enabled", "stuck", "pose", "nothing", "interrupted", "failed"])
    p.add_argument("api", choices=["naoqi", "qi"])
    p.add_argument("--keyframes", action="store_true")
    p.add_argument("--box", action="store_true", help="keyframes.py in a Choregraphe box: ALProxy(module)")
    p.add_argument("--ip", default="10.0.0.7")
    p.add_argument("--port", type=int, default=9600)
    p.add_argument("--stiffness", type=float, default=1.0)
    p.add_argument("--chunks", type=int)
    p.add_argument("--min-chunks", type=int, default=1)
    a = p.parse_args()
    calls = [json.loads(line) for line in open(a.log)] if os.path.exists(a.log) else []
    if a.mode == "nothing":
        expect(calls == [], "calls were made: %s" % [c["call"] for c in calls[:5]])
        return report(None)
    cmd = json.load(open(os.path.join(a.result, "commands.json")))
    current = cmd["posture"] == "current"
    posture = cmd["posture"]
    if a.keyframes:
        kf = json.load(open(os.path.join(a.result, "keyframes.json")))
        back = [k[0][0] for k in kf["controlPoints"]]
    else:
        back = cmd["postureAngles"]
    if a.box:
        head = [("ALProxy", ["ALMotion"]), ("ALProxy", ["ALRobotPosture"])]
    elif a.api == "naoqi":
        head = [("ALProxy", ["ALMotion", a.ip, a.port]), ("ALProxy", ["ALRobotPosture", a.ip, a.port])]
    else:
        head = [("connect", ["tcp://%s:%d" % (a.ip, a.port)])]
    if current:
        head.append(("ALMotion.getAngles", [ARMS, True]))
    if a.mode != "pose":
        head += [("ALMotion.wakeUp", []), ("ALMotion.getCollisionProtectionEnabled", ["Arms"])]
        if a.mode in ("enabled", "stuck"):
            head += [("ALMotion.setCollisionProtectionEnabled", ["Arms", True]),
                     ("ALMotion.getCollisionProtectionEnabled", ["Arms"])]
        if a.mode == "stuck":
            head.append(("ALMotion.rest", []))
        else:
            head.append(("ALMotion.setStiffnesses", [["LArm", "RArm"], a.stiffness]))
            head.append(("ALMotion.getAngles", [ARMS, True]) if current
                        else ("ALRobotPosture.goToPosture", [posture, 0.5]))
    got = [(c["call"], c["args"]) for c in calls[:len(head)]]
    expect(got == head, "the calls begin\n  %s\nexpected\n  %s" % (got, head))
    rest = calls[len(head):]
    if a.mode in ("pose", "stuck"):
        expect(rest == [], "calls after refusing: %s" % [c["call"] for c in rest])
        return report(None)
    kind = "post" if a.api == "naoqi" else "async"
    play_name = "ALMotion.%s.%s" % (kind, "angleInterpolationBezier" if a.keyframes else "angleInterpolation")
    plays = []
    i = 0
    while i < len(rest) and rest[i]["call"] == play_name:
        plays.append(rest[i]["args"])
        task = 100 + len(plays)
        i += 1
        polls = 0
        poll = "ALMotion.isRunning" if a.api == "naoqi" else "future.isFinished"
        while i < len(rest) and rest[i]["call"] == poll:
            expect(rest[i]["args"] == [task], "poll of %s, expected task %d" % (rest[i]["args"], task))
            polls += 1
            i += 1
        expect(polls >= 1, "motion %d was not waited for" % len(plays))
        if a.api == "qi" and i < len(rest) and rest[i]["call"] == "future.hasError":
            i += 1
    tail = [(c["call"], c["args"]) for c in rest[i:]]
    if a.mode in ("interrupted", "failed"):
        expect(len(plays) >= 1, "nothing was played before the stop")
        stop = ("ALMotion.stop", [100 + len(plays)]) if a.api == "naoqi" else ("future.cancel", [100 + len(plays)])
        want = [("ALMotion.killTasksUsingResources", [ARMS]), stop,
                ("ALMotion.angleInterpolationWithSpeed", [ARMS, back, 0.1]), ("ALMotion.rest", [])]
    else:
        want = ([] if current else [("ALRobotPosture.goToPosture", [posture, 0.5])]) + [("ALMotion.rest", [])]
    expect(tail == want, "the calls end\n  %s\nexpected\n  %s" % ([t[0] for t in tail], [w[0] for w in want]))
    if a.keyframes:
        expect(len(plays) == 1, "keyframes.py made %d calls" % len(plays))
        if plays:
            expect(plays[0][:3] == [kf["names"], kf["times"], kf["controlPoints"]],
                   "the call's lists differ from keyframes.json's")
            expect(plays[0][3] is True, "times that are not floats")
        return report(None)
    return report(check_chunks(plays, cmd, a))


def check_chunks(plays, cmd, a):
    report_json = json.load(open(os.path.join(a.result, "report.json")))
    speeds = list(NOLOAD)
    for j, row in enumerate(report_json.get("command_stage", {}).get("joints", [])):
        if row.get("max_speed_rad_s"):
            speeds[j] = row["max_speed_rad_s"]
    names, angles, times = cmd["names"], cmd["angleLists"], cmd["timeLists"]
    joined_a = [[] for _ in names]
    joined_t = [[] for _ in names]
    offset = 0.0
    offsets = []
    for k, (cn, ca, ct, absolute, floats) in enumerate(plays):
        expect(cn == ARMS, "chunk %d names %s" % (k + 1, cn))
        expect(absolute is True, "chunk %d is not absolute" % (k + 1))
        expect(floats, "chunk %d has times that are not floats" % (k + 1))
        expect(all(t == ct[0] for t in ct), "chunk %d: the joints' times differ" % (k + 1))
        expect(ct[0][0] > 0 and all(y > x for x, y in zip(ct[0], ct[0][1:])), "chunk %d: times" % (k + 1))
        for j in range(len(cn)):
            joined_a[j].extend(ca[j])
            joined_t[j].extend(offset + x for x in ct[j])
        offsets.append(offset)
        offset += ct[0][-1]
    if a.mode == "ok":
        expect(len(plays) >= a.min_chunks, "%d chunks, expected at least %d" % (len(plays), a.min_chunks))
        if a.chunks is not None:
            expect(len(plays) == a.chunks, "%d chunks, expected %d" % (len(plays), a.chunks))
        for j in range(len(names)):
            expect(joined_a[j] == [float(x) for x in angles[j]], "%s: the chunks' angles differ" % names[j])
            expect(len(joined_t[j]) == len(times[j]) and
                   all(abs(x - y) < 1e-9 for x, y in zip(joined_t[j], times[j])),
                   "%s: the chunks' times differ" % names[j])
    worst = 0.0
    t = times[0]
    for off in offsets[1:]:
        k = min(range(len(t)), key=lambda i: abs(t[i] - off))
        expect(abs(t[k] - off) < 1e-9, "a join at %.6f s is not a key" % off)
        for j in range(len(names)):
            for i in (k, k + 1):
                prev, tp = (angles[j][i - 1], t[i - 1]) if i > 0 else (cmd["postureAngles"][j], 0.0)
                frac = abs(angles[j][i] - prev) / (t[i] - tp) / speeds[j]
                worst = max(worst, frac)
                expect(frac <= 0.05 + 1e-9, "join at %.3f s: %s at %.1f%% of its speed limit"
                       % (off, names[j], 100 * frac))
    return len(plays), worst


def report(chunks):
    for p in problems:
        print(p)
    if chunks is not None:
        print("chunks %d, largest speed at a join %.2f%% of the limit" % (chunks[0], 100 * chunks[1]))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
