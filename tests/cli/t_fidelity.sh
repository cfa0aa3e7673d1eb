# The fidelity preset and its options: the report lists every effective setting, options
# override the preset, bad primitive files and values are refused.
cp "$DATA/wave.csv" wave.csv

# --preset thesis is the default, file for file
run "$OBC" fit wave.csv -o default -q
expect_status 0
run "$OBC" fit wave.csv -o thesis -q --preset thesis
expect_status 0
for f in trajectory.csv weights.csv commands.csv commands.json report.json report.txt; do
  if cmp -s "default/$f" "thesis/$f"; then pass; else fail "--preset thesis changes $f"; fi
done

run "$OBC" fit wave.csv -o fid -q --preset fidelity
expect_status 0
expect_complete_result fid
grep -q '"preset": "fidelity", "primitives": "bspline:0.15:1e-04", "primitives_per_window": 16' fid/report.json && pass || fail "fidelity settings missing from report.json"
grep -q '"blend_s": 0.25, "fit_clipped": true, "limb_weights": true, "ik_continuity": true, "regulator": "off"' fid/report.json && pass || fail "fidelity switches missing from report.json"
grep -q '"window_s": 1.5' fid/report.json && pass || fail "fidelity window missing"
grep -q 'preset fidelity; 10.666666666666666 weights per joint-second; blend 0.25 s; fit clipped on; limb weights on; IK continuity on; regulator off' fid/report.txt && pass || fail "fidelity settings missing from report.txt"
# regulator off: regulated equals composed in every row
awk -F, 'NR > 1 && $3 != $4 { bad = 1 } END { exit bad }' fid/trajectory.csv && pass || fail "regulated differs from composed with --regulator off"
# the limb-direction error: fidelity's command well below the thesis'
t=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["limb_direction_error_deg"]["command"]["frame"]["mean"])' thesis/report.json)
f=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["limb_direction_error_deg"]["command"]["frame"]["mean"])' fid/report.json)
python3 -c "import sys; sys.exit(0 if $f < 0.5 * $t else 1)" && pass || fail "fidelity error $f not below half the thesis' $t"

# options given override the preset
run "$OBC" fit wave.csv -o over -q --preset fidelity --regulator pi --window 2 --blend 0 --primitives fourier:2 --no-limb-weights
expect_status 0
grep -q '"window_s": 2,' over/report.json && pass || fail "--window did not override"
grep -q '"primitives": "fourier:2", "primitives_per_window": 5, "weights_per_joint_second": 2.5, "blend_s": 0, "fit_clipped": true, "limb_weights": false, "ik_continuity": true, "regulator": "pi"' over/report.json && pass || fail "overrides not in the report"
# the preset's B-splines follow a window given with it
run "$OBC" fit wave.csv -o win3 -q --preset fidelity --window 1
expect_status 0
grep -q '"primitives_per_window": 13' win3/report.json && pass || fail "B-spline count not recomputed for --window 1"

# the B-splines' smoothness penalty: a capture of 3.75 frames a second has fewer samples per
# widened window (2 s) than B-splines (16); without the penalty those windows are truncated,
# with the preset's they are all solved
awk -F, 'NR == 1 || (NR - 2) % 8 == 0' wave.csv > sparse.csv
run "$OBC" fit sparse.csv -o sparse_plain -q --preset fidelity --primitives bspline:0.15
expect_status 0
window_count() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["summary"][sys.argv[2]])' "$1/report.json" "$2"; }
[ "$(window_count sparse_plain windows_truncated)" -gt 0 ] && pass || fail "sparse windows not truncated without the penalty"
run "$OBC" fit sparse.csv -o sparse_pen -q --preset fidelity
expect_status 0
expect_eq "$(window_count sparse_pen windows_truncated)" 0 "truncated windows with the penalty"
expect_eq "$(window_count sparse_pen windows)" "$(window_count sparse_plain windows)" "windows"
grep -q '"primitives": "bspline:0.3:0.5", "primitives_per_window": 10' <("$OBC" fit wave.csv --stdout report --primitives bspline:0.3:0.5 --window 2 2>/dev/null) \
  && pass || fail "bspline:S:L not in the report"

