#!/usr/bin/env bash
# The library as someone else installs and uses it: make install into a
# folder under build/, then the two programs of examples/ built with
# nothing but `pkg-config --cflags --libs 3dgen`, once linked statically
# (--static and -static) and once against the shared library; the PNG
# hello_triangle writes decodes to the expected pixels, pixel_test passes
# with the right hash and fails with a wrong one. Then DESTDIR staging and
# make uninstall. Prints "N passed, M failed".
set -u
MAKE=${MAKE:-make}
BUILD=${BUILD:-build}
CC=${CC:-cc}
TOP=$(pwd)
T=$TOP/$BUILD/install-test
PREFIX=$T/usr
rm -rf "$T" && mkdir -p "$T/src"
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok: $1"; }
bad() { fail=$((fail + 1)); echo "FAILED: $1"; }
check() { local what=$1; shift; if "$@"; then ok "$what"; else bad "$what"; fi; }
finish() { echo "install: $pass passed, $fail failed"; [ $fail -eq 0 ]; exit $?; }

# The decoded pixels of examples/hello_triangle.c's PNG and the hash stored
# in examples/pixel_test.c (lib3dgen 0.9).
HELLO_SHA256=2bc3189126e59ba005de3cc8f5debce286ed3f2e09d223b11bb5b8d46228fd82
PIXEL_SHA256=$(sed -n 's/^#define EXPECTED "\([0-9a-f]*\)"$/\1/p' examples/pixel_test.c)
WRONG_SHA256=0000000000000000000000000000000000000000000000000000000000000000
VERSION=$(sed -n 's/^#define TG_VERSION_[A-Z]* \([0-9]*\)$/\1/p' include/3dgen/version.h | paste -sd. -)
SHARED=yes
[ "$(uname -s)" = Linux ] || SHARED=no   # the shared library's checks use ELF tools

mk() { "$MAKE" --no-print-directory BUILD="$BUILD" CC="$CC" "$@" >>"$T/make.log" 2>&1; }

# ---- make install PREFIX=... ----
if mk install PREFIX="$PREFIX"; then ok "make install PREFIX=$BUILD/install-test/usr"; else
  bad "make install PREFIX=$BUILD/install-test/usr (see $T/make.log)"; tail -20 "$T/make.log"; finish; fi
installed=(bin/3dgen share/man/man1/3dgen.1 lib/lib3dgen.a lib/pkgconfig/3dgen.pc share/3dgen/data/model2.txt
  share/3dgen/data/digestive.txt)
