/* 3dgen/colormap.h - colouring a tube by a value of each row (3dgen
 * --color-by): the values (the radius, the distance along the path, or any
 * the caller has, such as a VTK point array), a colour map, and the rows'
 * colours set from them before the tube is built.
 *
 *   double *v = malloc(line.row_count * sizeof *v);
 *   tg_row_radii(&line, v);
 *   tg_color_scale s = {TG_COLORMAP_VIRIDIS, 0, 0};
 *   tg_values_range(v, line.row_count, &s.lo, &s.hi);
 *   tg_color_rows(&line, v, &s);          // then tg_tube_build as usual
 *
 * C standard library only; no globals. Links against: libc and libm only.
 */
#ifndef TG_COLORMAP_H
#define TG_COLORMAP_H

#include <stddef.h>

#include "3dgen/model.h"

/* viridis, magma, inferno and plasma are matplotlib's (van der Walt and
 * Smith, 2015), cividis Nunez, Anderton and Renslow's (PLOS ONE, 2018),
 * each its published table of 256 colours (src/model/colormap_data.c); grey
 * runs from black to white. */
typedef enum {
    TG_COLORMAP_VIRIDIS, TG_COLORMAP_MAGMA, TG_COLORMAP_INFERNO, TG_COLORMAP_PLASMA, TG_COLORMAP_CIVIDIS, TG_COLORMAP_GREY
} tg_colormap;

/* The map's colour at t from 0 to 1 (outside: clamped; NaN: 0), linear
 * between consecutive entries of its table; alpha 1. */
tg_color tg_colormap_at(tg_colormap map, double t);

/* A map laid over the values from lo to hi. */
typedef struct tg_color_scale {
    tg_colormap map;
    double lo, hi;
} tg_color_scale;

/* Where value lies on the scale, 0 at lo and 1 at hi, clamped (0 for
 * every value when lo == hi, as matplotlib's Normalize gives); any finite
 * lo and hi, however far apart. */
double tg_color_scale_place(const tg_color_scale *s, double value);
tg_color tg_color_scale_at(const tg_color_scale *s, double value);

/* Each row's radius: the mean of its two radii (the radius itself when
 * they are equal, as in every file without a minor radius). */
void tg_row_radii(const tg_centreline *c, double *out);
/* Each row's distance along its path from the path's first row (0 there),
 * summed segment by segment as tg_path_length does, so the last row of a
 * path has the path's length. */
void tg_row_distances(const tg_centreline *c, double *out);
/* The least and the greatest of n finite values (n > 0). */
void tg_values_range(const double *values, size_t n, double *lo, double *hi);
/* Every row's colour from its value (values[i] for row i) on the scale. */
void tg_color_rows(tg_centreline *c, const double *values, const tg_color_scale *s);

#endif
