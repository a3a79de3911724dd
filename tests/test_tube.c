/* Tube meshes: the thesis equations, counts, normals, and the auto
 * geometry's frames and mitres. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "model/rings.h"

static tg_vec3 vertex(const tg_tube *t, size_t i)
{
    return tg_v3(t->positions[3 * i], t->positions[3 * i + 1], t->positions[3 * i + 2]);
}

static tg_vec3 normal(const tg_tube *t, size_t i)
{
    return tg_v3(t->normals[3 * i], t->normals[3 * i + 1], t->normals[3 * i + 2]);
}

/* Seed geometry, thesis normals: quad k of segment s has vertices
 * a, b (ring s at k, k+1 degrees) and c, d (ring s+1 at k+1, k), where a ring
 * point is P + r cos(phi) X + r sin(phi) (cos(theta) Y + sin(theta) Z). */
static void test_model2_vertices_follow_thesis_equations(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model2.txt");
    tg_tube_options o = tg_tube_defaults(&c);
    o.normals = TG_NORMALS_SEED;
    o.marks = 0;
    tg_tube t = tg_test_build(&c, o);
    assert_int_equal(t.triangle_count, 27 * 360 * 2);
    assert_int_equal(t.vertex_count, 27 * 360 * 4);
    double worst = 0;
    for (size_t s = 0; s < 27; s++)
        for (int k = 0; k < 360; k++) {
            const tg_row *rows[4] = {&c.rows[s], &c.rows[s], &c.rows[s + 1], &c.rows[s + 1]};
            int phi[4] = {k, k + 1, k + 1, k};
            for (int v = 0; v < 4; v++) {
                double a = phi[v] * acos(-1.0) / 180, th = rows[v]->angle * acos(-1.0) / 180, r = rows[v]->major;
                double ex = rows[v]->x + r * cos(a), ey = rows[v]->y + r * sin(a) * cos(th),
                       ez = rows[v]->z + r * sin(a) * sin(th);
                tg_vec3 p = vertex(&t, (s * 360 + (size_t)k) * 4 + (size_t)v);
                double d = fabs(p.x - ex) + fabs(p.y - ey) + fabs(p.z - ez);
                if (d > worst) worst = d;
            }
        }
    if (worst > 3e-6) fail_msg("largest difference %g", worst);
    /* One normal per quad, unit length, pointing into the tube for this
     * data; the last segment's are the program's NaN, stored as zero. */
    for (size_t q = 0; q < 27 * 360; q++) {
        tg_vec3 n = normal(&t, 4 * q);
        assert_true(q < 26 * 360 ? fabsf(tg_v3_length(n) - 1) < 1e-5f : tg_v3_length(n) == 0.0f);
        for (int v = 1; v < 4; v++) assert_memory_equal(&t.normals[3 * (4 * q + v)], &t.normals[3 * 4 * q], 12);
    }
    tg_vec3 n0 = normal(&t, 0);  /* quad 0 of segment 0: the vertex is at +x */
    assert_true(n0.x < -0.99f);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* Rows in reverse order: the thesis normals flip (its dark gullet); smooth
 * normals point out of the tube either way. */
static void check_outward(const tg_tube *t, const tg_centreline *c, int expect_out, size_t allowed)
{
    (void)c;
    size_t n = t->wall_triangles * 3, outward = 0, total = 0;
    for (size_t i = 0; i < n; i += 3) {
        uint32_t v = t->indices[i];
        /* The outward direction from the axis: the vertex minus its ring centre
         * is not stored; use the triangle's own centroid against the face. */
        tg_vec3 p = vertex(t, v), q = vertex(t, t->indices[i + 1]), r = vertex(t, t->indices[i + 2]);
        tg_vec3 face = tg_v3_cross(tg_v3_sub(q, p), tg_v3_sub(r, p));
        if (tg_v3_length(face) < 1e-9f || tg_v3_length(normal(t, v)) == 0.0f) continue;  /* seed: the last segment */
        total++;
        outward += (tg_v3_dot(face, normal(t, v)) > 0) == (expect_out != 0);
    }
    assert_true(total > 0);
    assert_int_equal(total - outward, allowed);
}

static void test_normals_orientation_for_both_row_orders(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model3.txt");
    tg_centreline rev = tg_test_load("data/model3.txt");
    for (size_t i = 0; i < rev.row_count; i++) rev.rows[i] = c.rows[c.row_count - 1 - i];
    for (size_t i = 0; i < rev.row_count; i++) rev.rows[i].angle = c.rows[c.row_count - 1 - i].angle;
    tg_tube_options o = tg_tube_defaults(&c);
    o.marks = 0;
    /* Smooth: every wall vertex normal is unit and points away from the
     * tube's axis, for both orders. */
    for (int order = 0; order < 2; order++) {
        const tg_centreline *src = order ? &rev : &c;
        tg_tube t = tg_test_build(src, o);
        for (size_t i = 0; i < t.vertex_count; i++) {
            tg_vec3 n = normal(&t, i), p = vertex(&t, i);
            assert_true(fabsf(tg_v3_length(n) - 1) < 1e-5f);
            size_t ring = i / 360;
            const tg_row *row = &src->rows[ring];
            tg_vec3 out = tg_v3_sub(p, tg_v3((float)row->x, (float)row->y, (float)row->z));
            assert_true(tg_v3_dot(n, out) > 0);
        }
        tg_tube_free(&t);
    }
    /* Thesis normals: the face winding is consistent, so the normals agree
     * with the faces one way for the sample order and the other way reversed. */
    o.normals = TG_NORMALS_SEED;
    tg_tube a = tg_test_build(&c, o), b = tg_test_build(&rev, o);
    tg_vec3 na = normal(&a, 0), nb = normal(&b, 0);
    tg_vec3 pa = vertex(&a, 0), pb = vertex(&b, 0);
    tg_vec3 ca = tg_v3((float)c.rows[0].x, (float)c.rows[0].y, (float)c.rows[0].z);
    tg_vec3 cb = tg_v3((float)rev.rows[0].x, (float)rev.rows[0].y, (float)rev.rows[0].z);
    assert_true(tg_v3_dot(na, tg_v3_sub(pa, ca)) < 0);  /* into the tube */
    assert_true(tg_v3_dot(nb, tg_v3_sub(pb, cb)) > 0);  /* reversed data: out of it */
    /* All but two quads (at 89 and 90 degrees) of each segment leading
     * into one of Model 3's two mitre rows, where the next segment's faces
     * turn the summed normal past the wall's plane: the thesis's normals
     * do that too. */
    check_outward(&a, &c, 0, 4);
    tg_tube_free(&a);
    tg_tube_free(&b);
    tg_centreline_free(&c);
    tg_centreline_free(&rev);
}

/* Face normal (a - c) x (a - b) of side k between rings r0 and r1 of the
 * seed geometry, from the thesis's equations (program-facts.md). */
static tg_vec3 thesis_face(const tg_row *r0, const tg_row *r1, int k)
{
    double pi = acos(-1.0), p[3][3];
    const tg_row *rows[3] = {r0, r0, r1};
    int phi[3] = {k, k + 1, k + 1};
    for (int v = 0; v < 3; v++) {
        double a = phi[v] * pi / 180, th = rows[v]->angle * pi / 180, r = rows[v]->major;
        p[v][0] = rows[v]->x + r * cos(a), p[v][1] = rows[v]->y + r * sin(a) * cos(th), p[v][2] = rows[v]->z + r * sin(a) * sin(th);
    }
    double u[3] = {p[0][0] - p[2][0], p[0][1] - p[2][1], p[0][2] - p[2][2]};
    double w[3] = {p[0][0] - p[1][0], p[0][1] - p[1][1], p[0][2] - p[1][2]};
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    return tg_v3((float)(n[0] / len), (float)(n[1] / len), (float)(n[2] / len));
}

/* The seed normal of quad k of segment s is the normalised sum of the face
 * normals of quads k-1 and k of segment s and of the NEXT segment s+1 (the
 * thesis's myblock reads lines psn and psn+1 of its normals file). At the
 * bends of Model 2 the previous and the next segment differ, so summing the
 * previous one's would fail here. */
static void test_seed_normals_sum_this_and_the_next_segment(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model2.txt");
    tg_tube_options o = tg_tube_defaults(&c);
    o.normals = TG_NORMALS_SEED, o.ring_colors = 0, o.marks = 0;
    tg_tube t = tg_test_build(&c, o);
    double worst = 0;
    for (size_t s = 0; s + 1 < 27; s++)
        for (int k = 0; k < 360; k++) {
            int g = (k + 359) % 360;
            tg_vec3 sum = tg_v3_add(tg_v3_add(thesis_face(&c.rows[s], &c.rows[s + 1], g), thesis_face(&c.rows[s], &c.rows[s + 1], k)),
                                    tg_v3_add(thesis_face(&c.rows[s + 1], &c.rows[s + 2], g),
                                              thesis_face(&c.rows[s + 1], &c.rows[s + 2], k)));
            tg_vec3 d = tg_v3_sub(tg_v3_normalize(sum), normal(&t, (s * 360 + (size_t)k) * 4));
            if (tg_v3_length(d) > worst) worst = tg_v3_length(d);
        }
    if (worst > 1e-5) fail_msg("largest difference %g", worst);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* The thesis's marks: on every second segment (1-based even, counting the
 * degenerate segment after the last row) five white quads: one left over
 * from the segment before, 184 to 185 degrees, and its own four from 181 to
 * 185 degrees, all at 0.99 of the radius. */
static void test_seed_marks_are_the_programs(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model2.txt");  /* 28 rows: 14 marked segments */
    tg_tube_options o = tg_tube_defaults(&c);
    o.normals = TG_NORMALS_SEED, o.ring_colors = 0;
    tg_tube t = tg_test_build(&c, o);
    assert_int_equal(t.triangle_count - t.wall_triangles, 14 * 5 * 2);
    assert_int_equal(tg_tube_triangle_count(&c, &o), t.triangle_count);
    size_t first = 27 * 360 * 4;  /* the marks' vertices follow the wall's */
    assert_int_equal(t.vertex_count, first + 14 * 5 * 4);
    double pi = acos(-1.0);
    for (size_t q = 0; q < 14 * 5; q++) {
        size_t s = 2 * (q / 5) + 1, own = q % 5;  /* 0-based segment of the thesis's even one */
        size_t seg = own == 0 ? s - 1 : s;
        int deg = own == 0 ? 184 : 180 + (int)own;
        const tg_row *r = &c.rows[seg];
        double a = deg * pi / 180, th = r->angle * pi / 180, f = 0.99 * r->major;
        tg_vec3 expect = tg_v3((float)(r->x + f * cos(a)), (float)(r->y + f * sin(a) * cos(th)), (float)(r->z + f * sin(a) * sin(th)));
        tg_vec3 got = vertex(&t, first + 4 * q);  /* a, the quad's first vertex */
        assert_true(tg_v3_length(tg_v3_sub(got, expect)) < 1e-5f);
        assert_true(t.colors[4 * (first + 4 * q)] == 1.0f && t.colors[4 * (first + 4 * q) + 1] == 1.0f);
    }
    /* The last marked segment is the degenerate one after row 28, and the
     * left-over patch before it lies on the last real segment: no normals. */
    assert_true(tg_v3_length(normal(&t, t.vertex_count - 1)) == 0.0f);
    assert_true(tg_v3_length(normal(&t, first)) > 0.99f);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

static void test_counts_marks_and_colours(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model2.txt");
    tg_tube_options o = tg_tube_defaults(&c);
    tg_tube t = tg_test_build(&c, o);
    /* Shared ring vertices, 2 triangles per quad, a white mark on every
     * second segment (13 of 27). */
    assert_int_equal(t.wall_triangles, 27 * 360 * 2);
    assert_int_equal(t.triangle_count, t.wall_triangles + 13 * 2);
    assert_int_equal(t.vertex_count, 28 * 360 + 13 * 4);
    assert_int_equal(tg_tube_triangle_count(&c, &o), t.triangle_count);
    assert_true(t.colors[4 * (t.vertex_count - 1)] == 1.0f && t.colors[4 * (t.vertex_count - 1) + 2] == 1.0f);
    /* A mark sits just inside the wall: 0.99 of the radius. */
    tg_vec3 m = vertex(&t, 28 * 360);
    const tg_row *r = &c.rows[1];
    float d = tg_v3_length(tg_v3_sub(m, tg_v3((float)r->x, (float)r->y, (float)r->z)));
    assert_true(fabsf(d - 0.99f * (float)r->major) < 1e-4f);
    tg_tube_free(&t);
    /* Fewer sides. */
    o.sides = 12;
    o.marks = 0;
    t = tg_test_build(&c, o);
    assert_int_equal(t.triangle_count, 27 * 12 * 2);
    assert_true(t.bounds.min.x == -0.706f || fabsf(t.bounds.min.x + 0.706f) < 1e-6f);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* Semi-axes of the ellipse centre + cos(phi) u + sin(phi) v. */
static void semi_axes(const tg_ring *r, double *small, double *large)
{
    double a = dv_dot(r->u, r->u), b = dv_dot(r->u, r->v), d = dv_dot(r->v, r->v);
    double mean = (a + d) / 2, root = sqrt((a - d) * (a - d) / 4 + b * b);
    *small = sqrt(mean - root);
    *large = sqrt(mean + root);
}

/* The auto geometry's rings of the rows as given (resampling has tests of
 * its own, tests/test_resample.c). */
static tg_ring_list auto_rings(const tg_centreline *c)
{
    tg_ring_list rings;
    assert_int_equal(tg_rings_auto(c, 120.0, 0, &rings), 0);
    return rings;
}

static void test_mitre_at_right_angle(void **state)
{
    (void)state;
    tg_centreline c = tg_test_parse("0 0 0 0.5\n0 1 0 0.5\n0 1 1 0.5\n");
    tg_ring_list rings = auto_rings(&c);
    assert_int_equal(rings.count, 3);
    double small, large;
    semi_axes(&rings.rings[1], &small, &large);
    assert_true(fabs(small - 0.5) < 1e-12 && fabs(large - 0.5 * sqrt(2.0)) < 1e-12);
    semi_axes(&rings.rings[0], &small, &large);
    assert_true(fabs(small - 0.5) < 1e-12 && fabs(large - 0.5) < 1e-12);
    tg_rings_free(&rings);
    tg_centreline_free(&c);
    /* Thesis data stores the mitre's long radius at a bend (0.706): across
     * the bend the tube keeps its 0.5. */
    c = tg_test_load("data/model2.txt");
    rings = auto_rings(&c);
    semi_axes(&rings.rings[7], &small, &large);
    assert_true(fabs(small - 0.706 / sqrt(2.0)) < 1e-9 && fabs(large - 0.706) < 1e-9);
    tg_rings_free(&rings);
    tg_centreline_free(&c);
}

static dvec3 row_point(const tg_row *r) { return dv(r->x, r->y, r->z); }

static void check_planes_bisect_and_rings_do_not_cross(const char *path)
{
    tg_centreline c = tg_test_load(path);
    tg_ring_list rings = auto_rings(&c);
    assert_int_equal(rings.count, c.row_count);  /* no sharp corners in the samples */
    for (size_t i = 1; i + 1 < c.row_count; i++) {
        dvec3 tin = dv_normalize(dv_sub(row_point(&c.rows[i]), row_point(&c.rows[i - 1])));
        dvec3 tout = dv_normalize(dv_sub(row_point(&c.rows[i + 1]), row_point(&c.rows[i])));
        dvec3 n = rings.rings[i].plane_normal;
        assert_true(fabs(dv_dot(n, tin) - dv_dot(n, tout)) < 1e-12);  /* the bisecting plane */
        assert_true(dv_dot(n, tin) > 0);
    }
    /* Ring i+1 lies wholly on the far side of ring i's plane (touching allowed). */
    for (size_t i = 0; i + 1 < rings.count; i++) {
        const tg_ring *a = &rings.rings[i], *b = &rings.rings[i + 1];
        for (int k = 0; k < 360; k++) {
            double cs = cos(k * acos(-1.0) / 180), sn = sin(k * acos(-1.0) / 180);
            dvec3 pb = dv_add(b->centre, dv_add(dv_scale(b->u, cs), dv_scale(b->v, sn)));
            dvec3 pa = dv_add(a->centre, dv_add(dv_scale(a->u, cs), dv_scale(a->v, sn)));
            assert_true(dv_dot(dv_sub(pb, a->centre), a->plane_normal) > -1e-9);
            assert_true(dv_dot(dv_sub(pa, b->centre), b->plane_normal) < 1e-9);
        }
    }
    tg_rings_free(&rings);
    tg_centreline_free(&c);
}

static void test_auto_rings_bisect_bends_and_do_not_intersect(void **state)
{
    (void)state;
    check_planes_bisect_and_rings_do_not_cross("data/model2.txt");
    check_planes_bisect_and_rings_do_not_cross("data/model3.txt");
}

static void test_straight_tube_has_no_twist_and_3d_paths_work(void **state)
{
    (void)state;
    tg_centreline c = tg_test_parse("0 0 0 1\n1 2 3 1\n2 4 6 1\n3 6 9 1\n10 20 30 1\n");
    tg_ring_list rings = auto_rings(&c);
    for (size_t i = 1; i < rings.count; i++) {
        assert_true(fabs(rings.rings[i].u.x - rings.rings[0].u.x) < 1e-12);
        assert_true(fabs(rings.rings[i].u.y - rings.rings[0].u.y) < 1e-12);
        assert_true(fabs(rings.rings[i].v.z - rings.rings[0].v.z) < 1e-12);
    }
    tg_rings_free(&rings);
    tg_centreline_free(&c);
    /* A helix: the reference vector is carried round without flips, each
     * ring across its path. */
    char text[8192] = "";
    for (int i = 0; i < 60; i++) {
        char row[128];
        snprintf(row, sizeof row, "%.6f %.6f %.6f 0.3\n", 2 * cos(i * 0.3), 2 * sin(i * 0.3), 0.2 * i);
        strcat(text, row);
    }
    c = tg_test_parse(text);
    rings = auto_rings(&c);
    for (size_t i = 1; i < rings.count; i++) {
        double du = dv_dot(dv_normalize(rings.rings[i].u), dv_normalize(rings.rings[i - 1].u));
        assert_true(du > 0.9);
        double small, large;
        semi_axes(&rings.rings[i], &small, &large);
        assert_true(fabs(small - 0.3) < 1e-6 && large < 0.3 * 1.05);
    }
    tg_rings_free(&rings);
    tg_centreline_free(&c);
}

static void test_sharp_bend_gets_a_rounded_corner(void **state)
{
    (void)state;
    /* 150 degrees: a mitre would stretch to r / cos(75) = 3.9 r. */
    tg_centreline c = tg_test_parse("0 0 0 0.2\n0 4 0 0.2\n0 0.536 2 0.2\n");
    tg_ring_list rings = auto_rings(&c);
    assert_true(rings.count > 3);
    for (size_t i = 0; i < rings.count; i++) {
        double small, large;
        semi_axes(&rings.rings[i], &small, &large);
        assert_true(large < 0.2 * 1.2);
    }
    size_t ring_count = rings.count;
    tg_rings_free(&rings);
    tg_tube_options o = tg_tube_defaults(&c);
    o.resample = 0;
    tg_tube t = tg_test_build(&c, o);
    assert_int_equal(t.wall_triangles, (ring_count - 1) * 360 * 2);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* Culling chunks partition the triangles in drawing order, each triangle's
 * vertices lie in its chunk's range, and the sphere holds them all. */
static void check_chunks(const tg_tube *t)
{
    size_t next = 0;
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        assert_int_equal(c->first_triangle, next);
        next += c->triangle_count;
        for (size_t k = 3 * c->first_triangle; k < 3 * next; k++) {
            assert_true(t->indices[k] >= c->first_vertex && t->indices[k] < c->first_vertex + c->vertex_count);
            tg_vec3 p = vertex(t, t->indices[k]);
            assert_true(tg_v3_length(tg_v3_sub(p, c->centre)) <= c->radius);
        }
    }
    assert_int_equal(next, t->triangle_count);
}

static void test_culling_chunks_cover_the_mesh(void **state)
{
    (void)state;
    const char *files[] = {"data/model2.txt", "data/network.txt"};
    for (int f = 0; f < 2; f++) {
        tg_centreline c = tg_test_load(files[f]);
        tg_tube_options o = tg_tube_defaults(&c);
        o.sides = 16;
        for (int mode = 0; mode < 3; mode++) {
            o.normals = mode == 1 ? TG_NORMALS_SEED : TG_NORMALS_SMOOTH;
            o.ring_colors = mode != 2;
            tg_tube t = tg_test_build(&c, o);
            assert_true(t.chunk_count > 1);
            check_chunks(&t);
            tg_tube_free(&t);
        }
        tg_centreline_free(&c);
    }
}

/* Rings are built in blocks as tasks: run in any order (here backwards),
 * they give the same mesh as one thread. */
static void test_mesh_is_the_same_built_in_tasks(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/digestive-3d.txt", &c, &err), 0);
    tg_tube_options o = tg_tube_defaults(&c);
    o.sides = 36;
    tg_tube serial = tg_test_build(&c, o);
    o.executor = (tg_executor){tg_run_backwards, NULL, 2};
    tg_tube tasks = tg_test_build(&c, o);
    assert_int_equal(serial.vertex_count, tasks.vertex_count);
    assert_int_equal(serial.triangle_count, tasks.triangle_count);
    assert_memory_equal(serial.positions, tasks.positions, serial.vertex_count * 3 * sizeof(float));
    assert_memory_equal(serial.normals, tasks.normals, serial.vertex_count * 3 * sizeof(float));
    assert_memory_equal(serial.colors, tasks.colors, serial.vertex_count * 4 * sizeof(float));
    assert_memory_equal(serial.indices, tasks.indices, serial.triangle_count * 3 * sizeof(uint32_t));
    tg_tube_free(&serial);
    tg_tube_free(&tasks);
    tg_centreline_free(&c);
}

/* The mesh's arrays come from the options' allocator and go back to it:
 * the same mesh as malloc's, nothing left out after tg_tube_free, and a
 * refused block at any point ends the build with the message, nothing
 * kept. */
static void test_mesh_arrays_come_from_the_allocator(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/model2.txt");
    tg_tube_options o = tg_tube_defaults(&c);
    tg_tube plain = tg_test_build(&c, o);
    tg_counted_memory m;
    o.allocator = tg_counting_allocator(&m, -1);
    tg_tube counted = tg_test_build(&c, o);
    assert_true(m.live >= 4);  /* positions, normals, colours, indices, and the coarse copies */
    assert_memory_equal(plain.positions, counted.positions, plain.vertex_count * 3 * sizeof(float));
    assert_memory_equal(plain.normals, counted.normals, plain.vertex_count * 3 * sizeof(float));
    assert_memory_equal(plain.colors, counted.colors, plain.vertex_count * 4 * sizeof(float));
    assert_memory_equal(plain.indices, counted.indices, plain.triangle_count * 3 * sizeof(uint32_t));
    const long blocks = m.given;
    tg_tube_free(&counted);
    assert_int_equal(m.live, 0);
    char expected[100];
    snprintf(expected, sizeof expected, "out of memory for a mesh of %zu triangles", plain.triangle_count);
    for (long grant = 0; grant < blocks; grant++) {
        o.allocator = tg_counting_allocator(&m, grant);
        tg_tube t;
        tg_error err;
        assert_int_equal(tg_tube_build(&c, &o, &t, &err), -1);
        assert_string_equal(err.message, expected);
        assert_int_equal(m.live, 0);
        assert_null(t.positions);
    }
    tg_tube_free(&plain);
    tg_centreline_free(&c);
}

/* tg_chunk.outward: a straight tube winds one way seen from outside, in
 * every chunk; a bend tighter than the tube is wide folds, and its chunks
 * are not vouched for (src/scene/inner_wall.c relies on both). */
static void test_chunks_know_their_outside(void **state)
{
    (void)state;
    char text[4096];
    size_t used = 0;
    for (int i = 0; i < 40; i++) used += (size_t)snprintf(text + used, sizeof text - used, "0 %d 0 0.5\n", i);
    tg_centreline c = tg_test_parse(text);
    tg_tube t = tg_test_build(&c, tg_tube_defaults(&c));
    int way = t.chunks[0].outward;
    assert_int_not_equal(way, 0);
    for (size_t i = 0; i < t.chunk_count; i++)
        if (t.chunks[i].first_triangle < t.wall_triangles) assert_int_equal(t.chunks[i].outward, way);
    tg_tube_free(&t);
    tg_centreline_free(&c);

    used = 0;  /* half a circle of radius 0.3, the tube's radius 1, its rows as given */
    for (int i = 0; i <= 16; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "%.6f %.6f 0 1\n", 0.3 * cos(3.14159265358979 * i / 16), 0.3 * sin(3.14159265358979 * i / 16));
    c = tg_test_parse(text);
    tg_tube_options o = tg_tube_defaults(&c);
    o.resample = 0;
    t = tg_test_build(&c, o);
    for (size_t i = 0; i < t.chunk_count; i++)
        if (t.chunks[i].first_triangle < t.wall_triangles) assert_int_equal(t.chunks[i].outward, 0);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* A straight path of 40 rows along y, radius 0.5, odd rows `odd` instead. */
static tg_centreline straight_path(const char *odd)
{
    char text[4096];
    size_t used = 0;
    for (int i = 0; i < 40; i++) used += (size_t)snprintf(text + used, sizeof text - used, "0 %d 0 %s\n", i, i % 2 ? odd : "0.5");
    return tg_test_parse(text);
}

/* What skipping rings would cost: nothing on a straight even tube, the
 * folds' depth where the radius alternates, a turn of the normals round
 * a bend. */
static void test_chunks_know_what_skipping_rings_costs(void **state)
{
    (void)state;
    for (int bumpy = 0; bumpy < 2; bumpy++) {
        tg_centreline c = straight_path(bumpy ? "0.6" : "0.5");
        tg_tube t = tg_test_build(&c, tg_tube_defaults(&c));
        const tg_chunk *k = &t.chunks[0];
        assert_true(k->lod_ok && k->segments == TG_CHUNK_SEGMENTS);
        for (int level = 0; level < TG_CHUNK_SKIP_LEVELS; level++) {
            if (bumpy) assert_true(fabs(k->skip_offset[level] - 0.1) < 1e-3);  /* the odd rings, 0.1 wider, are skipped */
            else assert_true(k->skip_offset[level] < 1e-5 && k->skip_turn[level] < 1e-5 && k->skip_colour[level] == 0);
        }
        tg_tube_free(&t);
        tg_centreline_free(&c);
    }
    char text[4096];
    size_t used = 0;  /* a quarter circle of radius 5 in 8 segments: skipping 7 rings turns the normals by about 0.2 */
    for (int i = 0; i <= 8; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "%.6f %.6f 0 0.5\n", 5 * cos(3.14159265358979 * i / 16),
                                 5 * sin(3.14159265358979 * i / 16));
    tg_centreline c = tg_test_parse(text);
    tg_tube t = tg_test_build(&c, tg_tube_defaults(&c));
    assert_true(t.chunks[0].skip_turn[2] > 0.1 && t.chunks[0].skip_turn[2] > t.chunks[0].skip_turn[0]);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* The level of detail's copies of every 4th and 8th wall vertex are those
 * vertices, position and normal, bit for bit. */
static void test_coarse_copies_are_the_vertices(void **state)
{
    (void)state;
    tg_centreline c = tg_test_load("data/digestive.txt");
    tg_tube t = tg_test_build(&c, tg_tube_defaults(&c));
    size_t wall = 0;
    for (size_t i = 0; i < t.chunk_count; i++)
        if (t.chunks[i].first_triangle < t.wall_triangles && t.chunks[i].first_vertex + t.chunks[i].vertex_count > wall)
            wall = t.chunks[i].first_vertex + t.chunks[i].vertex_count;
    for (int k = 0; k < 2; k++) {
        assert_int_equal(t.coarse_step[k], 4 << k);
        assert_non_null(t.coarse_positions[k]);
        size_t step = (size_t)t.coarse_step[k];
        for (size_t j = 0; j < wall / step; j++) {
            assert_memory_equal(t.coarse_positions[k] + 3 * j, t.positions + 3 * j * step, 3 * sizeof(float));
            assert_memory_equal(t.coarse_normals[k] + 3 * j, t.normals + 3 * j * step, 3 * sizeof(float));
        }
    }
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_model2_vertices_follow_thesis_equations),
        cmocka_unit_test(test_chunks_know_what_skipping_rings_costs),
        cmocka_unit_test(test_normals_orientation_for_both_row_orders),
        cmocka_unit_test(test_seed_normals_sum_this_and_the_next_segment),
        cmocka_unit_test(test_seed_marks_are_the_programs),
        cmocka_unit_test(test_counts_marks_and_colours),
        cmocka_unit_test(test_mitre_at_right_angle),
        cmocka_unit_test(test_auto_rings_bisect_bends_and_do_not_intersect),
        cmocka_unit_test(test_straight_tube_has_no_twist_and_3d_paths_work),
        cmocka_unit_test(test_sharp_bend_gets_a_rounded_corner),
        cmocka_unit_test(test_culling_chunks_cover_the_mesh),
        cmocka_unit_test(test_mesh_is_the_same_built_in_tasks),
        cmocka_unit_test(test_mesh_arrays_come_from_the_allocator),
        cmocka_unit_test(test_chunks_know_their_outside),
        cmocka_unit_test(test_coarse_copies_are_the_vertices),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
