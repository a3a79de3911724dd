/* The colour maps and scales (3dgen/colormap.h), the rows' values and
 * colours, the legend drawn into a framebuffer, the viewer's C key, and
 * the up axis's turns (3dgen/scene.h), without the command. */
#include "support.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/colormap.h"
#include "3dgen/scene.h"
#include "model/colormap_data.h"
#include "viewer/viewer.h"

static void assert_color(tg_color c, double r, double g, double b)
{
    assert_true(c.r == (float)r && c.g == (float)g && c.b == (float)b && c.a == 1);
}

static void assert_bytes(tg_color c, int r, int g, int b)
{
    assert_int_equal(tg_unit_to_byte(c.r), r);
    assert_int_equal(tg_unit_to_byte(c.g), g);
    assert_int_equal(tg_unit_to_byte(c.b), b);
}

/* Each table is its published numbers: the sum of its 768 values, in
 * order, is the sum of the published table's (worked out from
 * matplotlib's _cm_listed.py data), to the bit; and its ends. */
static void test_tables_are_the_published_ones(void **state)
{
    (void)state;
    static const double SUMS[TG_COLORMAP_TABLE_COUNT] = {331.70051799999993, 353.4014399999998, 317.14938400000005,
                                                         377.82052599999986, 357.2571600000007};
    for (int m = 0; m < TG_COLORMAP_TABLE_COUNT; m++) {
        double sum = 0;
        for (int k = 0; k < 256; k++)
            for (int c = 0; c < 3; c++) sum += TG_COLORMAP_TABLES[m][k][c];
        if (sum != SUMS[m]) fail_msg("table %d sums to %.17g, the published one to %.17g", m, sum, SUMS[m]);
    }
    assert_color(tg_colormap_at(TG_COLORMAP_VIRIDIS, 0), 0.267004, 0.004874, 0.329415);
    assert_color(tg_colormap_at(TG_COLORMAP_VIRIDIS, 1), 0.993248, 0.906157, 0.143936);
    assert_color(tg_colormap_at(TG_COLORMAP_MAGMA, 1), 0.987053, 0.991438, 0.749504);
    assert_color(tg_colormap_at(TG_COLORMAP_INFERNO, 1), 0.988362, 0.998364, 0.644924);
    assert_color(tg_colormap_at(TG_COLORMAP_PLASMA, 0), 0.050383, 0.029803, 0.527975);
    assert_color(tg_colormap_at(TG_COLORMAP_CIVIDIS, 0), 0.0, 0.135112, 0.304751);
    assert_color(tg_colormap_at(TG_COLORMAP_CIVIDIS, 1), 0.995737, 0.909344, 0.217772);
    /* viridis[0] and [255] as the 8-bit colours of an image. */
    assert_bytes(tg_colormap_at(TG_COLORMAP_VIRIDIS, 0), 68, 1, 84);
    assert_bytes(tg_colormap_at(TG_COLORMAP_VIRIDIS, 1), 253, 231, 37);
}

/* Linear between entries, entry k at k / 255; clamped outside; NaN low. */
static void test_maps_are_linear_between_entries(void **state)
{
    (void)state;
    const double (*v)[3] = TG_COLORMAP_TABLES[TG_COLORMAP_VIRIDIS];
    assert_color(tg_colormap_at(TG_COLORMAP_VIRIDIS, 10.0 / 255), v[10][0], v[10][1], v[10][2]);
    tg_color half = tg_colormap_at(TG_COLORMAP_VIRIDIS, 10.5 / 255);
    assert_color(half, v[10][0] + 0.5 * (v[11][0] - v[10][0]), v[10][1] + 0.5 * (v[11][1] - v[10][1]),
                 v[10][2] + 0.5 * (v[11][2] - v[10][2]));
    assert_true(half.r != (float)v[10][0] && half.r != (float)v[11][0]);
    assert_color(tg_colormap_at(TG_COLORMAP_VIRIDIS, -3), v[0][0], v[0][1], v[0][2]);
    assert_color(tg_colormap_at(TG_COLORMAP_VIRIDIS, 7), v[255][0], v[255][1], v[255][2]);
    assert_color(tg_colormap_at(TG_COLORMAP_VIRIDIS, NAN), v[0][0], v[0][1], v[0][2]);
    assert_color(tg_colormap_at(TG_COLORMAP_GREY, 0.25), 0.25, 0.25, 0.25);
    assert_color(tg_colormap_at(TG_COLORMAP_GREY, 1), 1, 1, 1);
}

