/* Resampling the auto geometry's path (tg_tube_options.resample), between
 * the rows read and the rings made of them (rings_auto.c).
 *
 * Why. A centreline extracted from images (VMTK's, a neuron tracer's)
 * comes in rows far closer than the tube is wide, each a little off the
 * line: steps of 0.035 mm against a radius of 4.5 mm, with jitter. A ring
 * per row then costs a ring of 360 sides per 1% of the radius, and worse,
 * neighbouring rings cross: each ring lies in the plane bisecting its
 * row's bend, and a jittered row bends by tens of degrees over a step of a
 * hundredth of the radius, so its plane cuts its neighbour's inside the
 * tube, the wall between them turns inside out, and its inner face shows
 * through the outer one as dark cracks (the facing stage shows them red).
 *
 * When rings cross. Segment j runs from point j to point j + 1, length s,
 * direction t. The ring at point j, radius r_j, lies in the plane with
 * normal n_j bisecting the bend theta_j there (0 at a path's ends), so
 * that n_j makes the angle theta_j / 2 with t; seen from segment j it is
 * the circle of radius r_j about the segment's line, carried along t onto
 * that plane (rings_auto.c: reflecting the frame in the bisecting plane
 * gives the very same points from the segment on either side). Its point
 * across t by r_j w (w a unit vector at right angles to t) is carried by
 * -r_j (w . n_j) / (t . n_j), at most r_j tan(theta_j / 2) either way. So
 * every point x of ring j + 1 has
 *
 *   (x - p_j) . n_j >= (t . n_j) (s - r_{j+1} (tan(theta_j / 2) + tan(theta_{j+1} / 2)))
 *
 * and the same the other way round: when
 *
 *   s >= max(r_j, r_{j+1}) (tan(theta_j / 2) + tan(theta_{j+1} / 2))      (1)
 *
 * each ring lies wholly on the far side of its neighbour's plane (touching
 * it at most), no ring's plane cuts its neighbour inside the tube, and
 * every line of the wall runs forward from one ring to the next. For
 * planes that turn by t between two rings it says r tan(t) <= s, give or
 * take: a bend of 20 degrees a row needs the rows more than a third of a
 * radius apart, and rows 1% of a radius apart may bend by no more than
 * about half a degree, which jitter of a fraction of a percent exceeds.
 * (The rings are polygons inside those ellipses: (1) holds for them too.)
 *
 * What is done, path by path, its first and last rows always kept:
 *  1. Thinning (tg_resample_thin): from each row kept, the rows after it
 *     are left out as far as the next row kept is at most a fifth of a
 *     radius (the least of the rows between) away, every row left out lies
 *     within 1% of that radius of the chord between the two kept, and its
 *     radius and colour are within 1% of the radius and two 255ths of what
 *     the wall will have there: the kept rows' own, interpolated by arc
 *     length (the wall's vertices carry the kept rows' radii and colours,
 *     and the raster interpolates between them). So the wall moves by at
 *     most 1% of the radius; a bend of curvature radius c turns by at most
 *     r / (5 c) radians from ring to ring (under 12 degrees wherever it is
 *     no tighter than the tube is wide), and tighter still keeps a ring
 *     wherever a chord would stray from its rows (about every
 *     0.28 sqrt(c r)); and the frame (rotation-minimising, from the chords,
 *     rings_auto.c) is smoothed, turning with the path rather than with
 *     the jitter of single rows, which chords a fifth of a radius long
 *     average away. (A fifth: jitter d bends a ring by about 2 d / s over
 *     steps of s, which (1) allows while s^2 > 2 r d, so rows a fifth of a
 *     radius apart take jitter of up to 2% of it, VMTK's being a few tenths
 *     of a percent; thinning further softens what the rows show, such as
 *     data/digestive-3d.txt's haustra.) Rows a fifth of a radius apart
 *     already stay as they are: all the sample models' but some of
 *     data/digestive-3d.txt's (in its stomach, colon and tightest arcs).
 *  2. Sharp corners rounded (rings_auto.c), by circular arcs, which bend
 *     no tighter anywhere than the corner needs.
 *  3. Unfolding (tg_resample_unfold): while a segment breaks (1) by more
 *     than a millionth (the thesis models' right angles, legs of half a
 *     row at radius 0.5, make mitres that touch exactly), one of its two
 *     points is left out: the one with the sharper bend, unless that one
 *     is an end of the path or leaving it out would put some point between
 *     the neighbours that remain more than 5% of their least radius from
 *     the chord joining them; then the other, on the same terms. The
 *     segments whose bends that changes are checked again. A point goes at
 *     most once, and a check scans at most UNFOLD_POINTS points. This mends
 *     what jitter leaves after thinning (a short last step, a row that
 *     stopped a chord early) without moving the path visibly.
 * After step 3, (1) holds but where the path turns tighter than about its
 * own radius (a hairpin, a coil such as data/digestive-3d.txt's small
 * intestine, a path reversing onto itself), where no tube can keep its
 * rings apart without cutting the corner, or where its rows stray by more
 * than 5% of the radius: there the rings are left as they come, and the
 * facing stage shows them.
 *
 * The rows stay the file's: --at K, the layout window and the viewer's
 * steps count them, and the eye on row K is within 6% of the radius of the
 * tube's axis (1% where only thinned). The seed geometry is never
 * resampled: its rings are the thesis's, one per row (rings_seed.c).
 */
