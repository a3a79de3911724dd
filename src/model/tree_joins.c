/* Where the paths of a centreline meet (3dgen/tree.h): every end row
 * against every row of the other paths. The ends are sorted along the axis
 * on which the centres spread the most, and each row looks only at the ends
 * within its reach along that axis, so the work is the rows times the
 * logarithm of the ends, and the memory the ends' and the joins'. */
#include <stdlib.h>

#include "tree_build.h"

typedef struct end_key {
    double at;       /* the end's coordinate along the sorting axis */
    size_t row;      /* its index in c->rows */
    size_t path;
} end_key;

typedef struct join_list {
    tree_join *items;
    size_t count, cap;
} join_list;

static double coordinate(const tg_row *r, int axis) { return axis == 0 ? r->x : axis == 1 ? r->y : r->z; }

/* The axis (0 x, 1 y, 2 z) along which the centres spread the most. */
static int widest_axis(const tg_centreline *c)
{
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) lo[k] = hi[k] = coordinate(&c->rows[0], k);
    for (size_t i = 1; i < c->row_count; i++)
        for (int k = 0; k < 3; k++) {
            double v = coordinate(&c->rows[i], k);
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
    int best = 0;
    for (int k = 1; k < 3; k++)
        if (hi[k] - lo[k] > hi[best] - lo[best]) best = k;
    return best;
}

static int by_position(const void *pa, const void *pb)
{
    const end_key *a = pa, *b = pb;
    if (a->at != b->at) return a->at < b->at ? -1 : 1;
    return a->row < b->row ? -1 : a->row > b->row;
}

/* The first of the n sorted ends at `at` or beyond. */
static size_t first_from(const end_key *ends, size_t n, double at)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (ends[mid].at < at) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

static int push(join_list *list, tree_join j)
{
    if (list->count == list->cap) {
        size_t cap = list->cap ? 2 * list->cap : 64;
        tree_join *bigger = realloc(list->items, cap * sizeof *bigger);
        if (!bigger) return -1;
        list->items = bigger, list->cap = cap;
    }
    list->items[list->count++] = j;
    return 0;
}

static double distance2(const tg_row *a, const tg_row *b)
{
    double dx = a->x - b->x, dy = a->y - b->y, dz = a->z - b->z;
    return dx * dx + dy * dy + dz * dz;
}

/* Row i (of path q) against the ends near it along the axis. Its reach is
 * twice what a join allows, so that rounding the window's edges loses none. */
static int ends_near(const tg_centreline *c, const end_key *ends, size_t n, int axis, size_t q, size_t i, join_list *out)
{
    const tg_row *r = &c->rows[i];
    double at = coordinate(r, axis), reach = 2 * TG_JOIN_FRACTION * tree_row_radius(r);
    for (size_t k = first_from(ends, n, at - reach); k < n && ends[k].at <= at + reach; k++) {
        if (ends[k].path == q) continue;
        const tg_row *e = &c->rows[ends[k].row];
        double re = tree_row_radius(e), ri = tree_row_radius(r);
        double allowed = TG_JOIN_FRACTION * (re < ri ? re : ri), d2 = distance2(e, r);
        if (!(d2 <= allowed * allowed)) continue;
        size_t p = ends[k].path;
        tree_join j = {.end_path = p, .end_row = ends[k].row - c->paths[p].first, .path = q, .row = i - c->paths[q].first, .d2 = d2};
        if (push(out, j) != 0) return -1;
    }
    return 0;
}

static int by_end_then_nearest(const void *pa, const void *pb)
{
    const tree_join *a = pa, *b = pb;
    if (a->end_path != b->end_path) return a->end_path < b->end_path ? -1 : 1;
    if (a->end_row != b->end_row) return a->end_row < b->end_row ? -1 : 1;
    if (a->path != b->path) return a->path < b->path ? -1 : 1;
    if (a->d2 != b->d2) return a->d2 < b->d2 ? -1 : 1;
    return a->row < b->row ? -1 : a->row > b->row;
}

/* Sorted, then only the nearest row of each other path for each end. */
static size_t keep_nearest(tree_join *j, size_t n)
{
    if (n > 1) qsort(j, n, sizeof *j, by_end_then_nearest);
    size_t kept = 0;
    for (size_t i = 0; i < n; i++) {
        int same = kept > 0 && j[kept - 1].end_path == j[i].end_path && j[kept - 1].end_row == j[i].end_row && j[kept - 1].path == j[i].path;
        if (!same) j[kept++] = j[i];
    }
    return kept;
}

int tree_find_joins(const tg_centreline *c, tree_join **joins, size_t *count)
{
    *joins = NULL, *count = 0;
    size_t n = 0;
    end_key *ends = malloc(2 * c->path_count * sizeof *ends);
    join_list list = {0};
    int rc = -1;
    if (!ends) goto done;
    int axis = widest_axis(c);
    for (size_t p = 0; p < c->path_count; p++) {
        size_t first = c->paths[p].first, last = first + c->paths[p].count - 1;
        ends[n++] = (end_key){coordinate(&c->rows[first], axis), first, p};
        ends[n++] = (end_key){coordinate(&c->rows[last], axis), last, p};
    }
    qsort(ends, n, sizeof *ends, by_position);
    for (size_t q = 0; q < c->path_count; q++)
        for (size_t i = c->paths[q].first; i < c->paths[q].first + c->paths[q].count; i++)
            if (ends_near(c, ends, n, axis, q, i, &list) != 0) goto done;
    *count = keep_nearest(list.items, list.count);
    *joins = list.items, list.items = NULL;
    rc = 0;
done:
    free(ends);
    free(list.items);
    return rc;
}
