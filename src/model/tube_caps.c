/* Caps: the open ends of the tube closed (tg_tube_options.caps), after the
 * whole wall, a chunk each.
 *
 * A cap stands on its end ring: its first ring of vertices is the end
 * ring's, the same positions bit for bit (ring_vertex), so that the edges
 * it shares with the wall are drawn without a crack and the mesh, its
 * positions welded, is closed. Flat: that ring and its centre, a fan in the
 * ring's own plane (the seed geometry's ring planes hold the world X axis
 * and are rarely square to the path; an ellipse ring's disc is an ellipse).
 * Round: half an ellipsoid on the ring, its semi-axes the ring's u and v and
 * the smaller of their lengths out of the ring's plane, in tg_cap_rings
 * rings a quarter turn from the rim to the apex.
 *
 * Winding: every edge of the end ring is walked one way by the wall and the
 * other by the cap, so the whole mesh winds one way round (the first cap
 * as the wall's quads reversed, the last as the wall continued).
 *
 * Normals follow the wall's: smooth ones point out of the tube, the dome's
 * from its ellipsoid (its rim the wall's own normals, so the shading runs
 * on across the rim) and the disc's straight out of the end. The thesis's
 * normals are each face's (a - c) x (a - b), which for the sample data point
 * into the tube (tube_wall.c): a cap's are the smooth directions turned to
 * that side of its faces, so the seed look lights the caps as the wall.
 * Colour: the wall's at the end ring (its row's; with segment colours the
 * last segment's, its first row's).
 */
#include <math.h>

#include "tube_builder.h"

typedef struct cap_frame {
    const tg_ring *ring;
    dvec3 out;          /* unit normal of its plane, away from the tube */
    double depth;       /* of the dome; 0 for a disc */
    int last;           /* closing the path's last ring (else its first) */
    double seed_side;   /* thesis normals: +1 if the faces' (a - c) x (a - b) point out of the tube, -1 into it */
    const float *rgb;
    const float *wall_normals;  /* smooth: the wall's normals at the end ring, side by side; NULL otherwise */
} cap_frame;

/* The frame of the cap on ring `end` (0 or m - 1) of a path of m rings. */
static cap_frame frame_of(const tube_builder *b, const tg_ring *rings, size_t m, int last)
{
    const tg_ring *r = &rings[last ? m - 1 : 0], *inner = &rings[last ? m - 2 : 1];
    dvec3 away = dv_sub(r->centre, inner->centre), out = r->plane_normal;
    if (dv_dot(out, away) < 0) out = dv_scale(out, -1.0);
    /* The wall's face (a, b, c) has a = ring(k), b = ring(k + 1), c = the
     * next ring's (k + 1); its a-to-c cross a-to-b is about along x (u x v)
     * with along the way the path runs, and points out of the tube when
     * that is negative. */
    dvec3 forward = last ? away : dv_scale(away, -1.0);
    double ru = sqrt(dv_dot(r->u, r->u)), rv = sqrt(dv_dot(r->v, r->v));
    cap_frame f = {
        .ring = r,
        .out = out,
        .depth = b->opt->caps == TG_CAPS_ROUND ? (ru < rv ? ru : rv) : 0.0,
        .last = last,
        .seed_side = dv_dot(forward, dv_cross(r->u, r->v)) < 0 ? 1.0 : -1.0,
        .rgb = last && !b->opt->ring_colors ? inner->rgb : r->rgb,
        .wall_normals = NULL,
    };
    return f;
}

/* The smooth normal of the dome at side k of ring j (cos and sin of its
 * angle above the rim): the ellipsoid's gradient. */
static dvec3 dome_normal(const tube_builder *b, const cap_frame *f, double c, double s, int k)
{
    const tg_ring *r = f->ring;
    double uu = dv_dot(r->u, r->u), vv = dv_dot(r->v, r->v);
    dvec3 g = dv_add(dv_scale(r->u, c * b->cosines[k] / uu), dv_scale(r->v, c * b->sines[k] / vv));
    if (f->depth > 0) g = dv_add(g, dv_scale(f->out, s / f->depth));
    return dv_normalize(g);
}

/* The normal at side k of cap ring j, whose angle has cosine c and sine s. */
static dvec3 cap_normal(const tube_builder *b, const cap_frame *f, int j, double c, double s, int k)
{
    int seed = b->opt->normals == TG_NORMALS_SEED;
    if (f->depth == 0) return seed ? dv_scale(f->out, f->seed_side) : f->out;
    if (j == 0 && f->wall_normals) {
        const float *n = f->wall_normals + 3 * (size_t)k;
        return dv(n[0], n[1], n[2]);
    }
    dvec3 n = dome_normal(b, f, c, s, k);
    return seed ? dv_scale(n, f->seed_side) : n;
}

