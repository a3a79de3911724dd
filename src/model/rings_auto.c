/* Auto geometry: rings oriented by the path itself, in any plane and in 3D.
 *
 * Frame. Each segment j carries a unit tangent t_j and a reference vector
 * R_j perpendicular to it. Going round a bend, R is reflected in the plane
 * that bisects the bend (normal b = t_j + t_{j+1}): for a polyline that is
 * exactly the rotation-minimising frame (the double reflection method of
 * Wang et al., ACM TOG 2008, with the second reflection the identity), so a
 * tube does not twist along its length. S_j = t_j x R_j.
 *
 * Mitre. The ring at a bend is where the incoming cylinder (radius r about
 * segment j) meets the bisecting plane: project the circle point
 * P + r (cos phi R + sin phi S) along t_j onto the plane. That is the ellipse
 * with radius r across the bend and r / cos(bend / 2) along it, and the
 * outgoing cylinder meets the plane in the very same points, so neighbouring
 * segments join with neither overshoot (thesis 5.3.2, Figure 5.15) nor
 * pinching. Bends sharper than `sharp_bend` degrees are first replaced by a
 * rounded corner (a quadratic Bezier of 8 segments) so no ring becomes a spike.
 *
 * Radius. Files without an angle column give the tube radius. Thesis files
 * store at a bend row the mitre's long radius (Appendix B: 0.706, about
 * 0.5 sqrt 2 at a right angle), so there the radius across is radius *
 * cos(bend / 2); with the revised format it is the minor radius.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rings.h"

#define CORNER_STEPS 8

typedef struct { dvec3 p; double r; float rgb[3]; size_t row; } point;

static dvec3 row_centre(const tg_row *r) { return dv(r->x, r->y, r->z); }

/* cos(bend / 2) at interior row i of a path, 1 at its ends. */
static double half_bend_cosine(const tg_row *rows, size_t first, size_t count, size_t i)
{
    if (i == first || i + 1 == first + count) return 1.0;
    dvec3 a = dv_normalize(dv_sub(row_centre(&rows[i]), row_centre(&rows[i - 1])));
    dvec3 b = dv_normalize(dv_sub(row_centre(&rows[i + 1]), row_centre(&rows[i])));
    return sqrt(dv_dot(dv_add(a, b), dv_add(a, b))) / 2.0;
}

static double radius_across(const tg_centreline *c, const tg_path *path, size_t i)
{
    const tg_row *r = &c->rows[i];
    if (c->has_minor) return r->minor;
    if (c->has_angle) return r->major * half_bend_cosine(c->rows, path->first, path->count, i);
    return r->major;
}

static point make_point(dvec3 p, double r, const tg_row *row, size_t index)
{
    point q = {p, r, {row->r, row->g, row->b}, index};
    return q;
}

/* Appends q unless it repeats the last point; with pts NULL only counts
 * (an upper bound, used to size the arrays). */
static void push(point *pts, size_t *n, point q)
{
    if (!pts) {
        (*n)++;
        return;
    }
    if (*n > 0) {
        dvec3 d = dv_sub(q.p, pts[*n - 1].p);
        if (d.x == 0 && d.y == 0 && d.z == 0) return;  /* a rounded corner can meet its neighbour */
    }
    pts[(*n)++] = q;
}

/* The path's points, sharp corners replaced by quadratic Bezier arcs. */
static size_t path_points(const tg_centreline *c, const tg_path *path, double cos_sharp, point *pts)
{
    size_t n = 0, end = path->first + path->count;
    for (size_t i = path->first; i < end; i++) {
        const tg_row *row = &c->rows[i];
        dvec3 p = row_centre(row);
        double r = radius_across(c, path, i);
        if (i == path->first || i + 1 == end) {
            push(pts, &n, make_point(p, r, row, i));
            continue;
        }
        dvec3 in = dv_sub(p, row_centre(row - 1)), out = dv_sub(row_centre(row + 1), p);
        double lin = sqrt(dv_dot(in, in)), lout = sqrt(dv_dot(out, out));
        dvec3 tin = dv_scale(in, 1 / lin), tout = dv_scale(out, 1 / lout);
        if (dv_dot(tin, tout) >= cos_sharp) {
            push(pts, &n, make_point(p, r, row, i));
            continue;
        }
        double d = 0.45 * (lin < lout ? lin : lout);
        dvec3 a = dv_sub(p, dv_scale(tin, d)), b = dv_add(p, dv_scale(tout, d));
        for (int k = 0; k <= CORNER_STEPS; k++) {
            double s = (double)k / CORNER_STEPS, w0 = (1 - s) * (1 - s), w1 = 2 * (1 - s) * s, w2 = s * s;
            dvec3 q = dv_add(dv_add(dv_scale(a, w0), dv_scale(p, w1)), dv_scale(b, w2));
            push(pts, &n, make_point(q, r, row, i));
        }
    }
    return n;
}

