#!/usr/bin/env bash
# Tests of the splinelab CLI: output formats, stdin, exit codes and one-line
# errors, and every example document in docs/state-format.md.
#   run_cli_tests.sh path/to/splinelab path/to/repo
set -u
bin=${1:?usage: run_cli_tests.sh SPLINELAB REPO_DIR}
repo=${2:?usage: run_cli_tests.sh SPLINELAB REPO_DIR}
fx="$repo/tests/cli/fixtures"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*" >&2; }
# check NAME COMMAND...: passes when the command succeeds.
check() { local name=$1; shift; if "$@"; then pass; else fail "$name"; fi; }

# run ARGS...: runs splinelab, leaving $tmp/out, $tmp/err and $rc.
run() { "$bin" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?; }
run_stdin() { local input=$1; shift; "$bin" "$@" <"$input" >"$tmp/out" 2>"$tmp/err"; rc=$?; }

# py 'python body' reading the output from sys.stdin; exit status is the verdict.
py() { python3 -c "import json, sys, math; $1" <"$tmp/out"; }

# expect_error NAME ARGS...: exit 2, nothing on stdout, one line "splinelab: ..." on stderr.
expect_error() {
    local name=$1; shift
    run "$@"
    local lines; lines=$(wc -l <"$tmp/err")
    if [[ $rc -eq 2 && $lines -eq 1 && ! -s "$tmp/out" ]] && grep -q '^splinelab: ' "$tmp/err"; then
        pass
    else
        fail "$name: rc=$rc, stderr lines=$lines: $(head -c 300 "$tmp/err")"
    fi
}
expect_error_stdin() {
    local name=$1 input=$2; shift 2
    run_stdin "$input" "$@"
    local lines; lines=$(wc -l <"$tmp/err")
    if [[ $rc -eq 2 && $lines -eq 1 ]] && grep -q '^splinelab: ' "$tmp/err"; then pass
    else fail "$name: rc=$rc, stderr lines=$lines: $(head -c 300 "$tmp/err")"; fi
}
# expect_ok NAME ARGS...: exit 0; else the failure shows stderr.
expect_ok() { local name=$1; shift; run "$@"; if [[ $rc -eq 0 ]]; then pass; else fail "$name: rc=$rc $(head -c 600 "$tmp/err")"; fi; }
# stderr_mentions NAME TEXT: the last error message contains TEXT.
stderr_mentions() { if grep -qF -- "$2" "$tmp/err"; then pass; else fail "$1: stderr lacks '$2': $(cat "$tmp/err")"; fi; }

# ---- state: the document as read, defaults written out
run state "$fx/natural-cubic.json"
check "state exits 0" test $rc -eq 0
check "state writes the envelope and the defaults" py '
d = json.load(sys.stdin)
sys.exit(0 if d["version"] == 1 and d["demo"] == "natural-cubic" and d["boundary"] == "natural" else 1)'

# ---- help
run --help
check "--help exits 0" test $rc -eq 0
check "--help prints usage" grep -q '^usage: splinelab' "$tmp/out"
check "--help lists the grading commands" grep -q '^  compare SCENE.json SAMPLES.csv' "$tmp/out"
run sample --help
check "sample --help exits 0" test $rc -eq 0

# ---- sample
run sample "$fx/natural-cubic.json"
check "sample exits 0" test $rc -eq 0
check "sample header u,x,y" test "$(head -n1 "$tmp/out")" = "u,x,y"
check "sample default 101 rows" test "$(($(wc -l <"$tmp/out") - 1))" -eq 101
check "sample endpoints are the first and last point of an interpolating spline" py '
rows = [list(map(float, l.split(","))) for l in sys.stdin.read().split()[1:]]
pts = [[0, 0], [1, 2], [3, 1], [4, 3], [6, 0]]
ok = rows[0][0] == 0 and rows[-1][0] == 4
ok = ok and all(abs(a - b) < 1e-12 for a, b in zip(rows[0][1:], pts[0]))
ok = ok and all(abs(a - b) < 1e-12 for a, b in zip(rows[-1][1:], pts[-1]))
# uniform spread over [0, 4]
ok = ok and all(abs(r[0] - 4 * i / 100) < 1e-15 for i, r in enumerate(rows))
sys.exit(0 if ok else 1)'

run sample "$fx/lagrange.json" --samples 7
check "--samples 7 gives 7 rows" test "$(($(wc -l <"$tmp/out") - 1))" -eq 7
check "lagrange endpoints interpolate" py '
rows = [list(map(float, l.split(","))) for l in sys.stdin.read().split()[1:]]
sys.exit(0 if rows[0][1:] == [0, 0] and max(abs(rows[-1][1] - 4), abs(rows[-1][2] - 3)) < 1e-12 else 1)'
run sample --samples=2 "$fx/lagrange.json"
check "--samples=2 before the path" test "$(($(wc -l <"$tmp/out") - 1))" -eq 2

# camera-path: the camera's position and orientation quaternion per row
run sample "$fx/camera-path.json" --samples 41
check "camera-path sample exits 0" test $rc -eq 0
check "camera-path header u,x,y,z,qw,qx,qy,qz" test "$(head -n1 "$tmp/out")" = "u,x,y,z,qw,qx,qy,qz"
check "camera-path: 41 rows over u in [0, 4], through the first and last key, unit quaternions" py '
rows = [list(map(float, l.split(","))) for l in sys.stdin.read().split()[1:]]
ok = len(rows) == 41 and rows[0][0] == 0 and rows[-1][0] == 4
ok = ok and rows[0][1:4] == [-4, 0, 0] and max(abs(a - b) for a, b in zip(rows[-1][1:4], [4, 0, 0])) < 1e-12
ok = ok and all(abs(math.sqrt(sum(c * c for c in r[4:])) - 1) < 1e-12 for r in rows)
# squad passes through the keys: at u = 1 the camera looks along yaw 30, pitch 10
w, x, y, z = rows[10][4:]
fwd = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))
want = (math.cos(math.radians(30)) * math.cos(math.radians(10)), math.sin(math.radians(30)) * math.cos(math.radians(10)), math.sin(math.radians(10)))
ok = ok and rows[10][0] == 1 and max(abs(a - b) for a, b in zip(fwd, want)) < 1e-9
sys.exit(0 if ok else 1)'
sed 's/"squad"/"rotation-minimizing"/' "$fx/camera-path.json" >"$tmp/rmf.json"
run sample "$tmp/rmf.json" --samples 201
check "camera-path rotation-minimizing: the camera looks along the path (forward = chord direction)" py '
rows = [list(map(float, l.split(","))) for l in sys.stdin.read().split()[1:]]
ok = len(rows) == 201
for a, b in zip(rows[50:150], rows[51:151]):
    w, x, y, z = a[4:]
    fwd = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))
    chord = [q - p for p, q in zip(a[1:4], b[1:4])]
    n = math.sqrt(sum(c * c for c in chord))
    ok = ok and sum(f * c / n for f, c in zip(fwd, chord)) > 0.99
