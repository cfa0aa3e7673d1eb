# scripts/play-on-nao on every Kinect-era public recording (../shared/data/real), with both
# presets: the player's own checks pass on obc's results (--dry-run), and played on the
# recording stand-in the calls are the documented sequence, the chunks join up to exactly
# commands.json's keys, and every join falls where each joint moves at most 5% of its speed
# limit (one call when the arms never rest). A result whose report lists keys in collision
# (obc warns and exits 0) is refused, with nothing sent.
need_real_data
source "$OBC_SOURCE_DIR/tests/cli/player_lib.sh"
kinect_recordings
colliding=0
for preset in thesis fidelity; do
  for f in "${RECORDINGS[@]}"; do
    out=$preset-$(basename "$f")
    run "$OBC" fit "$f" -o "$out" -q --preset $preset
    expect_status 0
    if grep -q '"keys_colliding": 0,' "$out/report.json"; then
      run "$PY" "$PLAYER" "$out" --dry-run
      if [ "$status" -eq 0 ]; then pass; else fail "$out: --dry-run refused: $(head -c 400 stdout)"; fi
      standin naoqi -- "$PY" "$PLAYER" "$out" --ip 10.0.0.7 --port 9600
      expect_status 0
      calls_are "$out" ok naoqi
    else
      colliding=$((colliding + 1))
      standin naoqi -- "$PY" "$PLAYER" "$out" --ip 10.0.0.7 --port 9600
      refused "keys in collision with the body"
      echo "$out: refused: $(cat stdout)"
      # keyframes.py of the same result refuses it too, before any call
      run "$OBC" fit "$f" -o "$out-kf" -q --preset $preset --outputs keyframes
      expect_status 0
      standin naoqi -- "$PY" "$out-kf/keyframes.py" 10.0.0.7 9600
      refused "keys in collision with the body"
    fi
  done
done
echo "$colliding of $((2 * ${#RECORDINGS[@]})) results refused for keys in collision"
