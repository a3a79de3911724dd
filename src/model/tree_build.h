/* What the parts of the network's build share (3dgen/tree.h): tree_joins.c
 * finds where the paths meet, tree.c makes the nodes and edges of that. */
#ifndef TG_TREE_BUILD_H
#define TG_TREE_BUILD_H

#include "3dgen/tree.h"

/* An end row of one path that coincides with row `row` of another path
 * (rows 0-based within their paths); d2 the square of their distance. */
typedef struct tree_join {
    size_t end_path, end_row, path, row;
    double d2;
} tree_join;

/* For each end row of each path and each other path, the nearest of that
 * path's rows coinciding with it (the first along it of those as near),
 * in the order of the end's path and row, then the other path. *joins is
 * malloc'd (NULL when there are none). 0, or -1 out of memory. */
int tree_find_joins(const tg_centreline *c, tree_join **joins, size_t *count);

/* The smaller radius of a row: how far its wall is from its centre at least. */
static inline double tree_row_radius(const tg_row *r) { return r->minor < r->major ? r->minor : r->major; }

#endif
