/* Refinement of the junction piece: every edge longer than the target is
 * split at its midpoint, projected onto the surface, and each triangle is
 * cut by the pattern of its split edges (red-green: one, two or all
 * three), pass after pass until no edge is too long. The decision to
 * split is a function of an edge's two ends alone, so both triangles on
 * an edge agree and the mesh stays conforming; new vertices are made in
 * the triangles' order, so the result is the same on every run. */
#include "junction_parts.h"

#include <stdlib.h>

#define MAX_PASSES 40

int tg_jmesh_add_vertex(jmesh *m, dvec3 p, uint16_t ring)
{
    if (m->vertex_count == m->vertex_cap) {
        size_t cap = m->vertex_cap ? 2 * m->vertex_cap : 256;
        dvec3 *np = realloc(m->p, cap * sizeof *np);
        if (np) m->p = np;
        uint16_t *nr = realloc(m->ring, cap * sizeof *nr);
        if (nr) m->ring = nr;
        if (!np || !nr) return -1;
        m->vertex_cap = cap;
    }
    m->p[m->vertex_count] = p, m->ring[m->vertex_count] = ring;
    m->vertex_count++;
    return 0;
}

int tg_jmesh_add_triangle(jmesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (m->triangle_count == m->triangle_cap) {
        size_t cap = m->triangle_cap ? 2 * m->triangle_cap : 256;
        uint32_t *nt = realloc(m->tri, cap * 3 * sizeof *nt);
        if (!nt) return -1;
        m->tri = nt, m->triangle_cap = cap;
    }
    uint32_t *t = m->tri + 3 * m->triangle_count++;
    t[0] = a, t[1] = b, t[2] = c;
    return 0;
}

/* Open addressing from an edge's two ends to its midpoint's vertex. */
typedef struct edge_map { uint64_t *key; uint32_t *mid; size_t mask; } edge_map;

static uint64_t edge_key(uint32_t a, uint32_t b)
{
    return a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
}

static size_t slot_of(const edge_map *e, uint64_t key)
{
    size_t i = (size_t)((key * 0x9e3779b97f4a7c15ull) >> 20) & e->mask;
    while (e->key[i] != UINT64_MAX && e->key[i] != key) i = (i + 1) & e->mask;
    return i;
}

static int too_long(const jmesh *m, uint32_t a, uint32_t b, double max2)
{
    if (m->ring[a] != TG_JUNCTION_NO_RING && m->ring[a] == m->ring[b]) return 0;  /* a port's chord */
    dvec3 d = dv_sub(m->p[a], m->p[b]);
    return dv_dot(d, d) > max2;
}

/* Marks the pass's long edges, each with its projected midpoint: the
 * number of edges split, or -1 out of memory, -2 a projection failed. */
static long split_edges(jmesh *m, const jshape *s, edge_map *e, double max2)
{
    long split = 0;
    size_t triangles = m->triangle_count;
    for (size_t t = 0; t < triangles; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->tri[3 * t + (size_t)k], b = m->tri[3 * t + (size_t)(k + 1) % 3];
            if (!too_long(m, a, b, max2)) continue;
            size_t i = slot_of(e, edge_key(a, b));
            if (e->key[i] != UINT64_MAX) continue;
            dvec3 on;
            jsample at;
            if (tg_jshape_project(s, dv_scale(dv_add(m->p[a], m->p[b]), 0.5), &on, &at) != 0) return -2;
            e->key[i] = edge_key(a, b), e->mid[i] = (uint32_t)m->vertex_count;
            if (tg_jmesh_add_vertex(m, on, TG_JUNCTION_NO_RING) != 0) return -1;
            split++;
        }
    return split;
}

static double dist2(const jmesh *m, uint32_t a, uint32_t b)
{
    dvec3 d = dv_sub(m->p[a], m->p[b]);
    return dv_dot(d, d);
}

/* The triangle (v0, v1, v2) cut by its split edges: mid[k] is edge
 * v[k] -> v[k + 1]'s midpoint or UINT32_MAX; the pieces keep its winding. */
static int cut_triangle(jmesh *m, const uint32_t v[3], const uint32_t mid[3])
{
    int n = (mid[0] != UINT32_MAX) + (mid[1] != UINT32_MAX) + (mid[2] != UINT32_MAX);
    int r = 0;
    if (n == 3) {
        r |= tg_jmesh_add_triangle(m, v[0], mid[0], mid[2]);
        r |= tg_jmesh_add_triangle(m, mid[0], v[1], mid[1]);
        r |= tg_jmesh_add_triangle(m, mid[2], mid[1], v[2]);
        return r | tg_jmesh_add_triangle(m, mid[0], mid[1], mid[2]);
    }
    /* Turn the corners so that the split edges come first. */
    int first = 0;
    while (n == 1 ? mid[first] == UINT32_MAX : mid[(first + 2) % 3] != UINT32_MAX) first++;
    uint32_t a = v[first], b = v[(first + 1) % 3], c = v[(first + 2) % 3];
    uint32_t mab = mid[first], mbc = mid[(first + 1) % 3];
    if (n == 1) return tg_jmesh_add_triangle(m, a, mab, c) | tg_jmesh_add_triangle(m, mab, b, c);
    r |= tg_jmesh_add_triangle(m, mab, b, mbc);
    if (dist2(m, a, mbc) <= dist2(m, mab, c))  /* the quad a, mab, mbc, c by its shorter diagonal */
        return r | tg_jmesh_add_triangle(m, a, mab, mbc) | tg_jmesh_add_triangle(m, a, mbc, c);
    return r | tg_jmesh_add_triangle(m, a, mab, c) | tg_jmesh_add_triangle(m, mab, mbc, c);
}

static int cut_triangles(jmesh *m, const edge_map *e, double max2)
{
    size_t old = m->triangle_count;
    uint32_t *tri = m->tri;
    m->tri = NULL, m->triangle_count = m->triangle_cap = 0;
    int r = 0;
    for (size_t t = 0; t < old && r == 0; t++) {
        uint32_t mid[3];
        for (int k = 0; k < 3; k++) {
            uint32_t a = tri[3 * t + (size_t)k], b = tri[3 * t + (size_t)(k + 1) % 3];
            mid[k] = too_long(m, a, b, max2) ? e->mid[slot_of(e, edge_key(a, b))] : UINT32_MAX;
        }
        r = cut_triangle(m, tri + 3 * t, mid);
    }
    free(tri);
    return r;
}

int tg_jmesh_refine(jmesh *m, const jshape *s, double max_edge)
{
    double max2 = max_edge * max_edge;
    for (int pass = 0; pass < MAX_PASSES; pass++) {
        size_t cap = 64;
        while (cap < 4 * m->triangle_count) cap *= 2;
        edge_map e = {malloc(cap * sizeof *e.key), malloc(cap * sizeof *e.mid), cap - 1};
        if (!e.key || !e.mid) { free(e.key), free(e.mid); return -1; }
        for (size_t i = 0; i < cap; i++) e.key[i] = UINT64_MAX;
        long split = split_edges(m, s, &e, max2);
        int r = split > 0 ? cut_triangles(m, &e, max2) : 0;
        free(e.key), free(e.mid);
        if (split < 0) return split == -1 ? -1 : 1;
        if (r) return -1;
        if (split == 0) return 0;
    }
    return 0;
}
