#define _POSIX_C_SOURCE 200809L /* popen, WEXITSTATUS */
/* The 3dgen command end to end: bad input and bad usage (exact messages,
 * exit codes, no output created or overwritten), fly, export, info; and
 * its option table (src/cli/option_table.c), read here directly. */
#include "support.h"

#include <dirent.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "3dgen/image.h"
#include "3dgen/model.h"
#include "cli/option_table.h"

#define OUT "build/test-output/cli"

static const char *bin(void)
{
    const char *b = getenv("BIN");
    return b ? b : "build/3dgen";
}

static int run(const char *args, char *first_line, size_t size) { return tg_run_3dgen(OUT, args, first_line, size); }
static void expect(const char *args, int status, const char *message) { tg_expect_3dgen(OUT, args, status, message); }

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static int setup(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT " && mkdir -p " OUT "/fly " OUT "/part"), 0);
    return 0;
}

static void test_bad_usage(void **state)
{
    (void)state;
    expect("render data/model2.txt --bogus -o " OUT "/a.png", 2, "3dgen render: unknown option '--bogus' (see 3dgen render --help)");
    expect("render data/model2.txt -o", 2, "3dgen render: -o: expected a value, found the end of the command (see 3dgen render --help)");
    expect("render data/model2.txt", 2, "3dgen render: expected -o OUT.png, found no output (see 3dgen render --help)");
    expect("render -o " OUT "/a.png", 2, "3dgen render: expected a model file, found none (see 3dgen render --help)");
    expect("render data/model2.txt --size 0x5 -o " OUT "/a.png", 2,
           "3dgen render: --size: expected WIDTHxHEIGHT from 1x1 to 16384x16384, found '0x5' (see 3dgen render --help)");
    expect("render data/model2.txt --size 20000x20000 -o " OUT "/a.png", 2,
           "3dgen render: --size: expected WIDTHxHEIGHT from 1x1 to 16384x16384, found '20000x20000' (see 3dgen render --help)");
    expect("render data/model2.txt -o " OUT "/a.jpg", 2,
           "3dgen render: -o: expected a file name ending in .png, found 'build/test-output/cli/a.jpg' (see 3dgen render --help)");
    expect("render data/model2.txt --view up -o " OUT "/a.png", 2,
           "3dgen render: --view: expected front, back, left or right, found 'up' (see 3dgen render --help)");
    expect("render data/model2.txt --at one -o " OUT "/a.png", 2,
           "3dgen render: --at: expected a row number such as 4 or 4.5, found 'one' (see 3dgen render --help)");
    expect("render data/model2.txt --stage shiny -o " OUT "/a.png", 2,
           "3dgen render: --stage: expected wireframe, depth, normals, flat, unlit, overdraw or facing, found 'shiny' (see 3dgen render --help)");
    expect("render data/model2.txt --pipeline slow -o " OUT "/a.png", 2,
           "3dgen render: --pipeline: expected reference or fast, found 'slow' (see 3dgen render --help)");
    expect("fly data/model2.txt --pipeline -o " OUT "/fly", 2,
           "3dgen fly: --pipeline: expected reference or fast, found '-o' (see 3dgen fly --help)");
    expect("info data/model2.txt --pipeline fast", 2, "3dgen info: unknown option '--pipeline' (see 3dgen info --help)");
    expect("export data/model2.txt --caps closed -o " OUT "/a.ply", 2,
           "3dgen export: --caps: expected off, on, flat or round, found 'closed' (see 3dgen export --help)");
    expect("info data/model2.txt --caps", 2, "3dgen info: --caps: expected a value, found the end of the command (see 3dgen info --help)");
    expect("export data/model2.txt -o " OUT "/a.dxf", 2,
           "3dgen export: -o: expected a file name ending in .obj, .ply or .stl, found 'build/test-output/cli/a.dxf' (see 3dgen export --help)");
    expect("frobnicate", 2, "3dgen: unknown command 'frobnicate' (expected view, render, fly, export, info, explain or a model file; see 3dgen --help)");
    assert_int_equal(tg_count_entries(OUT, ".png"), 0);
    assert_int_equal(tg_count_entries(OUT, ".tmp"), 0);
}

/* --resample and the facing stage: the values taken, the options they
 * cannot go with, and what info says of the rings. */
static void test_resample_and_facing_options(void **state)
{
    (void)state;
    expect("render data/vmtk-like.vtp --resample maybe -o " OUT "/a.png", 2,
           "3dgen render: --resample: expected on or off, found 'maybe' (see 3dgen render --help)");
    expect("render data/vmtk-like.vtp --preset seed --resample on -o " OUT "/a.png", 2,
           "3dgen render: --resample on and --preset seed: expected one of them (the seed geometry's rings are the rows as given), "
           "found both (see 3dgen render --help)");
    expect("info data/vmtk-like.vtp --geometry seed --resample on", 2,
           "3dgen info: --resample on and --geometry seed: expected one of them (the seed geometry's rings are the rows as given), "
           "found both (see 3dgen info --help)");
    expect("info data/model2.txt --resample on", 1,
           "data/model2.txt: --resample on: expected a file without an angle column, or --geometry auto, found one with an angle "
           "column (the seed geometry's rings are the rows as given)");
    expect("render data/model2.txt --stage facing --background 1,1,1 -o " OUT "/a.png", 2,
           "3dgen render: --background and --stage facing: expected one of them (the facing stage has a fixed background), found both "
           "(see 3dgen render --help)");
    assert_int_equal(tg_count_entries(OUT, ".png"), 0);
    /* data/vmtk-like.vtp: 1386 rows once the second line's copy of the
     * trunk is dropped; as given, the joined junction takes the rows near it. */
    static const char *const infos[][2] = {
        {"info data/vmtk-like.vtp", "rings:        89 (the rows resampled)\n"},
        {"info data/vmtk-like.vtp --resample off", "rings:        814\n"},
        {"info data/vmtk-like.vtp --preset seed", "rings:        1386\n"},
        {"info data/model2.txt --geometry auto --resample on", "rings:        28 (the rows resampled)\n"},
        {"info data/model2.txt", "rings:        28\n"},
    };
    for (int i = 0; i < 5; i++) {
        assert_int_equal(run(infos[i][0], NULL, 0), 0);
        char *out = tg_read_text(OUT "/stdout.txt", NULL);
        assert_non_null(out);
        if (!strstr(out, infos[i][1])) fail_msg("3dgen %s: expected '%s' in\n%s", infos[i][0], infos[i][1], out);
        free(out);
    }
}

