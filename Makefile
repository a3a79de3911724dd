# 3Dgen - a deterministic software renderer of tube models.
#   make            build build/3dgen and build/lib3dgen.a
#   make test       build and run every test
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
CORE_SRC := $(wildcard src/common/*.c) $(wildcard src/maths/*.c) $(wildcard src/render/*.c) $(wildcard src/model/*.c) $(wildcard src/scene/*.c)
IMAGE_SRC := $(wildcard src/io/*.c)
# Other programs' centreline files (VTK legacy and XML): zlib, outside the core.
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

.PHONY: bench lod-sweep all test test-programs asan tsan memcheck check-determinism check-thesis check-layers clean check-core data golden-matrix run docs-images fuzz fuzz-smoke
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

# The viewer under SDL's dummy video driver: links the SDL front end.
$(BUILD)/tests/test_sdl: $(BUILD)/tests/test_sdl.o $(BUILD)/tests/support.o $(BUILD)/src/viewer/app.o $(LIBVIEW) $(LIBIMG) $(LIB)
	$(CC) $(CFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(SDL_LIBS) $(PNG_LIBS) -lm -lpthread $(LDFLAGS)

# Every test runs from the top folder, so data/ and tests/ paths are relative.
test: check-core test-programs
	@$(MAKE) --no-print-directory golden-matrix
	BIN=$(BIN) bash tests/viewer_xvfb.sh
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
# includes the fast folder, and no circle of files calling each other (from
# the objects' symbols). Not yet in .ci/run: the renderer still has one.
check-layers: $(LIB)
	python3 tests/check_layers.py $(BUILD)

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
	for f in tests/bad/*.txt tests/bad/*.bin tests/bad-vtk/*.vtk tests/bad-vtk/*.vtp; do \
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
OSMESA := $(shell $(PKG) --exists osmesa 2>/dev/null && echo yes)
$(BUILD)/osmesa-peer: bench/osmesa_peer.c $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) $(shell $(PKG) --cflags osmesa) -o $@ $^ $(shell $(PKG) --libs osmesa) -lm -lpthread $(LDFLAGS)
# The level of detail's accuracy over many inside views (about a minute).
$(BUILD)/lod-sweep: bench/lod_sweep.c $(LIBIMG) $(LIB)
	$(CC) $(STRICT) $(CFLAGS) -o $@ $^ -lm -lpthread $(LDFLAGS)
lod-sweep: $(BUILD)/lod-sweep
	@for m in data/digestive.txt data/digestive-3d.txt data/model2.txt data/model3.txt; do ./$(BUILD)/lod-sweep $$m $(SWEEP_ARGS) || exit 1; done
bench: $(BUILD)/bench $(BUILD)/3dgen $(if $(OSMESA),$(BUILD)/osmesa-peer)
	./$(BUILD)/bench $(BENCH_ARGS)
	BIN=$(BUILD)/3dgen sh bench/fly.sh
ifeq ($(OSMESA),yes)
	./$(BUILD)/osmesa-peer data/digestive.txt 50 right full
	./$(BUILD)/osmesa-peer data/digestive.txt 50 right
	./$(BUILD)/osmesa-peer data/digestive.txt 50 middle full
else
	@echo "peer comparison: OSMesa not installed (Debian: apt-get install libosmesa6-dev); skipped"
endif

# Fuzzing (libFuzzer, clang): make fuzz builds build-fuzz/fuzz_*;
# make fuzz-smoke runs each for FUZZ_SECONDS on its seed corpus.
FUZZ_TARGETS := parse model raster vtk_legacy vtk_xml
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
	@! grep -n '#include <' $(CORE_SRC) src/render/*.h include/3dgen/*.h | \
	  grep -v -E '<(stddef|stdint|stdlib|string|math|float|stdio|limits|errno|stdarg|ctype|stdatomic)\.h>' | \
	  grep -v -E '^src/render/vertex_wide\.c:[0-9]+:#include <immintrin\.h>$$' \
	  || (echo "core includes a non-standard header"; exit 1)

clean:
	rm -rf build build-*

-include $(CORE_OBJ:.o=.d) $(IMAGE_OBJ:.o=.d) $(FORMAT_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(VIEW_OBJ:.o=.d) $(TESTS:%=%.d) $(BUILD)/tests/support.d
.SECONDARY:
