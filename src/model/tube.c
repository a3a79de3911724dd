/* From rings to a triangle mesh: the hollow tube (thesis 4.7.2).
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
 *
 * Reference marks (thesis 5.3.3): small white patches just inside the wall
 * so that movement along a smooth tube can be seen. With seed normals they
 * are the thesis program's own (build_seed_marks); otherwise one patch from
 * 184 to 185 degrees on every second segment.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "precision.h"
#include "rings.h"

#define MARK_FROM 184.0
#define MARK_TO 185.0
/* The thesis's own marks (build_seed_marks). */
#define SEED_MARK_FIRST 181
#define SEED_MARK_LAST 184
#define SEED_MARK_SCALE 0.99
#define SEED_PATCHES 5  /* quads a marked segment draws: four of its own, one left over */

tg_tube_options tg_tube_defaults(const tg_centreline *c)
{
    tg_tube_options o;
    o.geometry = c->has_angle ? TG_GEOMETRY_SEED : TG_GEOMETRY_AUTO;
    o.normals = TG_NORMALS_SMOOTH;
    o.sides = 360;
    o.ring_colors = 1;
    o.marks = 1;
    o.sharp_bend = 120.0;
    o.executor = (tg_executor){NULL, NULL, 1};
    o.allocator = (tg_allocator){0};
    o.check = NULL;
    o.check_self = NULL;
    return o;
}

typedef struct builder {
    const tg_tube_options *opt;
    int n;                    /* sides */
    double *cosines, *sines;  /* at 360 k / n degrees */
    tg_tube *t;
    size_t v, tri;            /* next vertex, next triangle */
    dvec3 *face_cur, *face_next;  /* seed face normals of this segment and the next */
    struct ring_stats *ring_stats;  /* shared ring vertices: one per ring (note_ring), else NULL */
} builder;

static dvec3 ring_point(const tg_ring *r, double c, double s)
{
    return dv_add(r->centre, dv_add(dv_scale(r->u, c), dv_scale(r->v, s)));
}

static dvec3 ring_vertex(const builder *b, const tg_ring *r, int k)
{
    k %= b->n;
    return ring_point(r, b->cosines[k], b->sines[k]);
}

static void store_vertex(tg_tube *t, size_t i, dvec3 p, dvec3 n, const float rgb[3])
{
    t->positions[3 * i] = (float)p.x, t->positions[3 * i + 1] = (float)p.y, t->positions[3 * i + 2] = (float)p.z;
    t->normals[3 * i] = (float)n.x, t->normals[3 * i + 1] = (float)n.y, t->normals[3 * i + 2] = (float)n.z;
    t->colors[4 * i] = rgb[0], t->colors[4 * i + 1] = rgb[1], t->colors[4 * i + 2] = rgb[2];
    t->colors[4 * i + 3] = 1.0f;
}

static void store_quad(tg_tube *t, size_t tri, size_t a, size_t bb, size_t c, size_t d)
{
    uint32_t *idx = t->indices + 3 * tri;
    idx[0] = (uint32_t)a, idx[1] = (uint32_t)bb, idx[2] = (uint32_t)c;
    idx[3] = (uint32_t)a, idx[4] = (uint32_t)c, idx[5] = (uint32_t)d;
}

/* The same, at the builder's next vertex and triangle (the layouts built in order). */
static size_t emit_vertex(builder *b, dvec3 p, dvec3 n, const float rgb[3])
{
    size_t i = b->v++;
    store_vertex(b->t, i, p, n, rgb);
    return i;
}

static void emit_quad(builder *b, size_t a, size_t bb, size_t c, size_t d)
{
    store_quad(b->t, b->tri, a, bb, c, d);
    b->tri += 2;
}

/* Outward smooth normal at side k of a ring, given the ring's point there
 * and its neighbours' (lo, hi: the previous and next ring, or this one at a
 * path's end): along the tube (central difference) cross around the ring.
 * Where the seed geometry's overshoot makes the neighbouring rings meet,
 * fall back to one side's difference, and at a crease to the direction from
 * the centre. */