for h in include/3dgen/*.h; do installed+=("$h"); done
[ $SHARED = yes ] && installed+=(lib/lib3dgen.so.$VERSION lib/lib3dgen.so.0 lib/lib3dgen.so)
missing=""
for f in "${installed[@]}"; do [ -e "$PREFIX/$f" ] || missing="$missing $f"; done
check "every file is installed (${#installed[@]}): ${missing:-none missing}" test -z "$missing"
if [ $SHARED = yes ]; then
  check "lib3dgen.so.0 -> lib3dgen.so.$VERSION, lib3dgen.so -> lib3dgen.so.0" \
    test "$(readlink "$PREFIX/lib/lib3dgen.so.0"):$(readlink "$PREFIX/lib/lib3dgen.so")" = "lib3dgen.so.$VERSION:lib3dgen.so.0"
  check "the shared library's soname is lib3dgen.so.0" \
    sh -c "readelf -d '$PREFIX/lib/lib3dgen.so.$VERSION' | grep -q 'SONAME.*\[lib3dgen.so.0\]'"
fi
check "the installed 3dgen prints '3dgen $VERSION'" test "$("$PREFIX/bin/3dgen" --version)" = "3dgen $VERSION"
check "the installed 3dgen renders the installed sample data" \
  "$PREFIX/bin/3dgen" render "$PREFIX/share/3dgen/data/model2.txt" --size 64x64 -o "$T/model2.png"

export PKG_CONFIG_PATH=$PREFIX/lib/pkgconfig
check "pkg-config --modversion 3dgen is $VERSION" test "$(pkg-config --modversion 3dgen)" = "$VERSION"
check "pkg-config --cflags 3dgen names the installed headers" \
  sh -c "pkg-config --cflags 3dgen | grep -q -- '-I$PREFIX/include'"
# The words of a command's output include every one of the given words.
has_words() { local out=" $($1) " w; shift; for w in "$@"; do case $out in *" $w "*) ;; *) return 1;; esac; done; }
check "pkg-config --libs 3dgen is -L\$libdir -l3dgen -lm" has_words "pkg-config --libs 3dgen" "-L$PREFIX/lib" -l3dgen -lm
check "pkg-config --static --libs 3dgen adds libpng's, -lm and -lpthread" \
  has_words "pkg-config --static --libs 3dgen" -l3dgen "$(pkg-config --libs-only-l libpng | awk '{print $1}')" -lm -lpthread

# The examples are compiled from a copy outside the source tree, so that
# only the installed headers can be found.
cp examples/hello_triangle.c examples/pixel_test.c "$T/src/"

# Builds both examples as NAME-KIND with the given flags after the source.
build_examples() {
  local kind=$1; shift
  for e in hello_triangle pixel_test; do
    if ! "$CC" -o "$T/$e-$kind" "$T/src/$e.c" "$@" 2>"$T/$e-$kind.log"; then
      bad "$e builds ($kind): $(head -3 "$T/$e-$kind.log")"; return 1; fi
  done
  ok "both examples build ($kind) with: $*"
}

# Runs both examples (with the environment given first) and checks them.
run_examples() {
  local kind=$1; shift
  if ( cd "$T" && env "$@" "./hello_triangle-$kind" "hello-$kind.png" >/dev/null ); then
    check "hello_triangle ($kind) writes a PNG of the expected pixels" \
      test "$(python3 "$TOP/tests/png_sha256.py" "$T/hello-$kind.png")" = "$HELLO_SHA256"
  else
    bad "hello_triangle ($kind) runs"
  fi
  local out status
  out=$(env "$@" "$T/pixel_test-$kind" "$PIXEL_SHA256" 2>&1); status=$?
  check "pixel_test ($kind) passes with the right hash: $out" \
    test "$status:$out" = "0:pixel_test: pass: the 160x120 pixels hash to $PIXEL_SHA256 (lib3dgen $VERSION)"
  out=$(env "$@" "$T/pixel_test-$kind" 2>&1); status=$?
  check "pixel_test ($kind) passes with the hash in its source" test "$status" = 0
  out=$(env "$@" "$T/pixel_test-$kind" "$WRONG_SHA256" "$T/actual-$kind.png" 2>&1); status=$?
  check "pixel_test ($kind) fails with a wrong hash, saying so, and saves the image" \
    test "$status:$(echo "$out" | head -1):$(python3 "$TOP/tests/png_sha256.py" "$T/actual-$kind.png" 2>&1)" = \
    "1:pixel_test: FAIL: the 160x120 pixels hash to $PIXEL_SHA256, expected $WRONG_SHA256 (lib3dgen $VERSION):$PIXEL_SHA256"
}

# ---- statically: every library the .pc file names, nothing at run time ----
# (-static links the C library in too, which macOS does not allow: there
# only --static's list of libraries is checked.)
STATIC=-static
[ $SHARED = yes ] || STATIC=
# shellcheck disable=SC2046
if build_examples static $(pkg-config --static --cflags --libs 3dgen) $STATIC; then
  [ -z "$STATIC" ] ||
    check "the static build needs no shared library" sh -c "! readelf -d '$T/pixel_test-static' 2>/dev/null | grep -q NEEDED"
  run_examples static
fi

# ---- against lib3dgen.so.0, found through LD_LIBRARY_PATH ----
if [ $SHARED = yes ]; then
  # shellcheck disable=SC2046
  if build_examples shared $(pkg-config --cflags --libs 3dgen); then
    check "the shared build needs lib3dgen.so.0" sh -c "readelf -d '$T/pixel_test-shared' | grep -q 'NEEDED.*\[lib3dgen.so.0\]'"
    check "with LD_LIBRARY_PATH it finds the installed lib3dgen.so.0" \
      sh -c "LD_LIBRARY_PATH='$PREFIX/lib' ldd '$T/pixel_test-shared' | grep -q 'lib3dgen.so.0 => $PREFIX/lib/lib3dgen.so.0'"
    run_examples shared LD_LIBRARY_PATH="$PREFIX/lib"
  fi
else
  echo "skipped: the shared library's checks (ELF tools, Linux only)"
fi

# ---- make uninstall leaves nothing of 3dgen's ----
check "make uninstall PREFIX=... succeeds" mk uninstall PREFIX="$PREFIX"
left=$(cd "$PREFIX" && find . -type f -o -type l)
check "make uninstall removes every file it installed: ${left:-none left}" test -z "$left"

# ---- a packager's staging: DESTDIR ----
STAGE=$T/stage
check "make install PREFIX=/usr/local DESTDIR=... succeeds" mk install PREFIX=/usr/local DESTDIR="$STAGE"
missing=""
for f in "${installed[@]}"; do [ -e "$STAGE/usr/local/$f" ] || missing="$missing $f"; done
check "every file lands under DESTDIR/usr/local: ${missing:-none missing}" test -z "$missing"
outside=$(cd "$STAGE" && find . \( -type f -o -type l \) ! -path './usr/local/*')
check "nothing lands elsewhere under DESTDIR: ${outside:-nothing}" test -z "$outside"
check "the staged 3dgen.pc names /usr/local, not DESTDIR" \
  sh -c "grep -qx 'prefix=/usr/local' '$STAGE/usr/local/lib/pkgconfig/3dgen.pc' && ! grep -q '$STAGE' '$STAGE/usr/local/lib/pkgconfig/3dgen.pc'"
mk uninstall PREFIX=/usr/local DESTDIR="$STAGE"
left=$(cd "$STAGE" && find . -type f -o -type l)
check "make uninstall with the same DESTDIR removes them: ${left:-none left}" test -z "$left"

finish
