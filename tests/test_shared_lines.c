/* Line cells sharing their trunk (src/model/polylines_shared.c), as VMTK's
 * vmtkcenterlines writes one cell per outlet, each from the inlet.
 * Measured: the later cell's path starts exactly on a row of the earlier
 * one where they part (its shared stretch dropped), whether the trunk's
 * points are the same, copies, or copies off by less than the tolerance;
 * the tree has its junction there and the capped mesh is one closed
 * surface; three outlets give two junctions; lines that share only their
 * first point, or part by more than the tolerance, are left as they are;
 * 3dgen info says how many lines share a trunk. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support.h"

#include "3dgen/polylines.h"
#include "3dgen/tree.h"

#define MAX_POINTS 1024
#define OUT "build/test-output/shared-lines"

typedef struct { double x, y, z, r; } point;

/* Points and cells gathered before they become a tg_polylines. */
typedef struct lines {
    point points[MAX_POINTS];
    size_t point_count;
    size_t ids[MAX_POINTS], id_count;
    size_t start[16], cell_count;
    uint64_t seed;
    double jitter;  /* each coordinate moved by up to +- this, from a fixed seed */
} lines;

static double wobble(lines *l)
{
    l->seed = l->seed * 6364136223846793005u + 1442695040888963407u;
    return ((double)(l->seed >> 11) / 9007199254740992.0 - 0.5) * 2 * l->jitter;
}

static void begin_cell(lines *l)
{
    if (l->cell_count == 0) l->start[0] = 0;
    l->cell_count++;
    l->start[l->cell_count] = l->id_count;
}

/* A new point at (x, y, z) of radius r, jittered, on the open cell. */
static void add(lines *l, double x, double y, double z, double r)
{
    assert_true(l->point_count < MAX_POINTS);
    l->points[l->point_count] = (point){x + wobble(l), y + wobble(l), z + wobble(l), r};
    l->ids[l->id_count++] = l->point_count++;
    l->start[l->cell_count] = l->id_count;
}

/* The trunk: along z from 0 to `to`, every half unit, radius 2. */
static void trunk(lines *l, double to)
{
    for (int k = 0; 0.5 * k <= to; k++) add(l, 0, 0, 0.5 * k, 2);
}

/* A branch from (0, 0, z) leaving along the unit (dx, dy, 0.8), every half
 * unit after its start for 10 units, radius 1.5. */
static void branch(lines *l, double z, double dx, double dy)
{
    for (int k = 1; k <= 20; k++) add(l, 0.5 * k * dx, 0.5 * k * dy, z + 0.5 * k * 0.8, 1.5);
}

static tg_polylines make(const lines *l)
{
    tg_polylines pl;
    memset(&pl, 0, sizeof pl);
    pl.point_count = l->point_count;
    pl.points = malloc(3 * l->point_count * sizeof(double));
    pl.cell_count = l->cell_count;
    pl.cell_start = malloc((l->cell_count + 1) * sizeof(size_t));
    pl.cell_points = malloc(l->id_count * sizeof(size_t));
    assert_non_null(pl.points), assert_non_null(pl.cell_start), assert_non_null(pl.cell_points);
    memcpy(pl.cell_start, l->start, (l->cell_count + 1) * sizeof(size_t));
    memcpy(pl.cell_points, l->ids, l->id_count * sizeof(size_t));
    tg_poly_array *r = tg_polylines_add_array(&pl, 0, "MaximumInscribedSphereRadius", 28, 1, l->point_count);
    assert_non_null(r);
    for (size_t i = 0; i < l->point_count; i++) {
        pl.points[3 * i] = l->points[i].x, pl.points[3 * i + 1] = l->points[i].y, pl.points[3 * i + 2] = l->points[i].z;
        r->values[i] = l->points[i].r;
    }
    return pl;
}

static tg_centreline to_centreline(const lines *l, tg_polylines_result *res)
{
    tg_polylines pl = make(l);
    tg_polylines_options opt = {0};
    tg_centreline c;
    tg_error err;
    if (tg_polylines_to_centreline(&pl, "v.vtp", &opt, &c, res, &err) != 0) fail_msg("%s", err.message);
    tg_polylines_free(&pl);
    return c;
}

static const tg_row *row_of(const tg_centreline *c, size_t path, size_t row) { return &c->rows[c->paths[path].first + row]; }

/* Path `later` starts exactly on row `row` of path `earlier`. */
static void expect_start_on(const tg_centreline *c, size_t later, size_t earlier, size_t row)
{
    const tg_row *a = row_of(c, later, 0), *b = row_of(c, earlier, row);
    print_message("path %zu starts at (%g, %g, %g), path %zu row %zu is (%g, %g, %g)\n", later + 1, a->x, a->y, a->z, earlier + 1, row + 1, b->x,
                  b->y, b->z);
    assert_true(a->x == b->x && a->y == b->y && a->z == b->z && a->major == b->major);
}

