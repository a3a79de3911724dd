/* Joined junctions (tg_tube_options.junctions, src/model/tube_joins.c):
 * where the paths of a tree meet, the walls stop short and one piece of
 * wall joins them. Measured: the capped tree is one closed, manifold
 * surface (every edge walked once each way once positions are welded),
 * the facing stage from inside a junction shows no outer side (white)
 * and from outside the capped tree no inner side (red), the mesh's size
 * is what tg_tube_triangle_count promised, and without junctions the same
 * trees are not closed (the test can fail). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support.h"

#include "3dgen/polylines.h"
#include "3dgen/render.h"
#include "3dgen/scene.h"
#include "3dgen/tree.h"

#define SIZE 96
#define OUT "build/test-output/junctions"
#define PI 3.14159265358979323846

/* ---- trees made here ---- */

/* A straight run of rows from (x, y, z) along the unit (dx, dy, dz), every half unit. */
static void put_run(tg_text *b, double x, double y, double z, double dx, double dy, double dz, double length, double r)
{
    for (int k = 0; k <= (int)(2 * length + 0.5); k++) tg_text_put(b, "%.6f, %.6f, %.6f, %.3f\n", x + dx * k / 2, y + dy * k / 2, z + dz * k / 2, r);
    tg_text_put(b, "\n");
}

/* A Y: a trunk along z up to the origin, two daughters leaving it at
 * `half_angle` degrees either side in the x-z plane. */
static tg_centreline y_tree(double half_angle)
{
    tg_text b = {0};
    double a = half_angle * PI / 180;
    tg_text_put(&b, "X, Y, Z, Radius\n");
    put_run(&b, 0, 0, -20, 0, 0, 1, 20, 2.0);
    put_run(&b, 0, 0, 0, sin(a), 0, cos(a), 20, 1.6);
    put_run(&b, 0, 0, 0, -sin(a), 0, cos(a), 20, 1.4);
    tg_centreline c = tg_test_parse(b.text);
    free(b.text);
    return c;
}

/* A T: a trunk along z through the origin, a branch leaving its middle along x. */
static tg_centreline t_tree(void)
{
    tg_text b = {0};
    tg_text_put(&b, "X, Y, Z, Radius\n");
    put_run(&b, 0, 0, -20, 0, 0, 1, 40, 2.0);
    put_run(&b, 0, 0, 0, 1, 0, 0, 20, 1.2);
    tg_centreline c = tg_test_parse(b.text);
    free(b.text);
    return c;
}

/* Two junctions a row apart: the trunk ends at the origin, where a side
 * branch leaves and a stub of one segment goes on to (0, 0, 0.3), from
 * which two daughters part: the two are joined as one. */
static tg_centreline close_pair(void)
{
    tg_text b = {0};
    double a = 35 * PI / 180;
    tg_text_put(&b, "X, Y, Z, Radius\n");
    put_run(&b, 0, 0, -20, 0, 0, 1, 20, 2.0);
    tg_text_put(&b, "0, 0, 0, 2.0\n0, 0, 0.3, 2.0\n\n");
    put_run(&b, 0, 0, 0, 0, 1, 0, 12, 1.0);
    put_run(&b, 0, 0, 0.3, sin(a), 0, cos(a), 20, 1.6);
    put_run(&b, 0, 0, 0.3, -sin(a), 0, cos(a), 20, 1.4);
    tg_centreline c = tg_test_parse(b.text);
    free(b.text);
    return c;
}

static tg_tube_options options(const tg_centreline *c, tg_caps caps, int junctions)
{
    tg_tube_options o = tg_tube_defaults(c);
    o.caps = caps;
    o.marks = 0;  /* patches of their own inside the wall: not part of the surface */
    o.junctions = junctions;
    return o;
}

static int closed(const tg_tube *t, char *why, size_t size)
{
    return tg_closed_manifold(t->positions, t->vertex_count, t->indices, t->triangle_count, why, size);
}

/* The capped tree is one closed surface with its junctions joined, no
 * piece crossing anything, and not closed without them. */
