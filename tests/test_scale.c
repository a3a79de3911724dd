#define _POSIX_C_SOURCE 200809L /* WEXITSTATUS */
/* Models of any size: the thesis models scaled by 1e-3, 1, 1e3 and 1e5
 * (coordinates and radii, made here) give the same external images, whole
 * and centred, and a full inside view; a tube with no height shows in the
 * left and right views; the near and far planes follow the model (the
 * seed preset keeps the thesis's 0.1 and 200); a camera that cannot be
 * oriented and radii that float cannot hold are refused with exact messages. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "3dgen/image.h"
#include "3dgen/scene.h"

#define OUT "build/test-output/scale"
#define SIZE 250


static const double SCALES[] = {1e-3, 1, 1e3, 1e5};
static const char *SCALE_NAMES[] = {"1e-3", "1", "1e3", "1e5"};

/* The thesis model's file with every coordinate and radius times scale
 * (the 8-column format: x y z angle radius r g b). */
static void write_scaled(const char *model, double scale, const char *path)
{
    char in_path[128], line[512];
    snprintf(in_path, sizeof in_path, "data/%s.txt", model);
    FILE *in = fopen(in_path, "rb"), *out = fopen(path, "wb");
    assert_non_null(in);
    assert_non_null(out);
    while (fgets(line, sizeof line, in)) {
        double v[8];
        if (sscanf(line, "%lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7]) != 8) {
            fputs(line, out);  /* the comment and the header */
            continue;
        }
        fprintf(out, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", v[0] * scale, v[1] * scale, v[2] * scale, v[3],
                v[4] * scale, v[5], v[6], v[7]);
    }
    fclose(in);
    fclose(out);
}

static void scaled_path(const char *model, int s, char *path, size_t size)
{
    snprintf(path, size, OUT "/%s-x%s.txt", model, SCALE_NAMES[s]);
}

static int setup(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT " && mkdir -p " OUT), 0);
    static const char *models[] = {"model2", "model3"};
    char path[256];
    for (int m = 0; m < 2; m++)
        for (int s = 0; s < 4; s++) {
            scaled_path(models[m], s, path, sizeof path);
            write_scaled(models[m], SCALES[s], path);
        }
    return 0;
}

/* Runs `3dgen ARGS`; the exit status and the first line of stderr. */
static int run(const char *args, char *first_line, size_t size) { return tg_run_3dgen(OUT, args, first_line, size); }
static void expect(const char *args, int status, const char *message) { tg_expect_3dgen(OUT, args, status, message); }

static void render(const char *file, const char *view_args, const char *png, tg_image *img)
{
    char args[1024], line[1024], err[600];
    snprintf(args, sizeof args, "render %s %s --size %dx%d -o %s", file, view_args, SIZE, SIZE, png);
    if (run(args, line, sizeof line) != 0) fail_msg("3dgen %s: %s", args, line);
    assert_int_equal(tg_png_read(png, img, err, sizeof err), 0);
    assert_int_equal(img->width, SIZE);
    assert_int_equal(img->height, SIZE);
}

/* Lit model 2 is pink (0.977, 0.507, 0.608), model 3 cyan (0, 1, 1), at
 * any shade from the ambient 0.35 up; the background (0.06, 0.07, 0.10)
 * is neither. */
static int tube_pixel(const uint8_t *p, int cyan)
{
    if (cyan) return p[1] > 60 && p[2] > 60 && p[1] > p[0] + 40;
    return p[0] > 60 && p[0] * 10 > p[1] * 13 && p[0] * 10 > p[2] * 12;
}

typedef struct tube_pixels { long count; int min_x, min_y, max_x, max_y; } tube_pixels;

static tube_pixels count_tube(const tg_image *img, int cyan)
{
    tube_pixels t = {0, img->width, img->height, -1, -1};
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++)
            if (tube_pixel(img->rgba + 4 * ((size_t)y * img->width + x), cyan)) {
                t.count++;
                if (x < t.min_x) t.min_x = x;
                if (x > t.max_x) t.max_x = x;
                if (y < t.min_y) t.min_y = y;
                if (y > t.max_y) t.max_y = y;
            }
    return t;
}

static long differing_pixels(const tg_image *a, const tg_image *b)
{
    long n = 0;
    for (size_t i = 0; i < (size_t)a->width * a->height; i++) n += memcmp(a->rgba + 4 * i, b->rgba + 4 * i, 4) != 0;
    return n;
}

