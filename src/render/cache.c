/* Stage 2 for meshes: the vertex cache. Each vertex of a draw goes through
 * the vertex stage once (positions eagerly in parallel blocks, or when first
 * used), and its colours are lit only for the faces that show. */
#include <stdlib.h>
#include <string.h>

#include "mesh_draw.h"

static int reserve_scratch(tg_context *ctx, size_t vertices)
{
    if (vertices > (size_t)-1 / sizeof(cached_vertex)) return -1;
    size_t need = vertices * sizeof(cached_vertex);
    if (need <= ctx->scratch.capacity) return 0;
    tg_flush_batch(ctx);  /* a pending batch points into the cache about to move */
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

void tg_cache_transform(mesh_draw *d, size_t i)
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
int tg_cache_light(mesh_draw *d, uint32_t i, int faces)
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

/* The vertex stage in blocks of vertices, one task each. */
#define VERTEX_BLOCK 4096
typedef struct { mesh_draw *d; size_t first, end; } vertex_job;

static void transform_block(void *data, size_t task)
{
    vertex_job *job = data;
    size_t begin = job->first + task * VERTEX_BLOCK, end = begin + VERTEX_BLOCK < job->end ? begin + VERTEX_BLOCK : job->end;
    for (size_t i = begin; i < end; i++)
        if (job->d->cache[i].generation != job->d->generation) tg_cache_transform(job->d, i);
}

/* A fresh draw number; when the counter wraps, every old number is forgotten. */
unsigned tg_next_generation(tg_context *ctx)
{
    if (++ctx->draw_generation == 0) {
        memset(ctx->scratch.data, 0, ctx->scratch.capacity);
        ctx->draw_generation = 1;
    }
    return ctx->draw_generation;
}

void tg_run_tasks(const tg_context *ctx, size_t n, tg_task_fn fn, void *data)
{
    if (ctx->executor.run && n > 1) {
        ctx->executor.run(ctx->executor.pool, n, fn, data);
        return;
    }
    for (size_t i = 0; i < n; i++) fn(data, i);
}

/* Scratch for the vertex cache, the matrices and the planes of one draw. */
int tg_begin_draw(mesh_draw *d, tg_context *ctx, const tg_mesh *mesh)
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


void tg_cache_transform_range(mesh_draw *d, size_t first, size_t end)
{
    vertex_job job = {d, first, end};
    tg_run_tasks(d->ctx, (end - first + VERTEX_BLOCK - 1) / VERTEX_BLOCK, transform_block, &job);
}
