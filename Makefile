# 3Dgen - a deterministic software renderer of tube models.
#   make            build build/3dgen and build/lib3dgen.a
#   make test       build and run every test
#   make install PREFIX=/usr/local [DESTDIR=...]   the command, man page,
#                   library (static and shared), headers, 3dgen.pc, sample data
#   make CC=clang test BUILD=build-clang     the same with another compiler
# Determinism rules (docs/determinism.md): -std=c11 -ffp-contract=off, never
# -ffast-math, -Ofast or -march=native.

CC      ?= cc
BUILD   ?= build
OPT     ?= -O2
CFLAGS  ?= $(OPT) -g
STRICT  := -std=c11 -ffp-contract=off -Wall -Wextra -Iinclude
PKG     ?= pkg-config
PNG_CFLAGS := $(shell $(PKG) --cflags libpng)
PNG_LIBS   := $(shell $(PKG) --libs libpng)
SDL_CFLAGS := $(shell $(PKG) --cflags sdl2)
SDL_LIBS   := $(shell $(PKG) --libs sdl2)
CMOCKA_CFLAGS := $(shell $(PKG) --cflags cmocka 2>/dev/null)
CMOCKA_LIBS   := $(shell $(PKG) --libs cmocka 2>/dev/null || echo -lcmocka)

