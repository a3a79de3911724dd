/* Reference marks (thesis 5.3.3): small white patches just inside the
 * wall so that movement along a smooth tube can be seen. With seed normals
 * they are the thesis program's own (build_seed_marks); otherwise one
 * patch from 184 to 185 degrees on every second segment. They follow the
 * wall in the mesh, with vertices of their own.
 */
#include <math.h>

#include "tube_builder.h"

#define MARK_FROM 184.0
#define MARK_TO 185.0
/* The thesis's own marks (build_seed_marks). */
#define SEED_MARK_FIRST 181
#define SEED_MARK_LAST 184
#define SEED_MARK_SCALE 0.99

/* The white patch on segment i, at 0.99 of the wall's inner radius (the
 * wall between ring vertices is at cos(180/n) of the ring radius). */
static void build_mark(tube_builder *b, const tg_ring *r0, const tg_ring *r1)
{
    static const float white[3] = {1, 1, 1};
    double f = 0.99 * tg_cos_deg(180.0 / b->n);
    double c0 = f * tg_cos_deg(MARK_FROM), s0 = f * tg_sin_deg(MARK_FROM);
    double c1 = f * tg_cos_deg(MARK_TO), s1 = f * tg_sin_deg(MARK_TO);
    dvec3 mid = dv_add(dv_scale(r0->u, tg_cos_deg((MARK_FROM + MARK_TO) / 2)),
                       dv_scale(r0->v, tg_sin_deg((MARK_FROM + MARK_TO) / 2)));
    dvec3 n = dv_normalize(mid);
    size_t a = emit_vertex(b, ring_point(r0, c0, s0), n, white);
    size_t bb = emit_vertex(b, ring_point(r0, c1, s1), n, white);
    size_t c = emit_vertex(b, ring_point(r1, c1, s1), n, white);
    size_t d = emit_vertex(b, ring_point(r1, c0, s0), n, white);
    emit_quad(b, a, bb, c, d);
}

/* The thesis program's marks (program-facts.md, "Reference marks"), as it
 * draws them. Its myblock computes, for wall quads i = 181..184 of every
 * segment, a 1-degree patch at 0.99 of the radius, and on every even
 * segment (1-based) draws the patch after each wall quad i with that
 * quad's normal:
 *  - i = 181..184: the four patches of this segment (181 to 185 degrees);
 *  - i = 0..180: the patch variables still hold the previous (odd)
 *    segment's last one, i = 184, drawn first with wall quad 0's normal
 *    (its later copies fail the depth test GL_LESS);
 *  - i = 185..359: copies of the i = 184 patch, which fail it too.
 * A patch's vertices are a, (d.x, b.y, b.z), c, d (a typo in the second)
 * with d on the next ring but at this ring's angle; the segment after the
 * last (its normals undefined) is the last row paired with itself. Marks
 * follow the wall, whose triangles are [0, wall_triangles). */

/* Patch i (degrees, i to i + 1) of segment s of a path of m rings. */
static void seed_patch(const tg_ring *rings, size_t m, size_t s, int i, dvec3 q[4])
{
    const tg_ring *r0 = &rings[s], *r1 = &rings[s + 1 < m ? s + 1 : s];
    double f = SEED_MARK_SCALE, c0 = f * tg_cos_deg(i), s0 = f * tg_sin_deg(i);
    double c1 = f * tg_cos_deg(i + 1), s1 = f * tg_sin_deg(i + 1);
    dvec3 a = ring_point(r0, c0, s0), b = ring_point(r0, c1, s1), c = ring_point(r1, c1, s1);
    /* d: ring n+1's radii along ring n's axes (its angle). */
    double ru0 = sqrt(dv_dot(r0->u, r0->u)), rv0 = sqrt(dv_dot(r0->v, r0->v));
    double ku = ru0 > 0 ? sqrt(dv_dot(r1->u, r1->u)) / ru0 : 0, kv = rv0 > 0 ? sqrt(dv_dot(r1->v, r1->v)) / rv0 : 0;
    dvec3 d = dv_add(r1->centre, dv_add(dv_scale(r0->u, ku * c0), dv_scale(r0->v, kv * s0)));
    q[0] = a, q[1] = dv(d.x, b.y, b.z), q[2] = c, q[3] = d;
}

/* The normal the wall already holds for the quad at angle `degrees` of
 * segment s of a path whose wall starts at vertex `wall` (seed normals:
 * four vertices a quad, one normal for all four); zero after the last row,
 * where there is no wall (and the last segment's are zero already). */
static dvec3 seed_wall_normal(const tube_builder *b, size_t wall, size_t m, size_t s, int degrees)
{
    if (s + 1 >= m) return dv(0, 0, 0);
    size_t k = (size_t)((long)degrees * b->n / 360 % b->n);
    const float *n = b->t->normals + 3 * (wall + 4 * (s * (size_t)b->n + k));
    return dv(n[0], n[1], n[2]);
}

static void emit_patch(tube_builder *b, const dvec3 q[4], dvec3 n)
{
    static const float white[3] = {1, 1, 1};
    size_t v[4];
    for (int k = 0; k < 4; k++) v[k] = emit_vertex(b, q[k], n, white);
    /* GL_QUADS: Mesa splits each quad as (v0, v1, v3), (v1, v2, v3), the
     * split of GL's last provoking vertex; the typo makes the patch
     * non-planar, so the split shows (0.03 mean difference otherwise). */
    emit_quad(b, v[1], v[2], v[3], v[0]);
}

static void build_seed_marks(tube_builder *b, const tg_ring *rings, size_t m, size_t wall)
{
    dvec3 q[4];
    for (size_t s = 1; s < m; s += 2) {  /* 0-based odd: the thesis's even segments */
        seed_patch(rings, m, s - 1, SEED_MARK_LAST, q);
        emit_patch(b, q, seed_wall_normal(b, wall, m, s, 0));
        for (int i = SEED_MARK_FIRST; i <= SEED_MARK_LAST; i++) {
            seed_patch(rings, m, s, i, q);
            emit_patch(b, q, seed_wall_normal(b, wall, m, s, i));
        }
    }
}

/* A path's marks: the thesis program's with seed normals, otherwise one
 * patch on every second segment. `wall`: the path's first wall vertex. */
void tg_marks_build(tube_builder *b, const tg_ring *rings, size_t m, size_t wall)
{
    if (b->opt->normals == TG_NORMALS_SEED) {
        build_seed_marks(b, rings, m, wall);
        return;
    }
    for (size_t i = 1; i + 1 < m; i += 2) build_mark(b, &rings[i], &rings[i + 1]);
}
