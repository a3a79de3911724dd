/* A robustness sweep of the joined junctions (src/model/tube_joins.c and
 * the piece, src/model/junction.c): many random trees, drawn from a fixed
 * seed, written in the text format and built as 3dgen builds them (round
 * caps, marks off, junctions on), at 24, 48 and 360 sides.
 *
 * The trees: Y shapes, T shapes (a branch from a trunk's middle), three to
 * five arms from one point, and a small ball (a lone path of rings about
 * the centre, as an SWC soma is written) with three to eight neurites,
 * and pairs of junctions 2 to 10 radii apart (a Y's daughter forking);
 * arms straight or curving a few degrees a row, radii one to four times
 * apart, 20 to 170 degrees between arms, rows 0.05 to 1 radius apart.
 *
 * Per tree: the junctions joined and those left as separate tubes; when
 * none is left, the mesh must be closed and manifold; and no triangle of
 * a piece may cross another triangle of the mesh (a wall, a cap or a
 * piece, a wall of a junction left unjoined beside it too). A junction
 * left unjoined is allowed (counted); a joined one that opens the surface
 * or crosses a wall is a bug. TG_SWEEP_CASES=N runs N trees instead,
 * TG_SWEEP_ONLY=I tree I alone, TG_SWEEP_VERBOSE=1 names the trees with
 * a junction left; a failing tree is written to
 * build/test-output/sweep/. */
#include "support.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/maths.h"

#define CASES 200
#define SEED 0x3d6e5eedull
#define MAX_ARMS 9
#define MAX_ROWS 400  /* per arm: a thin arm's rows spread out to keep the file small */
#define OUT "build/test-output/sweep"

/* ---- numbers: splitmix64, so that the trees are the same everywhere ---- */

typedef struct rng { uint64_t state; } rng;

