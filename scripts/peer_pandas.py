#!/usr/bin/python3
"""The obc fit pipeline written with pandas and numpy, as a peer for benchmarks and as an
independent implementation of the thesis' mathematics (docs/method.md §4, §6-§8).

    peer_pandas.py CAPTURE.csv -o OUT_DIR

Reads a wide skeleton CSV (`time` then `<joint>_x,_y,_z`, canonical camera frame: x depth,
y lateral, z up), computes the eight NAO arm angles by Appendix A for all frames at once,
fits the primitive weights per 5 s window, composes, runs the PI regulator, clips to the NAO
limits, applies the speed limiter, and writes OUT_DIR/trajectory.csv, commands.csv and
weights.csv (the last in a layout of its own).

The input is assumed clean (all six arm joints present and finite in every frame); the gap
repair of obc is not reproduced. Singular poses hold the previous frame's angle, as obc does.
"""

import argparse
import os
import sys
import time as _time

import numpy as np
import pandas as pd

JOINTS = ["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
          "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll"]
FREQUENCIES = np.array([0.25, 0.5, 1.0, 2.0, 4.0])  # rad/s, Table 1 of the thesis
WINDOW_S = 5.0
KP = 0.15
KI = 0.00001
MAX_CONDITION = 1e12  # above this a window is solved by minimum norm instead
LIMIT_MIN = np.array([-2.0857, -0.3142, -2.0857, -1.5446, -2.0857, -1.3265, -2.0857, 0.0349])
LIMIT_MAX = np.array([2.0857, 1.3265, 2.0857, -0.0349, 2.0857, 0.3142, 2.0857, 1.5446])
SPEED_NOLOAD = np.array([8.268, 7.194, 8.268, 7.194, 8.268, 7.194, 8.268, 7.194])  # rad/s
SINGULAR_REL = 1e-9  # a direction shorter than this times its bone is undefined


def hold_last(values, singular):
    """Replaces singular entries with the previous frame's value (0 before the first)."""
    if not singular.any():
        return values
    s = pd.Series(np.where(singular, np.nan, values))
    return s.ffill().fillna(0.0).to_numpy()


def arm_chain(bicep, forearm, c, s, left):
    """Appendix A for one arm over all frames. bicep, forearm: (n, 3) arrays in (d, l, h)."""
    # Square the body up: the transpose of the heading rotation about the vertical.
    b_d = c * bicep[:, 0] + s * bicep[:, 1]
    b_l = -s * bicep[:, 0] + c * bicep[:, 1]
    b_h = bicep[:, 2]
    f_d = c * forearm[:, 0] + s * forearm[:, 1]
    f_l = -s * forearm[:, 0] + c * forearm[:, 1]
    f_h = forearm[:, 2]
    bicep_len = np.linalg.norm(bicep, axis=1)
    forearm_len = np.linalg.norm(forearm, axis=1)

    # Shoulder pitch from the upper arm's depth and height; undefined for an arm straight sideways.
    pitch = hold_last(np.arctan2(-b_h, -b_d), np.hypot(b_h, b_d) <= SINGULAR_REL * bicep_len)
    cp, sp = np.cos(pitch), np.sin(pitch)
    # Un-pitch about the lateral axis.
    b_d1 = cp * b_d + sp * b_h
    f_d1 = cp * f_d + sp * f_h
    f_h1 = -sp * f_d + cp * f_h

    # Shoulder roll, then un-roll the forearm about the vertical.
    roll = np.arctan2(-b_l, -b_d1)
    cr, sr = np.cos(roll), np.sin(roll)
    f_d2 = cr * f_d1 + sr * f_l
    f_l2 = -sr * f_d1 + cr * f_l

    # Elbow yaw, opposite signs for the two arms; undefined for a straight elbow.
    raw_yaw = np.arctan2(-f_h1, f_l2) if left else np.arctan2(f_h1, -f_l2)
    yaw = hold_last(raw_yaw, np.hypot(f_h1, f_l2) <= SINGULAR_REL * forearm_len)
    cy, sy = np.cos(yaw), np.sin(yaw)
    # Un-yaw about the depth axis, then the elbow roll.
    f_l3 = cy * f_l2 - sy * f_h1
    elbow_roll = np.arctan2(-f_l3, -f_d2)
    return [pitch, roll, yaw, elbow_roll]


