#!/bin/sh
# make bench: 3dgen fly at 500x500, PNG files included, through the
# oesophagus (frames 1-800) and the small intestine (frames 9000-9800) of
# the digestive model: the median of 3 runs of the frame rate fly reports
# (frames drawn and written, after the mesh is built).
set -e
BIN=${BIN:-build/3dgen}
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
for part in oesophagus:1:800 small-intestine:9000:9800; do
  name=${part%%:*} frames=${part#*:}
  rates=""
  for run in 1 2 3; do
    rm -f "$DIR"/*.png
    rate=$("$BIN" fly data/digestive.txt -o "$DIR" --frames "$frames" 2>&1 | sed -n 's/.*(\([0-9]*\) frames a second).*/\1/p')
    rates="$rates $rate"
  done
  median=$(echo $rates | tr ' ' '\n' | sort -n | sed -n 2p)
  echo "fly data/digestive.txt $name (frames $frames) 500x500: $median frames a second (runs:$rates)"
done