static uint64_t next_u64(rng *r)
{
    uint64_t z = (r->state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static double uniform(rng *r, double lo, double hi) { return lo + (hi - lo) * (double)(next_u64(r) >> 11) / 9007199254740992.0; }
static int pick(rng *r, int lo, int hi) { return lo + (int)(next_u64(r) % (uint64_t)(hi - lo + 1)); }

typedef struct v3 { double x, y, z; } v3;

static v3 v_make(double x, double y, double z) { return (v3){x, y, z}; }
static v3 v_add(v3 a, v3 b) { return v_make(a.x + b.x, a.y + b.y, a.z + b.z); }
static v3 v_scale(v3 a, double s) { return v_make(a.x * s, a.y * s, a.z * s); }
static double v_dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static v3 v_cross(v3 a, v3 b) { return v_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static v3 v_unit(v3 a) { return v_scale(a, 1.0 / sqrt(v_dot(a, a))); }
static double v_distance(v3 a, v3 b) { v3 d = v_add(a, v_scale(b, -1)); return sqrt(v_dot(d, d)); }

static v3 random_unit(rng *r)
{
    double z = uniform(r, -1, 1), phi = uniform(r, 0, 360), s = sqrt(1 - z * z);
    return v_make(s * tg_cos_deg(phi), s * tg_sin_deg(phi), z);
}

/* A unit vector square to unit d, at a random turn about it. */
static v3 random_square_to(rng *r, v3 d)
{
    v3 helper = fabs(d.x) < 0.6 ? v_make(1, 0, 0) : v_make(0, 1, 0);
    v3 e1 = v_unit(v_cross(d, helper)), e2 = v_cross(d, e1);
    double phi = uniform(r, 0, 360);
    return v_add(v_scale(e1, tg_cos_deg(phi)), v_scale(e2, tg_sin_deg(phi)));
}

/* v turned by `degrees` about the unit axis k (Rodrigues). */
static v3 rotate(v3 v, v3 k, double degrees)
{
    double c = tg_cos_deg(degrees), s = tg_sin_deg(degrees);
    return v_add(v_add(v_scale(v, c), v_scale(v_cross(k, v), s)), v_scale(k, v_dot(k, v) * (1 - c)));
}

static double angle_between(v3 a, v3 b)
{
    double lo = 0, hi = 180, c = v_dot(a, b);
    for (int i = 0; i < 50; i++) {  /* by bisection: the test keeps to the project's own cosine */
        double mid = (lo + hi) / 2;
        if (tg_cos_deg(mid) > c) lo = mid;
        else hi = mid;
    }
    return lo;
}

/* ---- the trees ---- */

enum { KIND_Y, KIND_T, KIND_STAR, KIND_BALL, KIND_PAIR, KINDS };
static const char *const KIND_NAME[KINDS] = {"Y", "T", "star", "ball", "pair"};

typedef struct arm_spec {
    v3 start, dir, bend_axis;  /* start: the junction it leaves */
    double radius, bend;  /* bend: degrees a row */
    size_t rows;
    double step;
} arm_spec;

typedef struct sweep_case {
    int kind, sides;
    int harsh;  /* TG_SWEEP_HARSH=1: arms curving twice as tightly and as far, to look for trouble */
    v3 centre, ball_axis;
    double spacing, ball, length;
    size_t junctions;  /* the tree's */
    size_t arm_count;
    arm_spec arms[MAX_ARMS];
} sweep_case;

/* Directions at least `least` degrees from each other (and from those
 * already in dirs[0, have)). */
static void spread_directions(rng *r, v3 *dirs, size_t have, size_t want, double least)
{
    for (size_t i = have; i < want; i++)
        for (int tries = 0;; tries++) {
            dirs[i] = random_unit(r);
            int ok = 1;
            for (size_t j = 0; j < i && ok; j++) ok = angle_between(dirs[i], dirs[j]) >= least;
            if (ok || tries > 1000) break;
        }
}

static void lay_arms(rng *r, sweep_case *c, const v3 *dirs, const double *radii)
{
    for (size_t i = 0; i < c->arm_count; i++) {
        arm_spec *a = &c->arms[i];
        a->start = c->centre, a->dir = dirs[i], a->radius = radii[i];
        a->step = c->spacing * a->radius;
        if (c->length / a->step > MAX_ROWS) a->step = c->length / MAX_ROWS;
        a->rows = (size_t)ceil(c->length / a->step) + 1;
        a->bend_axis = random_square_to(r, a->dir);
        /* half the arms curve: a few degrees a row, but never tighter than
         * four radii nor more than 45 degrees in all (a tube folding on
         * itself is not the junction's doing) */
        double tightest = c->harsh ? 2 : 4, turn = c->harsh ? 90 : 45;
        double most = a->step / (tightest * a->radius) * 180 / 3.14159265358979;
        double bend = pick(r, 0, 1) ? uniform(r, 1, 5) : 0;
        bend = bend < most ? bend : most;
        a->bend = bend * (double)a->rows > turn ? turn / (double)a->rows : bend;
    }
}

/* Every row of arm a, from the centre out. */
static size_t arm_rows(const sweep_case *c, const arm_spec *a, v3 *out)
{
    (void)c;
    v3 p = a->start, d = a->dir;
    for (size_t k = 0; k < a->rows; k++) out[k] = p, p = v_add(p, v_scale(d, a->step)), d = rotate(d, a->bend_axis, a->bend);
    return a->rows;
}

/* Whether every two arms' tubes keep apart beyond where two straight arms
 * at their angle would meet (rays at angle t stop touching at
 * (r1 + r2) / sin t, or r1 + r2 past a right angle): else curving arms
 * run into each other far from the junction, which no piece can mend. */
static int arms_keep_apart(const sweep_case *c)
{
    static v3 a[MAX_ROWS + 2], b[MAX_ROWS + 2];
    for (size_t i = 0; i < c->arm_count; i++)
        for (size_t j = i + 1; j < c->arm_count; j++) {
            if (c->kind == KIND_PAIR) continue;  /* straight arms, kept apart as laid (second_junction) */
            double t = angle_between(c->arms[i].dir, c->arms[j].dir), rr = c->arms[i].radius + c->arms[j].radius;
            double far = 1.1 * rr / tg_sin_deg(t < 90 ? t : 90);
            size_t na = arm_rows(c, &c->arms[i], a), nb = arm_rows(c, &c->arms[j], b);
            for (size_t p = 0; p < na; p++)
                for (size_t q = 0; q < nb; q++)
                    if (v_distance(a[p], b[q]) < rr && (v_distance(a[p], c->centre) > far || v_distance(b[q], c->centre) > far))
                        return 0;
        }
    return 1;
}

/* Radii one to four times apart, the largest 1. */
static void random_radii(rng *r, double *radii, size_t n)
{
    double big = 0;
    for (size_t i = 0; i < n; i++) radii[i] = 1 / uniform(r, 1, 4), big = radii[i] > big ? radii[i] : big;
    for (size_t i = 0; i < n; i++) radii[i] /= big;
}

/* The arms' directions for the case's kind. */
static void kind_directions(rng *r, sweep_case *c, v3 *dirs, double *radii)
{
    if (c->kind == KIND_Y || c->kind == KIND_PAIR) {
        double between = uniform(r, 20, 170);
        v3 mid = random_unit(r), across = random_square_to(r, mid), back = v_scale(mid, -1);
        dirs[0] = rotate(back, random_square_to(r, back), uniform(r, 0, 30));  /* the trunk, tilted */
        dirs[1] = rotate(mid, across, between / 2), dirs[2] = rotate(mid, across, -between / 2);
        c->arm_count = 3;
    } else if (c->kind == KIND_T) {
        dirs[0] = random_unit(r), dirs[1] = v_scale(dirs[0], -1);
        dirs[2] = rotate(dirs[0], random_square_to(r, dirs[0]), uniform(r, 20, 170));
        c->arm_count = 3;
    } else {
        c->arm_count = (size_t)(c->kind == KIND_STAR ? pick(r, 3, 5) : pick(r, 3, 8));
        spread_directions(r, dirs, 0, c->arm_count, 20);
        c->ball = c->kind == KIND_BALL ? 1 : 0;
        c->ball_axis = random_unit(r);
    }
    random_radii(r, radii, c->arm_count);
    if (c->kind == KIND_T) radii[1] = radii[0];  /* the trunk's two halves */
    if (c->kind == KIND_BALL)
        for (size_t i = 0; i < c->arm_count; i++) radii[i] /= uniform(r, 1, 4);  /* the neurites thinner than the ball */
}

/* Whether arm i keeps clear of arm j's tube beyond `near` of its start. */
static int clear_of(const sweep_case *c, size_t i, size_t j, double near)
{
    static v3 a[MAX_ROWS + 2], b[MAX_ROWS + 2];
    size_t na = arm_rows(c, &c->arms[i], a), nb = arm_rows(c, &c->arms[j], b);
    double rr = c->arms[i].radius + c->arms[j].radius;
    for (size_t p = 0; p < na; p++)
        for (size_t q = 0; p < na && q < nb; q++)
            if (v_distance(a[p], c->arms[i].start) > near && v_distance(a[p], b[q]) < rr) return 0;
    return 1;
}

/* A pair: the Y's first daughter cut short, 2 to 10 radii out, where it
 * forks again (straight arms, 20 to 120 degrees apart): two junctions,
 * as near as real trees have them, overlapping when nearest. Forks that
 * would run into the Y's other arms are drawn again; failing that, the
 * daughter runs its whole length first. */
static void second_junction(rng *r, sweep_case *c)
{
    for (size_t i = 0; i < 3; i++) c->arms[i].bend = 0;
    arm_spec *d = &c->arms[1];
    for (int tries = 0; tries < 60; tries++) {
        double reach = tries < 50 ? uniform(r, 2, 10) : c->length;
        d->rows = (size_t)ceil(reach / d->step) + 1;
        static v3 rows[MAX_ROWS + 2];
        v3 fork = rows[arm_rows(c, d, rows) - 1];  /* the daughter's last row to the bit: the forks' first */
        v3 mid = rotate(d->dir, random_square_to(r, d->dir), uniform(r, 0, 15)), across = random_square_to(r, mid);
        double between = uniform(r, 20, 120);
        c->arm_count = 5;
        for (size_t k = 3; k < 5; k++) {
            arm_spec *a = &c->arms[k];
            *a = (arm_spec){fork, rotate(mid, across, (k == 3 ? 0.5 : -0.5) * between), across, d->radius / uniform(r, 1, 2), 0, 0, 0};
            a->step = c->spacing * a->radius;
            if (c->length / a->step > MAX_ROWS) a->step = c->length / MAX_ROWS;
            a->rows = (size_t)ceil(c->length / a->step) + 1;
        }
        int ok = 1;
        for (size_t k = 3; k < 5 && ok; k++) ok = clear_of(c, k, 0, 2 * d->radius) && clear_of(c, k, 2, 2 * d->radius);
        if (ok) return;
    }
    c->arm_count = 3, c->junctions = 1;  /* no fork clears the other arms: a Y */
    d->rows = (size_t)ceil(c->length / d->step) + 1;
}

static sweep_case make_case(size_t index)
{
    static const int SIDES[3] = {24, 48, 360};
    rng r = {SEED + 0x100000001ull * index};
    sweep_case c;
    memset(&c, 0, sizeof c);
    c.kind = (int)(index % KINDS);
    c.harsh = getenv("TG_SWEEP_HARSH") != NULL;
    c.sides = SIDES[pick(&r, 0, 2)];
    c.centre = v_make(uniform(&r, -5, 5), uniform(&r, -5, 5), uniform(&r, -5, 5));
    c.spacing = uniform(&r, 0.05, 1);
    c.length = 14;
    c.junctions = c.kind == KIND_PAIR ? 2 : 1;
    v3 dirs[MAX_ARMS];
    double radii[MAX_ARMS];
    kind_directions(&r, &c, dirs, radii);
    lay_arms(&r, &c, dirs, radii);
    if (c.kind == KIND_PAIR) second_junction(&r, &c);
    if (!arms_keep_apart(&c))
        for (size_t i = 0; i < c.arm_count; i++) c.arms[i].bend = 0;
    return c;
}

/* ---- the text file ---- */

static void put_row(tg_text *b, v3 p, double radius) { tg_text_put(b, "%.7f, %.7f, %.7f, %.7f\n", p.x, p.y, p.z, radius); }

/* Arm a's rows from row `from`, outward or (inward) back to the centre. */
static void put_arm(tg_text *b, const sweep_case *c, const arm_spec *a, size_t from, int inward)
{
    static v3 rows[MAX_ROWS + 2];
    size_t n = arm_rows(c, a, rows);
    for (size_t k = from; k < n; k++) put_row(b, rows[inward ? n - 1 - k : k], a->radius);
}

/* A ball of radius c->ball about the centre: rings 10 degrees apart from
 * pole to pole along c->ball_axis, as src/formats/swc_paths.c writes a soma. */
static void put_ball(tg_text *b, const sweep_case *c)
{
    for (int k = 0; k < 18; k++) {
        double a = 5 + 10 * k;
        put_row(b, v_add(c->centre, v_scale(c->ball_axis, -c->ball * tg_cos_deg(a))), c->ball * tg_sin_deg(a));
    }
    tg_text_put(b, "\n");
}

/* The case's paths: a Y's trunk in to the centre and its daughters out; a
 * T's trunk through it and the branch out; the other arms out, the first
 * in (either way round must do); the ball first. */
static char *case_text(const sweep_case *c)
{
    tg_text b = {0};
    tg_text_put(&b, "X, Y, Z, Radius\n");
    if (c->kind == KIND_BALL) put_ball(&b, c);
    for (size_t i = 0; i < c->arm_count; i++) {
        if (c->kind == KIND_T && i == 0) continue;
        put_arm(&b, c, &c->arms[i], 0, i == 0 || (c->kind == KIND_T && i == 1));
        if (c->kind == KIND_T && i == 1) put_arm(&b, c, &c->arms[0], 1, 0);
        tg_text_put(&b, "\n");
    }
    return b.text;
}

static void describe(const sweep_case *c, char *out, size_t size)
{
    int n = snprintf(out, size, "%s, %d sides, rows %.3f radii apart%s:", KIND_NAME[c->kind], c->sides, c->spacing,
                     c->ball > 0 ? ", ball 1" : "");
    for (size_t i = 0; i < c->arm_count && n > 0 && (size_t)n < size; i++) {
        const arm_spec *a = &c->arms[i];
        double first = angle_between(a->dir, c->arms[i ? 0 : 1].dir);
        n += snprintf(out + n, size - (size_t)n, " [r %.2f, %.0f deg to arm %d, bend %.2f]", a->radius, first, i ? 0 : 1, a->bend);
    }
}

/* ---- one tree built and checked ---- */

enum { FAIL_BUILD, FAIL_OPEN, FAIL_CROSSING, FAIL_KINDS };
static const char *const FAIL_NAME[FAIL_KINDS] = {"build refused", "joined but not closed", "piece crosses the mesh"};

typedef struct outcome {
    size_t joined, left, expected;
    int failed[FAIL_KINDS];
    char why[700];
} outcome;

static outcome run_case(const sweep_case *c, const char *text)
{
    outcome out;
    memset(&out, 0, sizeof out);
    tg_centreline line = tg_test_parse(text);
    tg_tube_options o = tg_tube_defaults(&line);
    o.caps = TG_CAPS_ROUND;
    o.marks = 0;  /* patches of their own inside the wall: not part of the surface */
    o.junctions = 1;
    o.sides = c->sides;
    tg_tube t;
    tg_error err;
    if (tg_tube_build(&line, &o, &t, &err) != 0) {
        out.failed[FAIL_BUILD] = 1;
        snprintf(out.why, sizeof out.why, "%s", err.message);
        tg_centreline_free(&line);
        return out;
    }
    out.joined = t.junctions, out.left = t.unjoined;
    if (t.junctions > 0 && t.unjoined == 0)
        out.failed[FAIL_OPEN] = !tg_closed_manifold(t.positions, t.vertex_count, t.indices, t.triangle_count, out.why, sizeof out.why);
    size_t a = 0, b = 0, first = t.wall_triangles + t.cap_triangles;
    size_t crossings = tg_mesh_crossings(t.positions, t.indices, t.triangle_count, first, t.join_triangles, &a, &b);
    if (crossings) {
        out.failed[FAIL_CROSSING] = 1;
        const char *whose = b < t.wall_triangles ? "wall" : (b < first ? "cap" : "piece");
        snprintf(out.why, sizeof out.why, "%zu crossings, the first piece triangle %zu and %s triangle %zu; %zu junctions left", crossings,
                 a - first, whose, b, t.unjoined);
    }
    tg_tube_free(&t);
    tg_centreline_free(&line);
    return out;
}

/* ---- the sweep ---- */

typedef struct tally {
    size_t cases, junctions, expected, joined;
    size_t kind_junctions[KINDS], kind_joined[KINDS];
    size_t sides_junctions[3], sides_joined[3];
    size_t failed[FAIL_KINDS];
} tally;

static int sides_slot(int sides) { return sides == 24 ? 0 : (sides == 48 ? 1 : 2); }

static void save_failure(size_t index, const char *text)
{
    char path[200];
    assert_int_equal(system("mkdir -p " OUT), 0);
    snprintf(path, sizeof path, OUT "/case-%zu.txt", index);
    tg_write_text(path, text);
}

static void count_case(tally *s, size_t index)
{
    sweep_case c = make_case(index);
    char *text = case_text(&c);
    outcome o = run_case(&c, text);
    size_t junctions = o.joined + o.left;
    s->cases++, s->junctions += junctions, s->expected += c.junctions, s->joined += o.joined;
    s->kind_junctions[c.kind] += junctions, s->kind_joined[c.kind] += o.joined;
    s->sides_junctions[sides_slot(c.sides)] += junctions, s->sides_joined[sides_slot(c.sides)] += o.joined;
    if (o.left && getenv("TG_SWEEP_VERBOSE")) {
        char what[600];
        describe(&c, what, sizeof what);
        print_message("case %zu: %zu of %zu left: %s\n", index, o.left, junctions, what);
    }
    for (int k = 0; k < FAIL_KINDS; k++)
        if (o.failed[k]) {
            char what[600];
            describe(&c, what, sizeof what);
            print_message("case %zu: %s (%s)\n  %s\n", index, FAIL_NAME[k], o.why, what);
            s->failed[k]++;
            save_failure(index, text);
        }
    free(text);
}

static double share(size_t part, size_t whole) { return whole ? 100.0 * (double)part / (double)whole : 0; }

static void print_tally(const tally *s)
{
    print_message("%zu trees, %zu junctions, %zu joined (%.1f%%)\n", s->cases, s->junctions, s->joined, share(s->joined, s->junctions));
    for (int k = 0; k < KINDS; k++)
        print_message("  %-5s %4zu junctions, %5.1f%% joined\n", KIND_NAME[k], s->kind_junctions[k],
                      share(s->kind_joined[k], s->kind_junctions[k]));
    static const int SIDES[3] = {24, 48, 360};
    for (int k = 0; k < 3; k++)
        print_message("  %3d sides %4zu junctions, %5.1f%% joined\n", SIDES[k], s->sides_junctions[k],
                      share(s->sides_joined[k], s->sides_junctions[k]));
    for (int k = 0; k < FAIL_KINDS; k++) print_message("  failures, %s: %zu\n", FAIL_NAME[k], s->failed[k]);
}

static size_t case_count(void)
{
    const char *n = getenv("TG_SWEEP_CASES");
    return n && atoi(n) > 0 ? (size_t)atoi(n) : CASES;
}

/* Every tree has its one junction, joined or left; none joined is open
 * or crossed; and most are joined (a sweep that joins nothing proves nothing). */
static void test_random_junctions_are_sound(void **state)
{
    (void)state;
    tally s;
    memset(&s, 0, sizeof s);
    const char *only = getenv("TG_SWEEP_ONLY");
    if (only) count_case(&s, (size_t)atol(only));
    for (size_t i = 0; !only && i < case_count(); i++) count_case(&s, i);
    print_tally(&s);
    assert_int_equal(s.junctions, s.expected);
    for (int k = 0; k < FAIL_KINDS; k++) assert_int_equal(s.failed[k], 0);
    assert_true(only || s.joined * 10 >= s.junctions * 7);
}

/* The crossing check itself: a triangle through another crosses it, and
 * one sharing a corner with it whose far edge passes through it; one
 * apart, one meeting it at a corner only and one folded onto it across an
 * edge do not. */
static size_t pair_crossings(uint32_t a0, uint32_t a1, uint32_t a2, uint32_t b0, uint32_t b1, uint32_t b2)
{
    static const float positions[] = {0, 0, 0, 2, 0, 0, 0, 2, 0,                   /* 0-2: in z = 0 */
                                      0.5f, 0.5f, -1, 0.5f, 0.5f, 1, 1.5f, 0.2f, 0,  /* 3-5: through it */
                                      5, 5, 5, 6, 5, 5, 5, 6, 5,                   /* 6-8: apart */
                                      -1, 0, 1, -1, 1, 1,                          /* 9-10: at corner 0, beside it */
                                      0.6f, 0.4f, 1,                               /* 11: with 3, an edge through it */
                                      1, 1, 0.5f};                                 /* 12: folded onto edge 0-1 */
    const uint32_t indices[6] = {a0, a1, a2, b0, b1, b2};
    size_t a = 9, b = 9, n = tg_mesh_crossings(positions, indices, 2, 0, 1, &a, &b);
    if (n) assert_true(a == 0 && b == 1);
    return n;
}

static void test_the_crossing_check_sees_crossings(void **state)
{
    (void)state;
    assert_int_equal(pair_crossings(0, 1, 2, 3, 4, 5), 1);
    assert_int_equal(pair_crossings(0, 1, 2, 0, 3, 11), 1);
    assert_int_equal(pair_crossings(0, 1, 2, 6, 7, 8), 0);
    assert_int_equal(pair_crossings(0, 1, 2, 0, 9, 10), 0);
    assert_int_equal(pair_crossings(0, 1, 2, 1, 0, 12), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_crossing_check_sees_crossings),
        cmocka_unit_test(test_random_junctions_are_sound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
