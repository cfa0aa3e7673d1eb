# What the report calls "command" is what the robot plays, on every real recording obc reads
# (../shared/data/real), with both presets: trajectory.csv's J_played is commands.csv's keys
# interpolated linearly at each frame's key time (lead_in_s + tempo_factor x (t - t0)) within
# 1e-9 rad, and report.json's command-stage mean limb-direction error equals the same
# recomputed from commands.csv within 0.05 deg (tests/cli/check_played.py). The trajectory.csv
# written to standard output is the folder's.
need_real_data
kinect_recordings
R=$OBC_REAL_DATA_DIR
for f in "${RECORDINGS[@]}" "$R"/bvh/*.bvh "$R"/c3d/*.c3d "$R"/mediapipe/*.json; do
  [ -f "$f" ] || continue
  for preset in thesis fidelity; do
    out=res-$preset-$(basename "$f")
    run "$OBC" fit "$f" -o "$out" -q --preset "$preset"
    expect_status 0
    if /usr/bin/python3 "$OBC_SOURCE_DIR/tests/cli/check_played.py" "$out" 1e-9 0.05 > check.out 2>&1; then pass
    else fail "$f --preset $preset: $(cat check.out)"; fi
  done
done
run bash -c "'$OBC' fit '$A11' --preset fidelity --stdout trajectory < /dev/null > a11.csv"
expect_status 0
cmp -s a11.csv "res-fidelity-$(basename "$A11")/trajectory.csv" && pass || fail "a11: trajectory.csv on standard output differs"
