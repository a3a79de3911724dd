/* The batch's vertex phases (batch.h): phase 0 runs the parts' fills and
 * takes the vertex ranges of the parts that are not grids, merged, through
 * the vertex stage in blocks; phase 2 lights, block by block, the vertices
 * that phase 1 marked wanted, each once. A block is one task's, and no
 * vertex is in two blocks, so the tasks write disjoint entries of the
 * vertex cache. */
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"

#define VERTEX_BLOCK 2048    /* vertices per task */

/* ---- phase 0: vertices ---- */

static int by_first(const void *a, const void *b)
{
    const range *x = a, *y = b;
    return x->first < y->first ? -1 : (x->first > y->first);
}

/* The vertex ranges of the parts that are not grid parts (which do their
 * own vertices), merged (neighbouring chunks share a ring) and cut into
 * blocks: no vertex is in two blocks. 0, or -1 out of memory (*blocks
 * untouched). */
static int blocks_of(const batch *b, range **blocks, size_t *count, size_t *capacity)
{
    range merged[MAX_PARTS];
    size_t n = 0;
    for (size_t i = 0; i < b->part_count; i++)
        if (!b->parts[i].grid_sides) merged[n++] = (range){b->parts[i].v_first, b->parts[i].v_end};
    qsort(merged, n, sizeof *merged, by_first);
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (m && merged[i].first <= merged[m - 1].end) {
            if (merged[i].end > merged[m - 1].end) merged[m - 1].end = merged[i].end;
        } else {
            merged[m++] = merged[i];
        }
    }
    size_t need = 0;
    for (size_t i = 0; i < m; i++) need += (merged[i].end - merged[i].first + VERTEX_BLOCK - 1) / VERTEX_BLOCK;
    if (need > *capacity) {
        range *p = realloc(*blocks, need * sizeof *p);
        if (!p) return -1;
        *blocks = p;
        *capacity = need;
    }
    *count = 0;
    for (size_t i = 0; i < m; i++)
        for (size_t v = merged[i].first; v < merged[i].end; v += VERTEX_BLOCK)
            (*blocks)[(*count)++] = (range){v, v + VERTEX_BLOCK < merged[i].end ? v + VERTEX_BLOCK : merged[i].end};
    return 0;
}

/* Phase 0's and phase 2's blocks. Out of memory, the caller's thread
 * transforms the vertices now, and lighting goes by the parts' ranges. */
static void vertex_blocks(batch *b)
{
    b->blocks_ok = blocks_of(b, &b->blocks, &b->block_count, &b->block_capacity) == 0;
    if (!b->blocks_ok) {
        b->block_count = 0;
        for (size_t i = 0; i < b->part_count; i++)
            if (!b->parts[i].grid_sides)
                for (size_t v = b->parts[i].v_first; v < b->parts[i].v_end; v++)
                    if (!tg_cache_has(b->d, v)) tg_cache_transform(b->d, v);
    }
}

static void run_fill(void *data, size_t task)
{
    filled *f = &((batch *)data)->fills[task];
    f->written = f->fill.run(f->fill.data, f->fill.job);
}

/* The fills, then their parts cut to the triangles they wrote. */
static void run_fills(batch *b)
{
    tg_run_tasks(b->d->ctx, b->fill_count, run_fill, b);
    for (size_t i = 0; i < b->fill_count; i++) {
        const filled *f = &b->fills[i];
        size_t end = f->first_triangle + f->written;
        for (size_t k = f->first_part; k < f->end_part; k++) {
            part *p = &b->parts[k];
            size_t count = p->first_triangle >= end ? 0 : (end - p->first_triangle < p->count ? end - p->first_triangle : p->count);
            b->d->ctx->stats.submitted -= p->count - count;  /* the caller's context: no task runs now */
            p->count = count;
        }
    }
    b->fill_count = 0;
}

static void transform_block(void *data, size_t task)
{
    batch *b = data;
    mesh_draw *d = b->d;
    tg_cache_transform_block(d, b->blocks[task].first, b->blocks[task].end);
}

void tg_batch_vertices(batch *b)
{
    run_fills(b);
    vertex_blocks(b);
    tg_run_tasks(b->d->ctx, b->block_count, transform_block, b);
}

/* ---- phase 2: lighting ---- */

/* The wanted vertices of [first, end), lit (LIGHT_GROUP at a time, for
 * the lighting's runs) and their wants cleared. */
#define LIGHT_GROUP 256
static void light_wanted(mesh_draw *d, size_t first, size_t end)
{
    uint32_t vertices[LIGHT_GROUP], scratch[4 * LIGHT_GROUP];
    unsigned char faces[LIGHT_GROUP];
    size_t n = 0;
    for (size_t v = first; v < end; v++) {
        _Atomic unsigned char *w = &d->wanted[2 * v];  /* the phases are apart: the pool's lock orders them */
        int want = (atomic_load_explicit(&w[0], memory_order_relaxed) ? TG_FACE_FRONT : 0) |
                   (atomic_load_explicit(&w[1], memory_order_relaxed) ? TG_FACE_BACK : 0);
        if (!want) continue;
        atomic_store_explicit(&w[0], 0, memory_order_relaxed);
        atomic_store_explicit(&w[1], 0, memory_order_relaxed);
        vertices[n] = (uint32_t)v, faces[n++] = (unsigned char)want;
        if (n == LIGHT_GROUP) tg_cache_light_many(d, vertices, faces, n, scratch), n = 0;
    }
    tg_cache_light_many(d, vertices, faces, n, scratch);
}

static void light_block(void *data, size_t task)
{
    batch *b = data;
    light_wanted(b->d, b->blocks[task].first, b->blocks[task].end);
}

/* Without phase 0's blocks (out of memory): the parts' ranges, here. */
static void light_unblocked(batch *b)
{
    for (size_t i = 0; i < b->part_count; i++)
        if (!b->parts[i].grid_sides) light_wanted(b->d, b->parts[i].v_first, b->parts[i].v_end);
}

void tg_batch_light(batch *b)
{
    if (b->blocks_ok) tg_run_tasks(b->d->ctx, b->block_count, light_block, b);
    else light_unblocked(b);
}
