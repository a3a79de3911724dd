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

/* Newton's method along the ray, kept inside the bracket [lo, hi] that
 * holds the crossing (bisection when a step would leave it): a handful of
 * evaluations for a point already near the surface, as refinement's
 * midpoints are. The crossing must be outward and not grazing, or the
 * ray may meet the surface again farther on. */
int tg_jshape_project(const jshape *s, dvec3 p, dvec3 *on, jsample *at)
{
    dvec3 ray = dv_sub(p, s->centre);
    double t = sqrt(dv_dot(ray, ray)), lo = 0, hi = s->reach;
    if (!(t > 0)) return -1;
    ray = dv_scale(ray, 1.0 / t);
    if (t > hi) t = hi;
    for (int step = 0; step < 80; step++) {
        jsample v = tg_jshape_eval(s, dv_add(s->centre, dv_scale(ray, t)));
        double slope = dv_dot(v.gradient, ray);
        if (fabs(v.distance) <= s->tolerance) {
            *on = dv_add(s->centre, dv_scale(ray, t));
            *at = v;
            return slope > 0.05 ? 0 : -1;
        }
        if (v.distance < 0) lo = t;
        else hi = t;
        double next = slope > 0.05 ? t - v.distance / slope : -1;
        t = next > lo && next < hi ? next : (lo + hi) / 2;
        if (hi - lo <= s->tolerance * 1e-3) break;
    }
    return -1;
}

/* Newton's method along the gradient, for a point already near the
 * surface: it keeps a point of a straight arm at its place along the
 * axis, where the ray from the centre would push a point just behind a
 * port past the port's plane. */
int tg_jshape_settle(const jshape *s, dvec3 p, dvec3 *on, jsample *at)
{
    for (int step = 0; step < 12; step++) {
        jsample v = tg_jshape_eval(s, p);
        if (fabs(v.distance) <= s->tolerance) {
            *on = p, *at = v;
            return dv_dot(v.gradient, dv_sub(p, s->centre)) > 0 ? 0 : -1;
        }
        p = dv_sub(p, dv_scale(v.gradient, v.distance));
    }
    return -1;
}
