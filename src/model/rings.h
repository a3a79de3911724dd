/* Rings: the cross-sections the tube is built from, one per row (or more at
 * a rounded corner). A ring vertex at angle phi is
 *
 *     centre + cos(phi) * u + sin(phi) * v
 *
 * which covers the thesis circles, its ellipses and our mitre ellipses alike.
 * Internal to src/model/. */
#ifndef TG_RINGS_H
#define TG_RINGS_H

#include <math.h>

#include "3dgen/model.h"

typedef struct { double x, y, z; } dvec3;

typedef struct tg_ring {
    dvec3 centre, u, v;
    dvec3 plane_normal;  /* unit normal of the ring's plane */
    float rgb[3];
    size_t row;          /* the row it was made from */
} tg_ring;

typedef struct tg_ring_list {
    tg_ring *rings;
    size_t count;
    size_t *path_first, *path_count;  /* rings of each path */
    size_t path_total;
} tg_ring_list;

/* rings_seed.c: the thesis equations (section 4.7.1). */
int tg_rings_seed(const tg_centreline *c, tg_ring_list *out);
/* rings_auto.c: rotation-minimising frames and mitre ellipses, of the
 * rows resampled (resample.c) unless resample is 0. 0, or -1 out of memory. */
int tg_rings_auto(const tg_centreline *c, double sharp_bend_degrees, int resample, tg_ring_list *out);
/* The rings tg_rings_auto would make, in *total, without making them
 * (per_path: each path's, when not NULL). 0, or -1 out of memory. */
int tg_rings_auto_count(const tg_centreline *c, double sharp_bend_degrees, int resample, size_t *per_path, size_t *total);
void tg_rings_free(tg_ring_list *list);
int tg_rings_alloc(tg_ring_list *list, size_t rings, size_t paths);

static inline dvec3 dv(double x, double y, double z) { dvec3 r = {x, y, z}; return r; }
static inline dvec3 dv_add(dvec3 a, dvec3 b) { return dv(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline dvec3 dv_sub(dvec3 a, dvec3 b) { return dv(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline dvec3 dv_scale(dvec3 a, double s) { return dv(a.x * s, a.y * s, a.z * s); }
static inline double dv_dot(dvec3 a, dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline dvec3 dv_cross(dvec3 a, dvec3 b)
{
    return dv(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline dvec3 dv_normalize(dvec3 a)
{
    double len = sqrt(dv_dot(a, a));
    return len > 0 ? dv_scale(a, 1.0 / len) : a;
}

#endif
