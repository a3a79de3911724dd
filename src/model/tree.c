/* The network of a centreline's paths (3dgen/tree.h). The cuts are the
 * rows where a path ends or where another path's end meets it
 * (tree_joins.c); the cuts an end and the row it meets give are one node
 * (a union-find over the cuts, each set led by its first cut in the file's
 * order, which so numbers the nodes in that order); the runs of a path's
 * rows between its cuts are the edges. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tree_build.h"

static int by_path_then_row(const void *pa, const void *pb)
{
    const tg_tree_cut *a = pa, *b = pb;
    if (a->path != b->path) return a->path < b->path ? -1 : 1;
    return a->row < b->row ? -1 : a->row > b->row;
}

static size_t cut_index(const tg_tree *t, size_t path, size_t row)
{
    size_t lo = 0, hi = t->cut_count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        const tg_tree_cut *m = &t->cuts[mid];
        if (m->path < path || (m->path == path && m->row < row)) lo = mid + 1;
        else hi = mid;
    }
    return lo < t->cut_count && t->cuts[lo].path == path && t->cuts[lo].row == row ? lo : TG_NO_NODE;
}

/* Each path's two ends and every row an end meets, once each, in order. */
static int collect_cuts(const tg_centreline *c, const tree_join *joins, size_t join_count, tg_tree *t)
{
    t->cuts = malloc((2 * c->path_count + join_count) * sizeof *t->cuts);
    if (!t->cuts) return -1;
    size_t n = 0;
    for (size_t p = 0; p < c->path_count; p++) {
        t->cuts[n++] = (tg_tree_cut){p, 0, 0};
        t->cuts[n++] = (tg_tree_cut){p, c->paths[p].count - 1, 0};
    }
    for (size_t j = 0; j < join_count; j++) t->cuts[n++] = (tg_tree_cut){joins[j].path, joins[j].row, 0};
    qsort(t->cuts, n, sizeof *t->cuts, by_path_then_row);
    size_t kept = 0;
    for (size_t i = 0; i < n; i++)
        if (kept == 0 || by_path_then_row(&t->cuts[kept - 1], &t->cuts[i]) != 0) t->cuts[kept++] = t->cuts[i];
    t->cut_count = kept;
    return 0;
}

static size_t leader(size_t *up, size_t i)
{
    while (up[i] != i) i = up[i] = up[up[i]];
    return i;
}

/* The sets of a and b made one, led by the earlier of their leaders. */
static void unite(size_t *up, size_t a, size_t b)
{
    a = leader(up, a), b = leader(up, b);
    if (a < b) up[b] = a;
    else up[a] = b;
}

/* The nodes: each set of cuts joined by an end meeting a row, numbered
 * by its first cut. */
static int number_nodes(const tree_join *joins, size_t join_count, tg_tree *t)
{
    size_t *up = malloc(t->cut_count * sizeof *up);
    if (!up) return -1;
    for (size_t i = 0; i < t->cut_count; i++) up[i] = i;
    for (size_t j = 0; j < join_count; j++)
        unite(up, cut_index(t, joins[j].end_path, joins[j].end_row), cut_index(t, joins[j].path, joins[j].row));
    t->node_count = 0;
    for (size_t i = 0; i < t->cut_count; i++) {
        size_t l = leader(up, i);
        t->cuts[i].node = l == i ? t->node_count++ : t->cuts[l].node;  /* a leader comes before the rest of its set */
    }
    free(up);
    t->nodes = calloc(t->node_count, sizeof *t->nodes);
    if (!t->nodes) return -1;
    for (size_t i = t->cut_count; i-- > 0;) {  /* the first cut of each is the last written */
        tg_tree_node *n = &t->nodes[t->cuts[i].node];
        n->path = t->cuts[i].path, n->row = t->cuts[i].row;
    }
    return 0;
}

static double run_length(const tg_centreline *c, size_t path, size_t first, size_t last)
{
    tg_path run = {c->paths[path].first + first, last - first + 1};
    return tg_path_length(c, &run);
}

