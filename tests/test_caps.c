/* Caps (tg_tube_options.caps, src/model/tube_caps.c): a capped tube is
 * closed and manifold, winds one way round, its caps' normals follow the
 * wall's, junctions stay open, and the size the build promised is the one
 * it makes. The pictures of caps: test_caps_view.c. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"

static const float *position(const tg_tube *t, size_t i) { return t->positions + 3 * i; }

static void expect_closed(const tg_tube *t, size_t count, const char *what)
{
    char why[200] = "";
    if (!tg_closed_manifold(t->positions, t->vertex_count, t->indices, count, why, sizeof why)) fail_msg("%s: %s", what, why);
}

/* A quarter circle of radius 5 in the YZ plane in the thesis's revised
 * format (x y z angle major minor r g b), each ring square to the path:
 * elliptic rings in the seed geometry that do not fold. */
static tg_centreline elliptic_arc(void)
{
    char text[2048];
    size_t used = 0;
    for (int i = 0; i <= 10; i++) {
        double phi = 9.0 * i * acos(-1.0) / 180.0;
        used += (size_t)snprintf(text + used, sizeof text - used, "0 %.9f %.9f %.9f 0.6 0.4 0.9 0.5 0.3\n", 5 * sin(phi),
                                 5 * (1 - cos(phi)), 9.0 * i - 90.0);
    }
    return tg_test_parse(text);
}

/* With caps, the wall and the caps (the marks are patches of their own)
 * are closed and manifold: single paths and data/network.txt, seed and
 * auto geometry, flat and round, with shared ring vertices and with each
 * segment's own (seed normals, segment colours), at a few side counts;
 * with the marks off the whole mesh is. Without caps it is not. (The
 * thesis models are not manifold with or without caps: the rows either
 * side of a corner row are half a unit from it, as far as the radius, so
 * their rings share the vertex on the corner's inner side, in either
 * geometry, and the wall folds to an edge there.) */
static void test_capped_meshes_are_closed(void **state)
{
    (void)state;
    static const struct { const char *file; tg_geometry geometry; } cases[] = {
        {NULL, TG_GEOMETRY_SEED},  /* elliptic_arc */
        {NULL, TG_GEOMETRY_AUTO},
        {"data/network.txt", TG_GEOMETRY_AUTO},
        {"data/network.txt", TG_GEOMETRY_SEED},
    };
    static const int sides[] = {3, 4, 24, 360};
    char what[200];
    for (size_t f = 0; f < sizeof cases / sizeof cases[0]; f++) {
        tg_centreline c = cases[f].file ? tg_test_load(cases[f].file) : elliptic_arc();
        for (int k = 0; k < 4; k++)
            for (int shape = TG_CAPS_FLAT; shape <= TG_CAPS_ROUND; shape++) {
                tg_tube_options o = tg_tube_defaults(&c);
                o.geometry = cases[f].geometry;
                o.sides = sides[k], o.caps = (tg_caps)shape;
                o.normals = k == 1 ? TG_NORMALS_SEED : TG_NORMALS_SMOOTH, o.ring_colors = k != 2;
                o.marks = k != 3;
                tg_tube t = tg_test_build(&c, o);
                snprintf(what, sizeof what, "%s, %s geometry, %d sides, %s caps", cases[f].file ? cases[f].file : "the arc",
                         cases[f].geometry == TG_GEOMETRY_AUTO ? "auto" : "seed", sides[k], shape == TG_CAPS_FLAT ? "flat" : "round");
                assert_true(t.cap_triangles > 0);
                expect_closed(&t, o.marks ? t.wall_triangles + t.cap_triangles : t.triangle_count, what);
                tg_tube_free(&t);
            }
        tg_tube_options o = tg_tube_defaults(&c);
        o.geometry = cases[f].geometry;
        tg_tube open = tg_test_build(&c, o);
        char why[200];
        assert_int_equal(open.cap_triangles, 0);
        assert_false(tg_closed_manifold(open.positions, open.vertex_count, open.indices, open.wall_triangles, why, sizeof why));
        tg_tube_free(&open);
        tg_centreline_free(&c);
    }
}

