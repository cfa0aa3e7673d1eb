# scripts/play-on-nao and keyframes.py use only syntax Python 2.7 and 3 both accept (the
# naoqi SDK of NAOqi 2.1 to 2.8 is Python 2.7; Debian has no Python 2): py27_syntax.py walks
# their syntax trees with Python 3's ast. It must pass for the player and for keyframes.py of
# each posture kind, and fail on a copy of the player with an f-string and on one construct
# of each kind it knows.
source "$OBC_SOURCE_DIR/tests/cli/player_lib.sh"
CHECK="$HELPERS/py27_syntax.py"

run "$PY" "$CHECK" "$PLAYER"
expect_status 0
expect_stdout "play-on-nao: Python 2.7 and 3"

echo '[1.0, 0.3, -1.2, -0.8, 1.1, -0.3, 1.2, 0.9]' > pose.json
for posture in StandInit Crouch current:pose.json; do
  run "$OBC" fit "$DATA/wave.csv" -o "res_${posture%%:*}" -q --outputs keyframes,commands,report --posture "$posture"
  expect_status 0
  run "$PY" "$CHECK" "res_${posture%%:*}/keyframes.py"
  expect_status 0
  expect_stdout "keyframes.py: Python 2.7 and 3"
done
# keyframes.py needs no __future__ import, so that it may be pasted below other code
if grep -q "__future__" res_StandInit/keyframes.py; then fail "keyframes.py imports from __future__"; else pass; fi

# a copy of the player with an f-string fails, naming the line
sed 's|say("chunk %d of %d from %.3f s" % (k + 1, len(chunks), offset))|say(f"chunk {k + 1}")|' "$PLAYER" > fstring.py
expect_eq "$(grep -c 'say(f"chunk' fstring.py)" 1 "the f-string was not put in"
run "$PY" "$CHECK" fstring.py
expect_status 1
expect_stdout_re() { if grep -qE -- "$1" stdout; then pass; else fail "stdout does not match /$1/: $(head -c 600 stdout)"; fi; }
expect_stdout_re "^fstring.py:[0-9]+: f-string$"

# one construct of each kind; every line must be found
cat > constructs.py <<'PY'
class Old: pass                                  # old-style class
def kwonly(a, *, b): pass                         # keyword-only parameter b
def posonly(a, /, b): pass                        # positional-only parameters
def annotated(a: int) -> int: pass                # annotation of parameter a
x: int = 1                                        # variable annotation
def gen():
    yield from gen()                              # yield from
async def co(): pass                              # async def
first, *others = [1, 2]                           # starred target
merged = {**{}, "a": 1}                           # ** in a dict display
listed = [*others]                                # starred target or display item
product = x @ x                                   # the @ operator
if (n := 1): pass                                 # assignment expression
half = 1 / 2                                      # / without from __future__ import division
print("a")                                        # print without from __future__ import print_function
big = 1_000                                       # underscore in the number
raw = rb"x"                                       # string prefix rb
def outer():
    v = 1
    def inner():
        nonlocal v                                # nonlocal
    raise ValueError() from None                  # raise ... from
exec("1")                                         # exec
isinstance(x, str)                                # isinstance(..., str)
try: pass
except OSError: pass                              # except OSError without IOError
open("f", encoding="utf-8")                       # open(encoding=...)
max([], default=0)                                # max(default=...)
import math; math.isfinite(1.0)                   # math.isfinite
kwonly(*[1], *[2])                                # more than one * in a call
kwonly(**{}, b=1)                                 # a keyword argument after **kwargs
text = "caf\u00e9"                                # non-ASCII string literal
def gen2():
    yield 1
    return 2                                      # return with a value in a generator
kwonly(1, *[2],)                                  # a comma after *args
kwonly(1, **{"b": 2},)                            # a comma after **kwargs
count = bytes(3)                                  # bytes(x)
whole = round(2.5)                                # round(x)
import os; os.makedirs("d", exist_ok=True)        # makedirs(exist_ok=...)
import sys; sys.stdout.buffer.write(b"")          # stdout.buffer
PY
run "$PY" "$CHECK" constructs.py
expect_status 1
for what in "old-style" "keyword-only parameter b" "positional-only parameters" "annotation of parameter a" \
    "variable annotation" "yield from" "async def" "starred target" "** in a dict display" "the @ operator" \
    "assignment expression" "/ without from __future__ import division" \
    "print without from __future__ import print_function" "underscore in the number" "string prefix rb" \
    "nonlocal" "raise ... from" "exec (not in Python 2.7)" "isinstance(..., str)" "except OSError without IOError" \
    "open(encoding=...)" "max(default=...)" "math.isfinite" "more than one * in a call" \
    "a keyword argument after **kwargs" "non-ASCII string literal" "return with a value in a generator" \
    "a comma after *args or **kwargs" "bytes(x)" "round(x)" "makedirs(exist_ok=...)" "stdout.buffer"; do
  expect_stdout "$what"
done
# each commented line has a finding on that line
lines=$(grep -n '#' constructs.py | cut -d: -f1 | sort -n | tr '\n' ' ')
found=$(sed -n 's/^constructs.py:\([0-9]*\):.*/\1/p' stdout | sort -un | tr '\n' ' ')
for l in $lines; do
  case " $found " in *" $l "*) pass ;; *) fail "line $l of constructs.py has no finding: $(sed -n "${l}p" constructs.py)" ;; esac
done

# what both accept passes (each line also compiles under Python 2.7.18)
cat > allowed.py <<'PY'
from __future__ import print_function, division
import io
def f(*args, **kw): return args
f(1, *[2], **{})
f(*[1], key=1)
f(key=1, *[2])
x = [i for i in range(3)]
d = {k: 1 for k in "ab"}
with io.open("allowed.py") as a, io.open("allowed.py") as b: pass
y = x[...]
print("a", end="")
z = 1 / 2
class A(object):
    @staticmethod
    def g(): pass
try: pass
except (IOError, OSError) as e: pass
lam = lambda *a, **k: a
u = u"text" + "text"
b = b"bytes" + br"raw"
o = 0o17 + 0b1 + 0x1f
def gen():
    yield 1
    return
PY
run "$PY" "$CHECK" allowed.py
expect_status 0