static void test_scale_places_values(void **state)
{
    (void)state;
    tg_color_scale s = {TG_COLORMAP_VIRIDIS, 1, 3};
    assert_true(tg_color_scale_place(&s, 1) == 0 && tg_color_scale_place(&s, 2) == 0.5 && tg_color_scale_place(&s, 3) == 1);
    assert_true(tg_color_scale_place(&s, 2.5) == 0.75);
    assert_true(tg_color_scale_place(&s, -100) == 0 && tg_color_scale_place(&s, 1e300) == 1);
    assert_true(tg_color_scale_place(&s, NAN) == 0);
    s.lo = s.hi = 2;  /* no spread: the low end, as matplotlib's Normalize */
    assert_true(tg_color_scale_place(&s, 2) == 0 && tg_color_scale_place(&s, 5) == 0);
    s.lo = -1.5e308, s.hi = 1.5e308;  /* hi - lo overflows; the halves do not */
    assert_true(tg_color_scale_place(&s, 0) == 0.5 && tg_color_scale_place(&s, 1.5e308) == 1);
}

/* Two paths of three rows: radii (one with two radii) and distances. */
static void test_rows_get_their_values_and_colours(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    const char *text = "x y z radius\n0 0 0 1\n3 4 0 2\n3 4 1 3\n\n0 0 5 2\n0 0 6 2\n0 2 6 2\n";
    assert_int_equal(tg_centreline_parse(text, strlen(text), "t", &c, &err), 0);
    assert_int_equal(c.row_count, 6);
    c.rows[1].minor = 1;  /* an ellipse of 2 and 1: 1.5 */
    double r[6], d[6];
    tg_row_radii(&c, r);
    tg_row_distances(&c, d);
    static const double RADII[6] = {1, 1.5, 3, 2, 2, 2}, DISTANCES[6] = {0, 5, 6, 0, 1, 3};
    for (int i = 0; i < 6; i++) assert_true(r[i] == RADII[i] && d[i] == DISTANCES[i]);
    assert_true(d[2] == tg_path_length(&c, &c.paths[0]) && d[5] == tg_path_length(&c, &c.paths[1]));
    double lo, hi;
    tg_values_range(r, 6, &lo, &hi);
    assert_true(lo == 1 && hi == 3);
    tg_color_scale s = {TG_COLORMAP_MAGMA, lo, hi};
    tg_color_rows(&c, r, &s);
    tg_color low = tg_colormap_at(TG_COLORMAP_MAGMA, 0), high = tg_colormap_at(TG_COLORMAP_MAGMA, 1);
    tg_color middle = tg_colormap_at(TG_COLORMAP_MAGMA, 0.5);
    assert_true(c.rows[0].r == low.r && c.rows[0].g == low.g && c.rows[0].b == low.b);
    assert_true(c.rows[2].r == high.r && c.rows[2].g == high.g && c.rows[2].b == high.b);
    assert_true(c.rows[3].r == middle.r && c.rows[3].g == middle.g && c.rows[3].b == middle.b);
    tg_centreline_free(&c);
}

static uint32_t rgb_at(const tg_framebuffer *fb, int x, int row)
{
    const uint8_t *p = fb->color + 4 * ((size_t)row * fb->width + x);
    return (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
}

static uint32_t rgb_of(tg_color c) { return (uint32_t)tg_unit_to_byte(c.r) << 16 | (uint32_t)tg_unit_to_byte(c.g) << 8 | tg_unit_to_byte(c.b); }

/* In a 500x500 image, labels "3", "2" and "1" under "radius": the panel
 * is 48 pixels wide (6 + the name's 36 + 6) at x 444, 8 from the right
 * edge; the bar, 12 wide at x 450, is a third of the height (166 rows)
 * from row 28, its top row the map's top colour and its bottom row the
 * map's bottom one; nothing outside the panel and its frame is touched. */
static void test_legend_draws_the_map_in_the_corner(void **state)
{
    (void)state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 500, 500), 0);
    const tg_color white = {1, 1, 1, 1};
    tg_framebuffer_clear(&fb, white);
    tg_legend l = {.scale = {TG_COLORMAP_CIVIDIS, 1, 3}, .name = "radius"};
    tg_legend_draw(&fb, &l);
    assert_int_equal(rgb_at(&fb, 455, 28), rgb_of(tg_colormap_at(TG_COLORMAP_CIVIDIS, 1)));
    assert_int_equal(rgb_at(&fb, 455, 28 + 165), rgb_of(tg_colormap_at(TG_COLORMAP_CIVIDIS, 0)));
    assert_int_equal(rgb_at(&fb, 450, 28 + 100), rgb_of(tg_colormap_at(TG_COLORMAP_CIVIDIS, 65.0 / 165)));
    assert_int_equal(rgb_at(&fb, 461, 28 + 100), rgb_of(tg_colormap_at(TG_COLORMAP_CIVIDIS, 65.0 / 165)));
    assert_int_equal(rgb_at(&fb, 449, 28 + 100), rgb_of((tg_color){0.9f, 0.9f, 0.9f, 1}));  /* the bar's frame */
    size_t touched = 0;
    for (int row = 0; row < 500; row++)
        for (int x = 0; x < 500; x++) {
            int inside = x >= 443 && x < 493 && row >= 7 && row < 7 + 197;
            if (rgb_at(&fb, x, row) != 0xffffff) {
                if (!inside) fail_msg("pixel %d,%d outside the legend changed", x, row);
                touched++;
            }
        }
    assert_int_equal(touched, 50 * 197);  /* the panel is opaque */
    tg_framebuffer_free(&fb);
}