static void test_bad_input(void **state)
{
    (void)state;
    expect("render data/model2.txt --at 28 -o " OUT "/a.png", 1,
           "3dgen render: --at: expected a row from 1 to 27 (the camera aims at the next row), found 28");
    expect("render data/model2.txt -o no/such/dir/a.png", 1, "3dgen render: expected an existing directory, found no directory 'no/such/dir'");
    expect("render no-such-model.txt -o " OUT "/a.png", 1, "no-such-model.txt: cannot open: No such file or directory");
    tg_write_text(OUT "/bad.txt", "0 0 0 0.5\n0 1 x 0.5\n");
    expect("render " OUT "/bad.txt -o " OUT "/a.png", 1, OUT "/bad.txt:2:5: expected a number, found 'x'");
    assert_false(exists(OUT "/a.png"));
    assert_int_equal(tg_count_entries(OUT, ".tmp"), 0);
}

static void test_failed_render_keeps_existing_output(void **state)
{
    (void)state;
    const char *precious = "this file must survive a failed render\n";
    tg_write_text(OUT "/keep.png", precious);
    assert_int_equal(run("render " OUT "/bad.txt -o " OUT "/keep.png", NULL, 0), 1);
    assert_int_equal(run("render data/model2.txt --at 99 -o " OUT "/keep.png", NULL, 0), 1);
    assert_int_equal(run("render data/model2.txt --size 0x0 -o " OUT "/keep.png", NULL, 0), 2);
    char *now = tg_read_text(OUT "/keep.png", NULL);
    assert_string_equal(now, precious);
    free(now);
    /* A good render replaces it whole. */
    assert_int_equal(run("render data/model2.txt --size 40x30 -o " OUT "/keep.png", NULL, 0), 0);
    tg_image img;
    char err[600];
    assert_int_equal(tg_png_read(OUT "/keep.png", &img, err, sizeof err), 0);
    assert_int_equal(img.width, 40);
    assert_int_equal(img.height, 30);
    tg_image_free(&img);
    assert_int_equal(tg_count_entries(OUT, ".tmp"), 0);
}

static void test_version_help_info(void **state)
{
    (void)state;
    assert_int_equal(run("--version", NULL, 0), 0);
    char *out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_string_equal(out, "3dgen 0.9.0\n");
    free(out);
    /* The run-time version is the headers' and is made of their numbers. */
    char numbers[32];
    snprintf(numbers, sizeof numbers, "%d.%d.%d", TG_VERSION_MAJOR, TG_VERSION_MINOR, TG_VERSION_PATCH);
    assert_string_equal(tg_version(), numbers);
    assert_string_equal(TG_VERSION_STRING, numbers);
    const char *cmds[] = {"render --help", "fly --help", "export --help", "info --help", "--help"};
    for (int i = 0; i < 5; i++) {
        assert_int_equal(run(cmds[i], NULL, 0), 0);
        out = tg_read_text(OUT "/stdout.txt", NULL);
        assert_non_null(strstr(out, "usage: 3dgen"));
        free(out);
    }
    assert_int_equal(run("info data/model2.txt", NULL, 0), 0);
    out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(out, "rows:         28\n"));
    assert_non_null(strstr(out, "paths:        1\n"));
    assert_non_null(strstr(out, "geometry:     seed\n"));
    assert_non_null(strstr(out, "mesh:         10132 vertices, 19466 triangles"));
    free(out);
}

