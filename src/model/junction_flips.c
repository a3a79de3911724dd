/* Edge flips toward a Delaunay mesh on the surface: the hull joins ports
 * by fans of long thin triangles, and bisection keeps a triangle's angles
 * (it never does better than half the smallest), so without flips the
 * piece would need many times the triangles its edge lengths call for.
 * An edge is flipped when the two angles facing it sum to more than a
 * half turn (cot a + cot b < 0: no transcendental function) and the two
 * new triangles still face out from the centre and not against each
 * other. Sweeps run in the triangles' order until none flips. */
#include "junction_parts.h"

#include <math.h>
#include <stdlib.h>

#define MAX_SWEEPS 4

/* An edge's triangles (two but on a port's chord) and its side in each. */
typedef struct edge_slot { uint64_t key; uint32_t tri[2]; uint8_t side[2], count; } edge_slot;
typedef struct adjacency { edge_slot *slot; size_t mask; } adjacency;

static uint64_t key_of(uint32_t a, uint32_t b) { return a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a); }

static size_t find(const adjacency *g, uint64_t key)
{
    size_t i = (size_t)((key * 0x9e3779b97f4a7c15ull) >> 20) & g->mask;
    while (g->slot[i].key != UINT64_MAX && g->slot[i].key != key) i = (i + 1) & g->mask;
    return i;
}

/* cot of the angle at c facing edge ab. */
static double cot_at(dvec3 a, dvec3 b, dvec3 c)
{
    dvec3 u = dv_sub(a, c), v = dv_sub(b, c), w = dv_cross(u, v);
    double s = sqrt(dv_dot(w, w));
    return s > 0 ? dv_dot(u, v) / s : -HUGE_VAL;
}

static int faces_out(dvec3 centre, dvec3 a, dvec3 b, dvec3 c, dvec3 *n)
{
    *n = dv_cross(dv_sub(b, a), dv_sub(c, a));
    dvec3 mid = dv_sub(dv_scale(dv_add(a, dv_add(b, c)), 1.0 / 3), centre);
    return dv_dot(*n, mid) > 0;
}

/* Flips the edge between triangles t (a, b, c) and u (b, a, d) to
 * (a, d, c), (d, b, c) if that is better and safe: 1 if flipped. */
static int try_flip(jmesh *m, dvec3 centre, uint32_t *t, uint32_t *u, int side_t, int side_u, const adjacency *g)
{
    uint32_t a = t[side_t], b = t[(side_t + 1) % 3], c = t[(side_t + 2) % 3], d = u[(side_u + 2) % 3];
    if (c == d || g->slot[find(g, key_of(c, d))].key != UINT64_MAX) return 0;
    dvec3 pa = m->p[a], pb = m->p[b], pc = m->p[c], pd = m->p[d];
    if (!(cot_at(pa, pb, pc) + cot_at(pa, pb, pd) < -1e-9)) return 0;
    dvec3 n1, n2;
    if (!faces_out(centre, pa, pd, pc, &n1) || !faces_out(centre, pd, pb, pc, &n2) || !(dv_dot(n1, n2) > 0)) return 0;
    t[0] = a, t[1] = d, t[2] = c;
    u[0] = d, u[1] = b, u[2] = c;
    return 1;
}

static void add_edge(adjacency *g, uint64_t key, uint32_t t, int side)
{
    edge_slot *e = &g->slot[find(g, key)];
    if (e->key == UINT64_MAX) e->key = key, e->count = 0;
    if (e->count < 2) e->tri[e->count] = t, e->side[e->count] = (uint8_t)side;
    e->count++;
}

static int build_adjacency(const jmesh *m, adjacency *g)
{
    size_t cap = 64;
    while (cap < 4 * m->triangle_count) cap *= 2;
    g->slot = malloc(cap * sizeof *g->slot), g->mask = cap - 1;
    if (!g->slot) return -1;
    for (size_t i = 0; i < cap; i++) g->slot[i].key = UINT64_MAX;
    for (size_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++) add_edge(g, key_of(m->tri[3 * t + (size_t)k], m->tri[3 * t + (size_t)(k + 1) % 3]), (uint32_t)t, k);
    return 0;
}

/* One sweep: each edge whose two triangles are both untouched this sweep
 * is tried once; a new edge joins the map (so that no flip makes an edge
 * twice), an old one stays (so that it is not made again). The flips. */
static long sweep(jmesh *m, dvec3 centre, adjacency *g, unsigned char *touched)
{
    long flips = 0;
    for (size_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3 && !touched[t]; k++) {
            uint32_t *tri = m->tri + 3 * t;
            const edge_slot *e = &g->slot[find(g, key_of(tri[k], tri[(k + 1) % 3]))];
            if (e->count != 2) continue;
            int mine = e->tri[0] == t ? 0 : 1;
            uint32_t u = e->tri[1 - mine];
            if (touched[u] || u == t || e->tri[mine] != t) continue;
            if (try_flip(m, centre, tri, m->tri + 3 * (size_t)u, k, e->side[1 - mine], g)) {
                touched[t] = touched[u] = 1, flips++;
                add_edge(g, key_of(tri[1], tri[2]), (uint32_t)t, 1);
            }
        }
    return flips;
}

int tg_jmesh_flip(jmesh *m, dvec3 centre)
{
    unsigned char *touched = malloc(m->triangle_count ? m->triangle_count : 1);
    if (!touched) return -1;
    for (int s = 0; s < MAX_SWEEPS; s++) {
        adjacency g;
        if (build_adjacency(m, &g) != 0) return free(touched), -1;
        for (size_t t = 0; t < m->triangle_count; t++) touched[t] = 0;
        long flips = sweep(m, centre, &g, touched);
        free(g.slot);
        if (flips == 0) break;
    }
    free(touched);
    return 0;
}
