/* Stage 6d: the parallel path, with more than one thread.
 *
 * A batch of triangles is set up in submission order on the caller's thread;
 * the vertex colours it needs are then lit in parallel, each vertex by one
 * task; then the image is cut into bands of rows, one task each, and every
 * band draws the batch's triangles in submission order. A pixel belongs to
 * one band and sees its triangles in the same order as on one thread, so the
 * image is bit-identical for any thread count. A frame's chunks share one
 * batch (tg_begin_batch), so the threads are woken once per batch. */
#include <stdlib.h>
#include <string.h>

#include "mesh_draw.h"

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
    for (size_t i = task * LIGHT_BLOCK; i < end; i++) tg_cache_light(b->d, b->to_light[i], b->faces[i]);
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
        if (d->cache[idx[k]].generation != d->generation) tg_cache_transform(d, idx[k]);
    const cached_vertex *v[3] = {&d->cache[idx[0]], &d->cache[idx[1]], &d->cache[idx[2]]};
    if (v[0]->code & v[1]->code & v[2]->code) return;
    if (v[0]->code | v[1]->code | v[2]->code) {  /* clipped: lit now, as its colours are cut with it */
        for (int k = 0; k < 3; k++) tg_cache_light(d, idx[k], TG_FACE_FRONT | TG_FACE_BACK);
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
    tg_run_tasks(ctx, (b->light_count + LIGHT_BLOCK - 1) / LIGHT_BLOCK, light_block, b);
    for (size_t i = 0; i < b->light_count; i++) b->d->cache[b->to_light[i]].queued = 0;
    batch_attributes(b);
    tg_run_tasks(ctx, (size_t)(ctx->fb->height + BAND_ROWS - 1) / BAND_ROWS, raster_band, b);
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
int tg_draw_parallel(mesh_draw *d, size_t first_triangle, size_t triangle_count, size_t v_first, size_t v_end)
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
    ctx->batch_generation = tg_next_generation(ctx);
    ctx->batch_positions = NULL;
}

void tg_flush_batch(tg_context *ctx)
{
    tg_scratch *s = &ctx->batch_scratch;
    if (!ctx->batch_open || !s->data || !((batch *)s->data)->count) return;
    batch *b = context_batch(ctx);
    if (b) flush_batch(b);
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

int tg_use_parallel(const tg_context *ctx)
{
    return ctx->executor.run && ctx->executor.threads > 1 && !ctx->probe && !ctx->slow && ctx->polygon_mode == TG_FILL;
}