# The core: C standard library only (maths, render pipeline, model).
CORE_SRC := $(wildcard src/common/*.c) $(wildcard src/maths/*.c) $(wildcard src/render/*.c) $(wildcard src/render/fast/*.c) $(wildcard src/model/*.c) $(wildcard src/scene/*.c)
IMAGE_SRC := $(wildcard src/io/*.c)
# Other programs' centreline files (VTK legacy and XML, SWC): zlib, outside the core.
FORMAT_SRC := $(wildcard src/formats/*.c)
ZLIB_LIBS  := $(shell $(PKG) --libs zlib 2>/dev/null || echo -lz)
CLI_SRC  := $(wildcard src/cli/*.c) src/viewer/app.c
VIEW_SRC := $(filter-out src/viewer/app.c,$(wildcard src/viewer/*.c))
TEST_SRC := $(wildcard tests/test_*.c)

CORE_OBJ  := $(CORE_SRC:%.c=$(BUILD)/%.o)
IMAGE_OBJ := $(IMAGE_SRC:%.c=$(BUILD)/%.o)
FORMAT_OBJ := $(FORMAT_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ   := $(CLI_SRC:%.c=$(BUILD)/%.o)
VIEW_OBJ  := $(VIEW_SRC:%.c=$(BUILD)/%.o)
TESTS     := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)

LIB  := $(BUILD)/lib3dgen.a
LIBIMG := $(BUILD)/lib3dgen-image.a
LIBFMT := $(BUILD)/lib3dgen-formats.a
LIBVIEW := $(BUILD)/lib3dgen-viewer.a
BIN  := $(BUILD)/3dgen

GEN  := $(BUILD)/gen-digestive

# ---- the library as others install it (make lib, make install) ----
# The version is written once, in include/3dgen/version.h.
version_part = $(shell sed -n 's/^.define TG_VERSION_$(1) \([0-9][0-9]*\)$$/\1/p' include/3dgen/version.h)
VERSION_MAJOR := $(call version_part,MAJOR)
VERSION_MINOR := $(call version_part,MINOR)
VERSION_PATCH := $(call version_part,PATCH)
VERSION := $(VERSION_MAJOR).$(VERSION_MINOR).$(VERSION_PATCH)

PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
MANDIR     ?= $(PREFIX)/share/man
DATADIR    ?= $(PREFIX)/share/3dgen
INSTALL    ?= install

# One installed library, lib3dgen, holds the core and the file part
# (src/io: PNG, export, thread pool, large pages), because every public
# header in include/3dgen/ is implemented by one or the other; the
# viewer's parts have no public header and stay in the build. The static
# one is made of the very objects build/3dgen is linked from; the shared one
# of the same sources compiled again with -fPIC in $(BUILD)/pic/.
DIST      := $(BUILD)/dist
DIST_LIB  := $(DIST)/lib3dgen.a
PIC_OBJ   := $(CORE_SRC:%.c=$(BUILD)/pic/%.o) $(IMAGE_SRC:%.c=$(BUILD)/pic/%.o)
HEADERS   := $(wildcard include/3dgen/*.h)
SAMPLES   := $(wildcard data/*.txt)
EXE       := $(if $(filter Windows_NT,$(OS)),.exe)
UNAME_S   := $(shell uname -s 2>/dev/null)
# A shared library on ELF systems (lib3dgen.so.0 -> lib3dgen.so.0.9.0) and
# macOS (lib3dgen.0.dylib, not tried here); static only on Windows.
ifeq ($(UNAME_S),Darwin)
SHLIB       := lib3dgen.$(VERSION).dylib
SONAME      := lib3dgen.$(VERSION_MAJOR).dylib
SHLINK      := lib3dgen.dylib
SHLIB_FLAGS  = -dynamiclib -install_name $(LIBDIR)/$(SONAME) -compatibility_version $(VERSION_MAJOR).$(VERSION_MINOR) -current_version $(VERSION)
else
SHLIB       := lib3dgen.so.$(VERSION)
SONAME      := lib3dgen.so.$(VERSION_MAJOR)
SHLINK      := lib3dgen.so
SHLIB_FLAGS  = -shared -Wl,-soname,$(SONAME) -Wl,-z,defs
endif
SHARED ?= $(if $(EXE),no,yes)
DIST_SHLIB := $(if $(filter yes,$(SHARED)),$(DIST)/$(SHLIB))

.PHONY: lib install uninstall bench bench-compare lod-sweep all test test-programs asan tsan memcheck check-determinism check-thesis check-layers check-sizes clean check-core data golden-matrix run docs-images fuzz fuzz-smoke
all: $(BIN) $(GEN)

# The sample digestive models are generated (src/tools/gen_digestive.c).
$(GEN): $(BUILD)/src/tools/gen_digestive.o $(LIB)
	$(CC) $(CFLAGS) -o $@ $^ -lm $(LDFLAGS)

data: $(GEN)
	$(GEN) plane > data/digestive.txt.tmp && mv data/digestive.txt.tmp data/digestive.txt
	$(GEN) 3d > data/digestive-3d.txt.tmp && mv data/digestive-3d.txt.tmp data/digestive-3d.txt

$(BUILD)/src/io/%.o: src/io/%.c
	@mkdir -p $(dir $@)
	$(CC) $(STRICT) $(CFLAGS) $(PNG_CFLAGS) -MMD -MP -c $< -o $@

# The SDL front end and the commands that open it.
$(BUILD)/src/viewer/app.o $(BUILD)/src/cli/cmd_view.o $(BUILD)/tests/test_sdl.o: override CFLAGS += $(SDL_CFLAGS)

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(STRICT) $(CFLAGS) -MMD -MP -c $< -o $@

$(LIB): $(CORE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(LIBIMG): $(IMAGE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(LIBFMT): $(FORMAT_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(LIBVIEW): $(VIEW_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# The installed libraries (make lib builds them, make install copies them).
lib: $(DIST_LIB) $(DIST_SHLIB)

$(DIST_LIB): $(CORE_OBJ) $(IMAGE_OBJ)
	@mkdir -p $(dir $@)
	@rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/pic/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(STRICT) $(CFLAGS) -fPIC $(PNG_CFLAGS) -MMD -MP -c $< -o $@

$(DIST)/$(SHLIB): $(PIC_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(SHLIB_FLAGS) -o $@ $^ $(PNG_LIBS) -lm -lpthread $(LDFLAGS)

$(BIN): $(CLI_OBJ) $(LIBVIEW) $(LIBIMG) $(LIBFMT) $(LIB)
	$(CC) $(CFLAGS) -o $@ $(CLI_OBJ) $(LIBVIEW) $(LIBIMG) $(LIBFMT) $(LIB) $(SDL_LIBS) $(PNG_LIBS) $(ZLIB_LIBS) -lm -lpthread $(LDFLAGS)

$(BUILD)/tests/%.o: tests/%.c
	@mkdir -p $(dir $@)
	$(CC) $(STRICT) $(CFLAGS) $(CMOCKA_CFLAGS) -Itests -Isrc -MMD -MP -c $< -o $@

$(BUILD)/tests/support.o: tests/support.c
	@mkdir -p $(dir $@)
	$(CC) $(STRICT) $(CFLAGS) $(CMOCKA_CFLAGS) $(PNG_CFLAGS) -Itests -MMD -MP -c $< -o $@

$(BUILD)/tests/test_%: $(BUILD)/tests/test_%.o $(BUILD)/tests/support.o $(LIBVIEW) $(LIBIMG) $(LIBFMT) $(LIB)
	$(CC) $(CFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(PNG_LIBS) $(ZLIB_LIBS) -lm -lpthread $(LDFLAGS)

# The viewer under SDL's dummy video driver: links the SDL front end (and
# the readers, which tests/support.c's tg_test_load_tree calls).
$(BUILD)/tests/test_sdl: $(BUILD)/tests/test_sdl.o $(BUILD)/tests/support.o $(BUILD)/src/viewer/app.o $(LIBVIEW) $(LIBIMG) $(LIBFMT) $(LIB)
	$(CC) $(CFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(SDL_LIBS) $(PNG_LIBS) $(ZLIB_LIBS) -lm -lpthread $(LDFLAGS)

# test_cli reads the option table and calls cli_parse itself: it links the
# parts of the command that hold them.
CLI_TABLE_OBJ := $(addprefix $(BUILD)/src/cli/,option_table.o option_stores.o options.o help.o values.o memory.o)
$(BUILD)/tests/test_cli: $(BUILD)/tests/test_cli.o $(BUILD)/tests/support.o $(CLI_TABLE_OBJ) $(LIBVIEW) $(LIBIMG) $(LIBFMT) $(LIB)
	$(CC) $(CFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(PNG_LIBS) $(ZLIB_LIBS) -lm -lpthread $(LDFLAGS)

# Every test runs from the top folder, so data/ and tests/ paths are relative.
test: check-core check-layers check-sizes test-programs
	@$(MAKE) --no-print-directory golden-matrix
	BIN=$(BIN) bash tests/viewer_xvfb.sh
	BUILD=$(BUILD) CC="$(CC)" MAKE="$(MAKE)" bash tests/install_test.sh
	@echo "all test programs passed"

test-programs: $(TESTS) $(BIN) $(GEN)
	@set -e; for t in $(TESTS); do echo "== $$t"; BIN=$(BIN) GEN=$(GEN) ./$$t; done

# Bit-identical results across compilers, C libraries, CPUs and thread
# counts (tests/check_determinism.sh lists the configurations).
check-determinism:
	bash tests/check_determinism.sh

# The seed preset against the thesis program itself, run on Mesa under a
# virtual X server (tests/check_thesis.sh): 16 views of the Appendix B and
# C models and their 16 Layout windows, each within 0.1 of the original.
# Needs ../shared/seed/thesis-src (or THESIS_SRC=...) and freeglut3-dev.
$(BUILD)/thesis-compare: tests/thesis_compare.c $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) -o $@ $^ $(PNG_LIBS) -lm $(LDFLAGS)
check-thesis: $(BIN) $(BUILD)/thesis-compare
	BIN=$(BIN) COMPARE=$(BUILD)/thesis-compare bash tests/check_thesis.sh

# The architecture's rules (tests/check_layers.py): no reference stage
# includes or calls the fast folder, and no circle of files calling each
# other (from the objects' symbols). Part of make test: nm over the
# library's objects, under a second.
check-layers: $(LIB)
	python3 tests/check_layers.py $(BUILD)

# The style's sizes (tests/check_sizes.py): no file of src/ or include/ over
# 400 lines, no C function over 80 (make test runs it).
check-sizes:
	python3 tests/check_sizes.py .

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (make asan CC=clang for clang's).
SAN := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
asan:
	$(MAKE) --no-print-directory BUILD=build-asan-$(notdir $(CC)) OPT=-O1 CFLAGS="-O1 -g $(SAN)" LDFLAGS="$(SAN)" test-programs

# ThreadSanitizer over threaded renders, flythrough and the viewer's dummy-driver test.
tsan:
	$(MAKE) --no-print-directory -s BUILD=build-tsan CC=clang OPT=-O1 CFLAGS="-O1 -g -fsanitize=thread" LDFLAGS="-fsanitize=thread" build-tsan/3dgen build-tsan/tests/test_sdl
	@set -e; export TSAN_OPTIONS=halt_on_error=1; O=build/test-output/tsan; mkdir -p $$O; \
	build-tsan/3dgen render data/digestive.txt --view right --threads 4 -o $$O/a.png; \
	build-tsan/3dgen render data/digestive.txt --threads 2 -o $$O/c.png; \
	build-tsan/3dgen render data/digestive.txt --at 1366 --lod off --threads 3 -o $$O/d.png; \
	build-tsan/3dgen render data/model2.txt --at 4 --threads 3 --stage overdraw -o $$O/b.png >/dev/null; \
	build-tsan/3dgen fly data/model3.txt -o $$O --per-row 1 --size 64x64 --threads 2 2>/dev/null; \
	BIN=build-tsan/3dgen build-tsan/tests/test_sdl >/dev/null; echo "tsan: no data races"

# valgrind memcheck over renders, fly, export and the bad-input corpus.
VALGRIND := valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q
memcheck: $(BIN)
	@mkdir -p build/test-output/memcheck
	@set -e; V="$(VALGRIND)"; O=build/test-output/memcheck; \
	$$V $(BIN) render data/model2.txt --at 4 -o $$O/a.png; \
	$$V $(BIN) render data/model3.txt --view right --preset seed --sides 36 -o $$O/b.png; \
	$$V $(BIN) render data/model2.txt --stage overdraw --sides 24 -o $$O/c.png; \
	$$V $(BIN) render data/model2.txt --layout -o $$O/d.png; \
	$$V $(BIN) render data/digestive.txt --view right --lod off --threads 2 -o $$O/e.png; \
	$$V $(BIN) fly data/model3.txt -o $$O --per-row 1 --size 64x64 --threads 2 2>/dev/null; \
	$$V $(BIN) export data/model2.txt --sides 24 -o $$O/m.ply; \
	$$V $(BIN) info data/network.txt >/dev/null; \
	$$V $(BIN) info data/bifurcation.vtp >/dev/null; \
	$$V $(BIN) info data/stenosis.pth >/dev/null; \
	$$V $(BIN) info data/coil.mrk.json >/dev/null; \
	$$V $(BIN) info data/neuron.swc >/dev/null; \
	for f in tests/bad/*.txt tests/bad/*.bin tests/bad-vtk/*.vtk tests/bad-vtk/*.vtp tests/bad-pth/*.pth tests/bad-mrk/*.json tests/bad-swc/*.swc; do \
	  rc=0; $$V $(BIN) render $$f -o $$O/bad.png 2>/dev/null || rc=$$?; [ $$rc -ne 99 ] || { echo "memcheck: $$f"; exit 1; }; \
	done; echo "memcheck: no errors, no leaks"

# The golden scene must come out bit-identical from gcc -O0, gcc -O2 and
# clang -O2 (each build compares against the same tests/golden/scene.png).
golden-matrix:
	@set -e; for cfg in "gcc -O0" "gcc -O2" "clang -O2"; do \
	  set -- $$cfg; dir=build-golden-$$1$$2; \
	  $(MAKE) --no-print-directory -s CC=$$1 OPT=$$2 BUILD=$$dir $$dir/tests/test_golden >/dev/null; \
	  echo "== golden scene with $$1 $$2"; ./$$dir/tests/test_golden; \
	done

# Speed is measured here, never in the tests (shared, noisy machines).
$(BUILD)/bench: bench/bench.c $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) -o $@ $^ $(PNG_LIBS) -lm -lpthread $(LDFLAGS)
# Real data: a VMTK-like .vtp and an SWC neuron of 3000 points, read, built, drawn.
$(BUILD)/bench-readers: bench/readers.c $(LIBFMT) $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) -o $@ $^ $(ZLIB_LIBS) -lm -lpthread $(LDFLAGS)
OSMESA := $(shell $(PKG) --exists osmesa 2>/dev/null && echo yes)
$(BUILD)/osmesa-peer: bench/osmesa_peer.c $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) $(shell $(PKG) --cflags osmesa) -o $@ $^ $(shell $(PKG) --libs osmesa) -lm -lpthread $(LDFLAGS)
# The level of detail's accuracy over many inside views (about a minute).
$(BUILD)/lod-sweep: bench/lod_sweep.c $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) -o $@ $^ -lm -lpthread $(LDFLAGS)
lod-sweep: $(BUILD)/lod-sweep
	@for m in data/digestive.txt data/digestive-3d.txt data/model2.txt data/model3.txt; do ./$(BUILD)/lod-sweep $$m $(SWEEP_ARGS) || exit 1; done
# make bench-compare BASE=REV [ROUNDS=5]: this tree's frame times beside
# REV's, the two binaries taking turns (bench/before_after.sh).
bench-compare:
	sh bench/before_after.sh $(BASE) $(or $(ROUNDS),5)
bench: $(BUILD)/bench $(BUILD)/bench-readers $(BUILD)/3dgen $(if $(OSMESA),$(BUILD)/osmesa-peer)
	./$(BUILD)/bench $(BENCH_ARGS)
	./$(BUILD)/bench-readers
	BIN=$(BUILD)/3dgen sh bench/fly.sh
	BIN=$(BUILD)/3dgen sh bench/limits.sh
ifeq ($(OSMESA),yes)
	./$(BUILD)/osmesa-peer data/digestive.txt 50 right full
	./$(BUILD)/osmesa-peer data/digestive.txt 50 right
	./$(BUILD)/osmesa-peer data/digestive.txt 50 middle full
else
	@echo "peer comparison: OSMesa not installed (Debian: apt-get install libosmesa6-dev); skipped"
endif

# Fuzzing (libFuzzer, clang): make fuzz builds build-fuzz/fuzz_*;
# make fuzz-smoke runs each for FUZZ_SECONDS on its seed corpus.
FUZZ_TARGETS := parse model raster vtk_legacy vtk_xml pth mrk swc
FUZZ_SECONDS ?= 20
FUZZ_FLAGS := -std=c11 -ffp-contract=off -g -O1 -Iinclude -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
fuzz: $(FUZZ_TARGETS:%=build-fuzz/fuzz_%)
build-fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(CORE_SRC)
	@mkdir -p build-fuzz
	clang $(FUZZ_FLAGS) -o $@ $^ -lm
# The file readers outside the core, with zlib.
build-fuzz/fuzz_vtk_%: tests/fuzz/fuzz_vtk_%.c $(FORMAT_SRC) $(CORE_SRC)
	@mkdir -p build-fuzz
	clang $(FUZZ_FLAGS) -o $@ $^ $(ZLIB_LIBS) -lm
build-fuzz/fuzz_pth build-fuzz/fuzz_mrk build-fuzz/fuzz_swc: build-fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(FORMAT_SRC) $(CORE_SRC)
	@mkdir -p build-fuzz
	clang $(FUZZ_FLAGS) -o $@ $^ $(ZLIB_LIBS) -lm
fuzz-smoke: fuzz
	@set -e; for t in $(FUZZ_TARGETS); do mkdir -p build-fuzz/corpus-$$t; \
	  echo "== fuzz_$$t for $(FUZZ_SECONDS) s"; \
	  ./build-fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -max_len=65536 -print_final_stats=1 \
	    build-fuzz/corpus-$$t tests/fuzz/corpus/$$t 2>&1 | grep -E "stat::number_of_executed_units|stat::peak_rss|Done|ERROR|SUMMARY" || true; \
	  test -z "$$(ls crash-* leak-* timeout-* 2>/dev/null)" || (echo "fuzz_$$t found a failure"; exit 1); \
	done

# The pictures in README.md and docs/, listed in docs/images.list and made
# by the program itself so they stay true (tests/test_docs.c checks them).
DOCS_OUT ?= docs/images
docs-images: $(BIN)
	@mkdir -p $(DOCS_OUT)
	@grep -v '^#' docs/images.list | while read -r name args; do \
	  [ -n "$$name" ] || continue; echo "$(BIN) $$args -o $(DOCS_OUT)/$$name"; \
	  $(BIN) $$args -o $(DOCS_OUT)/$$name >/dev/null || exit 1; done

# The main job: the viewer on the default model (the digestive system).
run: $(BIN)
	$(BIN) data/digestive.txt

# The core must not reach outside the C standard library (C11's
# <stdatomic.h> included: the batches' wanted-face bytes). The one other
# header is the compiler's own x86 intrinsics, in the vertex stage's wide
# twin only (no library: the compiler turns them into instructions).
check-core:
	@! grep -n '#include <' $(CORE_SRC) src/render/*.h src/render/fast/*.h include/3dgen/*.h | \
	  grep -v -E '<(stddef|stdint|stdlib|string|math|float|stdio|limits|errno|stdarg|ctype|stdatomic)\.h>' | \
	  grep -v -E '^src/render/fast/vertex_wide\.c:[0-9]+:#include <immintrin\.h>$$' \
	  || (echo "core includes a non-standard header"; exit 1)

# make install PREFIX=/usr DESTDIR=/tmp/pkg: every file lands under
# DESTDIR/PREFIX, while 3dgen.pc names PREFIX alone (where they will be).
install: $(BIN) $(DIST_LIB) $(DIST_SHLIB)
	$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(INCLUDEDIR)/3dgen \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(DATADIR)/data
	$(INSTALL) -m 755 $(BIN)$(EXE) $(DESTDIR)$(BINDIR)/3dgen$(EXE)
	$(INSTALL) -m 644 man/3dgen.1 $(DESTDIR)$(MANDIR)/man1/3dgen.1
	$(INSTALL) -m 644 $(DIST_LIB) $(DESTDIR)$(LIBDIR)/lib3dgen.a
ifeq ($(SHARED),yes)
	$(INSTALL) -m 755 $(DIST)/$(SHLIB) $(DESTDIR)$(LIBDIR)/$(SHLIB)
	ln -sf $(SHLIB) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/$(SHLINK)
endif
	$(INSTALL) -m 644 $(HEADERS) $(DESTDIR)$(INCLUDEDIR)/3dgen/
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' \
	  -e 's|@DATADIR@|$(DATADIR)|g' -e 's|@VERSION@|$(VERSION)|g' 3dgen.pc.in > $(DIST)/3dgen.pc
	$(INSTALL) -m 644 $(DIST)/3dgen.pc $(DESTDIR)$(LIBDIR)/pkgconfig/3dgen.pc
	$(INSTALL) -m 644 $(SAMPLES) $(DESTDIR)$(DATADIR)/data/

# Removes what make install put there with the same PREFIX and DESTDIR,
# and the folders that were 3dgen's alone.
uninstall:
	rm -f $(DESTDIR)$(BINDIR)/3dgen$(EXE) $(DESTDIR)$(MANDIR)/man1/3dgen.1 \
	  $(DESTDIR)$(LIBDIR)/lib3dgen.a $(DESTDIR)$(LIBDIR)/$(SHLIB) $(DESTDIR)$(LIBDIR)/$(SONAME) \
	  $(DESTDIR)$(LIBDIR)/$(SHLINK) $(DESTDIR)$(LIBDIR)/pkgconfig/3dgen.pc
	rm -f $(HEADERS:include/3dgen/%=$(DESTDIR)$(INCLUDEDIR)/3dgen/%) $(SAMPLES:data/%=$(DESTDIR)$(DATADIR)/data/%)
	-rmdir $(DESTDIR)$(INCLUDEDIR)/3dgen $(DESTDIR)$(DATADIR)/data $(DESTDIR)$(DATADIR) 2>/dev/null

clean:
	rm -rf build build-*

-include $(CORE_OBJ:.o=.d) $(IMAGE_OBJ:.o=.d) $(PIC_OBJ:.o=.d) $(FORMAT_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(VIEW_OBJ:.o=.d) $(TESTS:%=%.d) $(BUILD)/tests/support.d
.SECONDARY:
