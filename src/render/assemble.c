/* Stage 3: primitive assembly (GL 1.5 specification, 2.6.1).
 *
 * Indexed triangles (GL_TRIANGLES), convex polygons as fans (GL_POLYGON,
 * GL_QUADS) and line segments (GL_LINES). Each primitive is clipped, taken
 * to window coordinates and handed to triangle setup and the rasteriser, or,
 * in the wireframe stage view (glPolygonMode GL_LINE), its clipped outline
 * to the line rasteriser.
 */
#include "pipeline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int is_finite_vertex(const tg_clip_vertex *v)
{
    for (int k = 0; k < TG_VARYINGS; k++)
        if (v->v[k] - v->v[k] != 0.0f) return 0;  /* NaN or infinity */
    return 1;
}

static void draw_outline(tg_context *ctx, const tg_window_vertex *w, int n)
{
    for (int i = 0; i < n; i++) {
        tg_window_vertex a = w[i], b = w[(i + 1) % n];
        tg_rasterise_line(ctx, &a, &b);
    }
}

/* Clip one polygon, then fill it as a fan (0, i, i+1). `provoking` names the
 * vertex whose colour flat shading uses (GL 1.5 Table 2.13). */
void tg_draw_clip_polygon(tg_context *ctx, const tg_clip_planes *planes, const tg_clip_vertex *v, int n, int provoking)
{
    tg_clip_and_emit(ctx, planes, v, n, provoking, NULL, NULL);
}

void tg_clip_and_emit(tg_context *ctx, const tg_clip_planes *planes, const tg_clip_vertex *v, int n, int provoking,
                      tg_emit_fn emit, void *sink)
{
    for (int i = 0; i < n; i++)
        if (!is_finite_vertex(&v[i])) return;  /* GL leaves this undefined; we draw nothing */
    tg_clip_vertex clipped[TG_MAX_POLY];
    int m = tg_clip_polygon(planes, v, n, clipped);
    if (m < 3) return;

    tg_window_vertex w[TG_MAX_POLY];
    for (int i = 0; i < m; i++) {
        if (!(clipped[i].v[TG_CLIP_W] > 0.0f)) return;  /* only a degenerate all-zero vertex */
        w[i] = tg_to_window(ctx, &clipped[i]);
    }
    if (ctx->polygon_mode == TG_LINE) {
        draw_outline(ctx, w, m);
        return;
    }
    for (int i = 1; i + 1 < m; i++) {
        tg_triangle t;
        if (!tg_setup_triangle(ctx, &w[0], &w[i], &w[i + 1], &v[provoking], &t)) continue;
        if (emit) emit(sink, &t);
        else tg_rasterise_triangle(ctx, &t);
    }
}

/* The vertex stage's results for an indexed mesh, one per vertex. Colours
 * are lit only when a triangle that uses the vertex covers a pixel or must
 * be clipped: from outside, most of a 2-million-triangle tube covers no
 * pixel centre at all. The result does not depend on when it is computed. */
typedef struct cached_vertex {
    unsigned generation;   /* sparse draws: transformed in the draw with this number */
    unsigned code;         /* outcode against the clip planes */
    int32_t sx, sy;        /* snapped window position, when code == 0 */
    double z, inv_w;       /* window depth and 1/w, when code == 0 */
    int lit;               /* TG_FACE_* bits of the colours computed */
    int bad;               /* TG_FACE_* bits of colours that are not finite */
    int queued;            /* the parallel path: waiting in a batch to be lit */
    tg_clip_vertex clip;   /* position, and colours once lit */
} cached_vertex;           /* what a triangle's setup reads comes first, in one cache line */

static int reserve_scratch(tg_context *ctx, size_t vertices)
{
    if (vertices > (size_t)-1 / sizeof(cached_vertex)) return -1;
    size_t need = vertices * sizeof(cached_vertex);
    if (need <= ctx->scratch.capacity) return 0;
    void *p = realloc(ctx->scratch.data, need);
    if (!p) return -1;
    /* New entries belong to no draw yet. */
    memset((char *)p + ctx->scratch.capacity, 0, need - ctx->scratch.capacity);
    ctx->scratch.data = p;
    ctx->scratch.capacity = need;
    return 0;
}

static tg_vec3 read3(const float *a, size_t i, tg_vec3 fallback)
{
    return a ? tg_v3(a[3 * i], a[3 * i + 1], a[3 * i + 2]) : fallback;
}

static tg_color read_color(const float *a, size_t i)
{
    tg_color white = {1, 1, 1, 1};
    if (!a) return white;
    tg_color c = {a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]};
    return c;
}

typedef struct mesh_draw {
    tg_context *ctx;
    const tg_mesh *mesh;
    tg_transform xf;
    tg_clip_planes planes;
    cached_vertex *cache;
    unsigned generation;   /* nonzero: transform vertices when first used */
} mesh_draw;

static void transform_vertex(mesh_draw *d, size_t i)
{
    cached_vertex *c = &d->cache[i];
    c->generation = d->generation;
    tg_vertex_position(&d->xf, read3(d->mesh->positions, i, tg_v3(0, 0, 0)), &c->clip);
    c->code = tg_outcode(&d->planes, &c->clip);
    c->lit = 0;
    c->bad = 0;
    c->queued = 0;
    if (c->code) return;
    tg_window_vertex w = tg_to_window(d->ctx, &c->clip);
    c->sx = (int32_t)tg_snap(w.x);
    c->sy = (int32_t)tg_snap(w.y);
    c->z = w.z;
    c->inv_w = w.inv_w;
}

static int finite4(const float *v)
{
    for (int k = 0; k < 4; k++)
        if (v[k] - v[k] != 0.0f) return 0;
    return 1;
}

/* Lights the faces of a vertex not yet lit; 0 if any asked for is not finite. */
static int light_vertex(mesh_draw *d, uint32_t i, int faces)
{
    cached_vertex *c = &d->cache[i];
    int missing = faces & ~c->lit;
    if (missing) {
        tg_vertex_colors(d->ctx, &d->xf, read3(d->mesh->positions, i, tg_v3(0, 0, 0)),
                         read3(d->mesh->normals, i, tg_v3(0, 0, 1)), read_color(d->mesh->colors, i), missing, &c->clip);
        if ((missing & TG_FACE_FRONT) && !finite4(c->clip.v + TG_FRONT_R)) c->bad |= TG_FACE_FRONT;
        if ((missing & TG_FACE_BACK) && !finite4(c->clip.v + TG_BACK_R)) c->bad |= TG_FACE_BACK;
        c->lit |= missing;
    }
    return !(c->bad & faces);
}

/* A triangle wholly inside the clip volume: set up straight from the cached
 * window positions, and light its vertices only if it covers something.
 * Gives exactly what the clipping path would (clip.c returns such a
 * triangle unchanged). */
static void draw_inside(mesh_draw *d, const uint32_t idx[3])
{
    const cached_vertex *v[3] = {&d->cache[idx[0]], &d->cache[idx[1]], &d->cache[idx[2]]};
    int64_t x[3] = {v[0]->sx, v[1]->sx, v[2]->sx}, y[3] = {v[0]->sy, v[1]->sy, v[2]->sy};
    tg_triangle t;
    int order[3], front;
    if (!tg_setup_geometry(d->ctx, x, y, &t, order, &front)) return;
    int face = front ? TG_FACE_FRONT : TG_FACE_BACK;  /* only the colour that shows */
    for (int k = 0; k < 3; k++)
        if (!light_vertex(d, idx[k], face)) return;
    double z[3] = {v[0]->z, v[1]->z, v[2]->z}, inv_w[3] = {v[0]->inv_w, v[1]->inv_w, v[2]->inv_w};
    const float *colors[3][2];
    for (int k = 0; k < 3; k++) {
        colors[k][0] = v[k]->clip.v + TG_FRONT_R;
        colors[k][1] = v[k]->clip.v + TG_BACK_R;
    }
    const float *provoking[2] = {colors[2][0], colors[2][1]};  /* GL_TRIANGLES: the last vertex */
    tg_setup_attributes(d->ctx, &t, order, front, z, inv_w, colors, provoking);
    tg_rasterise_triangle(d->ctx, &t);
}

