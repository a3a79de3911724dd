/* Routes through the network (3dgen/tree.h): the shortest by length, by
 * Dijkstra's search over the edges (in a tree, the only route), ties
 * broken by the nodes' order so that every machine finds the same one. */
#include <stdlib.h>
#include <string.h>

#include "route_build.h"

/* How far each node is from the start (-1: not reached) and the edge the
 * search came in by. */
typedef struct search {
    double *far;
    size_t *via;
} search;

typedef struct heap_item { double far; size_t node; } heap_item;

static int before(heap_item a, heap_item b) { return a.far < b.far || (a.far == b.far && a.node < b.node); }

static void heap_push(heap_item *h, size_t *n, heap_item x)
{
    size_t i = (*n)++;
    for (; i > 0 && before(x, h[(i - 1) / 2]); i = (i - 1) / 2) h[i] = h[(i - 1) / 2];
    h[i] = x;
}

static heap_item heap_pop(heap_item *h, size_t *n)
{
    heap_item top = h[0], x = h[--*n];
    size_t i = 0;
    for (;;) {
        size_t c = 2 * i + 1;
        if (c >= *n) break;
        if (c + 1 < *n && before(h[c + 1], h[c])) c++;
        if (!before(h[c], x)) break;
        h[i] = h[c], i = c;
    }
    if (*n) h[i] = x;
    return top;
}

static void search_free(search *s)
{
    free(s->far);
    free(s->via);
}

/* Every node's distance from `from` along the edges, never through
 * `blocked` (TG_NO_NODE: none). 0, or -1 out of memory. */
static int search_from(const tg_tree *t, size_t from, size_t blocked, search *s)
{
    s->far = malloc(t->node_count * sizeof *s->far);
    s->via = malloc(t->node_count * sizeof *s->via);
    heap_item *heap = malloc((2 * t->edge_count + 1) * sizeof *heap);  /* a node is pushed once per edge that reaches it, at most */
    if (!s->far || !s->via || !heap) {
        free(heap);
        search_free(s);
        return -1;
    }
    for (size_t n = 0; n < t->node_count; n++) s->far[n] = -1, s->via[n] = TG_NO_NODE;
    size_t count = 0;
    s->far[from] = 0;
    heap_push(heap, &count, (heap_item){0, from});
    while (count) {
        heap_item top = heap_pop(heap, &count);
        if (top.far > s->far[top.node] || top.node == blocked) continue;  /* reached sooner already, or not to be passed */
        for (size_t k = t->node_first[top.node]; k < t->node_first[top.node + 1]; k++) {
            size_t e = t->node_edges[k], next = tg_tree_far_node(t, e, top.node);
            double far = top.far + t->edges[e].length;
            if (s->far[next] >= 0 && !(far < s->far[next])) continue;
            s->far[next] = far, s->via[next] = e;
            heap_push(heap, &count, (heap_item){far, next});
        }
    }
    free(heap);
    return 0;
}

/* Along edge e from node a: its rows one way or the other. */
static int add_edge(route_builder *b, const tg_tree *t, size_t e, size_t a)
{
    const tg_tree_edge *edge = &t->edges[e];
    int forward = edge->from == a;
    return route_add(b, edge->path, forward ? edge->first : edge->last, forward ? edge->last : edge->first);
}

/* The searched route's edges from its start to node `to`, onto b. */
static int add_found(route_builder *b, const tg_tree *t, const search *s, size_t to)
{
    size_t steps = 0;
    for (size_t n = to; s->via[n] != TG_NO_NODE; n = tg_tree_far_node(t, s->via[n], n)) steps++;
    size_t *edges = malloc((steps ? steps : 1) * sizeof *edges), *nodes = malloc((steps ? steps : 1) * sizeof *nodes);
    int rc = edges && nodes ? 0 : -1;
    size_t k = steps;
    for (size_t n = to; rc == 0 && k > 0; n = nodes[k]) {
        k--;
        edges[k] = s->via[n], nodes[k] = tg_tree_far_node(t, s->via[n], n);
    }
    for (k = 0; rc == 0 && k < steps; k++) rc = add_edge(b, t, edges[k], nodes[k]);
    if (rc == 0) b->r->to = to;
    free(edges);
    free(nodes);
    return rc;
}