/* The cap's rings and its apex, from the builder's next vertex on. */
static void cap_vertices(tube_builder *b, const cap_frame *f, int rings)
{
    const tg_ring *r = f->ring;
    for (int j = 0; j < rings; j++) {
        double degrees = 90.0 * j / rings, c = tg_cos_deg(degrees), s = tg_sin_deg(degrees);
        dvec3 lift = dv_scale(f->out, s * f->depth);
        for (int k = 0; k < b->n; k++) {
            dvec3 p = j == 0 ? ring_vertex(b, r, k) : dv_add(ring_point(r, c * b->cosines[k], c * b->sines[k]), lift);
            emit_vertex(b, p, cap_normal(b, f, j, c, s, k), f->rgb);
        }
    }
    dvec3 apex = f->depth > 0 ? dv_add(r->centre, dv_scale(f->out, f->depth)) : r->centre;
    dvec3 n = b->opt->normals == TG_NORMALS_SEED ? dv_scale(f->out, f->seed_side) : f->out;
    emit_vertex(b, apex, n, f->rgb);
}

/* Triangle (a, bb, c), or (a, c, bb) for the first ring's cap. */
static void cap_triangle(tube_builder *b, int reversed, size_t a, size_t bb, size_t c)
{
    uint32_t *idx = b->t->indices + 3 * b->tri++;
    idx[0] = (uint32_t)a, idx[1] = (uint32_t)(reversed ? c : bb), idx[2] = (uint32_t)(reversed ? bb : c);
}

/* The strips between the cap's rings from vertex v0 on, as the wall's
 * quads (a, b, c), (a, c, d), then the fan from its last ring to the apex. */
static void cap_triangles(tube_builder *b, int reversed, size_t v0, int rings)
{
    size_t n = (size_t)b->n;
    for (size_t j = 0; j + 1 < (size_t)rings; j++)
        for (size_t k = 0; k < n; k++) {
            size_t k1 = (k + 1) % n, a = v0 + j * n + k, bb = v0 + j * n + k1;
            cap_triangle(b, reversed, a, bb, bb + n);
            cap_triangle(b, reversed, a, bb + n, a + n);
        }
    size_t last = v0 + (size_t)(rings - 1) * n, apex = v0 + (size_t)rings * n;
    for (size_t k = 0; k < n; k++) cap_triangle(b, reversed, last + k, last + (k + 1) % n, apex);
}

/* The wall's normals at the first or last ring of a path whose wall starts
 * at vertex `wall` (smooth normals: shared ring vertices, or two rings of
 * vertices a segment); NULL with the thesis's normals. */
static const float *wall_ring_normals(const tube_builder *b, size_t wall, size_t m, int last)
{
    size_t n = (size_t)b->n;
    if (b->opt->normals != TG_NORMALS_SMOOTH) return NULL;
    size_t first = !last ? wall : (tg_shared_vertices(b->opt) ? wall + (m - 1) * n : wall + (m - 2) * 2 * n + n);
    return b->t->normals + 3 * first;
}

/* The cap on one end of a path, and its chunk; wall_chunk holds that end's ring. */
static void build_cap(tube_builder *b, const tg_ring *rings, size_t m, size_t wall, int last, size_t wall_chunk)
{
    tg_tube *t = b->t;
    cap_frame f = frame_of(b, rings, m, last);
    f.wall_normals = wall_ring_normals(b, wall, m, last);
    int cap_rings = tg_cap_rings(b->opt->caps, b->n);
    size_t v0 = b->v, t0 = b->tri;
    cap_vertices(b, &f, cap_rings);
    cap_triangles(b, !last, v0, cap_rings);
    tg_chunk *c = tg_chunk_add(t, v0, b->v, t0, b->tri);
    c->cap = last ? 2 : 1;
    c->cap_rings = cap_rings;
    c->cap_wall = wall_chunk;
    c->winding = t->chunks[wall_chunk].winding;  /* wound as its wall's quads */
    double ru = sqrt(dv_dot(f.ring->u, f.ring->u)), rv = sqrt(dv_dot(f.ring->v, f.ring->v));
    c->tube_radius = (float)(ru > rv ? ru : rv);
    c->axis = tg_v3((float)f.out.x, (float)f.out.y, (float)f.out.z);
    t->chunks[wall_chunk].capped |= last ? 2 : 1;
}

void tg_caps_build(tube_builder *b, const tg_ring_list *rings, const cap_ends *ends)
{
    tg_tube *t = b->t;
    size_t wall_chunks = t->chunk_count, chunk = 0;
    for (size_t p = 0; p < rings->path_total; p++) {
        size_t m = rings->path_count[p];
        if (m < 2 || chunk >= wall_chunks) continue;  /* no wall, no chunk */
        size_t first = chunk;
        while (chunk + 1 < wall_chunks && !t->chunks[chunk].last_of_path) chunk++;
        size_t last = chunk++;
        const tg_ring *path = rings->rings + rings->path_first[p];
        size_t wall = t->indices[3 * t->path_triangles[p]];  /* the path's first wall vertex */
        if (ends->flags[p] & 1) build_cap(b, path, m, wall, 0, first);
        if (ends->flags[p] & 2) build_cap(b, path, m, wall, 1, last);
    }
    t->cap_triangles = b->tri - t->wall_triangles;
}
