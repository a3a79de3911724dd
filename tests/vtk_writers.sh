#!/bin/sh
# The same bifurcating centreline written by VTK's own writers (legacy
# ASCII and BINARY, 4.2 and 5.1; XML ascii, binary, appended raw and base64,
# with and without zlib, UInt32 and UInt64 headers; tests/vtk_write.py) must
# give the same mesh from each, byte for byte (3dgen export to .ply), and
# the expected paths. Exit 77 (skipped) without python3's vtk module
# (Debian: python3-vtk9).
set -eu
BIN=${BIN:-build/3dgen}
OUT=${OUT:-build/test-output/vtk-writers}
PY=""
for p in ${PYTHON:-python3} /usr/bin/python3; do
  if "$p" -c "import vtk" >/dev/null 2>&1; then PY=$p; break; fi
done
if [ -z "$PY" ]; then
  echo "vtk writers: skipped: no python3 with the vtk module (Debian: apt-get install python3-vtk9)"
  exit 77
fi
rm -rf "$OUT"
mkdir -p "$OUT"
"$PY" tests/vtk_write.py "$OUT/in"
fail=0
for tag in whole branches; do
  first=""
  n=0
  for f in "$OUT"/in/$tag-*; do
    name=$(basename "$f")
    "$BIN" export "$f" --sides 24 -o "$OUT/$name.ply" >/dev/null
    "$BIN" info "$f" | grep -E '^(paths|rows|bounds|radius from):' > "$OUT/$name.info"
    if [ -z "$first" ]; then first=$name; n=1; continue; fi
    n=$((n + 1))
    cmp -s "$OUT/$first.ply" "$OUT/$name.ply" || { echo "vtk writers: $name: a different mesh from $first"; fail=1; }
    cmp -s "$OUT/$first.info" "$OUT/$name.info" || { echo "vtk writers: $name: a different summary from $first"; fail=1; }
  done
  echo "vtk writers: $tag: $n files"
  cat "$OUT/$first.info"
done
# Whole centrelines: one path each (the trunk twice); VMTK branches: the
# trunk once, then each branch.
grep -q '^paths: *2$' "$OUT/whole-xml-ascii-none-32.vtp.info" || { echo "vtk writers: whole: expected 2 paths"; fail=1; }
grep -q '^paths: *3$' "$OUT/branches-xml-ascii-none-32.vtp.info" || { echo "vtk writers: branches: expected 3 paths"; fail=1; }
grep -q "^radius from: *array 'MaximumInscribedSphereRadius'$" "$OUT/branches-legacy42-binary.vtk.info" || { echo "vtk writers: expected the VMTK radius"; fail=1; }
exit $fail