sys.exit(0 if ok else 1)'
printf '{"version": 1, "demo": "camera-path", "points": [[0, 0, 0], [1, 0, 0]], "orientations": [[0, 0, 0]]}' >"$tmp/cam-bad.json"
expect_error "camera-path: one orientation per point" sample "$tmp/cam-bad.json"
stderr_mentions "camera-path orientations" '"orientations" must have one [yaw, pitch, roll] per point (2), got 1'
expect_error "camera-path has no curve for info" info "$fx/camera-path.json"

run sample "$fx/line.json" --samples 1001
check "a line through 2 points samples exactly collinear values" py '
rows = [list(map(float, l.split(","))) for l in sys.stdin.read().split()[1:]]
ok = len(rows) == 1001 and rows[0] == [0, 0, 0] and rows[-1] == [1, 2, 1]
ok = ok and all(x == 2 * y and y == u for u, x, y in rows)
sys.exit(0 if ok else 1)'
check "numbers printed with full precision" grep -q '^0.001,0.002,0.001$' "$tmp/out"
check "full precision: 17 significant digits" grep -q '^0.0030000000000000001,' "$tmp/out"

run sample "$fx/bspline-3d.json" --samples 5
check "3D header u,x,y,z" test "$(head -n1 "$tmp/out")" = "u,x,y,z"
check "3D rows have 4 columns" py 'sys.exit(0 if all(len(l.split(",")) == 4 for l in sys.stdin.read().split()) else 1)'

run sample "$fx/subdivision.json"
check "subdivision header i,x,y" test "$(head -n1 "$tmp/out")" = "i,x,y"
check "subdivision: chaikin doubles a closed square twice (16 points)" test "$(($(wc -l <"$tmp/out") - 1))" -eq 16

run_stdin "$fx/line.json" sample - --samples 3
check "stdin '-' works" test "$rc" -eq 0 -a "$(wc -l <"$tmp/out")" -eq 4

# ---- info
run info "$fx/natural-cubic.json"
check "info exits 0" test $rc -eq 0
check "info: natural cubic joints are all C2" py '
j = json.load(sys.stdin)
ok = j["demo"] == "natural-cubic" and j["dimension"] == 2 and j["domain"] == [0, 4]
ok = ok and j["parameters"] == [0, 1, 2, 3, 4] and j["segments"] == 4 and j["closed"] is False
ok = ok and len(j["joints"]) == 3 and all(x["C0"] and x["C1"] and x["C2"] and x["G2"] for x in j["joints"])
ok = ok and [x["u"] for x in j["joints"]] == [1, 2, 3]
ok = ok and all(x["position_gap"] < 1e-12 and x["tangent_angle"] < 1e-9 for x in j["joints"])
sys.exit(0 if ok else 1)'
run info "$fx/catmull-rom.json"
check "info: catmull-rom joints C1, C2 false" py '
j = json.load(sys.stdin)
sys.exit(0 if j["joints"] and all(x["C1"] and x["C2"] is False for x in j["joints"]) else 1)'
run info "$fx/nurbs-circle.json"
check "info: NURBS circle joints G1 and C1" py '
j = json.load(sys.stdin)
sys.exit(0 if [x["u"] for x in j["joints"]] == [0.25, 0.5, 0.75] and all(x["G1"] and x["C1"] for x in j["joints"]) else 1)'
run info "$fx/bspline-3d.json"
check "info: 3D open-uniform knots" py '
j = json.load(sys.stdin)
sys.exit(0 if j["dimension"] == 3 and j["parameters"] == [0, 0, 0, 0, 0.5, 1, 1, 1, 1] and j["segments"] == 2 else 1)'
run info "$fx/subdivision.json"
check "info: subdivision levels and point counts" py '
j = json.load(sys.stdin)
sys.exit(0 if j["levels"] == 2 and j["point_counts"] == [4, 8, 16] and j["scheme"] == "chaikin" else 1)'

printf '{"version": 1, "demo": "lagrange", "points": [[-1, 0], [0, 1], [1, 0]], "runge": true, "t": 0.5}' >"$tmp/runge.json"
run info "$tmp/runge.json"
check "info accepts a demo's presentation field (lagrange \"runge\")" test $rc -eq 0
printf '{"version": 1, "demo": "hermite", "points": [[0, 0], [1, 1]], "tangents": [[1, 0], [1, 0]], "runge": true}' >"$tmp/runge-hermite.json"
expect_error "presentation fields belong to their demo" info "$tmp/runge-hermite.json"

# ---- svg
run svg "$fx/catmull-rom.json" --polygon --width 640 --height 360
check "svg exits 0" test $rc -eq 0
check "svg starts with <?xml" test "$(head -c 5 "$tmp/out")" = "<?xml"
check "svg has the curve" grep -q '<polyline class="curve"' "$tmp/out"
check "svg --polygon draws the control points" test "$(grep -c '<circle' "$tmp/out")" -eq 5
check "svg size" grep -q 'viewBox="0 0 640 360"' "$tmp/out"
check "svg is well-formed XML inside the viewBox" py '
import xml.etree.ElementTree as ET
root = ET.fromstring(sys.stdin.read().split("?>", 1)[1])
ns = "{http://www.w3.org/2000/svg}"
pts = [tuple(map(float, p.split(","))) for p in root.find(ns + "polyline[@class=\"curve\"]").get("points").split()]
sys.exit(0 if root.tag == ns + "svg" and all(0 <= x <= 640 and 0 <= y <= 360 for x, y in pts) else 1)'
run svg "$fx/line.json"
check "svg: y points up (the line rises to the right)" py '
import re
pts = re.search(r"class=\"curve\"[^>]* points=\"([^\"]*)\"", sys.stdin.read()).group(1).split()
(x0, y0), (x1, y1) = [tuple(map(float, p.split(","))) for p in (pts[0], pts[-1])]
sys.exit(0 if x1 > x0 and y1 < y0 else 1)'
check "svg without --polygon has no points" test "$(grep -c '<circle' "$tmp/out")" -eq 0
run svg "$fx/subdivision.json"
check "svg: closed subdivision is a polygon" grep -q '<polygon class="curve"' "$tmp/out"
run_stdin "$fx/bspline-3d.json" svg -
check "svg of a 3D scene from stdin" grep -q '<polyline class="curve"' "$tmp/out"

