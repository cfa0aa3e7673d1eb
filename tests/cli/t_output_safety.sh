# What obc writes never destroys what obc did not write: result folders are obc's only with
# their manifest and nothing else, links, obc synth -o, names of results, file names in JSON
# and on the terminal.
W="$DATA/wave.csv"
# same_bytes A B: the two files are byte-identical
same_bytes() { if cmp -s "$1" "$2"; then pass; else fail "$1 and $2 differ"; fi; }
# manifest_lists DIR: obc-manifest.json lists exactly the files in DIR (besides itself)
manifest_lists() {
  local listed actual
  listed=$(python3 -c 'import json,sys; print("\n".join(json.load(open(sys.argv[1]))["files"]))' "$1/obc-manifest.json")
  actual=$(cd "$1" && find . -type f ! -name obc-manifest.json | sed 's|^\./||' | LC_ALL=C sort)
  expect_eq "$listed" "$actual" "manifest of $1"
}

# --- a user's folder that merely looks like a result (report.json) is not replaced
mkdir p; echo '{}' > p/report.json; echo code > p/main.py; cp "$W" p/cap.csv
run "$OBC" fit p/cap.csv -o p
expect_status 73
expect_stderr "obc: error: output folder 'p' holds 'p/cap.csv', an input of this run"
same_bytes p/cap.csv "$W"
expect_eq "$(cat p/main.py)" code "main.py"
expect_eq "$(cat p/report.json)" '{}' "report.json"
expect_eq "$(ls -A p | tr '\n' ' ')" "cap.csv main.py report.json " "the folder's content"
expect_no_temp .
# the same folder given another input: refused, naming the first file obc did not write
run "$OBC" fit "$W" -o p
expect_status 73
expect_stderr "output folder 'p' is not an obc result (it has no obc-manifest.json) and holds 'p/cap.csv'"
expect_eq "$(cat p/main.py)" code "main.py"
# an input deeper inside a folder is found too
mkdir -p q/deep/er && cp "$W" q/deep/er/c.csv && echo 1 > q/a.txt
run "$OBC" fit q/deep/er/c.csv -o q
expect_status 73
expect_stderr "holds 'q/deep/er/c.csv', an input of this run"
same_bytes q/deep/er/c.csv "$W"
expect_file q/a.txt

# --- an obc result: its manifest lists every file, deterministic, and it is replaced
run "$OBC" fit "$W" -o r -q
expect_status 0
expect_complete_result r
manifest_lists r
if grep -qF '"obc_manifest": 1' r/obc-manifest.json && grep -qF '"version": ' r/obc-manifest.json; then pass
else fail "manifest layout: $(cat r/obc-manifest.json)"; fi
cp r/obc-manifest.json manifest-1
run "$OBC" fit "$W" -o r -q
expect_status 0
same_bytes r/obc-manifest.json manifest-1
# a file of the user's inside a result: refused, and both the file and the result stay
echo mine > r/notes.txt
cp r/commands.csv commands-before
run "$OBC" fit "$DATA/table2.csv" -o r -q
expect_status 73
expect_stderr "output folder 'r' holds 'r/notes.txt', which obc did not write (its obc-manifest.json does not list it)"
expect_eq "$(cat r/notes.txt)" mine "notes.txt"
same_bytes r/commands.csv commands-before
rm r/notes.txt
# a folder of the user's inside a result
mkdir r/mine
run "$OBC" fit "$W" -o r -q
expect_status 73
expect_stderr "holds 'r/mine/', which obc did not write"
expect_file r/report.json
rmdir r/mine
# a listed file missing
mv r/report.txt report.txt.aside
run "$OBC" fit "$W" -o r -q
expect_status 73
expect_stderr "output folder 'r' lacks 'r/report.txt', which its obc-manifest.json lists"
expect_file r/report.json
mv report.txt.aside r/report.txt
# a manifest obc did not write
cp r/obc-manifest.json manifest-ok
echo '{"files": []}' > r/obc-manifest.json
run "$OBC" fit "$W" -o r -q
expect_status 73
expect_stderr "its 'r/obc-manifest.json' is not a manifest obc wrote"
expect_file r/trajectory.csv
cp manifest-ok r/obc-manifest.json
# an input hard-linked into a result under a listed name: the same file (device and inode)
cp "$W" in.csv
ln -f in.csv r/report.txt
run "$OBC" fit in.csv -o r -q
expect_status 73
expect_stderr "holds 'r/report.txt', an input of this run"
same_bytes in.csv "$W"
# in a batch, a result folder that holds another input of the run is not replaced either
cp "$W" a.csv
"$OBC" fit a.csv -o batch/a -q
cp "$W" batch/a/b.csv
run "$OBC" fit a.csv batch/a/b.csv -o batch -q
expect_status 73
expect_stderr "obc: error: output folder 'batch/a' holds 'batch/a/b.csv', an input of this run"
expect_complete_result batch/b
same_bytes batch/a/b.csv "$W"
expect_file batch/a/report.json
# an empty folder is still fine
mkdir empty
run "$OBC" fit "$W" -o empty -q
expect_status 0
expect_complete_result empty
manifest_lists empty