static void test_fly_frames(void **state)
{
    (void)state;
    /* Model 3 has 14 rows: the eye goes from row 1 to row 13, 2 frames a row. */
    assert_int_equal(run("fly data/model3.txt -o " OUT "/fly --per-row 2 --size 64x48", NULL, 0), 0);
    assert_int_equal(tg_count_entries(OUT "/fly", ".png"), 12 * 2 + 1);
    assert_true(exists(OUT "/fly/frame-00001.png") && exists(OUT "/fly/frame-00025.png"));
    assert_false(exists(OUT "/fly/frame-00026.png"));
    assert_int_equal(run("render data/model3.txt --at 1 --size 64x48 -o " OUT "/at1.png", NULL, 0), 0);
    tg_assert_same_image(OUT "/fly/frame-00001.png", OUT "/at1.png");
    /* Frame 3 at 2 per row is row 2 exactly. */
    assert_int_equal(run("render data/model3.txt --at 2 --size 64x48 -o " OUT "/at2.png", NULL, 0), 0);
    tg_assert_same_image(OUT "/fly/frame-00003.png", OUT "/at2.png");
    /* A sub-range keeps the numbering; --every thins it. */
    assert_int_equal(run("fly data/model3.txt -o " OUT "/part --per-row 2 --size 64x48 --frames 4:9 --every 2", NULL, 0), 0);
    assert_int_equal(tg_count_entries(OUT "/part", ".png"), 3);
    assert_true(exists(OUT "/part/frame-00004.png") && exists(OUT "/part/frame-00006.png") && exists(OUT "/part/frame-00008.png"));
    tg_assert_same_image(OUT "/part/frame-00006.png", OUT "/fly/frame-00006.png");
    expect("fly data/model3.txt -o " OUT "/part --per-row 2 --frames 20:30", 1, "3dgen fly: --frames: expected frames from 1 to 25, found 20:30");
    /* A frame that cannot be written stops the flythrough with its message
     * and a failing status: on one thread, right there. */
    assert_int_equal(system("rm -rf " OUT "/blocked && mkdir -p " OUT "/blocked/frame-00003.png"), 0);
    assert_int_equal(run("fly data/model3.txt -o " OUT "/blocked --per-row 2 --size 64x48 --threads 1", NULL, 0), 1);
    char *err = tg_read_text(OUT "/stderr.txt", NULL);
    assert_non_null(err);
    assert_non_null(strstr(err, "\n3dgen fly: cannot write " OUT "/blocked/frame-00003.png: is a directory\n"));
    free(err);
    assert_true(exists(OUT "/blocked/frame-00001.png") && exists(OUT "/blocked/frame-00002.png"));
    assert_false(exists(OUT "/blocked/frame-00005.png"));
    /* With frame workers the frames already started are finished, and the
     * same failure is reported. */
    assert_int_equal(system("rm -rf " OUT "/blocked && mkdir -p " OUT "/blocked/frame-00003.png"), 0);
    assert_int_equal(run("fly data/model3.txt -o " OUT "/blocked --per-row 2 --size 64x48 --threads 3", NULL, 0), 1);
    err = tg_read_text(OUT "/stderr.txt", NULL);
    assert_non_null(err);
    assert_non_null(strstr(err, "\n3dgen fly: cannot write " OUT "/blocked/frame-00003.png: is a directory\n"));
    free(err);
    assert_int_equal(tg_count_entries(OUT "/blocked", ".tmp"), 0);
}

/* An opaque image is written as RGB, any other as RGBA; both decode to the
 * very pixels written. */
static void check_round_trip(const char *path, const uint8_t *rgba, int w, int h, int color_type)
{
    char err[600];
    assert_int_equal(tg_png_write(path, rgba, w, h, 1, err, sizeof err), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    uint8_t head[26];
    assert_int_equal(fread(head, 1, sizeof head, f), sizeof head);
    fclose(f);
    assert_int_equal(head[25], color_type);  /* IHDR: 2 RGB, 6 RGBA */
    tg_image back;
    assert_int_equal(tg_png_read(path, &back, err, sizeof err), 0);
    assert_int_equal(back.width, w);
    assert_int_equal(back.height, h);
    assert_memory_equal(back.rgba, rgba, (size_t)w * (size_t)h * 4);
    tg_image_free(&back);
}

static void test_png_round_trip(void **state)
{
    (void)state;
    enum { W = 7, H = 5 };
    uint8_t rgba[W * H * 4];
    for (int i = 0; i < W * H * 4; i++) rgba[i] = (uint8_t)(i % 4 == 3 ? 255 : i * 37);
    check_round_trip(OUT "/opaque.png", rgba, W, H, 2);
    rgba[4 * 12 + 3] = 128;  /* one translucent pixel keeps the alpha channel */
    check_round_trip(OUT "/translucent.png", rgba, W, H, 6);
}

/* Frames are drawn by as many workers as --threads asks for, in any order:
 * every frame is the same as on one thread. */
static void test_fly_threads_same_frames(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT "/fly1 " OUT "/fly3 && mkdir -p " OUT "/fly1 " OUT "/fly3"), 0);
    assert_int_equal(run("fly data/model2.txt -o " OUT "/fly1 --per-row 3 --size 80x60 --threads 1", NULL, 0), 0);
    assert_int_equal(run("fly data/model2.txt -o " OUT "/fly3 --per-row 3 --size 80x60 --threads 3", NULL, 0), 0);
    size_t n = tg_count_entries(OUT "/fly1", ".png");
    assert_true(n > 10);
    assert_int_equal(tg_count_entries(OUT "/fly3", ".png"), n);
    for (size_t f = 1; f <= n; f++) {
        char a[128], b[128];
        snprintf(a, sizeof a, OUT "/fly1/frame-%05zu.png", f);
        snprintf(b, sizeof b, OUT "/fly3/frame-%05zu.png", f);
        tg_assert_same_image(a, b);
    }
}

/* Files with the same bytes (the reports of explain). */
static void assert_same_text(const char *a, const char *b)
{
    char *ta = tg_read_text(a, NULL), *tb = tg_read_text(b, NULL);
    assert_non_null(ta);
    assert_non_null(tb);
    assert_true(strlen(ta) > 1000);
    assert_string_equal(ta, tb);
    free(ta);
    free(tb);
}

/* --pipeline reference draws one triangle at a time through the stage
 * files: the same image from render and fly, and the same fragment
 * records in explain, as the default fast path. */
