#define _POSIX_C_SOURCE 200809L /* popen, WEXITSTATUS */
/* --color-by, --colormap, --range, --legend and --up through the 3dgen
 * command: exact messages, the colour of known rows in the image and in a
 * PLY file, a per-point value named "type", and which way is up for a
 * model lying along x. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"

#define OUT "build/test-output/color-by"

static void expect(const char *args, int status, const char *message) { tg_expect_3dgen(OUT, args, status, message); }

/* A straight tube along z: rows 1 to 3 at the least radius, the last two
 * at the greatest (the segments between them one colour each). */
#define CONE OUT "/cone.txt"
/* Six points along x with a per-point "type", a three-component 'Vel',
 * and two arrays named alike but for case. */
#define TYPED OUT "/typed.vtk"

static int setup(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT " && mkdir -p " OUT), 0);
    tg_write_text(CONE, "x y z radius\n0 0 0 1\n0 0 1 1\n0 0 2 1\n0 0 3 2\n0 0 4 3\n0 0 5 3\n");
    tg_write_text(TYPED, "# vtk DataFile Version 4.2\ncolour test\nASCII\nDATASET POLYDATA\n"
                         "POINTS 6 double\n0 0 0  1 0 0  2 0 0  3 0 0  4 0 0  5 0 0\n"
                         "LINES 1 7\n6 0 1 2 3 4 5\nPOINT_DATA 6\n"
                         "SCALARS Radius double 1\nLOOKUP_TABLE default\n0.5 0.5 0.5 0.5 0.5 0.5\n"
                         "SCALARS type int 1\nLOOKUP_TABLE default\n1 1 1 3 3 3\n"
                         "VECTORS Vel double\n3 4 0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 7\n"
                         "SCALARS Wall double 1\nLOOKUP_TABLE default\n1 2 3 4 5 6\n"
                         "SCALARS WALL double 1\nLOOKUP_TABLE default\n1 2 3 4 5 6\n");
    return 0;
}

static tg_image render(const char *args)
{
    char cmd[1024], err[600];
    snprintf(cmd, sizeof cmd, "%s render %s -o " OUT "/out.png", tg_test_bin(), args);
    if (system(cmd) != 0) fail_msg("%s failed", cmd);
    tg_image img;
    assert_int_equal(tg_png_read(OUT "/out.png", &img, err, sizeof err), 0);
    return img;
}

static size_t count_rgb(const tg_image *img, uint32_t rgb)
{
    size_t n = 0;
    for (size_t i = 0; i < (size_t)img->width * img->height; i++) {
        const uint8_t *p = img->rgba + 4 * i;
        n += ((uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2]) == rgb;
    }
    return n;
}