static dvec3 smooth_normal_at(const builder *b, const tg_ring *r, int k, dvec3 lo, dvec3 here, dvec3 hi)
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
static void central_normals(const builder *b, const tg_ring *r, const dvec3 *lo, const dvec3 *here, const dvec3 *hi,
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

static dvec3 smooth_normal(const builder *b, const tg_ring *rings, size_t m, size_t i, int k)
{
    size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < m ? i + 1 : i;
    return smooth_normal_at(b, &rings[i], k, ring_vertex(b, &rings[lo], k), ring_vertex(b, &rings[i], k),
                            ring_vertex(b, &rings[hi], k));
}

static void ring_points(const builder *b, const tg_ring *r, dvec3 *out)
{
    for (int k = 0; k < b->n; k++) out[k] = ring_point(r, b->cosines[k], b->sines[k]);
}

/* What finish_chunk and the mesh's box need of a ring of shared vertices,
 * taken from its stored floats as soon as they are written, while they are
 * in the cache (found in passes over the finished arrays, they made the
 * build 5-10% slower): its box, ring_step2 of its positions and of its
 * normals, and its entries in the coarse copies. The same floats in the
 * same order give the same numbers, and minima and maxima are exact in any
 * grouping. */
typedef struct ring_stats { tg_bounds box; float step2, turn2; } ring_stats;

static tg_bounds box_of(const tg_tube *t, size_t v0, size_t v1);
static float ring_step2(const float *p, size_t n);

static void note_ring(tg_tube *t, ring_stats *out, size_t v0, size_t n)
{
    out->box = box_of(t, v0, v0 + n);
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
    const builder *b;
    const tg_ring *rings;
    size_t m, v_base, t_base;
    int *task_failed;  /* a task that could not get memory sets its own flag, read after all are done */
} shared_job;

static void build_ring_block(void *data, size_t task)
{
    const shared_job *job = data;
    const builder *b = job->b;
    size_t n = (size_t)b->n, first = task * RING_BLOCK, end = first + RING_BLOCK < job->m ? first + RING_BLOCK : job->m;
    dvec3 *buf = malloc(4 * n * sizeof *buf);
    unsigned char *ok = malloc(n);
    if (!buf || !ok) {
        free(buf);
        free(ok);
        job->task_failed[task] = 1;
        return;
    }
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
    free(buf);
    free(ok);
}

static int build_shared(builder *b, const tg_ring *rings, size_t m)
{
    size_t tasks = (m + RING_BLOCK - 1) / RING_BLOCK;
    int *failed = calloc(tasks ? tasks : 1, sizeof *failed);
    if (!failed) return -1;
    shared_job job = {b, rings, m, b->v, b->tri, failed};
    tg_executor_run(&b->opt->executor, tasks, build_ring_block, &job);
    int rc = 0;
    for (size_t i = 0; i < tasks; i++) rc |= failed[i];
    free(failed);
    b->v += m * (size_t)b->n;
    b->tri += (m ? m - 1 : 0) * 2 * (size_t)b->n;
    return rc ? -1 : 0;
}

static void seed_face_normals(const builder *b, const tg_ring *r0, const tg_ring *r1, dvec3 *face)
{
    for (int k = 0; k < b->n; k++) {
        dvec3 a = ring_vertex(b, r0, k), bb = ring_vertex(b, r0, k + 1), c = ring_vertex(b, r1, k + 1);
        face[k] = dv_normalize(dv_cross(dv_sub(a, c), dv_sub(a, bb)));
    }
}

/* The normal the thesis sends with quad k of the current segment: the
 * face normals of quads k-1 and k of this segment and the next, summed. */
static dvec3 seed_quad_normal(const builder *b, int k)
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
static int seed_normals_of_segment(builder *b, const tg_ring *rings, size_t m, size_t i, int first)
{
    if (first) seed_face_normals(b, &rings[i], &rings[i + 1], b->face_cur);
    if (i + 2 >= m) return -1;
    seed_face_normals(b, &rings[i + 1], &rings[i + 2], b->face_next);
    return 0;
}

static void next_seed_segment(builder *b)
{
    dvec3 *swap = b->face_cur;
    b->face_cur = b->face_next;
    b->face_next = swap;
}

/* Seed normals or segment colours: each segment has its own vertices. */
static void build_segment(builder *b, const tg_ring *rings, size_t m, size_t i, int first)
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

/* The white patch on segment i, at 0.99 of the wall's inner radius (the
 * wall between ring vertices is at cos(180/n) of the ring radius). */
static void build_mark(builder *b, const tg_ring *r0, const tg_ring *r1)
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

static int shared_vertices(const tg_tube_options *o) { return o->normals == TG_NORMALS_SMOOTH && o->ring_colors; }

typedef struct { size_t vertices, triangles, marks, chunks; } mesh_size;

static mesh_size size_for(const tg_ring_list *rings, const tg_tube_options *o)
{
    mesh_size s = {0, 0, 0, 0};
    size_t n = (size_t)o->sides;
    for (size_t p = 0; p < rings->path_total; p++) {
        size_t m = rings->path_count[p], segments = m - 1;
        s.chunks += (segments + TG_CHUNK_SEGMENTS - 1) / TG_CHUNK_SEGMENTS;
        s.vertices += shared_vertices(o) ? m * n : segments * n * (o->normals == TG_NORMALS_SEED ? 4 : 2);
        s.triangles += segments * n * 2;
        if (o->marks) s.marks += o->normals == TG_NORMALS_SEED ? SEED_PATCHES * (m / 2) : segments / 2;
    }
    s.vertices += 4 * s.marks;
    s.triangles += 2 * s.marks;
    return s;
}

static int make_rings(const tg_centreline *c, const tg_tube_options *o, tg_ring_list *rings)
{
    return o->geometry == TG_GEOMETRY_SEED ? tg_rings_seed(c, rings) : tg_rings_auto(c, o->sharp_bend, rings);
}

/* Each path's ring count (in path_count, path_total and count; the rest
 * left empty), as make_rings would make them. */
static int count_rings(const tg_centreline *c, const tg_tube_options *o, tg_ring_list *counts)
{
    memset(counts, 0, sizeof *counts);
    counts->path_count = malloc((c->path_count ? c->path_count : 1) * sizeof *counts->path_count);
    if (!counts->path_count) return -1;
    counts->path_total = c->path_count;
    if (o->geometry == TG_GEOMETRY_AUTO) {
        counts->count = tg_rings_auto_count(c, o->sharp_bend, counts->path_count);
        return 0;
    }
    for (size_t p = 0; p < c->path_count; p++) counts->path_count[p] = c->paths[p].count, counts->count += c->paths[p].count;
    return 0;
}

size_t tg_tube_triangle_count(const tg_centreline *c, const tg_tube_options *o)
{
    tg_ring_list rings;
    if (make_rings(c, o, &rings) != 0) return 0;
    mesh_size s = size_for(&rings, o);
    tg_rings_free(&rings);
    return s.triangles;
}

/* The bounding box of vertices [v0, v1) (v0 < v1). */
static tg_bounds box_of(const tg_tube *t, size_t v0, size_t v1)
{
    const float *p = t->positions + 3 * v0;
    tg_bounds b = {tg_v3(p[0], p[1], p[2]), tg_v3(p[0], p[1], p[2])};
    for (size_t i = v0 + 1; i < v1; i++) {
        p = t->positions + 3 * i;
        b.min = tg_v3(p[0] < b.min.x ? p[0] : b.min.x, p[1] < b.min.y ? p[1] : b.min.y, p[2] < b.min.z ? p[2] : b.min.z);
        b.max = tg_v3(p[0] > b.max.x ? p[0] : b.max.x, p[1] > b.max.y ? p[1] : b.max.y, p[2] > b.max.z ? p[2] : b.max.z);
    }
    return b;
}

static tg_bounds box_union(tg_bounds a, tg_bounds b)
{
    a.min = tg_v3(b.min.x < a.min.x ? b.min.x : a.min.x, b.min.y < a.min.y ? b.min.y : a.min.y,
                  b.min.z < a.min.z ? b.min.z : a.min.z);
    a.max = tg_v3(b.max.x > a.max.x ? b.max.x : a.max.x, b.max.y > a.max.y ? b.max.y : a.max.y,
                  b.max.z > a.max.z ? b.max.z : a.max.z);
    return a;
}

/* The whole mesh's box from boxes of blocks of vertices: minima and maxima
 * are exact, so any split gives the same box. */
#define BOUNDS_BLOCK 65536
typedef struct { const tg_tube *t; size_t first; tg_bounds *block; } bounds_job;

static void bound_block(void *data, size_t task)
{
    const bounds_job *job = data;
    size_t v0 = job->first + task * BOUNDS_BLOCK, end = job->t->vertex_count;
    job->block[task] = box_of(job->t, v0, v0 + BOUNDS_BLOCK < end ? v0 + BOUNDS_BLOCK : end);
}

/* The mesh's box: with ring stats, from the rings' boxes for the wall's
 * shared vertices [0, wall_vertices) and from the vertices after them. */
static int compute_bounds(tg_tube *t, const tg_tube_options *o, const ring_stats *rings, size_t wall_vertices)
{
    t->bounds = (tg_bounds){tg_v3(0, 0, 0), tg_v3(0, 0, 0)};
    size_t first = rings ? wall_vertices : 0, ring_count = rings ? wall_vertices / (size_t)t->sides : 0;
    size_t blocks = (t->vertex_count - first + BOUNDS_BLOCK - 1) / BOUNDS_BLOCK;
    if (blocks == 0 && ring_count == 0) return 0;
    bounds_job job = {t, first, malloc((blocks ? blocks : 1) * sizeof *job.block)};
    if (!job.block) return -1;
    tg_executor_run(&o->executor, blocks, bound_block, &job);
    t->bounds = ring_count ? rings[0].box : job.block[0];
    for (size_t i = 1; i < ring_count; i++) t->bounds = box_union(t->bounds, rings[i].box);
    for (size_t i = ring_count ? 0 : 1; i < blocks; i++) t->bounds = box_union(t->bounds, job.block[i]);
    free(job.block);
    return 0;
}

/* tg_tube.coarse_*: side steps 4 and 8 of the wall's shared ring vertices
 * (the level of detail's 90 and 45 sides of 360), when they divide the
 * side count; the copies cost an eighth and a quarter of the full arrays
 * and save the level of detail a gather per vertex. Allocated here, before
 * the wall is built; note_ring fills them. 0, or -1 out of memory. */
static int allocate_coarse(tg_tube *t, const tg_tube_options *o, size_t wall_vertices)
{
    static const int steps[2] = {4, 8};
    if (!shared_vertices(o)) return 0;
    for (int k = 0; k < 2; k++) {
        size_t count = wall_vertices / (size_t)steps[k];
        if (o->sides % steps[k] != 0 || o->sides / steps[k] < TG_MIN_SIDES) continue;
        t->coarse_step[k] = steps[k];
        t->coarse_positions[k] = tg_alloc(&t->allocator, (count ? count : 1) * 3 * sizeof(float));
        t->coarse_normals[k] = tg_alloc(&t->allocator, (count ? count : 1) * 3 * sizeof(float));
        if (!t->coarse_positions[k] || !t->coarse_normals[k]) return -1;  /* tg_tube_free frees what there is */
    }
    return 0;
}

static int allocate(tg_tube *t, mesh_size s)
{
    t->positions = tg_alloc(&t->allocator, s.vertices * 3 * sizeof(float));
    t->normals = tg_alloc(&t->allocator, s.vertices * 3 * sizeof(float));
    t->colors = tg_alloc(&t->allocator, s.vertices * 4 * sizeof(float));
    t->indices = tg_alloc(&t->allocator, s.triangles * 3 * sizeof(uint32_t));
    t->chunks = malloc((s.chunks + 1) * sizeof *t->chunks);
    return t->positions && t->normals && t->colors && t->indices && t->chunks ? 0 : -1;
}

static int setup_builder(builder *b, const tg_tube_options *o, tg_tube *t)
{
    memset(b, 0, sizeof *b);
    b->opt = o;
    b->n = o->sides;
    b->t = t;
    b->cosines = malloc((size_t)b->n * sizeof(double));
    b->sines = malloc((size_t)b->n * sizeof(double));
    b->face_next = malloc((size_t)b->n * sizeof(dvec3));
    b->face_cur = malloc((size_t)b->n * sizeof(dvec3));
    if (!b->cosines || !b->sines || !b->face_next || !b->face_cur)
        return -1;
    for (int k = 0; k < b->n; k++) {
        b->cosines[k] = tg_cos_deg(360.0 * k / b->n);
        b->sines[k] = tg_sin_deg(360.0 * k / b->n);
    }
    return 0;
}

static void free_builder(builder *b)
{
    free(b->ring_stats);
    free(b->cosines);
    free(b->sines);
    free(b->face_next);
    free(b->face_cur);
}

/* Chunks: TG_CHUNK_SEGMENTS segments of a path each; the ranges follow
 * from the layouts above (shared ring vertices, or vertices per segment).
 * Their spheres and skip errors are found once all vertices are stored
 * (finish_chunk, a task each). */
static tg_chunk *add_chunk(tg_tube *t, size_t v0, size_t v1, size_t t0, size_t t1)
{
    tg_chunk *c = &t->chunks[t->chunk_count++];
    memset(c, 0, sizeof *c);
    c->first_vertex = v0, c->vertex_count = v1 - v0;
    c->first_triangle = t0, c->triangle_count = t1 - t0;
    return c;
}

/* The largest of |a + (b - a) f - q| over the three coordinates at a, b
 * and q (float triples), as a length. */
static double stray(const float *a, const float *b, const float *q, double f)
{
    double d2 = 0;
    for (int k = 0; k < 3; k++) {
        double d = a[k] + (b[k] - a[k]) * f - q[k];
        d2 += d * d;
    }
    return sqrt(d2);
}

#define SKIP_SAMPLES 16  /* vertices sampled around a ring */

/* tg_chunk.skip_*: chunk c's rings from vertex v0 on, n to a ring, drawn
 * with every step-th ring (its first and last always, as lod.c does). */
static void chunk_skip_errors(const tg_tube *t, tg_chunk *c, size_t v0, size_t n)
{
    /* Rings of fewer sides than samples: each vertex once (the samples
     * j * n / SKIP_SAMPLES are every vertex, some of them again). */
    size_t samples = n < SKIP_SAMPLES ? n : SKIP_SAMPLES;
    for (int level = 0; level < TG_CHUNK_SKIP_LEVELS; level++) {
        int step = 2 << level;
        double offset = 0, turn = 0, colour = 0;
        for (int a = 0; a < c->segments; a += step) {
            int e = a + step < c->segments ? a + step : c->segments;
            for (int q = a + 1; q < e; q++) {
                double f = (double)(q - a) / (double)(e - a);
                for (size_t j = 0; j < samples; j++) {
                    size_t k = j * n / samples, va = v0 + (size_t)a * n + k, ve = v0 + (size_t)e * n + k,
                           vq = v0 + (size_t)q * n + k;
                    double o = stray(t->positions + 3 * va, t->positions + 3 * ve, t->positions + 3 * vq, f);
                    double u = stray(t->normals + 3 * va, t->normals + 3 * ve, t->normals + 3 * vq, f);
                    offset = o > offset ? o : offset;
                    turn = u > turn ? u : turn;
                }
                for (int k = 0; k < 4; k++) {  /* a ring has one colour */
                    const float *ca = t->colors + 4 * (v0 + (size_t)a * n), *ce = t->colors + 4 * (v0 + (size_t)e * n),
                                *cq = t->colors + 4 * (v0 + (size_t)q * n);
                    double d = fabs(ca[k] + (ce[k] - ca[k]) * f - cq[k]);
                    colour = d > colour ? d : colour;
                }
            }
        }
        c->skip_offset[level] = (float)offset, c->skip_turn[level] = (float)turn, c->skip_colour[level] = (float)colour;
    }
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

/* tg_chunk.side_step and side_turn from the ring stats of chunk c's
 * rings: a little over (a part in ten thousand), never under. */
static void chunk_side_bounds(tg_chunk *c, const ring_stats *rings)
{
    float step2 = 0, turn2 = 0;
    for (int r = 0; r <= c->segments; r++) {
        step2 = rings[r].step2 > step2 ? rings[r].step2 : step2;
        turn2 = rings[r].turn2 > turn2 ? rings[r].turn2 : turn2;
    }
    c->side_step = (float)(sqrt(step2) * 1.0001), c->side_turn = (float)(sqrt(turn2) * 1.0001);
}

/* A chunk's box: from its rings' stats (NULL: its rings do not share
 * vertices, or there are none) or from its vertices. */
static tg_bounds chunk_box(const tg_tube *t, const tg_chunk *c, const ring_stats *rings)
{
    if (!rings) return box_of(t, c->first_vertex, c->first_vertex + c->vertex_count);
    tg_bounds box = rings[0].box;
    for (int r = 1; r <= c->segments; r++) box = box_union(box, rings[r].box);
    return box;
}

/* A chunk's bounding sphere (centred in its box, through its farthest
 * vertex) and what skipping its rings would cost. */
typedef struct { const tg_tube *t; const ring_stats *rings; } finish_job;

static void finish_chunk(void *data, size_t task)
{
    const finish_job *job = data;
    const tg_tube *t = job->t;
    tg_chunk *c = &t->chunks[task];
    size_t v0 = c->first_vertex, v1 = v0 + c->vertex_count;
    const ring_stats *rings = job->rings && c->lod_ok ? job->rings + v0 / (size_t)t->sides : NULL;
    tg_bounds box = chunk_box(t, c, rings);
    c->centre = tg_v3_scale(tg_v3_add(box.min, box.max), 0.5f);
    float r2 = 0;  /* sqrt is monotonic: the root of the largest square is the largest distance */
    for (size_t i = v0; i < v1; i++) {
        const float *p = t->positions + 3 * i;
        tg_vec3 d = tg_v3_sub(tg_v3(p[0], p[1], p[2]), c->centre);
        float d2 = tg_v3_dot(d, d);
        if (d2 > r2) r2 = d2;
    }
    c->radius = sqrtf(r2) * 1.0001f + 1e-6f;  /* a little over, never under */
    if (rings) chunk_skip_errors(t, c, v0, (size_t)t->sides), chunk_side_bounds(c, rings);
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
static int chunk_outward(const builder *b, const tg_ring *rings, size_t s, size_t e, size_t t_start)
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

static int build_path(builder *b, const tg_ring *rings, size_t m)
{
    size_t v_start = b->v, t_start = b->tri, n = (size_t)b->n;
    if (shared_vertices(b->opt)) {
        if (build_shared(b, rings, m) != 0) return -1;
    } else
        for (size_t i = 0; i + 1 < m; i++) build_segment(b, rings, m, i, i == 0);
    size_t per_segment_vertices = b->opt->normals == TG_NORMALS_SEED ? 4 * n : 2 * n;
    for (size_t s = 0; s + 1 < m; s += TG_CHUNK_SEGMENTS) {
        size_t e = s + TG_CHUNK_SEGMENTS < m - 1 ? s + TG_CHUNK_SEGMENTS : m - 1;  /* segments [s, e) */
        size_t v0 = shared_vertices(b->opt) ? v_start + s * n : v_start + s * per_segment_vertices;
        size_t v1 = shared_vertices(b->opt) ? v_start + (e + 1) * n : v_start + e * per_segment_vertices;
        tg_chunk *c = add_chunk(b->t, v0, v1, t_start + s * 2 * n, t_start + e * 2 * n);
        c->lod_ok = shared_vertices(b->opt);
        c->segments = (int)(e - s);
        c->first_of_path = s == 0;
        c->last_of_path = e == m - 1;
        double r = 0;
        for (size_t i = s; i <= e; i++) {
            double ru = sqrt(dv_dot(rings[i].u, rings[i].u)), rv = sqrt(dv_dot(rings[i].v, rings[i].v));
            if (ru > r) r = ru;
            if (rv > r) r = rv;
        }
        c->tube_radius = (float)r;
        double gap = 0;
        for (size_t i = s; i < e; i++) {
            dvec3 d = {rings[i + 1].centre.x - rings[i].centre.x, rings[i + 1].centre.y - rings[i].centre.y,
                       rings[i + 1].centre.z - rings[i].centre.z};
            double len = sqrt(dv_dot(d, d));
            if (len > gap) gap = len;
        }
        c->ring_spacing = (float)gap;
        dvec3 along = {rings[e].centre.x - rings[s].centre.x, rings[e].centre.y - rings[s].centre.y,
                       rings[e].centre.z - rings[s].centre.z};
        double len = sqrt(dv_dot(along, along));
        c->axis = len > 0 ? tg_v3((float)(along.x / len), (float)(along.y / len), (float)(along.z / len)) : tg_v3(0, 0, 0);
        c->outward = shared_vertices(b->opt) ? chunk_outward(b, rings, s, e, t_start) : 0;
    }
    return 0;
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
static dvec3 seed_wall_normal(const builder *b, size_t wall, size_t m, size_t s, int degrees)
{
    if (s + 1 >= m) return dv(0, 0, 0);
    size_t k = (size_t)((long)degrees * b->n / 360 % b->n);
    const float *n = b->t->normals + 3 * (wall + 4 * (s * (size_t)b->n + k));
    return dv(n[0], n[1], n[2]);
}

static void emit_patch(builder *b, const dvec3 q[4], dvec3 n)
{
    static const float white[3] = {1, 1, 1};
    size_t v[4];
    for (int k = 0; k < 4; k++) v[k] = emit_vertex(b, q[k], n, white);
    /* GL_QUADS: Mesa splits each quad as (v0, v1, v3), (v1, v2, v3), the
     * split of GL's last provoking vertex; the typo makes the patch
     * non-planar, so the split shows (0.03 mean difference otherwise). */
    emit_quad(b, v[1], v[2], v[3], v[0]);
}

static void build_seed_marks(builder *b, const tg_ring *rings, size_t m, size_t wall)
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

/* Otherwise one patch on every second segment. `wall`: the path's first
 * wall vertex. */
static void build_marks(builder *b, const tg_ring *rings, size_t m, size_t wall)
{
    if (b->opt->normals == TG_NORMALS_SEED) {
        build_seed_marks(b, rings, m, wall);
        return;
    }
    for (size_t i = 1; i + 1 < m; i += 2) build_mark(b, &rings[i], &rings[i + 1]);
}

/* The advice of a mesh over TG_MAX_VERTICES: the sides that would fit, or,
 * when not even the fewest do, that the file has too many rows. */
static void too_many_vertices(const tg_ring_list *counts, size_t rows, const tg_tube_options *o, tg_error *err)
{
    mesh_size s = size_for(counts, o);
    size_t marks = 4 * s.marks;  /* the marks' vertices are the same at any side count */
    size_t per_side = (s.vertices - marks + (size_t)o->sides - 1) / (size_t)o->sides;
    size_t fit = marks < TG_MAX_VERTICES && per_side ? (TG_MAX_VERTICES - marks) / per_side : 0;
    if (fit >= TG_MIN_SIDES) {
        snprintf(err->message, sizeof err->message, "expected a mesh of at most %u vertices, found %zu: use --sides %zu or fewer",
                 TG_MAX_VERTICES, s.vertices, fit);
        return;
    }
    tg_tube_options fewest = *o;
    fewest.sides = TG_MIN_SIDES;
    mesh_size least = size_for(counts, &fewest);
    char also[80] = "";
    if (o->sides != TG_MIN_SIDES) snprintf(also, sizeof also, " and %zu even at --sides %d", least.vertices, TG_MIN_SIDES);
    snprintf(err->message, sizeof err->message,
             "expected a mesh of at most %u vertices, found %zu at --sides %d%s, the fewest: too many rows "
             "(%zu rows make %zu rings with the rounded corners; about %.0f such rows fit)",
             TG_MAX_VERTICES, s.vertices, o->sides, also, rows, counts->count,
             (double)rows * TG_MAX_VERTICES / (double)least.vertices);
}

size_t tg_tube_bytes(size_t rows, size_t rings, size_t vertices, size_t triangles)
{
    /* The rows, the rings, and per vertex its position, normal and colour
     * (40 bytes) and the coarse copies for the level of detail (9 bytes);
     * three indices a triangle; a chunk per TG_CHUNK_SEGMENTS rings. */
    double bytes = (double)rows * sizeof(tg_row) + (double)rings * (sizeof(tg_ring) + sizeof(ring_stats)) +
                   (double)vertices * 49.0 + (double)triangles * 3 * sizeof(uint32_t) +
                   ((double)rings / TG_CHUNK_SEGMENTS + 2) * sizeof(tg_chunk);
    return bytes < (double)((size_t)-1 / 2) ? (size_t)bytes : (size_t)-1 / 2;
}

/* ---- chunks that repeat an earlier one (tg_chunk.repeats) ---- */

static int same_triangles(const tg_tube *t, const tg_chunk *a, const tg_chunk *b)
{
    if (a->vertex_count != b->vertex_count || a->triangle_count != b->triangle_count) return 0;
    if (memcmp(t->positions + 3 * a->first_vertex, t->positions + 3 * b->first_vertex, 3 * a->vertex_count * sizeof(float)) != 0)
        return 0;
    const uint32_t *ia = t->indices + 3 * a->first_triangle, *ib = t->indices + 3 * b->first_triangle;
    for (size_t k = 0; k < 3 * a->triangle_count; k++)
        if (ia[k] - a->first_vertex != ib[k] - b->first_vertex) return 0;
    return 1;
}

/* A chunk's key: its sphere and sizes, which equal chunks share. */
static uint64_t chunk_key(const tg_chunk *c)
{
    float f[4] = {c->centre.x, c->centre.y, c->centre.z, c->radius};
    uint32_t bits[4];
    memcpy(bits, f, sizeof bits);
    uint64_t h = 1469598103934665603u;  /* FNV-1a over the words */
    for (int i = 0; i < 4; i++) h = (h ^ bits[i]) * 1099511628211u;
    h = (h ^ (uint64_t)c->vertex_count) * 1099511628211u;
    return (h ^ (uint64_t)c->triangle_count) * 1099511628211u;
}

/* Chunks are looked up by key in an open-addressed table; candidates are
 * compared in full, so a shared key never marks different chunks. Without
 * memory for the table nothing is marked, which only costs time. */
static void mark_repeated_chunks(tg_tube *t)
{
    size_t slots = 16;
    while (slots < 2 * t->chunk_count) slots *= 2;
    size_t *table = calloc(slots, sizeof *table);  /* chunk index + 1; 0 empty */
    if (!table) return;
    for (size_t i = 0; i < t->chunk_count; i++) {
        tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles) continue;  /* the marks' chunk */
        size_t s = (size_t)(chunk_key(c) & (slots - 1));
        for (; table[s]; s = (s + 1) & (slots - 1))
            if (same_triangles(t, &t->chunks[table[s] - 1], c)) break;
        if (table[s]) c->repeats = 1;
        else table[s] = i + 1;
    }
    free(table);
}

int tg_tube_build(const tg_centreline *c, const tg_tube_options *o, tg_tube *t, tg_error *err)
{
    memset(t, 0, sizeof *t);
    t->allocator = o->allocator;
    if (o->sides < TG_MIN_SIDES || o->sides > TG_MAX_SIDES) {
        snprintf(err->message, sizeof err->message, "expected a side count from %d to %d, found %d", TG_MIN_SIDES,
                 TG_MAX_SIDES, o->sides);
        return -1;
    }
    if (tg_check_precision(c, err) != 0) return -1;  /* files are checked as read; this is for code */
    /* The mesh's size from the rings' count, before the rings or the mesh
     * take any memory. */
    tg_ring_list counts;
    if (count_rings(c, o, &counts) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory building the rings");
        return -1;
    }
    mesh_size s = size_for(&counts, o);
    size_t ring_total = counts.count;
    if (s.vertices > TG_MAX_VERTICES || s.triangles > ((size_t)-1) / 16) {
        too_many_vertices(&counts, c->row_count, o, err);
        free(counts.path_count);
        return -1;
    }
    free(counts.path_count);
    tg_mesh_need need = {c->row_count, ring_total, s.vertices, s.triangles, 0};
    need.bytes = tg_tube_bytes(need.rows, need.rings, need.vertices, need.triangles);
    if (o->check && o->check(o->check_self, &need, err) != 0) return -1;
    tg_ring_list rings;
    if (make_rings(c, o, &rings) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory building the rings");
        return -1;
    }
    builder b;
    memset(&b, 0, sizeof b);
    if (allocate(t, s) != 0 || setup_builder(&b, o, t) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory for a mesh of %zu triangles", s.triangles);
        free_builder(&b);
        tg_rings_free(&rings);
        tg_tube_free(t);
        return -1;
    }
    t->path_triangles = malloc((rings.path_total + 1) * sizeof *t->path_triangles);
    if (!t->path_triangles) {
        snprintf(err->message, sizeof err->message, "out of memory for a mesh of %zu triangles", s.triangles);
        free_builder(&b);
        tg_rings_free(&rings);
        tg_tube_free(t);
        return -1;
    }
    t->path_count = rings.path_total;
    t->sides = o->sides;
    size_t wall_vertices = s.vertices - 4 * s.marks;
    if (shared_vertices(o)) b.ring_stats = malloc((wall_vertices / (size_t)o->sides + 1) * sizeof *b.ring_stats);
    if ((shared_vertices(o) && !b.ring_stats) || allocate_coarse(t, o, wall_vertices) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory for a mesh of %zu triangles", s.triangles);
        free_builder(&b);
        tg_rings_free(&rings);
        tg_tube_free(t);
        return -1;
    }
    for (size_t p = 0; p < rings.path_total; p++) {
        t->path_triangles[p] = b.tri;
        if (build_path(&b, rings.rings + rings.path_first[p], rings.path_count[p]) != 0) {
            snprintf(err->message, sizeof err->message, "out of memory for a mesh of %zu triangles", s.triangles);
            free_builder(&b);
            tg_rings_free(&rings);
            tg_tube_free(t);
            return -1;
        }
    }
    t->path_triangles[rings.path_total] = b.tri;
    t->wall_triangles = b.tri;
    size_t mark_vertices = b.v;
    if (o->marks)
        for (size_t p = 0; p < rings.path_total; p++)
            build_marks(&b, rings.rings + rings.path_first[p], rings.path_count[p],
                        t->path_triangles[p] < t->path_triangles[p + 1] ? t->indices[3 * t->path_triangles[p]] : 0);
    if (b.tri > t->wall_triangles) add_chunk(t, mark_vertices, b.v, t->wall_triangles, b.tri);
    t->vertex_count = b.v;
    t->triangle_count = b.tri;
    tg_rings_free(&rings);
    finish_job finish = {t, b.ring_stats};
    tg_executor_run(&o->executor, t->chunk_count, finish_chunk, &finish);
    int rc = compute_bounds(t, o, b.ring_stats, mark_vertices);
    free_builder(&b);
    mark_repeated_chunks(t);
    if (rc != 0) {
        snprintf(err->message, sizeof err->message, "out of memory for a mesh of %zu triangles", s.triangles);
        tg_tube_free(t);
        return -1;
    }
    t->mesh = (tg_mesh){t->vertex_count, t->positions, t->normals, t->colors, t->triangle_count, t->indices};
    return 0;
}

void tg_tube_free(tg_tube *t)
{
    const tg_allocator *a = &t->allocator;
    for (int k = 0; k < 2; k++) tg_release(a, t->coarse_positions[k]), tg_release(a, t->coarse_normals[k]);
    tg_release(a, t->positions);
    tg_release(a, t->normals);
    tg_release(a, t->colors);
    tg_release(a, t->indices);
    free(t->chunks);
    free(t->path_triangles);
    memset(t, 0, sizeof *t);
}
