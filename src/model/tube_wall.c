/* The tube's wall, from rings to triangles (thesis 4.7.2).
 *
 * Between rings n and n+1, side k is the quad a = ring_n(k), b = ring_n(k+1),
 * c = ring_n+1(k+1), d = ring_n+1(k), split as the thesis's GL_POLYGON fan
 * into triangles (a, b, c) and (a, c, d): one consistent winding.
 *
 * Normals, two ways:
 *  - seed (thesis 4.7.4, program-facts.md): face normal (a - c) x (a - b),
 *    and each quad sends one normal for its four vertices, the normalised
 *    sum of the face normals of quads k-1 and k of this segment and the
 *    NEXT one. For data running like the sample models it points INTO
 *    the tube; reversed data flips it (the thesis's dark gullet). The last
 *    segment of a path has no next one (see seed_normals_of_segment).
 *  - smooth: per ring vertex, along-the-tube x around-the-ring, turned to
 *    point away from the ring centre whatever the order of the rows.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

/* Outward smooth normal at side k of a ring, given the ring's point there
 * and its neighbours' (lo, hi: the previous and next ring, or this one at a
 * path's end): along the tube (central difference) cross around the ring.
 * Where the seed geometry's overshoot makes the neighbouring rings meet,
 * fall back to one side's difference, and at a crease to the direction from
 * the centre. */
static dvec3 smooth_normal_at(const tube_builder *b, const tg_ring *r, int k, dvec3 lo, dvec3 here, dvec3 hi)
{
    dvec3 out = dv_sub(here, r->centre);
    dvec3 around = dv_add(dv_scale(r->u, -b->sines[k]), dv_scale(r->v, b->cosines[k]));
    dvec3 along[3] = {dv_sub(hi, lo), dv_sub(hi, here), dv_sub(here, lo)};
    for (int j = 0; j < 3; j++) {
        dvec3 n = dv_cross(along[j], around);
        double len2 = dv_dot(n, n), scale = dv_dot(along[j], along[j]) * dv_dot(around, around);
        if (len2 > 1e-18 * scale && len2 > 0) {
            n = dv_normalize(n);
            if (dv_dot(n, out) < 0) n = dv_scale(n, -1);
            /* A normal along the wall means a crease where rings meet. */
            if (dv_dot(n, out) > 1e-3 * sqrt(dv_dot(out, out))) return n;
        }
    }
    return dv_normalize(out);
}

/* The usual case of smooth_normal_at for a whole ring: the central
 * difference's normal, with the same operations in the same order, in a
 * loop without calls so that the processor overlaps the vertices' square
 * roots and divisions. ok[k] is 0 where smooth_normal_at's fallbacks are
 * needed (the caller then asks it). */
static void central_normals(const tube_builder *b, const tg_ring *r, const dvec3 *lo, const dvec3 *here, const dvec3 *hi,
                            dvec3 *normal, unsigned char *ok)
{
    for (int k = 0; k < b->n; k++) {
        dvec3 out = dv_sub(here[k], r->centre);
        dvec3 around = dv_add(dv_scale(r->u, -b->sines[k]), dv_scale(r->v, b->cosines[k]));
        dvec3 along = dv_sub(hi[k], lo[k]);
        dvec3 n = dv_cross(along, around);
        double len2 = dv_dot(n, n), scale = dv_dot(along, along) * dv_dot(around, around);
        int usable = len2 > 1e-18 * scale && len2 > 0;
        double len = sqrt(len2);
        n = dv_scale(n, usable ? 1.0 / len : 0.0);
        if (dv_dot(n, out) < 0) n = dv_scale(n, -1);
        normal[k] = n;
        ok[k] = (unsigned char)(usable && dv_dot(n, out) > 1e-3 * sqrt(dv_dot(out, out)));
    }
}

static dvec3 smooth_normal(const tube_builder *b, const tg_ring *rings, size_t m, size_t i, int k)
{
    size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < m ? i + 1 : i;
    return smooth_normal_at(b, &rings[i], k, ring_vertex(b, &rings[lo], k), ring_vertex(b, &rings[i], k),
                            ring_vertex(b, &rings[hi], k));
}

static void ring_points(const tube_builder *b, const tg_ring *r, dvec3 *out)
{
    for (int k = 0; k < b->n; k++) out[k] = ring_point(r, b->cosines[k], b->sines[k]);
}

/* The largest squared distance between neighbouring points of a ring of n
 * (float triples), in float: each difference, square and sum is rounded
 * once, a few parts in ten million, which the caller's margin covers. */
