/* Resampling the auto geometry (src/model/resample.c) and the facing stage
 * that shows what it is for. A centreline made here as dense and noisy as
 * VMTK's (rows 3% of the radius apart, each off the line by up to 0.4% of
 * it, from a fixed seed) folds a tube of a ring per row: neighbouring
 * rings cross, and the facing stage shows red (the wall's inner side)
 * from outside and white from inside. Resampled, no ring's plane cuts its
 * neighbour, and over many views not one pixel is the wrong colour. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/scene.h"
#include "model/resample.h"

#define PI 3.14159265358979323846
#define SIZE 160

/* A fixed-seed generator (a 64-bit LCG): numbers in [-1, 1). */
static double jitter(uint64_t *state)
{
    *state = *state * 6364136223846793005u + 1442695040888963407u;
    return (double)(*state >> 11) / 4503599627370496.0 - 1.0;
}

/* A vessel bent over like an arch: up 6 from the origin, over a half
 * circle of radius 3 that leans out of its plane by 1.5, down 6 to y = 0,
 * both ends open downwards (so that from above y = 0 no line of sight
 * enters an end). Radius 1 narrowing to 0.8 along the arch; rows 0.03 of
 * the radius apart, each moved by up to 0.004 in x, y and z. */
static tg_centreline arch(void)
{
    size_t cap = 1 << 16, used = 0;
    char *text = malloc(cap);
    assert_non_null(text);
    uint64_t seed = 1989;
    double along = 0, length = 6 + 3 * PI + 6;
    while (along <= length) {
        double x, y, z = 0, t;
        if (along < 6) x = 0, y = along;
        else if (along < 6 + 3 * PI) t = (along - 6) / 3, x = 3 - 3 * cos(t), y = 6 + 3 * sin(t), z = 1.5 * sin(t);
        else x = 6, y = 6 - (along - 6 - 3 * PI);
        double r = along < 6 ? 1.0 : (along < 6 + 3 * PI ? 1.0 - 0.2 * (along - 6) / (3 * PI) : 0.8);
        used += (size_t)snprintf(text + used, cap - used, "%.6f %.6f %.6f %.4f\n", x + 0.004 * jitter(&seed),
                                 y + 0.004 * jitter(&seed), z + 0.004 * jitter(&seed), r);
        assert_true(used + 100 < cap);
        along += 0.03 * r;
    }
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_parse(text, used, "arch", &c, &err), 0);
    free(text);
    return c;
}

static tg_tube build_capped(const tg_centreline *c, int resample, tg_caps caps)
{
    tg_tube_options o = tg_tube_defaults(c);
    o.resample = resample;
    o.caps = caps;
    tg_tube t;
    tg_error err;
    assert_int_equal(tg_tube_build(c, &o, &t, &err), 0);
    return t;
}

static tg_tube build(const tg_centreline *c, int resample) { return build_capped(c, resample, TG_CAPS_OFF); }

static dvec3 on_ring(const tg_ring *r, int k)
{
    double c = cos(k * PI / 180), s = sin(k * PI / 180);
    return dv_add(r->centre, dv_add(dv_scale(r->u, c), dv_scale(r->v, s)));
}

/* Neighbouring rings whose planes cut each other inside the tube: some
 * point of one on the wrong side of the other's plane (sampled every
 * degree, the planes faced along the segment). */
static size_t crossing_pairs(const tg_ring_list *rings)
{
    size_t crossings = 0;
    for (size_t p = 0; p < rings->path_total; p++)
        for (size_t i = rings->path_first[p]; i + 1 < rings->path_first[p] + rings->path_count[p]; i++) {
            const tg_ring *a = &rings->rings[i], *b = &rings->rings[i + 1];
            dvec3 d = dv_sub(b->centre, a->centre), na = a->plane_normal, nb = b->plane_normal;
            if (dv_dot(na, d) < 0) na = dv_scale(na, -1);
            if (dv_dot(nb, d) < 0) nb = dv_scale(nb, -1);
            int cut = 0;
            for (int k = 0; k < 360 && !cut; k++)
                cut = dv_dot(dv_sub(on_ring(b, k), a->centre), na) <= 0 || dv_dot(dv_sub(on_ring(a, k), b->centre), nb) >= 0;
            crossings += (size_t)cut;
        }
    return crossings;
}

