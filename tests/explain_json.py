#!/usr/bin/env python3
"""3dgen explain --json is strict JSON (RFC 8259) on a 20x20 grid of pixels
over inside and outside views of three models, each view explained in one
run (all 400 --pixel at once):

- every report parses with Python's json module told to reject NaN,
  Infinity and -Infinity, and numbers too large for a double;
- a null member always has its NAME_undefined reason beside it, and a
  reason always stands beside a null;
- a vertex with w = 0 has ndc, window and snapped null, for "w = 0";
- the text reports of the same pixels print no inf or nan, and say
  "ndc      undefined (w = 0)" once for each such vertex;
- the grid does meet vertices with w = 0 (so the test can fail).

Usage: BIN=build/3dgen python3 tests/explain_json.py"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys

BIN = os.environ.get("BIN", "build/3dgen")
GRID = 20
SIZE = 500
VIEWS = [
    ("data/model2.txt", "--at 1"),
    ("data/model2.txt", "--at 4"),
    ("data/model2.txt", "--at 4 --preset seed"),
    ("data/model2.txt", "--view right"),
    ("data/model3.txt", "--at 1"),
    ("data/model3.txt", "--at 4"),
    ("data/model3.txt", "--view right --preset seed"),
    ("data/digestive.txt", "--at 1"),
    ("data/digestive.txt", "--at 4"),
    ("data/digestive.txt", "--view right"),
]
# The grid takes in the image's corners and edges, where the triangles that
# run behind the eye inside a tube are rasterised.
PIXELS = [(round(i * (SIZE - 1) / (GRID - 1)), round(j * (SIZE - 1) / (GRID - 1))) for j in range(GRID) for i in range(GRID)]
NON_FINITE_TEXT = re.compile(r"\b(inf|infinity|nan)\b", re.IGNORECASE)


class Failure(Exception):
    pass


def reject_constant(name):
    raise Failure(f"not JSON: the constant {name}")


def finite_float(text):
    value = float(text)
    if value != value or value in (float("inf"), float("-inf")):
        raise Failure(f"a number no double holds: {text}")
    return value


def explain(model, view, json_output):
    args = [BIN, "explain", model, *view.split()]
    for x, y in PIXELS:
        args += ["--pixel", f"{x},{y}"]
    if json_output:
        args.append("--json")
    run = subprocess.run(args, capture_output=True)
    if run.returncode != 0:
        raise Failure(f"exit {run.returncode}: {run.stderr.decode(errors='replace').strip()}")
    return run.stdout.decode("utf-8")  # strict: the reports are UTF-8 text


def check_reasons(value, where):
    """Every null beside its NAME_undefined reason and every reason beside a null."""
    if isinstance(value, list):
        for i, item in enumerate(value):
            check_reasons(item, f"{where}[{i}]")
        return
    if not isinstance(value, dict):
        if value is None:
            raise Failure(f"{where}: null outside an object member")
        return
    for key, item in value.items():
        if key.endswith("_undefined"):
            base = key[: -len("_undefined")]
            if value.get(base, 0) is not None:
                raise Failure(f"{where}.{key}: a reason for a member that is not null")
            if not isinstance(item, str) or not item:
                raise Failure(f"{where}.{key}: expected a reason, found {item!r}")
        elif item is None:
            if not isinstance(value.get(key + "_undefined"), str):
                raise Failure(f"{where}.{key}: null without a reason")
        else:
            check_reasons(item, f"{where}.{key}")


def w_zero_vertices(report, where):
    count = 0
    for i, v in enumerate(report.get("vertices", [])):
        if v["clip"][3] != 0:
            if v["ndc"] is None:
                raise Failure(f"{where} vertex {i}: ndc null with w = {v['clip'][3]}")
            continue
        count += 1
        for name in ("ndc", "window", "snapped"):
            if v[name] is not None or v.get(name + "_undefined") != "w = 0":
                raise Failure(f"{where} vertex {i}: expected {name} null for 'w = 0', found {v[name]!r}, {v.get(name + '_undefined')!r}")
    return count


def check_view(model, view):
    name = f"{model} {view}"
    json_text = explain(model, view, True)
    reports = json.loads(json_text, parse_constant=reject_constant, parse_float=finite_float)
    if not isinstance(reports, list) or len(reports) != len(PIXELS):
        raise Failure(f"{name}: expected an array of {len(PIXELS)} reports")
    zero = 0
    for report, (x, y) in zip(reports, PIXELS):
        where = f"{name} pixel {x},{y}"
        if report.get("pixel") != [x, y] or len(report.get("final", [])) != 4:
            raise Failure(f"{where}: expected its pixel and final colour, found {str(report)[:120]}")
        check_reasons(report, where)
        zero += w_zero_vertices(report, where)
    text = explain(model, view, False)
    bad = NON_FINITE_TEXT.search(text)
    if bad:
        line = text[: bad.start()].count("\n") + 1
        raise Failure(f"{name}: the text report prints '{bad.group(0)}' on line {line}")
    said = text.count("\n    ndc      undefined (w = 0)\n")
    if said != zero or text.count("\npixel (") + 1 != len(PIXELS):
        raise Failure(f"{name}: the text says 'ndc undefined (w = 0)' {said} times for {zero} vertices with w = 0")
    return zero


def main():
    total = 0
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        jobs = {pool.submit(check_view, m, v): f"{m} {v}" for m, v in VIEWS}
        for job in concurrent.futures.as_completed(jobs):
            try:
                total += job.result()
            except (Failure, ValueError, KeyError, TypeError, IndexError) as e:
                print(f"FAILED: {jobs[job]}: {type(e).__name__}: {e}")
                failed += 1
    if failed == 0 and total == 0:
        print("FAILED: no vertex with w = 0 in the grid; it no longer tests the undefined divide")
        failed = 1
    print(f"explain_json: {len(VIEWS)} views of {len(PIXELS)} pixels, {total} vertices with w = 0, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
