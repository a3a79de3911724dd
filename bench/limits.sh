#!/bin/sh
# make bench: what jobs over the limits cost to refuse, and a pathological
# but valid path (rows going back and forth between two points) to draw:
# wall seconds and peak memory of each 3dgen run (GNU time's; the figures
# are left out where /usr/bin/time is missing). The files are made here.
set -e
BIN=${BIN:-build/3dgen}
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
pair=$(printf '0 0 0 1\n0 0 1 1')
yes "$pair" | head -n 20000000 > "$DIR/twenty-million.txt"
pair=$(printf '0 0 0 0.5\n0 0 1 0.5')
yes "$pair" | head -n 1000000 > "$DIR/zigzag-1m.txt"
yes "$pair" | head -n 100000 > "$DIR/zigzag-100k.txt"

# measure LABEL ARGS...: one run of 3dgen ARGS.
measure() {
  label=$1
  shift
  if [ -x /usr/bin/time ]; then
    status=0
    /usr/bin/time -f "%e %M" -o "$DIR/time" "$BIN" "$@" >/dev/null 2>"$DIR/err" || status=$?
    set -- $(tail -n 1 "$DIR/time")
    echo "$label: exit $status in $1 s, peak $(($2 / 1024)) MiB"
  else
    "$BIN" "$@" >/dev/null 2>&1 || true
    echo "$label: (no /usr/bin/time to measure it)"
  fi
}

measure "limits: info, 20M rows (160 MB) at --sides 3" info "$DIR/twenty-million.txt" --sides 3
measure "limits: render, 20M rows (160 MB) at 360 sides" render "$DIR/twenty-million.txt" -o "$DIR/out.png"
measure "limits: info, 1M-row zigzag at --sides 3" info "$DIR/zigzag-1m.txt" --sides 3
measure "limits: render /dev/zero" render /dev/zero -o "$DIR/out.png"
measure "limits: fly 16384x16384, 4 threads, --max-memory 6G" fly data/model3.txt -o "$DIR" --size 16384x16384 --threads 4 --max-memory 6G
measure "pathological: render, 100k-row zigzag at --sides 3, 500x500, inside" render "$DIR/zigzag-100k.txt" --sides 3 -o "$DIR/out.png"
measure "pathological: render, 100k-row zigzag at --sides 3, 500x500, outside" render "$DIR/zigzag-100k.txt" --sides 3 --eye 2.5,0.8,0.5 --aim 0,0,0.5 -o "$DIR/out.png"
