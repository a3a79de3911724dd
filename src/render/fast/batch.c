/* The batched path (batch.h): draws collected as parts in the context's
 * batch, and the batch drawn phase by phase (flush_batch), on any number of
 * threads. */
#include <stdlib.h>
#include <string.h>

#include "batch.h"

/* Phase 1's task: one part's triangles set up into its slots. */
static void set_up_part(void *data, size_t task)
{
    batch *b = data;
    part *p = &b->parts[b->first_part + task];
    item *out = b->items + p->slot;
    p->items = p->grid_sides ? tg_batch_set_up_grid(b->d, p, out) : tg_batch_set_up_indexed(b, p, out);
}

/* The share of the triangles it tried that a grid part kept; the largest
 * of a batch gives the next batch's grid parts their room. */
static double kept_share(const part *p)
{
    size_t tried = p->stopped ? 2 * p->stop : p->count;
    return tried ? (double)p->items / (double)tried : 0.0;
}

static double larger_kept(double kept, const part *p)
{
    double share = kept_share(p);
    return share > kept ? share : kept;
}

/* Phases 3-5 for parts [first_part, end_part), set up and lit. */
static void draw_set_up(batch *b)
{
    const tg_context *ctx = b->d->ctx;
    tg_batch_clip(b);
    int stripes = (ctx->fb->height + STRIPE_ROWS - 1) / STRIPE_ROWS;
    b->stripes = tg_batch_prepare_bins(b, stripes) == 0 ? stripes : 0;
    tg_run_tasks(ctx, b->end_part - b->first_part, tg_batch_colour_part, b);
    tg_batch_draw_stripes(b, stripes);
}

/* The end of the parts from first_part on that can be drawn now: up to and
 * including the first grid part that ran out of room. */
static size_t drawable_end(const batch *b)
{
    for (size_t i = b->first_part; i < b->part_count; i++)
        if (b->parts[i].grid_sides && b->parts[i].stopped) return i + 1;
    return b->part_count;
}

/* A grid part that ran out of room, its items drawn, becomes the quads it
 * did not set up, and these are set up and lit, in the slots kept free at
 * the batch's end (b->spare): all of them fit there. */
static void set_up_the_rest(batch *b, size_t index)
{
    part *p = &b->parts[index];
    size_t n = p->grid_sides, quad = p->first_quad + p->stop;  /* from the part's first strip */
    size_t strips = quad / n;
    p->first_triangle += 2 * n * strips;
    p->v_first += n * strips;
    p->grid_strips -= strips;
    p->first_quad = quad % n;
    p->count = 2 * (n * p->grid_strips - p->first_quad);
    p->slot = b->slots_used, p->room = BATCH - b->slots_used;
    b->first_part = index;
    set_up_part(b, 0);
}

/* The share the next batch's grid parts are given room for: the largest
 * kept in this batch, or, if that is less, three quarters of the last
 * estimate, because the next batch may be nearer (inside the tube, a frame
 * draws its nearest chunks, keeping most triangles, after its farthest). */
static double grid_estimate(double last, double now)
{
    return now > 0.75 * last ? now : 0.75 * last;
}

/* The batch's phases. A grid part's room can run out (grid_room): then the
 * parts up to it are drawn, the rest of it is set up alone, and the parts
 * from it to the next one that ran out are drawn, and so on. Each triangle
 * is still drawn once and in order, so the pixels are the same for any
 * rooms. */
static void flush_batch(batch *b)
{
    if (!b->part_count) return;
    const tg_context *ctx = b->d->ctx;
    tg_batch_vertices(b);
    b->first_part = 0;
    tg_run_tasks(ctx, b->part_count, set_up_part, b);
    double kept = -1.0;  /* the largest share kept, if the batch has grid parts */
    for (size_t i = 0; i < b->part_count; i++)
        if (b->parts[i].grid_sides) kept = larger_kept(kept, &b->parts[i]);
    tg_batch_light(b);
    for (;;) {
        b->end_part = drawable_end(b);
        draw_set_up(b);
        size_t last = b->end_part - 1;
        if (!b->parts[last].grid_sides || !b->parts[last].stopped) break;
        set_up_the_rest(b, last);
        kept = larger_kept(kept, &b->parts[last]);
        b->d->ctx->internal->batch_rounds++;  /* the caller's context: no task runs now */
    }
    if (kept >= 0) b->grid_kept = grid_estimate(b->grid_seen ? b->grid_kept : 0.0, kept), b->grid_seen = 1;
    b->d->ctx->internal->batches_drawn++;  /* the caller's context: no task runs now */
    b->part_count = 0;
    b->slots_used = 0;
    b->piece_count = 0;
    b->spare = 0;
}

