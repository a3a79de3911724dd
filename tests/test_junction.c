/* The junction piece (src/model/junction.c): synthetic junctions of
 * straight arms, each with a short wall from its port outward and a flat
 * cap, and the piece between the ports. Walls and piece together must be
 * closed and manifold, the piece must not cross itself or the walls, its
 * triangles and normals must face out, its first vertices must be the
 * ports' exactly, and joining ports that overlap must be refused. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "3dgen/maths.h"
#include "model/junction.h"

#define MAX_ARMS 8
#define WALL_RINGS 3

typedef struct test_arm { dvec3 dir; double radius, port; } test_arm;

typedef struct junction_case {
    const char *name;
    double centre_radius;
    size_t arm_count;
    test_arm arms[MAX_ARMS];
} junction_case;

/* One arm's data: its axis, its wall's rings (the first the port), its cap. */
typedef struct built_arm {
    tg_arm_sample axis[3];
    float *rings, *normals;  /* WALL_RINGS * sides vertices */
    dvec3 u, v;
} built_arm;

typedef struct scene {
    tg_junction_arm arms[MAX_ARMS];
    built_arm built[MAX_ARMS];
    size_t arm_count;
    int sides;
    tg_junction_mesh piece;
    float *positions;  /* piece, then walls and caps */
    uint32_t *indices;
    size_t vertex_count, triangle_count, piece_triangles;
} scene;

static const dvec3 ORIGIN = {0, 0, 0};

static dvec3 direction(double x, double y, double z) { return dv_normalize(dv(x, y, z)); }

/* u, v square to the axis a with u x v = a, as the wall's rings have them. */
static void frame(dvec3 a, dvec3 *u, dvec3 *v)
{
    dvec3 helper = fabs(a.x) < 0.9 ? dv(1, 0, 0) : dv(0, 1, 0);
    *u = dv_normalize(dv_cross(helper, a));
    *v = dv_cross(a, *u);
}

static void build_arm(const test_arm *t, int sides, built_arm *b, tg_junction_arm *out)
{
    frame(t->dir, &b->u, &b->v);
    for (int s = 0; s < 3; s++)
        b->axis[s] = (tg_arm_sample){dv_scale(t->dir, s == 0 ? 0 : t->port + (s - 1) * 2 * t->radius), t->radius};
    b->rings = malloc((size_t)WALL_RINGS * (size_t)sides * 3 * sizeof(float));
    b->normals = malloc((size_t)WALL_RINGS * (size_t)sides * 3 * sizeof(float));
    assert_non_null(b->rings);
    assert_non_null(b->normals);
    for (int r = 0; r < WALL_RINGS; r++)
        for (int k = 0; k < sides; k++) {
            double c = tg_cos_deg(360.0 * k / sides), s = tg_sin_deg(360.0 * k / sides);
            dvec3 n = dv_add(dv_scale(b->u, c), dv_scale(b->v, s));
            dvec3 p = dv_add(dv_scale(t->dir, t->port + r * 0.5 * t->radius), dv_scale(n, t->radius));
            float *q = b->rings + 3 * ((size_t)r * (size_t)sides + (size_t)k), *m = b->normals + (q - b->rings);
            q[0] = (float)p.x, q[1] = (float)p.y, q[2] = (float)p.z;
            m[0] = (float)n.x, m[1] = (float)n.y, m[2] = (float)n.z;
        }
    *out = (tg_junction_arm){b->axis, 3, b->rings, b->normals, dv_scale(t->dir, t->port), t->dir};
}

static void free_arms(scene *s)
{
    for (size_t i = 0; i < s->arm_count; i++) free(s->built[i].rings), free(s->built[i].normals);
    tg_junction_mesh_free(&s->piece);
    free(s->positions), free(s->indices);
}