/* How far row i is from the polyline of the ring centres. */
static double off_the_rings(const tg_ring_list *rings, const tg_row *row)
{
    dvec3 p = dv(row->x, row->y, row->z);
    double best = HUGE_VAL;
    for (size_t i = 0; i + 1 < rings->count; i++) {
        dvec3 a = rings->rings[i].centre, ab = dv_sub(rings->rings[i + 1].centre, a), ap = dv_sub(p, a);
        double f = dv_dot(ap, ab) / dv_dot(ab, ab);
        f = f < 0 ? 0 : (f > 1 ? 1 : f);
        dvec3 off = dv_sub(ap, dv_scale(ab, f));
        double d = sqrt(dv_dot(off, off));
        best = d < best ? d : best;
    }
    return best;
}

static void test_dense_noisy_rows_fold_as_given_not_resampled(void **state)
{
    (void)state;
    tg_centreline c = arch();
    tg_ring_list as_given, resampled;
    assert_int_equal(tg_rings_auto(&c, 120.0, 0, &as_given), 0);
    assert_int_equal(tg_rings_auto(&c, 120.0, 1, &resampled), 0);
    assert_int_equal(as_given.count, c.row_count);
    size_t folds = crossing_pairs(&as_given);
    print_message("%zu rows: %zu neighbouring rings of %zu cross as given; resampled, %zu rings\n", c.row_count, folds,
                  as_given.count - 1, resampled.count);
    assert_true(folds > as_given.count / 10);
    assert_int_equal(crossing_pairs(&resampled), 0);
    /* Rings about a fifth of a radius apart: the path is about 27 radii long. */
    assert_true(resampled.count > 110 && resampled.count < 170);
    /* The ends are the file's, and no row is more than 6% of the radius
     * off the resampled path (1% where only thinned: test_thinning_...). */
    const tg_ring *first = &resampled.rings[0], *last = &resampled.rings[resampled.count - 1];
    assert_true(first->centre.x == c.rows[0].x && first->centre.y == c.rows[0].y && first->centre.z == c.rows[0].z);
    assert_true(last->centre.x == c.rows[c.row_count - 1].x && last->centre.z == c.rows[c.row_count - 1].z);
    double worst = 0;
    for (size_t i = 0; i < c.row_count; i++) {
        double off = off_the_rings(&resampled, &c.rows[i]) / c.rows[i].major;
        worst = off > worst ? off : worst;
    }
    print_message("the farthest row is %.4f radii off the resampled path\n", worst);
    assert_true(worst <= 0.06);
    size_t ring_count = resampled.count;
    tg_rings_free(&as_given);
    tg_rings_free(&resampled);
    /* The mesh: a ring per row as given, and only chunks whose wall is
     * shown not to fold (tg_chunk.outward) resampled. */
    tg_tube t = build(&c, 1);
    assert_int_equal(t.ring_count, ring_count);
    for (size_t i = 0; i < t.chunk_count; i++)
        if (t.chunks[i].first_triangle < t.wall_triangles) assert_int_equal(t.chunks[i].outward, 1);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* Thinning alone: no row left out is more than 1% of the least radius
 * between the two kept rows off the chord that joins them, and kept rows
 * are at most a fifth of that radius apart. */
static void test_thinning_moves_the_path_by_a_hundredth(void **state)
{
    (void)state;
    tg_centreline c = arch();
    tg_path_point *in = malloc(c.row_count * sizeof *in), *out = malloc(c.row_count * sizeof *out);
    assert_true(in && out);
    for (size_t i = 0; i < c.row_count; i++)
        in[i] = (tg_path_point){dv(c.rows[i].x, c.rows[i].y, c.rows[i].z), c.rows[i].major, {1, 1, 1}, i};
    size_t kept = tg_resample_thin(in, c.row_count, out);
    assert_true(kept > 110 && kept < c.row_count / 4);
    assert_int_equal(out[0].row, 0);
    assert_int_equal(out[kept - 1].row, c.row_count - 1);
    for (size_t k = 0; k + 1 < kept; k++) {
        size_t a = out[k].row, b = out[k + 1].row;
        double least = in[a].r;
        for (size_t i = a; i <= b; i++) least = in[i].r < least ? in[i].r : least;
        dvec3 chord = dv_sub(in[b].p, in[a].p);
        assert_true(sqrt(dv_dot(chord, chord)) <= 0.2 * least);
        for (size_t i = a + 1; i < b; i++) {
            dvec3 ap = dv_sub(in[i].p, in[a].p);
            double f = dv_dot(ap, chord) / dv_dot(chord, chord);
            dvec3 off = dv_sub(ap, dv_scale(chord, f < 0 ? 0 : (f > 1 ? 1 : f)));
            assert_true(sqrt(dv_dot(off, off)) <= 0.01 * least);
        }
    }
    free(in);
    free(out);
    tg_centreline_free(&c);
}

/* Rows left out must not change what the wall shows: a row of another
 * radius or colour among dense ones stays a ring of its own, as do the
 * rows on either side of a change of colour. */
static void test_thinning_keeps_what_would_show(void **state)
{
    (void)state;
    char text[8192];
    size_t used = 0;
    for (int i = 0; i <= 100; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "0 0 %.2f %s %s\n", 0.02 * i, i == 40 ? "0.95" : "1",
                                 i < 70 ? "1 0 0" : "0 0 1");
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_parse(text, used, "kept", &c, &err), 0);
    tg_ring_list rings;
    assert_int_equal(tg_rings_auto(&c, 120.0, 1, &rings), 0);
    int seen[101] = {0};
    for (size_t i = 0; i < rings.count; i++) {
        const tg_ring *r = &rings.rings[i];
        seen[r->row] = 1;
        const tg_row *row = &c.rows[r->row];  /* a ring is its row's, radius and colour */
        assert_true(r->centre.z == row->z && r->rgb[0] == row->r && r->rgb[2] == row->b);
        assert_true(fabs(sqrt(dv_dot(r->u, r->u)) - row->major) < 1e-12);
    }
    assert_true(seen[0] && seen[40] && seen[69] && seen[70] && seen[100]);
    assert_true(rings.count < 25);  /* 2 radii of rows 0.02 apart: 10 rings and the 3 kept */
    tg_rings_free(&rings);
    tg_centreline_free(&c);
}

