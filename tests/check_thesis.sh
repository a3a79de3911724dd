#!/usr/bin/env bash
# make check-thesis: the thesis program itself as the oracle of the seed
# preset. Builds its repaired source with the capture harness
# (THESIS_SRC/3dgen-capture.c, from shared/seed/thesis-src beside the
# clone) against the system's Mesa, runs it under a virtual X server for
# the Appendix B and C models with the actions of each view, renders the
# same states with `3dgen render --preset seed` (and --layout), and
# compares the 32 pairs (tests/thesis_compare.c). Debian packages:
# freeglut3-dev libgl1-mesa-dri xvfb (.ci/deps, .ci/deps-proof).
set -u
cd "$(dirname "$0")/.."
BIN=${BIN:-build/3dgen}
COMPARE=${COMPARE:-build/thesis-compare}
THESIS_SRC=${THESIS_SRC:-../shared/seed/thesis-src}
OUT=build/thesis
CAPTURE=$OUT/3dgen-capture

if [ ! -f "$THESIS_SRC/3dgen-capture.c" ]; then
  echo "check-thesis: no thesis source at $THESIS_SRC/3dgen-capture.c (set THESIS_SRC)"; exit 1
fi
rm -rf "$OUT" && mkdir -p "$OUT"
# The thesis's own build: its code is 2003 C with implicit declarations
# and unused variables, so warnings are off; -O2 as its README says (the
# marks it draws depend on what its uninitialised variables hold).
if ! gcc -O2 -w "$THESIS_SRC/3dgen-capture.c" -o "$CAPTURE" -lglut -lGLU -lGL -lm; then
  echo "check-thesis: the thesis program did not build (needs freeglut3-dev)"; exit 1
fi

. tests/xvfb.sh
start_xvfb 141 190 "$OUT/xvfb.log"
trap 'kill $XPID 2>/dev/null' EXIT
export GALLIUM_DRIVER=llvmpipe  # Mesa's software rasteriser, as the thesis source's README

# Each view: its name, the thesis program's actions (REF_ACTIONS: keys and
# menu values), and the same state as 3dgen render options.
VIEWS=(
  "start||--at 1"
  "up3|up up up|--at 4"
  "up8|up up up up up up up up|--at 9"
  "back|m1112|--at 1 --look back"
  "ext-front|m121|--view front"
  "ext-back|m122|--view back"
  "ext-left|m123|--view left"
  "ext-right|m124|--view right"
)
names=()
status=0
for model in model2 model3; do
  dir=$OUT/$model
  mkdir -p "$dir"
  # The program reads ./datatest.txt with fscanf and knows no comments or
  # header; the final newline stays (its extra end-of-file pass, which
  # leaves the last segment's normals NaN, needs white space after the last
  # number).
  grep -v -E '^[[:space:]]*(#|[A-Za-z])' "data/$model.txt" >"$dir/datatest.txt"
  for v in "${VIEWS[@]}"; do
    IFS='|' read -r name actions args <<<"$v"
    view=$model-$name
    if ! (cd "$dir" && REF_ACTIONS="$actions" REF_OUT="$PWD/../$view.ppm" REF_LAYOUT="$PWD/../$view-layout.ppm" \
          timeout 120 "$PWD/../3dgen-capture" >"$PWD/../$view.log" 2>&1) ||
       [ ! -s "$OUT/$view.ppm" ] || [ ! -s "$OUT/$view-layout.ppm" ]; then
      echo "check-thesis: the thesis program gave no image for $view (see $OUT/$view.log)"; status=1; continue
    fi
    # shellcheck disable=SC2086
    "$BIN" render "data/$model.txt" --preset seed $args -o "$OUT/$view.png" >/dev/null &&
      "$BIN" render "data/$model.txt" --preset seed $args --layout -o "$OUT/$view-layout.png" >/dev/null ||
      { echo "check-thesis: 3dgen render failed for $view"; status=1; continue; }
    names+=("$view")
  done
done
[ $status -eq 0 ] || exit 1
"$COMPARE" "$OUT" "${names[@]}"
