/* Refinement of the junction piece by longest-edge bisection: each pass
 * splits the longest edge of every triangle with an edge too long, and of
 * every triangle next to a split edge (so the mesh stays conforming and
 * each triangle is cut from its longest side), each new vertex put on the
 * surface halfway between the edge's ends; then edges are flipped
 * (junction_flips.c). Splits depend on the edges' ends alone and new
 * vertices are made in the triangles' order: the same result every run. */
#include "junction_parts.h"

#include <math.h>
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

/* A port's chord (two vertices of one port) is never split. */
static int splittable(const jmesh *m, uint32_t a, uint32_t b)
{
    return m->ring[a] == TG_JUNCTION_NO_RING || m->ring[a] != m->ring[b];
}

static double dist2v(dvec3 a, dvec3 b)
{
    dvec3 d = dv_sub(a, b);
    return dv_dot(d, d);
}

static double dist2(const jmesh *m, uint32_t a, uint32_t b)
{
    dvec3 d = dv_sub(m->p[a], m->p[b]);
    return dv_dot(d, d);
}

/* The triangle's longest splittable edge (k: from corner k to k + 1),
 * ties to the lower key so that both triangles on an edge agree; -1 if
 * none can be split. */
static int longest_edge(const jmesh *m, const uint32_t *t)
{
    int best = -1;
    double best_len = -1;
    for (int k = 0; k < 3; k++) {
        uint32_t a = t[k], b = t[(k + 1) % 3];
        if (!splittable(m, a, b)) continue;
        double len = dist2(m, a, b);
        if (len > best_len || (len == best_len && edge_key(a, b) < edge_key(t[best], t[(best + 1) % 3])))
            best = k, best_len = len;
    }
    return best;
}

static int is_marked(const edge_map *e, uint32_t a, uint32_t b) { return e->key[slot_of(e, edge_key(a, b))] != UINT64_MAX; }

static int mark(edge_map *e, uint32_t a, uint32_t b)
{
    size_t i = slot_of(e, edge_key(a, b));
    if (e->key[i] != UINT64_MAX) return 0;
    e->key[i] = edge_key(a, b), e->mid[i] = UINT32_MAX;
    return 1;
}

/* Longest-edge bisection: a triangle with an edge too long has its
 * longest edge split, and a triangle with any edge split has its longest
 * split too (repeated until nothing changes), so that each is cut from
 * its longest edge's midpoint and keeps its shape. The number marked. */
static long mark_edges(const jmesh *m, edge_map *e, double max2)
{
    long marked = 0;
    for (size_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->tri + 3 * t;
        int too_long = 0;
        for (int k = 0; k < 3; k++) too_long |= splittable(m, v[k], v[(k + 1) % 3]) && dist2(m, v[k], v[(k + 1) % 3]) > max2;
        int l = too_long ? longest_edge(m, v) : -1;
        if (l >= 0) marked += mark(e, v[l], v[(l + 1) % 3]);
    }
    for (long changed = marked; changed;) {
        changed = 0;
        for (size_t t = 0; t < m->triangle_count; t++) {
            const uint32_t *v = m->tri + 3 * t;
            int any = is_marked(e, v[0], v[1]) || is_marked(e, v[1], v[2]) || is_marked(e, v[2], v[0]);
            int l = any ? longest_edge(m, v) : -1;
            if (l >= 0) changed += mark(e, v[l], v[(l + 1) % 3]);
        }
        marked += changed;
    }
    return marked;
}

/* Whether p is on or in front of a port's plane (where the wall is). */
static int past_a_port(const jshape *s, dvec3 p)
{
    for (size_t i = 0; i < s->arm_count; i++) {
        const tg_junction_arm *arm = &s->arms[i];
        if (arm->ring && dv_dot(dv_sub(p, arm->port_centre), arm->port_normal) > -s->tolerance) return 1;
    }
    return 0;
}

static int along_ray(const jshape *s, dvec3 a, dvec3 b, dvec3 *on)
{
    dvec3 da = dv_normalize(dv_sub(a, s->centre)), db = dv_normalize(dv_sub(b, s->centre));
    double t = 0.5;
    for (int step = 0; step < 2; step++) {
        dvec3 dir = dv_add(dv_scale(da, 1 - t), dv_scale(db, t));
        jsample at;
        dvec3 guess = dv_add(s->centre, dv_scale(dir, 0.5 * (sqrt(dv_dot(dv_sub(a, s->centre), dv_sub(a, s->centre))) +
                                                            sqrt(dv_dot(dv_sub(b, s->centre), dv_sub(b, s->centre))))));
        if (tg_jshape_project(s, guess, on, &at) != 0) return -1;
        double la = sqrt(dist2v(*on, a)), lb = sqrt(dist2v(*on, b)), share = la / (la + lb);
        if (fabs(share - 0.5) < 0.1) break;
        t += 0.5 - share;
        t = t < 0.1 ? 0.1 : (t > 0.9 ? 0.9 : t);
    }
    return 0;
}

