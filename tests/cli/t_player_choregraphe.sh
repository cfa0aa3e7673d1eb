# keyframes.py pasted into a Choregraphe box (NAOqi 2.8, Python 2.7) as its docstring says:
# the box's script (keyframes.py, then the box's class with the docstring's lines) has only
# syntax Python 2.7 accepts, loads without a call (keyframes.py's own main stays out of a box),
# plays through the box's ALProxy (the recording stand-in) with the documented calls, and the
# box's onStop input stops the arms within 0.1 s, back slowly to the first keys' pose, rest.
source "$OBC_SOURCE_DIR/tests/cli/player_lib.sh"

run "$OBC" fit "$DATA/wave.csv" -o stand -q --outputs keyframes,commands,report
expect_status 0
echo '[1.0, 0.3, -1.2, -0.8, 1.1, -0.3, 1.2, 0.9]' > pose.json
run "$OBC" fit "$DATA/wave.csv" -o current -q --outputs keyframes,commands,report --posture current:pose.json
expect_status 0

for r in stand current; do
  standin naoqi FAKE_ANGLES='[1.0, 0.3, -1.2, -0.8, 1.1, -0.3, 1.2, 0.9]' -- \
    "$PY" "$HELPERS/choregraphe_box.py" $r/keyframes.py box_$r.py play
  expect_status 0
  calls_are $r ok naoqi --keyframes --box
  run "$PY" "$HELPERS/py27_syntax.py" box_$r.py
  expect_status 0
  standin naoqi FAKE_SPEED=1 FAKE_ANGLES='[1.0, 0.3, -1.2, -0.8, 1.1, -0.3, 1.2, 0.9]' -- \
    "$PY" "$HELPERS/choregraphe_box.py" $r/keyframes.py box_$r.py stop
  expect_status 0
  expect_stdout "onInput_onStop to killTasksUsingResources:"
  echo "$r: $(cat stdout)"
  calls_are $r interrupted naoqi --keyframes --box
done
grep -q "^class MyClass(GeneratedClass):" box_stand.py && pass || fail "the box's script has no class"
