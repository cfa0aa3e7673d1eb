# The players' files on every public recording obc reads (../shared/data/real), reduced with
# --keyframes 1 and at the command rate: tests/cli/check_playback.py parses them back and
# checks them against commands.json (within 1 deg at every command, keys and curves inside the
# limits and under the nominal speeds, Webots rows equal to the commands).
need_real_data
python3 -c 'import yaml' 2>/dev/null || skip "python3-yaml is not installed (scripts/setup --test-deps)"
CHECK="python3 $OBC_SOURCE_DIR/tests/cli/check_playback.py"
kinect_recordings
for f in "${RECORDINGS[@]}"; do
  out=kf-$(basename "$f")
  run "$OBC" fit "$f" -o "$out" -q --outputs commands,motion,keyframes,ros --keyframes 1
  expect_status 0
  if $CHECK "$out" --tol 1 > check.out 2>&1; then pass; else fail "$f: $(tail -5 check.out)"; fi
done
A=$A11
run "$OBC" fit "$A" -o a11-every -q --outputs commands,motion,ros --tempo auto
expect_status 0
if $CHECK a11-every > check.out 2>&1; then pass; else fail "a11 at the command rate: $(tail -5 check.out)"; fi
finish