static void test_names_and_values_refused_exactly(void **state)
{
    (void)state;
    expect("render data/bifurcation.vtp --color-by Radius -o " OUT "/a.png", 1,
           "data/bifurcation.vtp: --color-by: expected radius, distance or a point array of the file "
           "('MaximumInscribedSphereRadius'), found 'Radius'");
    expect("render " TYPED " --color-by speed -o " OUT "/a.png", 1,
           OUT "/typed.vtk: --color-by: expected radius, distance or a point array of the file ('Radius', 'type', "
               "'Vel' (3 components), 'Wall' or 'WALL'), found 'speed'");
    expect("export " TYPED " --color-by wall -o " OUT "/a.ply", 1,  /* two arrays match in any case: neither */
           OUT "/typed.vtk: --color-by: expected radius, distance or a point array of the file ('Radius', 'type', "
               "'Vel' (3 components), 'Wall' or 'WALL'), found 'wall'");
    expect("render " TYPED " --color-by Vel:3 -o " OUT "/a.png", 1,
           OUT "/typed.vtk: --color-by: expected a component from 0 to 2 of the point array 'Vel', found 3");
    expect("render " CONE " --color-by type -o " OUT "/a.png", 1,
           OUT "/cone.txt: --color-by: expected radius or distance (a text centreline has no point arrays), found 'type'");
    expect("render data/model2.txt --color-by '' -o " OUT "/a.png", 2,
           "3dgen render: --color-by: expected radius, distance or the name of a point array (up to 127 bytes), found '' "
           "(see 3dgen render --help)");
    expect("render data/model2.txt --color-by radius --colormap jet -o " OUT "/a.png", 2,
           "3dgen render: --colormap: expected viridis, magma, inferno, plasma, cividis or grey, found 'jet' (see 3dgen render --help)");
    expect("render data/model2.txt --color-by radius --range 3:3 -o " OUT "/a.png", 2,
           "3dgen render: --range: expected LO:HI, two numbers with LO below HI, found '3:3' (see 3dgen render --help)");
    expect("render data/model2.txt --color-by radius --range 1:inf -o " OUT "/a.png", 2,
           "3dgen render: --range: expected LO:HI, two numbers with LO below HI, found '1:inf' (see 3dgen render --help)");
    expect("fly data/model2.txt --range 0:1 -o " OUT "/fly", 2,
           "3dgen fly: --range: expected it with --color-by, found no --color-by (see 3dgen fly --help)");
    expect("export data/model2.txt --colormap grey -o " OUT "/a.ply", 2,
           "3dgen export: --colormap: expected it with --color-by, found no --color-by (see 3dgen export --help)");
    expect("render data/model2.txt --color-by radius --legend --layout -o " OUT "/a.png", 2,
           "3dgen render: --legend and --layout: expected one of them (the layout window shows no colours), found both "
           "(see 3dgen render --help)");
    expect("explain data/model2.txt --pixel 1,1 --color-by radius --legend", 2,
           "3dgen explain: unknown option '--legend' (see 3dgen explain --help)");
    expect("fly data/model2.txt --up 0,0,1 -o " OUT "/fly", 2, "3dgen fly: --up: expected x, y or z, found '0,0,1' (see 3dgen fly --help)");
    expect("render data/model2.txt --up w -o " OUT "/a.png", 2,
           "3dgen render: --up: expected x, y, z or X,Y,Z each from -1e7 to 1e7, found 'w' (see 3dgen render --help)");
    assert_int_equal(tg_count_entries(OUT, ".png"), 0);
    assert_int_equal(tg_count_entries(OUT, ".ply"), 0);
}

/* Unlit, the rows at the least radius are viridis[0] = 68,1,84 and those at
 * the greatest viridis[255] = 253,231,37; with --range beyond both, the
 * ends are colours from inside the map, and grey gives greys. */
static void test_known_rows_get_the_map_ends(void **state)
{
    (void)state;
    tg_image img = render(CONE " --view left --stage unlit --marks off --color-by radius");
    size_t low = count_rgb(&img, 0x440154), high = count_rgb(&img, 0xfde725);
    if (low < 2000 || high < 2000) fail_msg("%zu pixels of viridis[0] and %zu of viridis[255]", low, high);
    tg_image_free(&img);
    img = render(CONE " --view left --stage unlit --marks off --color-by radius --range 0:4");
    assert_int_equal(count_rgb(&img, 0x440154) + count_rgb(&img, 0xfde725), 0);
    tg_image_free(&img);
    img = render(CONE " --view left --stage unlit --marks off --color-by radius --colormap grey");
    assert_true(count_rgb(&img, 0x000000) >= low && count_rgb(&img, 0xffffff) >= high);
    tg_image_free(&img);
}

/* A per-point value named "type" (as a reader of neuron files gives) is
 * found whatever the case, colours the rows it is given on, and the
 * legend changes the image only in its corner (37 x 195 at x 455, row 8,
 * with its frame: labels "3", "2" and "1" under "type"). */
static void test_type_array_and_its_legend(void **state)
{
    (void)state;
    tg_image plain = render(TYPED " --view front --stage unlit --marks off --color-by TYPE");
    assert_true(count_rgb(&plain, 0x440154) > 1000 && count_rgb(&plain, 0xfde725) > 1000);
    tg_image keyed = render(TYPED " --view front --stage unlit --marks off --color-by type --legend");
    size_t changed = 0;
    for (int row = 0; row < plain.height; row++)
        for (int x = 0; x < plain.width; x++) {
            size_t i = 4 * ((size_t)row * plain.width + x);
            if (!memcmp(plain.rgba + i, keyed.rgba + i, 4)) continue;
            if (x < 454 || x >= 493 || row < 7 || row >= 204) fail_msg("pixel %d,%d outside the legend differs", x, row);
            changed++;
        }
    assert_true(changed > 5000);
    tg_image_free(&plain);
    tg_image_free(&keyed);
    /* A component, and the length of the tuples (5 at point 0, 7 at the last). */
    tg_image z = render(TYPED " --view front --stage unlit --marks off --color-by Vel:2");
    tg_image length = render(TYPED " --view front --stage unlit --marks off --color-by Vel");
    assert_true(count_rgb(&z, 0xfde725) > 0 && count_rgb(&length, 0xfde725) > 0);
    assert_true(memcmp(z.rgba, length.rgba, (size_t)z.width * z.height * 4) != 0);
    tg_image_free(&z);
    tg_image_free(&length);
}