/* Every external view of every scale: the tube whole (a margin of
 * background all round), at least 2% of the image, and the same image as
 * at scale 1 but for at most 0.1% of the pixels. */
static void test_external_views_are_the_same_at_every_scale(void **state)
{
    (void)state;
    static const char *models[] = {"model2", "model3"};
    static const char *views[] = {"front", "back", "left", "right"};
    const long total = (long)SIZE * SIZE;
    for (int m = 0; m < 2; m++)
        for (int v = 0; v < 4; v++) {
            tg_image unit;
            char file[256], png[256], args[64];
            snprintf(args, sizeof args, "--view %s", views[v]);
            scaled_path(models[m], 1, file, sizeof file);
            snprintf(png, sizeof png, OUT "/%s-x1-%s.png", models[m], views[v]);
            render(file, args, png, &unit);
            for (int s = 0; s < 4; s++) {
                tg_image img;
                scaled_path(models[m], s, file, sizeof file);
                snprintf(png, sizeof png, OUT "/%s-x%s-%s.png", models[m], SCALE_NAMES[s], views[v]);
                render(file, args, png, &img);
                tube_pixels t = count_tube(&img, m == 1);
                long differ = differing_pixels(&img, &unit);
                print_message("%s x%s %s: %ld tube pixels, %ld differ from x1\n", models[m], SCALE_NAMES[s], views[v],
                              t.count, differ);
                if (t.count < total / 50) fail_msg("%s: %ld tube pixels, expected at least %ld", png, t.count, total / 50);
                if (t.min_x < 2 || t.min_y < 2 || t.max_x > SIZE - 3 || t.max_y > SIZE - 3)
                    fail_msg("%s: the tube reaches (%d..%d, %d..%d), expected a margin", png, t.min_x, t.max_x, t.min_y, t.max_y);
                if (differ * 1000 > total) fail_msg("%s: %ld pixels differ from scale 1, expected at most 0.1%%", png, differ);
                tg_image_free(&img);
            }
            tg_image_free(&unit);
        }
}

/* From inside, at every scale, the wall fills most of the view (the near
 * plane follows the tube's radius, so nothing of it is cut away). */
static void test_inside_view_at_every_scale(void **state)
{
    (void)state;
    static const char *models[] = {"model2", "model3"};
    const long total = (long)SIZE * SIZE;
    for (int m = 0; m < 2; m++) {
        tg_image unit;
        char file[256], png[256];
        scaled_path(models[m], 1, file, sizeof file);
        snprintf(png, sizeof png, OUT "/%s-x1-at4.png", models[m]);
        render(file, "--at 4", png, &unit);
        for (int s = 0; s < 4; s++) {
            tg_image img;
            scaled_path(models[m], s, file, sizeof file);
            snprintf(png, sizeof png, OUT "/%s-x%s-at4.png", models[m], SCALE_NAMES[s]);
            render(file, "--at 4", png, &img);
            tube_pixels t = count_tube(&img, m == 1);
            long differ = differing_pixels(&img, &unit);
            print_message("%s x%s inside: %ld tube pixels, %ld differ from x1\n", models[m], SCALE_NAMES[s], t.count, differ);
            if (t.count * 10 < total * 8) fail_msg("%s: %ld tube pixels, expected at least 80%%", png, t.count);
            if (differ * 1000 > total) fail_msg("%s: %ld pixels differ from scale 1, expected at most 0.1%%", png, differ);
            tg_image_free(&img);
        }
        tg_image_free(&unit);
    }
}

/* A tube in the XZ plane: the thesis's side eyes would stand on its middle
 * (1.5 times a half-height of 0); the default preset shows it, the seed
 * preset says why it cannot. */