static void draw_triangle(mesh_draw *d, const uint32_t idx[3])
{
    for (int k = 0; k < 3; k++)
            if (d->cache[idx[k]].generation != d->generation) transform_vertex(d, idx[k]);
    const cached_vertex *v[3] = {&d->cache[idx[0]], &d->cache[idx[1]], &d->cache[idx[2]]};
    if (d->ctx->probe) {
        d->ctx->probe->primitive = (size_t)(idx - d->mesh->indices) / 3;
        d->ctx->probe->clipping = (v[0]->code | v[1]->code | v[2]->code) != 0;
    }
    if (v[0]->code & v[1]->code & v[2]->code) return;  /* wholly outside one plane */
    if (!(v[0]->code | v[1]->code | v[2]->code) && d->ctx->polygon_mode == TG_FILL) {
        draw_inside(d, idx);
        return;
    }
    for (int k = 0; k < 3; k++) light_vertex(d, idx[k], TG_FACE_FRONT | TG_FACE_BACK);
    tg_clip_vertex tri[3] = {v[0]->clip, v[1]->clip, v[2]->clip};
    tg_draw_clip_polygon(d->ctx, &d->planes, tri, 3, 2);  /* GL_TRIANGLES: the last vertex provokes */
}

int tg_draw_mesh(tg_context *ctx, const tg_mesh *mesh)
{
    return tg_draw_mesh_part(ctx, mesh, 0, mesh->vertex_count, 0, mesh->triangle_count);
}

/* The vertex stage in blocks of vertices, one task each. */
#define VERTEX_BLOCK 4096
typedef struct { mesh_draw *d; size_t first, end; } vertex_job;

static void transform_block(void *data, size_t task)
{
    vertex_job *job = data;
    size_t begin = job->first + task * VERTEX_BLOCK, end = begin + VERTEX_BLOCK < job->end ? begin + VERTEX_BLOCK : job->end;
    for (size_t i = begin; i < end; i++)
        if (job->d->cache[i].generation != job->d->generation) transform_vertex(job->d, i);
}

/* A fresh draw number; when the counter wraps, every old number is forgotten. */
static unsigned next_generation(tg_context *ctx)
{
    if (++ctx->draw_generation == 0) {
        memset(ctx->scratch.data, 0, ctx->scratch.capacity);
        ctx->draw_generation = 1;
    }
    return ctx->draw_generation;
}

static void run_tasks(const tg_context *ctx, size_t n, tg_task_fn fn, void *data)
{
    if (ctx->executor.run && n > 1) {
        ctx->executor.run(ctx->executor.pool, n, fn, data);
        return;
    }
    for (size_t i = 0; i < n; i++) fn(data, i);
}

/* ---- The parallel path (more than one thread) ----
 * A batch of triangles is set up in submission order on the caller's thread;
 * the vertex colours it needs are then lit in parallel, each vertex by one
 * task; then the image is cut into bands of rows, one task each, and every
 * band draws the batch's triangles in submission order. A pixel belongs to
 * one band and sees its triangles in the same order as on one thread, so the
 * image is bit-identical for any thread count. */
#define BATCH 4096
#define BAND_ROWS 16
#define LIGHT_BLOCK 256

typedef struct pending {
    tg_triangle t;
    uint32_t idx[3];
    int order[3], front;
    int ready;           /* set up in full (a clipped piece), or skipped (-1) */
} pending;

typedef struct batch {
    mesh_draw *d;        /* points at draw below */
    mesh_draw draw;      /* the draw the batch's triangles come from */
    tg_mesh mesh;        /* its mesh (a caller's may be gone by the flush) */
    pending *items;
    size_t count;
    uint32_t *to_light;  /* vertices to light for this batch, each once */
    int *faces;          /* the faces each needs */
    size_t light_count;
} batch;

static void emit_ready(void *sink, const tg_triangle *t)
{
    batch *b = sink;
    pending *p = &b->items[b->count++];
    p->t = *t;
    p->ready = 1;
}

static void queue_light(batch *b, uint32_t v, int faces)
{
    cached_vertex *c = &b->d->cache[v];
    if (!(faces & ~c->lit)) return;
    if (c->queued) {  /* its place in to_light, plus one */
        b->faces[c->queued - 1] |= faces;
        return;
    }
    c->queued = (int)b->light_count + 1;
    b->to_light[b->light_count] = v;
    b->faces[b->light_count++] = faces;
}

static void light_block(void *data, size_t task)
{
    batch *b = data;
    size_t end = (task + 1) * LIGHT_BLOCK < b->light_count ? (task + 1) * LIGHT_BLOCK : b->light_count;
    for (size_t i = task * LIGHT_BLOCK; i < end; i++) light_vertex(b->d, b->to_light[i], b->faces[i]);
}

static void raster_band(void *data, size_t task)
{
    batch *b = data;
    int r0 = (int)task * BAND_ROWS, r1 = r0 + BAND_ROWS - 1;
    for (size_t i = 0; i < b->count; i++) {
        const tg_triangle *t = &b->items[i].t;
        if (b->items[i].ready < 0 || t->max_row < r0 || t->min_row > r1) continue;
        tg_rasterise_rows(b->d->ctx, t, r0, r1);
    }
}

/* Sets up one triangle of the batch (in order), queueing its lighting. */
static void batch_triangle(batch *b, const uint32_t idx[3])
{
    mesh_draw *d = b->d;
    for (int k = 0; k < 3; k++)
            if (d->cache[idx[k]].generation != d->generation) transform_vertex(d, idx[k]);
    const cached_vertex *v[3] = {&d->cache[idx[0]], &d->cache[idx[1]], &d->cache[idx[2]]};
    if (v[0]->code & v[1]->code & v[2]->code) return;
    if (v[0]->code | v[1]->code | v[2]->code) {  /* clipped: lit now, as its colours are cut with it */
        for (int k = 0; k < 3; k++) light_vertex(d, idx[k], TG_FACE_FRONT | TG_FACE_BACK);
        tg_clip_vertex tri[3] = {v[0]->clip, v[1]->clip, v[2]->clip};
        tg_clip_and_emit(d->ctx, &d->planes, tri, 3, 2, emit_ready, b);
        return;
    }
    pending *p = &b->items[b->count];
    int64_t x[3] = {v[0]->sx, v[1]->sx, v[2]->sx}, y[3] = {v[0]->sy, v[1]->sy, v[2]->sy};
    if (!tg_setup_geometry(d->ctx, x, y, &p->t, p->order, &p->front)) return;
    for (int k = 0; k < 3; k++) p->idx[k] = idx[k];
    p->ready = 0;
    b->count++;
    for (int k = 0; k < 3; k++) queue_light(b, idx[k], p->front ? TG_FACE_FRONT : TG_FACE_BACK);
}

static void batch_attributes(batch *b)
{
    mesh_draw *d = b->d;
    for (size_t i = 0; i < b->count; i++) {
        pending *p = &b->items[i];
        if (p->ready) continue;
        const cached_vertex *v[3] = {&d->cache[p->idx[0]], &d->cache[p->idx[1]], &d->cache[p->idx[2]]};
        int face = p->front ? TG_FACE_FRONT : TG_FACE_BACK;
        if ((v[0]->bad | v[1]->bad | v[2]->bad) & face) {
            p->ready = -1;
            continue;
        }
        double z[3] = {v[0]->z, v[1]->z, v[2]->z}, inv_w[3] = {v[0]->inv_w, v[1]->inv_w, v[2]->inv_w};
        const float *colors[3][2];
        for (int k = 0; k < 3; k++) {
            colors[k][0] = v[k]->clip.v + TG_FRONT_R;
            colors[k][1] = v[k]->clip.v + TG_BACK_R;
        }
        const float *provoking[2] = {colors[2][0], colors[2][1]};
        tg_setup_attributes(d->ctx, &p->t, p->order, p->front, z, inv_w, colors, provoking);
        p->ready = 1;
    }
}

static void flush_batch(batch *b)
{
    const tg_context *ctx = b->d->ctx;
    run_tasks(ctx, (b->light_count + LIGHT_BLOCK - 1) / LIGHT_BLOCK, light_block, b);
    for (size_t i = 0; i < b->light_count; i++) b->d->cache[b->to_light[i]].queued = 0;
    batch_attributes(b);
    run_tasks(ctx, (size_t)(ctx->fb->height + BAND_ROWS - 1) / BAND_ROWS, raster_band, b);
    b->count = 0;
    b->light_count = 0;
}

/* 0 if the parallel path cannot be used (out of memory): draw serially. */
/* The batch lives in the context's batch scratch, so that a frame's chunks
 * (tg_begin_batch) share it and the threads are woken once per batch. */
