# What README.md and man/obc.1 say about cases a new user meets, checked: a kinect1-sdk frame
# number lower than the one before and a mediapipe time going back are skipped and counted (as
# mmpose-3d and the live clocks' readers skip a backward time); `obc fit -` needs -o or --stdout; the terminal shows
# five warnings and says how many more the report holds; the composed RMS errors of
# data/wave.csv with 5, 1 and 0.5 s windows are the README's 12.1, 2.6 and 2.0 degrees.
need_real_data
f=$OBC_REAL_DATA_DIR/utkinect_action3d/joints_s01_e01.txt
awk 'NR == 40 { hold = $0; next } NR == 41 { print; print hold; next } { print }' "$f" > back.txt
run "$OBC" fit back.txt -o back -q
expect_status 0
grep -qF '"frame number lower than the one before": 1' back/report.json && pass || fail "kinect1-sdk: the backward frame is not skipped and counted"
grep -qF 'mmpose\-3d and kinect1\-sdk (a frame' "$OBC_SOURCE_DIR/man/obc.1" && pass || fail "man/obc.1 does not list kinect1-sdk's skip"

# mediapipe: JSON Lines of the real sample's landmarks, one time going back (60 ms after 80)
python3 - "$OBC_REAL_DATA_DIR/mediapipe/pose_test_world_landmarks.json" > mp.jsonl <<'PY'
import json, sys
lm = json.load(open(sys.argv[1]))["pose_world_landmarks"]
for t in (0, 40, 80, 60, 120, 160):
    print(json.dumps({"timestamp_ms": t, "pose_world_landmarks": lm}))
PY
run "$OBC" fit mp.jsonl -o mp -q
expect_status 0
grep -qF '"frames_skipped_by_reader": {"time lower than the frame before": 1}' mp/report.json && pass || fail "mediapipe: the backward time is not skipped and counted"
grep -qF '"frames_used": 5' mp/report.json && pass || fail "mediapipe: $(grep -o '"frames_used": [0-9]*' mp/report.json)"

run bash -c "'$OBC' fit - < '$DATA/wave.csv'"
expect_status 2
expect_stderr "obc: error: reading standard input: give -o DIR or --stdout ARTEFACT"

# seven warnings (repeated times, options the format ignores): five on the terminal, then how many more the report has
H=$(head -1 "$DATA/wave.csv")
{ echo "$H"; awk -F, -v OFS=, 'NR > 1 && NR <= 200 { if (NR % 25 == 0) { print; print } else print }' "$DATA/wave.csv"; } > rep.csv
run "$OBC" fit rep.csv -o rep --rate 30 --user 1 --body 1
expect_status 0
n=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["warnings"]))' rep/report.json)
expect_eq "$n" 7 "warnings in the report"
expect_eq "$(grep -c '^obc: warning: ' stderr)" 6 "warning lines on the terminal"
expect_stderr "obc: warning: rep.csv: 2 more warnings in the report"

for w in 5:12.1 1:2.6 0.5:2.0; do
  run "$OBC" fit "$DATA/wave.csv" --window "${w%%:*}" -o "w${w%%:*}" -q
  expect_status 0
  rms=$(python3 - "w${w%%:*}/trajectory.csv" <<'PY'
import csv, math, sys
J = ["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll"]
s = n = 0
for r in csv.DictReader(open(sys.argv[1])):
    for j in J:
        e = float(r[j + "_composed"]) - float(r[j + "_human"])
        s += e * e
        n += 1
print("%.1f" % math.degrees(math.sqrt(s / n)))
PY
)
  expect_eq "$rms" "${w##*:}" "RMS composed error with --window ${w%%:*}"
done
grep -qF '12.1 degrees with 5 s, 2.6 with 1 s, 2.0 with 0.5 s' "$OBC_SOURCE_DIR/README.md" && pass || fail "README's window figures"