# ---- errors: exit 2, one line on stderr
expect_error "invalid JSON" info "$fx/invalid-json.json"
stderr_mentions "invalid JSON" "not valid JSON"
expect_error "wrong version" info "$fx/wrong-version.json"
stderr_mentions "wrong version" "unsupported state version 2"
expect_error "unknown demo" sample "$fx/unknown-demo.json"
stderr_mentions "unknown demo" '"spirograph"'
expect_error "bad field" svg "$fx/bad-field.json"
stderr_mentions "bad field" 'unknown field "tensoin"'
expect_error "too few points" sample "$fx/too-few-points.json"
expect_error "compare demo" info "$fx/compare.json"
stderr_mentions "compare demo" '"compare" has no single curve'
for demo in animation forward-differencing surface; do
    echo "{\"version\": 1, \"demo\": \"$demo\"}" >"$tmp/$demo.json"
    expect_error "$demo demo" sample "$tmp/$demo.json"
done
expect_error "missing file" info "$tmp/no-such-file.json"
stderr_mentions "missing file" "no-such-file.json"
expect_error "--samples 1" sample "$fx/line.json" --samples 1
expect_error "--samples too many" sample "$fx/line.json" --samples 10000001
expect_error "--samples not a number" sample "$fx/line.json" --samples many
expect_error "--samples missing value" sample "$fx/line.json" --samples
stderr_mentions "--samples" "--samples must be a whole number"
expect_error "--width 0" svg "$fx/line.json" --width 0
expect_error "--polygon for sample" sample "$fx/line.json" --polygon
expect_error "no command" 
expect_error "unknown command" plot "$fx/line.json"
expect_error "missing state path" info
expect_error "two state paths" info "$fx/line.json" "$fx/line.json"
printf '[1, 2, 3]' >"$tmp/array.json"
expect_error "not an object" info "$tmp/array.json"
python3 -c 'print("{\"version\": 1, \"demo\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"pad\": \"" + " " * (1 << 20) + "\"}")' >"$tmp/huge.json"
# A local file may be far larger than a link's 1 MiB and 100,000 points: the
# CLI's limits are 256 MiB and 2,000,000 points (kMaxLocalFileBytes, kMaxLocalFilePoints).
python3 -c 'import json; print(json.dumps({"version": 1, "demo": "bspline", "degree": 3, "points": [[i * 0.001, (i * 7919 % 1000) * 0.001] for i in range(100001)]}))' >"$tmp/big.json"
run info "$tmp/big.json"
check "a local file over 1 MiB and 100,000 points is read ($(wc -c <"$tmp/big.json") bytes)" test $rc -eq 0
check "... with all its points" py 'sys.exit(0 if json.load(sys.stdin)["points"] == 100001 else 1)'
# A regular file is parsed as it is read (many buffers of it here); standard
# input and pipes are read whole first. Both give the same output.
run sample "$tmp/big.json" --samples 5000; cp "$tmp/out" "$tmp/from-file"
run_stdin "$tmp/big.json" sample - --samples 5000
check "a file read as it is parsed samples as the same text on stdin does" cmp -s "$tmp/out" "$tmp/from-file"
run sample <(cat "$tmp/big.json") --samples 5000
check "... and as through a pipe" cmp -s "$tmp/out" "$tmp/from-file"
mkdir -p "$tmp/a-directory"
expect_error "a directory" info "$tmp/a-directory"
stderr_mentions "a directory" "cannot read $tmp/a-directory"
truncate -s $(((256 << 20) + 1)) "$tmp/over.json"
expect_error "over 256 MiB" info "$tmp/over.json"
stderr_mentions "over 256 MiB" "too large (limit 268435456 bytes)"
printf '{"version": 1, "demo": "bezier", "points": [[0, 0], [1, 1]\n\n' >"$tmp/multiline.json"
expect_error_stdin "invalid JSON on stdin" "$tmp/multiline.json" info -
stderr_mentions "invalid JSON on stdin" "<stdin>"
printf '{"version": 1, "demo": "bezier", "points": [[0, 0, 0], [1, 1]]}' >"$tmp/mixed.json"
expect_error "mixed dimensions" sample "$tmp/mixed.json"
stderr_mentions "mixed dimensions" '"points"[1]'