/* The batch lives in the context's batch scratch, so that a frame's chunks
 * (tg_begin_batch) share it and the threads are woken once per phase. */
static batch *context_batch(tg_context *ctx)
{
    size_t head = (sizeof(batch) + 15) / 16 * 16;
    size_t need = head + (size_t)BATCH * sizeof(item);
    tg_context_internal *in = tg_internal(ctx);
    if (!in) return NULL;
    tg_scratch *s = &in->batch_scratch;
    if (s->capacity < need) {  /* the first batch of the context: its arrays are all NULL */
        if (tg_scratch_reserve(s, &ctx->allocator, need) != 0) return NULL;
        memset(s->data, 0, head);
    }
    batch *b = s->data;
    b->items = (item *)((char *)s->data + head);
    b->d = &b->draw;
    return b;
}

static void add_part(batch *b, const mesh_draw *d, size_t first, size_t count, size_t v_first, size_t v_end,
                     size_t room, size_t grid_sides, size_t grid_strips, int inside, tg_quad_arc left_out)
{
    /* Room for the rest of any part that may run out of room, kept free at
     * the batch's end (set_up_the_rest). */
    size_t may_run_out = room < count ? count : 0, spare = may_run_out > b->spare ? may_run_out : b->spare;
    if (b->part_count == MAX_PARTS || b->slots_used + room + spare > BATCH) flush_batch(b), spare = may_run_out;
    b->spare = spare;
    b->draw = *d;
    b->mesh = *d->mesh;
    b->draw.mesh = &b->mesh;
    b->parts[b->part_count++] = (part){.first_triangle = first, .count = count, .v_first = v_first, .v_end = v_end,
                                       .slot = b->slots_used, .room = room, .cull = d->ctx->cull,
                                       .grid_sides = grid_sides, .grid_strips = grid_strips, .left_out = left_out,
                                       .inside = inside};
    b->slots_used += room;
}

/* Is a batch open (tg_begin_batch), so that a draw only adds to it? */
static int batch_open(const tg_context *ctx) { return ctx->internal && ctx->internal->batch_open; }

/* Item slots for a grid part of `count` triangles: twice the largest share
 * kept in the last batch (from outside at full detail, a few in a hundred)
 * and GRID_SPARE more, so that it rarely runs out; all of them until a
 * batch of this frame has been seen. At least 2, so it always advances.
 * From outside a batch then holds some ten times as many triangles, and a
 * frame has a tenth of the phases. */
#define GRID_SPARE 64
static size_t grid_room(const batch *b, size_t count)
{
    if (!b->grid_seen) return count;
    double want = (double)count * b->grid_kept * 2.0 + GRID_SPARE;
    return want < (double)count ? (size_t)want : count;
}

/* Where set-up keeps few of a grid's triangles (from outside at full
 * detail), a batch holds dozens of parts, and parts of twice the strips
 * share out as well while transforming fewer rings twice. Where it keeps many (inside), a batch holds only a few parts, and
 * the smaller ones share out better between the threads. */
#define FEW_KEPT 0.2
static size_t strips_per_part(const batch *b, size_t sides)
{
    size_t strips = GRID_PART / (2 * sides) ? GRID_PART / (2 * sides) : 1;
    return b->grid_seen && b->grid_kept < FEW_KEPT ? 2 * strips : strips;
}

int tg_draw_batched_grid(mesh_draw *d, size_t first_vertex, size_t sides, size_t rings, size_t first_triangle,
                         int inside, tg_quad_arc left_out)
{
    batch *b = context_batch(d->ctx);
    if (!b) return 0;
    if (!batch_open(d->ctx)) b->grid_seen = 0;
    size_t per_part = strips_per_part(b, sides);
    for (size_t r = 0; r + 1 < rings; r += per_part) {
        size_t strips = rings - 1 - r < per_part ? rings - 1 - r : per_part;
        size_t v_first = first_vertex + r * sides;
        size_t count = 2 * sides * strips;
        add_part(b, d, first_triangle + 2 * sides * r, count, v_first, v_first + (strips + 1) * sides,
                 grid_room(b, count), sides, strips, inside, left_out);
    }
    if (!batch_open(d->ctx)) flush_batch(b);
    return 1;
}

