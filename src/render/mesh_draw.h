/* The vertex cache of a mesh draw, shared by assembly (assemble.c), the
 * cache itself (cache.c) and the parallel path (bands.c). Internal. */
#ifndef TG_MESH_DRAW_H
#define TG_MESH_DRAW_H

#include "pipeline.h"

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

typedef struct mesh_draw {
    tg_context *ctx;
    const tg_mesh *mesh;
    tg_transform xf;
    tg_clip_planes planes;
    cached_vertex *cache;
    unsigned generation;   /* nonzero: transform vertices when first used */
} mesh_draw;



/* cache.c */
int tg_begin_draw(mesh_draw *d, tg_context *ctx, const tg_mesh *mesh);
unsigned tg_next_generation(tg_context *ctx);
void tg_cache_transform(mesh_draw *d, size_t vertex);
/* Lights the faces (TG_FACE_*) of a vertex not yet lit; 0 if any asked for is not finite. */
int tg_cache_light(mesh_draw *d, uint32_t vertex, int faces);
/* The vertex stage over [first, end), in parallel blocks. */
void tg_cache_transform_range(mesh_draw *d, size_t first, size_t end);
void tg_run_tasks(const tg_context *ctx, size_t n, tg_task_fn fn, void *data);
int tg_is_finite_vertex(const tg_clip_vertex *v);

/* bands.c: 0 if the parallel path is not to be used here. */
int tg_use_batches(const tg_context *ctx);
/* Adds the triangles to the context's batch (drawn now unless a batch is
 * open); sparse: only the vertices they use are transformed. 0 if the
 * parallel path cannot be used here (out of memory). */
int tg_draw_parallel(mesh_draw *d, size_t first_triangle, size_t triangle_count, size_t v_first, size_t v_end, int sparse);
/* Frees the batch and what it holds (tg_context_free). */
void tg_batch_release(tg_context *ctx);

#endif
