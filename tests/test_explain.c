#define _POSIX_C_SOURCE 200809L
/* 3dgen explain: on pixels inside and outside the tubes, near triangle
 * edges, covered by clipped triangles and on the background, the reported
 * final colour is the rendered pixel, the barycentric weights sum to one and
 * the reported triangle really covers the pixel; several pixels in one run
 * are reported as alone; the reports never print inf or nan. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "3dgen/image.h"

#define OUT "build/test-output/explain"

static const char *bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

/* The output (stdout and, with " 2>&1" in args, stderr) of the command in
 * a malloc'd string, and its exit status. */
static char *run_status(const char *args, int *status)
{
    size_t size = strlen(bin()) + strlen(args) + 2;
    char *cmd = malloc(size);
    assert_non_null(cmd);
    snprintf(cmd, size, "%s %s", bin(), args);
    FILE *p = popen(cmd, "r");
    free(cmd);
    assert_non_null(p);
    size_t n = 0, capacity = 1 << 16;
    char *buf = malloc(capacity);
    assert_non_null(buf);
    for (size_t got; (got = fread(buf + n, 1, capacity - 1 - n, p)) > 0;) {
        n += got;
        if (n == capacity - 1) {
            buf = realloc(buf, capacity *= 2);
            assert_non_null(buf);
        }
    }
    buf[n] = 0;
    int rc = pclose(p);
    *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    return buf;
}

/* The same for a command that must succeed; the last output stays valid
 * until the next call. */
static char *run(const char *args)
{
    static char *last;
    free(last);
    int status;
    last = run_status(args, &status);
    assert_int_equal(status, 0);
    return last;
}

/* The numbers of the JSON array after "key":[ */
static int numbers(const char *json, const char *key, double *out, int max)
{
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\":[", key);
    const char *p = strstr(json, pattern);
    if (!p) return 0;
    p += strlen(pattern);
    int n = 0;
    while (n < max && *p && *p != ']') {
        char *end;
        out[n++] = strtod(p, &end);
        p = *end == ',' ? end + 1 : end;
    }
    return n;
}

typedef struct { int explained, clipped, background, near_edge; } tally;

static void check_pixel(const char *model, const char *camera, const tg_image *img, int x, int y, tally *t)
{
    char args[512];
    snprintf(args, sizeof args, "explain %s %s --pixel %d,%d --json", model, camera, x, y);
    const char *json = run(args);
    double final[4], w[3], e[3], bias[3];
    assert_int_equal(numbers(json, "final", final, 4), 4);
    const uint8_t *px = img->rgba + ((size_t)y * img->width + x) * 4;
    for (int k = 0; k < 4; k++) assert_int_equal((int)final[k], px[k]);
    if (!strstr(json, "\"triangle\":")) {
        t->background++;
        return;
    }
    t->explained++;
    assert_int_equal(numbers(json, "weights", w, 3), 3);
    assert_int_equal(numbers(json, "edges", e, 3), 3);
    assert_int_equal(numbers(json, "bias", bias, 3), 3);
    assert_true(fabs(w[0] + w[1] + w[2] - 1.0) < 1e-12);
    for (int k = 0; k < 3; k++) {
        assert_true(e[k] + bias[k] >= 0);  /* the fill rule took this pixel */
        assert_true(w[k] >= 0 && w[k] <= 1);
    }
    if (strstr(json, "\"clipped\":true")) t->clipped++;
    double smallest = fmin(w[0], fmin(w[1], w[2]));
    if (smallest < 0.02) t->near_edge++;
}

static void check_model(const char *model, const char *camera, tally *t)
{
    char args[512], path[256], err[600];
    snprintf(path, sizeof path, OUT "/%s.png", strrchr(model, '/') + 1);
    snprintf(args, sizeof args, "%s render %s %s -o %s", bin(), model, camera, path);
    assert_int_equal(system(args), 0);
    tg_image img;
    assert_int_equal(tg_png_read(path, &img, err, sizeof err), 0);
    static const int pixels[][2] = {{250, 250}, {0, 0}, {499, 499}, {3, 250}, {250, 3}, {120, 380}, {400, 90},
                                    {251, 250}, {252, 250}, {253, 250}, {10, 490}, {490, 10}};
    for (size_t i = 0; i < sizeof pixels / sizeof pixels[0]; i++) check_pixel(model, camera, &img, pixels[i][0], pixels[i][1], t);
    tg_image_free(&img);
}

