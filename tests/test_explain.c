#define _POSIX_C_SOURCE 200809L
/* 3dgen explain: on pixels inside and outside the tubes, near triangle
 * edges, covered by clipped triangles and on the background, the reported
 * final colour is the rendered pixel, the barycentric weights sum to one and
 * the reported triangle really covers the pixel. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"

#define OUT "build/test-output/explain"

static const char *bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

static char *run(const char *args)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s %s", bin(), args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    static char buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf - 1, p);
    buf[n] = 0;
    assert_int_equal(pclose(p), 0);
    return buf;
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_explain_matches_the_render),
        cmocka_unit_test(test_text_report_names_every_stage),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
