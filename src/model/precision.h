/* What single precision can hold. The mesh, the camera and the pipeline
 * work in float, so a ring is a ring only while its radius spans a few float
 * steps at its centre's coordinates (a float step at 1e7 is 1: a radius of
 * 0.5 there rounds every ring point onto the centre), and while squares of
 * lengths of its size stay normal floats (1e-300 is 0 in float). Internal
 * to src/model/. */
#ifndef TG_PRECISION_H
#define TG_PRECISION_H

#include <stddef.h>

#include "3dgen/model.h"

#define TG_RADIUS_FLOOR 1e-18      /* its square is still a normal float */
#define TG_RADIUS_STEPS 4          /* float steps at the largest coordinate: 4 at 1e7 */

/* The smallest radius a ring centred at (x, y, z) may have. */
double tg_least_radius(double x, double y, double z);
/* "a radius of at least ... (why)", for "expected ..., found ..." messages. */
void tg_least_radius_text(double x, double y, double z, char *buf, size_t size);
/* 1 if two different centres are one point once rounded to float. */
int tg_centres_merge_in_float(const tg_row *a, const tg_row *b);
/* The same rules for a centreline built by code: 0, or -1 with err naming
 * the row's line. */
int tg_check_precision(const tg_centreline *c, tg_error *err);

#endif
