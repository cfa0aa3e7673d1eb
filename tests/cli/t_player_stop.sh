# Ctrl-C (SIGINT) and SIGTERM stop the arms within 0.1 s: the player and keyframes.py post the
# motion and wait for it in 20 ms steps. Timed with the recording stand-in (its motions last
# as long as their keys, FAKE_SPEED=1), from the signal to the killTasksUsingResources call,
# five runs of each signal for each module layout; then the calls after the stop are the
# documented ones (the task stopped, back slowly to the posture, rest) and the exit is 130.
source "$OBC_SOURCE_DIR/tests/cli/player_lib.sh"

run "$OBC" fit "$DATA/wave.csv" -o res -q --outputs all
expect_status 0

for api in naoqi qi; do
  for sig in INT TERM; do
    standin $api FAKE_SPEED=1 -- "$PY" "$HELPERS/signal_stop.py" calls.log $sig 5 "$PY" "$PLAYER" res --ip 10.0.0.7 --port 9600
    expect_status 0
    echo "play-on-nao, $api: $(cat stdout)"
    expect_stdout "SIG$sig to killTasksUsingResources: largest"
    calls_are res interrupted $api
    standin $api FAKE_SPEED=1 -- "$PY" "$HELPERS/signal_stop.py" calls.log $sig 5 "$PY" res/keyframes.py 10.0.0.7 9600
    expect_status 0
    echo "keyframes.py, $api: $(cat stdout)"
    calls_are res interrupted $api --keyframes
  done
done

# the timing tells: a player that waits with one blocking call notices the signal only when
# the motion ends (2 s here), and fails it
cat > blocking.py <<'PY'
import sys
from naoqi import ALProxy
motion = ALProxy("ALMotion", "10.0.0.7", 9600)
task = motion.post.angleInterpolation(["LShoulderPitch"], [[1.4]], [[2.0]], True)
try:
    motion.wait(task, 0)
except KeyboardInterrupt:
    motion.killTasksUsingResources(["LShoulderPitch"])
    sys.exit(130)
PY
standin naoqi FAKE_SPEED=1 -- "$PY" "$HELPERS/signal_stop.py" calls.log INT 1 "$PY" blocking.py
expect_status 1
expect_stdout "SIGINT to killTasksUsingResources: largest 1"
echo "a blocking wait: $(cat stdout)"
