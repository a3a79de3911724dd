#!/bin/sh
# make bench-compare BASE=REV: the default path's frame times before and
# after a change, on the same machine in the same run. Builds build/bench of
# REV (from `git archive`, in build/before-after/) beside this tree's, then
# runs the two `bench --quick --json` in turn ROUNDS times (base, this, base,
# this, ...) so that the machine's load falls on both alike, and prints, per
# view, the median over the rounds of each binary's median frame time and
# their ratio (this / base: below 1 is faster). docs/performance.md keeps
# the figures.
set -eu
BASE=${1:?usage: before_after.sh BASE_REV [ROUNDS]}
ROUNDS=${2:-5}
OUT=build/before-after
rm -rf "$OUT/base" && mkdir -p "$OUT/base"
git archive "$BASE" | tar -x -C "$OUT/base"
make -s -C "$OUT/base" build/bench >/dev/null
make -s build/bench >/dev/null
i=1
while [ "$i" -le "$ROUNDS" ]; do
  (cd "$OUT/base" && ./build/bench --quick --json) >"$OUT/base-$i.json"
  ./build/bench --quick --json >"$OUT/this-$i.json"
  echo "round $i of $ROUNDS done" >&2
  i=$((i + 1))
done
python3 - "$OUT" "$ROUNDS" "$BASE" <<'PY'
import json, statistics, sys
out, rounds, base = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def load(kind):
    rows = {}
    for i in range(1, rounds + 1):
        for r in json.load(open(f"{out}/{kind}-{i}.json")):
            key = (r["model"], r["size"], r["view"], "on" if r["lod"] else "off", r["threads"])
            rows.setdefault(key, []).append(r["median_ms"])
    return rows
b, t = load("base"), load("this")
print(f"{'model':24} {'size':9} {'view':9} lod thr  base ms  this ms  this/base  ({rounds} rounds, base {base})")
ratios = []
for key in b:
    if key not in t: continue
    mb, mt = statistics.median(b[key]), statistics.median(t[key])
    ratios.append(mt / mb)
    print(f"{key[0]:24} {key[1]:9} {key[2]:9} {key[3]:3} {key[4]:3} {mb:8.2f} {mt:8.2f} {mt / mb:10.3f}")
print(f"median of the {len(ratios)} ratios: {statistics.median(ratios):.3f}")
PY
