/* The junction's directions: the piece is built on the sphere of
 * directions about the junction's centre, then carried out along each
 * direction's ray onto the surface (junction.c). Here the directions are
 * chosen: every port vertex's own; about each port, collars of directions
 * just outside the cone its ring makes, the first with a third as many as
 * the ring, each next with half as many as the one before, so that the piece's triangles grow from the ring's side step to
 * the coarse spacing; and a coarse, even spread (a Fibonacci sphere) over
 * the rest. A collar direction belongs to the port whose cone it is
 * nearest, and a coarse one must clear every collar, so that no two
 * directions crowd one another. */
#include "junction_parts.h"

#include <math.h>

#include "3dgen/maths.h"

/* A collar's fewest directions: fewer make a star of long triangles
 * where the collars give way to the coarse spread. */
#define COLLAR_LEAST 12

/* The coarse spacing, as an angle: a ninth as many directions round a
 * great circle as the rings have sides, from 20 to 40 (360 sides: 40,
 * 9 degrees apart), and the coarse spread's count, its sphere's area over
 * a step's square (and a sixth more: the spread is not a lattice). */
static int coarse_round(int sides) { return sides / 9 < 20 ? 20 : (sides / 9 > 40 ? 40 : sides / 9); }
static double coarse_step(int sides) { return 2 * TG_PI / coarse_round(sides); }
static size_t coarse_count(int sides) { double r = coarse_round(sides); return (size_t)(1.17 * 4 * TG_PI * r * r / (4 * TG_PI * TG_PI)); }

/* cos(a + g) from cos a (a in [0, pi]) and g >= 0 in radians; -1 once
 * a + g reaches pi. Angles stay cosines: no inverse trigonometry. */
static double cos_sum(double cos_a, double g)
{
    double cos_g = tg_cos(g);
    if (cos_a <= -cos_g) return -1;
    double sin_a = sqrt(1 - cos_a * cos_a);
    return cos_a * cos_g - sin_a * tg_sin(g);
}

/* Direction d lies within angle g outside cone c (or inside it). */
static int near_cone(const jcone *c, dvec3 d, double g) { return dv_dot(c->axis, d) > cos_sum(c->cos_half, g); }

/* Two unit vectors square to d and to each other. */
static void frame_of(dvec3 d, dvec3 *e1, dvec3 *e2)
{
    dvec3 pick = fabs(d.x) < 0.6 ? dv(1, 0, 0) : dv(0, 1, 0);
    *e1 = dv_normalize(dv_cross(d, pick));
    *e2 = dv_cross(d, *e1);
}

void tg_jcones_measure(const jports *j, dvec3 centre, jcone *cones)
{
    for (size_t p = 0; p < j->count; p++) {
        const tg_junction_arm *a = &j->arms[j->arm_of[p]];
        dvec3 axis = dv(0, 0, 0);
        for (int k = 0; k < j->sides; k++) {
            const float *v = a->ring + 3 * (size_t)k;
            axis = dv_add(axis, dv_normalize(dv_sub(dv(v[0], v[1], v[2]), centre)));
        }
        axis = dv_normalize(axis);
        double cos_half = 1;
        for (int k = 0; k < j->sides; k++) {
            const float *v = a->ring + 3 * (size_t)k;
            double c = dv_dot(axis, dv_normalize(dv_sub(dv(v[0], v[1], v[2]), centre)));
            cos_half = c < cos_half ? c : cos_half;
        }
        cones[p] = (jcone){axis, cos_half, 2 * TG_PI * sqrt(1 - cos_half * cos_half) / j->sides, 0};
    }
}

/* The collars of port p: directions added to out (n of them at most room). */
static size_t add_collars(jcone *cones, size_t count, size_t p, int sides, dvec3 *out, size_t room)
{
    jcone *c = &cones[p];
    dvec3 e1, e2;
    frame_of(c->axis, &e1, &e2);
    size_t n = 0;
    double gap = 0, step = c->step;
    int m = sides;
    for (int level = 1; step < coarse_step(sides) && m > COLLAR_LEAST; level++) {
        int shrink = level == 1 ? 3 : 2;  /* a third of the ring's first: the fans of three cost little to see */
        m = m / shrink > COLLAR_LEAST ? m / shrink : COLLAR_LEAST;
        step *= shrink;
        gap += 0.87 * step;
        c->collar = gap;
        double cos_beta = cos_sum(c->cos_half, gap), sin_beta = sqrt(1 - cos_beta * cos_beta);
        if (cos_beta < -0.98) break;  /* all but the far pole: nothing left to spread over */
        for (int i = 0; i < m && n < room; i++) {
            double phi = 2 * TG_PI * (i + 0.5 * (level & 1)) / m;
            dvec3 round = dv_add(dv_scale(e1, tg_cos(phi)), dv_scale(e2, tg_sin(phi)));
            dvec3 d = dv_normalize(dv_add(dv_scale(c->axis, cos_beta), dv_scale(round, sin_beta)));
            int mine = 1;
            for (size_t q = 0; q < count && mine; q++)
                if (q != p && near_cone(&cones[q], d, gap)) mine = 0;  /* nearer cone q: its collar's */
            if (mine) out[n++] = d;
        }
    }
    return n;
}