static batch *context_batch(tg_context *ctx)
{
    /* A clipped triangle can become TG_MAX_POLY - 2 pieces. */
    size_t head = (sizeof(batch) + 15) / 16 * 16;
    size_t items = (BATCH + TG_MAX_POLY) * sizeof(pending), lights = 3 * (BATCH + 1);
    size_t need = head + items + lights * (sizeof(uint32_t) + sizeof(int));
    tg_scratch *s = &ctx->batch_scratch;
    if (s->capacity < need) {
        if (ctx->batch_open && s->data && ((batch *)s->data)->count) return NULL;  /* cannot move a batch in use */
        void *p = realloc(s->data, need);
        if (!p) return NULL;
        memset(p, 0, head);
        s->data = p;
        s->capacity = need;
    }
    batch *b = s->data;
    b->items = (pending *)((char *)s->data + head);
    b->to_light = (uint32_t *)((char *)b->items + items);
    b->faces = (int *)(b->to_light + lights);
    b->d = &b->draw;
    return b;
}

/* 0 if the parallel path cannot be used (out of memory): draw serially. */
static int draw_parallel(mesh_draw *d, size_t first_triangle, size_t triangle_count, size_t v_first, size_t v_end)
{
    batch *b = context_batch(d->ctx);
    if (!b) return 0;
    if (b->count && b->mesh.positions != d->mesh->positions) flush_batch(b);  /* another mesh */
    b->draw = *d;
    b->mesh = *d->mesh;
    b->draw.mesh = &b->mesh;
    for (size_t t = first_triangle; t < first_triangle + triangle_count; t++) {
        const uint32_t *idx = d->mesh->indices + 3 * t;
        if (idx[0] < v_first || idx[1] < v_first || idx[2] < v_first || idx[0] >= v_end || idx[1] >= v_end ||
            idx[2] >= v_end)
            continue;
        batch_triangle(b, idx);  /* idx points into the caller's mesh, read now */
        if (b->count >= BATCH) flush_batch(b);
    }
    if (!d->ctx->batch_open) flush_batch(b);
    return 1;
}

void tg_begin_batch(tg_context *ctx)
{
    if (ctx->batch_open) return;
    ctx->batch_open = 1;
    ctx->batch_generation = next_generation(ctx);
}

void tg_end_batch(tg_context *ctx)
{
    if (!ctx->batch_open) return;
    ctx->batch_open = 0;
    tg_scratch *s = &ctx->batch_scratch;
    if (s->data && ((batch *)s->data)->count) {
        batch *b = context_batch(ctx);
        if (b) flush_batch(b);
    }
}

static int use_parallel(const tg_context *ctx)
{
    return ctx->executor.run && ctx->executor.threads > 1 && !ctx->probe && !ctx->slow && ctx->polygon_mode == TG_FILL;
}

/* Scratch for the vertex cache, the matrices and the planes of one draw. */
static int begin_draw(mesh_draw *d, tg_context *ctx, const tg_mesh *mesh)
{
    if (reserve_scratch(ctx, mesh->vertex_count) != 0) return -1;
    d->ctx = ctx;
    d->mesh = mesh;
    d->xf = tg_transform_for(ctx);
    d->cache = ctx->scratch.data;
    d->generation = 0;
    tg_clip_planes_for(ctx, &d->planes);
    return 0;
}

/* Eager: the vertex stage over the whole range first, in parallel blocks.
 * Sparse: each vertex when a triangle first uses it, for index lists that
 * use a few of the vertices (the level of detail). Same numbers either way. */
static int draw_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                     size_t first_triangle, size_t triangle_count, int sparse);

int tg_draw_mesh_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                      size_t first_triangle, size_t triangle_count)
{
    return draw_part(ctx, mesh, first_vertex, vertex_count, first_triangle, triangle_count, 0);
}

int tg_draw_mesh_sparse(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                        size_t first_triangle, size_t triangle_count)
{
    return draw_part(ctx, mesh, first_vertex, vertex_count, first_triangle, triangle_count, 1);
}

