# Shared by the tests of scripts/play-on-nao and keyframes.py (sourced after lib.sh): the
# recording stand-in for NAOqi (nao_standin.py) in both module layouts, and the check of the
# calls it recorded (check_player_calls.py). Debian's python3 runs them; it is a dependency.
PY=/usr/bin/python3
PLAYER="$OBC_SOURCE_DIR/scripts/play-on-nao"
HELPERS="$OBC_SOURCE_DIR/tests/cli"
if [ ! -x "$PY" ]; then
  fail "$PY not found (Debian's python3 is needed by these tests)"
  finish
fi
mkdir -p fake_naoqi fake_qi
echo "from nao_standin import ALProxy" > fake_naoqi/naoqi.py
echo "from nao_standin import Session" > fake_qi/qi.py

# standin API [ENV=VALUE...] -- CMD...: runs CMD (status in $status, ./stdout, ./stderr) with
# the stand-in of API (naoqi or qi) importable, its calls logged afresh to ./calls.log
standin() {
  local api=$1
  shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  rm -f calls.log
  run env PYTHONPATH="$PWD/fake_$api:$HELPERS" FAKE_LOG="$PWD/calls.log" "${envs[@]}" "$@"
}

# calls_are RESULT MODE API [OPTIONS]: ./calls.log is the documented sequence (check_player_calls.py)
calls_are() {
  local out
  if out=$("$PY" "$HELPERS/check_player_calls.py" calls.log "$@" 2>&1); then
    pass
    [ -n "$out" ] && echo "$*: $out"
  else
    fail "the calls ($*): $(echo "$out" | head -c 3000)"
  fi
}

# refused MESSAGE: the run refused with exit 1 and the one line MESSAGE (a fixed string), and
# the stand-in recorded no call
refused() {
  expect_status 1
  expect_stdout "$1"
  expect_eq "$(wc -l < stdout)" 1 "the refusal is not one line: $(head -c 600 stdout)"
  if [ -e calls.log ]; then fail "calls were made: $(head -c 300 calls.log)"; else pass; fi
}
