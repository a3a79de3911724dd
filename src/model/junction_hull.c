/* The convex hull of the junction's points (its ports' vertices and a few
 * of its shape's), the piece's first connectivity: quickhull, each face
 * keeping the points above it, the farthest of them added next.
 *
 * Degeneracies are the rule here: a port's vertices are coplanar, and a
 * mirror-symmetric junction makes flat quads across two ports. The hull is
 * therefore built on copies of the points each moved by a tiny offset
 * drawn from its index (not its address), so that no four are coplanar;
 * any triangulation of a flat patch is as good as another, and the choice
 * is the same on every run. */
#include "junction_parts.h"

#include <math.h>
#include <stdlib.h>

typedef struct hull_face {
    uint32_t v[3];
    int32_t nb[3];       /* the face across edge v[e] -> v[e + 1] */
    dvec3 normal;        /* unit, outward */
    double offset;
    int32_t outside;     /* first point above, linked by next[] */
    int32_t farthest;
    double far_distance;
    int alive;
} hull_face;

typedef struct hull {
    const dvec3 *p;
    size_t n;
    double eps;
    hull_face *f;
    size_t count, cap;
    int32_t *next, *start;  /* per point: outside list link; horizon edge starting there */
    int32_t *stack, *visible, *horizon;
} hull;