static dvec3 initial_reference(dvec3 t)
{
    dvec3 axis = fabs(t.x) < 0.9 ? dv(1, 0, 0) : dv(0, 1, 0);  /* world X, as the thesis rings */
    return dv_normalize(dv_sub(axis, dv_scale(t, dv_dot(axis, t))));
}

/* R reflected in the plane with normal b, then made exactly perpendicular to t. */
static dvec3 transport(dvec3 r, dvec3 b, dvec3 t)
{
    double bb = dv_dot(b, b);
    if (bb > 1e-24) r = dv_sub(r, dv_scale(b, 2 * dv_dot(r, b) / bb));
    return dv_normalize(dv_sub(r, dv_scale(t, dv_dot(r, t))));
}

static void set_ring(tg_ring *ring, const point *q, dvec3 t, dvec3 R, dvec3 b)
{
    dvec3 S = dv_cross(t, R);
    double tb = dv_dot(t, b);
    ring->centre = q->p;
    if (tb > 1e-9) {  /* project the circle along t onto the plane normal to b */
        ring->u = dv_scale(dv_sub(R, dv_scale(t, dv_dot(R, b) / tb)), q->r);
        ring->v = dv_scale(dv_sub(S, dv_scale(t, dv_dot(S, b) / tb)), q->r);
        ring->plane_normal = dv_normalize(b);
    } else {          /* a full reversal: fall back to the plane across t */
        ring->u = dv_scale(R, q->r);
        ring->v = dv_scale(S, q->r);
        ring->plane_normal = t;
    }
    memcpy(ring->rgb, q->rgb, sizeof ring->rgb);
    ring->row = q->row;
}

static void rings_for_points(const point *pts, size_t n, tg_ring *rings)
{
    dvec3 t = dv_normalize(dv_sub(pts[1].p, pts[0].p));
    dvec3 R = initial_reference(t);
    set_ring(&rings[0], &pts[0], t, R, t);
    for (size_t i = 1; i + 1 < n; i++) {
        dvec3 next = dv_normalize(dv_sub(pts[i + 1].p, pts[i].p));
        dvec3 b = dv_add(t, next);
        set_ring(&rings[i], &pts[i], t, R, b);
        R = transport(R, b, next);
        t = next;
    }
    set_ring(&rings[n - 1], &pts[n - 1], t, R, t);
}

size_t tg_rings_auto_count(const tg_centreline *c, double sharp_bend, size_t *per_path)
{
    double cos_sharp = tg_cos_deg(sharp_bend);
    size_t total = 0;
    for (size_t p = 0; p < c->path_count; p++) {
        size_t n = path_points(c, &c->paths[p], cos_sharp, NULL);
        if (per_path) per_path[p] = n;
        total += n;
    }
    return total;
}

/* Every path's rings into out, which has room for them, through pts, which
 * has room for the longest path's points. */
static void place_rings(const tg_centreline *c, double cos_sharp, point *pts, tg_ring_list *out)
{
    size_t total = 0;
    for (size_t p = 0; p < c->path_count; p++) {
        size_t n = path_points(c, &c->paths[p], cos_sharp, pts);
        rings_for_points(pts, n, out->rings + total);
        out->path_first[p] = total;
        out->path_count[p] = n;
        total += n;
    }
    out->count = total;
    out->path_total = c->path_count;
}

int tg_rings_auto(const tg_centreline *c, double sharp_bend, tg_ring_list *out)
{
    double cos_sharp = tg_cos_deg(sharp_bend);
    size_t most = 0, longest = 0;
    for (size_t p = 0; p < c->path_count; p++) {
        size_t n = path_points(c, &c->paths[p], cos_sharp, NULL);
        most += n;
        if (n > longest) longest = n;
    }
    point *pts = malloc(longest * sizeof *pts);
    int rc = pts && tg_rings_alloc(out, most, c->path_count) == 0 ? 0 : -1;
    if (rc == 0) place_rings(c, cos_sharp, pts, out);
    free(pts);
    return rc;
}
