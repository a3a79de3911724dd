/* The batch's phase 5 (batch.h): pixels. The triangles to draw are sorted
 * into stripes of STRIPE_ROWS rows, in submission order, and each stripe is
 * drawn by one task, so that its part of the depth and colour buffers stays
 * in the core's cache and a pixel meets its triangles in the same order on
 * any number of threads. */
#include <stdlib.h>
#include <string.h>

#include "batch.h"

/* Calls fn(b, triangle, key) for every triangle of a part to draw, in order. */
static void each_triangle_of(batch *b, size_t part_index, void (*fn)(batch *, const tg_triangle *, size_t), size_t key)
{
    const part *p = &b->parts[part_index];
    for (size_t k = 0; k < p->items; k++) {
        const item *it = &b->items[p->slot + k];
        if (it->kind == SET_UP || it->kind == READY) fn(b, &it->t, key);
        else if (it->kind == CLIPPED)
            for (size_t j = 0; j < it->pieces; j++) fn(b, &b->pieces[it->piece0 + j], key);
    }
}

/* Binning, in three steps: each part counts its triangles per stripe (in
 * phase 4, in parallel), the counts become places in the stripes' lists
 * (here, in order: stripe by stripe, part by part), and each part files its
 * triangles there (in parallel). A stripe's list is thus in submission order. */
static void count_triangle(batch *b, const tg_triangle *t, size_t part_index)
{
    size_t *row = b->cells + part_index * (size_t)b->stripes;
    for (int s = t->min_row / STRIPE_ROWS; s <= t->max_row / STRIPE_ROWS; s++) row[s]++;
}

void tg_batch_count_part(batch *b, size_t part_index)
{
    memset(b->cells + part_index * (size_t)b->stripes, 0, (size_t)b->stripes * sizeof *b->cells);
    each_triangle_of(b, part_index, count_triangle, part_index);
}

static void file_triangle(batch *b, const tg_triangle *t, size_t part_index)
{
    size_t *row = b->cells + part_index * (size_t)b->stripes;
    for (int s = t->min_row / STRIPE_ROWS; s <= t->max_row / STRIPE_ROWS; s++) b->binned[row[s]++] = t;
}

static void file_part(void *data, size_t task)
{
    size_t i = ((batch *)data)->first_part + task;
    each_triangle_of(data, i, file_triangle, i);
}

/* Room for the counts of phase 4: 0, or -1 out of memory (then no bins). */
int tg_batch_prepare_bins(batch *b, int stripes)
{
    size_t cells = b->part_count * (size_t)stripes;
    if ((size_t)stripes + 1 > b->bin_slots) {
        size_t *p = realloc(b->bin, ((size_t)stripes + 1) * sizeof *p);
        if (p) b->bin = p;
        size_t *q = realloc(b->fragments, ((size_t)stripes + 1) * sizeof *q);
        if (q) b->fragments = q;
        if (!p || !q) return -1;
        b->bin_slots = (size_t)stripes + 1;
    }
    if (cells > b->cell_capacity) {
        size_t *p = realloc(b->cells, cells * sizeof *p);
        if (!p) return -1;
        b->cells = p;
        b->cell_capacity = cells;
    }
    return 0;
}

/* After phase 4: the places, then the filing. 0, or -1 out of memory. */
static int bin_stripes(batch *b)
{
    size_t running = 0, S = (size_t)b->stripes;
    for (size_t s = 0; s < S; s++) {
        b->bin[s] = running;
        for (size_t p = b->first_part; p < b->end_part; p++) {
            size_t n = b->cells[p * S + s];
            b->cells[p * S + s] = running;
            running += n;
        }
    }
    b->bin[S] = running;
    if (running > b->binned_capacity) {
        const tg_triangle **p = realloc(b->binned, running * sizeof *p);
        if (!p) return -1;
        b->binned = p;
        b->binned_capacity = running;
    }
    tg_run_tasks(b->d->ctx, b->end_part - b->first_part, file_part, b);
    return 0;
}

/* Rows [r0, r1] of a triangle drawn, the occlusion tiles under them
 * marked first; returns its fragments there. */
static size_t rasterise_marked(const tg_context *ctx, const tg_triangle *t, int r0, int r1)
{
    tg_occlusion_mark(ctx, t, r0, r1);
    return tg_rasterise_rows(ctx, t, r0, r1);
}

static void raster_stripe(void *data, size_t task)
{
    batch *b = data;
    const tg_context *ctx = b->d->ctx;
    int r0 = (int)task * STRIPE_ROWS;
    size_t fragments = 0;
    tg_clear_pending_rows(ctx, r0, r0 + STRIPE_ROWS);  /* the frame's first batch: its rows, now in the cache */
    for (size_t i = b->bin[task]; i < b->bin[task + 1]; i++)
        fragments += rasterise_marked(ctx, b->binned[i], r0, r0 + STRIPE_ROWS - 1);
    b->fragments[task] = fragments;
}

/* Without memory for the bins: every stripe task walks all triangles. */
static void raster_in_stripe(batch *b, const tg_triangle *t, size_t stripe)
{
    int r0 = (int)stripe * STRIPE_ROWS;
    if (t->max_row >= r0 && t->min_row <= r0 + STRIPE_ROWS - 1) rasterise_marked(b->d->ctx, t, r0, r0 + STRIPE_ROWS - 1);
}

static void raster_stripe_unbinned(void *data, size_t task)
{
    batch *b = data;
    tg_clear_pending_rows(b->d->ctx, (int)task * STRIPE_ROWS, (int)(task + 1) * STRIPE_ROWS);
    for (size_t i = b->first_part; i < b->end_part; i++) each_triangle_of(b, i, raster_in_stripe, task);
}

/* After phase 4 (the parts' counts): the triangles filed and the stripes
 * drawn, or, without memory for the bins, every stripe walking all
 * triangles. The frame's counts are the caller's context's: no task runs
 * when they are added. */
void tg_batch_draw_stripes(batch *b, int stripes)
{
    const tg_context *ctx = b->d->ctx;
    tg_context *owner = b->d->ctx;
    if (b->stripes && bin_stripes(b) == 0) {
        tg_run_tasks(ctx, (size_t)stripes, raster_stripe, b);
        for (size_t i = b->first_part; i < b->end_part; i++) owner->stats.drawn += b->parts[i].drawn;
        for (int s = 0; s < stripes; s++) owner->stats.fragments += b->fragments[s];
    } else {
        tg_run_tasks(ctx, (size_t)stripes, raster_stripe_unbinned, b);  /* uncounted */
    }
    tg_clear_pending_done(owner);  /* every stripe's task has cleared its rows */
}