/* A deterministic offset in [-1, 1] per coordinate (splitmix64 of i). */
static double jitter(uint64_t i, int axis)
{
    uint64_t z = i * 3u + (uint64_t)axis + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return (double)(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double above(const hull *h, const hull_face *f, uint32_t i) { return dv_dot(f->normal, h->p[i]) - f->offset; }

static int32_t new_face(hull *h, uint32_t a, uint32_t b, uint32_t c)
{
    if (h->count == h->cap) {
        size_t cap = h->cap ? 2 * h->cap : 64;
        hull_face *bigger = realloc(h->f, cap * sizeof *bigger);
        if (!bigger) return -1;
        h->f = bigger, h->cap = cap;
    }
    hull_face *f = &h->f[h->count];
    f->v[0] = a, f->v[1] = b, f->v[2] = c;
    f->nb[0] = f->nb[1] = f->nb[2] = -1;
    dvec3 n = dv_cross(dv_sub(h->p[b], h->p[a]), dv_sub(h->p[c], h->p[a]));
    f->normal = dv_normalize(n);
    f->offset = dv_dot(f->normal, h->p[a]);
    f->outside = f->farthest = -1;
    f->far_distance = 0;
    f->alive = 1;
    return (int32_t)h->count++;
}

/* Puts point i in the outside set of the first face of [from, to) it is
 * above; a point above none is inside the hull for good. */
static void assign(hull *h, size_t from, size_t to, uint32_t i)
{
    for (size_t k = from; k < to; k++) {
        hull_face *f = &h->f[k];
        double d = above(h, f, i);
        if (d > h->eps) {
            h->next[i] = f->outside, f->outside = (int32_t)i;
            if (d > f->far_distance) f->far_distance = d, f->farthest = (int32_t)i;
            return;
        }
    }
}

static uint32_t farthest_from(const hull *h, dvec3 a, dvec3 dir, int kind)
{
    uint32_t best = 0;
    double best_d = -1;
    for (uint32_t i = 0; i < h->n; i++) {
        dvec3 d = dv_sub(h->p[i], a);
        double v = kind == 0 ? dv_dot(d, d) : (kind == 1 ? dv_dot(dv_cross(dir, d), dv_cross(dir, d)) : fabs(dv_dot(dir, d)));
        if (v > best_d) best_d = v, best = i;
    }
    return best;
}

/* The first tetrahedron, its faces outward and linked; 1 if the points are flat. */
static int start_tetrahedron(hull *h)
{
    uint32_t i0 = 0, i1 = farthest_from(h, h->p[0], h->p[0], 0);
    dvec3 axis = dv_normalize(dv_sub(h->p[i1], h->p[i0]));
    uint32_t i2 = farthest_from(h, h->p[i0], axis, 1);
    dvec3 n = dv_normalize(dv_cross(axis, dv_sub(h->p[i2], h->p[i0])));
    uint32_t i3 = farthest_from(h, h->p[i0], n, 2);
    if (fabs(dv_dot(n, dv_sub(h->p[i3], h->p[i0]))) <= 1e3 * h->eps || i1 == i0 || i2 == i0) return 1;
    if (dv_dot(n, dv_sub(h->p[i3], h->p[i0])) > 0) { uint32_t t = i1; i1 = i2, i2 = t; }
    uint32_t tv[4][3] = {{i0, i1, i2}, {i0, i3, i1}, {i1, i3, i2}, {i2, i3, i0}};
    for (int k = 0; k < 4; k++)
        if (new_face(h, tv[k][0], tv[k][1], tv[k][2]) < 0) return -1;
    for (int a = 0; a < 4; a++)
        for (int e = 0; e < 3; e++)
            for (int b = 0; b < 4; b++)
                for (int g = 0; g < 3; g++)
                    if (h->f[b].v[g] == h->f[a].v[(e + 1) % 3] && h->f[b].v[(g + 1) % 3] == h->f[a].v[e]) h->f[a].nb[e] = b;
    for (uint32_t i = 0; i < h->n; i++)
        if (i != i0 && i != i1 && i != i2 && i != i3) assign(h, 0, 4, i);
    return 0;
}

static int edge_towards(const hull_face *f, int32_t other)
{
    for (int e = 0; e < 3; e++)
        if (f->nb[e] == other) return e;
    return -1;
}

/* The faces apex sees, found from `seed` across edges, and the horizon:
 * (visible face, edge) pairs whose neighbour it does not see. */
static int find_horizon(hull *h, int32_t seed, uint32_t apex, size_t *visible, size_t *horizon)
{
    size_t sp = 0, nv = 0, nh = 0;
    h->stack[sp++] = seed;
    h->f[seed].alive = 2;
    while (sp) {
        int32_t fi = h->stack[--sp];
        h->visible[nv++] = fi;
        for (int e = 0; e < 3; e++) {
            int32_t g = h->f[fi].nb[e];
            if (g < 0) return 1;
            if (h->f[g].alive == 2) continue;
            if (above(h, &h->f[g], apex) > h->eps) {
                h->f[g].alive = 2, h->stack[sp++] = g;
            } else {
                h->horizon[nh++] = fi * 3 + e;
            }
        }
    }
    *visible = nv, *horizon = nh;
    return 0;
}

/* Replaces the faces apex sees by a cone of new faces from the horizon to
 * it, and hands their outside points to the new faces. 0, -1 out of
 * memory, 1 when the horizon is not one simple loop (inconsistent signs). */
static int add_apex(hull *h, int32_t seed, uint32_t apex)
{
    size_t nv, nh, first = h->count;
    if (find_horizon(h, seed, apex, &nv, &nh)) return 1;
    for (size_t k = 0; k < nh; k++) {
        const hull_face *vf = &h->f[h->horizon[k] / 3];
        int e = h->horizon[k] % 3;
        uint32_t a = vf->v[e], b = vf->v[(e + 1) % 3];
        int32_t across = vf->nb[e], vis = h->horizon[k] / 3;
        if (h->start[a] >= 0) return 1;
        int32_t fi = new_face(h, a, b, apex);
        if (fi < 0) return -1;
        hull_face *g = &h->f[across];
        int back = edge_towards(g, vis);
        if (back < 0) return 1;
        g->nb[back] = fi, h->f[fi].nb[0] = across;
        h->start[a] = fi;
    }
    for (size_t fi = first; fi < h->count; fi++) {
        int32_t g = h->start[h->f[fi].v[1]];
        if (g < 0) return 1;
        h->f[fi].nb[1] = g, h->f[g].nb[2] = (int32_t)fi;
    }
    for (size_t fi = first; fi < h->count; fi++) h->start[h->f[fi].v[0]] = -1;
    for (size_t k = 0; k < nv; k++) {
        hull_face *vf = &h->f[h->visible[k]];
        vf->alive = 0;
        for (int32_t i = vf->outside, nx; i >= 0; i = nx) {
            nx = h->next[i];
            if ((uint32_t)i != apex) assign(h, first, h->count, (uint32_t)i);
        }
    }
    return 0;
}

static int run(hull *h)
{
    int status = start_tetrahedron(h);
    /* Faces are taken in the order they were made; a face with points
     * above it gives way to its farthest one, and the new faces follow. */
    for (size_t fi = 0; status == 0 && fi < h->count; fi++)
        if (h->f[fi].alive && h->f[fi].outside >= 0) status = add_apex(h, (int32_t)fi, (uint32_t)h->f[fi].farthest);
    return status;
}

static int write_faces(const hull *h, uint32_t **tri, size_t *count)
{
    size_t alive = 0;
    for (size_t fi = 0; fi < h->count; fi++) alive += h->f[fi].alive != 0;
    *tri = malloc((alive ? alive : 1) * 3 * sizeof **tri);
    if (!*tri) return -1;
    *count = 0;
    for (size_t fi = 0; fi < h->count; fi++)
        if (h->f[fi].alive) {
            for (int k = 0; k < 3; k++) (*tri)[3 * (*count) + (size_t)k] = h->f[fi].v[k];
            (*count)++;
        }
    return 0;
}

int tg_jhull(const dvec3 *points, size_t n, double scale, uint32_t **tri, size_t *count)
{
    *tri = NULL, *count = 0;
    if (n < 4 || n > INT32_MAX / 8) return 1;
    hull h = {0};
    dvec3 *moved = malloc(n * sizeof *moved);
    h.next = malloc(n * sizeof *h.next), h.start = malloc(n * sizeof *h.start);
    h.stack = malloc((2 * n + 8) * sizeof *h.stack), h.visible = malloc((2 * n + 8) * sizeof *h.visible);
    h.horizon = malloc((6 * n + 24) * sizeof *h.horizon);
    int status = -1;
    if (moved && h.next && h.start && h.stack && h.visible && h.horizon) {
        /* Offsets a million times the rounding of the planes' sums, far
         * below the float positions' own rounding. */
        double offset = 1e-9 * scale;
        for (size_t i = 0; i < n; i++) {
            moved[i] = dv_add(points[i], dv(offset * jitter(i, 0), offset * jitter(i, 1), offset * jitter(i, 2)));
            h.next[i] = -1, h.start[i] = -1;
        }
        h.p = moved, h.n = n, h.eps = 1e-13 * scale;
        status = run(&h);
        if (status == 0) status = write_faces(&h, tri, count);
    }
    free(moved), free(h.next), free(h.start), free(h.stack), free(h.visible), free(h.horizon), free(h.f);
    return status;
}