# a primitive file: the thesis' cosines as sampled curves, resampled onto each window
awk 'BEGIN { print "slow,fast"; for (i = 0; i <= 50; i++) printf "%.17g,%.17g\n", cos(3.14159 * i / 50), sin(6.28318 * i / 50) }' > prims.csv
run "$OBC" fit wave.csv -o file -q --primitives prims.csv
expect_status 0
grep -q '"primitives": "prims.csv", "primitives_per_window": 2' file/report.json && pass || fail "primitive file not in the report"
expect_eq "$(head -1 file/weights.csv | tr ',' '\n' | grep -c '^alpha_')" 2 "alpha columns"

# bad primitive files: exit 65 naming file, line and column; no output folder
printf 'a,b\n1,2\n3\n' > ragged.csv
run "$OBC" fit wave.csv -o bad1 --primitives ragged.csv
expect_status 65
expect_stderr "obc: error: ragged.csv:3: row is 1 fields: must have 2 fields, one per primitive of the header; column 2 is missing"
expect_no_path bad1
printf 'a,b\n1,2\n3,nan\n' > nan.csv
run "$OBC" fit wave.csv -o bad2 --primitives nan.csv
expect_status 65
expect_stderr "nan.csv:3: column 2 ('b') is 'nan': must be a number from -1e+06 to 1e+06"
printf 'a\n1\n' > one.csv
run "$OBC" fit wave.csv -o bad3 --primitives one.csv
expect_status 65
expect_stderr "one.csv:2: primitive file is 1 sample rows: needs at least two rows"
printf '1,b\n1,2\n3,4\n' > noname.csv
run "$OBC" fit wave.csv -o bad4 --primitives noname.csv
expect_status 65
expect_stderr "noname.csv:1: column 1 of the header is '1': must be the name of a primitive"
run "$OBC" fit wave.csv -o bad5 --primitives missing.csv
expect_status 66
run "$OBC" fit wave.csv -o bad6 --primitives bsplin:0.5
expect_status 2
expect_stderr "unknown library 'bsplin'"
# a misspelt library without a colon is a usage error naming the libraries, not a missing file
run "$OBC" fit wave.csv -o bad10 --primitives spline
expect_status 2
expect_stderr "obc: error: --primitives 'spline': unknown library 'spline'; use thesis, fourier:K, bspline:S[:L] or a CSV file"
expect_no_path bad10
run "$OBC" fit wave.csv -o bad11 --primitives bspline
expect_status 2
expect_stderr "'bspline' needs its number: bspline:S[:L]"
run "$OBC" fit wave.csv -o bad9 --primitives bspline:0.5:-1
expect_status 2
expect_stderr "obc: error: --primitives 'bspline:0.5:-1': the smoothness penalty L must be 0 to 1e+06"
run "$OBC" fit wave.csv -o bad7 --preset fidelity --blend 1
expect_status 2
expect_stderr "--blend must be 0 to half the window (0.75 s), got 1"
run "$OBC" fit wave.csv -o bad8 --preset best
expect_status 2
for d in bad2 bad3 bad4 bad5 bad6 bad7 bad8 bad9; do expect_no_path $d; done
expect_no_temp .

# --plots also writes the per-sample limb-direction error that report.html draws
run "$OBC" fit wave.csv -o plotted -q --preset fidelity --plots
expect_status 0
expect_eq "$(head -1 plotted/limb_error.csv)" "time,floor_deg,composed_deg,regulated_deg,persample_deg,command_deg"
expect_eq "$(wc -l < plotted/limb_error.csv)" 602 "limb_error.csv rows"