static void test_flat_tube_in_side_views(void **state)
{
    (void)state;
    FILE *f = fopen(OUT "/flat.txt", "wb");
    assert_non_null(f);
    fputs("0 0 0 0.5\n4 0 0 0.5\n4 0 3 0.5\n8 0 3 0.5\n", f);
    fclose(f);
    static const char *views[] = {"left", "right"};
    for (int v = 0; v < 2; v++) {
        tg_image img;
        char png[256], args[64];
        snprintf(args, sizeof args, "--view %s", views[v]);
        snprintf(png, sizeof png, OUT "/flat-%s.png", views[v]);
        render(OUT "/flat.txt", args, png, &img);
        tube_pixels t = count_tube(&img, 0);
        print_message("flat %s: %ld tube pixels\n", views[v], t.count);
        if (t.count < (long)SIZE * SIZE / 100) fail_msg("%s: %ld tube pixels, expected at least 1%%", png, t.count);
        tg_image_free(&img);
    }
    expect("render " OUT "/flat.txt --preset seed --view left -o " OUT "/flat-seed.png", 1,
           "3dgen render: --view left: expected a model with a height for the thesis camera of --preset seed, found one "
           "with no extent in y (the default preset shows it)");
    struct stat st;
    assert_int_not_equal(stat(OUT "/flat-seed.png", &st), 0);
}

/* Near and far planes from the projection glFrustum makes:
 * m[10] = -(f + n) / (f - n), m[14] = -2 f n / (f - n). */
static void planes(const tg_context *ctx, double *n, double *f)
{
    double a = ctx->projection.m[10], b = ctx->projection.m[14];
    *n = b / (a - 1);
    *f = b / (a + 1);
}

static void render_planes(const char *file, tg_view view, tg_preset preset, double *n, double *f, double *radius,
                          double *reach)
{
    tg_centreline line;
    tg_tube tube;
    tg_error err;
    assert_int_equal(tg_centreline_load(file, &line, &err), 0);
    tg_tube_options o = tg_preset_tube_options(preset, &line);
    o.sides = 24;
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), 0);
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = tg_style_for(preset);
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 64, 64), 0);
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    assert_int_equal(tg_render_main(&ctx, &scene, &view, &style), 0);
    planes(&ctx, n, f);
    *radius = line.rows[3].major;  /* the rows about the eye at row 4 all have this radius */
    tg_camera cam = tg_style_camera(&scene, &view, &style, 1.0);
    *reach = 0;  /* to the farthest mesh vertex */
    for (size_t i = 0; i < tube.vertex_count; i++) {
        const float *p = tube.positions + 3 * i;
        double dx = p[0] - cam.eye.x, dy = p[1] - cam.eye.y, dz = p[2] - cam.eye.z;
        double d = dx * dx + dy * dy + dz * dz;
        if (d > *reach) *reach = d;
    }
    *reach = sqrt(*reach);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
}

static void test_near_and_far_follow_the_model(void **state)
{
    (void)state;
    char file[256];
    for (int s = 0; s < 4; s++) {
        scaled_path("model2", s, file, sizeof file);
        double n, f, r, reach;
        tg_view inside = tg_view_start();
        inside.at = 3;  /* --at 4 */
        render_planes(file, inside, TG_PRESET_DEFAULT, &n, &f, &r, &reach);
        print_message("x%s inside: near %g (radius %g), far %g (farthest vertex %g)\n", SCALE_NAMES[s], n, r, f, reach);
        /* A small fraction of the radius: the frustum's corners at the near
         * plane (sqrt(3) times as far for 90 degrees) stay well inside the wall. */
        assert_true(n > 0.02 * r && n * 1.7320508 < 0.5 * r);
        assert_true(f >= reach && f < 2.5 * reach);
        tg_view right = tg_view_start();
        right.kind = TG_VIEW_RIGHT;
        render_planes(file, right, TG_PRESET_DEFAULT, &n, &f, &r, &reach);
        print_message("x%s right: near %g, far %g (farthest vertex %g)\n", SCALE_NAMES[s], n, f, reach);
        assert_true(n > 0.05 * reach && n < reach);
        assert_true(f >= reach && f < 1.5 * reach);
        /* The thesis's planes, whatever the size. */
        render_planes(file, right, TG_PRESET_SEED, &n, &f, &r, &reach);
        assert_true(fabs(n - 0.1) < 1e-5 && fabs(f - 200) < 1e-2);
        render_planes(file, inside, TG_PRESET_SEED, &n, &f, &r, &reach);
        assert_true(fabs(n - 0.1) < 1e-5 && fabs(f - 200) < 1e-2);
    }
}