/* A path that comes back onto a point it left (a tiny loop, under 1% of
 * the radius) is not thinned into a segment of no length, which would
 * have no direction. */
static void test_thinning_never_joins_a_point_to_itself(void **state)
{
    (void)state;
    const char *text = "0 0 0 1\n0 0.004 0.001 1\n0 0 0 1\n0 0 0.3 1\n0 0 0.6 1\n";
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_parse(text, strlen(text), "loop", &c, &err), 0);
    tg_ring_list rings;
    assert_int_equal(tg_rings_auto(&c, 120.0, 1, &rings), 0);
    for (size_t i = 0; i + 1 < rings.count; i++) {
        dvec3 d = dv_sub(rings.rings[i + 1].centre, rings.rings[i].centre);
        assert_true(dv_dot(d, d) > 0);
        assert_true(rings.rings[i].u.x == rings.rings[i].u.x);  /* not NaN */
    }
    tg_rings_free(&rings);
    tg_tube t = build(&c, 1);
    for (size_t i = 0; i < 3 * t.vertex_count; i++) assert_true(t.positions[i] == t.positions[i] && t.normals[i] == t.normals[i]);
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* Rows already further apart than a fifth of their radius, with no corner
 * sharp enough to round, make the same mesh, bit for bit, resampled or
 * not; the seed geometry is never resampled. */
static void test_well_spaced_rows_and_the_seed_geometry_are_left_alone(void **state)
{
    (void)state;
    static const char *files[] = {"data/model2.txt", "data/model3.txt", "data/digestive.txt"};
    for (int f = 0; f < 3; f++)
        for (int g = 0; g < 2 - (f == 2); g++) {
            tg_centreline c;
            tg_error err;
            assert_int_equal(tg_centreline_load(files[f], &c, &err), 0);
            tg_tube_options o = tg_tube_defaults(&c);
            o.geometry = g ? TG_GEOMETRY_AUTO : TG_GEOMETRY_SEED;
            tg_tube a, b;
            assert_int_equal(tg_tube_build(&c, &o, &a, &err), 0);
            o.resample = 0;
            assert_int_equal(tg_tube_build(&c, &o, &b, &err), 0);
            assert_int_equal(a.ring_count, c.row_count);
            assert_int_equal(a.vertex_count, b.vertex_count);
            assert_memory_equal(a.positions, b.positions, a.vertex_count * 3 * sizeof(float));
            assert_memory_equal(a.normals, b.normals, a.vertex_count * 3 * sizeof(float));
            tg_tube_free(&a);
            tg_tube_free(&b);
            tg_centreline_free(&c);
        }
    tg_centreline none = {0};
    assert_int_equal(tg_tube_defaults(&none).resample, 1);
    assert_int_equal(tg_preset_tube_options(TG_PRESET_SEED, &none).resample, 0);
}

/* A sharp corner resampled is rounded by a circular arc: data/network.txt's
 * dog-leg (its third path), whose rounded rings are equally far from one
 * centre, farther than the tube's radius, so that they do not cross. */