static int build_case(const junction_case *c, int sides, scene *s)
{
    memset(s, 0, sizeof *s);
    s->arm_count = c->arm_count, s->sides = sides;
    for (size_t i = 0; i < c->arm_count; i++) build_arm(&c->arms[i], sides, &s->built[i], &s->arms[i]);
    return tg_junction_build(ORIGIN, c->centre_radius, s->arms, s->arm_count, sides, &s->piece);
}

/* The piece, then each arm's wall (rings joined as quads a, b, c and a,
 * c, d, which face out for u x v along the arm) and its flat cap. */
static void weld_scene(scene *s)
{
    size_t n = (size_t)s->sides, per_arm = WALL_RINGS * n + 1;
    s->vertex_count = s->piece.vertex_count + s->arm_count * per_arm;
    s->piece_triangles = s->piece.triangle_count;
    s->triangle_count = s->piece_triangles + s->arm_count * (2 * (WALL_RINGS - 1) * n + n);
    s->positions = malloc(3 * s->vertex_count * sizeof *s->positions);
    s->indices = malloc(3 * s->triangle_count * sizeof *s->indices);
    assert_non_null(s->positions);
    assert_non_null(s->indices);
    memcpy(s->positions, s->piece.positions, 3 * s->piece.vertex_count * sizeof(float));
    memcpy(s->indices, s->piece.indices, 3 * s->piece_triangles * sizeof(uint32_t));
    size_t v = s->piece.vertex_count;
    uint32_t *t = s->indices + 3 * s->piece_triangles;
    for (size_t i = 0; i < s->arm_count; i++, v += per_arm) {
        memcpy(s->positions + 3 * v, s->built[i].rings, 3 * WALL_RINGS * n * sizeof(float));
        dvec3 tip = s->built[i].axis[1].centre;
        tip = dv_add(tip, dv_scale(s->arms[i].port_normal, (WALL_RINGS - 1) * 0.5 * s->built[i].axis[0].radius));
        float *cap = s->positions + 3 * (v + WALL_RINGS * n);
        cap[0] = (float)tip.x, cap[1] = (float)tip.y, cap[2] = (float)tip.z;
        for (size_t r = 0; r + 1 < WALL_RINGS; r++)
            for (size_t k = 0; k < n; k++) {
                uint32_t a = (uint32_t)(v + r * n + k), b = (uint32_t)(v + r * n + (k + 1) % n);
                uint32_t c = b + (uint32_t)n, d = a + (uint32_t)n;
                uint32_t quad[6] = {a, b, c, a, c, d};
                memcpy(t, quad, sizeof quad), t += 6;
            }
        for (size_t k = 0; k < n; k++) {
            uint32_t last = (uint32_t)(v + (WALL_RINGS - 1) * n);
            uint32_t tri[3] = {last + (uint32_t)k, last + (uint32_t)((k + 1) % n), (uint32_t)(v + WALL_RINGS * n)};
            memcpy(t, tri, sizeof tri), t += 3;
        }
    }
}

/* ---- triangles that cross ---- */

static dvec3 corner(const scene *s, size_t t, int k)
{
    const float *p = s->positions + 3 * s->indices[3 * t + (size_t)k];
    return dv(p[0], p[1], p[2]);
}

/* Whether segment pq passes through the inside of triangle abc. */
static int segment_crosses(dvec3 p, dvec3 q, dvec3 a, dvec3 b, dvec3 c)
{
    double pp[3] = {p.x, p.y, p.z}, qq[3] = {q.x, q.y, q.z}, aa[3] = {a.x, a.y, a.z}, bb[3] = {b.x, b.y, b.z}, cc[3] = {c.x, c.y, c.z};
    return tg_segment_crosses(pp, qq, aa, bb, cc);
}

/* Every piece triangle against every other triangle (piece and walls)
 * that shares no corner with it: none may cross. */
static void expect_no_crossing(const scene *s, const char *what)
{
    size_t t = 0, u = 0;
    if (tg_mesh_crossings(s->positions, s->indices, s->triangle_count, 0, s->piece_triangles, &t, &u) != 0)
        fail_msg("%s: piece triangle %zu crosses %s triangle %zu", what, t, u < s->piece_triangles ? "piece" : "wall", u);
}