static void test_reference_pipeline_from_the_commands(void **state)
{
    (void)state;
    assert_int_equal(run("render data/model3.txt --view right -o " OUT "/fast.png", NULL, 0), 0);
    assert_int_equal(run("render data/model3.txt --view right --pipeline reference -o " OUT "/reference.png", NULL, 0), 0);
    assert_int_equal(run("render data/model3.txt --view right --pipeline fast -o " OUT "/fast-named.png", NULL, 0), 0);
    tg_assert_same_image(OUT "/fast.png", OUT "/reference.png");
    tg_assert_same_image(OUT "/fast.png", OUT "/fast-named.png");
    assert_int_equal(system("rm -rf " OUT "/flyf " OUT "/flyr && mkdir -p " OUT "/flyf " OUT "/flyr"), 0);
    assert_int_equal(run("fly data/model2.txt -o " OUT "/flyr --frames 5:5 --size 80x60 --pipeline reference", NULL, 0), 0);
    assert_int_equal(run("fly data/model2.txt -o " OUT "/flyf --frames 5:5 --size 80x60", NULL, 0), 0);
    tg_assert_same_image(OUT "/flyf/frame-00005.png", OUT "/flyr/frame-00005.png");
    const char *pixels = " --at 4 --pixel 250,250 --pixel 10,10 --pixel 100,400";
    char args[256];
    snprintf(args, sizeof args, "explain data/model2.txt%s", pixels);
    assert_int_equal(run(args, NULL, 0), 0);
    assert_int_equal(rename(OUT "/stdout.txt", OUT "/explain-fast.txt"), 0);
    snprintf(args, sizeof args, "explain data/model2.txt%s --pipeline reference", pixels);
    assert_int_equal(run(args, NULL, 0), 0);
    assert_same_text(OUT "/explain-fast.txt", OUT "/stdout.txt");
}

static void check_export(const char *ext, size_t vertices, size_t triangles, const tg_tube *t)
{
    char args[256], cmd[512], line[1024], expect_line[1024];
    snprintf(args, sizeof args, "export data/model2.txt -o " OUT "/mesh.%s", ext);
    assert_int_equal(run(args, NULL, 0), 0);
    snprintf(cmd, sizeof cmd, "python3 tests/read_mesh.py " OUT "/mesh.%s", ext);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    assert_non_null(fgets(line, sizeof line, p));
    assert_int_equal(pclose(p), 0);
    const float *v0 = t->positions, *vl = t->positions + 3 * (t->vertex_count - 1);
    const uint32_t *f0 = t->indices;
    int stl = !strcmp(ext, "stl");
    if (stl) vl = t->positions + 3 * t->indices[3 * t->triangle_count - 1];
    int n = snprintf(expect_line, sizeof expect_line, "vertices %zu triangles %zu v0 %.5f %.5f %.5f vlast %.5f %.5f %.5f face0 %u %u %u",
                     vertices, triangles, v0[0], v0[1], v0[2], vl[0], vl[1], vl[2], stl ? 0 : f0[0], stl ? 1 : f0[1], stl ? 2 : f0[2]);
    if (!strcmp(ext, "ply"))
        snprintf(expect_line + n, sizeof expect_line - (size_t)n, " rgb0 %u %u %u", tg_unit_to_byte(t->colors[0]),
                 tg_unit_to_byte(t->colors[1]), tg_unit_to_byte(t->colors[2]));
    strcat(expect_line, "\n");
    assert_string_equal(line, expect_line);
}

/* Issue 21: every numeric option reads numbers as model files do (decimal
 * only); a value outside what the file holds is exit 1 whichever side it
 * is on; options that would be ignored are refused. */