static void test_sharp_corners_resampled_are_circular_arcs(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/network.txt", &c, &err), 0);
    tg_ring_list rings;
    assert_int_equal(tg_rings_auto(&c, 120.0, 1, &rings), 0);
    const tg_ring *path = rings.rings + rings.path_first[2];
    assert_int_equal(rings.path_count[2], 4 + 2 * 8);  /* two corners of 9 rings for their rows */
    for (int corner = 0; corner < 2; corner++) {
        const tg_ring *q = path + 1 + 9 * corner;
        /* The centre: the circumcentre of the arc's first, middle and last points. */
        dvec3 a = dv_sub(q[0].centre, q[4].centre), b = dv_sub(q[8].centre, q[4].centre), axb = dv_cross(a, b);
        dvec3 centre = dv_add(q[4].centre, dv_scale(dv_add(dv_scale(dv_cross(b, axb), dv_dot(a, a)), dv_scale(dv_cross(axb, a), dv_dot(b, b))),
                                                    1 / (2 * dv_dot(axb, axb))));
        dvec3 d0 = dv_sub(q[0].centre, centre);
        double radius = sqrt(dv_dot(d0, d0));
        for (int k = 0; k < 9; k++) {
            dvec3 d = dv_sub(q[k].centre, centre);
            assert_true(fabs(sqrt(dv_dot(d, d)) - radius) < 1e-9 * radius);
        }
        assert_true(radius > c.rows[12 + corner].major);
    }
    assert_int_equal(crossing_pairs(&rings), 0);
    tg_rings_free(&rings);
    tg_centreline_free(&c);
}

/* ---- the facing stage ---- */

/* From outside: eyes all round the arch, from just above its open ends to
 * overhead (and from below, its ends closed: `below`), every face drawn or
 * the inner culled. Sums over the views. */
static tg_facing_count outside(const tg_scene *scene, int inner_cull, int below)
{
    tg_facing_count sum = {0, 0, 0};
    static const double elevations[] = {8, 30, 55, 80, -30, -60};
    for (int e = 0; e < (below ? 6 : 4); e++)
        for (int yaw = 0; yaw < 360; yaw += 30) {
            tg_view v = tg_view_start();
            double el = elevations[e] * PI / 180, az = yaw * PI / 180, d = 30;
            v.kind = TG_VIEW_CUSTOM;
            v.aim = tg_v3(3, 5, 0.75f);
            v.eye = tg_v3((float)(3 + d * cos(el) * sin(az)), (float)(5 + d * sin(el)), (float)(0.75 + d * cos(el) * cos(az)));
            v.up = tg_v3(0, 1, 0);
            v.fovy = 30;
            tg_facing_count n = tg_render_facing(scene, &v, inner_cull, SIZE);
            assert_true(n.outer > 500);  /* the arch is in view */
            sum.outer += n.outer, sum.inner += n.inner, sum.other += n.other;
        }
    return sum;
}

/* From inside: the eye on every 20th row, looking along the path both ways. */
static tg_facing_count inside(const tg_scene *scene, const tg_centreline *c)
{
    tg_facing_count sum = {0, 0, 0};
    for (size_t row = 0; row + 1 < c->row_count; row += 20)
        for (int back = 0; back < 2; back++) {
            tg_view v = tg_view_start();
            v.at = (double)row;
            v.look_back = back;
            tg_facing_count n = tg_render_facing(scene, &v, 1, SIZE);
            sum.outer += n.outer, sum.inner += n.inner, sum.other += n.other;
        }
    return sum;
}

static void test_facing_stage_over_many_views(void **state)
{
    (void)state;
    tg_centreline c = arch();
    for (int resample = 0; resample < 2; resample++) {
        tg_tube t = build(&c, resample);
        tg_scene scene = tg_scene_make(&c, &t);
        tg_facing_count out = outside(&scene, 1, 0), out_all = outside(&scene, 0, 0), in = inside(&scene, &c);
        print_message("resample %s: outside %ld white %ld red (every face drawn: %ld red), inside %ld red %ld white\n",
                      resample ? "on" : "off", out.outer, out.inner, out_all.inner, in.inner, in.outer);
        assert_int_equal(out.other + out_all.other + in.other, 0);  /* white, red and the black background alone */
        if (resample) {
            assert_int_equal(out.inner, 0);
            assert_int_equal(out_all.inner, 0);
            assert_int_equal(in.outer, 0);
        } else {  /* the folds show, both ways */
            assert_true(out.inner > 1000 && out_all.inner > 1000 && in.outer > 1000);
        }
        tg_tube_free(&t);
    }
    tg_centreline_free(&c);
}

/* Capped (--caps), the arch is a closed surface: from everywhere outside,
 * below its ends too, only its outer side shows once resampled, and its
 * folds as given. */