/* ---- what every piece must be ---- */

static void expect_ports_first(const scene *s, const char *what)
{
    size_t v = 0, n = (size_t)s->sides;
    for (size_t i = 0; i < s->arm_count; i++, v += n) {
        if (memcmp(s->piece.positions + 3 * v, s->built[i].rings, 3 * n * sizeof(float)) != 0)
            fail_msg("%s: port %zu's vertices are not the ring's", what, i);
        if (memcmp(s->piece.normals + 3 * v, s->built[i].normals, 3 * n * sizeof(float)) != 0)
            fail_msg("%s: port %zu's normals are not the ring's", what, i);
        for (size_t k = 0; k < n; k++)
            if (s->piece.arm[v + k] != i) fail_msg("%s: port %zu's vertex %zu is given arm %u", what, i, k, s->piece.arm[v + k]);
    }
}

/* Each vertex's normal but the ports' (given), and each triangle's, away
 * from the centre (the piece is star-shaped about it); normals of unit
 * length. */
static void expect_facing_out(const scene *s, const char *what)
{
    for (size_t v = s->arm_count * (size_t)s->sides; v < s->piece.vertex_count; v++) {  /* the ports' are the caller's */
        const float *p = s->piece.positions + 3 * v, *n = s->piece.normals + 3 * v;
        double out = p[0] * (double)n[0] + p[1] * (double)n[1] + p[2] * (double)n[2];
        double len = sqrt(n[0] * (double)n[0] + n[1] * (double)n[1] + n[2] * (double)n[2]);
        if (!(out > 0) || fabs(len - 1) > 1e-5) fail_msg("%s: vertex %zu's normal faces in (or is not unit)", what, v);
    }
    for (size_t t = 0; t < s->piece_triangles; t++) {
        dvec3 a = corner(s, t, 0), b = corner(s, t, 1), c = corner(s, t, 2);
        dvec3 n = dv_cross(dv_sub(b, a), dv_sub(c, a)), mid = dv_scale(dv_add(a, dv_add(b, c)), 1.0 / 3);
        if (!(dv_dot(n, mid) > 0)) fail_msg("%s: triangle %zu winds clockwise seen from outside", what, t);
    }
}

static void expect_sound_piece(const junction_case *c, int sides, int max_triangles)
{
    scene s;
    char what[96], why[200] = "";
    snprintf(what, sizeof what, "%s at %d sides", c->name, sides);
    int status = build_case(c, sides, &s);
    if (status != TG_JUNCTION_OK) fail_msg("%s: tg_junction_build gave %d", what, status);
    if ((int)s.piece.triangle_count > max_triangles)
        fail_msg("%s: %zu triangles, more than %d", what, s.piece.triangle_count, max_triangles);
    weld_scene(&s);
    expect_ports_first(&s, what);
    if (!tg_closed_manifold(s.positions, s.vertex_count, s.indices, s.triangle_count, why, sizeof why))
        fail_msg("%s: walls and piece are not closed: %s", what, why);
    expect_facing_out(&s, what);
    expect_no_crossing(&s, what);
    free_arms(&s);
}

/* ---- the junctions ---- */

static junction_case symmetric_y(void)
{
    double c = tg_cos_deg(30), sn = tg_sin_deg(30);
    return (junction_case){"symmetric Y", 0, 3, {{dv(-1, 0, 0), 1, 2}, {dv(c, sn, 0), 1, 3}, {dv(c, -sn, 0), 1, 3}}};
}

static junction_case asymmetric_y(void)
{
    return (junction_case){"asymmetric Y", 0, 3,
                           {{dv(-1, 0, 0), 1, 2},
                            {dv(tg_cos_deg(25), tg_sin_deg(25), 0), 0.8, 3},
                            {dv(tg_cos_deg(35), -tg_sin_deg(35), 0.1), 0.6, 3}}};
}