/* What tg_tube_triangle_count and the mesh's size promise is what the
 * build makes: a cap of R rings has R n + 1 vertices and (R - 1) 2n + n
 * triangles, R = 1 flat, n / 4 from 2 to 8 round; every cap a chunk of
 * its own, after the wall's and before the marks'. */
static void test_cap_counts(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model3.txt");
    static const int sides[] = {3, 12, 24, 360};
    static const int round_rings[] = {2, 3, 6, 8};
    for (int k = 0; k < 4; k++)
        for (int shape = TG_CAPS_OFF; shape <= TG_CAPS_ROUND; shape++) {
            tg_tube_options o = tg_tube_defaults(&c);
            o.sides = sides[k], o.caps = (tg_caps)shape;
            tg_tube t = tg_test_build(&c, o), plain;
            o.caps = TG_CAPS_OFF;
            plain = tg_test_build(&c, o);
            size_t n = (size_t)sides[k], rings = shape == TG_CAPS_OFF ? 0 : shape == TG_CAPS_FLAT ? 1 : (size_t)round_rings[k];
            size_t caps = shape == TG_CAPS_OFF ? 0 : 2, cap_vertices = rings * n + 1, cap_triangles = rings ? (rings - 1) * 2 * n + n : 0;
            assert_int_equal(t.vertex_count, plain.vertex_count + caps * cap_vertices);
            assert_int_equal(t.cap_triangles, caps * cap_triangles);
            assert_int_equal(t.triangle_count, plain.triangle_count + t.cap_triangles);
            assert_int_equal(t.wall_triangles, plain.wall_triangles);
            o.caps = (tg_caps)shape;
            assert_int_equal(tg_tube_triangle_count(&c, &o), t.triangle_count);
            assert_int_equal(t.chunk_count, plain.chunk_count + caps);
            size_t wall_chunks = plain.chunk_count - 1;  /* the marks' is the last */
            for (size_t i = 0; i < caps; i++) {
                const tg_chunk *cap = &t.chunks[wall_chunks + i];
                assert_int_equal(cap->cap, (int)i + 1);
                assert_int_equal(cap->cap_rings, (int)rings);
                assert_int_equal(cap->vertex_count, cap_vertices);
                assert_int_equal(cap->first_triangle, t.wall_triangles + i * cap_triangles);
                assert_int_equal(t.chunks[cap->cap_wall].capped & (int)(i + 1), (int)(i + 1));
                assert_int_equal(cap->cap_wall, i ? wall_chunks - 1 : 0);
            }
            assert_int_equal(t.chunks[t.chunk_count - 1].first_triangle, t.wall_triangles + t.cap_triangles);
            /* Without caps, not a bit of the mesh changes. */
            if (shape == TG_CAPS_OFF) {
                assert_memory_equal(t.positions, plain.positions, 3 * t.vertex_count * sizeof(float));
                assert_memory_equal(t.indices, plain.indices, 3 * t.triangle_count * sizeof(uint32_t));
            }
            tg_tube_free(&t);
            tg_tube_free(&plain);
        }
    tg_centreline_free(&c);
}

/* The path of a cap: the one whose wall holds the end ring it closes. */
static size_t cap_path(const tg_tube *t, const tg_chunk *cap)
{
    size_t tri = t->chunks[cap->cap_wall].first_triangle;
    for (size_t p = 0; p < t->path_count; p++)
        if (tri >= t->path_triangles[p] && tri < t->path_triangles[p + 1]) return p;
    fail_msg("no path holds the cap's wall");
    return 0;
}

/* Ends at another row's centre stay open: three paths from one point
 * (SWC and VTK branch points), a loop back to its first row, an end on
 * the middle of another path. The other ends are closed, one cap each. */
