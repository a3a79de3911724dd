/* The auto geometry's path as points (rings_auto.c makes a ring of each),
 * and the resampling that thins and unfolds them (resample.c,
 * tg_tube_options.resample). Internal to src/model/. */
#ifndef TG_RESAMPLE_H
#define TG_RESAMPLE_H

#include <stddef.h>

#include "rings.h"

/* A point of a path: its centre, the tube's radius across there, its
 * colour and the row it came from. */
typedef struct tg_path_point {
    dvec3 p;
    double r;
    float rgb[3];
    size_t row;
} tg_path_point;

/* What tg_resample_unfold reuses from path to path (all zero to start). */
typedef struct tg_unfold_scratch {
    size_t *prev, *next, *stack;
    size_t capacity;
} tg_unfold_scratch;

/* The n points of a path with the rows that may go left out (resample.c):
 * into out (room for n), returning how many are kept, the first and the
 * last always among them. */
size_t tg_resample_thin(const tg_path_point *in, size_t n, tg_path_point *out);
/* Drops, in place, the points whose rings would cross a neighbour's, as
 * far as a path moved by at most 5% of the radius allows; *n is updated.
 * 0, or -1 out of memory (the points then as they were). */
int tg_resample_unfold(tg_path_point *pts, size_t *n, tg_unfold_scratch *scratch);
void tg_unfold_scratch_free(tg_unfold_scratch *scratch);

#endif
