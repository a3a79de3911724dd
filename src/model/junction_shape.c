/* The junction's shape: each arm a chain of cone segments along its axis
 * samples, the centre a ball, their signed distances joined by a smooth
 * minimum, so that arms meet in rounded saddles rather than creases; and
 * the projection of a point onto that surface along the ray from the
 * centre (the piece is star-shaped about it). Only + - * / and sqrt:
 * the same bits everywhere (docs/determinism.md). */
#include "junction_parts.h"

#include <math.h>

typedef struct shape_value { double distance, radius; dvec3 gradient; } shape_value;

/* A unit vector along d, or along `fallback` where d is zero (a point on
 * an axis: any direction is as good as another for the gradient). */
static dvec3 unit_or(dvec3 d, dvec3 fallback)
{
    double len = sqrt(dv_dot(d, d));
    return len > 0 ? dv_scale(d, 1.0 / len) : fallback;
}

/* One arm's tube: the nearest of its segments, each a cone of linearly
 * varying radius measured square to the axis (exact for the straight,
 * slowly tapering arms of a centreline). */
static shape_value arm_value(const tg_junction_arm *arm, dvec3 p)
{
    const tg_arm_sample *s = arm->axis;
    shape_value best = {HUGE_VAL, s[0].radius, dv(0, 0, 1)};
    size_t segments = arm->axis_count > 1 ? arm->axis_count - 1 : 1;
    for (size_t i = 0; i < segments; i++) {
        const tg_arm_sample *a = &s[i], *b = &s[arm->axis_count > 1 ? i + 1 : i];
        dvec3 ab = dv_sub(b->centre, a->centre);
        double len2 = dv_dot(ab, ab), t = len2 > 0 ? dv_dot(dv_sub(p, a->centre), ab) / len2 : 0;
        t = t < 0 ? 0 : (t > 1 ? 1 : t);
        dvec3 off = dv_sub(p, dv_add(a->centre, dv_scale(ab, t)));
        double r = a->radius + t * (b->radius - a->radius), d = sqrt(dv_dot(off, off)) - r;
        if (d < best.distance) best = (shape_value){d, r, unit_or(off, arm->port_normal)};
    }
    return best;
}

/* The polynomial smooth minimum of two signed distances over width k,
 * with its gradient: the two gradients weighted as the minimum leans. */
static shape_value smooth_min(shape_value a, shape_value b, double k)
{
    double gap = fabs(a.distance - b.distance);
    shape_value lo = a.distance <= b.distance ? a : b, hi = a.distance <= b.distance ? b : a;
    if (!(k > 0) || gap >= k) return lo;
    double h = (k - gap) / k;
    dvec3 g = dv_add(dv_scale(lo.gradient, 1 - h / 2), dv_scale(hi.gradient, h / 2));
    shape_value out = {lo.distance - k * h * h / 4, lo.radius, unit_or(g, lo.gradient)};
    return out;
}

jsample tg_jshape_eval(const jshape *s, dvec3 p)
{
    shape_value acc = {HUGE_VAL, 0, dv(0, 0, 1)};
    double nearest = HUGE_VAL;
    jsample out = {0, dv(0, 0, 1), 0};
    for (size_t i = 0; i < s->arm_count; i++) {
        shape_value v = arm_value(&s->arms[i], p);
        if (v.distance < nearest) nearest = v.distance, out.arm = i;
        double k = TG_JUNCTION_BLEND * (acc.radius < v.radius && i > 0 ? acc.radius : v.radius);
        acc = i == 0 ? v : smooth_min(acc, v, k);
    }
    if (s->centre_radius > 0) {
        dvec3 off = dv_sub(p, s->centre);
        shape_value ball = {sqrt(dv_dot(off, off)) - s->centre_radius, s->centre_radius, unit_or(off, dv(0, 0, 1))};
        double k = TG_JUNCTION_BLEND * (acc.radius < ball.radius ? acc.radius : ball.radius);
        acc = s->arm_count ? smooth_min(acc, ball, k) : ball;
    }
    out.distance = acc.distance;
    out.gradient = acc.gradient;
    return out;
}

/* The first crossing of the surface along the ray from the centre through
 * p: the ray is stepped out by a 32nd of the reach until it is outside,
 * then the crossing found in that step by regula falsi (the Illinois
 * variant, which halves the weight of an end kept twice). The first
 * crossing is the near side of the piece wherever the shape is not
 * star-shaped about the centre (an arm curving away): the far side of a
 * bend is never reached. -1 when the ray never leaves the shape. */
int tg_jshape_project(const jshape *s, dvec3 p, dvec3 *on, jsample *at)
{
    dvec3 ray = dv_sub(p, s->centre);
    double len = sqrt(dv_dot(ray, ray)), step = s->reach / 32, lo = 0, hi = 0;
    if (!(len > 0)) return -1;
    ray = dv_scale(ray, 1.0 / len);
    /* from the inner ball every arm holds (it starts at the centre), inside the shape */
    lo = hi = 0.9 * s->inner;
    jsample v = tg_jshape_eval(s, dv_add(s->centre, dv_scale(ray, hi)));
    double f_lo = v.distance, f_hi = f_lo;
    for (int i = 1; i <= 32 && f_hi < 0; i++) {
        lo = hi, f_lo = f_hi, hi = 0.9 * s->inner + step * i;
        v = tg_jshape_eval(s, dv_add(s->centre, dv_scale(ray, hi)));
        f_hi = v.distance;
    }
    if (f_hi < 0) return -1;
    double t = hi;
    for (int k = 0, kept = 0; k < 64 && fabs(v.distance) > s->tolerance && hi - lo > 1e-3 * s->tolerance; k++) {
        t = hi - f_hi * (hi - lo) / (f_hi - f_lo);
        t = t > lo && t < hi ? t : (lo + hi) / 2;
        v = tg_jshape_eval(s, dv_add(s->centre, dv_scale(ray, t)));
        if (v.distance < 0) {
            lo = t, f_lo = v.distance;
            if (kept == 1) f_hi /= 2;
            kept = 1;
        } else {
            hi = t, f_hi = v.distance;
            if (kept == -1) f_lo /= 2;
            kept = -1;
        }
    }
    *on = dv_add(s->centre, dv_scale(ray, t));
    *at = v;
    return 0;
}