/* The tree has these junctions, each of 3 branches on path p at row r. */
static void expect_junctions(const tg_centreline *c, size_t count, const size_t *paths, const size_t *rows)
{
    tg_tree t;
    tg_error err;
    assert_int_equal(tg_tree_build(c, "v.vtp", &t, &err), 0);
    assert_int_equal(t.junction_count, count);
    assert_int_equal(t.nodes[t.root].degree, 1);  /* the inlet: an end, no longer where the lines meet */
    for (size_t j = 0; j < count; j++) {
        char name[TG_NODE_NAME];
        snprintf(name, sizeof name, "J%zu", j + 1);
        size_t n = tg_tree_find(&t, name);
        assert_int_not_equal(n, TG_NO_NODE);
        assert_int_equal(t.nodes[n].path, paths[j]);
        assert_int_equal(t.nodes[n].row, rows[j]);
        assert_int_equal(t.nodes[n].degree, 3);
    }
    tg_tree_free(&t);
}

/* Capped, marks off, junctions joined: one closed manifold surface. */
static void expect_closed(const tg_centreline *c, size_t junctions)
{
    tg_tube_options o = tg_tube_defaults(c);
    o.caps = TG_CAPS_ROUND;  /* --caps on */
    o.marks = 0;
    o.junctions = 1;
    tg_tube t = tg_test_build(c, o);
    char why[200] = "";
    int ok = tg_closed_manifold(t.positions, t.vertex_count, t.indices, t.triangle_count, why, sizeof why);
    print_message("%zu junctions joined, %zu left; %s\n", t.junctions, t.unjoined, ok ? "closed" : why);
    assert_int_equal(t.junctions, junctions);
    assert_int_equal(t.unjoined, 0);
    assert_true(ok);
    tg_tube_free(&t);
}

/* Two outlets: the trunk to z = 20 (rows 0 to 40) in both, then each its way. */
static void two_outlets(lines *l)
{
    begin_cell(l), trunk(l, 20), branch(l, 20, 0.6, 0);
    begin_cell(l), trunk(l, 20), branch(l, 20, -0.6, 0);
}

static void expect_two_outlets_joined(const lines *l)
{
    tg_polylines_result res;
    tg_centreline c = to_centreline(l, &res);
    assert_int_equal(c.path_count, 2);
    assert_int_equal(res.shared_lines, 2);
    assert_int_equal(c.paths[0].count, 41 + 20);
    assert_int_equal(c.paths[1].count, 1 + 20);  /* the meeting row, then its own branch */
    expect_start_on(&c, 1, 0, 40);
    assert_true(row_of(&c, 1, 1)->x < 0);
    expect_junctions(&c, 1, (size_t[]){0}, (size_t[]){40});
    expect_closed(&c, 1);
    tg_centreline_free(&c);
}

static void test_a_trunk_shared_exactly(void **state)
{
    (void)state;
    lines l = {0};
    two_outlets(&l);
    expect_two_outlets_joined(&l);
    /* The same with the second cell using the first's trunk points. */
    lines same = {0};
    begin_cell(&same), trunk(&same, 20), branch(&same, 20, 0.6, 0);
    begin_cell(&same);
    for (size_t k = 0; k <= 40; k++) same.ids[same.id_count++] = k;
    same.start[same.cell_count] = same.id_count;
    branch(&same, 20, -0.6, 0);
    expect_two_outlets_joined(&same);
}

static void test_a_trunk_shared_nearly(void **state)
{
    (void)state;
    /* Off by up to 0.003 in each coordinate: two lines' points at most
     * 0.0104 apart, under 1% of the radius 2. */
    lines l = {.seed = 2003, .jitter = 0.003};
    two_outlets(&l);
    expect_two_outlets_joined(&l);
    /* Off by up to 0.05, more than the tolerance: nothing shared. */
    lines far = {.seed = 2003, .jitter = 0.05};
    two_outlets(&far);
    tg_polylines_result res;
    tg_centreline c = to_centreline(&far, &res);
    assert_int_equal(res.shared_lines, 0);
    assert_int_equal(c.paths[1].count, 61);
    tg_centreline_free(&c);
}

