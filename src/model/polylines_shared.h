/* Line cells that run along an earlier cell from the same first point, as
 * VMTK's vmtkcenterlines writes one cell per outlet, each from the inlet
 * (polylines_shared.c). Internal to src/model/ (polylines.c uses it). */
#ifndef TG_POLYLINES_SHARED_H
#define TG_POLYLINES_SHARED_H

#include <stddef.h>

#include "3dgen/polylines.h"

/* The share of each cell, cell_count entries each. A cell with from[c] 0
 * is kept whole; otherwise its own points 0 .. from[c] run along an
 * earlier cell, and its path is the point meet[c] (that cell's point
 * where they part, so the two paths meet exactly) followed by the cell's
 * points from from[c] + 1 on. */
typedef struct tg_shared_lines {
    size_t *from;
    size_t *meet;
    size_t sharing;    /* cells that share a trunk: those that drop it and those they run along */
} tg_shared_lines;

/* Finds the shared leading stretches of pl's cells (pl's cells checked
 * against its points, as tg_polylines_to_centreline does first). A point
 * is shared when it lies within TG_SHARED_FRACTION of its radius
 * (radius's value, or fixed_radius when radius is NULL) of a point of the
 * earlier cell, going along that cell. 0; or -1 out of memory, with *out
 * empty. */
#define TG_SHARED_FRACTION 0.01
int tg_shared_lines_find(const tg_polylines *pl, const tg_poly_array *radius, double fixed_radius, tg_shared_lines *out);
void tg_shared_lines_free(tg_shared_lines *s);

#endif
