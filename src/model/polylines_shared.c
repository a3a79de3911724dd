/* Line cells that share their trunk (polylines_shared.h).
 *
 * VMTK's vmtkcenterlines traces one line per outlet back to the inlet, so
 * each cell repeats the trunk up to where its own branch leaves, each
 * traced on its own and so a few thousandths of the radius off the other
 * cells' points there (or on them exactly, once resampled or rewritten by
 * another tool). Built as they are, the trunk would be two coincident
 * tubes and the tree would see the lines meet only at the inlet.
 *
 * A cell is compared with each earlier cell that starts where it starts
 * (its first point within the tolerance of the earlier one's). Its points
 * are walked along the earlier cell's, each matched to the nearest point
 * from the last match on, and the stretch is shared while each point is
 * within TG_SHARED_FRACTION of the smaller of the two points' radii of its
 * match: the same fraction as TG_JOIN_FRACTION (3dgen/tree.h), within
 * which the tree takes two rows for one. The cell then keeps its points
 * from the last shared one on, that one replaced by its match, so that
 * the branch starts exactly on a row of the trunk: the tree finds a
 * junction there, where the lines part. Of the earlier cells, the one
 * shared the longest is taken (the first in the file among equals), as
 * long as the match is on the part it keeps itself; a cell that shares
 * only its first point (a true bifurcation at the inlet) is kept whole.
 * The shared rows are so the first cell's. C standard library only; the
 * ties are broken by the cells' order, never by addresses. */
#include "polylines_shared.h"

#include <stdlib.h>
#include <string.h>

/* The jitter of a traced line can make the next point alone farther from
 * a point than one just after it: the nearest is looked for this far on. */
#define LOOKAHEAD 4
/* A file of many cells all starting at one point would otherwise cost the
 * square of their number; VMTK's have one cell per outlet. */
#define MAX_CANDIDATES 256

typedef struct start_key { double x; size_t cell; } start_key;

typedef struct finder {
    const tg_polylines *pl;
    const tg_poly_array *radius;
    double fixed_radius;
    const start_key *keys;
    size_t key_count;
    tg_shared_lines *out;
} finder;

static int by_start(const void *pa, const void *pb)
{
    const start_key *a = pa, *b = pb;
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    return a->cell < b->cell ? -1 : a->cell > b->cell;
}

static size_t cell_length(const tg_polylines *pl, size_t c) { return pl->cell_start[c + 1] - pl->cell_start[c]; }

static size_t cell_point(const tg_polylines *pl, size_t c, size_t k) { return pl->cell_points[pl->cell_start[c] + k]; }

static const double *coords(const tg_polylines *pl, size_t point) { return &pl->points[3 * point]; }

/* A point's radius; 0 where it is not one a tube could have (the builder
 * says so later, with the point's number). */
static double radius_at(const finder *f, size_t point)
{
    double r = f->radius ? f->radius->values[point] : f->fixed_radius;
    return r > 0 && r <= TG_MAX_COORD ? r : 0;
}