/* export keeps the colours in PLY: the first vertex is row 1's ring, at
 * the bifurcation's greatest radius (3): viridis[255]. */
static void test_ply_keeps_the_colours(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s export data/bifurcation.vtp --color-by radius -o " OUT "/b.ply", tg_test_bin());
    assert_int_equal(system(cmd), 0);
    size_t size;
    char *ply = tg_read_text(OUT "/b.ply", &size);
    assert_non_null(ply);
    const char *end = strstr(ply, "end_header\n");
    assert_non_null(end);
    const unsigned char *vertex = (const unsigned char *)end + strlen("end_header\n");
    assert_true(vertex[24] == 253 && vertex[25] == 231 && vertex[26] == 37);  /* after x y z nx ny nz as floats */
    free(ply);
}

/* The extent of the pixels that are not the background's. */
static void drawn_box(const tg_image *img, int *width, int *height)
{
    int x0 = img->width, x1 = -1, r0 = img->height, r1 = -1;
    const uint8_t *bg = img->rgba;  /* the corner is background */
    for (int r = 0; r < img->height; r++)
        for (int x = 0; x < img->width; x++)
            if (memcmp(img->rgba + 4 * ((size_t)r * img->width + x), bg, 3) != 0) {
                if (x < x0) x0 = x;
                if (x > x1) x1 = x;
                if (r < r0) r0 = r;
                if (r > r1) r1 = r;
            }
    *width = x1 - x0 + 1, *height = r1 - r0 + 1;
}

/* A model lying along x: from the front it lies across the image with y
 * up, and stands up with --up x; --up y is the default to the bit, and
 * --up x with --eye is that camera's up 1,0,0. */
static void test_up_stands_a_model_along_x_up(void **state)
{
    (void)state;
    int w, h;
    tg_image lying = render(TYPED " --view front");
    drawn_box(&lying, &w, &h);
    if (w < 3 * h) fail_msg("along x with y up: %dx%d pixels", w, h);
    tg_image standing = render(TYPED " --view front --up x");
    drawn_box(&standing, &w, &h);
    if (h < 3 * w) fail_msg("along x with x up: %dx%d pixels", w, h);
    tg_image y = render(TYPED " --view front --up y");
    assert_memory_equal(y.rgba, lying.rgba, (size_t)y.width * y.height * 4);
    tg_image a = render(TYPED " --eye 2,0,-9 --aim 2,0,0 --up x"), b = render(TYPED " --eye 2,0,-9 --aim 2,0,0 --up 1,0,0");
    assert_memory_equal(a.rgba, b.rgba, (size_t)a.width * a.height * 4);
    assert_true(memcmp(a.rgba, lying.rgba, (size_t)a.width * a.height * 4) != 0);
    tg_image_free(&lying), tg_image_free(&standing), tg_image_free(&y), tg_image_free(&a), tg_image_free(&b);
}

/* fly takes --up and --legend: the first frame is render --at 1's. */
static void test_fly_frames_have_the_legend(void **state)
{
    (void)state;
    char cmd[512], err[600];
    snprintf(cmd, sizeof cmd, "%s fly " CONE " --color-by distance --legend --up z --frames 1:1 --size 120x90 -o " OUT "/fly 2>/dev/null",
             tg_test_bin());
    assert_int_equal(system(cmd), 0);
    tg_image frame, still = render(CONE " --color-by distance --legend --up z --at 1 --size 120x90");
    assert_int_equal(tg_png_read(OUT "/fly/frame-00001.png", &frame, err, sizeof err), 0);
    assert_memory_equal(frame.rgba, still.rgba, (size_t)frame.width * frame.height * 4);
    tg_image_free(&frame);
    tg_image_free(&still);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_and_values_refused_exactly),
        cmocka_unit_test(test_known_rows_get_the_map_ends),
        cmocka_unit_test(test_type_array_and_its_legend),
        cmocka_unit_test(test_ply_keeps_the_colours),
        cmocka_unit_test(test_up_stands_a_model_along_x_up),
        cmocka_unit_test(test_fly_frames_have_the_legend),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