#include "resample.h"

#include <math.h>
#include <stdlib.h>

#define THIN_SPACING 0.2         /* kept rows at most this many radii apart */
#define THIN_TOLERANCE 0.01      /* a row left out: within this many radii of the wall that replaces it */
#define THIN_COLOUR (2.0 / 255)  /* ... and its colour within this of the wall's */
#define THIN_ROWS 256            /* at most this many rows to one kept row: the work stays linear */
#define UNFOLD_SLACK 1e-6        /* (1) may fail by a millionth: rings may touch */
#define UNFOLD_TOLERANCE 0.05    /* a point left out: within this many radii of the new chord */
#define UNFOLD_POINTS 1024       /* at most this many points between two kept ones */
#define NONE ((size_t)-1)

static double lerp(double a, double b, double f) { return a + f * (b - a); }

/* Distance from p to the segment from a to b (to a if they meet). */
static double distance_to_segment(dvec3 p, dvec3 a, dvec3 b)
{
    dvec3 ab = dv_sub(b, a), ap = dv_sub(p, a);
    double len2 = dv_dot(ab, ab), f = len2 > 0 ? dv_dot(ap, ab) / len2 : 0;
    f = f < 0 ? 0 : (f > 1 ? 1 : f);
    dvec3 off = dv_sub(ap, dv_scale(ab, f));
    return sqrt(dv_dot(off, off));
}

/* Two points a mesh can tell apart: different once rounded to float, as
 * the rows of a path are (precision.c). A path that comes back onto itself
 * must not become a segment of no length. */
static int apart_in_float(dvec3 a, dvec3 b)
{
    return (float)a.x != (float)b.x || (float)a.y != (float)b.y || (float)a.z != (float)b.z;
}

static double least_radius(const tg_path_point *q, size_t a, size_t b)
{
    double r = q[a].r;
    for (size_t k = a + 1; k <= b; k++) r = q[k].r < r ? q[k].r : r;
    return r;
}

/* Rows (a, b) strictly between may go, a and b kept: step 1's rule. */
static int may_thin(const tg_path_point *in, size_t a, size_t b)
{
    double r = least_radius(in, a, b), total = 0, along = 0;
    dvec3 chord = dv_sub(in[b].p, in[a].p);
    if (dv_dot(chord, chord) > THIN_SPACING * r * THIN_SPACING * r || !apart_in_float(in[a].p, in[b].p)) return 0;
    for (size_t k = a + 1; k <= b; k++) {
        dvec3 d = dv_sub(in[k].p, in[k - 1].p);
        total += sqrt(dv_dot(d, d));
    }
    if (!(total > 0)) return 0;
    for (size_t k = a + 1; k < b; k++) {
        dvec3 d = dv_sub(in[k].p, in[k - 1].p);
        along += sqrt(dv_dot(d, d));
        double f = along / total;
        if (distance_to_segment(in[k].p, in[a].p, in[b].p) > THIN_TOLERANCE * r) return 0;
        if (fabs(in[k].r - lerp(in[a].r, in[b].r, f)) > THIN_TOLERANCE * r) return 0;
        for (int c = 0; c < 3; c++)
            if (fabs(in[k].rgb[c] - lerp(in[a].rgb[c], in[b].rgb[c], f)) > THIN_COLOUR) return 0;
    }
    return 1;
}

/* The farthest row b after a, at most THIN_ROWS on, for which may_thin(a, b)
 * holds, searched by doubling the step and then halving it: a few dozen
 * checks of the rows between rather than one for every row. The rule is
 * met by the row found, whether or not it holds for every row before it. */
static size_t next_kept(const tg_path_point *in, size_t n, size_t a)
{
    size_t good = a + 1, step = 1;
    while (good + step < n && good + step - a <= THIN_ROWS && may_thin(in, a, good + step)) good += step, step *= 2;
    for (step /= 2; step > 0; step /= 2)
        if (good + step < n && good + step - a <= THIN_ROWS && may_thin(in, a, good + step)) good += step;
    return good;
}

size_t tg_resample_thin(const tg_path_point *in, size_t n, tg_path_point *out)
{
    if (n == 0) return 0;
    size_t kept = 0;
    out[kept++] = in[0];
    for (size_t a = 0; a + 1 < n;) {
        a = next_kept(in, n, a);
        out[kept++] = in[a];
    }
    return kept;
}

/* ---- step 3 ---- */

typedef struct unfold {
    const tg_path_point *q;
    size_t *prev, *next;  /* the points still kept, linked in order; prev[i] = i for one left out */
} unfold;

