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
 * rounded corner (a quadratic Bezier of 8 segments; resampled, a circular
 * arc) so no ring becomes a spike.
 *
 * Radius. Files without an angle column give the tube radius. Thesis files
 * store at a bend row the mitre's long radius (Appendix B: 0.706, about
 * 0.5 sqrt 2 at a right angle), so there the radius across is radius *
 * cos(bend / 2); with the revised format it is the minor radius.
 *
 * Resampling (tg_tube_options.resample, resample.c): the rows are thinned
 * before the corners are rounded, and the points whose rings would cross
 * a neighbour's are left out after; without it every row is a ring.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "resample.h"

#define CORNER_STEPS 8

typedef tg_path_point point;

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

/* The path's rows as points. */
static void row_points(const tg_centreline *c, const tg_path *path, point *out)
{
    for (size_t i = path->first; i < path->first + path->count; i++) {
        const tg_row *row = &c->rows[i];
        out[i - path->first] = (point){row_centre(row), radius_across(c, path, i), {row->r, row->g, row->b}, i};
    }
}

static point moved(const point *q, dvec3 p)
{
    point m = *q;
    m.p = p;
    return m;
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

/* Point k of the rounded corner from a past p to b: the quadratic Bezier
 * a, p, b; or, when circular, the rational one with weight w = cos(turn / 2)
 * at p, which is the circular arc tangent to both legs (Piegl and Tiller,
 * The NURBS Book, section 7.3). The arc bends evenly, by its radius d /
 * tan(turn / 2) throughout, where the Bezier's apex bends about
 * cos(turn / 2) times as tightly: resampling rounds with it, so that a
 * corner's rings cross where a path turns tighter than its tube is wide
 * (resample.c) and not wherever it turns sharply. */
static dvec3 corner_point(dvec3 a, dvec3 p, dvec3 b, int k, int circular, double w)
{
    double s = (double)k / CORNER_STEPS, w0 = (1 - s) * (1 - s), w1 = 2 * (1 - s) * s, w2 = s * s;
    if (!circular) return dv_add(dv_add(dv_scale(a, w0), dv_scale(p, w1)), dv_scale(b, w2));
    w1 *= w;
    return dv_scale(dv_add(dv_add(dv_scale(a, w0), dv_scale(p, w1)), dv_scale(b, w2)), 1 / (w0 + w1 + w2));
}

/* The m points in, sharp corners replaced by arcs (corner_point). */
static size_t round_corners(const point *in, size_t m, double cos_sharp, int circular, point *pts)
{
    size_t n = 0;
    for (size_t i = 0; i < m; i++) {
        dvec3 p = in[i].p;
        if (i == 0 || i + 1 == m) {
            push(pts, &n, in[i]);
            continue;
        }
        dvec3 to = dv_sub(p, in[i - 1].p), from = dv_sub(in[i + 1].p, p);
        double lin = sqrt(dv_dot(to, to)), lout = sqrt(dv_dot(from, from));
        dvec3 tin = dv_scale(to, 1 / lin), tout = dv_scale(from, 1 / lout);
        if (dv_dot(tin, tout) >= cos_sharp) {
            push(pts, &n, in[i]);
            continue;
        }
        double d = 0.45 * (lin < lout ? lin : lout), half = (1 + dv_dot(tin, tout)) / 2;
        double w = sqrt(half > 0 ? half : 0);  /* a reversal's can round below 0 */
        dvec3 a = dv_sub(p, dv_scale(tin, d)), b = dv_add(p, dv_scale(tout, d));
        for (int k = 0; k <= CORNER_STEPS; k++) push(pts, &n, moved(&in[i], corner_point(a, p, b, k, circular, w)));
    }
    return n;
}

/* What making a path's points reuses from path to path. */
typedef struct path_work {
    point *rows, *thin, *pts;
    size_t rows_room, thin_room, pts_room;
    tg_unfold_scratch unfold;
} path_work;

static int room_for(point **buf, size_t *room, size_t n)
{
    if (*room >= n) return 0;
    point *grown = realloc(*buf, (n ? n : 1) * sizeof *grown);
    if (!grown) return -1;
    *buf = grown, *room = n;
    return 0;
}

static void path_work_free(path_work *w)
{
    free(w->rows), free(w->thin), free(w->pts);
    tg_unfold_scratch_free(&w->unfold);
}

/* A path's points, in w->pts: its rows, thinned when resampling, sharp
 * corners rounded, and unfolded when resampling. Their count, or
 * (size_t)-1 out of memory. */
static size_t path_points(const tg_centreline *c, const tg_path *path, double cos_sharp, int resample, path_work *w)
{
    size_t m = path->count;
    if (room_for(&w->rows, &w->rows_room, m) != 0) return (size_t)-1;
    row_points(c, path, w->rows);
    const point *from = w->rows;
    if (resample) {
        if (room_for(&w->thin, &w->thin_room, m) != 0) return (size_t)-1;
        m = tg_resample_thin(w->rows, m, w->thin);
        from = w->thin;
    }
    if (room_for(&w->pts, &w->pts_room, round_corners(from, m, cos_sharp, resample, NULL)) != 0) return (size_t)-1;
    size_t n = round_corners(from, m, cos_sharp, resample, w->pts);
    if (resample && tg_resample_unfold(w->pts, &n, &w->unfold) != 0) return (size_t)-1;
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

int tg_rings_auto_count(const tg_centreline *c, double sharp_bend, int resample, size_t *per_path, size_t *total)
{
    double cos_sharp = tg_cos_deg(sharp_bend);
    path_work w = {0};
    int rc = 0;
    *total = 0;
    for (size_t p = 0; p < c->path_count && rc == 0; p++) {
        size_t n = path_points(c, &c->paths[p], cos_sharp, resample, &w);
        if (n == (size_t)-1) rc = -1;
        else if (per_path) per_path[p] = n;
        *total += rc == 0 ? n : 0;
    }
    path_work_free(&w);
    return rc;
}

/* Every path's points one after another in *all (path p's from
 * out->path_first[p], out->path_count[p] of them), their total in *total:
 * 0, or -1 out of memory. */
static int all_points(const tg_centreline *c, double cos_sharp, int resample, tg_ring_list *out, point **all, size_t *total)
{
    path_work w = {0};
    size_t room = 0;
    int rc = 0;
    *total = 0;
    for (size_t p = 0; p < c->path_count && rc == 0; p++) {
        size_t n = path_points(c, &c->paths[p], cos_sharp, resample, &w);
        size_t need = *total + n;  /* room grows by half as much again at least, so copies stay few */
        if (n == (size_t)-1 || (need > room && room_for(all, &room, need > room + room / 2 ? need : room + room / 2) != 0)) {
            rc = -1;
            break;
        }
        memcpy(*all + *total, w.pts, n * sizeof **all);
        out->path_first[p] = *total;
        out->path_count[p] = n;
        *total += n;
    }
    path_work_free(&w);
    return rc;
}

int tg_rings_auto(const tg_centreline *c, double sharp_bend, int resample, tg_ring_list *out)
{
    point *all = NULL;
    size_t total = 0;
    tg_ring_list paths;  /* where each path's points start, before the rings are allocated */
    int rc = tg_rings_alloc(&paths, 0, c->path_count);
    if (rc == 0) rc = all_points(c, tg_cos_deg(sharp_bend), resample, &paths, &all, &total);
    if (rc == 0) rc = tg_rings_alloc(out, total, c->path_count);
    if (rc == 0) {
        for (size_t p = 0; p < c->path_count; p++) {
            out->path_first[p] = paths.path_first[p], out->path_count[p] = paths.path_count[p];
            rings_for_points(all + paths.path_first[p], paths.path_count[p], out->rings + paths.path_first[p]);
        }
        out->count = total;
        out->path_total = c->path_count;
    }
    free(all);
    tg_rings_free(&paths);
    return rc;
}
