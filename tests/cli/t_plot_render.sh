# The pictures end to end: obc fit --plots and obc plot write plots/<Joint>.svg and report.html,
# the same bytes both ways; every file is well-formed XML; headless Chromium renders the report
# to a screenshot that shows the plots (not a blank or an error page).
PY=/usr/bin/python3
[ -x "$PY" ] || skip "$PY not found (needed to parse the XML and to read the screenshot)"
JOINTS="LShoulderPitch LShoulderRoll LElbowYaw LElbowRoll RShoulderPitch RShoulderRoll RElbowYaw RElbowRoll"

# expect_plots DIR: the eight SVGs and the report, well-formed, no temporary files left.
expect_plots() {
  local d=$1 j files=()
  for j in $JOINTS; do
    expect_file "$d/plots/$j.svg"
    files+=("$d/plots/$j.svg")
  done
  expect_file "$d/report.html"
  files+=("$d/report.html")
  expect_no_temp "$d"
  run "$PY" -c 'import sys, xml.etree.ElementTree as E
for f in sys.argv[1:]: E.parse(f)' "${files[@]}"
  expect_status 0
}

# 1. A capture fitted with --plots, then drawn again with obc plot.
run "$OBC" synth --duration 40 --rate 30 --noise 0.004 --seed 7 -o capture.csv
expect_status 0
run "$OBC" fit capture.csv --plots -o out
expect_status 0
expect_complete_result out
expect_plots out
cp out/report.html fit-report.html
cp out/plots/LElbowRoll.svg fit-LElbowRoll.svg
run "$OBC" plot out
expect_status 0
expect_plots out
if cmp -s fit-report.html out/report.html && cmp -s fit-LElbowRoll.svg out/plots/LElbowRoll.svg; then pass
else fail "obc plot drew different files from obc fit --plots"; fi
run grep -c '<polyline' out/plots/LShoulderPitch.svg
expect_eq "$(cat stdout)" 4 "polylines in LShoulderPitch.svg (one per curve)"
for s in 'time [s]' 'angle [deg]' 'PI regulated' 'outside NAO limits' 'class="limit-band"' 'class="window-boundary"'; do
  if grep -qF -- "$s" out/plots/RElbowYaw.svg; then pass; else fail "RElbowYaw.svg lacks '$s'"; fi
done
for s in 'id="summary"' 'id="errors"' 'id="weights"' 'id="warnings"' 'capture.csv' 'class="obc-weights"'; do
  if grep -qF -- "$s" out/report.html; then pass; else fail "report.html lacks '$s'"; fi
done
if grep -qiE '<script[^>]*src|<link|src=|@import|url\(http' out/report.html; then fail "report.html loads something"; else pass; fi
run grep -c '<script' out/report.html
expect_eq "$(cat stdout)" 2 "inline scripts in report.html (the motion view's data and player)"

# 2. A result folder written by hand (text that needs escaping), drawn by obc plot.
"$PY" - hand <<'EOF'
import json, math, os, sys
d = sys.argv[1]
os.makedirs(d, exist_ok=True)
J = ["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
     "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll"]
with open(f"{d}/trajectory.csv", "w") as f:
    f.write("time," + ",".join(f"{j}_{c}" for j in J for c in ("human", "composed", "regulated", "command")) + "\n")
    for i in range(301):
        t = 50 + i / 30
        f.write(repr(t) + "," + ",".join(repr(0.3 * math.sin(t + k)) for k in range(32)) + "\n")
with open(f"{d}/weights.csv", "w") as f:
    f.write("window,start,end,samples,partial,joint,alpha_1,alpha_2,cost,rms_error,condition,rank,status\n")
    for w in range(2):
        for j in J:
            f.write(f"{w},{5*w},{5*w+5},150,{w},{j},0.1,-0.2,0.5,0.01,10,2,solved\n")
json.dump({"input": {"path": "a <b> & \"c\".csv", "first_time_s": 50, "last_time_s": 60},
           "settings": {"window_s": 5}, "warnings": ["<script>alert(1)</script> & more"]},
          open(f"{d}/report.json", "w"))
EOF
run "$OBC" plot hand
expect_status 0
expect_plots hand
if grep -qF '&lt;script&gt;alert(1)&lt;/script&gt; &amp; more' hand/report.html; then pass
else fail "the warning is not escaped in report.html"; fi
if grep -qF '<script>alert' hand/report.html; then fail "a warning's text became markup"; else pass; fi

# 3. Errors: no result folder (66), plots/ taken by a file (73).
run "$OBC" plot no-such-folder
expect_status 66
expect_stderr "no-such-folder"
mkdir -p blocked
cp out/trajectory.csv out/weights.csv out/report.json blocked/
echo x > blocked/plots
run "$OBC" plot blocked
expect_status 73
expect_no_path blocked/report.html

# 4. Render in headless Chromium and look at the screenshot (tall enough for the plots below
# the run, the command stage and the error table).
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
  echo "SKIP: chromium is not installed (Debian package 'chromium'): report.html was not rendered"
  [ "$failures" -gt 0 ] && finish
  exit 77
fi
profile=$(mktemp -d)
run timeout 180 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-background-networking \
  --disable-component-update --disable-sync --no-first-run --disable-dev-shm-usage --hide-scrollbars \
  --user-data-dir="$profile" --screenshot="$PWD/shot.png" --window-size=1200,4000 \
  "file://$PWD/out/report.html"
rm -rf "$profile"
expect_status 0
expect_file shot.png
run "$PY" - shot.png <<'EOF'
# Decodes the PNG (zlib and the five row filters) and checks that the page is not blank: enough
# non-white pixels and colours, the blue of the regulated curves and the tint of the limit bands.
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat = 8, b""
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    pos += 12 + n
    if kind == b"IHDR":
        w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
        assert depth == 8 and interlace == 0 and ctype in (2, 6), "unexpected PNG kind"
        bpp = 3 if ctype == 2 else 4
    elif kind == b"IDAT":
        idat += body
raw = zlib.decompress(idat)
stride = w * bpp
prev = bytearray(stride)
i = 0
nonwhite = blue = band = 0
colours = set()
for y in range(h):
    f = raw[i]
    line = bytearray(raw[i + 1:i + 1 + stride])
    i += 1 + stride
    if f == 1:
        for x in range(bpp, stride): line[x] = (line[x] + line[x - bpp]) & 255
    elif f == 2:
        for x in range(stride): line[x] = (line[x] + prev[x]) & 255
    elif f == 3:
        for x in range(stride): line[x] = (line[x] + ((line[x - bpp] if x >= bpp else 0) + prev[x]) // 2) & 255
    elif f == 4:
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    prev = line
    for x in range(0, stride, bpp):
        r, g, b = line[x], line[x + 1], line[x + 2]
        colours.add((r, g, b))
        if r < 245 or g < 245 or b < 245:
            nonwhite += 1
        if abs(r - 31) < 40 and abs(g - 119) < 40 and abs(b - 180) < 40:
            blue += 1
        if r > 240 and 220 <= g <= 240 and 220 <= b <= 240 and abs(g - b) <= 2:
            band += 1
total = w * h
print(f"{w}x{h}: {nonwhite / total:.1%} non-white, {len(colours)} colours, {blue} curve-blue, {band} band pixels")
problems = []
if nonwhite < 0.03 * total: problems.append("almost blank")
if len(colours) < 32: problems.append("too few colours")
if blue < 300: problems.append("no regulated curve to be seen")
if band < 5000: problems.append("no limit bands to be seen")
if problems:
    sys.exit("screenshot: " + ", ".join(problems))
EOF
expect_status 0
cat stdout