static void test_options_read_numbers_as_files_do(void **state)
{
    (void)state;
    remove(OUT "/a.png");
    expect("render data/model2.txt --at 0x10 -o " OUT "/a.png", 2,
           "3dgen render: --at: expected a row number such as 4 or 4.5, found '0x10' (see 3dgen render --help)");
    expect("explain data/model2.txt --pixel 0x10,0x10", 2,
           "3dgen explain: --pixel: expected X,Y in whole pixels from the top-left corner, found '0x10,0x10' (see 3dgen explain --help)");
    expect("render data/model2.txt --sides 0x10 -o " OUT "/a.png", 2,
           "3dgen render: --sides: expected a whole number from 3 to 3600, found '0x10' (see 3dgen render --help)");
    expect("render data/model2.txt --threads ' 2' -o " OUT "/a.png", 2,
           "3dgen render: --threads: expected a count from 1 to 64, found ' 2' (see 3dgen render --help)");
    expect("render data/model2.txt --zoom inf -o " OUT "/a.png", 2,
           "3dgen render: --zoom: expected a factor from 0.001 to 1000, found 'inf' (see 3dgen render --help)");
    expect("render data/model2.txt --rotate 0x1p3,0,0 -o " OUT "/a.png", 2,
           "3dgen render: --rotate: expected AX,AY,AZ in degrees, found '0x1p3,0,0' (see 3dgen render --help)");
    expect("render data/model2.txt --sides 24.5 -o " OUT "/a.png", 2,
           "3dgen render: --sides: expected a whole number from 3 to 3600, found '24.5' (see 3dgen render --help)");
    expect("fly data/model2.txt -o " OUT " --per-row 0x4", 2,
           "3dgen fly: --per-row: expected frames per row from 1 to 1000, found '0x4' (see 3dgen fly --help)");
    /* A byte that is not UTF-8 is shown escaped, not sent to the terminal. */
    expect("render data/model2.txt --zoom '\xff' -o " OUT "/a.png", 2,
           "3dgen render: --zoom: expected a factor from 0.001 to 1000, found '\\xff' (see 3dgen render --help)");
    expect("render 'bad\xffname.txt' -o " OUT "/a.png", 1, "bad\\xffname.txt: cannot open: No such file or directory");
    expect("render data/model2.txt --pipeline '\xff' -o " OUT "/a.png", 2,
           "3dgen render: --pipeline: expected reference or fast, found '\\xff' (see 3dgen render --help)");
    expect("render data/model2.txt --max-memory '\xff' -o " OUT "/a.png", 2,
           "3dgen render: --max-memory: expected a size such as 512M or 8G, of at least 1M, found '\\xff' (see 3dgen render --help)");
    /* Decimal numbers in any form a file may hold are fine. */
    assert_int_equal(run("render data/model2.txt --at 4.50 --zoom +1.5e0 --sides 24.0 --size 40x30 -o " OUT "/decimal.png", NULL, 0), 0);
    /* Row 0 and row 28 of a 28-row file: the same exit status and message. */
    const char *range = "3dgen render: --at: expected a row from 1 to 27 (the camera aims at the next row), found ";
    char message[256];
    const char *rows[] = {"0", "28", "-2", "0.5", "27.5"};
    for (int i = 0; i < 5; i++) {
        char args[256];
        snprintf(args, sizeof args, "render data/model2.txt --at %s -o " OUT "/a.png", rows[i]);
        snprintf(message, sizeof message, "%s%s", range, rows[i]);
        expect(args, 1, message);
    }
    expect("fly data/model2.txt -o " OUT " --path 0", 1, "3dgen fly: --path: expected a path from 1 to 1, found 0");
    expect("fly data/model2.txt -o " OUT " --path 2", 1, "3dgen fly: --path: expected a path from 1 to 1, found 2");
    expect("fly data/model3.txt -o " OUT " --per-row 2 --frames 0:3", 1, "3dgen fly: --frames: expected frames from 1 to 25, found 0:3");
    expect("fly data/model3.txt -o " OUT " --frames 5:3", 2,
           "3dgen fly: --frames: expected A:B, whole frame numbers with A <= B, found '5:3' (see 3dgen fly --help)");
    /* The camera's coordinates have the file's limit, and say it. */
    expect("render data/model2.txt --eye 1e8,0,0 --aim 0,0,0 -o " OUT "/a.png", 2,
           "3dgen render: --eye: expected X,Y,Z each from -1e7 to 1e7, found '1e8,0,0' (see 3dgen render --help)");
    expect("render data/model2.txt --eye 0,0,0 --aim 0,-1.5e7,0 -o " OUT "/a.png", 2,
           "3dgen render: --aim: expected X,Y,Z each from -1e7 to 1e7, found '0,-1.5e7,0' (see 3dgen render --help)");
    /* Options that would be ignored are refused. */
    expect("render data/model2.txt --up 0,0,1 -o " OUT "/a.png", 2,
           "3dgen render: --up X,Y,Z: expected it with --eye and --aim (x, y or z name the up axis of any view), found no --eye "
           "(see 3dgen render --help)");
    expect("render data/model2.txt --at 4 --up 0,0,1 -o " OUT "/a.png", 2,
           "3dgen render: --up X,Y,Z: expected it with --eye and --aim (x, y or z name the up axis of any view), found no --eye "
           "(see 3dgen render --help)");
    expect("render data/model2.txt --stage depth --background 1,1,1 -o " OUT "/a.png", 2,
           "3dgen render: --background and --stage depth: expected one of them (the depth stage has a fixed background), "
           "found both (see 3dgen render --help)");
    expect("fly data/model2.txt -o " OUT " --stage wireframe --background 1,1,1", 2,
           "3dgen fly: --background and --stage wireframe: expected one of them (the wireframe stage has a fixed background), "
           "found both (see 3dgen fly --help)");
    expect("explain data/model2.txt --pixel 1,1 --background 0,0,1 --stage overdraw", 2,
           "3dgen explain: --background and --stage overdraw: expected one of them (the overdraw stage has a fixed background), "
           "found both (see 3dgen explain --help)");
    assert_false(exists(OUT "/a.png"));
    assert_int_equal(tg_count_entries(OUT, ".tmp"), 0);
}

static uint32_t pixel_at(const char *path, int x, int y)
{
    tg_image img;
    char err[600];
    assert_int_equal(tg_png_read(path, &img, err, sizeof err), 0);
    const uint8_t *p = img.rgba + 4 * ((size_t)y * img.width + x);
    uint32_t rgb = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
    tg_image_free(&img);
    return rgb;
}

/* --background paints the layout window too (by render and by fly); the
 * stages that keep their own background's colour are refused above. */
static void test_background_applies_to_layouts(void **state)
{
    (void)state;
    assert_int_equal(run("render data/model2.txt --layout -o " OUT "/layout.png", NULL, 0), 0);
    assert_int_equal(run("render data/model2.txt --layout --background 0,0,0 -o " OUT "/layout-black.png", NULL, 0), 0);
    tg_assert_same_image(OUT "/layout.png", OUT "/layout-black.png");  /* black is still the default */
    assert_int_equal(pixel_at(OUT "/layout.png", 0, 0), 0x000000);
    assert_int_equal(run("render data/model2.txt --layout --background 0,1,0 -o " OUT "/layout-green.png", NULL, 0), 0);
    assert_int_equal(pixel_at(OUT "/layout-green.png", 0, 0), 0x00ff00);
    assert_int_equal(system("rm -rf " OUT "/fly-layout && mkdir " OUT "/fly-layout"), 0);
    assert_int_equal(run("fly data/model2.txt --layout --background 0,0,1 --frames 1:1 -o " OUT "/fly-layout", NULL, 0), 0);
    assert_int_equal(pixel_at(OUT "/fly-layout/frame-00001.png", 0, 0), 0x0000ff);
    /* A stage that draws on the background takes it. */
    assert_int_equal(run("render data/model2.txt --view right --stage flat --background 0,1,0 -o " OUT "/flat.png", NULL, 0), 0);
    assert_int_equal(pixel_at(OUT "/flat.png", 0, 0), 0x00ff00);
}