int tg_route_between(const tg_tree *t, const tg_centreline *c, size_t from, size_t to, tg_route *out)
{
    search s;
    route_builder b;
    route_begin(&b, c, out, from);
    if (search_from(t, from, TG_NO_NODE, &s) != 0) return -1;
    int rc = s.far[to] < 0 || to == from ? 1 : add_found(&b, t, &s, to);
    search_free(&s);
    if (rc != 0) tg_route_free(out);
    return rc;
}

/* The end point the search reached farthest, the first by the nodes'
 * order of those as far; else the farthest node; never `from`. */
static size_t farthest(const tg_tree *t, const search *s, size_t from)
{
    size_t end = TG_NO_NODE, any = TG_NO_NODE;
    for (size_t n = 0; n < t->node_count; n++) {
        if (n == from || s->far[n] < 0) continue;
        if (any == TG_NO_NODE || s->far[n] > s->far[any]) any = n;
        if (t->nodes[n].degree == 1 && (end == TG_NO_NODE || s->far[n] > s->far[end])) end = n;
    }
    return end != TG_NO_NODE ? end : any;
}

int tg_route_farthest(const tg_tree *t, const tg_centreline *c, size_t from, tg_route *out)
{
    search s;
    route_builder b;
    route_begin(&b, c, out, from);
    if (search_from(t, from, TG_NO_NODE, &s) != 0) return -1;
    size_t to = farthest(t, &s, from);
    int rc = to == TG_NO_NODE ? 1 : add_found(&b, t, &s, to);
    search_free(&s);
    if (rc != 0) tg_route_free(out);
    return rc;
}

/* r's rows 0 to k onto b, which was begun at r's start. */
static int add_prefix(route_builder *b, const tg_route *r, size_t k)
{
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < r->piece_count && r->pieces[i].start < k; i++) {
        const tg_route_piece *p = &r->pieces[i];
        size_t last = p->start + (p->from <= p->to ? p->to - p->from : p->from - p->to);
        rc = route_add(b, p->path, p->from, route_piece_row(p, last < k ? last : k));
    }
    return rc;
}

/* From node n, farthest on without passing node `back`. */
static int add_onward(route_builder *b, const tg_tree *t, size_t n, size_t back)
{
    if (t->nodes[n].degree < 2 || n == back) return 0;  /* a tip, or a loop back to the junction */
    search s;
    if (search_from(t, n, back, &s) != 0) return -1;
    s.far[back] = -1;  /* reached, maybe, but not a place to go on to */
    size_t to = farthest(t, &s, n);
    int rc = to == TG_NO_NODE ? 0 : add_found(b, t, &s, to);
    search_free(&s);
    return rc;
}

int tg_route_branch(const tg_tree *t, const tg_centreline *c, tg_route *r, size_t k, size_t e)
{
    const tg_route_piece *p = &r->pieces[tg_route_piece_of(r, k)];
    size_t junction = tg_tree_node_at(t, p->path, route_piece_row(p, k));
    if (junction == TG_NO_NODE || (t->edges[e].from != junction && t->edges[e].to != junction)) return 1;
    tg_route made;
    route_builder b;
    route_begin(&b, c, &made, r->from);
    int rc = add_prefix(&b, r, k);
    if (rc == 0) rc = add_edge(&b, t, e, junction);
    size_t next = tg_tree_far_node(t, e, junction);
    made.to = next;
    if (rc == 0) rc = add_onward(&b, t, next, junction);
    if (rc != 0) {
        tg_route_free(&made);
        return -1;
    }
    tg_route_free(r);
    *r = made;
    return 0;
}