static void test_facing_stage_of_the_capped_arch_from_everywhere(void **state)
{
    (void)state;
    tg_centreline c = arch();
    for (int resample = 0; resample < 2; resample++) {
        tg_tube t = build_capped(&c, resample, TG_CAPS_ROUND);
        tg_scene scene = tg_scene_make(&c, &t);
        tg_facing_count out = outside(&scene, 1, 1);
        print_message("capped, resample %s: outside %ld white %ld red\n", resample ? "on" : "off", out.outer, out.inner);
        assert_int_equal(out.other, 0);
        if (resample) assert_int_equal(out.inner, 0);
        else assert_true(out.inner > 1000);
        tg_tube_free(&t);
    }
    tg_centreline_free(&c);
}

/* The seed geometry's wall winds the way its rows run against their
 * rings' planes: data/model2.txt, and beside it the same rows backwards
 * (the angles as they are), wind opposite ways (tg_chunk.winding), and
 * the facing stage still shows only their outer sides from outside and
 * only their inner sides from inside. */
static void test_facing_stage_on_seed_rows_run_either_way(void **state)
{
    (void)state;
    char *text = tg_read_text("data/model2.txt", NULL), both[8192];
    assert_non_null(text);
    const char *rows = strstr(text, "Blue\n") + 5;
    size_t used = (size_t)snprintf(both, sizeof both, "%s\n", text);
    const char *lines[64];
    int n = 0;
    for (const char *l = rows; *l && n < 64; l = strchr(l, '\n') + 1) lines[n++] = l;
    for (int i = n - 1; i >= 0; i--) {  /* backwards, 3 along x */
        double x, y, z, angle, radius, r, g, b;
        assert_int_equal(sscanf(lines[i], "%lf %lf %lf %lf %lf %lf %lf %lf", &x, &y, &z, &angle, &radius, &r, &g, &b), 8);
        used += (size_t)snprintf(both + used, sizeof both - used, "%g %g %g %g %g %g %g %g\n", x + 3, y, z, angle, radius, r, g, b);
    }
    free(text);
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_parse(both, used, "both", &c, &err), 0);
    assert_int_equal(c.path_count, 2);
    tg_tube t = build(&c, 1);
    for (size_t i = 0; i < t.chunk_count; i++) {
        const tg_chunk *k = &t.chunks[i];
        if (k->first_triangle < t.wall_triangles) assert_int_equal(k->winding, k->first_triangle < t.path_triangles[1] ? 1 : -1);
    }
    tg_scene scene = tg_scene_make(&c, &t);
    static const tg_view_kind sides[] = {TG_VIEW_FRONT, TG_VIEW_BACK, TG_VIEW_LEFT, TG_VIEW_RIGHT};
    for (int v = 0; v < 4; v++)
        for (int cull = 0; cull < 2; cull++) {
            tg_view view = tg_view_start();
            view.kind = sides[v];
            tg_facing_count out = tg_render_facing(&scene, &view, cull, SIZE);
            assert_true(out.outer > 1000);
            assert_int_equal(out.inner, 0);
        }
    for (size_t path = 0; path < 2; path++) {
        tg_view view = tg_view_start();
        view.path = path, view.at = 3;
        tg_facing_count in = tg_render_facing(&scene, &view, 1, SIZE);
        assert_int_equal(in.outer, 0);
        assert_true(in.inner > SIZE * SIZE / 2);
    }
    tg_tube_free(&t);
    tg_centreline_free(&c);
}

/* data/vmtk-like.vtp is what data/vmtk-like.py writes (skipped without python3). */
static void test_vmtk_like_sample_is_its_script(void **state)
{
    (void)state;
    if (system("python3 -c 1 2>/dev/null") != 0) skip();
    assert_int_equal(system("python3 data/vmtk-like.py | cmp -s - data/vmtk-like.vtp"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dense_noisy_rows_fold_as_given_not_resampled),
        cmocka_unit_test(test_thinning_moves_the_path_by_a_hundredth),
        cmocka_unit_test(test_thinning_keeps_what_would_show),
        cmocka_unit_test(test_thinning_never_joins_a_point_to_itself),
        cmocka_unit_test(test_well_spaced_rows_and_the_seed_geometry_are_left_alone),
        cmocka_unit_test(test_sharp_corners_resampled_are_circular_arcs),
        cmocka_unit_test(test_facing_stage_over_many_views),
        cmocka_unit_test(test_facing_stage_of_the_capped_arch_from_everywhere),
        cmocka_unit_test(test_facing_stage_on_seed_rows_run_either_way),
        cmocka_unit_test(test_vmtk_like_sample_is_its_script),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