/* C shows and hides the legend, once there is one. */
static void test_viewer_key_c_toggles_the_legend(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    const char *text = "0 0 0 1\n0 0 1 1\n0 0 2 1\n";
    assert_int_equal(tg_centreline_parse(text, strlen(text), "t", &c, &err), 0);
    tg_scene scene = tg_scene_make(&c, NULL);
    tg_viewer v;
    tg_viewer_init(&v, &scene, tg_style_for(TG_PRESET_DEFAULT), 500, 500);
    tg_viewer_key(&v, 'c');
    assert_false(v.show_legend);
    assert_string_equal(v.message, "No colour legend: the colours are the file's (start with --color-by NAME)");
    tg_legend l = {.scale = {TG_COLORMAP_VIRIDIS, 0, 1}, .name = "distance"};
    tg_viewer_set_legend(&v, &l);
    assert_true(v.show_legend && v.has_legend);
    assert_string_equal(v.legend.name, "distance");
    tg_viewer_key(&v, 'c');
    assert_false(v.show_legend);
    assert_string_equal(v.message, "Colour legend hidden");
    tg_viewer_key(&v, 'c');
    assert_true(v.show_legend);
    tg_centreline_free(&c);
}

/* The up axis's turns: y is nothing; z and x take y there, are undone
 * exactly, and turn a box into the box of the turned corners. */
static void test_up_axis_turns(void **state)
{
    (void)state;
    tg_vec3 p = tg_v3(1.5f, -2, 7);
    tg_vec3 y = tg_up_to_world(TG_UP_Y, p), z = tg_up_to_world(TG_UP_Z, tg_v3(0, 1, 0)), x = tg_up_to_world(TG_UP_X, tg_v3(0, 1, 0));
    assert_true(y.x == p.x && y.y == p.y && y.z == p.z);
    assert_true(z.x == 0 && z.y == 0 && z.z == 1 && x.x == 1 && x.y == 0 && x.z == 0);
    for (tg_up up = TG_UP_Y; up <= TG_UP_Z; up++) {
        tg_vec3 back = tg_up_from_world(up, tg_up_to_world(up, p));
        assert_true(back.x == p.x && back.y == p.y && back.z == p.z);
    }
    tg_vec3 front = tg_up_to_world(TG_UP_Z, tg_v3(0, 0, -1));  /* the front eye's side: -y */
    assert_true(front.x == 0 && front.y == -1 && front.z == 0);
    tg_bounds b = {tg_v3(-1, -2, -3), tg_v3(4, 5, 6)};
    tg_bounds t = tg_up_bounds_from_world(TG_UP_X, b);  /* (x', y', z') = (-y, x, z) */
    assert_true(t.min.x == -5 && t.max.x == 2 && t.min.y == -1 && t.max.y == 4 && t.min.z == -3 && t.max.z == 6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tables_are_the_published_ones),
        cmocka_unit_test(test_maps_are_linear_between_entries),
        cmocka_unit_test(test_scale_places_values),
        cmocka_unit_test(test_rows_get_their_values_and_colours),
        cmocka_unit_test(test_legend_draws_the_map_in_the_corner),
        cmocka_unit_test(test_viewer_key_c_toggles_the_legend),
        cmocka_unit_test(test_up_axis_turns),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
