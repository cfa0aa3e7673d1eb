# rosbag: ROS 1 bags of openni_tracker's tf stream, written here by python3-rosbag from a
# capture made of known NAO angles (obc synth): plain, bz2 and lz4 chunks give the known angles
# to 1e-9; a cut bag, a wrong topic and a wrong message type exit 65 and write nothing.
/usr/bin/python3 -c 'import rosbag, tf2_msgs.msg, std_msgs.msg' 2>/dev/null ||
  skip "python3-rosbag, python3-tf2-msgs or python3-std-msgs is not installed (scripts/setup --test-deps)"

"$OBC" synth --duration 6 --rate 30 --seed 4 -o skel.csv
"$OBC" synth --duration 6 --rate 30 --seed 4 --format angles-csv -o known.csv
/usr/bin/python3 - <<'PY'
import csv, rosbag, rospy, std_msgs.msg
from geometry_msgs.msg import TransformStamped
from tf2_msgs.msg import TFMessage
rows = list(csv.DictReader(open('skel.csv')))
# openni_tracker's publishing order, under its names: its left_* is the subject's right
order = ['head', 'neck', 'torso', 'left_shoulder', 'left_elbow', 'left_hand', 'right_shoulder',
         'right_elbow', 'right_hand', 'left_hip', 'left_knee', 'left_foot', 'right_hip',
         'right_knee', 'right_foot']
def tracker(j):
    return j.replace('left_', 'RIGHT_').replace('right_', 'left_').replace('RIGHT_', 'right_')
t0 = 1500000000
def write(path, compression, topic='/tf', wrong_type=False):
    with rosbag.Bag(path, 'w', compression=compression) as bag:
        for i, r in enumerate(rows):
            for j in order:
                stamp = rospy.Time(t0, 0) + rospy.Duration.from_sec(float(r['time']))
                if wrong_type:
                    bag.write(topic, std_msgs.msg.String(data=j), stamp)
                    continue
                t = TransformStamped()
                t.header.stamp = stamp
                t.header.frame_id = '/openni_depth_frame'
                t.child_frame_id = '/' + tracker(j) + '_1'
                t.transform.translation.x = float(r[j + '_x'])
                t.transform.translation.y = float(r[j + '_y'])
                t.transform.translation.z = float(r[j + '_z'])
                t.transform.rotation.w = 1.0
                bag.write(topic, TFMessage(transforms=[t]), stamp)
write('plain.bag', 'none')
write('bz2.bag', 'bz2')
write('lz4.bag', 'lz4')
write('wrongtype.bag', 'none', wrong_type=True)
write('othertopic.bag', 'none', topic='/tf_old')
PY
status=$?
expect_eq "$status" 0 "python3-rosbag wrote the bags"

# the three compressions round-trip the known angles to 1e-9 rad (times as the stamps give them)
for b in plain bz2 lz4; do
  run "$OBC" angles $b.bag
  expect_status 0
  cp stdout $b-angles.csv
  /usr/bin/python3 - "$b-angles.csv" <<'PY'
import csv, sys
got = list(csv.reader(open(sys.argv[1])))
known = list(csv.reader(open('known.csv')))
assert got[0] == known[0], (got[0], known[0])
assert len(got) == len(known), (len(got), len(known))
t0 = float(got[1][0])
worst = 0.0
for g, k in zip(got[1:], known[1:]):
    # 1.5e9 s since 1970 as a double resolves 2.4e-7 s
    assert abs(float(g[0]) - t0 - float(k[0])) < 5e-7, (g[0], k[0])
    worst = max(worst, max(abs(float(a) - float(b)) for a, b in zip(g[1:], k[1:])))
assert worst < 1e-9, worst
PY
  expect_eq "$?" 0 "$b.bag gives the known angles to 1e-9"
done
cmp -s plain-angles.csv lz4-angles.csv && pass || fail "lz4 differs from the plain bag"
cmp -s plain-angles.csv bz2-angles.csv && pass || fail "bz2 differs from the plain bag"

# obc fit: detected by content, a row per frame, the format and topic in the report
cp plain.bag capture.dat
run "$OBC" fit capture.dat -o fit -q
expect_status 0
expect_complete_result fit
grep -q '"format": "rosbag"' fit/report.json && pass || fail "format not in report"
grep -q '"detected_by": "content"' fit/report.json && pass || fail "not detected by content"
expect_eq "$(($(wc -l < fit/trajectory.csv) - 1))" "$(($(wc -l < known.csv) - 1))" "trajectory rows"

# standard input is copied to a temporary file first, and says so
run "$OBC" angles --format rosbag - < lz4.bag
expect_status 0
cmp -s stdout lz4-angles.csv && pass || fail "a bag on standard input differs"
expect_stderr "was copied to a temporary file"

