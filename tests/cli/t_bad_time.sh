# Time: backwards, repeated, gaps longer than a window, a single frame, too few samples.
{ echo "$H"; row 1; row 3; row 2; } > backwards.csv
fit_fails backwards.csv 65 "backwards.csv:4: time is 0.03333333333333333 s: must not go backwards: the previous frame (line 3) is at 0.06666666666666667 s; sort the frames by time"
{ echo "$H"; row 1; row 2; row 2; row 3; } > repeated.csv
fit_repairs repeated.csv '"frames_dropped": {"repeated timestamp": 1}'
grep -q "repeated.csv:4: dropped a frame repeating the time" out_ok/report.json && pass || fail "repeat warning"
# a 12 s hole: windows 1 and 2 have no samples; reported as empty, never solved
{ echo "$H"; for i in $(seq 1 150); do row $i; done; for i in $(seq 500 600); do row $i; done; } > hole.csv
fit_repairs hole.csv '"empty_windows": [
  {"first": 1, "last": 2, "start_s": 5, "end_s": 15}]'
expect_eq "$(cut -d, -f1 out_ok/weights.csv | sort -u | tr '\n' ' ')" "0 3 window " "solved windows"
# one frame: fitted with the minimum-norm solution, reported as truncated and partial
{ echo "$H"; row 1; } > single.csv
fit_repairs single.csv '"status": "truncated"'
grep -q '"partial": true' out_ok/report.json && pass || fail "single frame window not partial"
# its Psi is singular: the condition number is not written as inf anywhere, but as the
# documented empty field (weights.csv), null (report.json) and "singular" (report.txt, report.html)
run "$OBC" fit single.csv -o single --plots -q
expect_status 0
if grep -qw inf single/weights.csv single/report.txt single/report.json single/report.html; then
  fail "a singular window's condition number written as inf: $(grep -lw inf single/*)"
else pass; fi
expect_eq "$(cut -d, -f14 single/weights.csv | sort -u | tr '\n' ' ')" " condition " "weights.csv's empty condition"
grep -q '"condition": null' single/report.json && pass || fail "report.json's condition is not null"
grep -qE '^ +0 +0\.0 +5\.0 +1 +singular truncated\*' single/report.txt && pass || fail "report.txt's singular window: $(grep -A1 '^window' single/report.txt)"
grep -q '<td class="num">singular</td>' single/report.html && pass || fail "report.html's singular window"
# fewer samples in a window than primitives
{ echo "$H"; for i in $(seq 1 160); do row $i; done; } > short-tail.csv
fit_repairs short-tail.csv '"windows_truncated": 1'
# a time far in the future does not hang or loop: beyond 1e9 s after the first frame it is
# taken for a wrong unit
{ echo "$H"; row 1; row 2 | awk -F, -v OFS=, '{ $1 = "1e15"; print }'; } > far.csv
run timeout 20 "$OBC" fit far.csv -o far -q
expect_status 65
expect_stderr "obc: error: far.csv:3: time is 1e+15 s: must be at most 1e+09 s after the first frame (at 0 s); check the time column's unit"
expect_no_path far
{ echo "$H"; row 1; row 2 | awk -F, -v OFS=, '{ $1 = "1e9"; print }'; } > far9.csv
run timeout 20 "$OBC" fit far9.csv -o far9 -q
expect_status 0
expect_complete_result far9