static void expect_closed_tree(tg_centreline c, const char *what, size_t junctions)
{
    char why[200] = "";
    tg_tube_options o = options(&c, TG_CAPS_ROUND, 1);
    tg_tube t = tg_test_build(&c, o);
    int ok = closed(&t, why, sizeof why);
    print_message("%s: %zu junctions joined, %zu left; %zu triangles, %zu in the pieces; %s\n", what, t.junctions, t.unjoined,
                  t.triangle_count, t.join_triangles, ok ? "closed" : why);
    assert_int_equal(t.junctions, junctions);
    assert_int_equal(t.unjoined, 0);
    assert_true(t.join_triangles > 0);
    assert_true(ok);
    assert_int_equal(tg_tube_triangle_count(&c, &o), t.triangle_count);
    /* and no piece's triangle passes through another triangle of the mesh */
    size_t a = 0, b = 0, first = t.wall_triangles + t.cap_triangles;
    size_t crossings = tg_mesh_crossings(t.positions, t.indices, t.triangle_count, first, t.join_triangles, &a, &b);
    if (crossings) print_message("%s: %zu crossings, the first triangles %zu and %zu\n", what, crossings, a, b);
    assert_int_equal(crossings, 0);
    tg_tube_free(&t);
    tg_tube apart = tg_test_build(&c, options(&c, TG_CAPS_ROUND, 0));
    assert_int_equal(apart.join_triangles, 0);
    assert_false(closed(&apart, why, sizeof why));
    tg_tube_free(&apart);
    tg_centreline_free(&c);
}

static void test_a_y_is_one_closed_surface(void **state)
{
    (void)state;
    expect_closed_tree(y_tree(35), "Y at 35 degrees", 1);
    expect_closed_tree(y_tree(60), "Y at 60 degrees", 1);
}

static void test_a_branch_from_a_trunks_middle_is_one_closed_surface(void **state)
{
    (void)state;
    expect_closed_tree(t_tree(), "T", 1);
}

static void test_junctions_a_row_apart_are_one_piece(void **state)
{
    (void)state;
    expect_closed_tree(close_pair(), "two junctions a row apart", 1);
}

static void test_the_sample_bifurcation_is_one_closed_surface(void **state)
{
    (void)state;
    expect_closed_tree(tg_test_load_tree("data/bifurcation.vtp"), "data/bifurcation.vtp", 1);
}

/* ---- the facing stage ---- */

/* The facing stage from eye toward aim. */
static tg_facing_count render_facing(const tg_scene *scene, tg_vec3 eye, tg_vec3 aim, double fovy)
{
    tg_view v = tg_view_start();
    v.kind = TG_VIEW_CUSTOM;
    v.eye = eye, v.aim = aim, v.up = tg_v3(0, 1, 0), v.fovy = (float)fovy;
    return tg_render_facing(scene, &v, 1, SIZE);
}

/* From inside the Y: up the trunk toward the carina from several depths,
 * and back down each daughter toward it, wide and narrow. */