# --- obc plot adds its files to the manifest, so the folder stays obc's
run "$OBC" plot r
expect_status 0
expect_file r/report.html
manifest_lists r
if grep -qF '"plots/LElbowRoll.svg"' r/obc-manifest.json && grep -qF '"report.html"' r/obc-manifest.json; then pass
else fail "plot files not in the manifest"; fi
expect_no_temp r
run "$OBC" fit "$W" -o r -q
expect_status 0
expect_no_path r/report.html
manifest_lists r
# obc plot replaces only plots and a report.html that obc wrote
"$OBC" fit "$W" -o mine -q
echo '<p>my page</p>' > mine/report.html
run "$OBC" plot mine
expect_status 73
expect_stderr "obc: error: cannot replace 'mine/report.html': obc did not write it (the folder's obc-manifest.json does not list it)"
expect_eq "$(cat mine/report.html)" '<p>my page</p>' "the user's report.html"
expect_no_path mine/plots
# a folder without a manifest (written by hand): drawn, and given a manifest of the new files
mkdir hand && cp r/trajectory.csv r/weights.csv r/report.json hand/
run "$OBC" plot hand
expect_status 0
expect_eq "$(python3 -c 'import json; print(len(json.load(open("hand/obc-manifest.json"))["files"]))')" 10 "files in hand's manifest (the joints, the limb-direction error, report.html)"
grep -qF '"report.json"' hand/obc-manifest.json && fail "hand's manifest lists a file obc did not write" || pass
run "$OBC" plot hand
expect_status 0
run "$OBC" fit "$W" -o hand -q
expect_status 73
expect_stderr "output folder 'hand' holds 'hand/report.json', which obc did not write"
same_bytes hand/trajectory.csv r/trajectory.csv
rm -rf hand2 && mkdir hand2 && cp r/trajectory.csv hand2/ && echo mine > hand2/report.html
run "$OBC" plot hand2
expect_status 73
expect_stderr "cannot replace 'hand2/report.html': obc did not write it (the folder has no obc-manifest.json)"
expect_eq "$(cat hand2/report.html)" mine "hand2/report.html"
expect_no_path hand2/plots
expect_no_path hand2/obc-manifest.json
# --plots: the pictures are in the manifest written with the result
run "$OBC" fit "$W" -o rp --plots -q
expect_status 0
manifest_lists rp
expect_file rp/plots/RElbowRoll.svg
# obc compare compares the manifest like the other files (its version is ignored)
run "$OBC" compare r empty
expect_status 0
expect_stdout "equal: 7 files"

# --- -o on a symbolic link to a folder writes into its target; the link stays
"$OBC" fit "$W" -o target -q
ln -s target link
run "$OBC" fit "$DATA/table2.csv" -o link -q
expect_status 0
if [ -L link ] && [ "$(readlink link)" = target ]; then pass; else fail "the link was replaced"; fi
grep -qF '"path": "'"$DATA"'/table2.csv"' target/report.json && pass || fail "the link's target holds the old result"
expect_complete_result target
expect_no_temp .
# through a link, the summary and messages name the link
run "$OBC" fit "$W" -o link
expect_status 0
expect_stdout "-> link/"
# a link to a file, and a dangling link, are refused and left alone
echo data > plain.txt
ln -s plain.txt file-link
ln -s no-such-place dangling
for l in file-link dangling; do
  run "$OBC" fit "$W" -o $l
  expect_status 73
  expect_stderr "obc: error: output '$l' is a symbolic link to something that is not a folder"
  if [ -L $l ]; then pass; else fail "$l was replaced"; fi
done
expect_eq "$(cat plain.txt)" data "the linked file"
expect_no_path no-such-place

