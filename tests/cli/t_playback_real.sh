# The players' files on every public recording obc reads (../shared/data/real: the Kinect-era
# recordings, the BVH boxer, the C3D capture and the MediaPipe landmarks), with --preset thesis
# and --preset fidelity: tests/cli/check_playback.py parses them back and checks them against
# commands.json, independently of obc: trajectory.yaml at every command, its cubic segments
# inside the joint limits and under the speed limit at 1 ms steps, starting and ending at rest;
# keyframes.json within its 1 deg of every command, no key changing slope by more than the
# acceleration limit times 20 ms. Then reduced with --keyframes 1, and at the command rate.
# (scripts/players-check prints the same figures per recording.)
need_real_data
python3 -c 'import yaml' 2>/dev/null || skip "python3-yaml is not installed (scripts/setup --test-deps)"
CHECK="python3 $OBC_SOURCE_DIR/tests/cli/check_playback.py"
kinect_recordings
R=$OBC_REAL_DATA_DIR
ALL=("${RECORDINGS[@]}")
for f in "$R"/bvh/*.bvh "$R"/c3d/*.c3d "$R"/mediapipe/*.json; do
  [ -f "$f" ] && ALL+=("$f")
done
[ "${#ALL[@]}" -ge 13 ] && pass || fail "only ${#ALL[@]} recordings found"
for f in "${ALL[@]}"; do
  for preset in thesis fidelity; do
    out=pl-$preset-$(basename "$f")
    run "$OBC" fit "$f" -o "$out" -q --preset $preset --outputs commands,report,keyframes,ros
    expect_status 0
    if $CHECK "$out" > check.out 2>&1; then pass; else fail "$f --preset $preset: $(tail -5 check.out)"; fi
  done
done
for f in "${RECORDINGS[@]}"; do
  out=kf-$(basename "$f")
  run "$OBC" fit "$f" -o "$out" -q --outputs commands,report,motion,keyframes,ros --keyframes 1
  expect_status 0
  if $CHECK "$out" --tol 1 > check.out 2>&1; then pass; else fail "$f: $(tail -5 check.out)"; fi
done
A=$A11
run "$OBC" fit "$A" -o a11-every -q --outputs commands,report,motion,ros --tempo auto
expect_status 0
if $CHECK a11-every > check.out 2>&1; then pass; else fail "a11 at the command rate: $(tail -5 check.out)"; fi
finish