static void test_from_inside_a_junction_no_outer_side_shows(void **state)
{
    (void)state;
    tg_centreline c = y_tree(35);
    tg_tube t = tg_test_build(&c, options(&c, TG_CAPS_OFF, 1));
    tg_scene scene = tg_scene_make(&c, &t);
    double a = 35 * PI / 180;
    long white = 0, red = 0;
    for (int depth = 2; depth <= 12; depth += 2)
        for (int fov = 40; fov <= 90; fov += 50) {
            tg_facing_count up = render_facing(&scene, tg_v3(0, 0, (float)-depth), tg_v3(0, 0, 5), fov);
            for (int side = -1; side <= 1; side += 2) {
                tg_vec3 eye = tg_v3((float)(side * sin(a) * depth), 0, (float)(cos(a) * depth));
                tg_facing_count back = render_facing(&scene, eye, tg_v3(0, 0, -5), fov);
                white += back.outer, red += back.inner;
            }
            white += up.outer, red += up.inner;
        }
    print_message("inside the Y: %ld red, %ld white\n", red, white);
    assert_true(red > 24 * SIZE * SIZE / 2);
    assert_int_equal(white, 0);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* From outside the capped Y, all round and from above and below: no inner side. */
static void test_from_outside_a_capped_tree_no_inner_side_shows(void **state)
{
    (void)state;
    tg_centreline c = y_tree(35);
    tg_tube t = tg_test_build(&c, options(&c, TG_CAPS_ROUND, 1));
    tg_scene scene = tg_scene_make(&c, &t);
    long white = 0, red = 0;
    static const double elevations[] = {-60, -20, 10, 45, 80};
    for (int e = 0; e < 5; e++)
        for (int yaw = 0; yaw < 360; yaw += 45) {
            double el = elevations[e] * PI / 180, az = yaw * PI / 180, d = 25;
            tg_vec3 eye = tg_v3((float)(d * cos(el) * sin(az)), (float)(d * sin(el)), (float)(d * cos(el) * cos(az)));
            tg_facing_count n = render_facing(&scene, eye, tg_v3(0, 0, 0), 30);
            white += n.outer, red += n.inner;
        }
    print_message("outside the capped Y: %ld white, %ld red\n", white, red);
    assert_true(white > 40 * 300);
    assert_int_equal(red, 0);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* ---- trees from files ---- */

static void test_a_neuron_is_one_closed_body(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load_tree("data/neuron.swc");
    tg_tree tree;
    tg_error err;
    assert_int_equal(tg_tree_build(&c, "data/neuron.swc", &tree, &err), 0);
    size_t junctions = 0;
    for (size_t n = 0; n < tree.node_count; n++) junctions += tree.nodes[n].paths >= 2;
    tg_tree_free(&tree);
    expect_closed_tree(c, "data/neuron.swc", junctions);
}

/* The sites are searched a task each: in any order, on any threads, the
 * same mesh to the bit. */
static void test_junctions_do_not_depend_on_the_threads(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load_tree("data/neuron.swc");
    tg_tube_options o = options(&c, TG_CAPS_ROUND, 1);
    tg_tube one = tg_test_build(&c, o);
    o.executor = (tg_executor){tg_run_backwards, NULL, 2};
    tg_tube two = tg_test_build(&c, o);
    assert_int_equal(one.vertex_count, two.vertex_count);
    assert_int_equal(one.triangle_count, two.triangle_count);
    assert_true(one.join_triangles > 0);
    assert_memory_equal(one.positions, two.positions, 3 * one.vertex_count * sizeof(float));
    assert_memory_equal(one.normals, two.normals, 3 * one.vertex_count * sizeof(float));
    assert_memory_equal(one.colors, two.colors, 4 * one.vertex_count * sizeof(float));
    assert_memory_equal(one.indices, two.indices, 3 * one.triangle_count * sizeof(uint32_t));
    tg_tube_free(&one);
    tg_tube_free(&two);
    tg_centreline_free(&c);
}

/* explain names a piece's triangle by the junction's node, in text and JSON. */
static void test_explain_names_the_junction(void **state)
{
    (void)state;
    static const char *const args[2] = {"", " --json"};
    static const char *const said[2] = {" of the mesh: the piece of wall joining the paths at junction J1\n", "{\"pixel\":[250,250],"
                                        "\"size\":[500,500],\"fragments\":1,\"junction\":\"J1\",\"triangle\":"};
    assert_int_equal(system("mkdir -p " OUT), 0);
    for (int json = 0; json < 2; json++) {
        char cmd[300], path[200];
        snprintf(cmd, sizeof cmd, "explain data/bifurcation.vtp --eye 0,0,11 --aim 0,0.5,30 --fov 75 --pixel 250,250%s", args[json]);
        assert_int_equal(tg_run_3dgen(OUT, cmd, NULL, 0), 0);
        snprintf(path, sizeof path, "%s/stdout.txt", OUT);
        size_t size;
        char *text = tg_read_text(path, &size);
        assert_non_null(strstr(text, said[json]));
        free(text);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_y_is_one_closed_surface),
        cmocka_unit_test(test_a_branch_from_a_trunks_middle_is_one_closed_surface),
        cmocka_unit_test(test_junctions_a_row_apart_are_one_piece),
        cmocka_unit_test(test_the_sample_bifurcation_is_one_closed_surface),
        cmocka_unit_test(test_from_inside_a_junction_no_outer_side_shows),
        cmocka_unit_test(test_from_outside_a_capped_tree_no_inner_side_shows),
        cmocka_unit_test(test_a_neuron_is_one_closed_body),
        cmocka_unit_test(test_junctions_do_not_depend_on_the_threads),
        cmocka_unit_test(test_explain_names_the_junction),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