/* The point of the surface halfway between a and b. Projecting the
 * chord's midpoint from the centre would land nearer the end farther from
 * the centre (the ray through it leans that way), and the edge would be
 * cut into a long part and a short one; so the ray is turned between the
 * two ends' directions until the new point is about as far from each.
 * Where the ray would carry a point just behind a port past the port's
 * plane (a chord of the port's tube lies inside it), the midpoint is
 * moved along the gradient instead (tg_jshape_settle), square to the arm. */
static int split_point(const jshape *s, dvec3 a, dvec3 b, dvec3 *on)
{
    int status = along_ray(s, a, b, on);
    if (status == 0 && !past_a_port(s, *on)) return 0;
    jsample near;
    return tg_jshape_settle(s, dv_scale(dv_add(a, b), 0.5), on, &near) == 0 && !past_a_port(s, *on) ? 0 : -1;
}

/* The marked edges' midpoints, projected, in the triangles' order: 0, -1
 * out of memory, 1 a projection failed. */
static int make_midpoints(jmesh *m, const jshape *s, edge_map *e)
{
    size_t triangles = m->triangle_count;
    for (size_t t = 0; t < triangles; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->tri[3 * t + (size_t)k], b = m->tri[3 * t + (size_t)(k + 1) % 3];
            size_t i = slot_of(e, edge_key(a, b));
            if (e->key[i] == UINT64_MAX || e->mid[i] != UINT32_MAX) continue;
            dvec3 on;
            if (split_point(s, m->p[a], m->p[b], &on) != 0) return 1;
            e->mid[i] = (uint32_t)m->vertex_count;
            if (tg_jmesh_add_vertex(m, on, TG_JUNCTION_NO_RING) != 0) return -1;
        }
    return 0;
}

/* The triangle v cut by its marked edges (mid[k]: edge v[k] -> v[k + 1]'s
 * midpoint or UINT32_MAX), its longest among them; the pieces keep its
 * winding. */
static int cut_triangle(jmesh *m, const uint32_t v[3], const uint32_t mid[3])
{
    int l = longest_edge(m, v);
    if (l < 0 || mid[l] == UINT32_MAX) return tg_jmesh_add_triangle(m, v[0], v[1], v[2]);
    uint32_t a = v[l], b = v[(l + 1) % 3], c = v[(l + 2) % 3], mab = mid[l];
    uint32_t mbc = mid[(l + 1) % 3], mca = mid[(l + 2) % 3];
    int r = 0;
    if (mbc == UINT32_MAX) r |= tg_jmesh_add_triangle(m, mab, b, c);
    else r |= tg_jmesh_add_triangle(m, mab, b, mbc) | tg_jmesh_add_triangle(m, mab, mbc, c);
    if (mca == UINT32_MAX) r |= tg_jmesh_add_triangle(m, a, mab, c);
    else r |= tg_jmesh_add_triangle(m, a, mab, mca) | tg_jmesh_add_triangle(m, mca, mab, c);
    return r;
}

static int cut_triangles(jmesh *m, const edge_map *e)
{
    size_t old = m->triangle_count;
    uint32_t *tri = m->tri;
    m->tri = NULL, m->triangle_count = m->triangle_cap = 0;
    int r = 0;
    for (size_t t = 0; t < old && r == 0; t++) {
        uint32_t mid[3];
        for (int k = 0; k < 3; k++) {
            size_t i = slot_of(e, edge_key(tri[3 * t + (size_t)k], tri[3 * t + (size_t)(k + 1) % 3]));
            mid[k] = e->key[i] == UINT64_MAX ? UINT32_MAX : e->mid[i];
        }
        r = cut_triangle(m, tri + 3 * t, mid);
    }
    free(tri);
    return r;
}

int tg_jmesh_refine(jmesh *m, const jshape *s, double max_edge)
{
    double max2 = max_edge * max_edge;
    if (tg_jmesh_flip(m, s->centre) != 0) return -1;
    for (int pass = 0; pass < MAX_PASSES; pass++) {
        size_t cap = 64;
        while (cap < 4 * m->triangle_count) cap *= 2;
        edge_map e = {malloc(cap * sizeof *e.key), malloc(cap * sizeof *e.mid), cap - 1};
        if (!e.key || !e.mid) { free(e.key), free(e.mid); return -1; }
        for (size_t i = 0; i < cap; i++) e.key[i] = UINT64_MAX;
        long split = mark_edges(m, &e, max2);
        int r = split > 0 ? make_midpoints(m, s, &e) : 0;
        if (r == 0 && split > 0) r = cut_triangles(m, &e) ? -1 : 0;
        free(e.key), free(e.mid);
        if (r == 0) r = tg_jmesh_flip(m, s->centre);
        if (r != 0) return r;
        if (split == 0) return 0;
    }
    return 0;
}