static junction_case tee(void)
{
    return (junction_case){"T", 0, 3, {{dv(-1, 0, 0), 1, 2}, {dv(1, 0, 0), 1, 2}, {dv(0, 1, 0), 1, 2.5}}};
}

static junction_case trifurcation(void)
{
    junction_case c = {"trifurcation", 0, 4, {{dv(-1, 0, 0), 1, 2}}};
    for (int i = 0; i < 3; i++) {
        double phi = 120.0 * i, lean = 40;
        dvec3 d = dv(tg_cos_deg(lean), tg_sin_deg(lean) * tg_cos_deg(phi), tg_sin_deg(lean) * tg_sin_deg(phi));
        c.arms[1 + i] = (test_arm){d, 0.7, 3};
    }
    return c;
}

static junction_case sleeve(void)
{
    return (junction_case){"sleeve", 0, 2, {{dv(-1, 0, 0), 1, 1.5}, {dv(1, 0, 0), 1, 1.5}}};
}

static junction_case bend(void)
{
    return (junction_case){"150 degree bend", 0, 2, {{dv(-1, 0, 0), 1, 2}, {dv(tg_cos_deg(30), tg_sin_deg(30), 0), 1, 2}}};
}

static junction_case soma(void)
{
    junction_case c = {"soma", 8, 6, {{dv(1, 0, 0), 1.5, 10}}};
    dvec3 d[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int i = 0; i < 6; i++) c.arms[i] = (test_arm){direction(d[i].x, d[i].y + 0.1 * i, d[i].z), 1.5, 10};
    return c;
}

typedef junction_case (*case_fn)(void);
typedef struct sided_case { case_fn make; int sides; } sided_case;

/* Every junction here, at a coarse, a middling and the default side count. */
static const sided_case SOUND[] = {
    {symmetric_y, 24},  {symmetric_y, 48},  {symmetric_y, 360},  {sleeve, 24},       {sleeve, 48},       {sleeve, 360},
    {tee, 24},          {tee, 48},          {tee, 360},          {bend, 24},         {bend, 48},         {bend, 360},
    {asymmetric_y, 24}, {asymmetric_y, 48}, {asymmetric_y, 360}, {trifurcation, 48}, {trifurcation, 360}, {soma, 48},
    {soma, 360}};

/* About two triangles a direction: each port's vertices, its collars (a
 * third of them, then halving) and the coarse spread over the sphere. */
static int triangle_limit(const junction_case *j, int sides)
{
    return (int)(2 * j->arm_count * (size_t)sides * 3 / 2 + 2 * 200);
}

static void test_pieces_close_the_walls(void **state)
{
    (void)state;
    for (size_t c = 0; c < sizeof SOUND / sizeof *SOUND; c++) {
        junction_case j = SOUND[c].make();
        expect_sound_piece(&j, SOUND[c].sides, triangle_limit(&j, SOUND[c].sides));
    }
}

/* Two arms 10 degrees apart with their ports close in: each ring is partly
 * in front of the other's plane, so the piece is refused and left empty. */
static void test_overlapping_ports_are_refused(void **state)
{
    (void)state;
    junction_case c = {"overlap", 0, 2, {{dv(1, 0, 0), 1, 2}, {dv(tg_cos_deg(10), tg_sin_deg(10), 0), 1, 2}}};
    scene s;
    assert_int_equal(build_case(&c, 48, &s), TG_JUNCTION_PORTS_OVERLAP);
    assert_null(s.piece.positions);
    assert_null(s.piece.indices);
    assert_int_equal(s.piece.vertex_count, 0);
    assert_int_equal(s.piece.triangle_count, 0);
    free_arms(&s);
}

/* Where the ray from the centre along dir first leaves through the piece. */
static double ray_exit(const scene *s, dvec3 dir)
{
    double best = HUGE_VAL;
    for (size_t t = 0; t < s->piece_triangles; t++) {
        dvec3 a = corner(s, t, 0), b = corner(s, t, 1), c = corner(s, t, 2);
        if (segment_crosses(ORIGIN, dv_scale(dir, 100), a, b, c)) {
            dvec3 n = dv_cross(dv_sub(b, a), dv_sub(c, a));
            double d = dv_dot(n, a) / dv_dot(n, dir);
            best = d < best ? d : best;
        }
    }
    return best;
}