/* The runs between a path's consecutive cuts, and the edges at each node. */
static int make_edges(const tg_centreline *c, tg_tree *t)
{
    t->edge_count = t->cut_count - c->path_count;
    t->edges = malloc((t->edge_count ? t->edge_count : 1) * sizeof *t->edges);
    t->node_first = calloc(t->node_count + 1, sizeof *t->node_first);
    t->node_edges = malloc((t->edge_count ? 2 * t->edge_count : 1) * sizeof *t->node_edges);
    if (!t->edges || !t->node_first || !t->node_edges) return -1;
    size_t e = 0;
    for (size_t i = 0; i + 1 < t->cut_count; i++) {
        const tg_tree_cut *a = &t->cuts[i], *b = &t->cuts[i + 1];
        if (a->path != b->path) continue;
        t->edges[e++] = (tg_tree_edge){.path = a->path, .first = a->row, .last = b->row, .from = a->node, .to = b->node,
                                       .length = run_length(c, a->path, a->row, b->row)};
        t->nodes[a->node].degree++, t->nodes[b->node].degree++;
    }
    for (size_t n = 0; n < t->node_count; n++) t->node_first[n + 1] = t->node_first[n] + t->nodes[n].degree;
    size_t *fill = calloc(t->node_count, sizeof *fill);
    if (!fill) return -1;
    for (e = 0; e < t->edge_count; e++) {
        size_t ends[2] = {t->edges[e].from, t->edges[e].to};
        for (int k = 0; k < 2; k++) t->node_edges[t->node_first[ends[k]] + fill[ends[k]]++] = e;
    }
    free(fill);
    return 0;
}

/* How many paths have a row at each node: the cuts come path by path, so
 * a node's cuts of one path are seen one after another. */
static int count_paths(tg_tree *t)
{
    size_t *last = malloc(t->node_count * sizeof *last);
    if (!last) return -1;
    for (size_t n = 0; n < t->node_count; n++) last[n] = TG_NO_NODE;
    for (size_t i = 0; i < t->cut_count; i++) {
        const tg_tree_cut *cut = &t->cuts[i];
        if (last[cut->node] != cut->path) t->nodes[cut->node].paths++;
        last[cut->node] = cut->path;
    }
    free(last);
    return 0;
}

/* root, E1 .., J1 .. in the nodes' order; and the parts that do not meet. */
static int name_nodes(tg_tree *t)
{
    for (size_t n = 0; n < t->node_count; n++) {
        tg_tree_node *node = &t->nodes[n];
        if (n == 0) snprintf(node->name, sizeof node->name, "root");
        else if (node->paths >= 2) snprintf(node->name, sizeof node->name, "J%zu", ++t->junction_count);
        else snprintf(node->name, sizeof node->name, "E%zu", ++t->end_count);
    }
    size_t *up = malloc(t->node_count * sizeof *up);
    if (!up) return -1;
    for (size_t n = 0; n < t->node_count; n++) up[n] = n;
    for (size_t e = 0; e < t->edge_count; e++) unite(up, t->edges[e].from, t->edges[e].to);
    for (size_t n = 0; n < t->node_count; n++) t->part_count += leader(up, n) == n;
    free(up);
    return 0;
}

int tg_tree_build(const tg_centreline *c, const char *name, tg_tree *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    tree_join *joins = NULL;
    size_t join_count = 0;
    int rc = tree_find_joins(c, &joins, &join_count);
    if (rc == 0) rc = collect_cuts(c, joins, join_count, out);
    if (rc == 0) rc = number_nodes(joins, join_count, out);
    if (rc == 0) rc = make_edges(c, out);
    if (rc == 0) rc = count_paths(out);
    if (rc == 0) rc = name_nodes(out);
    free(joins);
    if (rc != 0) {
        tg_tree_free(out);
        snprintf(err->message, sizeof err->message, "%s: expected to find memory for the network of %zu paths, found none", name,
                 c->path_count);
    }
    return rc;
}

void tg_tree_free(tg_tree *t)
{
    free(t->nodes);
    free(t->edges);
    free(t->node_first);
    free(t->node_edges);
    free(t->cuts);
    memset(t, 0, sizeof *t);
}

size_t tg_tree_find(const tg_tree *t, const char *name)
{
    for (size_t n = 0; n < t->node_count; n++)
        if (!strcmp(t->nodes[n].name, name)) return n;
    return TG_NO_NODE;
}

size_t tg_tree_node_at(const tg_tree *t, size_t path, size_t row)
{
    size_t i = cut_index(t, path, row);
    return i == TG_NO_NODE ? TG_NO_NODE : t->cuts[i].node;
}

size_t tg_tree_edge_of(const tg_tree *t, size_t path, size_t a, size_t b)
{
    size_t low = a < b ? a : b, high = a < b ? b : a, lo = 0, hi = t->edge_count;
    while (lo < hi) {  /* the first edge past (path, low) */
        size_t mid = lo + (hi - lo) / 2;
        const tg_tree_edge *m = &t->edges[mid];
        if (m->path < path || (m->path == path && m->first <= low)) lo = mid + 1;
        else hi = mid;
    }
    if (lo == 0) return TG_NO_NODE;
    const tg_tree_edge *e = &t->edges[lo - 1];
    return e->path == path && e->first <= low && high <= e->last && high != low ? lo - 1 : TG_NO_NODE;
}

size_t tg_tree_far_node(const tg_tree *t, size_t e, size_t n) { return t->edges[e].from == n ? t->edges[e].to : t->edges[e].from; }
