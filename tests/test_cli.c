#define _POSIX_C_SOURCE 200809L /* popen, WEXITSTATUS */
/* The 3dgen command end to end: bad input and bad usage (exact messages,
 * exit codes, no output created or overwritten), fly, export, info. */
#include "support.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "3dgen/image.h"
#include "3dgen/model.h"

#define OUT "build/test-output/cli"

static const char *bin(void)
{
    const char *b = getenv("BIN");
    return b ? b : "build/3dgen";
}

/* Runs `3dgen ARGS`; returns the exit status and the first line of stderr. */
static int run(const char *args, char *first_line, size_t size)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s %s 2>%s/stderr.txt >%s/stdout.txt", bin(), args, OUT, OUT);
    int status = system(cmd);
    char *err = tg_read_text(OUT "/stderr.txt", NULL);
    if (first_line) {
        first_line[0] = 0;
        if (err) {
            char *nl = strchr(err, '\n');
            if (nl) *nl = 0;
            snprintf(first_line, size, "%s", err);
        }
    }
    free(err);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void expect(const char *args, int status, const char *message)
{
    char line[1024];
    int got = run(args, line, sizeof line);
    if (got != status || strcmp(line, message) != 0)
        fail_msg("3dgen %s\n  exit %d, expected %d\n  stderr '%s'\n  expected '%s'", args, got, status, line, message);
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static int count_entries(const char *dir, const char *suffix)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name), k = strlen(suffix);
        n += len >= k && strcmp(e->d_name + len - k, suffix) == 0;
    }
    if (d) closedir(d);
    return n;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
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
    expect("render data/model2.txt --at 0 -o " OUT "/a.png", 2, "3dgen render: --at: expected a row number from 1, found '0' (see 3dgen render --help)");
    expect("render data/model2.txt --stage shiny -o " OUT "/a.png", 2,
           "3dgen render: --stage: expected wireframe, depth, normals, flat, unlit or overdraw, found 'shiny' (see 3dgen render --help)");
    expect("export data/model2.txt -o " OUT "/a.dxf", 2,
           "3dgen export: -o: expected a file name ending in .obj, .ply or .stl, found 'build/test-output/cli/a.dxf' (see 3dgen export --help)");
    expect("frobnicate", 2, "3dgen: unknown command 'frobnicate' (expected view, render, fly, export, info, explain or a model file; see 3dgen --help)");
    assert_int_equal(count_entries(OUT, ".png"), 0);
    assert_int_equal(count_entries(OUT, ".tmp"), 0);
}

static void test_bad_input(void **state)
{
    (void)state;
    expect("render data/model2.txt --at 28 -o " OUT "/a.png", 1,
           "3dgen render: --at: expected a row from 1 to 27 (the camera aims at the next row), found 28");
    expect("render data/model2.txt -o no/such/dir/a.png", 1, "3dgen render: expected an existing directory, found no directory 'no/such/dir'");
    expect("render no-such-model.txt -o " OUT "/a.png", 1, "no-such-model.txt: cannot open: No such file or directory");
    write_text(OUT "/bad.txt", "0 0 0 0.5\n0 1 x 0.5\n");
    expect("render " OUT "/bad.txt -o " OUT "/a.png", 1, OUT "/bad.txt:2:5: expected a number, found 'x'");
    assert_false(exists(OUT "/a.png"));
    assert_int_equal(count_entries(OUT, ".tmp"), 0);
}

static void test_failed_render_keeps_existing_output(void **state)
{
    (void)state;
    const char *precious = "this file must survive a failed render\n";
    write_text(OUT "/keep.png", precious);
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
    assert_int_equal(count_entries(OUT, ".tmp"), 0);
}

static void test_version_help_info(void **state)
{
    (void)state;
    assert_int_equal(run("--version", NULL, 0), 0);
    char *out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_string_equal(out, "3dgen 0.1.0\n");
    free(out);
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

static void assert_same_image(const char *a, const char *b)
{
    tg_image x, y;
    char err[600];
    assert_int_equal(tg_png_read(a, &x, err, sizeof err), 0);
    assert_int_equal(tg_png_read(b, &y, err, sizeof err), 0);
    assert_int_equal(x.width, y.width);
    assert_int_equal(x.height, y.height);
    assert_memory_equal(x.rgba, y.rgba, (size_t)x.width * x.height * 4);
    tg_image_free(&x);
    tg_image_free(&y);
}

static void test_fly_frames(void **state)
{
    (void)state;
    /* Model 3 has 14 rows: the eye goes from row 1 to row 13, 2 frames a row. */
    assert_int_equal(run("fly data/model3.txt -o " OUT "/fly --per-row 2 --size 64x48", NULL, 0), 0);
    assert_int_equal(count_entries(OUT "/fly", ".png"), 12 * 2 + 1);
    assert_true(exists(OUT "/fly/frame-00001.png") && exists(OUT "/fly/frame-00025.png"));
    assert_false(exists(OUT "/fly/frame-00026.png"));
    assert_int_equal(run("render data/model3.txt --at 1 --size 64x48 -o " OUT "/at1.png", NULL, 0), 0);
    assert_same_image(OUT "/fly/frame-00001.png", OUT "/at1.png");
    /* Frame 3 at 2 per row is row 2 exactly. */
    assert_int_equal(run("render data/model3.txt --at 2 --size 64x48 -o " OUT "/at2.png", NULL, 0), 0);
    assert_same_image(OUT "/fly/frame-00003.png", OUT "/at2.png");
    /* A sub-range keeps the numbering; --every thins it. */
    assert_int_equal(run("fly data/model3.txt -o " OUT "/part --per-row 2 --size 64x48 --frames 4:9 --every 2", NULL, 0), 0);
    assert_int_equal(count_entries(OUT "/part", ".png"), 3);
    assert_true(exists(OUT "/part/frame-00004.png") && exists(OUT "/part/frame-00006.png") && exists(OUT "/part/frame-00008.png"));
    assert_same_image(OUT "/part/frame-00006.png", OUT "/fly/frame-00006.png");
    expect("fly data/model3.txt -o " OUT "/part --per-row 2 --frames 20:30", 1, "3dgen fly: --frames 20:30: expected frames from 1 to 25");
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
    assert_int_equal(count_entries(OUT "/blocked", ".tmp"), 0);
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
    size_t n = count_entries(OUT "/fly1", ".png");
    assert_true(n > 10);
    assert_int_equal(count_entries(OUT "/fly3", ".png"), n);
    for (size_t f = 1; f <= n; f++) {
        char a[128], b[128];
        snprintf(a, sizeof a, OUT "/fly1/frame-%05zu.png", f);
        snprintf(b, sizeof b, OUT "/fly3/frame-%05zu.png", f);
        assert_same_image(a, b);
    }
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
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_failed_render_keeps_existing_output),
        cmocka_unit_test(test_version_help_info),
        cmocka_unit_test(test_fly_frames),
        cmocka_unit_test(test_fly_threads_same_frames),
        cmocka_unit_test(test_png_round_trip),
        cmocka_unit_test(test_export_round_trips_through_python),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