/* "-" reads the model from standard input (messages name it <stdin>); "--"
 * ends the options, so a file may be called -x.txt. */
static void test_standard_input_and_end_of_options(void **state)
{
    (void)state;
    remove(OUT "/a.png");
    remove(OUT "/a.ply");
    assert_int_equal(run("info - < data/model2.txt", NULL, 0), 0);
    char *out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(out, "file:         <stdin>\n"));
    assert_non_null(strstr(out, "rows:         28\n"));
    free(out);
    assert_int_equal(run("render - --size 64x48 -o " OUT "/stdin.png < data/model3.txt", NULL, 0), 0);
    assert_int_equal(run("render data/model3.txt --size 64x48 -o " OUT "/file.png", NULL, 0), 0);
    tg_assert_same_image(OUT "/stdin.png", OUT "/file.png");
    tg_write_text(OUT "/bad-stdin.txt", "0 0 0 0.5\n0 1 zz 0.5\n");
    expect("render - -o " OUT "/a.png < " OUT "/bad-stdin.txt", 1, "<stdin>:2:5: expected a number, found 'zz'");
    expect("info - < /dev/null", 1, "<stdin>:1:1: expected centreline rows, found an empty file");
    expect("export - -o " OUT "/a.ply < /dev/null", 1, "<stdin>:1:1: expected centreline rows, found an empty file");
    expect("explain - --pixel 1,1 < /dev/null", 1, "<stdin>:1:1: expected centreline rows, found an empty file");
    expect("fly - -o " OUT " < /dev/null", 1, "<stdin>:1:1: expected centreline rows, found an empty file");
    assert_false(exists(OUT "/a.png") || exists(OUT "/a.ply"));
    /* A model named -x.txt, after --. */
    char top[4096], cmd[8192];
    if (bin()[0] == '/') snprintf(top, sizeof top, "%s", bin());
    else {
        char cwd[2048];
        assert_non_null(getcwd(cwd, sizeof cwd));
        snprintf(top, sizeof top, "%s/%s", cwd, bin());
    }
    tg_write_text(OUT "/-x.txt", "0 0 0 0.5\n0 1 0 0.5\n0 2 1 0.5\n");
    snprintf(cmd, sizeof cmd, "cd " OUT " && '%s' info -- -x.txt > stdout.txt 2> stderr.txt", top);
    int status = system(cmd);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(out, "file:         -x.txt\n"));
    assert_non_null(strstr(out, "rows:         3\n"));
    free(out);
    snprintf(cmd, sizeof cmd, "cd " OUT " && '%s' info -x.txt > stdout.txt 2> stderr.txt", top);
    status = system(cmd);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 2);  /* without --, an option */
    expect("render -- " OUT "/-x.txt --size 8x8 -o " OUT "/a.png", 2,
           "3dgen render: expected one model file, found a second: '--size' (see 3dgen render --help)");
}

/* A 9-column row may give a "major" radius smaller than its "minor": info
 * still says the smallest radius first. */
static void test_info_radii_in_order(void **state)
{
    (void)state;
    tg_write_text(OUT "/ellipse.txt", "0 0 0 0 0.3 0.6 1 1 1\n0 1 0 0 0.35 0.5 1 1 1\n");
    assert_int_equal(run("info " OUT "/ellipse.txt", NULL, 0), 0);
    char *out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(out, "radius:       0.3 to 0.6\n"));
    free(out);
}

/* Whether help names `option` as a whole word (not --sides in --sides-max). */
static int names_option(const char *help, const char *option)
{
    size_t n = strlen(option);
    for (const char *hit = strstr(help, option); hit; hit = strstr(hit + n, option))
        if ((hit == help || hit[-1] == ' ') && !((hit[n] >= 'a' && hit[n] <= 'z') || hit[n] == '-')) return 1;
    return 0;
}

/* Every option the table gives a command is named in its --help, and every
 * other one is unknown to it (--help after it: no command starts work). */
static void test_help_lists_every_option(void **state)
{
    (void)state;
    size_t commands, options;
    const cli_command *command = cli_commands_table(&commands);
    const cli_option *option = cli_options_table(&options);
    assert_int_equal(commands, 6);
    for (size_t c = 0; c < commands; c++) {
        char args[256], message[256];
        snprintf(args, sizeof args, "%s --help", command[c].name);
        assert_int_equal(run(args, NULL, 0), 0);
        char *help = tg_read_text(OUT "/stdout.txt", NULL);
        assert_non_null(help);
        assert_non_null(strstr(help, command[c].usage));
        int taken = 0;
        for (size_t i = 0; i < options; i++) {
            if (option[i].commands & command[c].bit) {
                if (!names_option(help, option[i].name)) fail_msg("3dgen %s --help does not list %s", command[c].name, option[i].name);
                if (option[i].alias && !names_option(help, option[i].alias))
                    fail_msg("3dgen %s --help does not list %s", command[c].name, option[i].alias);
                taken++;
                continue;
            }
            snprintf(args, sizeof args, "%s %s%s --help", command[c].name, option[i].name, option[i].reading == CLI_FLAG ? "" : " 1");
            snprintf(message, sizeof message, "3dgen %s: unknown option '%s' (see 3dgen %s --help)", command[c].name, option[i].name,
                     command[c].name);
            expect(args, 2, message);
        }
        assert_true(taken >= 10);
        free(help);
    }
}

