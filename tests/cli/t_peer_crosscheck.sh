# Cross-check of the mathematics: obc fit against the independent pandas/numpy implementation
# (scripts/peer_pandas.py) on synthetic captures, trajectory.csv compared column by column.
PY=/usr/bin/python3
[ -x "$PY" ] || skip "$PY not found"
"$PY" -c 'import pandas, numpy' 2>/dev/null || skip "$PY lacks pandas or numpy"
PEER="$OBC_SOURCE_DIR/scripts/peer_pandas.py"

# compare OBC_TRAJECTORY PEER_TRAJECTORY: IK angles to 1e-9, composed/regulated/command to 1e-6.
compare() {
  run "$PY" - "$1" "$2" <<'EOF'
import sys
import numpy as np
import pandas as pd

obc = pd.read_csv(sys.argv[1], float_precision="round_trip")
peer = pd.read_csv(sys.argv[2], float_precision="round_trip")
problems = []
if len(obc) != len(peer):
    problems.append(f"rows: obc {len(obc)}, peer {len(peer)}")
missing = [c for c in peer.columns if c not in obc.columns]
if missing:
    problems.append(f"columns missing from obc: {missing}")
n = min(len(obc), len(peer))
worst = []
for col in peer.columns:
    if col in missing:
        continue
    tol = 1e-9 if col == "time" or col.endswith("_human") else 1e-6
    a = obc[col].to_numpy(dtype=float)[:n]
    b = peer[col].to_numpy(dtype=float)[:n]
    d = np.abs(a - b)
    d[np.isnan(a) & np.isnan(b)] = 0.0
    d[np.isnan(a) ^ np.isnan(b)] = np.inf
    i = int(np.argmax(d)) if n else 0
    m = float(d[i]) if n else 0.0
    worst.append((m / tol, col, m, tol))
    if not m <= tol:
        problems.append(f"{col}: max |obc - peer| = {m:.3g} > {tol:g} at row {i} "
                        f"(time {peer['time'].iloc[i]}: obc {a[i]!r}, peer {b[i]!r})")
worst.sort(reverse=True)
for r, col, m, tol in worst[:4]:
    print(f"closest to tolerance: {col} max diff {m:.3g} (tolerance {tol:g})")
for p in problems:
    print(p)
sys.exit(1 if problems else 0)
EOF
  if [ "$status" -eq 0 ]; then pass; else fail "$3: obc and the peer disagree: $(head -c 2000 stdout) $(head -c 600 stderr)"; fi
}

# name, duration [s], extra synth options: a clean capture, a noisy one (noise reaches more
# poses, including near-straight elbows), one turned away from the camera, and one whose last
# window holds 3 samples for 5 primitives (the minimum-norm, truncated solve).
cases=(
  "clean 60"
  "noisy 60 --noise 0.02"
  "turned 20 --heading 2.0 --noise 0.01"
  "short 5.1"
)
for c in "${cases[@]}"; do
  read -r name duration extra <<<"$c"
  # shellcheck disable=SC2086 # extra holds separate options
  run "$OBC" synth --duration "$duration" --rate 30 --seed 11 $extra -o "$name.csv"
  expect_status 0
  run "$OBC" fit "$name.csv" -o "obc_$name"
  expect_status 0
  expect_file "obc_$name/trajectory.csv"
  # the safe stage's regulator starts at the posture (commands.json's postureAngles)
  start=$("$PY" -c 'import json, sys; print(",".join(repr(a) for a in json.load(open(sys.argv[1]))["postureAngles"]))' \
          "obc_$name/commands.json")
  run "$PY" "$PEER" --exact "$name.csv" -o "peer_$name" --regulator-start "$start"
  expect_status 0
  expect_file "peer_$name/trajectory.csv"
  if [ -f "obc_$name/trajectory.csv" ] && [ -f "peer_$name/trajectory.csv" ]; then
    compare "obc_$name/trajectory.csv" "peer_$name/trajectory.csv" "$name capture"
  fi
done

# the plain stage keeps the thesis' regulator, started at 0
run "$OBC" fit clean.csv -o obc_plain --command-stage plain
expect_status 0
run "$PY" "$PEER" --exact clean.csv -o peer_plain
expect_status 0
compare obc_plain/trajectory.csv peer_plain/trajectory.csv "clean capture, plain stage"
