/* The library's own part of a context (tg_context.internal, opaque to
 * callers, include/3dgen/render.h): the fast path's memory and numbers,
 * the deferred clear, the caller's scratch. Made, all zero, on the first
 * call that needs it (tg_internal), and freed by tg_context_free. A
 * function given a const context reads it through ctx->internal, which is
 * NULL before then: nothing cached, pending or summarised. Internal to
 * src/render/. */
#ifndef TG_RENDER_STATE_H
#define TG_RENDER_STATE_H

#include "internal.h"

/* Occlusion culling's summary of the depth buffer (fast/occlusion.c). */
typedef struct tg_occlusion {
    uint32_t *tile_max;      /* farthest stored depth per tile, row-major */
    uint8_t *dirty;          /* per tile: written since it was summarised (or NULL) */
    int cols, rows;
    size_t dirty_stride;     /* bytes from one row of tiles to the next in dirty: whole cache
                                lines, so that threads drawing neighbouring stripes never share one */
    size_t capacity;
    int valid;               /* describes this frame's depth buffer (or an older state of it) */
} tg_occlusion;

struct tg_context_internal {
    tg_scratch scratch;          /* the vertex cache's arrays (fast/cache.c) */
    unsigned draw_generation;    /* numbers the draws, for the vertex cache */
    tg_scratch batch_scratch;    /* the batch and its set-up triangles (fast/batch.c) */
    int batch_open;              /* tg_begin_batch: draws share one batch */
    unsigned batch_generation;
    const float *batch_positions;/* the mesh the batch's vertex cache holds */
    size_t batches_drawn;        /* counts the batches drawn (flushed), for a caller's summaries */
    size_t batch_rounds;         /* counts the second and later set-up rounds of batches (tests) */
    tg_occlusion occlusion;
    int clear_pending;           /* tg_clear's, to the colour below, not yet done */
    tg_color clear_color;
    tg_scratch caller_scratch;   /* kept from frame to frame for the caller (tg_caller_scratch) */
};

/* context.c: ctx's own part, made on first use; NULL out of memory. */
tg_context_internal *tg_internal(tg_context *ctx);
/* Frees the caller's scratch and the part itself (tg_context_free, once
 * the fast path has freed its memory). */
void tg_internal_release(tg_context *ctx);

#endif