/* The coarse spread: the directions of a Fibonacci sphere of `total`
 * points that clear every port's collars by half the coarse step. */
static size_t add_coarse(const jcone *cones, size_t count, int sides, dvec3 *out, size_t room)
{
    size_t total = coarse_count(sides);
    double step = coarse_step(sides);
    size_t n = 0;
    const double golden = TG_PI * (3 - sqrt(5.0));
    for (size_t i = 0; i < total && n < room; i++) {
        double z = 1 - (2 * (double)i + 1) / (double)total, r = sqrt(1 - z * z), phi = golden * (double)i;
        dvec3 d = dv(r * tg_cos(phi), r * tg_sin(phi), z);
        int clear = 1;
        for (size_t q = 0; q < count && clear; q++)
            if (near_cone(&cones[q], d, cones[q].collar + 0.5 * step)) clear = 0;
        if (clear) out[n++] = d;
    }
    return n;
}

/* The crease between ports p and q: the directions as far outside both
 * cones, by g from where the two first meet (on the great circle through
 * both axes: the crotch's deepest point) outward, g's steps doubling from
 * the ports' side step to the coarse one, up to the wider collar. There
 * the blended surface bends most, across the crease, and the collars on
 * either side do not reach: without these the triangles between them
 * would span the saddle as a flat web. Each direction solves
 * d = alpha a + beta b + gamma (a x b) / |a x b| with d.a = cos(half_p + g),
 * d.b = cos(half_q + g) and |d| = 1: two, gamma either sign. */
typedef struct crease { dvec3 a, b, across; double c, s2; const jcone *p, *q; } crease;

/* What is left of |d|^2 = 1 for gamma^2 at g (negative: the cones not met yet), and alpha, beta. */
static double crease_rest(const crease *k, double g, double *alpha, double *beta)
{
    double A = cos_sum(k->p->cos_half, g), B = cos_sum(k->q->cos_half, g);
    *alpha = (A - B * k->c) / k->s2, *beta = (B - A * k->c) / k->s2;
    return 1 - (*alpha * *alpha + *beta * *beta + 2 * *alpha * *beta * k->c);
}

static size_t add_crease(const jcone *cones, size_t count, size_t p, size_t q, int sides, dvec3 *out, size_t room)
{
    crease k = {cones[p].axis, cones[q].axis, dv_cross(cones[p].axis, cones[q].axis), dv_dot(cones[p].axis, cones[q].axis), 0,
                &cones[p], &cones[q]};
    k.s2 = 1 - k.c * k.c;
    if (!(k.s2 > 1e-8)) return 0;
    k.across = dv_normalize(k.across);
    double alpha, beta, lo = 0, hi = cones[p].collar > cones[q].collar ? cones[p].collar : cones[q].collar, wide = hi;
    if (crease_rest(&k, hi, &alpha, &beta) < 0) return 0;  /* the collars do not meet */
    for (int i = 0; i < 48 && crease_rest(&k, lo, &alpha, &beta) < 0; i++) {  /* where the cones first meet */
        double mid = (lo + hi) / 2;
        if (crease_rest(&k, mid, &alpha, &beta) < 0) lo = mid;
        else hi = mid;
    }
    double g = crease_rest(&k, lo, &alpha, &beta) >= 0 ? lo : hi;
    double step = 2 * (cones[p].step > cones[q].step ? cones[p].step : cones[q].step);
    size_t n = 0;
    for (int level = 0; g <= wide && n + 2 <= room && level < 64; level++, g += step, step = step * 2 < coarse_step(sides) ? step * 2 : step) {
        double rest = crease_rest(&k, g, &alpha, &beta);
        rest = rest > 0 ? rest : 0;
        for (int sign = -1; sign <= 1; sign += 2) {
            if (sign > 0 && level == 0) break;  /* the deepest point: one */
            dvec3 d = dv_normalize(dv_add(dv_add(dv_scale(k.a, alpha), dv_scale(k.b, beta)), dv_scale(k.across, sign * sqrt(rest))));
            int mine = 1;
            for (size_t r = 0; r < count && mine; r++)
                if (r != p && r != q && near_cone(&cones[r], d, g)) mine = 0;
            if (mine) out[n++] = d;
        }
    }
    return n;
}

/* The ports' vertices, their collars (half as many as a ring, then a
 * quarter, ..., COLLAR_LEAST at least: fewer than a ring and that many a
 * level more) and
 * the coarse spread. */
size_t tg_jsphere_room(const jports *j)
{
    return j->count * (2 * (size_t)j->sides + COLLAR_LEAST * 32) + j->count * j->count * 128 + coarse_count(j->sides) + 8;
}

size_t tg_jsphere_extra(jcone *cones, const jports *j, dvec3 *out, size_t room)
{
    size_t n = 0;
    for (size_t p = 0; p < j->count; p++) n += add_collars(cones, j->count, p, j->sides, out + n, room - n);
    for (size_t p = 0; p < j->count; p++)
        for (size_t q = p + 1; q < j->count; q++) n += add_crease(cones, j->count, p, q, j->sides, out + n, room - n);
    return n + add_coarse(cones, j->count, j->sides, out + n, room - n);
}