/* gluLookAt cannot orient these: refused before anything is read or written. */
static void test_degenerate_camera_refused(void **state)
{
    (void)state;
    expect("render data/model2.txt --eye 1,2,3 --aim 1,2,3 -o " OUT "/same.png", 2,
           "3dgen render: --eye and --aim: expected two different points, found 1,2,3 and 1,2,3 (see 3dgen render --help)");
    expect("render data/model2.txt --eye 0,0,0 --aim 1e-30,0,0 -o " OUT "/same.png", 2,
           "3dgen render: --eye and --aim: expected two different points, found 0,0,0 and 1e-30,0,0 (see 3dgen render "
           "--help)");
    expect("explain data/model2.txt --pixel 1,1 --eye 5,5,5 --aim 5,5,5", 2,
           "3dgen explain: --eye and --aim: expected two different points, found 5,5,5 and 5,5,5 (see 3dgen explain "
           "--help)");
    expect("render data/model2.txt --eye 0,-10,0 --aim 0,5,0 --up 0,-2,0 -o " OUT "/same.png", 2,
           "3dgen render: --up: expected a direction not parallel to the view from --eye to --aim, found 0,-2,0 (see 3dgen "
           "render --help)");
    expect("render data/model2.txt --eye 0,0,0 --aim 3,4,0 --up 3,4.0001,0 -o " OUT "/same.png", 2,
           "3dgen render: --up: expected a direction not parallel to the view from --eye to --aim, found 3,4.0001,0 (see "
           "3dgen render --help)");
    expect("render data/model2.txt --eye 0,0,0 --aim 0,5,0 --up 0,0,0 -o " OUT "/same.png", 2,
           "3dgen render: --up: expected a direction, found 0,0,0 (see 3dgen render --help)");
    struct stat st;
    assert_int_not_equal(stat(OUT "/same.png", &st), 0);
    /* Without --up, the default (0, 1, 0) gives way when the view is vertical;
     * a few degrees off the view direction is a camera like any other. */
    expect("render data/model2.txt --eye 0,-10,0 --aim 0,5,0 -o " OUT "/vertical.png", 0, "");
    expect("render data/model2.txt --eye 0,0,0 --aim 3,4,0 --up 3,4.5,0 -o " OUT "/tilted.png", 0, "");
    tg_camera ok = {tg_v3(0, 0, 0), tg_v3(1, 0, 0), tg_v3(0, 1, 0)};
    assert_false(tg_camera_eye_at_aim(ok));
    assert_false(tg_camera_up_along_view(ok));
    tg_camera same = {tg_v3(2, 2, 2), tg_v3(2, 2, 2), tg_v3(0, 1, 0)};
    assert_true(tg_camera_eye_at_aim(same));
    tg_camera along = {tg_v3(0, 0, 0), tg_v3(0, 0, 5), tg_v3(0, 0, -1)};
    assert_true(tg_camera_up_along_view(along));
}

/* A centreline made by code gets the parser's rules at tg_tube_build,
 * naming the row's line. */
static void test_tube_build_refuses_radii_float_cannot_hold(void **state)
{
    (void)state;
    tg_row rows[2] = {{0, 0, 0, 0, 1e-300, 1e-300, 1, 1, 1, 7}, {1, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 8}};
    tg_path path = {0, 2};
    tg_centreline line = {rows, 2, &path, 1, 0, 0, 0};
    tg_tube_options o = tg_tube_defaults(&line);
    tg_tube tube;
    tg_error err;
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), -1);
    assert_string_equal(err.message,
                        "line 7: expected a radius of at least 1e-18 (smaller rings collapse onto their centre in single "
                        "precision), found 1e-300");
    rows[0] = (tg_row){1e7, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 7};
    rows[1] = (tg_row){1e7, 10, 0, 0, 0.5, 0.5, 1, 1, 1, 8};
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), -1);
    assert_string_equal(err.message,
                        "line 7: expected a radius of at least 4 for a centre at 1e+07 (4 float steps there; smaller rings "
                        "collapse onto their centre in single precision), found 0.5");
    rows[0].major = rows[0].minor = rows[1].major = rows[1].minor = 4;
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), 0);
    tg_tube_free(&tube);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_external_views_are_the_same_at_every_scale),
        cmocka_unit_test(test_inside_view_at_every_scale),
        cmocka_unit_test(test_flat_tube_in_side_views),
        cmocka_unit_test(test_near_and_far_follow_the_model),
        cmocka_unit_test(test_degenerate_camera_refused),
        cmocka_unit_test(test_tube_build_refuses_radii_float_cannot_hold),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