# --- obc synth -o FILE is replaced atomically: SIGINT keeps the old file, leaves nothing
"$OBC" synth --duration 2 -o cap.csv
cp cap.csv cap-before.csv
"$OBC" synth --duration 36000 -o cap.csv 2> synth-err &
pid=$!
# the signal goes once synth writes its temporary file, so after it has set its handlers (a
# background job of a script starts with SIGINT ignored; a slow start would keep it ignored)
for _ in $(seq 200); do ls -A | grep -q 'obc-tmp' && break; sleep 0.1; done
kill -INT $pid
wait $pid
expect_eq "$?" 130 "synth status after SIGINT"
grep -qF "obc: interrupted" synth-err && pass || fail "synth: no interrupted message"
same_bytes cap.csv cap-before.csv
expect_eq "$(ls -A | grep -c 'obc-tmp')" 0 "temporary files of synth"
# a complete run replaces it, keeping its permissions
chmod 640 cap.csv
run "$OBC" synth --duration 3 -o cap.csv
expect_status 0
expect_eq "$(wc -l < cap.csv)" 92 "rows of the new capture"
expect_eq "$(stat -c %a cap.csv)" 640 "permissions kept"
# a full disk: the old file stays, nothing is left
mkdir -p small
if mount -t tmpfs -o size=64k tmpfs small 2>/dev/null; then
  "$OBC" synth --duration 1 -o small/s.csv
  cp small/s.csv s-before.csv
  run "$OBC" synth --duration 60 -o small/s.csv
  expect_status 74
  expect_stderr "cannot write 'small/s.csv': No space left on device"
  same_bytes small/s.csv s-before.csv
  expect_eq "$(ls -A small)" "s.csv" "files on the full disk"
  umount small
else
  echo "note: cannot mount a small tmpfs here; synth on a full disk is covered by the SIGINT case"
fi
# a device is written directly, never replaced
run "$OBC" synth --duration 1 -o /dev/null
expect_status 0
[ -c /dev/null ] && pass || fail "/dev/null replaced"
run bash -c "'$OBC' synth --duration 1 -o /dev/stdout | wc -l"
expect_status 0
expect_eq "$(cat stdout)" 32 "rows through /dev/stdout"
# a link to a file replaces the file and stays a link; a link to nothing is refused
echo old > linked.csv
ln -s linked.csv to-linked.csv
run "$OBC" synth --duration 1 -o to-linked.csv
expect_status 0
if [ -L to-linked.csv ]; then pass; else fail "the link was replaced by a file"; fi
expect_eq "$(wc -l < linked.csv)" 32 "rows in the linked file"
ln -s nowhere.csv to-nothing.csv
run "$OBC" synth --duration 1 -o to-nothing.csv
expect_status 73
expect_stderr "obc: error: output 'to-nothing.csv' is a symbolic link to nothing"
expect_no_path nowhere.csv