static void test_explain_matches_the_render(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT), 0);
    tally t = {0, 0, 0, 0};
    check_model("data/model2.txt", "--at 4", &t);     /* inside: near-plane clipping at the corners */
    check_model("data/model3.txt", "--view right", &t);  /* outside, with background */
    check_model("data/model2.txt", "--view left --preset seed --sides 12", &t);
    print_message("explained %d, background %d, clipped %d, near an edge %d\n", t.explained, t.background, t.clipped, t.near_edge);
    assert_true(t.explained >= 14);
    assert_true(t.background >= 4);
    assert_true(t.clipped >= 1);
    assert_true(t.near_edge >= 1);
}

static void test_text_report_names_every_stage(void **state)
{
    (void)state;
    const char *text = run("explain data/model2.txt --at 4 --pixel 250,250");
    const char *stages[] = {"triangle 5219 of the mesh: path 1, segment 8", "object", "eye", "clip", "ndc", "window", "snapped",
                            "lighting (front face)", "clipping:", "edge functions at the pixel centre", "barycentric weights",
                            "depth: z =", "(GL_LESS)", "Gouraud interpolation", "final RGBA written: 245 161 188 255"};
    for (size_t i = 0; i < sizeof stages / sizeof stages[0]; i++)
        if (!strstr(text, stages[i])) fail_msg("the report lacks '%s'", stages[i]);
}

/* Several --pixel: one render, the reports those of the pixels alone, in
 * the order given (a repeated pixel reported again); JSON as an array. */
static void test_several_pixels_in_one_run(void **state)
{
    (void)state;
    const char *camera = "explain data/model2.txt --at 4 --sides 24";
    const char *pixels[] = {"250,250", "2,2", "250,250", "499,0"};
    char args[512], *alone[4], *alone_text[4];
    size_t json_size = 8, text_size = 8;
    for (int i = 0; i < 4; i++) {
        snprintf(args, sizeof args, "%s --pixel %s --json", camera, pixels[i]);
        alone[i] = strdup(run(args));
        snprintf(args, sizeof args, "%s --pixel %s", camera, pixels[i]);
        alone_text[i] = strdup(run(args));
        json_size += strlen(alone[i]) + 2, text_size += strlen(alone_text[i]) + 1;
    }
    char *json = calloc(1, json_size), *text = calloc(1, text_size);
    strcat(json, "[\n");
    for (int i = 0; i < 4; i++) {
        assert_int_equal(alone[i][strlen(alone[i]) - 1], '\n');
        alone[i][strlen(alone[i]) - 1] = 0;
        strcat(strcat(json, alone[i]), i < 3 ? ",\n" : "\n");
        strcat(strcat(text, i ? "\n" : ""), alone_text[i]);
    }
    strcat(json, "]\n");
    snprintf(args, sizeof args, "%s --pixel %s --pixel %s --pixel %s --pixel %s --json", camera, pixels[0], pixels[1], pixels[2],
             pixels[3]);
    assert_string_equal(run(args), json);
    snprintf(args, sizeof args, "%s --pixel %s --pixel %s --pixel %s --pixel %s", camera, pixels[0], pixels[1], pixels[2], pixels[3]);
    assert_string_equal(run(args), text);
    for (int i = 0; i < 4; i++) free(alone[i]), free(alone_text[i]);
    free(json);
    free(text);
}

static void test_pixel_limits(void **state)
{
    (void)state;
    size_t size = 64 + 14 * 1025;
    char *args = malloc(size);
    assert_non_null(args);
    strcpy(args, "explain data/model2.txt");
    for (int i = 0; i < 1025; i++) strcat(args, " --pixel 1,2");
    int status;
    char *out = run_status(strcat(args, " 2>&1"), &status);
    assert_int_equal(status, 2);
    assert_string_equal(out, "3dgen explain: --pixel: expected at most 1024 pixels in one run, found more (see 3dgen explain --help)\n");
    free(out);
    strcpy(args, "explain data/model2.txt");
    for (int i = 0; i < 1024; i++) strcat(args, " --pixel 1,2");
    out = run_status(strcat(args, " --json"), &status);
    assert_int_equal(status, 0);
    assert_true(strncmp(out, "[\n{\"pixel\":[1,2]", 16) == 0);
    free(out);
    out = run_status("explain data/model2.txt --pixel 1,2 --pixel 500,3 2>&1", &status);
    assert_int_equal(status, 2);
    assert_string_equal(out, "3dgen explain: --pixel: expected X from 0 to 499 and Y from 0 to 499, found 500,3 (see 3dgen explain --help)\n");
    free(out);
    free(args);
}