static float ring_step2(const float *p, size_t n)
{
    float most = 0;
    for (size_t k = 0, j = n - 1; k < n; j = k++) {
        float x = p[3 * k] - p[3 * j], y = p[3 * k + 1] - p[3 * j + 1], z = p[3 * k + 2] - p[3 * j + 2];
        float d2 = x * x + y * y + z * z;
        most = d2 > most ? d2 : most;
    }
    return most;
}

/* What the chunks (tube_chunk_bounds.c) and the mesh's box need of a ring
 * of shared vertices, taken from its stored floats as soon as they are
 * written, while they are in the cache (found in passes over the finished
 * arrays, they made the build 5-10% slower): its box, ring_step2 of its
 * positions and of its normals, and its entries in the coarse copies. The
 * same floats in the same order give the same numbers, and minima and
 * maxima are exact in any grouping. */
static void note_ring(tg_tube *t, ring_stats *out, size_t v0, size_t n)
{
    out->box = tg_vertex_box(t, v0, v0 + n);
    out->step2 = ring_step2(t->positions + 3 * v0, n);
    out->turn2 = ring_step2(t->normals + 3 * v0, n);
    for (int c = 0; c < 2; c++) {  /* tg_tube.coarse_*: every step-th vertex, v0 being a multiple of step */
        size_t step = (size_t)t->coarse_step[c];
        if (!t->coarse_positions[c]) continue;
        for (size_t k = 0; k < n; k += step) {
            memcpy(t->coarse_positions[c] + 3 * ((v0 + k) / step), t->positions + 3 * (v0 + k), 3 * sizeof(float));
            memcpy(t->coarse_normals[c] + 3 * ((v0 + k) / step), t->normals + 3 * (v0 + k), 3 * sizeof(float));
        }
    }
}

/* Smooth normals, ring colours: one shared vertex per ring side. Ring i's
 * vertices and the quads to ring i+1 depend only on rings i-1, i and i+1,
 * so blocks of rings are built as separate tasks (on the caller's executor,
 * if it has one), each with its own three rings of points: the same numbers
 * in the same places for any number of threads. */
#define RING_BLOCK 32
typedef struct {
    const tube_builder *b;
    const tg_ring *rings;
    size_t m, v_base, t_base;
    int *task_failed;  /* a task that could not get memory sets its own flag, read after all are done */
} shared_job;

/* Rings [first, end) of a job, with room for four rings of points (buf)
 * and n flags (ok). */
static void build_rings(const shared_job *job, size_t first, size_t end, dvec3 *buf, unsigned char *ok)
{
    const tube_builder *b = job->b;
    size_t n = (size_t)b->n;
    dvec3 *lo = buf, *here = buf + n, *hi = buf + 2 * n, *normal = buf + 3 * n;
    if (first > 0) ring_points(b, &job->rings[first - 1], lo);
    ring_points(b, &job->rings[first], here);
    for (size_t i = first; i < end; i++) {
        if (i + 1 < job->m) ring_points(b, &job->rings[i + 1], hi);
        const dvec3 *prev = i > 0 ? lo : here, *next = i + 1 < job->m ? hi : here;
        central_normals(b, &job->rings[i], prev, here, next, normal, ok);
        for (int k = 0; k < b->n; k++) {
            if (!ok[k]) normal[k] = smooth_normal_at(b, &job->rings[i], k, prev[k], here[k], next[k]);
            store_vertex(b->t, job->v_base + i * n + (size_t)k, here[k], normal[k], job->rings[i].rgb);
        }
        note_ring(b->t, &b->ring_stats[job->v_base / n + i], job->v_base + i * n, n);
        if (i + 1 < job->m)
            for (size_t k = 0; k < n; k++) {
                size_t k1 = (k + 1) % n, a = job->v_base + i * n + k, bb = job->v_base + i * n + k1;
                store_quad(b->t, job->t_base + 2 * (i * n + k), a, bb, bb + n, a + n);
            }
        dvec3 *t = lo;
        lo = here, here = hi, hi = t;
    }
}

static void build_ring_block(void *data, size_t task)
{
    const shared_job *job = data;
    size_t n = (size_t)job->b->n, first = task * RING_BLOCK, end = first + RING_BLOCK < job->m ? first + RING_BLOCK : job->m;
    dvec3 *buf = malloc(4 * n * sizeof *buf);
    unsigned char *ok = malloc(n);
    if (buf && ok) build_rings(job, first, end, buf, ok);
    else job->task_failed[task] = 1;
    free(buf);
    free(ok);
}