static void test_junctions_stay_open(void **state)
{
    (void)state;
    tg_centreline c = tg_test_parse("0 0 0 1\n6 0 0 1\n\n"
                            "6 0 0 1\n12 4 0 1\n\n"
                            "6 0 0 1\n12 -4 0 1\n\n"
                            "0 20 0 1\n6 20 0 1\n6 26 0 1\n0 20 0 1\n\n"
                            "30 0 0 1\n30 6 0 1\n\n"
                            "26 6 0 1\n30 6 0 1\n34 6 0 1\n");
    assert_int_equal(c.path_count, 6);
    static const int expected[6] = {1, 2, 2, 0, 1, 3};  /* bit 0: the first row closed, bit 1: the last */
    for (int shape = TG_CAPS_FLAT; shape <= TG_CAPS_ROUND; shape++) {
        tg_tube_options o = tg_tube_defaults(&c);
        o.sides = 24, o.caps = (tg_caps)shape;
        tg_tube t = tg_test_build(&c, o);
        int found[6] = {0};
        size_t caps = 0;
        for (size_t i = 0; i < t.chunk_count; i++)
            if (t.chunks[i].cap) found[cap_path(&t, &t.chunks[i])] |= t.chunks[i].cap, caps++;
        assert_int_equal(caps, 6);
        for (int p = 0; p < 6; p++) assert_int_equal(found[p], expected[p]);
        tg_tube_free(&t);
    }
    tg_centreline_free(&c);
}

/* Sign of the face normal (b - a) x (c - a) of triangle i against the normal
 * stored at its first vertex. */