/* The table itself: each option has one name, a way to be stored, a help
 * line and at least one command, and its reading has what it needs. */
static void test_option_table_is_whole(void **state)
{
    (void)state;
    size_t count;
    const cli_option *option = cli_options_table(&count);
    assert_true(count >= 30);
    for (size_t i = 0; i < count; i++) {
        const cli_option *o = &option[i];
        assert_true(!strncmp(o->name, "--", 2));
        assert_ptr_equal(cli_find_option(o->name), o);  /* no other option of that name */
        if (o->alias) assert_ptr_equal(cli_find_option(o->alias), o);
        assert_true(o->store != NULL || o->offset != 0);
        assert_true(o->commands != 0 && (o->commands & ~(unsigned)CLI_EVERY) == 0);
        assert_non_null(o->help);
        assert_true((o->metavar == NULL) == (o->reading == CLI_FLAG));
        if (o->reading == CLI_SWITCH) assert_string_equal(o->metavar, "on|off");
        if (o->reading == CLI_DECIMAL || o->reading == CLI_WHOLE) assert_true(o->lo <= o->hi && o->expected != NULL);
    }
    assert_null(cli_find_option("--bogus"));
    assert_null(cli_find_option("-"));
}

/* Which command takes which option, written out: a change to the table's
 * sets shows here (each command's options in the table's order). */
static void test_commands_take_their_options(void **state)
{
    (void)state;
    static const char *const expected[][2] = {
        {"view", "--route --up --preset --sides --geometry --resample --normals --lod --two-sided --marks --caps --junctions --background --threads --max-memory --pipeline "
                 "--path-column --radius-array --radius --contours --color-by --colormap --range --help"},
        {"render", "--output --route --size --at --look --turn --view --zoom --rotate --eye --aim --up --fov --layout --preset --sides "
                   "--geometry --resample --normals --lod --inner-cull --two-sided --marks --caps --junctions --background --stage --fill-rule "
                   "--threads --max-memory --pipeline --path-column --radius-array --radius --contours --color-by --colormap --range --legend --help"},
        {"fly", "--output --per-row --every --frames --route --path --size --look --zoom --rotate --up --fov --layout --preset --sides "
                "--geometry --resample --normals --lod --inner-cull --two-sided --marks --caps --junctions --background --stage --fill-rule --threads "
                "--max-memory --pipeline --path-column --radius-array --radius --contours --color-by --colormap --range --legend --help"},
        {"export", "--output --preset --sides --geometry --resample --normals --marks --caps --junctions --threads --max-memory --path-column --radius-array --radius --contours --color-by "
                   "--colormap --range --help"},
        {"info", "--preset --sides --geometry --resample --normals --marks --caps --junctions --threads --max-memory --path-column --radius-array --radius --contours --help"},
        {"explain", "--route --pixel --json --size --at --look --turn --view --zoom --rotate --eye --aim --up --fov --preset --sides "
                    "--geometry --resample --normals --lod --two-sided --marks --caps --junctions --background --stage --fill-rule --threads "
                    "--max-memory --pipeline --path-column --radius-array --radius --contours --color-by --colormap --range --help"},
    };
    size_t count;
    const cli_option *option = cli_options_table(&count);
    for (size_t c = 0; c < sizeof expected / sizeof expected[0]; c++) {
        const cli_command *command = cli_find_command(expected[c][0]);
        assert_non_null(command);
        char names[1024] = "";
        for (size_t i = 0; i < count; i++)
            if (option[i].commands & command->bit) {
                size_t used = strlen(names);
                snprintf(names + used, sizeof names - used, "%s%s", used ? " " : "", option[i].name);
            }
        assert_string_equal(names, expected[c][1]);
    }
    assert_null(cli_find_command("frobnicate"));
}

/* cli_parse on `command data/model2.txt ARGS...` (NULL-terminated). */
static cli_options *parsed(const char *command, ...)
{
    static cli_options o;
    char *argv[32] = {"3dgen", (char *)command, "data/model2.txt"};
    int argc = 3;
    va_list ap;
    va_start(ap, command);
    for (char *a; (a = va_arg(ap, char *)) != NULL && argc < 32;) argv[argc++] = a;
    va_end(ap);
    assert_int_equal(cli_parse(&o, command, argc, argv, 2), 0);
    return &o;
}

static void assert_vec(tg_vec3 v, float x, float y, float z)
{
    assert_true(v.x == x && v.y == y && v.z == z);
}

/* Each option stores its own field and no neighbour's: the switches, the
 * camera's points and the words that once shared a branch of the parser. */