static int interior(const unfold *u, size_t i) { return u->prev[i] != NONE && u->next[i] != NONE; }

/* tan(theta / 2) of the bend at kept point i, 0 at an end, HUGE_VAL for
 * a reversal: |a x b| / (1 + a . b) of the unit directions in and out. */
static double half_turn(const unfold *u, size_t i)
{
    if (!interior(u, i)) return 0;
    dvec3 a = dv_normalize(dv_sub(u->q[i].p, u->q[u->prev[i]].p)), b = dv_normalize(dv_sub(u->q[u->next[i]].p, u->q[i].p));
    dvec3 x = dv_cross(a, b);
    double c = 1 + dv_dot(a, b);
    return c > 1e-12 ? sqrt(dv_dot(x, x)) / c : HUGE_VAL;
}

/* Does the segment from kept point i to the next keep (1), or touch? */
static int segment_clear(const unfold *u, size_t i)
{
    size_t j = u->next[i];
    dvec3 d = dv_sub(u->q[j].p, u->q[i].p);
    double s = sqrt(dv_dot(d, d)), r = u->q[i].r > u->q[j].r ? u->q[i].r : u->q[j].r;
    return s >= (1 - UNFOLD_SLACK) * r * (half_turn(u, i) + half_turn(u, j));
}

/* May interior point v go: its neighbours apart, and every point from one
 * to the other (those left out before too) within UNFOLD_TOLERANCE of their least radius
 * of the chord that would join them? */
static int may_unfold(const unfold *u, size_t v)
{
    size_t a = u->prev[v], b = u->next[v];
    dvec3 chord = dv_sub(u->q[b].p, u->q[a].p);
    if (b - a > UNFOLD_POINTS || !(dv_dot(chord, chord) > 0) || !apart_in_float(u->q[a].p, u->q[b].p)) return 0;
    double reach = UNFOLD_TOLERANCE * least_radius(u->q, a, b);
    for (size_t k = a + 1; k < b; k++)
        if (distance_to_segment(u->q[k].p, u->q[a].p, u->q[b].p) > reach) return 0;
    return 1;
}

/* Leaves v out; the segments whose ends' bends change are to be checked
 * again (pushed on stack at *top). */
static void leave_out(unfold *u, size_t v, size_t *stack, size_t *top)
{
    size_t a = u->prev[v], b = u->next[v];
    u->next[a] = b, u->prev[b] = a;
    u->prev[v] = u->next[v] = v;
    if (u->next[b] != NONE) stack[(*top)++] = b;
    if (u->prev[a] != NONE) stack[(*top)++] = u->prev[a];
    stack[(*top)++] = a;
}

/* The point of segment i that goes, or NONE: the sharper bend first. */
static size_t victim(const unfold *u, size_t i)
{
    size_t j = u->next[i];
    size_t first = half_turn(u, i) >= half_turn(u, j) ? i : j, second = first == i ? j : i;
    if (interior(u, first) && may_unfold(u, first)) return first;
    if (interior(u, second) && may_unfold(u, second)) return second;
    return NONE;
}

static int reserve(tg_unfold_scratch *s, size_t n)
{
    if (s->capacity >= n) return 0;
    size_t *prev = realloc(s->prev, n * sizeof *prev), *next = prev ? realloc(s->next, n * sizeof *next) : NULL;
    if (prev) s->prev = prev;
    if (next) s->next = next;
    size_t *stack = next ? realloc(s->stack, 4 * n * sizeof *stack) : NULL;  /* n segments, 3 more per point left out */
    if (!stack) return -1;
    s->stack = stack;
    s->capacity = n;
    return 0;
}

int tg_resample_unfold(tg_path_point *q, size_t *count, tg_unfold_scratch *s)
{
    size_t n = *count, top = 0;
    if (n < 3) return 0;
    if (reserve(s, n) != 0) return -1;
    unfold u = {q, s->prev, s->next};
    for (size_t i = 0; i < n; i++) u.prev[i] = i ? i - 1 : NONE, u.next[i] = i + 1 < n ? i + 1 : NONE;
    for (size_t i = n - 1; i-- > 0;) s->stack[top++] = i;  /* segment 0 checked first */
    while (top > 0) {
        size_t i = s->stack[--top];
        if (u.next[i] == i || u.next[i] == NONE || segment_clear(&u, i)) continue;  /* left out, the last, or clear */
        size_t v = victim(&u, i);
        if (v != NONE) leave_out(&u, v, s->stack, &top);
    }
    size_t kept = 0;
    for (size_t i = 0; i != NONE; i = u.next[i]) q[kept++] = q[i];
    *count = kept;
    return 0;
}

void tg_unfold_scratch_free(tg_unfold_scratch *s)
{
    free(s->prev);
    free(s->next);
    free(s->stack);
    s->prev = s->next = s->stack = NULL;
    s->capacity = 0;
}