static int facing(const tg_tube *t, size_t i)
{
    const uint32_t *x = t->indices + 3 * i;
    const float *a = position(t, x[0]), *b = position(t, x[1]), *c = position(t, x[2]), *n = t->normals + 3 * x[0];
    double u[3], v[3], d = 0;
    for (int k = 0; k < 3; k++) u[k] = b[k] - a[k], v[k] = c[k] - a[k];
    double f[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (int k = 0; k < 3; k++) d += f[k] * n[k];
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

/* Smooth normals point out of the tube on the caps as on the wall: away
 * from the end row's centre on a dome (its rim the wall's very normals),
 * out of the end on a disc; and so every cap face winds the way the
 * wall's faces do against their normals. The thesis's normals, into the
 * tube for this data, are on the same side of the caps' faces as of the
 * wall's. Colour: the end row's. */
static void test_cap_normals_follow_the_wall(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model3.txt");
    int smooth_side = 0;
    for (int variant = 0; variant < 4; variant++) {
        tg_tube_options o = tg_tube_defaults(&c);
        o.sides = 24, o.caps = variant % 2 ? TG_CAPS_ROUND : TG_CAPS_FLAT, o.marks = 0;
        if (variant >= 2) o.normals = TG_NORMALS_SEED;
        tg_tube t = tg_test_build(&c, o);
        int wall_side = facing(&t, 0), n = t.sides;
        assert_int_not_equal(wall_side, 0);
        if (variant == 0) smooth_side = wall_side;
        assert_int_equal(wall_side, variant >= 2 ? -smooth_side : smooth_side);
        for (size_t i = 0; i < t.chunk_count; i++) {
            const tg_chunk *cap = &t.chunks[i], *wall = &t.chunks[cap->cap_wall];
            if (!cap->cap) continue;
            const tg_row *end = &c.rows[cap->cap == 1 ? 0 : c.row_count - 1], *inner = cap->cap == 1 ? end + 1 : end - 1;
            double out[3] = {end->x - inner->x, end->y - inner->y, end->z - inner->z};
            size_t ring = cap->cap == 1 ? wall->first_vertex : wall->first_vertex + (size_t)wall->segments * (size_t)n;
            for (size_t v = cap->first_vertex; v < cap->first_vertex + cap->vertex_count; v++) {
                const float *p = position(&t, v), *nm = t.normals + 3 * v, *rgb = t.colors + 4 * v;
                double from_centre[3] = {p[0] - end->x, p[1] - end->y, p[2] - end->z}, along = 0, radial = 0;
                for (int k = 0; k < 3; k++) along += nm[k] * out[k], radial += nm[k] * from_centre[k];
                assert_true(fabs(sqrt(nm[0] * nm[0] + nm[1] * nm[1] + nm[2] * nm[2]) - 1) < 1e-5);
                if (variant == 1) assert_true(radial > 0);
                if (variant == 0) assert_true(along > 0);
                assert_true(rgb[0] == end->r && rgb[1] == end->g && rgb[2] == end->b);
            }
            if (variant == 1)
                assert_memory_equal(t.normals + 3 * cap->first_vertex, t.normals + 3 * ring, 3 * (size_t)n * sizeof(float));
            for (size_t k = 0; k < cap->triangle_count; k++) assert_int_equal(facing(&t, cap->first_triangle + k), wall_side);
        }
        tg_tube_free(&t);
    }
    tg_centreline_free(&c);
}

#define OUT "build/test-output/caps"

/* A binary STL file's triangles as a mesh of 3 vertices each. */
static void read_stl(const char *path, float **positions, uint32_t **indices, size_t *triangles)
{
    size_t size;
    char *data = tg_read_text(path, &size);
    assert_non_null(data);
    assert_true(size >= 84);
    const unsigned char *u = (const unsigned char *)data + 80;
    *triangles = (size_t)u[0] | (size_t)u[1] << 8 | (size_t)u[2] << 16 | (size_t)u[3] << 24;
    assert_int_equal(size, 84 + 50 * *triangles);
    *positions = malloc(9 * *triangles * sizeof(float) + 1);
    *indices = malloc(3 * *triangles * sizeof(uint32_t) + 1);
    assert_non_null(*positions);
    assert_non_null(*indices);
    for (size_t i = 0; i < *triangles; i++)
        for (int k = 0; k < 9; k++) {
            const unsigned char *b = (const unsigned char *)data + 84 + 50 * i + 12 + 4 * (size_t)k;  /* after the normal */
            uint32_t bits = (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
            memcpy(*positions + 9 * i + (size_t)k, &bits, sizeof bits);
            if (k % 3 == 0) (*indices)[3 * i + (size_t)k / 3] = (uint32_t)(3 * i + (size_t)k / 3);
        }
    free(data);
}

static int stl_closed(const char *path)
{
    float *positions;
    uint32_t *indices;
    size_t triangles;
    char why[200] = "";
    read_stl(path, &positions, &indices, &triangles);
    int closed = tg_closed_manifold(positions, 3 * triangles, indices, triangles, why, sizeof why);
    free(positions);
    free(indices);
    return closed;
}

/* Through the command: the exported STL of the capped network (its
 * triangles' corners welded where they meet) is closed, with the marks
 * off and either cap; without caps it is not; --caps off writes the very
 * bytes no --caps does; info counts the caps' triangles; explain names a
 * cap's triangle. */
static void test_command_line_caps(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT), 0);
    tg_expect_3dgen(OUT, "export data/network.txt --caps on --marks off -o " OUT "/round.stl", 0, "");
    tg_expect_3dgen(OUT, "export data/network.txt --caps flat --marks off --sides 24 -o " OUT "/flat.stl", 0, "");
    tg_expect_3dgen(OUT, "export data/network.txt --marks off -o " OUT "/open.stl", 0, "");
    assert_true(stl_closed(OUT "/round.stl"));
    assert_true(stl_closed(OUT "/flat.stl"));
    assert_false(stl_closed(OUT "/open.stl"));
    tg_expect_3dgen(OUT, "export data/model2.txt --caps off -o " OUT "/off.ply", 0, "");
    tg_expect_3dgen(OUT, "export data/model2.txt -o " OUT "/plain.ply", 0, "");
    size_t a, b;
    char *off = tg_read_text(OUT "/off.ply", &a), *plain = tg_read_text(OUT "/plain.ply", &b);
    assert_non_null(off);
    assert_non_null(plain);
    assert_int_equal(a, b);
    assert_memory_equal(off, plain, a);
    free(off);
    free(plain);
    tg_expect_3dgen(OUT, "info data/network.txt --caps flat --sides 24", 0, "");
    char *info = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(info);
    assert_non_null(strstr(info, "mesh:         1124 vertices, 1758 triangles (1536 wall, 192 in caps, 30 in marks)\n"));
    free(info);
    tg_expect_3dgen(OUT, "explain data/network.txt --caps on --lod off --eye 11.6,7.2,0.9 --aim 11,6,0 --size 300x300 --pixel 150,150",
                    0, "");
    char *story = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(story);
    assert_non_null(strstr(story, "\ntriangle 31568 of the mesh: the cap on path 1's last row (row 6), side 125 of 360\n"));
    free(story);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_capped_meshes_are_closed),
        cmocka_unit_test(test_cap_counts),
        cmocka_unit_test(test_junctions_stay_open),
        cmocka_unit_test(test_cap_normals_follow_the_wall),
        cmocka_unit_test(test_command_line_caps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
