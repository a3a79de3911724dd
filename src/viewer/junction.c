/* The junctions on the viewer's route (3dgen/tree.h): the one ahead, its
 * branches marked in the layout window, and J, which sends the route along
 * the next of them and on to the farthest end point beyond. "Ahead" is
 * towards the route's end, whichever way the camera looks. */
#include <math.h>
#include <stdio.h>

#include "viewer.h"

/* The taken branch, then the others in turn. */
static const tg_color TAKEN = {0.2f, 1.0f, 0.3f, 1};
static const tg_color OTHERS[] = {{1.0f, 0.55f, 0.1f, 1}, {0.2f, 0.8f, 1.0f, 1}, {1.0f, 0.3f, 0.9f, 1},
                                  {1.0f, 0.25f, 0.25f, 1}, {0.6f, 0.5f, 1.0f, 1}, {1.0f, 1.0f, 0.5f, 1}};

/* Node n at the route's row k as a junction: its edges but the one the
 * route arrives by; a choice if two or more, or one at the route's end. */
static int junction_at(const tg_viewer *v, size_t k, size_t n, tg_junction *j)
{
    const tg_tree *t = v->tree;
    *j = (tg_junction){.node = n, .row = k, .arriving = tg_route_edge_at(t, v->route, k, 0),
                       .leaving = tg_route_edge_at(t, v->route, k, 1), .branches = 0};
    for (size_t i = t->node_first[n]; i < t->node_first[n + 1]; i++) j->branches += t->node_edges[i] != j->arriving;
    return j->branches >= 2 || (j->leaving == TG_NO_NODE && j->branches >= 1);
}

int tg_viewer_junction(const tg_viewer *v, tg_junction *j)
{
    if (!v->route || !v->tree || v->view.kind != TG_VIEW_INTERNAL) return 0;
    double at = v->view.at > 0 ? ceil(v->view.at) : 0;
    for (size_t k = (size_t)at; k < v->route->row_count; k++) {
        size_t n;
        k = tg_route_next_node(v->tree, v->route, k, &n);
        if (n != TG_NO_NODE && junction_at(v, k, n, j)) return 1;
    }
    return 0;
}

/* The i-th branch at junction j (its node's edges but the arriving one). */
static size_t branch(const tg_tree *t, const tg_junction *j, size_t i)
{
    for (size_t k = t->node_first[j->node]; k < t->node_first[j->node + 1]; k++)
        if (t->node_edges[k] != j->arriving && i-- == 0) return t->node_edges[k];
    return TG_NO_NODE;
}

void tg_viewer_next_branch(tg_viewer *v)
{
    tg_junction j;
    if (!tg_viewer_junction(v, &j)) {
        tg_viewer_say(v, v->view.kind != TG_VIEW_INTERNAL ? "J picks a branch inside: press I" : "No junction ahead on the route");
        return;
    }
    size_t taken = j.branches;  /* none: the route ends here */
    for (size_t i = 0; i < j.branches; i++)
        if (branch(v->tree, &j, i) == j.leaving) taken = i;
    size_t next = taken == j.branches ? 0 : (taken + 1) % j.branches;
    if (tg_route_branch(v->tree, v->scene->line, v->route, j.row, branch(v->tree, &j, next)) != 0) {
        tg_viewer_say(v, "Out of memory for the route");
        return;
    }
    tg_viewer_changed(v);
    char msg[160];
    snprintf(msg, sizeof msg, "Junction %s: branch %zu of %zu, on to %s (%zu rows)", v->tree->nodes[j.node].name, next + 1, j.branches,
             v->tree->nodes[v->route->to].name, v->route->row_count);
    tg_viewer_say(v, msg);
}

size_t tg_viewer_layout_runs(const tg_viewer *v, tg_layout_run *runs, size_t max)
{
    tg_junction j;
    if (!tg_viewer_junction(v, &j)) return 0;
    size_t n = 0, other = 0;
    for (size_t i = 0; i < j.branches && n < max; i++) {
        const tg_tree_edge *e = &v->tree->edges[branch(v->tree, &j, i)];
        int taken = branch(v->tree, &j, i) == j.leaving;
        tg_color colour = taken ? TAKEN : OTHERS[other++ % (sizeof OTHERS / sizeof OTHERS[0])];
        runs[n++] = (tg_layout_run){e->path, e->first, e->last, colour};
    }
    return n;
}
