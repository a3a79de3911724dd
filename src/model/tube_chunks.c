/* The tube's chunks (tg_chunk): TG_CHUNK_SEGMENTS segments of a path each,
 * the units that culling and the level of detail take or leave whole. The
 * ranges follow from the wall's layouts (shared ring vertices, or vertices
 * per segment); with each come the sizes the level of detail reads (the
 * tube's radius, the rings' spacing, the axis) and which way its wall
 * winds. Their spheres and skip errors wait until all vertices are stored
 * (tube_chunk_bounds.c).
 */
#include <math.h>
#include <string.h>

#include "tube_builder.h"

tg_chunk *tg_chunk_add(tg_tube *t, size_t v0, size_t v1, size_t t0, size_t t1)
{
    tg_chunk *c = &t->chunks[t->chunk_count++];
    memset(c, 0, sizeof *c);
    c->first_vertex = v0, c->vertex_count = v1 - v0;
    c->first_triangle = t0, c->triangle_count = t1 - t0;
    return c;
}

/* How far ring r reaches along the unit vector n from its centre. */
static double reach_along(const tg_ring *r, dvec3 n) { return sqrt(dv_dot(r->u, n) * dv_dot(r->u, n) + dv_dot(r->v, n) * dv_dot(r->v, n)); }

/* Segment a -> b does not fold: ring b lies wholly beyond ring a's plane
 * and ring a wholly behind ring b's, the planes facing along the segment. */
static int segment_unfolded(const tg_ring *a, const tg_ring *b)
{
    dvec3 d = dv_sub(b->centre, a->centre), na = a->plane_normal, nb = b->plane_normal;
    if (dv_dot(na, d) < 0) na = dv_scale(na, -1.0);
    if (dv_dot(nb, d) < 0) nb = dv_scale(nb, -1.0);
    double margin = 1e-6 * sqrt(dv_dot(d, d));
    return dv_dot(d, na) > reach_along(b, na) + margin && dv_dot(d, nb) > reach_along(a, nb) + margin;
}

/* Which way triangle i winds seen from outside: +1 counter-clockwise, -1
 * clockwise, 0 edge-on (its normal against the way out from the axis). */
static int winding_outside(const tg_tube *t, size_t i, const tg_ring *a, const tg_ring *b)
{
    dvec3 p[3];
    for (int k = 0; k < 3; k++) {
        const float *q = t->positions + 3 * t->indices[3 * i + (size_t)k];
        p[k] = dv(q[0], q[1], q[2]);
    }
    dvec3 n = dv_cross(dv_sub(p[1], p[0]), dv_sub(p[2], p[0]));
    dvec3 mid = dv_scale(dv_add(a->centre, b->centre), 0.5), out = dv_sub(dv_scale(dv_add(dv_add(p[0], p[1]), p[2]), 1.0 / 3.0), mid);
    double s = dv_dot(n, out);
    return s > 0 ? 1 : (s < 0 ? -1 : 0);
}

/* tg_chunk.outward for segments [s, e) of a path with shared ring vertices,
 * whose triangles start at t_start: no segment folds, and the two triangles
 * of four quads around each ring wind the same way. */
static int chunk_outward(const tube_builder *b, const tg_ring *rings, size_t s, size_t e, size_t t_start)
{
    size_t n = (size_t)b->n;
    int way = 0;
    for (size_t i = s; i < e; i++) {
        if (!segment_unfolded(&rings[i], &rings[i + 1])) return 0;
        for (size_t q = 0; q < 4; q++)
            for (size_t half = 0; half < 2; half++) {
                int w = winding_outside(b->t, t_start + 2 * (i * n + q * n / 4) + half, &rings[i], &rings[i + 1]);
                if (w == 0 || (way && w != way)) return 0;
                way = w;
            }
    }
    return way;
}

/* tg_chunk.winding of segments [s, e): seen from outside, the wall of
 * segment i winds counter-clockwise when its ring's u x v, the normal of
 * its plane that its points turn about (tube_wall.c's quads go from side
 * k to k + 1 and on to the next ring), points the way the segment goes. */
static int chunk_winding(const tg_ring *rings, size_t s, size_t e)
{
    long votes = 0;
    for (size_t i = s; i < e; i++) {
        double along = dv_dot(dv_cross(rings[i].u, rings[i].v), dv_sub(rings[i + 1].centre, rings[i].centre));
        votes += along > 0 ? 1 : (along < 0 ? -1 : 0);
    }
    return votes < 0 ? -1 : 1;
}

int tg_path_winding(const tg_tube *t, size_t p)
{
    long votes = 0;
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->path_triangles[p] && c->first_triangle < t->path_triangles[p + 1]) votes += c->winding * c->segments;
    }
    return votes < 0 ? -1 : 1;
}

/* The largest ring radius of rings [s, e]. */
static float tube_radius(const tg_ring *rings, size_t s, size_t e)
{
    double r = 0;
    for (size_t i = s; i <= e; i++) {
        double ru = sqrt(dv_dot(rings[i].u, rings[i].u)), rv = sqrt(dv_dot(rings[i].v, rings[i].v));
        if (ru > r) r = ru;
        if (rv > r) r = rv;
    }
    return (float)r;
}

/* The longest step between the centres of rings [s, e]. */
static float ring_spacing(const tg_ring *rings, size_t s, size_t e)
{
    double gap = 0;
    for (size_t i = s; i < e; i++) {
        dvec3 d = {rings[i + 1].centre.x - rings[i].centre.x, rings[i + 1].centre.y - rings[i].centre.y,
                   rings[i + 1].centre.z - rings[i].centre.z};
        double len = sqrt(dv_dot(d, d));
        if (len > gap) gap = len;
    }
    return (float)gap;
}

/* The unit direction from ring s's centre to ring e's, or 0. */
static tg_vec3 chunk_axis(const tg_ring *rings, size_t s, size_t e)
{
    dvec3 along = {rings[e].centre.x - rings[s].centre.x, rings[e].centre.y - rings[s].centre.y,
                   rings[e].centre.z - rings[s].centre.z};
    double len = sqrt(dv_dot(along, along));
    return len > 0 ? tg_v3((float)(along.x / len), (float)(along.y / len), (float)(along.z / len)) : tg_v3(0, 0, 0);
}

void tg_chunks_lay(tube_builder *b, const tg_ring *rings, size_t m, size_t v_start, size_t t_start)
{
    size_t n = (size_t)b->n;
    int shared = tg_shared_vertices(b->opt);
    size_t per_segment_vertices = b->opt->normals == TG_NORMALS_SEED ? 4 * n : 2 * n;
    for (size_t s = 0; s + 1 < m; s += TG_CHUNK_SEGMENTS) {
        size_t e = s + TG_CHUNK_SEGMENTS < m - 1 ? s + TG_CHUNK_SEGMENTS : m - 1;  /* segments [s, e) */
        size_t v0 = shared ? v_start + s * n : v_start + s * per_segment_vertices;
        size_t v1 = shared ? v_start + (e + 1) * n : v_start + e * per_segment_vertices;
        tg_chunk *c = tg_chunk_add(b->t, v0, v1, t_start + s * 2 * n, t_start + e * 2 * n);
        c->lod_ok = shared;
        c->segments = (int)(e - s);
        c->first_of_path = s == 0;
        c->last_of_path = e == m - 1;
        c->tube_radius = tube_radius(rings, s, e);
        c->ring_spacing = ring_spacing(rings, s, e);
        c->axis = chunk_axis(rings, s, e);
        c->outward = shared ? chunk_outward(b, rings, s, e, t_start) : 0;
        c->winding = chunk_winding(rings, s, e);
    }
}