def arm_angles(df):
    """The eight NAO arm angles [rad] for every frame: an (n, 8) array."""
    def pos(name):
        return df[[name + "_x", name + "_y", name + "_z"]].to_numpy(dtype=np.float64)

    ls, le, lh = pos("left_shoulder"), pos("left_elbow"), pos("left_hand")
    rs, re, rh = pos("right_shoulder"), pos("right_elbow"), pos("right_hand")
    sh = rs - ls
    heading = np.arctan2(-sh[:, 0], sh[:, 1])
    c, s = np.cos(heading), np.sin(heading)
    left = arm_chain(le - ls, lh - le, c, s, left=True)
    right = arm_chain(re - rs, rh - re, c, s, left=False)
    return np.column_stack(left + right)


def window_index(t):
    """Window 0 holds 0 <= t <= T, window k >= 1 holds k T < t <= (k+1) T."""
    k = np.maximum(np.ceil(t / WINDOW_S) - 1.0, 0.0)
    # Settle the rounding of t / T against the exact comparisons of the definition.
    k = np.where(t > (k + 1.0) * WINDOW_S, k + 1.0, k)
    k = np.where((k > 0) & (t <= k * WINDOW_S), k - 1.0, k)
    return k.astype(np.int64)


def fit_windows(R, H, win):
    """alpha[k] (8 x N) solving Psi alpha^T = Phi per window, with plain-sum inner products."""
    starts = np.flatnonzero(np.r_[True, win[1:] != win[:-1]])
    psi = np.add.reduceat(R[:, :, None] * R[:, None, :], starts, axis=0)  # (W, N, N)
    phi = np.add.reduceat(R[:, :, None] * H[:, None, :], starts, axis=0)  # (W, N, 8)
    cond = np.linalg.cond(psi)
    ok = np.isfinite(cond) & (cond <= MAX_CONDITION)
    alpha = np.zeros((len(starts), H.shape[1], R.shape[1]))
    if ok.any():
        alpha[ok] = np.transpose(np.linalg.solve(psi[ok], phi[ok]), (0, 2, 1))
    for w in np.flatnonzero(~ok):
        # Badly conditioned: the minimum-norm fit over the well-determined eigen-directions.
        lam, v = np.linalg.eigh(psi[w])
        keep = (lam >= lam[-1] / MAX_CONDITION) & (lam > 0)
        if lam[-1] > 0 and keep.any():
            vk = v[:, keep]
            alpha[w] = ((vk / lam[keep]) @ (vk.T @ phi[w])).T
    # Map each window's weights back onto its samples.
    sample_window = np.repeat(np.arange(len(starts)), np.diff(np.r_[starts, len(win)]))
    return alpha, win[starts], sample_window, ok


def pi_regulate(desired, start):
    """The PI regulator of Appendix B, one step per sample: the output starts at `start` (0 in
    the thesis; obc's safe command stage starts it at the posture), integral and error at 0."""
    n, m = desired.shape
    out = np.empty_like(desired)
    regulated = np.array(start, dtype=float)
    integral = np.zeros(m)
    last_error = np.zeros(m)
    for i in range(n):
        error = desired[i] - regulated
        integral += last_error
        regulated = regulated + KP * error + KI * integral
        out[i] = regulated
        last_error = error
    return out