/* The symmetric Y's crotch is a saddle of the blended tubes, not the flat
 * web of the ports' hull: along the ray between the daughters the piece
 * is nearer the centre than the midpoint of the daughters' innermost port
 * vertices (a point of the hull), and near where the two tubes' own
 * surfaces meet (the piece has a vertex on the crease's deepest point). */
static void test_the_crotch_is_a_saddle(void **state)
{
    (void)state;
    junction_case c = symmetric_y();
    scene s;
    assert_int_equal(build_case(&c, 360, &s), TG_JUNCTION_OK);
    weld_scene(&s);
    const float *inner_a = s.built[1].rings + 3 * 180, *inner_b = s.built[2].rings;  /* u points away from the x axis */
    double hull = 0.5 * (inner_a[0] + (double)inner_b[0]);
    assert_true(fabs(inner_a[1] + (double)inner_b[1]) < 1e-6);
    double piece = ray_exit(&s, dv_normalize(dv(1, 1e-4, 3e-4)));  /* off the mirror planes' edges */
    /* The tubes of radius 1 at 30 degrees either side meet at 2 on this ray. */
    print_message("crotch: piece at %.4f from the centre, hull at %.4f, tubes meet at 2\n", piece, hull);
    assert_true(piece < hull - 0.25);
    /* The smooth union fills the crease a little (the blend is 0.25 wide). */
    assert_true(piece > 2.0 && piece < 2.2);
    free_arms(&s);
}

/* The same arguments give the same bits. */
static void test_pieces_are_deterministic(void **state)
{
    (void)state;
    junction_case c = trifurcation();
    scene a, b;
    assert_int_equal(build_case(&c, 72, &a), TG_JUNCTION_OK);
    assert_int_equal(build_case(&c, 72, &b), TG_JUNCTION_OK);
    assert_int_equal(a.piece.vertex_count, b.piece.vertex_count);
    assert_int_equal(a.piece.triangle_count, b.piece.triangle_count);
    assert_memory_equal(a.piece.positions, b.piece.positions, 3 * a.piece.vertex_count * sizeof(float));
    assert_memory_equal(a.piece.normals, b.piece.normals, 3 * a.piece.vertex_count * sizeof(float));
    assert_memory_equal(a.piece.indices, b.piece.indices, 3 * a.piece.triangle_count * sizeof(uint32_t));
    free_arms(&a), free_arms(&b);
}

static double seconds_now(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Prints how long a 3-arm piece takes (not asserted: the machine is shared). */
static void test_report_timing(void **state)
{
    (void)state;
    static const int sides[] = {360, 72, 48};
    for (int k = 0; k < 3; k++) {
        junction_case c = symmetric_y();
        scene s;
        assert_int_equal(build_case(&c, sides[k], &s), TG_JUNCTION_OK);
        int runs = 200;
        double t0 = seconds_now();
        for (int r = 0; r < runs; r++) {
            tg_junction_mesh m;
            assert_int_equal(tg_junction_build(ORIGIN, 0, s.arms, s.arm_count, sides[k], &m), TG_JUNCTION_OK);
            tg_junction_mesh_free(&m);
        }
        double ms = (seconds_now() - t0) * 1e3 / runs;
        print_message("symmetric Y at %d sides: %zu vertices, %zu triangles, %.3f ms\n", sides[k], s.piece.vertex_count,
                      s.piece.triangle_count, ms);
        free_arms(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pieces_close_the_walls),
        cmocka_unit_test(test_overlapping_ports_are_refused),
        cmocka_unit_test(test_the_crotch_is_a_saddle),
        cmocka_unit_test(test_pieces_are_deterministic),
        cmocka_unit_test(test_report_timing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
