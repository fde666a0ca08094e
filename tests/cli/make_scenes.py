#!/usr/bin/env python3
"""Writes one state document per piecewise curve family with N control points
(a random walk to the right, fixed seeds), for the CLI's output checks and its
memory benchmark (scripts/cli_memory.sh).

    make_scenes.py N OUT_DIR [FAMILY...]   # default: every family
"""
import os
import random
import sys

# The families whose cost is linear in the points (as tests/bench/bench_cli_path.hpp).
FAMILIES = {
    "bspline": '"demo": "bspline", "degree": 3',
    "nurbs": '"demo": "nurbs", "degree": 3',
    "bezier-spline": '"demo": "bezier", "spline": true',
    "hermite": '"demo": "hermite"',
    "catmull-rom": '"demo": "catmull-rom", "alpha": 0.5',
    "natural-cubic": '"demo": "natural-cubic", "parameterization": "chord-length"',
    "subdivision": '"demo": "subdivision", "scheme": "cubic-bspline", "levels": 2, "closed": false',
}


def points(rng, n, walk):
    x = 0.0
    out = []
    for _ in range(n):
        x += rng.uniform(0.1, 1.0)
        px = x if walk else rng.uniform(-1.0, 1.0)
        out.append("[%.6f, %.6f]" % (px, rng.uniform(-1.0, 1.0)))
    return "[" + ", ".join(out) + "]"


def document(family, n):
    rng = random.Random(7 + n)
    count = n // 3 * 3 + 1 if family == "bezier-spline" else n  # a Bezier spline has 3k+1 points
    parts = ['"version": 1', FAMILIES[family], '"points": ' + points(rng, count, True)]
    if family == "hermite":
        parts.append('"tangents": ' + points(rng, count, False))
    if family == "nurbs":
        parts.append('"weights": [' + ", ".join(["1.5"] * count) + "]")
    return "{" + ", ".join(parts) + "}\n"


def main():
    n, out_dir, *wanted = sys.argv[1:]
    os.makedirs(out_dir, exist_ok=True)
    for family in wanted or FAMILIES:
        with open(os.path.join(out_dir, f"{family}-{n}.json"), "w", encoding="utf-8") as f:
            f.write(document(family, int(n)))


if __name__ == "__main__":
    main()
