#!/usr/bin/env bash
# The viewer in a real X window under Xvfb: keys and clicks sent with
# xdotool, screenshots taken with ImageMagick's import, compared with the
# images `3dgen render` makes for the same state. Prints "N passed, M failed".
set -u
BIN=${BIN:-build/3dgen}
OUT=build/test-output/xvfb
rm -rf "$OUT" && mkdir -p "$OUT"
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok: $1"; }
bad() { fail=$((fail + 1)); echo "FAILED: $1"; }

. tests/xvfb.sh
start_xvfb 91 140 "$OUT/xvfb.log"
trap 'kill $XPID 2>/dev/null; kill $VPID 2>/dev/null' EXIT

# Same pixels (RGB) in the top ROWS rows of two images.
same_rows() {
  local a=$1 b=$2 rows=$3 w
  w=$(identify -format %w "$b")
  convert "$a" -crop "${w}x${rows}+0+0" +repage -depth 8 rgb:"$OUT/a.rgb" &&
    convert "$b" -crop "${w}x${rows}+0+0" +repage -depth 8 rgb:"$OUT/b.rgb" &&
    cmp -s "$OUT/a.rgb" "$OUT/b.rgb"
}
pixel() { convert "$1[1x1+$2+$3]" -depth 8 -format '%[fx:int(255*r)],%[fx:int(255*g)],%[fx:int(255*b)]' info:; }

"$BIN" data/model2.txt >"$OUT/viewer.log" 2>&1 &
VPID=$!
W=$(timeout 10 xdotool search --sync --name '^3Dgen$' | head -1)
L=$(timeout 10 xdotool search --sync --name '^Layout$' | head -1)
if [ -z "$W" ] || [ -z "$L" ]; then bad "the viewer opened its two windows"; echo "0 passed, 1 failed"; exit 1; fi
ok "the viewer opened the 3Dgen and Layout windows"
sleep 1

xdotool key --window "$W" Up Up Up
sleep 1.5
import -window "$W" "$OUT/main.png"
import -window "$L" "$OUT/layout.png"
"$BIN" render data/model2.txt --at 4 -o "$OUT/expected-main.png"
"$BIN" render data/model2.txt --at 4 --layout -o "$OUT/expected-layout.png"
# The status line covers the bottom 13 rows of the main window.
if same_rows "$OUT/main.png" "$OUT/expected-main.png" 487; then ok "main window after Up Up Up equals render --at 4"; else bad "main window after Up Up Up equals render --at 4"; fi
if same_rows "$OUT/layout.png" "$OUT/expected-layout.png" 300; then ok "layout window equals render --at 4 --layout"; else bad "layout window equals render --at 4 --layout"; fi

xdotool mousemove --window "$W" 60 80 click 3
sleep 1
import -window "$W" "$OUT/menu.png"
face=$(pixel "$OUT/menu.png" 62 $((82 + 14)))  # the second item: the first is under the pointer, highlighted
if [ "$face" = "219,219,214" ]; then ok "right-click opens the menu where clicked"; else bad "right-click opens the menu where clicked (pixel $face)"; fi

xdotool key --window "$W" Escape   # closes the menu
sleep 0.5
xdotool key --window "$W" 4        # external Right
sleep 1.5
import -window "$W" "$OUT/right.png"
"$BIN" render data/model2.txt --view right -o "$OUT/expected-right.png"
if same_rows "$OUT/right.png" "$OUT/expected-right.png" 487; then ok "key 4 gives render --view right"; else bad "key 4 gives render --view right"; fi

xdotool key --window "$W" Escape 2>/dev/null  # exits (the key-up may find the window gone)
for _ in $(seq 50); do kill -0 $VPID 2>/dev/null || break; sleep 0.1; done
if kill -0 $VPID 2>/dev/null; then bad "Esc exits"; else
  wait $VPID
  status=$?
  if [ $status -eq 0 ]; then ok "Esc exits with status 0"; else bad "Esc exits with status 0 (got $status)"; fi
fi
# A network: the layout marks the branches at the junction ahead (the
# route's green), J sends the route down the other one, and Up follows it.
green() { convert "$1" -fill black -opaque white -fuzz 4% -fill white -opaque "rgb(51,255,77)" -fill black +opaque white \
  -format '%[fx:int(mean*w*h+0.5)]' info:; }
"$BIN" data/bifurcation.vtp >"$OUT/viewer-tree.log" 2>&1 &
VPID=$!
W=$(timeout 10 xdotool search --sync --name '^3Dgen$' | head -1)
L=$(timeout 10 xdotool search --sync --name '^Layout$' | head -1)
if [ -z "$W" ] || [ -z "$L" ]; then bad "the viewer opened on data/bifurcation.vtp"; else
  sleep 1
  import -window "$L" "$OUT/tree-layout.png"
  xdotool key --window "$W" j
  sleep 1
  import -window "$L" "$OUT/tree-layout-j.png"
  a=$(green "$OUT/tree-layout.png") b=$(green "$OUT/tree-layout-j.png")
  if [ "$a" -gt 10 ] && [ "$b" -gt 10 ] && ! cmp -s "$OUT/tree-layout.png" "$OUT/tree-layout-j.png"; then
    ok "the layout marks the route's branch in green, and J moves the mark ($a, $b pixels)"
  else bad "the layout marks the route's branch in green, and J moves the mark ($a, $b pixels)"; fi
  for _ in $(seq 11); do xdotool key --window "$W" Up; done
  sleep 1.5
  import -window "$W" "$OUT/tree-main.png"
  "$BIN" render data/bifurcation.vtp --route root:E2 --at 12 -o "$OUT/expected-tree-main.png"
  if same_rows "$OUT/tree-main.png" "$OUT/expected-tree-main.png" 487; then ok "after J, Up follows the other branch (render --route root:E2 --at 12)"
  else bad "after J, Up follows the other branch (render --route root:E2 --at 12)"; fi
  xdotool key --window "$W" Escape 2>/dev/null
  for _ in $(seq 50); do kill -0 $VPID 2>/dev/null || break; sleep 0.1; done
fi
echo "xvfb viewer: $pass passed, $fail failed"
[ $fail -eq 0 ]