static int build_shared(tube_builder *b, const tg_ring *rings, size_t m)
{
    size_t tasks = (m + RING_BLOCK - 1) / RING_BLOCK;
    int *failed = calloc(tasks ? tasks : 1, sizeof *failed);
    if (!failed) return -1;
    shared_job job = {.b = b, .rings = rings, .m = m, .v_base = b->v, .t_base = b->tri, .task_failed = failed};
    tg_executor_run(&b->opt->executor, tasks, build_ring_block, &job);
    int rc = 0;
    for (size_t i = 0; i < tasks; i++) rc |= failed[i];
    free(failed);
    b->v += m * (size_t)b->n;
    b->tri += (m ? m - 1 : 0) * 2 * (size_t)b->n;
    return rc ? -1 : 0;
}

static void seed_face_normals(const tube_builder *b, const tg_ring *r0, const tg_ring *r1, dvec3 *face)
{
    for (int k = 0; k < b->n; k++) {
        dvec3 a = ring_vertex(b, r0, k), bb = ring_vertex(b, r0, k + 1), c = ring_vertex(b, r1, k + 1);
        face[k] = dv_normalize(dv_cross(dv_sub(a, c), dv_sub(a, bb)));
    }
}

/* The normal the thesis sends with quad k of the current segment: the
 * face normals of quads k-1 and k of this segment and the next, summed. */
static dvec3 seed_quad_normal(const tube_builder *b, int k)
{
    int prev = (k + b->n - 1) % b->n;
    dvec3 s = dv_add(dv_add(b->face_cur[prev], b->face_cur[k]), dv_add(b->face_next[prev], b->face_next[k]));
    return dv_normalize(s);
}

/* b->face_cur and b->face_next for segment i (rings i, i+1) of a path of m
 * rings; 0 if it has a next segment. After the last segment the thesis's
 * reading loop runs once more at the end of the file and pairs the last
 * row with itself, a segment of no area whose face normals are 0/0 = NaN;
 * so the last segment's normals are NaN, which Mesa lights with the
 * ambient term only (program-facts.md). Then -1: the caller stores a zero
 * normal, which GL's lighting equation (and ours) also lights with the
 * ambient term alone, and no NaN enters the mesh. */
static int seed_normals_of_segment(tube_builder *b, const tg_ring *rings, size_t m, size_t i, int first)
{
    if (first) seed_face_normals(b, &rings[i], &rings[i + 1], b->face_cur);
    if (i + 2 >= m) return -1;
    seed_face_normals(b, &rings[i + 1], &rings[i + 2], b->face_next);
    return 0;
}

static void next_seed_segment(tube_builder *b)
{
    dvec3 *swap = b->face_cur;
    b->face_cur = b->face_next;
    b->face_next = swap;
}

/* Seed normals or segment colours: each segment has its own vertices. */
static void build_segment(tube_builder *b, const tg_ring *rings, size_t m, size_t i, int first)
{
    const tg_ring *r0 = &rings[i], *r1 = &rings[i + 1];
    const float *c0 = r0->rgb, *c1 = b->opt->ring_colors ? r1->rgb : r0->rgb;
    if (b->opt->normals == TG_NORMALS_SEED) {
        int defined = seed_normals_of_segment(b, rings, m, i, first) == 0;
        for (int k = 0; k < b->n; k++) {
            dvec3 n = defined ? seed_quad_normal(b, k) : dv(0, 0, 0);
            size_t a = emit_vertex(b, ring_vertex(b, r0, k), n, c0);
            size_t bb = emit_vertex(b, ring_vertex(b, r0, k + 1), n, c0);
            size_t c = emit_vertex(b, ring_vertex(b, r1, k + 1), n, c1);
            size_t d = emit_vertex(b, ring_vertex(b, r1, k), n, c1);
            emit_quad(b, a, bb, c, d);
        }
        next_seed_segment(b);
        return;
    }
    size_t base = b->v;
    for (int k = 0; k < b->n; k++) emit_vertex(b, ring_vertex(b, r0, k), smooth_normal(b, rings, m, i, k), c0);
    for (int k = 0; k < b->n; k++) emit_vertex(b, ring_vertex(b, r1, k), smooth_normal(b, rings, m, i + 1, k), c1);
    for (int k = 0; k < b->n; k++) {
        size_t k1 = (size_t)(k + 1) % (size_t)b->n;
        emit_quad(b, base + k, base + k1, base + b->n + k1, base + b->n + k);
    }
}

/* A path's wall: shared ring vertices, or vertices of each segment. */
int tg_wall_build(tube_builder *b, const tg_ring *rings, size_t m)
{
    if (tg_shared_vertices(b->opt)) return build_shared(b, rings, m);
    for (size_t i = 0; i + 1 < m; i++) build_segment(b, rings, m, i, i == 0);
    return 0;
}