# hostile bags: exit 65 with the file and what broke, nothing written
head -c 20000 bz2.bag > cut.bag
run "$OBC" fit cut.bag -o cut
expect_status 65
expect_stderr "obc: error: cut.bag:"
expect_stderr "runs past the end"
expect_no_path cut
run "$OBC" fit othertopic.bag -o other
expect_status 65
expect_stderr "topic '/tf'"
expect_stderr "/tf_old"
expect_no_path other
run "$OBC" fit othertopic.bag --topic /tf_old -o other
expect_status 0
run "$OBC" fit wrongtype.bag -o wrong
expect_status 65
expect_stderr "std_msgs/String"
expect_stderr "must be tf2_msgs/TFMessage"
expect_no_path wrong

# a compressed chunk is decompressed and walked before librosbag reads it: a record inside it
# whose data runs past the chunk, and a chunk whose stream is corrupt, exit 65 naming the chunk
/usr/bin/python3 - <<'PY'
import bz2, struct, roslz4

def records(b, at, end):
    while at < end:
        hl = struct.unpack_from('<I', b, at)[0]
        h = bytes(b[at + 4:at + 4 + hl])
        dl = struct.unpack_from('<I', b, at + 4 + hl)[0]
        fields, p = {}, 0
        while p < len(h):
            n = struct.unpack_from('<I', h, p)[0]
            k, v = h[p + 4:p + 4 + n].split(b'=', 1)
            fields[k] = v
            p += 4 + n
        yield at, hl, fields, at + 8 + hl, dl
        at += 8 + hl + dl

for name, unpack, pack in (('bz2', bz2.decompress, bz2.compress),
                           ('lz4', roslz4.decompress, roslz4.compress)):
    b = open(name + '.bag', 'rb').read()
    for at, hl, fields, data_at, dl in records(b, 13, len(b)):
        if fields[b'op'] == b'\x05':
            break
    plain = bytearray(unpack(b[data_at:data_at + dl]))
    *_, (last, lhl, _, _, _) = records(plain, 0, len(plain))
    struct.pack_into('<I', plain, last + 4 + lhl, 1 << 30)  # the last record's data length
    for out, chunk in (('%s-inner.bag' % name, pack(bytes(plain))),
                       ('%s-corrupt.bag' % name, b[data_at:data_at + 24] + b'\x55' * (dl - 24))):
        open(out, 'wb').write(b[:data_at - 4] + struct.pack('<I', len(chunk)) + chunk + b[data_at + dl:])
    print(name, at, last, sep=' ', file=open(name + '-where.txt', 'w'))
PY
status=$?
expect_eq "$status" 0 "the hostile compressed bags were written"
for c in bz2 lz4; do
  read -r _ chunk last < $c-where.txt
  run "$OBC" fit $c-inner.bag -o inner
  expect_status 65
  expect_stderr "the record at byte $last of the $c chunk at byte $chunk (decompressed): data length"
  expect_stderr "runs past the end"
  expect_no_path inner
  run "$OBC" fit $c-corrupt.bag -o corrupt
  expect_status 65
  expect_stderr "the chunk at byte $chunk: $c data"
  expect_no_path corrupt
done

# an index entry whose offset is not the start of a message in its chunk (librosbag would
# read a record header there): exit 65 naming the index record and the entry
/usr/bin/python3 - <<'PY'
import struct
b = bytearray(open('plain.bag', 'rb').read())
at = 13
while at < len(b):
    hl = struct.unpack_from('<I', b, at)[0]
    h = bytes(b[at + 4:at + 4 + hl])
    dl = struct.unpack_from('<I', b, at + 4 + hl)[0]
    if b'op=\x04' in h:
        entry = at + 8 + hl  # the first entry: time (8 bytes), then the offset
        struct.pack_into('<I', b, entry + 8, struct.unpack_from('<I', b, entry + 8)[0] + 1)
        open('index.bag', 'wb').write(b)
        print(at, file=open('index-where.txt', 'w'))
        break
    at += 8 + hl + dl
PY
read -r index_at < index-where.txt
run "$OBC" fit index.bag -o index
expect_status 65
expect_stderr "the record at byte $index_at: index entry 0's offset"
expect_stderr "must be the start of a message in the chunk at byte"
expect_no_path index

# a bag from a pipe is copied to $TMPDIR at most OBC_SPOOL_LIMIT bytes long: a longer one is
# exit 74 that says so, and the copy is gone afterwards, as it is after a good read
mkdir -p tmp
TMPDIR=$PWD/tmp OBC_SPOOL_LIMIT=50000 run "$OBC" angles --format rosbag - < lz4.bag
expect_status 74
expect_stderr "the copy would pass the limit of 50000 bytes (OBC_SPOOL_LIMIT)"
TMPDIR=$PWD/tmp OBC_SPOOL_LIMIT=200000 run "$OBC" angles --format rosbag - < lz4.bag
expect_status 0
expect_eq "$(ls -A tmp | wc -l)" 0 "no copy left in TMPDIR"