static void test_each_option_stores_its_own_field(void **state)
{
    (void)state;
    tg_centreline line;  /* an empty one: the mesh options of no particular file */
    memset(&line, 0, sizeof line);
    cli_options *o = parsed("render", "--lod", "off", NULL);
    assert_true(o->lod == 0 && o->inner_cull == 1 && o->two_sided == -1 && o->marks == -1);
    o = parsed("render", "--inner-cull", "off", NULL);
    assert_true(o->inner_cull == 0 && o->lod == 1);
    o = parsed("render", "--two-sided", "off", NULL);
    assert_true(o->two_sided == 0 && o->marks == -1);
    o = parsed("render", "--marks", "off", "--two-sided", "on", NULL);
    assert_true(o->marks == 0 && o->two_sided == 1);
    o = parsed("render", "--eye", "1,2,3", "--aim", "4,5,6", "--up", "0,0,1", NULL);
    assert_vec(o->eye, 1, 2, 3), assert_vec(o->aim, 4, 5, 6), assert_vec(o->up, 0, 0, 1);
    assert_string_equal(o->eye_text, "1,2,3");
    assert_string_equal(o->aim_text, "4,5,6");
    assert_string_equal(o->up_text, "0,0,1");
    assert_true(o->eye_given && o->aim_given && o->up_given);
    o = parsed("render", "--view", "left", "--look", "back", "--preset", "seed", "--geometry", "auto", "--normals", "seed", NULL);
    assert_true(o->view_given && o->view_kind == TG_VIEW_LEFT && o->look_back == 1);
    assert_true(o->preset == TG_PRESET_SEED && o->geometry == 1 && o->normals == 0);
    o = parsed("render", "--stage", "depth", "--fill-rule", "none", "--pipeline", "reference", NULL);
    assert_true(o->stage == TG_STAGE_DEPTH && o->fill_rule == 0 && o->pipeline == TG_PIPELINE_REFERENCE);
    o = parsed("render", "--stage", "overdraw", "--stage", "final", "--fill-rule", "top-left", "--pipeline", "fast", NULL);
    assert_true(o->stage == TG_STAGE_FINAL && o->fill_rule == 1 && o->pipeline == TG_PIPELINE_FAST);
    o = parsed("render", "--zoom", "2.5", "--fov", "45", "--threads", "3", "--sides", "24", "--at", "4.5", "-o", "a.png", NULL);
    assert_true(o->zoom == 2.5 && o->fovy == 45 && o->threads == 3 && o->sides == 24 && o->at_given && o->at == 4.5);
    assert_string_equal(o->output, "a.png");
    o = parsed("render", "--layout", "--output", "b.png", "--background", "0,0.5,1", "--radius", "0.25", "--radius-array", "R", NULL);
    assert_true(o->layout && o->width == 300 && o->height == 300 && o->radius == 0.25);
    assert_true(o->background_given && o->background.g == 0.5f && o->background.b == 1);
    assert_string_equal(o->output, "b.png");
    assert_string_equal(o->radius_array, "R");
    o = parsed("fly", "-o", "dir", "--per-row", "3", "--every", "2", "--path", "2", "--frames", "4:9", "--max-memory", "512M", NULL);
    assert_true(o->per_row == 3 && o->every == 2 && o->path == 2 && o->frames_given && o->frame_first == 4 && o->frame_last == 9);
    assert_true(o->max_memory_given && o->max_memory == (size_t)512 << 20);
    o = parsed("explain", "--pixel", "3,4", "--json", "--pixel", "5,6", "--size", "64x48", NULL);
    assert_true(o->json && o->pixel_count == 2 && o->pixel[1].x == 5 && o->pixel[1].row == 6 && o->width == 64 && o->height == 48);
    o = parsed("export", "--caps", "on", NULL);
    assert_true(cli_tube_options(o, &line).caps == TG_CAPS_ROUND && o->marks == -1);
    o = parsed("render", "--caps", "flat", "--marks", "off", NULL);
    assert_true(cli_tube_options(o, &line).caps == TG_CAPS_FLAT && o->marks == 0);
    o = parsed("info", "--caps", "round", NULL);
    assert_true(cli_tube_options(o, &line).caps == TG_CAPS_ROUND);
    o = parsed("view", "--caps", "on", "--caps", "off", NULL);
    assert_true(cli_tube_options(o, &line).caps == TG_CAPS_OFF);
    o = parsed("render", NULL);
    assert_true(cli_tube_options(o, &line).caps == TG_CAPS_OFF);
    o = parsed("info", "-h", NULL);
    assert_true(o->help);
}

static void test_export_round_trips_through_python(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/model2.txt", &c, &err), 0);
    tg_tube_options o = tg_tube_defaults(&c);
    tg_tube t;
    assert_int_equal(tg_tube_build(&c, &o, &t, &err), 0);
    check_export("obj", t.vertex_count, t.triangle_count, &t);
    check_export("ply", t.vertex_count, t.triangle_count, &t);
    check_export("stl", 3 * t.triangle_count, t.triangle_count, &t);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_usage),
        cmocka_unit_test(test_resample_and_facing_options),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_failed_render_keeps_existing_output),
        cmocka_unit_test(test_version_help_info),
        cmocka_unit_test(test_fly_frames),
        cmocka_unit_test(test_fly_threads_same_frames),
        cmocka_unit_test(test_reference_pipeline_from_the_commands),
        cmocka_unit_test(test_png_round_trip),
        cmocka_unit_test(test_options_read_numbers_as_files_do),
        cmocka_unit_test(test_background_applies_to_layouts),
        cmocka_unit_test(test_standard_input_and_end_of_options),
        cmocka_unit_test(test_info_radii_in_order),
        cmocka_unit_test(test_help_lists_every_option),
        cmocka_unit_test(test_option_table_is_whole),
        cmocka_unit_test(test_commands_take_their_options),
        cmocka_unit_test(test_each_option_stores_its_own_field),
        cmocka_unit_test(test_export_round_trips_through_python),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
