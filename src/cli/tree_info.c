/* 3dgen info's lines on a file's network (3dgen/tree.h): its end points
 * and junctions by name, where each is (the path and row, counted from 1,
 * and the centre), the parts that do not meet, and the route fly and the
 * viewer follow unless told another. */
#include "cli.h"

/* "paths 1, 2 and 3": the paths of node n's edges (edges come path by path). */
static const char *node_paths(const tg_tree *t, size_t n, char *buf, size_t size)
{
    size_t used = 0, count = 0, last = TG_NO_NODE;
    for (size_t k = t->node_first[n]; k < t->node_first[n + 1]; k++)
        if (t->edges[t->node_edges[k]].path != last) count++, last = t->edges[t->node_edges[k]].path;
    used = (size_t)snprintf(buf, size, "path%s ", count == 1 ? "" : "s");
    size_t shown = 0;
    last = TG_NO_NODE;
    for (size_t k = t->node_first[n]; k < t->node_first[n + 1] && used < size; k++) {
        size_t p = t->edges[t->node_edges[k]].path;
        if (p == last) continue;
        last = p, shown++;
        const char *sep = shown == 1 ? "" : shown == count ? " and " : ", ";
        used += (size_t)snprintf(buf + used, size - used, "%s%zu", sep, p + 1);
    }
    return buf;
}

static void print_node(const tg_centreline *line, const tg_tree *t, size_t n)
{
    const tg_tree_node *node = &t->nodes[n];
    const tg_row *r = &line->rows[line->paths[node->path].first + node->row];
    printf("  %-11s path %zu row %zu at (%g, %g, %g)", node->name, node->path + 1, node->row + 1, r->x, r->y, r->z);
    if (node->paths >= 2) {
        char paths[400];
        printf(": %zu branches, %s", node->degree, node_paths(t, n, paths, sizeof paths));
    }
    printf("\n");
}

static void print_route(const tg_tree *t, const tg_route *r)
{
    printf("route:        %s to %s, %zu rows, length %g, %zu piece%s (what fly and the viewer follow; --route A:B for another)\n",
           t->nodes[r->from].name, t->nodes[r->to].name, r->row_count, r->length, r->piece_count, r->piece_count == 1 ? "" : "s");
}

void cli_print_network(const cli_options *o, const tg_centreline *line)
{
    tg_tree t;
    tg_error err;
    if (tg_tree_build(line, cli_file_name(o), &t, &err) != 0) {
        printf("network:      %s\n", err.message);
        return;
    }
    printf("end points:   %zu\n", t.end_count + 1);
    for (size_t n = 0; n < t.node_count; n++)
        if (n == t.root || t.nodes[n].paths < 2) print_node(line, &t, n);
    printf("junctions:    %zu\n", t.junction_count);
    for (size_t n = 0; n < t.node_count; n++)
        if (n != t.root && t.nodes[n].paths >= 2) print_node(line, &t, n);
    printf("parts:        %zu (sets of paths that meet one another)\n", t.part_count);
    tg_route r;
    if (tg_route_farthest(&t, line, t.root, &r) == 0) {
        print_route(&t, &r);
        tg_route_free(&r);
    }
    tg_tree_free(&t);
}