static double distance2(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

/* Whether points a and b are one centre: within the fraction of the
 * smaller radius (exactly equal when a radius is not valid). */
static int same_centre(const finder *f, size_t a, size_t b)
{
    double ra = radius_at(f, a), rb = radius_at(f, b);
    double tol = TG_SHARED_FRACTION * (ra < rb ? ra : rb);
    return distance2(coords(f->pl, a), coords(f->pl, b)) <= tol * tol;
}

/* The point of cell e nearest to p, going on from its point j. */
static size_t nearest_ahead(const tg_polylines *pl, size_t e, size_t j, const double *p)
{
    size_t n = cell_length(pl, e);
    double best = distance2(p, coords(pl, cell_point(pl, e, j)));
    for (;;) {
        size_t next = j;
        for (size_t t = 1; t <= LOOKAHEAD && j + t < n; t++) {
            double d = distance2(p, coords(pl, cell_point(pl, e, j + t)));
            if (d < best) best = d, next = j + t;
        }
        if (next == j) return j;
        j = next;
    }
}

/* How many of cell c's first points run along cell e (0 when their first
 * points are apart), with in *meet the point of e the last one matched. */
static size_t shared_run(const finder *f, size_t c, size_t e, size_t *meet)
{
    const tg_polylines *pl = f->pl;
    size_t n = cell_length(pl, c), j = 0, k = 0;
    for (; k < n; k++) {
        size_t p = cell_point(pl, c, k);
        if (k > 0) j = nearest_ahead(pl, e, j, coords(pl, p));
        if (!same_centre(f, p, cell_point(pl, e, j))) break;
        *meet = j;
    }
    return k;
}

/* The first key at or after x (keys sorted by_start). */
static size_t first_key_from(const finder *f, double x)
{
    size_t lo = 0, hi = f->key_count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (f->keys[mid].x < x) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

/* The point where cell c would join cell e at e's point j: a point e's
 * own path keeps (j past the stretch e drops itself; at its first kept
 * point, the point e starts from), or none (-1) when e makes no path. */
static size_t point_kept(const finder *f, size_t e, size_t j)
{
    const tg_shared_lines *s = f->out;
    if (cell_length(f->pl, e) - s->from[e] < 2 || j < s->from[e]) return (size_t)-1;
    return s->from[e] > 0 && j == s->from[e] ? s->meet[e] : cell_point(f->pl, e, j);
}

/* Cell c's share: the earlier cell it runs along the longest, if any. */
static void match_cell(finder *f, size_t c, unsigned char *shares)
{
    const tg_polylines *pl = f->pl;
    size_t first = cell_point(pl, c, 0);
    double x = coords(pl, first)[0], tol = TG_SHARED_FRACTION * radius_at(f, first);
    size_t best_run = 1, best_cell = 0, best_point = 0, tried = 0;
    for (size_t i = first_key_from(f, x - tol); i < f->key_count && f->keys[i].x <= x + tol && tried < MAX_CANDIDATES; i++) {
        size_t e = f->keys[i].cell, meet = 0;
        if (e >= c) continue;
        tried++;
        size_t run = shared_run(f, c, e, &meet);
        if (run < 2 || run < best_run || (run == best_run && e > best_cell)) continue;
        size_t point = point_kept(f, e, meet);
        if (point == (size_t)-1) continue;
        best_run = run, best_cell = e, best_point = point;
    }
    if (best_run < 2) return;
    f->out->from[c] = best_run - 1;
    f->out->meet[c] = best_point;
    shares[c] = shares[best_cell] = 1;
}

static int finite_point(const double *p)
{
    for (int k = 0; k < 3; k++)
        if (!(p[k] >= -TG_MAX_COORD && p[k] <= TG_MAX_COORD)) return 0;
    return 1;
}

int tg_shared_lines_find(const tg_polylines *pl, const tg_poly_array *radius, double fixed_radius, tg_shared_lines *out)
{
    size_t n = pl->cell_count;
    memset(out, 0, sizeof *out);
    out->from = calloc(n ? n : 1, sizeof *out->from);
    out->meet = calloc(n ? n : 1, sizeof *out->meet);
    start_key *keys = malloc((n ? n : 1) * sizeof *keys);
    unsigned char *shares = calloc(n ? n : 1, 1);
    if (!out->from || !out->meet || !keys || !shares) {
        free(keys), free(shares);
        tg_shared_lines_free(out);
        return -1;
    }
    finder f = {.pl = pl, .radius = radius, .fixed_radius = fixed_radius, .keys = keys, .out = out};
    for (size_t c = 0; c < n; c++)
        if (cell_length(pl, c) >= 2 && finite_point(coords(pl, cell_point(pl, c, 0))))
            keys[f.key_count++] = (start_key){coords(pl, cell_point(pl, c, 0))[0], c};
    qsort(keys, f.key_count, sizeof *keys, by_start);
    /* In the file's order: a cell's match must be on what the earlier cells keep. */
    for (size_t c = 0; c < n; c++)
        if (cell_length(pl, c) >= 2 && finite_point(coords(pl, cell_point(pl, c, 0)))) match_cell(&f, c, shares);
    for (size_t c = 0; c < n; c++) out->sharing += shares[c];
    free(keys), free(shares);
    return 0;
}

void tg_shared_lines_free(tg_shared_lines *s)
{
    free(s->from);
    free(s->meet);
    memset(s, 0, sizeof *s);
}
