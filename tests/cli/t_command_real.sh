# The safe command stage on every public recording obc reads (../shared/data/real): posture at
# both ends, the speed and acceleration limits, >= 20 ms between keys, no key in collision;
# and with --tempo auto on MSR a11 (a fast arm wave) a limb-direction error within 2 deg of
# the no-load case with an unbounded acceleration.
need_real_data
CHECK="python3 $OBC_SOURCE_DIR/tests/cli/check_commands.py"
kinect_recordings
for f in "${RECORDINGS[@]}"; do
  out=res-$(basename "$f")
  run "$OBC" fit "$f" -o "$out" -q
  expect_status 0
  if $CHECK "$out" > check.out 2>&1; then pass; else fail "$f: $(head -5 check.out)"; fi
done
A=$A11
run "$OBC" fit "$A" -o a11-auto -q --tempo auto
expect_status 0
if $CHECK a11-auto > check.out 2>&1; then pass; else fail "a11 --tempo auto: $(head -5 check.out)"; fi
run "$OBC" fit "$A" -o a11-noload -q --speed-limit noload --accel-limit 1e9
expect_status 0
if $CHECK a11-noload --speed noload --accel 1e9 > check.out 2>&1; then pass; else fail "a11 noload: $(head -5 check.out)"; fi
err() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["command_stage"]["limb_error_deg"]["command"])' "$1/report.json"; }
auto=$(err a11-auto)
noload=$(err a11-noload)
echo "a11 limb-direction error: --tempo auto $auto deg, noload $noload deg"
python3 -c "import sys; sys.exit(0 if $auto <= $noload + 2 else 1)" && pass || fail "a11: --tempo auto $auto deg, noload $noload deg"