# --- obc synth's numbers are bounded: exit 2 naming option, value and bound, no file
for c in "--duration 1e300|--duration is 1e+300: must be 0 to 1e+07 seconds" \
         "--duration -1|--duration is -1: must be 0 to 1e+07 seconds" \
         "--rate 1e300|--rate is 1e+300: must be above 0 and at most 1e+06 Hz" \
         "--rate 0|--rate is 0: must be above 0" \
         "--duration 1e6 --rate 1e4|--duration 1e+06 at --rate 10000 is 10000000001 frames: must be at most 1000000000 frames" \
         "--heading nan|--heading: 'nan' is not a plain decimal number" \
         "--heading inf|--heading: 'inf' is not a plain decimal number" \
         "--noise -1|--noise is -1: must be a finite number of metres >= 0" \
         "--noise nan|--noise: 'nan' is not a plain decimal number" \
         "--decimals 18|--decimals is 18: must be 0 to 17" \
         "--decimals -1|--decimals is -1: must be 0 to 17"; do
  args=${c%%|*}; msg=${c#*|}
  run "$OBC" synth $args -o bounded.csv
  expect_status 2
  expect_stderr "obc: error: $msg"
  expect_no_path bounded.csv
done
run "$OBC" synth -o ''
expect_status 2
expect_stderr "obc: error: -o: the file name is empty"

# --- JSON is valid UTF-8 whatever the file name; messages escape control characters
cp "$W" $'b\xff.csv'
run "$OBC" fit $'b\xff.csv' -o utf
expect_status 0
expect_stderr "obc: warning: the input's file name is not valid UTF-8; in report.json each byte of it that is not part of a UTF-8 character is U+FFFD"
expect_stdout 'b\xff.csv -> utf/'
run python3 -c '
import json, sys
d = json.load(open(sys.argv[1], encoding="utf-8", errors="strict"))
assert d["input"]["path"] == "b\ufffd.csv", d["input"]["path"]
assert any("not valid UTF-8" in w for w in d["warnings"])
' utf/report.json
expect_status 0
run "$OBC" compare utf utf
expect_status 0
run "$OBC" plot utf
expect_status 0
manifest_lists utf
printf 'time\n0\n' > $'ctl\x1b[31m.csv'
run "$OBC" fit $'ctl\x1b[31m.csv' -o ctl
expect_status 65
expect_stderr 'obc: error: ctl\x1b[31m.csv:1:'
if grep -q $'\x1b' stderr; then fail "a raw escape character reached the terminal"; else pass; fi
expect_no_path ctl
# a 100 KB option value is not echoed whole
run "$OBC" fit "$W" --window "$(head -c 100000 /dev/zero | tr '\0' 7)x" -o long
expect_status 2
expect_stderr "..."
expect_eq "$(( $(wc -c < stderr) < 1000 ))" 1 "short message ($(wc -c < stderr) bytes)"
expect_no_path long

# --- the same standard input twice, an empty -o, obc plot of nothing
run "$OBC" fit - - -o twice < "$W"
expect_status 2
expect_stderr "obc: error: standard input (-) is given more than once"
expect_no_path twice
run "$OBC" fit "$W" -o ''
expect_status 2
expect_stderr "obc: error: -o: the folder name is empty"
expect_no_path wave.obc
run "$OBC" plot nope
expect_status 66
expect_stderr "obc: error: cannot open result folder 'nope': No such file or directory"
expect_no_path nope

# --- a failed run leaves no parent folders it made, obc plot no empty plots/
printf 'time,left_shoulder_x\n0,1\n' > bad.csv
run "$OBC" fit bad.csv -o new/sub/res
expect_status 65
expect_no_path new
mkdir keep
run "$OBC" fit bad.csv -o keep/a/b
expect_status 65
expect_eq "$(ls -A keep)" "" "keep/ after the failed run"
"$OBC" fit "$W" -o blocked -q
mkdir blocked/report.html
run "$OBC" plot blocked
expect_status 73
expect_stderr "cannot create 'blocked/report.html': it is a folder"
expect_no_path blocked/plots
rmdir blocked/report.html
manifest_lists blocked

# --- names of results: numbered per name, the number before .obc; a trailing slash is a parent
mkdir -p na nb && cp "$W" na/x.csv && cp "$W" nb/x.csv && cp "$W" p2.csv
run "$OBC" fit na/x.csv p2.csv nb/x.csv -o multi -q
expect_status 0
expect_eq "$(ls multi | tr '\n' ' ')" "p2 x x-2 " "results under -o"
mkdir names && cd names
run "$OBC" fit ../na/x.csv ../p2.csv ../nb/x.csv -q
expect_status 0
expect_eq "$(ls -d *.obc | tr '\n' ' ')" "p2.obc x-2.obc x.obc " "results without -o"
cd ..
run "$OBC" fit p2.csv -o results/ -q
expect_status 0
expect_complete_result results/p2
expect_eq "$(ls results)" "p2" "-o results/ with one input"
run "$OBC" fit p2.csv -o single -q
expect_status 0
expect_complete_result single

# --- a batch's warnings name their input
run "$OBC" fit "$DATA/dropouts.csv" "$W" -o warned
expect_status 0
expect_stderr "obc: warning: $DATA/dropouts.csv: dropped 1 frame: repeated timestamp"
expect_stderr "obc: warning: $DATA/dropouts.csv:81: dropped a frame repeating the time"
if grep 'obc: warning:' stderr | grep -vqF "obc: warning: $DATA/dropouts.csv"; then
  fail "a warning without its input: $(cat stderr)"; else pass; fi

# --- a stale temporary folder is removed by the next run writing the same result folder only
mkdir .res.obc-tmp-999999999-1 .other.obc-tmp-999999999-1
run "$OBC" fit "$W" -o res -q
expect_status 0
expect_no_path .res.obc-tmp-999999999-1
[ -d .other.obc-tmp-999999999-1 ] && pass || fail "another result's temporary folder was removed"
rmdir .other.obc-tmp-999999999-1
expect_no_temp .
# ... and a temporary file a killed obc synth left is removed by the next synth to that file
touch .cap.csv.obc-tmp-999999999-1
run "$OBC" synth --duration 1 -o cap.csv
expect_status 0
expect_no_path .cap.csv.obc-tmp-999999999-1
