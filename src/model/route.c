/* A route's rows (3dgen/tree.h): its pieces end to end, each later piece's
 * first row left out as the one before ends there. */
#include <stdlib.h>
#include <string.h>

#include "route_build.h"

static size_t span(const tg_route_piece *p) { return p->from <= p->to ? p->to - p->from : p->from - p->to; }

void route_begin(route_builder *b, const tg_centreline *c, tg_route *r, size_t from)
{
    memset(r, 0, sizeof *r);
    r->from = r->to = from;
    b->r = r, b->cap = 0, b->c = c;
}

int route_add(route_builder *b, size_t path, size_t from, size_t to)
{
    tg_route *r = b->r;
    tg_route_piece *last = r->piece_count ? &r->pieces[r->piece_count - 1] : NULL;
    int same_way = last && last->path == path && last->to == from && (last->from < last->to) == (from < to);
    tg_path run = {b->c->paths[path].first + (from < to ? from : to), (from < to ? to - from : from - to) + 1};
    r->length += tg_path_length(b->c, &run);
    if (same_way) {
        r->row_count += run.count - 1;
        last->to = to;
        return 0;
    }
    if (r->piece_count == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 8;
        tg_route_piece *bigger = realloc(r->pieces, cap * sizeof *bigger);
        if (!bigger) return -1;
        r->pieces = bigger, b->cap = cap;
    }
    size_t start = r->row_count ? r->row_count - 1 : 0;
    r->pieces[r->piece_count++] = (tg_route_piece){.path = path, .from = from, .to = to, .start = start};
    r->row_count = start + run.count;
    return 0;
}

int tg_route_of_path(const tg_centreline *c, size_t path, tg_route *out)
{
    route_builder b;
    route_begin(&b, c, out, TG_NO_NODE);
    if (route_add(&b, path, 0, c->paths[path].count - 1) == 0) return 0;
    tg_route_free(out);
    return -1;
}

void tg_route_free(tg_route *r)
{
    free(r->pieces);
    memset(r, 0, sizeof *r);
    r->from = r->to = TG_NO_NODE;
}

size_t tg_route_piece_of(const tg_route *r, size_t k)
{
    size_t lo = 0, hi = r->piece_count - 1;
    while (lo < hi) {  /* the first piece whose last row is k or beyond */
        size_t mid = lo + (hi - lo) / 2;
        if (r->pieces[mid].start + span(&r->pieces[mid]) < k) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

size_t tg_route_row(const tg_route *r, const tg_centreline *c, size_t k)
{
    const tg_route_piece *p = &r->pieces[tg_route_piece_of(r, k)];
    return c->paths[p->path].first + route_piece_row(p, k);
}

size_t tg_route_edge_at(const tg_tree *t, const tg_route *r, size_t k, int forward)
{
    if (forward ? k + 1 >= r->row_count : k == 0 || k >= r->row_count) return TG_NO_NODE;
    size_t later = forward ? k + 1 : k;  /* the segment's second row, in the piece that holds it */
    const tg_route_piece *p = &r->pieces[tg_route_piece_of(r, later)];
    return tg_tree_edge_of(t, p->path, route_piece_row(p, later - 1), route_piece_row(p, later));
}

/* The first cut of path p at row `row` or beyond (up: 1) or at most (up: 0);
 * t->cut_count when there is none. */
static size_t cut_towards(const tg_tree *t, size_t p, size_t row, int up)
{
    size_t lo = 0, hi = t->cut_count;
    while (lo < hi) {  /* the first cut past (p, row), or at it going up */
        size_t mid = lo + (hi - lo) / 2;
        const tg_tree_cut *m = &t->cuts[mid];
        int below = m->path < p || (m->path == p && (up ? m->row < row : m->row <= row));
        if (below) lo = mid + 1;
        else hi = mid;
    }
    if (!up) return lo > 0 && t->cuts[lo - 1].path == p ? lo - 1 : t->cut_count;
    return lo < t->cut_count && t->cuts[lo].path == p ? lo : t->cut_count;
}

size_t tg_route_next_node(const tg_tree *t, const tg_route *r, size_t k, size_t *node)
{
    const tg_route_piece *p = &r->pieces[tg_route_piece_of(r, k)];
    int up = p->from <= p->to;
    size_t i = cut_towards(t, p->path, route_piece_row(p, k), up);
    *node = i < t->cut_count ? t->cuts[i].node : TG_NO_NODE;  /* its last row at least */
    if (i == t->cut_count) return p->start + span(p);
    return p->start + (up ? t->cuts[i].row - p->from : p->from - t->cuts[i].row);
}