/* A vertex on the eye's plane (w = 0) has no device or window position:
 * the reports say so with a reason instead of printing -inf. Pixel 0,0 of
 * model2 from row 4 is covered by a triangle with such a vertex. */
static void test_undefined_divide_has_a_reason(void **state)
{
    (void)state;
    const char *json = run("explain data/model2.txt --at 4 --pixel 0,0 --json");
    assert_non_null(strstr(json, "\"clip\":[-0.353553385,0.353553385,-0.145385742,0],\"ndc\":null,\"ndc_undefined\":\"w = 0\","
                                 "\"window\":null,\"window_undefined\":\"w = 0\",\"snapped\":null,\"snapped_undefined\":\"w = 0\""));
    assert_null(strstr(json, "inf"));
    const char *text = run("explain data/model2.txt --at 4 --pixel 0,0");
    assert_non_null(strstr(text, "    clip     (-0.353553, 0.353553, -0.145386, 0)\n    ndc      undefined (w = 0)\n"
                                 "    window   undefined (w = 0)\n    snapped  undefined (w = 0)\n"));
    assert_null(strstr(text, "inf"));
}

/* Every report of a 20x20 grid over inside and outside views of three
 * models parses as strict JSON (tests/explain_json.py). */
static void test_grid_reports_are_strict_json(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "BIN='%s' python3 tests/explain_json.py", bin());
    assert_int_equal(system(cmd), 0);
}

/* The integer after "key": in json (the first), or -1. */
static long json_integer(const char *json, const char *key)
{
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\":", key);
    const char *at = strstr(json, pattern);
    return at ? strtol(at + strlen(pattern), NULL, 10) : -1;
}

/* With the level of detail (the default) a far chunk is drawn from the
 * frame's own coarse mesh: explain must name the tube's segment and side it
 * stands for, not read the frame mesh's triangle number as the tube's. At
 * full detail the same pixel's triangle lies in the span the coarse one
 * reports (one segment or side of slack: the coarse surface cuts the
 * corners of the fine one). */
static void test_level_of_detail_names_the_tube_triangle(void **state)
{
    (void)state;
    static const int pixels[][2] = {{240, 215}, {300, 275}, {210, 140}, {260, 330}};
    int coarse = 0;
    for (size_t i = 0; i < sizeof pixels / sizeof pixels[0]; i++) {
        char args[256];
        snprintf(args, sizeof args, "explain data/digestive.txt --view right --pixel %d,%d --json --lod off", pixels[i][0], pixels[i][1]);
        char *fine = strdup(run(args));
        snprintf(args, sizeof args, "explain data/digestive.txt --view right --pixel %d,%d --json", pixels[i][0], pixels[i][1]);
        const char *lod = run(args);
        assert_non_null(strstr(fine, "\"triangle\":"));
        assert_int_equal(json_integer(lod, "path"), json_integer(fine, "path"));
        double segments[2], sides[2];
        if (numbers(lod, "segments", segments, 2) == 2 && numbers(lod, "sides", sides, 2) == 2) {
            coarse++;
            long segment = json_integer(fine, "segment"), side = json_integer(fine, "side"), n = json_integer(fine, "sides");
            assert_int_equal(json_integer(lod, "segment"), (long)segments[0]);
            assert_int_equal(json_integer(lod, "side"), (long)sides[0]);
            assert_true(segment >= (long)segments[0] - 1 && segment <= (long)segments[1] + 1);
            long from = (long)sides[0], reach = ((long)sides[1] - from + n) % n, off = (side - from + n) % n;
            assert_true(off <= reach + 1 || off >= n - 1);
        } else {
            assert_int_equal(json_integer(lod, "segment"), json_integer(fine, "segment"));
        }
        free(fine);
    }
    assert_true(coarse >= 3);  /* the test sees coarse triangles, or it proves nothing */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_explain_matches_the_render),
        cmocka_unit_test(test_text_report_names_every_stage),
        cmocka_unit_test(test_several_pixels_in_one_run),
        cmocka_unit_test(test_pixel_limits),
        cmocka_unit_test(test_undefined_divide_has_a_reason),
        cmocka_unit_test(test_grid_reports_are_strict_json),
        cmocka_unit_test(test_level_of_detail_names_the_tube_triangle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
