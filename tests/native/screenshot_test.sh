#!/usr/bin/env bash
# Native app test: render the Bezier demo under Xvfb (Mesa's software GL),
# write a PNG and check it is a real picture with the overlays' colours in it.
#   screenshot_test.sh path/to/splinelab-app OUT_DIR
set -euo pipefail
app=$1
out=$2
mkdir -p "$out"
png="$out/bezier.png"
rm -f "$png"
xvfb-run -a -s "-screen 0 1600x1000x24" "$app" --demo bezier --size 1280x800 --screenshot "$png"
# Bad options must be refused with exit code 2, not crash.
set +e
"$app" --size 10x10 >/dev/null 2>&1; code=$?
set -e
[ "$code" -eq 2 ] || { echo "FAIL: --size 10x10 exited $code, expected 2"; exit 1; }
python3 - "$png" <<'PY'
import struct, sys, zlib
# A minimal PNG reader (8-bit RGBA, as stb writes it) so the test needs nothing extra.
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
pos, idat, w, h = 8, b'', 0, 0
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b'IHDR':
        w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
        assert (depth, ctype) == (8, 6), f'unexpected PNG format {depth} {ctype}'
    elif kind == b'IDAT':
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
stride = w * 4
rows, prev = [], bytearray(stride)
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for x in range(stride):
        a = line[x - 4] if x >= 4 else 0
        b = prev[x]
        c = prev[x - 4] if x >= 4 else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
assert (w, h) == (1280, 800), f'size {w}x{h}'
colours = {}
for line in rows[::2]:
    for x in range(0, stride, 8):
        k = bytes(line[x:x + 3]); colours[k] = colours.get(k, 0) + 1
def near(rgb, tol=40):
    return sum(v for k, v in colours.items() if all(abs(k[i] - rgb[i]) <= tol for i in range(3)))
checks = {
    'control points (blue)': near((0, 90, 200)),
    'de Casteljau level 1 (orange)': near((213, 94, 0)),
    'tangent (green)': near((0, 150, 90)),
    'point at t (red)': near((210, 0, 60)),
    'curve (black)': near((0, 0, 0), 10),
}
missing = [k for k, v in checks.items() if v < 5]
assert len(colours) > 100, f'only {len(colours)} colours'
assert not missing, f'missing in the screenshot: {missing}'
print(f'native screenshot ok: {w}x{h}, {len(colours)} colours, ' + ', '.join(f'{k}: {v}' for k, v in checks.items()))
PY
# Every registered demo renders a real picture natively too (looked at by eye;
# here: it starts, draws and writes a PNG of a plausible size).
count=0
for id in $("$app" --list-demos); do
  xvfb-run -a -s "-screen 0 1600x1000x24" "$app" --demo "$id" --size 1280x800 --screenshot "$out/$id.png" >/dev/null
  size=$(stat -c %s "$out/$id.png")
  [ "$size" -gt 20000 ] || { echo "FAIL: $id screenshot is only $size bytes"; exit 1; }
  count=$((count + 1))
done
[ "$count" -ge 13 ] || { echo "FAIL: only $count demos listed"; exit 1; }
echo "native screenshots of $count demos in $out"
