/* 3dgen/tree.h - the paths of a centreline as one network, and routes
 * through it (src/model/tree.c, tree_joins.c, route.c, route_search.c).
 *
 *   tg_tree tree;  tg_route route;  tg_error err;
 *   tg_tree_build(&line, "tree.vtp", &tree, &err);
 *   tg_route_farthest(&tree, &line, tree.root, &route);   // what fly follows
 *   for (size_t k = 0; k < route.row_count; k++) use(&line.rows[tg_route_row(&route, &line, k)]);
 *   tg_route_free(&route);  tg_tree_free(&tree);
 *
 * Two paths meet where an end row of one coincides with a row of the other
 * (its end, or an inner row: a branch leaving a trunk's middle): their
 * centres are at most TG_JOIN_FRACTION of the smaller of the two rows'
 * radii apart. Shared points of VTK cells and SWC branch points coincide
 * exactly; the fraction lets in a file whose paths were written with a few
 * digits less, and nothing a reader would see as a gap (a branch that
 * starts on the trunk's wall, not at its centre, does not meet it). Inner
 * rows of two paths that cross are not joined, nor a path with itself.
 *
 * The nodes are the rows where paths end or meet; an edge is the run of a
 * path's rows between two nodes. Named, in the order of the paths in the
 * file and of the rows along each path (a node by the first row it has):
 *   root  the first path's first row (an SWC file's first root sample,
 *         its soma's centre when the soma is the root);
 *   E1 .. the other end points (nodes of one edge: tips, path ends that
 *         meet nothing);
 *   J1 .. the junctions other than the root (nodes where two or more
 *         paths meet).
 * C standard library only; no globals. */
#ifndef TG_TREE_H
#define TG_TREE_H

#include <stddef.h>

#include "3dgen/model.h"

#define TG_JOIN_FRACTION 0.01
#define TG_NODE_NAME 24    /* bytes in a node's name, with the NUL */
#define TG_NO_NODE ((size_t)-1)

typedef struct tg_tree_node {
    size_t path, row;      /* its first row: the path (0-based) and the row within it (0-based) */
    size_t degree;         /* edges meeting there (a loop twice) */
    size_t paths;          /* paths with a row there: 1 for an end that meets nothing */
    char name[TG_NODE_NAME];
} tg_tree_node;

typedef struct tg_tree_edge {
    size_t path, first, last;  /* rows first to last (0-based within the path, first < last) */
    size_t from, to;           /* the nodes at its first and its last row */
    double length;             /* along its rows */
} tg_tree_edge;

/* Where a path's row is a node: (path, row) in the order of the paths
 * and rows. */
typedef struct tg_tree_cut { size_t path, row, node; } tg_tree_cut;

typedef struct tg_tree {
    tg_tree_node *nodes;
    size_t node_count;
    tg_tree_edge *edges;       /* in the order of the paths and of the rows along each */
    size_t edge_count;
    size_t *node_first;        /* node_count + 1: node n's edges are node_edges[node_first[n] .. node_first[n + 1]) */
    size_t *node_edges;
    tg_tree_cut *cuts;
    size_t cut_count;
    size_t root;               /* the node named root: always 0 */
    size_t end_count, junction_count;  /* E1 .. E<end_count>, J1 .. J<junction_count> */
    size_t part_count;         /* sets of paths that meet one another, but no other */
} tg_tree;

/* The network of c's paths; `name` in messages. 0; or -1 out of memory,
 * with err filled ("NAME: expected to find memory ...") and *out empty. */
int tg_tree_build(const tg_centreline *c, const char *name, tg_tree *out, tg_error *err);
void tg_tree_free(tg_tree *t);
/* The node called `name` (exactly: "root", "E3", "J1"), or TG_NO_NODE. */
size_t tg_tree_find(const tg_tree *t, const char *name);
/* The node at row `row` of path `path`, or TG_NO_NODE. */
size_t tg_tree_node_at(const tg_tree *t, size_t path, size_t row);
/* The edge of path `path` holding the segment from row a to row b (next
 * to each other, either way round), or TG_NO_NODE. */
size_t tg_tree_edge_of(const tg_tree *t, size_t path, size_t a, size_t b);
/* The node at edge e's other end from node n. */
size_t tg_tree_far_node(const tg_tree *t, size_t e, size_t n);

/* ---- routes ---- */

/* Rows `from` to `to` of a path (0-based within it), backward when to < from. */
typedef struct tg_route_piece {
    size_t path, from, to;
    size_t start;          /* the route's row number of the piece's row `from` */
} tg_route_piece;

/* Pieces end to end, each later one starting at the junction where the
 * one before ends. Its rows (tg_route_row) are the first piece's, then
 * each later piece's but its first, which coincides with the last of
 * the piece before: so the route's rows are as evenly spaced as its
 * paths', and through a junction the eye steps from row to row. */
typedef struct tg_route {
    tg_route_piece *pieces;
    size_t piece_count;
    size_t row_count;
    double length;
    size_t from, to;       /* the tree's nodes at its ends; TG_NO_NODE when made without one */
} tg_route;

/* The whole of one path, first row to last (no tree needed): 0, or -1 out of memory. */
int tg_route_of_path(const tg_centreline *c, size_t path, tg_route *out);
/* The shortest route by length from node `from` to node `to` (the only
 * one in a tree): 0; 1 when none joins them (*out empty); -1 out of memory. */
int tg_route_between(const tg_tree *t, const tg_centreline *c, size_t from, size_t to, tg_route *out);
/* The route from node `from` to the end point farthest from it along the
 * network (the first such by name when several are as far; the farthest
 * node when no end point can be reached): 0, 1 when no other node can
 * be reached, -1 out of memory. fly's route is tg_route_farthest from the root. */
int tg_route_farthest(const tg_tree *t, const tg_centreline *c, size_t from, tg_route *out);
/* Route r kept to its row k, a node of the tree, then along edge e (one
 * of that node's), then on to the end point farthest beyond it without
 * coming back through row k's node: how the viewer takes another branch
 * at a junction. 0; 1 when row k is no node or e none of its edges; -1
 * out of memory (r is then as it was, as it is for 1). */
int tg_route_branch(const tg_tree *t, const tg_centreline *c, tg_route *r, size_t k, size_t e);
void tg_route_free(tg_route *r);

/* The index in c->rows of the route's row k (k < row_count). */
size_t tg_route_row(const tg_route *r, const tg_centreline *c, size_t k);
/* The piece holding the route's row k: the one it ends, at a junction. */
size_t tg_route_piece_of(const tg_route *r, size_t k);
/* The edge of the tree from the route's row k to row k + 1 (forward) or
 * k - 1, or TG_NO_NODE past its ends. */
size_t tg_route_edge_at(const tg_tree *t, const tg_route *r, size_t k, int forward);
/* The first of the route's rows from row k on that is a node of the tree
 * (every piece ends at one): that row, with its node in *node. */
size_t tg_route_next_node(const tg_tree *t, const tg_route *r, size_t k, size_t *node);

#endif