/* 0 if the batched path cannot be used (out of memory): draw triangle by triangle. */
int tg_draw_batched(mesh_draw *d, size_t first_triangle, size_t triangle_count, size_t v_first, size_t v_end,
                    const tg_fill *fill)
{
    batch *b = context_batch(d->ctx);
    if (!b) return 0;
    size_t parts = (triangle_count + PART - 1) / PART;
    filled *f = NULL;
    if (fill && (!parts || parts > MAX_PARTS || triangle_count > BATCH)) {  /* no part, or too big for one batch: filled now */
        triangle_count = tg_fill_now(d->ctx, fill, triangle_count), parts = (triangle_count + PART - 1) / PART;
    } else if (fill) {  /* the draw's parts all in this batch, so that they can be cut to what it writes */
        if (b->fill_count == MAX_PARTS || b->part_count + parts > MAX_PARTS || b->slots_used + triangle_count > BATCH)
            flush_batch(b);
        f = &b->fills[b->fill_count++];
        *f = (filled){.fill = *fill, .first_part = b->part_count, .end_part = b->part_count, .first_triangle = first_triangle};
    }
    for (size_t t = first_triangle; t < first_triangle + triangle_count; t += PART) {
        size_t count = first_triangle + triangle_count - t < PART ? first_triangle + triangle_count - t : PART;
        add_part(b, d, t, count, v_first, v_end, count, 0, 0, 0, (tg_quad_arc){0, 0});
    }
    if (f) f->end_part = b->part_count;
    if (!batch_open(d->ctx)) flush_batch(b);
    return 1;
}

/* Out of memory for the context's own part, no batch opens: the draws
 * are then drawn each at once, to the same pixels. */
void tg_begin_batch(tg_context *ctx)
{
    tg_context_internal *in = tg_internal(ctx);
    if (!in || in->batch_open) return;
    in->batch_open = 1;
    in->batch_generation = tg_next_generation(ctx);
    if (in->batch_scratch.data) ((batch *)in->batch_scratch.data)->grid_seen = 0;
    in->batch_positions = NULL;
}

void tg_flush_batch(tg_context *ctx)
{
    const tg_context_internal *in = ctx->internal;
    if (!in || !in->batch_scratch.data || !((batch *)in->batch_scratch.data)->part_count) return;
    batch *b = context_batch(ctx);
    if (b) flush_batch(b);
}

void tg_occlusion_refresh(tg_context *ctx)
{
    if (!tg_occlusion_usable(ctx)) return;
    tg_flush_batch(ctx);  /* what is pending must be in the depth buffer */
    tg_occlusion_summarise(ctx);
}

void tg_end_batch(tg_context *ctx)
{
    if (!batch_open(ctx)) return;
    tg_flush_batch(ctx);
    tg_complete_clear(ctx);  /* a batch with nothing drawn: what follows may read the framebuffer */
    ctx->internal->batch_open = 0;
}

size_t tg_batches_drawn(const tg_context *ctx) { return ctx->internal ? ctx->internal->batches_drawn : 0; }
size_t tg_batch_rounds(const tg_context *ctx) { return ctx->internal ? ctx->internal->batch_rounds : 0; }

void tg_batch_release(tg_context *ctx)
{
    if (!ctx->internal) return;
    tg_scratch *s = &ctx->internal->batch_scratch;
    if (!s->data) return;
    batch *b = s->data;
    free(b->pieces);
    free(b->blocks);
    free(b->bin);
    free(b->fragments);
    free(b->cells);
    free(b->binned);
    tg_release(&ctx->allocator, s->data);
    *s = (tg_scratch){NULL, 0};
}

/* The batched path runs on one thread too (its tasks then run in order on
 * the caller's thread): drawing stripe by stripe keeps the buffers in the
 * cache. Triangle by triangle is for watching fragments one at a time
 * (explain, slow motion) and for outlines. */
int tg_use_batches(const tg_context *ctx)
{
    return !ctx->probe && !ctx->slow && ctx->polygon_mode == TG_FILL;
}
