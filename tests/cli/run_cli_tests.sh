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
truncate -s $(((256 << 20) + 1)) "$tmp/over.json"
expect_error "over 256 MiB" info "$tmp/over.json"
stderr_mentions "over 256 MiB" "too large (limit 268435456 bytes)"
printf '{"version": 1, "demo": "bezier", "points": [[0, 0], [1, 1]\n\n' >"$tmp/multiline.json"
expect_error_stdin "invalid JSON on stdin" "$tmp/multiline.json" info -
stderr_mentions "invalid JSON on stdin" "<stdin>"
printf '{"version": 1, "demo": "bezier", "points": [[0, 0, 0], [1, 1]]}' >"$tmp/mixed.json"
expect_error "mixed dimensions" sample "$tmp/mixed.json"
stderr_mentions "mixed dimensions" '"points"[1]'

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
        run "$cmd" "$tmp/bound.json"
        if [[ $rc -eq 0 ]]; then pass; else fail "$1 ($cmd): rc=$rc $(cat "$tmp/err")"; fi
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

# ---- every example in docs/state-format.md is valid
doc="$repo/docs/state-format.md"
if [[ -f "$doc" ]]; then
    mkdir -p "$tmp/examples"
    python3 - "$doc" "$tmp/examples" <<'PY'
import json, re, sys, os
text = open(sys.argv[1], encoding="utf-8").read()
curve = {"bezier", "lagrange", "hermite", "catmull-rom", "natural-cubic", "natural-cubic-closed",
         "bspline", "nurbs", "subdivision"}
n = 0
for i, block in enumerate(re.findall(r"```json\n(.*?)```", text, re.S)):
    try:
        demo = json.loads(block).get("demo")
    except (ValueError, AttributeError):
        demo = "invalid"  # kept, so that the CLI's rejection fails the test
    if demo == "invalid" or demo in curve:
        n += 1
        with open(os.path.join(sys.argv[2], "example-%02d-%s.json" % (i, demo)), "w", encoding="utf-8") as f:
            f.write(block)
PY
    count=0
    for example in "$tmp"/examples/*.json; do
        [[ -e "$example" ]] || continue
        count=$((count + 1))
        run info "$example"
        if [[ $rc -eq 0 ]]; then pass; else fail "docs example $(basename "$example"): $(cat "$tmp/err")"; fi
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
