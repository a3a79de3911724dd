/* The junctions' sites (tube_joins.c): each node of the tree that two or
 * more paths have a row at, its arms the tree's edges there, walked out
 * from it over their paths' rings, and any lone path about its centre (an
 * SWC soma's ball) an arm with no port. */
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

/* The rings [*r0, *r1] of path p (ring-list indices) made from its rows
 * first to last (0-based in the path); 0 if there are none. */
static int rings_of_rows(const tg_centreline *c, const tg_ring_list *rings, size_t p, size_t first, size_t last, size_t *r0,
                         size_t *r1)
{
    size_t base = rings->path_first[p], m = rings->path_count[p], g0 = c->paths[p].first + first, g1 = c->paths[p].first + last;
    size_t lo = 0, hi = m;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (rings->rings[base + mid].row < g0) lo = mid + 1;
        else hi = mid;
    }
    size_t a = lo;
    while (lo < m && rings->rings[base + lo].row <= g1) lo++;
    if (lo == a) return 0;
    *r0 = base + a, *r1 = base + lo - 1;
    return 1;
}

/* An arm from the node over rings `near` .. `far` (either way along the list). */
static int add_arm(join_plan *plan, size_t path, size_t near, size_t far, int far_is_tip, size_t far_node)
{
    if (plan->arm_count == plan->arm_room) {
        size_t room = plan->arm_room ? 2 * plan->arm_room : 16;
        join_arm *grown = realloc(plan->arms, room * sizeof *grown);
        if (!grown) return -1;
        plan->arms = grown, plan->arm_room = room;
    }
    plan->arms[plan->arm_count++] = (join_arm){path, near, far, far_is_tip, 0, JOIN_NONE, far_node};
    return 0;
}

/* The arms of node n: each of its edges, from the node's end. */
static int node_arms(const tg_centreline *c, const tg_tree *tree, const tg_ring_list *rings, size_t n, join_plan *plan)
{
    for (size_t i = tree->node_first[n]; i < tree->node_first[n + 1]; i++) {
        const tg_tree_edge *e = &tree->edges[tree->node_edges[i]];
        size_t r0, r1;
        if (!rings_of_rows(c, rings, e->path, e->first, e->last, &r0, &r1)) continue;
        /* a loop's edge is in the list twice: once from each end */
        int from_here = e->from == n && (e->to != n || i == tree->node_first[n] || tree->node_edges[i - 1] != tree->node_edges[i]);
        size_t far = tg_tree_far_node(tree, tree->node_edges[i], n);
        int tip = tree->nodes[far].degree == 1;
        if (add_arm(plan, e->path, from_here ? r0 : r1, from_here ? r1 : r0, tip, far) != 0) return -1;
    }
    return 0;
}

/* Lone path p as a ball of site s: every ring of it within its largest
 * radius (and a hundredth) of the centre. */
static int ball_of(const tg_ring_list *rings, size_t p, dvec3 centre)
{
    const tg_ring *r = rings->rings + rings->path_first[p];
    size_t m = rings->path_count[p];
    double big = 0;
    for (size_t k = 0; k < m; k++) big = join_ring_radius(&r[k]) > big ? join_ring_radius(&r[k]) : big;
    for (size_t k = 0; k < m; k++)
        if (join_distance(r[k].centre, centre) > 1.01 * big) return 0;
    return m >= 2;
}

static int add_site(join_plan *plan, const tg_centreline *c, const tg_tree *tree, size_t n)
{
    const tg_tree_node *node = &tree->nodes[n];
    const tg_row *row = &c->rows[c->paths[node->path].first + node->row];
    plan->sites[plan->site_count++] = (join_site){.node = n, .centre = dv(row->x, row->y, row->z), .first_arm = plan->arm_count};
    return 0;
}

/* The lone paths (one edge, meeting nothing): lone[p] = 1. */
static unsigned char *lone_paths(const tg_tree *tree, size_t paths)
{
    unsigned char *lone = calloc(paths ? paths : 1, 1);
    size_t *edges = calloc(paths ? paths : 1, sizeof *edges);
    if (!lone || !edges) return free(lone), free(edges), NULL;
    for (size_t e = 0; e < tree->edge_count; e++) edges[tree->edges[e].path]++;
    for (size_t e = 0; e < tree->edge_count; e++) {
        const tg_tree_edge *d = &tree->edges[e];
        lone[d->path] = edges[d->path] == 1 && d->from != d->to && tree->nodes[d->from].paths == 1 && tree->nodes[d->to].paths == 1;
    }
    free(edges);
    return lone;
}

/* The sites and their arms, balls among them (each lone path to the first site it is a ball of). */
int tg_join_sites_find(const tg_centreline *c, const tg_tree *tree, const tg_ring_list *rings, join_plan *plan)
{
    plan->sites = calloc(tree->node_count ? tree->node_count : 1, sizeof *plan->sites);
    unsigned char *lone = lone_paths(tree, c->path_count);
    if (!plan->sites || !lone) return free(lone), -1;
    int rc = 0;
    for (size_t n = 0; n < tree->node_count && rc == 0; n++) {
        if (tree->nodes[n].paths < 2) continue;
        add_site(plan, c, tree, n);
        join_site *s = &plan->sites[plan->site_count - 1];
        rc = node_arms(c, tree, rings, n, plan);
        for (size_t p = 0; p < c->path_count && rc == 0; p++)
            if (lone[p] && ball_of(rings, p, s->centre)) {
                size_t first = rings->path_first[p];
                rc = add_arm(plan, p, first, first + rings->path_count[p] - 1, 1, JOIN_NONE);
                if (rc == 0) plan->arms[plan->arm_count - 1].is_ball = 1, lone[p] = 0;
            }
        s->arm_count = plan->arm_count - s->first_arm;
    }
    free(lone);
    return rc == 0 ? tg_join_sites_merge(plan, tree->node_count) : rc;
}

