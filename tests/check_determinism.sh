#!/usr/bin/env bash
# make check-determinism: builds tests/determinism.c in every configuration
# below and requires its output (SHA-256 of the vertex, snapped, coverage,
# depth and colour stages of each view on the reference path, and of the
# depth and colour of the default fast path) to equal tests/golden/determinism.txt
# everywhere. A configuration whose toolchain is missing is reported as
# skipped, never as passed. Prints "N passed, M failed" (and skipped).
set -u
cd "$(dirname "$0")/.."
OUT=build/determinism
mkdir -p "$OUT"
EXPECT=tests/golden/determinism.txt
SRC="tests/determinism.c $(ls src/maths/*.c src/render/*.c src/render/fast/*.c src/model/*.c src/scene/*.c src/common/*.c) src/io/pool.c"
FLAGS="-std=c11 -ffp-contract=off -Wall -Wextra -Iinclude"
pass=0 fail=0 skip=0
failed=""

compare() {  # name file
  if cmp -s "$2" "$EXPECT"; then
    pass=$((pass + 1)); echo "ok: $1"
  else
    fail=$((fail + 1)); failed="$failed $1"
    echo "FAILED: $1; the first difference (view, stage, hash):"
    diff "$EXPECT" "$2" | grep '^>' | head -1 | sed 's/^> /  /'
  fi
}

# name, compiler command (with flags), how to run the result ("" = natively)
config() {
  local name=$1 cc=$2 runner=$3 exe="$OUT/det-$1"
  case "$name" in *windows*) exe="$exe.exe" ;; esac
  if ! command -v ${cc%% *} >/dev/null 2>&1; then skip=$((skip + 1)); echo "skipped: $name (${cc%% *} not installed)"; return; fi
  if ! $cc $FLAGS -o "$exe" $SRC -lm -lpthread >"$OUT/$name.log" 2>&1; then
    fail=$((fail + 1)); failed="$failed $name"; echo "FAILED: $name does not build (see $OUT/$name.log)"; return
  fi
  if [ "$runner" = "build-only" ]; then skip=$((skip + 1)); echo "built, not run: $name (no way to run it here)"; return; fi
  if [ -n "$runner" ] && ! command -v ${runner%% *} >/dev/null 2>&1; then
    skip=$((skip + 1)); echo "built, not run: $name (${runner%% *} not installed)"; return
  fi
  # A kernel without 32-bit support (or an emulator that cannot start) runs
  # not even an empty program of this compiler: that is "not run", not a
  # failure of the renderer.
  printf 'int main(void) { return 0; }\n' >"$OUT/empty.c"
  if $cc -o "$OUT/empty-$name" "$OUT/empty.c" >/dev/null 2>&1 && ! $runner "$OUT/empty-$name" >/dev/null 2>&1; then
    skip=$((skip + 1)); echo "built, not run: $name (this machine cannot execute its programs, not even an empty one)"; return
  fi
  $runner "$exe" >"$OUT/$name.txt" 2>"$OUT/$name.err" || { fail=$((fail + 1)); failed="$failed $name"; echo "FAILED: $name exited non-zero"; return; }
  tr -d '\r' <"$OUT/$name.txt" >"$OUT/$name.out"
  compare "$name" "$OUT/$name.out"
}

if [ "${TG_UPDATE_GOLDEN:-}" = 1 ]; then
  gcc $FLAGS -O2 -o "$OUT/det-update" $SRC -lm -lpthread && "$OUT/det-update" >"$EXPECT" && echo "wrote $EXPECT"
  exit
fi

config gcc-O0 "gcc -O0" ""
config gcc-O1 "gcc -O1" ""
config gcc-O2 "gcc -O2" ""
config gcc-O3 "gcc -O3" ""
config clang-O0 "clang -O0" ""
config clang-O1 "clang -O1" ""
config clang-O2 "clang -O2" ""
config clang-O3 "clang -O3" ""
config musl-static "musl-gcc -O2 -static" ""
config x86-32-sse2 "gcc -m32 -msse2 -mfpmath=sse -O2" ""
config aarch64-qemu "clang --target=aarch64-linux-gnu -fuse-ld=lld -O2 -static" "qemu-aarch64 -L /usr/aarch64-linux-gnu"
if command -v wine64 >/dev/null 2>&1 || command -v wine >/dev/null 2>&1; then
  config windows-x86-64-wine "x86_64-w64-mingw32-gcc -O2 -static" "$(command -v wine64 || command -v wine)"
else
  config windows-x86-64-wine "x86_64-w64-mingw32-gcc -O2 -static" "build-only"
fi
# Thread counts, with the gcc -O2 build.
if [ -x "$OUT/det-gcc-O2" ]; then
  for n in 1 2 7; do
    "$OUT/det-gcc-O2" --threads $n >"$OUT/threads-$n.out" && compare "threads-$n" "$OUT/threads-$n.out"
  done
fi
echo "determinism: $pass passed, $fail failed, $skip skipped${failed:+ (failed:$failed)}"
[ $fail -eq 0 ]