static void test_three_outlets(void **state)
{
    (void)state;
    /* Line 1 leaves at z = 20; lines 2 and 3 go on together to z = 40 (20
     * units on: the junction pieces need room, ten at this radius are
     * not enough to join both). */
    lines l = {.seed = 7, .jitter = 0.002};
    begin_cell(&l), trunk(&l, 20), branch(&l, 20, 0.6, 0);
    begin_cell(&l), trunk(&l, 40), branch(&l, 40, 0, 0.6);
    begin_cell(&l), trunk(&l, 40), branch(&l, 40, 0, -0.6);
    tg_polylines_result res;
    tg_centreline c = to_centreline(&l, &res);
    assert_int_equal(c.path_count, 3);
    assert_int_equal(res.shared_lines, 3);
    assert_int_equal(c.paths[1].count, 1 + 40 + 20);  /* from z = 20: the trunk on to 40, then its branch */
    assert_int_equal(c.paths[2].count, 1 + 20);
    expect_start_on(&c, 1, 0, 40);
    expect_start_on(&c, 2, 1, 40);  /* on the second line, which it runs along the longest */
    expect_junctions(&c, 2, (size_t[]){0, 1}, (size_t[]){40, 40});
    expect_closed(&c, 2);
    tg_centreline_free(&c);
}

static void test_lines_sharing_only_their_first_point(void **state)
{
    (void)state;
    lines l = {0};
    begin_cell(&l), add(&l, 0, 0, 0, 2), branch(&l, 0, 0.6, 0);
    begin_cell(&l), add(&l, 0, 0, 0, 2), branch(&l, 0, -0.6, 0);
    tg_polylines_result res;
    tg_centreline c = to_centreline(&l, &res);
    assert_int_equal(res.shared_lines, 0);
    assert_int_equal(c.path_count, 2);
    for (size_t p = 0; p < 2; p++) {
        assert_int_equal(c.paths[p].count, 21);
        for (size_t k = 0; k < 21; k++) {
            const point *q = &l.points[l.ids[l.start[p] + k]];
            assert_true(row_of(&c, p, k)->x == q->x && row_of(&c, p, k)->z == q->z);
        }
    }
    tg_tree t;
    tg_error err;
    assert_int_equal(tg_tree_build(&c, "v.vtp", &t, &err), 0);
    assert_int_equal(t.nodes[t.root].degree, 2);  /* the two lines meet at the inlet, as before */
    assert_int_equal(t.junction_count, 0);
    tg_tree_free(&t);
    tg_centreline_free(&c);
}

static void test_a_line_repeated_whole(void **state)
{
    (void)state;
    lines l = {.seed = 11, .jitter = 0.002};
    begin_cell(&l), trunk(&l, 20), branch(&l, 20, 0.6, 0);
    begin_cell(&l), trunk(&l, 20);  /* all of it along the first */
    tg_polylines_result res;
    tg_centreline c = to_centreline(&l, &res);
    assert_int_equal(c.path_count, 1);
    assert_int_equal(res.shared_lines, 2);
    assert_int_equal(res.cells_used, 1);
    tg_centreline_free(&c);
}

/* The two outlets written as VTK XML, for 3dgen info. */
static void write_vtp(const lines *l, const char *path)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n<PolyData>\n"
               "<Piece NumberOfPoints=\"%zu\" NumberOfLines=\"%zu\">\n<PointData>\n"
               "<DataArray type=\"Float64\" Name=\"MaximumInscribedSphereRadius\" format=\"ascii\">\n",
            l->point_count, l->cell_count);
    for (size_t i = 0; i < l->point_count; i++) fprintf(f, "%.17g\n", l->points[i].r);
    fprintf(f, "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (size_t i = 0; i < l->point_count; i++) fprintf(f, "%.17g %.17g %.17g\n", l->points[i].x, l->points[i].y, l->points[i].z);
    fprintf(f, "</DataArray>\n</Points>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for (size_t i = 0; i < l->id_count; i++) fprintf(f, "%zu\n", l->ids[i]);
    fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (size_t c = 1; c <= l->cell_count; c++) fprintf(f, "%zu\n", l->start[c]);
    fprintf(f, "</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    assert_int_equal(fclose(f), 0);
}

static void test_info_says_so(void **state)
{
    (void)state;
    lines l = {.seed = 5, .jitter = 0.003};
    two_outlets(&l);
    assert_int_equal(system("mkdir -p " OUT), 0);
    write_vtp(&l, OUT "/two.vtp");
    assert_int_equal(tg_run_3dgen(OUT, "info " OUT "/two.vtp", NULL, 0), 0);
    char *text = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(text);
    assert_non_null(strstr(text, "shared trunk: 2 lines sharing a trunk (their shared rows kept once"));
    assert_non_null(strstr(text, "  J1          path 1 row 41 "));
    assert_non_null(strstr(text, "junctions:    1 joined, 0 left as separate tubes\n"));
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_trunk_shared_exactly),
        cmocka_unit_test(test_a_trunk_shared_nearly),
        cmocka_unit_test(test_three_outlets),
        cmocka_unit_test(test_lines_sharing_only_their_first_point),
        cmocka_unit_test(test_a_line_repeated_whole),
        cmocka_unit_test(test_info_says_so),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