# ---- output byte for byte: info and svg write as they compute, and print
# exactly what they printed when they built their output whole
# (expected-output.sha256), on the fixtures and on 20,000 points a family.
python3 "$repo/tests/cli/make_scenes.py" 20000 "$tmp/scenes"
while read -r sum cmd file options; do
    [[ $sum == "#"* ]] && continue
    case $file in
        fixtures/*) path="$fx/${file#fixtures/}" ;;
        *) path="$tmp/$file" ;;
    esac
    # shellcheck disable=SC2086 # the options are words
    got=$("$bin" "$cmd" "$path" $options | sha256sum | cut -c1-64)
    check "$cmd $file $options: the same bytes as before" test "$got" = "$sum"
done <"$repo/tests/cli/expected-output.sha256"

# ---- numeric limits (docs/state-format.md, "Limits"): past a bound, exit 2
# naming the field and the bound; at the bounds, every printed number finite.
limit_case() {  # limit_case NAME DOCUMENT FIELD_AND_BOUND
    printf '%s' "$2" >"$tmp/limit.json"
    expect_error "$1" info "$tmp/limit.json"
    stderr_mentions "$1" "$3"
}
limit_case "hermite with a huge tangent" \
    '{"version": 1, "demo": "hermite", "points": [[0, 0], [1, 1]], "tangents": [[1e300, 0], [1, 1]]}' \
    '"tangents"[0][0] is 1e+300, outside the limit of 1e+06'
limit_case "nurbs with a huge point" \
    '{"version": 1, "demo": "nurbs", "points": [[1e300, 0], [1, 1], [2, 0]], "weights": [1e10, 1, 1]}' \
    '"points"[0][0] is 1e+300, outside the limit of 1e+06'
limit_case "nurbs with a huge weight" \
    '{"version": 1, "demo": "nurbs", "points": [[0, 0], [1, 1], [2, 0]], "weights": [1e10, 1, 1]}' \
    '"weights"[0] is 1e+10, outside the limits 1e-06 to 1e+06'
limit_case "bspline with huge knots" \
    '{"version": 1, "demo": "bspline", "degree": 1, "points": [[0, 0], [1, 1]], "knots": [-1e308, -1e308, 1e308, 1e308]}' \
    '"knots"[0] is -1e+308, outside the limits -1e+06 to 1e+06'
limit_case "lagrange with 1e308 coordinates" \
    '{"version": 1, "demo": "lagrange", "points": [[1e308, 1e308], [-1e308, 1e308], [1e308, -1e308]]}' \
    '"points"[0][0] is 1e+308'
limit_case "natural cubic chord length on huge points" \
    '{"version": 1, "demo": "natural-cubic", "parameterization": "chord-length", "points": [[1e308, 0], [-1e308, 0], [1e308, 1]]}' \
    'outside the limit of 1e+06'
limit_case "four-point subdivision with huge points" \
    '{"version": 1, "demo": "subdivision", "scheme": "four-point", "points": [[1e308, 0], [-1e308, 0], [0, 1e308]]}' \
    'outside the limit of 1e+06'
limit_case "knots closer than the smallest gap" \
    '{"version": 1, "demo": "bspline", "degree": 1, "points": [[0, 0], [1, 1], [2, 0]], "knots": [0, 0, 1e-12, 1, 1]}' \
    'closer than the limit of 1e-09'
limit_case "deep nesting" \
    "{\"version\": 1, \"demo\": \"bezier\", \"points\": $(printf '[%.0s' {1..40})$(printf ']%.0s' {1..40})}" \
    'more than the limit of 32'

# At the bounds: the widest coordinates, tangents, parameters and weights.
no_nonfinite() { if grep -qiE 'nan|inf' "$tmp/out"; then fail "$1: non-finite number in the output"; else pass; fi; }
at_bounds() {  # at_bounds NAME DOCUMENT
    printf '%s' "$2" >"$tmp/bound.json"
    for cmd in info sample svg; do
        expect_ok "$1 ($cmd)" "$cmd" "$tmp/bound.json"
        no_nonfinite "$1 ($cmd)"
    done
}
box='[[1e6, 1e6], [-1e6, -1e6], [1e6, -1e6], [-1e6, 1e6], [1e6, 1e6]]'
at_bounds "hermite at the bounds" \
    "{\"version\": 1, \"demo\": \"hermite\", \"points\": $box, \"tangents\": $box, \"params\": [-1e6, -999999.999999999, 0, 5e5, 1e6]}"
at_bounds "nurbs at the bounds" \
    "{\"version\": 1, \"demo\": \"nurbs\", \"degree\": 3, \"points\": $box, \"weights\": [1e6, 1e-6, 1e6, 1e-6, 1e6]}"
at_bounds "bspline at the bounds" \
    "{\"version\": 1, \"demo\": \"bspline\", \"degree\": 2, \"points\": $box, \"knots\": [-1e6, -1e6, -1e6, -999999.999999999, 0, 1e6, 1e6, 1e6]}"
at_bounds "lagrange at the bounds" "{\"version\": 1, \"demo\": \"lagrange\", \"nodes\": \"chord-length\", \"points\": $box}"
at_bounds "natural cubic at the bounds" \
    "{\"version\": 1, \"demo\": \"natural-cubic-closed\", \"parameterization\": \"chord-length\", \"points\": [[1e6, 1e6], [-1e6, -1e6], [1e6, -1e6], [-1e6, 1e6]]}"
at_bounds "four-point subdivision at the bounds" \
    "{\"version\": 1, \"demo\": \"subdivision\", \"scheme\": \"four-point\", \"tension\": 0.1545, \"levels\": 8, \"points\": $box}"
at_bounds "cubic subdivision at the bounds" \
    "{\"version\": 1, \"demo\": \"subdivision\", \"scheme\": \"cubic-bspline\", \"levels\": 8, \"points\": $box}"

# ---- compare: a student's samples against the exact curve
# Every curve family: the output of `sample` passes (the fixtures, and two
# families the fixtures lack); a row moved by more than the tolerance fails,
# and the report names that row; a move within the tolerance passes.
printf '{"version": 1, "demo": "hermite", "points": [[0, 0], [2, 1], [4, 0]], "tangents": [[1, 2], [2, 0], [1, -2]]}' >"$tmp/hermite.json"
printf '{"version": 1, "demo": "natural-cubic-closed", "points": [[0, 0], [3, 0], [3, 2], [0, 2]]}' >"$tmp/natural-cubic-closed.json"
printf '{"version": 1, "demo": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]}' >"$tmp/bezier-cubic.json"
families=""
for scene in "$fx"/*.json "$tmp/hermite.json" "$tmp/natural-cubic-closed.json" "$tmp/bezier-cubic.json"; do
    run info "$scene"
    [[ $rc -eq 0 ]] || continue  # not a curve (camera-path, compare) or a bad document: see below
    demo=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["demo"])' "$scene")
    families="$families $demo"
    name=$(basename "$scene" .json)
    "$bin" sample "$scene" >"$tmp/samples.csv"
    run compare "$scene" "$tmp/samples.csv"
    check "compare $name: sample's output passes (exit 0)" test $rc -eq 0
    check "compare $name: the report" py '
j = json.load(sys.stdin)
key = "i" if j["demo"] == "subdivision" else "u"
ok = j["pass"] is True and j["worst"]["distance"] <= 1e-12 and j["tolerance"] == 1e-6 and j["outside"] == 0
ok = ok and j["rows"] == (16 if key == "i" else 101) and key in j["worst"] and j["mean_distance"] <= 1e-12
sys.exit(0 if ok else 1)'
    # Row 9 moved by 3e-6 (3 tolerances) along x, and row 12 by 2e-6: row 9 is the worst.
    python3 - "$tmp/samples.csv" "$tmp/moved.csv" 3e-6 2e-6 <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
for row, d in ((9, float(sys.argv[3])), (12, float(sys.argv[4]))):
    cells = lines[row].split(",")
    cells[1] = repr(float(cells[1]) + d)
    lines[row] = ",".join(cells)
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
PY
    run compare "$scene" "$tmp/moved.csv"
    check "compare $name: samples moved by more than the tolerance fail (exit 1)" test $rc -eq 1
    check "compare $name: the worst row is named (row 9, line 10)" py '
j = json.load(sys.stdin)
w = j["worst"]
ok = j["pass"] is False and j["outside"] == 2 and w["row"] == 9 and w["line"] == 10 and abs(w["distance"] - 3e-6) < 1e-9
ok = ok and abs(w["got"][0] - w["expected"][0] - 3e-6) < 1e-9 and j["feedback"].startswith("Row 9 (line 10, ")
sys.exit(0 if ok else 1)'
    run compare "$scene" "$tmp/moved.csv" --tolerance 5e-6
    check "compare $name: within --tolerance 5e-6 the moved samples pass" test $rc -eq 0
    python3 - "$tmp/samples.csv" "$tmp/moved.csv" 5e-7 0 <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
cells = lines[9].split(",")
cells[2] = repr(float(cells[2]) - float(sys.argv[3]))
lines[9] = ",".join(cells)
open(sys.argv[2], "w").write("\r\n".join(lines) + "\r\n")
PY
    run compare "$scene" "$tmp/moved.csv"
    check "compare $name: a move within the tolerance passes (CRLF lines)" test $rc -eq 0
done
check "compare covered every curve family (got:$families)" python3 -c '
import sys
want = {"bezier", "lagrange", "hermite", "catmull-rom", "natural-cubic", "natural-cubic-closed", "bspline", "nurbs", "subdivision"}
sys.exit(0 if want <= set(sys.argv[1:]) else 1)' $families

# An independent implementation (Bernstein form, at parameters of its own
# choosing) passes; one with a wrong coefficient (2 instead of 3) fails.
student_bezier() {  # student_bezier COEFFICIENT FILE
    python3 - "$1" "$2" <<'PY'
import sys
c, out = float(sys.argv[1]), sys.argv[2]
P = [(0, 0), (1, 2), (3, 2), (4, 0)]
with open(out, "w") as f:
    f.write("u,x,y\n")
    for k in range(0, 1000):
        u = (k * 0.6180339887498949) % 1.0
        b = [(1 - u) ** 3, c * u * (1 - u) ** 2, c * u * u * (1 - u), u ** 3]
        f.write("%r,%r,%r\n" % (u, sum(w * p[0] for w, p in zip(b, P)), sum(w * p[1] for w, p in zip(b, P))))
PY
}
student_bezier 3 "$tmp/student.csv"
run compare "$tmp/bezier-cubic.json" "$tmp/student.csv"
check "compare: an independent Bernstein implementation passes" test $rc -eq 0
check "... within 1e-12" py 'j = json.load(sys.stdin); sys.exit(0 if j["rows"] == 1000 and j["worst"]["distance"] < 1e-12 else 1)'
student_bezier 2 "$tmp/student.csv"
run compare "$tmp/bezier-cubic.json" "$tmp/student.csv"
check "compare: a wrong Bernstein coefficient fails" test $rc -eq 1
# The error of coefficient 2 is u(1 - u)((1 - u)P1 + u P2), largest (0.7181) at u = 0.5615.
check "... its worst row is where the two differ most, by the closed form of the difference" py '
j = json.load(sys.stdin)
w, u = j["worst"], j["worst"]["u"]
d = math.hypot(*[u * (1 - u) * ((1 - u) * a + u * b) for a, b in ((1, 3), (2, 2))])
ok = abs(u - 0.5615) < 0.005 and abs(w["distance"] - d) < 1e-12 and 0.7175 < d < 0.7182 and j["outside"] > 900
sys.exit(0 if ok else 1)'

# Many rows, read in chunks (lines cross the reader's 64 KiB buffer), from stdin.
"$bin" sample "$fx/natural-cubic.json" --samples 20001 >"$tmp/many.csv"
run_stdin "$tmp/many.csv" compare "$fx/natural-cubic.json" -
check "compare: 20001 rows from stdin pass" py 'j = json.load(sys.stdin); sys.exit(0 if j["rows"] == 20001 and j["pass"] else 1)'
{ printf '\xef\xbb\xbf'; printf 'u, x, y\n\n0, 0, 0\n\n4,6,0\n\n'; } >"$tmp/bom.csv"
run compare "$fx/natural-cubic.json" "$tmp/bom.csv"
check "compare: a byte order mark, spaces and blank lines are accepted" test $rc -eq 0

# Subdivision: every point of the refined polygon once.
"$bin" sample "$fx/subdivision.json" | head -n 10 >"$tmp/sub-part.csv"
run compare "$fx/subdivision.json" "$tmp/sub-part.csv"
check "compare subdivision: missing points fail" test $rc -eq 1
check "... and are counted" py 'j = json.load(sys.stdin); sys.exit(0 if j["points"] == 16 and j["missing"] == 7 and "7 of the 16 points" in j["feedback"] else 1)'

# Bad input: exit 2, one line naming the file and the line.
bad_csv() {  # bad_csv NAME SCENE CONTENT TEXT
    printf "$3" >"$tmp/bad.csv"
    expect_error "compare: $1" compare "$2" "$tmp/bad.csv"
    stderr_mentions "compare: $1" "$tmp/bad.csv: $4"
}
bad_csv "a malformed number" "$fx/line.json" 'u,x,y\n0,0,0\n0.5,1,0.5\n0.75,1.5,zero\n' 'line 4: column 3 (y) is not a finite number: "zero"'
bad_csv "a missing column" "$fx/line.json" 'u,x,y\n0,0,0\n0.5,1\n' 'line 3: expected 3 numbers (u,x,y), got 2'
bad_csv "an extra column" "$fx/line.json" 'u,x,y\n0,0,0,0\n' 'line 2: expected 3 numbers (u,x,y), got 4'
bad_csv "nan" "$fx/line.json" 'u,x,y\n0,nan,0\n' 'line 2: column 2 (x) is not a finite number: "nan"'
bad_csv "an empty field" "$fx/line.json" 'u,x,y\n0,,0\n' 'line 2: column 2 (x) is not a finite number: ""'
bad_csv "the wrong header" "$fx/line.json" 't,x,y\n0,0,0\n' 'line 1: the header must be "u,x,y" (the scene is 2D), got "t,x,y"'
bad_csv "no header" "$fx/line.json" '0,0,0\n' 'line 1: the header must be "u,x,y"'
bad_csv "a 3D header for a 2D scene" "$fx/line.json" 'u,x,y,z\n0,0,0,0\n' 'line 1: the header must be "u,x,y" (the scene is 2D)'
bad_csv "a 2D header for a 3D scene" "$fx/bspline-3d.json" 'u,x,y\n0,0,0\n' 'line 1: the header must be "u,x,y,z" (the scene is 3D)'
bad_csv "u outside the domain" "$fx/natural-cubic.json" 'u,x,y\n0,0,0\n4.5,6,0\n' "line 3: u = 4.5 is outside the curve's domain [0, 4]"
bad_csv "an empty file" "$fx/line.json" '' 'the file is empty: expected the header "u,x,y"'
bad_csv "only the header" "$fx/line.json" 'u,x,y\n' 'no sample rows after the header "u,x,y"'
bad_csv "subdivision with u rows" "$fx/subdivision.json" 'u,x,y\n0,0,0\n' 'line 1: the header must be "i,x,y"'
bad_csv "subdivision index not whole" "$fx/subdivision.json" 'i,x,y\n0.5,0,0\n' 'line 2: i = 0.5 is not a point of the refined polygon (0 to 15)'
bad_csv "subdivision index too large" "$fx/subdivision.json" 'i,x,y\n16,0,0\n' 'line 2: i = 16 is not a point'
bad_csv "subdivision point twice" "$fx/subdivision.json" 'i,x,y\n3,0,0\n3,0,0\n' 'line 3: point 3 of the refined polygon is given twice'
python3 -c 'print("u,x,y\n0,0," + "0" * 5000)' >"$tmp/long.csv"
expect_error "compare: a line too long" compare "$fx/line.json" "$tmp/long.csv"
stderr_mentions "compare: a line too long" "line 2 is longer than 4096 bytes"
expect_error "compare: a bad scene names the scene" compare "$fx/bad-field.json" "$tmp/samples.csv"
stderr_mentions "compare: a bad scene names the scene" "$fx/bad-field.json: unknown field"
expect_error "compare: camera-path has no single curve" compare "$fx/camera-path.json" "$tmp/samples.csv"
expect_error "compare: missing samples file" compare "$fx/line.json" "$tmp/no-such.csv"
stderr_mentions "compare: missing samples file" "no-such.csv"
expect_error "compare: one file" compare "$fx/line.json"
expect_error "compare: both from stdin" compare - -
expect_error "compare: --tolerance negative" compare "$fx/line.json" "$tmp/samples.csv" --tolerance -1
expect_error "compare: --tolerance not a number" compare "$fx/line.json" "$tmp/samples.csv" --tolerance=tight
expect_error "--tolerance is compare's" sample "$fx/line.json" --tolerance 1

# ---- exercises: check, check --validate, exercise (docs/exercise-format.md,
# "Answers and splinelab check"). Own fixtures in fixtures/exercises: a
# hermite exercise with questions and no variables, a seeded bezier one.
ex="$fx/exercises"
herm="$ex/hermite-start-tangent.json"
bez="$ex/bezier-end-tangent.json"
# answer FILE JSON-FIELDS...: an answer document for the hermite exercise,
# its state the start with the fields given merged over it.
hermite_answer() {
    python3 - "$@" <<'PY'
import json, sys
out, fields = sys.argv[1], json.loads(sys.argv[2])
extra = json.loads(sys.argv[3]) if len(sys.argv) > 3 else {}
state = {"version": 1, "demo": "hermite", "points": [[0, 0], [2, 1], [4, 0]], "tangents": [[1, 0], [2, 0], [1, 0]]}
state.update(fields)
doc = {"format": "splinelab-answer", "version": 1, "exercise": "hermite-start-tangent", "state": state}
doc.update(extra)
json.dump({k: v for k, v in doc.items() if v is not None}, open(out, "w"))
PY
}
solved='{"tangents": [[3, 3], [2, 0], [1, 0]]}'
right='{"answers": {"y-at-1": 1, "joint-1": 1}}'

# validate: exit 0 on a good exercise, for seed 0 or seeds 0..99 with "vary"
run check --validate "$herm"
check "validate: a good exercise exits 0" test $rc -eq 0
check "validate: without vary, seed 0 only" py 'j = json.load(sys.stdin); sys.exit(0 if j == {"exercise": "hermite-start-tangent", "valid": True, "seeds": {"from": 0, "to": 0}} else 1)'
run check --validate "$bez"
check "validate: a seeded exercise exits 0" test $rc -eq 0
check "validate: with vary, seeds 0..99" py 'j = json.load(sys.stdin); sys.exit(0 if j["valid"] and j["seeds"] == {"from": 0, "to": 99} else 1)'
run check "$bez" --validate --seed 12345
check "validate --seed: that seed only" py 'j = json.load(sys.stdin); sys.exit(0 if j["seeds"] == {"from": 12345, "to": 12345} else 1)'
# validate: exit 2 naming what is wrong
broken() {  # broken NAME PYTHON-EDIT-OF-e EXPECTED-MESSAGE
    python3 -c "import json, sys; e = json.load(open(sys.argv[1])); $2; json.dump(e, open(sys.argv[2], 'w'))" "$herm" "$tmp/broken.json"
    expect_error "validate: $1" check --validate "$tmp/broken.json"
    stderr_mentions "validate: $1" "$3"
}
broken "a solution that fails" 'e["solution"] = {"tangents": [[1, 0], [2, 0], [1, 0]]}' 'the solution (seed 0) fails "tangent"'
broken "a start that passes" 'e["start"]["tangents"][0] = [3, 3]; del e["questions"]' 'the start (seed 0) already passes'
broken "a mistake that passes" 'e["mistakes"][0]["state"] = json.loads(sys.argv[3]) if False else {"tangents": [[3, 3], [2, 0], [1, 0]]}' 'passes goal "tangent", which it should fail'
broken "a choice without the scene's value" 'e["questions"][1]["options"] = e["questions"][1]["options"][2:]' 'None of the options is the scene'"'"'s value "C1"'
broken "an unknown check" 'e["goals"][0]["check"] = "tangnet"' 'unknown check "tangnet"'
stderr_mentions "validate: an unknown check names the goal" 'goals[0]'
broken "an unknown field" 'e["atempts"] = 3' 'atempts'
expect_error "validate: not JSON" check --validate "$fx/invalid-json.json"
expect_error "validate: a state document is not an exercise" check --validate "$fx/line.json"
stderr_mentions "validate: a state document is not an exercise" "$fx/line.json: "
expect_error "validate takes one file" check --validate "$herm" "$fx/line.json"
stderr_mentions "validate takes one file" 'unexpected argument'

# exercise: the variant's start, the same for the same seed, on the step grid
run exercise "$herm"
check "exercise: exits 0" test $rc -eq 0
check "exercise: the start as a full state document" py '
j = json.load(sys.stdin)
sys.exit(0 if j["version"] == 1 and j["demo"] == "hermite" and j["tangents"][0] == [1, 0] and list(j)[:2] == ["version", "demo"] else 1)'
cp "$tmp/out" "$tmp/hermite-start.json"
run state "$tmp/hermite-start.json"
check "exercise: its output reads as a state document" test $rc -eq 0
heights=""
for seed in 0 1 2 3 4 5 6 7 8 9; do
    "$bin" exercise "$bez" --seed $seed >"$tmp/a.json"
    "$bin" exercise "$bez" --seed=$seed >"$tmp/b.json"
    check "exercise --seed $seed: the same start twice" cmp -s "$tmp/a.json" "$tmp/b.json"
    heights="$heights $(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["points"][3][1])' "$tmp/a.json")"
done
check "exercise: the seeds give starts on the step grid, not all alike (P3.y:$heights)" python3 -c '
import sys
h = set(float(x) for x in sys.argv[1:])
sys.exit(0 if h <= {0.0, 1.5, 3.0} and len(h) >= 2 else 1)' $heights
expect_error "exercise: --seed not a number" exercise "$bez" --seed many
expect_error "exercise: --seed too large" exercise "$bez" --seed 9007199254740992
stderr_mentions "exercise: --seed too large" "--seed must be a whole number from 0 to 9007199254740991"
expect_error "exercise: --seed is not sample's" sample "$fx/line.json" --seed 1

# check: the start fails (exit 1), the solution passes (exit 0)
run check "$herm" "$tmp/hermite-start.json"
check "check: the start exits 1" test $rc -eq 1
check "check: the report of the start" py '
j = json.load(sys.stdin)
g = j["goals"][0]
ok = list(j)[:7] == ["exercise", "seed", "score", "max", "passed", "locked", "goals"] and j["exercise"] == "hermite-start-tangent"
ok = ok and j["seed"] == 0 and j["score"] == 0 and j["max"] == 4 and j["passed"] is False and j["locked"] is None
ok = ok and g["id"] == "tangent" and g["pass"] is False and g["max"] == 2 and abs(g["measured"] - 13 ** 0.5) < 1e-9
ok = ok and "Drag the tangent handle" in g["feedback"] and [q["id"] for q in j["questions"]] == ["y-at-1", "joint-1"]
sys.exit(0 if ok else 1)'
hermite_answer "$tmp/answer.json" "$solved" "$right"
run check "$herm" "$tmp/answer.json"
check "check: the solution with the right answers exits 0" test $rc -eq 0
check "check: full score" py '
j = json.load(sys.stdin)
sys.exit(0 if j["score"] == j["max"] == 4 and j["passed"] and all(i["pass"] for i in j["goals"] + j["questions"]) else 1)'
run_stdin "$tmp/answer.json" check "$herm" -
check "check: the answer from stdin" test $rc -eq 0
hermite_answer "$tmp/answer.json" "$solved"
run check "$herm" "$tmp/answer.json"
check "check: the solution with the questions unanswered exits 1" test $rc -eq 1
check "... the goal passes, the questions fail" py '
j = json.load(sys.stdin)
sys.exit(0 if j["goals"][0]["pass"] and not any(q["pass"] for q in j["questions"]) and j["score"] == 2 else 1)'
hermite_answer "$tmp/answer.json" "$solved" '{"answers": {"y-at-1": 1.5, "joint-1": 0}}'
run check "$herm" "$tmp/answer.json"
check "check: wrong answers exit 1" test $rc -eq 1
check "... each wrong answer fails, with the measured value" py '
j = json.load(sys.stdin)
q = {x["id"]: x for x in j["questions"]}
sys.exit(0 if not q["y-at-1"]["pass"] and q["y-at-1"]["measured"] == 1 and not q["joint-1"]["pass"] else 1)'

# The seeded exercise: the variant's target is read from the goal's label
# (its U+2212 minus included); P1 = target / 3 solves that variant only.
for seed in 3 4; do
    "$bin" exercise "$bez" --seed $seed >"$tmp/start.json"
    "$bin" check "$bez" "$tmp/start.json" --seed $seed >"$tmp/out"
    python3 - "$tmp/out" "$tmp/start.json" "$tmp/solved-$seed.json" $seed <<'PY'
import json, re, sys
label = json.load(open(sys.argv[1]))["goals"][0]["label"].replace("\u2212", "-")
tx, ty = map(float, re.search(r"\(([-0-9.]+), ([-0-9.]+)\)", label).groups())
state = json.load(open(sys.argv[2]))
state["points"][1] = [tx / 3, ty / 3]
doc = {"format": "splinelab-answer", "version": 1, "exercise": "bezier-end-tangent", "seed": int(sys.argv[4]), "state": state}
json.dump(doc, open(sys.argv[3], "w"))
PY
    run check "$bez" "$tmp/solved-$seed.json"
    check "check: seed $seed solved from its own target, the answer's seed used" test $rc -eq 0
done
run check "$bez" "$tmp/solved-3.json" --seed 4
check "check: --seed wins over the answer's seed (seed 3's answer fails seed 4's variant)" py '
j = json.load(sys.stdin); sys.exit(0 if j["seed"] == 4 and not j["passed"] else 1)'

# A moved locked handle: graded, failing, every item "Not checked" (exit 1).
hermite_answer "$tmp/answer.json" '{"points": [[0, 1], [2, 1], [4, 0]], "tangents": [[3, 3], [2, 0], [1, 0]]}' "$right"
run check "$herm" "$tmp/answer.json"
check "check: a moved locked handle exits 1" test $rc -eq 1
check "... the lock named, nothing measured or scored" py '
j = json.load(sys.stdin)
items = j["goals"] + j["questions"]
ok = j["locked"] == "P0 is fixed in this exercise." and j["score"] == 0 and j["max"] == 4 and j["passed"] is False
ok = ok and len(items) == 3 and all(not i["pass"] and i["measured"] is None and i["feedback"] == "Not checked: " + j["locked"] for i in items)
sys.exit(0 if ok else 1)'
check "... and nothing on stderr" test ! -s "$tmp/err"
hermite_answer "$tmp/answer.json" '{"tangents": [[3, 3], [2, 0], [1, 1]]}' "$right"
run check "$herm" "$tmp/answer.json"
check "check: a locked tangent changed exits 1" test $rc -eq 1
check "... naming it" py 'j = json.load(sys.stdin); sys.exit(0 if j["locked"] and j["score"] == 0 else 1)'

# Refused, exit 2: the wrong demo, the wrong exercise, bad documents.
expect_error "check: an answer for another demo" check "$herm" "$fx/line.json"
stderr_mentions "check: an answer for another demo" "$fx/line.json: the answer is a bezier scene, the exercise is for hermite"
python3 -c 'import json; print(json.dumps({"format": "splinelab-answer", "version": 1, "exercise": "hermite-start-tangent", "state": json.load(open("'"$fx/line.json"'"))}))' >"$tmp/other-demo.json"
expect_error "check: an answer document with another demo's scene" check "$herm" "$tmp/other-demo.json"
stderr_mentions "check: an answer document with another demo's scene" "the answer is a bezier scene, the exercise is for hermite"
hermite_answer "$tmp/answer.json" "$solved" '{"exercise": "bezier-end-tangent"}'
expect_error "check: an answer for another exercise" check "$herm" "$tmp/answer.json"
stderr_mentions "check: an answer for another exercise" 'the answer is for exercise "bezier-end-tangent", not "hermite-start-tangent"'
bad_answer() {  # bad_answer NAME FIELDS EXTRA MESSAGE
    hermite_answer "$tmp/answer.json" "$2" "$3"
    expect_error "check: $1" check "$herm" "$tmp/answer.json"
    stderr_mentions "check: $1" "$tmp/answer.json: $4"
}
bad_answer "an unknown field" "$solved" '{"anwsers": {}}' 'unknown field "anwsers"'
bad_answer "answer version 2" "$solved" '{"version": 2}' 'unsupported answer version 2'
bad_answer "a negative seed" "$solved" '{"seed": -1}' '"seed" must be a whole number from 0 to 9007199254740991, got -1'
bad_answer "a fractional seed" "$solved" '{"seed": 1.5}' '"seed" must be a whole number'
bad_answer "no state" "$solved" '{"state": null}' 'an answer document needs "state"'
bad_answer "a state without its demo" "$solved" '{"state": {"version": 1, "points": []}}' '"state" has no string field "demo"'
bad_answer "an answer that is text" "$solved" '{"answers": {"y-at-1": "one"}}' '"answers"."y-at-1" must be a number'
bad_answer "an answer to no question" "$solved" '{"answers": {"y-at-2": 1}}' '"answers" has "y-at-2", which is not a question of exercise "hermite-start-tangent" (its questions: "y-at-1", "joint-1")'
bad_answer "a state with a bad field" '{"tangnets": []}' '{}' '"state": unknown field "tangnets"'
bad_answer "a state of a bad version" '{"version": 7}' '{}' '"state": unsupported state version 7'
printf '{"version": 1, "demo": "hermite", "points": [[0, 0], [2, 1], [4, 0]], "tangents": [[3, 3], [2, 0]]}' >"$tmp/short.json"
expect_error "check: a bad state document" check "$herm" "$tmp/short.json"
stderr_mentions "check: a bad state document" "$tmp/short.json: "
check "... names no \"state\" field when there is none" test "$(grep -c '"state"' "$tmp/err")" -eq 0
expect_error "check: an exercise as the answer" check "$herm" "$herm"
stderr_mentions "check: an exercise as the answer" "this is an exercise, not an answer"
expect_error "check: an answer that is not JSON" check "$herm" "$fx/invalid-json.json"
stderr_mentions "check: an answer that is not JSON" "$fx/invalid-json.json: the answer is not valid JSON"
printf '{"format": "splinelab-answr"}' >"$tmp/answer.json"
expect_error "check: an unknown format" check "$herm" "$tmp/answer.json"
stderr_mentions "check: an unknown format" '"format" must be "splinelab-answer"'
expect_error "check: a bad exercise is named before the answer" check "$fx/line.json" "$tmp/answer.json"
stderr_mentions "check: a bad exercise is named before the answer" "$fx/line.json: "
expect_error "check: a missing answer file" check "$herm" "$tmp/no-such-answer.json"
stderr_mentions "check: a missing answer file" "no-such-answer.json"
expect_error "check: no answer given" check "$herm"
stderr_mentions "check: no answer given" "missing EXERCISE.json ANSWER.json for check"
expect_error "check: --tolerance is compare's" check "$herm" "$tmp/hermite-start.json" --tolerance 1

# The shipped exercises: each one valid on its seeds, its start printable.
shipped=0
for exercise in "$repo"/exercises/*.json; do
    [[ -e "$exercise" && $(basename "$exercise") != sets.json ]] || continue
    shipped=$((shipped + 1))
    expect_ok "shipped $(basename "$exercise"): check --validate" check --validate "$exercise"
    expect_ok "shipped $(basename "$exercise"): exercise" exercise "$exercise"
    # The printed start, handed in unchanged: graded (no lock broken, every
    # demo's document read back), and failing.
    cp "$tmp/out" "$tmp/shipped-start.json"
    run check "$exercise" "$tmp/shipped-start.json"
    if [[ $rc -eq 1 ]] && py 'sys.exit(0 if json.load(sys.stdin)["locked"] is None else 1)'; then pass
    else fail "shipped $(basename "$exercise"): its start handed in: rc=$rc $(head -c 300 "$tmp/err")"; fi
done
echo "checked $shipped shipped exercises"

# json_examples DOC DIR: each ```json block of DOC as DIR/NN-KIND.json, KIND
# "exercise-ID" for an exercise, "answer-ID" for an answer to exercise ID,
# a state document's demo, or "invalid" when the block is not a JSON object
# (kept, so that the command reading a broken example fails the test).
json_examples() {
    mkdir -p "$2"
    python3 - "$1" "$2" <<'PY'
import json, os, re, sys
for i, block in enumerate(re.findall(r"```json\n(.*?)```", open(sys.argv[1], encoding="utf-8").read(), re.S)):
    try:
        doc = json.loads(block)
        kind = {"splinelab-exercise": "exercise-%s" % doc.get("id"),
                "splinelab-answer": "answer-%s" % doc.get("exercise")}.get(doc.get("format"), doc.get("demo"))
    except (ValueError, AttributeError):
        kind = "invalid"
    open(os.path.join(sys.argv[2], "%02d-%s.json" % (i, kind)), "w", encoding="utf-8").write(block)
PY
}

# ---- the exercise and answer examples in docs/exercise-format.md: each
# exercise valid, each answer passing the example exercise it names. (Its
# other blocks are fragments: the Questions section's question objects.)
if [[ -f "$repo/docs/exercise-format.md" ]]; then
    json_examples "$repo/docs/exercise-format.md" "$tmp/exercise-examples"
    examples=0
    for example in "$tmp"/exercise-examples/*-exercise-*.json; do
        [[ -e "$example" ]] || continue
        examples=$((examples + 1))
        expect_ok "exercise-format.md example $(basename "$example")" check --validate "$example"
    done
    answers=0
    for example in "$tmp"/exercise-examples/*-answer-*.json; do
        [[ -e "$example" ]] || continue
        answers=$((answers + 1))
        target=${example##*-answer-}
        expect_ok "exercise-format.md answer $(basename "$example")" check "$tmp"/exercise-examples/*-exercise-"$target" "$example"
    done
    check "docs/exercise-format.md: an exercise example ($examples) and an answer example ($answers)" test "$examples" -ge 1 -a "$answers" -ge 1
else
    fail "docs/exercise-format.md is missing"
fi

# ---- every example in docs/state-format.md is valid
doc="$repo/docs/state-format.md"
if [[ -f "$doc" ]]; then
    json_examples "$doc" "$tmp/examples"
    for example in "$tmp"/examples/*.json; do  # the curve demos' examples, and any broken one
        case "$(basename "$example" .json | cut -d- -f2-)" in
            bezier|lagrange|hermite|catmull-rom|natural-cubic|natural-cubic-closed|bspline|nurbs|subdivision|invalid) ;;
            *) rm "$example" ;;
        esac
    done
    count=0
    for example in "$tmp"/examples/*.json; do
        [[ -e "$example" ]] || continue
        count=$((count + 1))
        expect_ok "docs example $(basename "$example")" info "$example"
    done
    check "docs/state-format.md has an example for every curve demo (found $count)" test "$count" -ge 10

    # Round trip: load -> save ("state") -> load gives an equal scene. The
    # saved document reads back to itself, and to the same curve ("info").
    for example in "$tmp"/examples/*.json; do
        [[ -e "$example" ]] || continue
        name=$(basename "$example")
        run state "$example"
        if [[ $rc -ne 0 ]]; then fail "state $name: $(cat "$tmp/err")"; continue; fi
        cp "$tmp/out" "$tmp/saved.json"
        run state "$tmp/saved.json"
        check "$name: the saved document reads back to itself" python3 -c '
import json, sys
a, b = (json.load(open(p, encoding="utf-8")) for p in sys.argv[1:3])
sys.exit(0 if a == b and a["demo"] == json.load(open(sys.argv[3], encoding="utf-8"))["demo"] else 1)' \
            "$tmp/saved.json" "$tmp/out" "$example"
        run info "$example"
        cp "$tmp/out" "$tmp/info-original.json"
        run info "$tmp/saved.json"
        check "$name: the saved document is the same curve" cmp -s "$tmp/info-original.json" "$tmp/out"
    done
else
    fail "docs/state-format.md is missing"
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