static int draw_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                     size_t first_triangle, size_t triangle_count, int sparse)
{
    if (first_vertex > mesh->vertex_count || vertex_count > mesh->vertex_count - first_vertex) return -1;
    if (first_triangle > mesh->triangle_count || triangle_count > mesh->triangle_count - first_triangle) return -1;
    mesh_draw d;
    if (begin_draw(&d, ctx, mesh) != 0) return -1;
    size_t v_end = first_vertex + vertex_count;
    /* A vertex is transformed once per draw, or once per batch of draws
     * (the same mesh and matrices), whichever is open. */
    d.generation = ctx->batch_open ? ctx->batch_generation : next_generation(ctx);
    if (!sparse) {
        vertex_job job = {&d, first_vertex, v_end};
        run_tasks(ctx, (vertex_count + VERTEX_BLOCK - 1) / VERTEX_BLOCK, transform_block, &job);
    }
    if (use_parallel(ctx) && draw_parallel(&d, first_triangle, triangle_count, first_vertex, v_end)) return 0;
    for (size_t t = first_triangle; t < first_triangle + triangle_count; t++) {
        const uint32_t *idx = mesh->indices + 3 * t;
        if (idx[0] < first_vertex || idx[1] < first_vertex || idx[2] < first_vertex || idx[0] >= v_end ||
            idx[1] >= v_end || idx[2] >= v_end)
            continue;
        draw_triangle(&d, idx);
    }
    return 0;
}

void tg_draw_polygon(tg_context *ctx, const tg_vertex *v, int n)
{
    if (n < 3 || n > TG_MAX_POLY_IN) return;
    tg_transform xf = tg_transform_for(ctx);
    tg_clip_vertex c[TG_MAX_POLY_IN];
    for (int i = 0; i < n; i++) tg_vertex_stage(ctx, &xf, v[i].position, v[i].normal, v[i].color, &c[i]);
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    tg_draw_clip_polygon(ctx, &planes, c, n, 0);  /* GL_POLYGON: the first vertex provokes */
}

void tg_draw_lines(tg_context *ctx, const tg_vertex *v, int n)
{
    tg_transform xf = tg_transform_for(ctx);
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    tg_lighting saved = ctx->lighting;
    ctx->lighting.enabled = 0;  /* lines carry their own colour */
    for (int i = 0; i + 1 < n; i += 2) {
        tg_clip_vertex a, b;
        tg_vertex_stage(ctx, &xf, v[i].position, v[i].normal, v[i].color, &a);
        tg_vertex_stage(ctx, &xf, v[i + 1].position, v[i + 1].normal, v[i + 1].color, &b);
        if (!is_finite_vertex(&a) || !is_finite_vertex(&b) || !tg_clip_line(&planes, &a, &b)) continue;
        if (!(a.v[TG_CLIP_W] > 0.0f) || !(b.v[TG_CLIP_W] > 0.0f)) continue;
        tg_window_vertex wa = tg_to_window(ctx, &a), wb = tg_to_window(ctx, &b);
        tg_rasterise_line(ctx, &wa, &wb);
    }
    ctx->lighting = saved;
}

/* Culling (an optimisation that may never change a pixel): a plane of the
 * view volume is a row combination of M = projection * modelview, e.g. the
 * left plane w + x >= 0 is (row 3 + row 0) . (p, 1) >= 0. A sphere wholly on
 * the outer side of one plane gives no fragment. The test is loose by 0.1%
 * and a little more so float rounding can only keep a sphere, never drop it. */
int tg_sphere_visible(const tg_context *ctx, tg_vec3 c, float radius)
{
    tg_mat4 m = tg_mat4_mul(ctx->projection, ctx->modelview);
    const float *e = m.m;
    for (int row = 0; row < 3; row++)
        for (int sign = -1; sign <= 1; sign += 2) {
            double a = e[3] + sign * e[row], b = e[7] + sign * e[4 + row], cc = e[11] + sign * e[8 + row],
                   d = e[15] + sign * e[12 + row];
            double len = sqrt(a * a + b * b + cc * cc);
            if (len == 0) continue;
            double dist = (a * c.x + b * c.y + cc * c.z + d) / len;
            if (dist < -(double)radius * 1.001 - 1e-4 * (1 + fabs(d) / len)) return 0;
        }
    return 1;
}

int tg_probe_vertices(tg_context *ctx, const tg_mesh *mesh, float *clip, int32_t *snapped)
{
    mesh_draw d;
    if (begin_draw(&d, ctx, mesh) != 0) return -1;
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        transform_vertex(&d, i);
        for (int k = 0; k < 4; k++) clip[4 * i + (size_t)k] = d.cache[i].clip.v[k];
        snapped[2 * i] = d.cache[i].code ? INT32_MIN : d.cache[i].sx;
        snapped[2 * i + 1] = d.cache[i].code ? INT32_MIN : d.cache[i].sy;
    }
    return 0;
}