def speed_limit(t, p, v):
    """c_0 = p_0, c_i = c_(i-1) + clamp(p_i - c_(i-1), -v dt_i, +v dt_i)."""
    n = len(t)
    out = np.empty_like(p)
    if n == 0:
        return out
    dt = np.maximum(np.diff(t, prepend=t[0]), 0.0)
    step_max = dt[:, None] * v[None, :]
    c = p[0].copy()
    out[0] = c
    step_min = -step_max
    for i in range(1, n):
        c = c + np.minimum(np.maximum(p[i] - c, step_min[i]), step_max[i])
        out[i] = c
    return out


def run(capture, out_dir, timings, exact=False, regulator_start=(0.0,) * 8):
    t0 = _time.perf_counter()
    # pandas' default float parser may be one ulp off; round_trip parses exactly, more slowly.
    df = pd.read_csv(capture, float_precision="round_trip" if exact else None)
    timings["read"] = _time.perf_counter() - t0

    t0 = _time.perf_counter()
    time_s = df["time"].to_numpy(dtype=np.float64)
    human = arm_angles(df)
    timings["ik"] = _time.perf_counter() - t0

    t0 = _time.perf_counter()
    t = time_s - time_s[0]
    R = np.cos(t[:, None] * FREQUENCIES[None, :])
    win = window_index(t)
    alpha, win_ids, sample_window, ok = fit_windows(R, human, win)
    composed = np.einsum("ni,nji->nj", R, alpha[sample_window])
    timings["fit"] = _time.perf_counter() - t0

    t0 = _time.perf_counter()
    regulated = pi_regulate(composed, regulator_start)
    timings["pi"] = _time.perf_counter() - t0

    t0 = _time.perf_counter()
    command = speed_limit(t, np.clip(regulated, LIMIT_MIN, LIMIT_MAX), SPEED_NOLOAD)
    timings["limit"] = _time.perf_counter() - t0

    t0 = _time.perf_counter()
    os.makedirs(out_dir, exist_ok=True)
    columns = {"time": time_s}
    for j, name in enumerate(JOINTS):
        columns[name + "_human"] = human[:, j]
        columns[name + "_composed"] = composed[:, j]
        columns[name + "_regulated"] = regulated[:, j]
        columns[name + "_persample"] = command[:, j]  # obc's J_persample (J_command in 0.1.0)
    pd.DataFrame(columns).to_csv(os.path.join(out_dir, "trajectory.csv"), index=False)
    commands = pd.DataFrame(command, columns=JOINTS)
    commands.insert(0, "time", time_s)
    commands.to_csv(os.path.join(out_dir, "commands.csv"), index=False)
    weights = pd.DataFrame(alpha.reshape(len(win_ids), -1),
                           columns=[f"{j}_w{i}" for j in JOINTS for i in range(len(FREQUENCIES))])
    weights.insert(0, "window", win_ids)
    weights.to_csv(os.path.join(out_dir, "weights.csv"), index=False)
    timings["write"] = _time.perf_counter() - t0
    return len(df), len(win_ids), int((~ok).sum())


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("capture", help="wide skeleton CSV")
    ap.add_argument("-o", "--output", required=True, help="output folder")
    ap.add_argument("--exact", action="store_true",
                    help="parse numbers exactly (correctly rounded), for cross-checks")
    ap.add_argument("--timings", action="store_true", help="print the time of each stage to stderr")
    ap.add_argument("--regulator-start", default="0,0,0,0,0,0,0,0", metavar="ANGLES",
                    help="the regulator's first output, eight angles [rad] (obc's safe stage: "
                         "the posture's, commands.json's postureAngles)")
    args = ap.parse_args(argv)
    timings = {}
    start = [float(x) for x in args.regulator_start.split(",")]
    if len(start) != 8:
        ap.error("--regulator-start needs eight angles")
    frames, windows, truncated = run(args.capture, args.output, timings, args.exact, start)
    if args.timings:
        stages = " ".join(f"{k}={v:.3f}s" for k, v in timings.items())
        print(f"peer: {frames} frames, {windows} windows ({truncated} truncated); {stages}",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
