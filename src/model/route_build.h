/* What the parts of the routes share (3dgen/tree.h): route.c holds a
 * route's rows and builds one step by step, route_search.c finds the
 * steps through the network. */
#ifndef TG_ROUTE_BUILD_H
#define TG_ROUTE_BUILD_H

#include "3dgen/tree.h"

/* A route being made: r's pieces with room for cap of them. */
typedef struct route_builder {
    tg_route *r;
    size_t cap;
    const tg_centreline *c;
} route_builder;

/* Starts *r empty, from node `from` (TG_NO_NODE without a tree). */
void route_begin(route_builder *b, const tg_centreline *c, tg_route *r, size_t from);
/* Adds rows `from` to `to` of path `path` (either way, from != to), which
 * start where the route so far ends; a run going on along the same path
 * the same way lengthens the last piece. 0, or -1 out of memory. */
int route_add(route_builder *b, size_t path, size_t from, size_t to);
/* The row of its path at the route's row k, which piece p holds. */
static inline size_t route_piece_row(const tg_route_piece *p, size_t k)
{
    return p->from <= p->to ? p->from + (k - p->start) : p->from - (k - p->start);
}

#endif
