/* The fast path's shared declarations: the vertex cache of a mesh draw
 * (cache.c), the occlusion tests (occlusion.c) and the batch's entry
 * points (batch.c), for the mesh draws (draw.c) and the batch's phases.
 * Internal to src/render/fast/. */
#ifndef TG_MESH_DRAW_H
#define TG_MESH_DRAW_H

#include "../pipeline.h"

/* The vertex stage's results for an indexed mesh, in three arrays by what
 * reads them. At full detail a tube has a million vertices and most of its
 * two million triangles cover no pixel centre: set-up then streams through
 * 16 bytes per vertex, not a whole cache line.
 *
 *   screen: what set-up reads, for every triangle;
 *   depth:  window depth and 1/w, for the triangles that cover a pixel
 *           centre (the occlusion test, then their attributes);
 *   lit:    the lit colours, only for vertices of triangles that are drawn
 *           (from outside, most of the tube never is).
 *
 * The clip-space position is not kept: the rare triangle that must be
 * clipped recomputes it, by the same function, so the bits are the same.
 * Each entry is valid for the draw whose number it holds. */
typedef struct screen_vertex {
    int32_t sx, sy;        /* snapped window position, when code == 0 */
    unsigned code;         /* outcode against the clip planes */
    unsigned generation;   /* transformed in the draw with this number */
} screen_vertex;

typedef struct window_depth {
    double z, inv_w;       /* window depth and 1/w (tg_to_window's), when the screen entry's code is 0 */
} window_depth;

typedef struct lit_vertex {
    float color[2][4];     /* front and back rgba, once lit */
    unsigned generation;   /* lit and bad belong to this draw */
    int lit;               /* TG_FACE_* bits of the colours computed */
    int bad;               /* TG_FACE_* bits of colours that are not finite */
} lit_vertex;

typedef struct mesh_draw {
    tg_context *ctx;
    const tg_mesh *mesh;
    tg_transform xf;
    tg_clip_planes planes;
    screen_vertex *screen;
    window_depth *depth;
    lit_vertex *lit;
    /* The batch: whether vertex v is wanted lit for its front face
     * (wanted[2 v]) and its back face (wanted[2 v + 1]), set to 1 by the
     * set-up tasks (several may want one vertex: each writes the same 1, a
     * plain store, where one byte for both faces would need a locked OR),
     * cleared again by the lighting task whose block holds it. */
    _Atomic unsigned char *wanted;
    unsigned generation;   /* this draw's (or batch's) number */
} mesh_draw;

/* Has vertex i gone through the vertex stage in this draw? */
static inline int tg_cache_has(const mesh_draw *d, size_t i) { return d->screen[i].generation == d->generation; }



/* cache.c. tg_begin_draw reserves the cache's arrays for the mesh, and
 * they move when they grow (tg_cache_must_grow): a batch that points into
 * them is to be drawn first (tg_flush_batch). */
int tg_cache_must_grow(const tg_context *ctx, size_t vertices);
int tg_begin_draw(mesh_draw *d, tg_context *ctx, const tg_mesh *mesh);
/* A fresh draw number (ctx->internal made already: tg_begin_draw, tg_internal). */
unsigned tg_next_generation(tg_context *ctx);
/* Frees the arrays (tg_context_free). */
void tg_cache_release(tg_context *ctx);
void tg_cache_transform(mesh_draw *d, size_t vertex);
/* The same for [first, end), all of them (those done already again, to the same bits). */
void tg_cache_transform_block(mesh_draw *d, size_t first, size_t end);
/* The vertex stage's numbers for the n <= TG_VERTEX_RUN vertices from
 * first, into *out instead of the cache (sx, sy, z and inv_w where code is
 * 0): the same bits as tg_cache_transform gives each. */
typedef struct screen_run {
    unsigned code[TG_VERTEX_RUN];
    int32_t sx[TG_VERTEX_RUN], sy[TG_VERTEX_RUN];
    double z[TG_VERTEX_RUN], inv_w[TG_VERTEX_RUN];
} screen_run;
/* inside: the caller knows every one of the vertices is inside the clip
 * planes (tg_sphere_inside), so their codes are 0 without a test, and that
 * tg_window_within_snap_limit holds (tg_window_snapped_inside). */
void tg_cache_transform_run(const mesh_draw *d, size_t first, size_t n, int inside, screen_run *out);
/* Lights the faces (TG_FACE_*) of a vertex not yet lit; 0 if any asked for is not finite. */
int tg_cache_light(mesh_draw *d, uint32_t vertex, int faces);
/* The same for many vertices (faces[k] for vertices[k]), lit in runs;
 * scratch: room for 4 n uint32_t. */
void tg_cache_light_many(mesh_draw *d, const uint32_t *vertices, const unsigned char *faces, size_t n, uint32_t *scratch);
/* The colours of vertices[0, n) for one face (TG_FACE_*), as those two
 * would store them, into colors[k]; bad[k] = 1 where one is not finite. */
void tg_cache_light_into(const mesh_draw *d, const uint32_t *vertices, size_t n, int face, float (*colors)[4],
                         unsigned char *bad);
/* The vertex's lighting record, reset if it belongs to an earlier draw. */
lit_vertex *tg_cache_lit(mesh_draw *d, uint32_t vertex);
/* Clip coordinates and colours of a vertex (lit for both faces), for clipping. */
void tg_cache_clip_vertex(mesh_draw *d, uint32_t vertex, tg_clip_vertex *out);
/* The attributes of a set-up triangle: its vertices' depth and 1/w
 * (z[k], inv_w[k] for idx[k]) and their lit colours. */
void tg_set_up_colors(mesh_draw *d, tg_triangle *t, const uint32_t idx[3], const double z[3], const double inv_w[3],
                      const int order[3], int front);
/* Its clip coordinates alone (the vertex stage's own numbers, again). */
void tg_cache_position(const mesh_draw *d, size_t vertex, tg_clip_vertex *out);
/* The vertex stage over [first, end), in parallel blocks. */
void tg_cache_transform_range(mesh_draw *d, size_t first, size_t end);
void tg_run_tasks(const tg_context *ctx, size_t n, tg_task_fn fn, void *data);

/* occlusion.c: whether occlusion culling runs with this state (fragments
 * not watched one by one, the depth test on, triangles filled); 1 if the
 * summary shows that every fragment of a triangle with this box (pixels,
 * rows) and nearest window depth would fail the depth test; the tiles a
 * triangle is about to write in rows [first_row, last_row] marked to be
 * read again; the summary's memory freed (tg_context_free). */
int tg_occlusion_usable(const tg_context *ctx);
int tg_box_hidden(const tg_context *ctx, int x0, int x1, int r0, int r1, double z_min);
void tg_occlusion_mark(const tg_context *ctx, const tg_triangle *t, int first_row, int last_row);
void tg_occlusion_release(tg_context *ctx);
/* batch.c: 0 if triangles are to be drawn one at a time here instead. */
int tg_use_batches(const tg_context *ctx);
/* Adds the triangles to the context's batch (drawn now unless a batch is
 * open). 0 if the batched path cannot be used here (out of memory). */
int tg_draw_batched(mesh_draw *d, size_t first_triangle, size_t triangle_count, size_t v_first, size_t v_end,
                    const tg_fill *fill);
/* The same for the strips between `rings` rings of `sides` vertices from
 * first_vertex (tg_draw_grid_part), 3 <= sides <= TG_GRID_MAX_SIDES. */
#define TG_GRID_MAX_SIDES 512
int tg_draw_batched_grid(mesh_draw *d, size_t first_vertex, size_t sides, size_t rings, size_t first_triangle,
                         int inside, tg_quad_arc left_out);
/* Frees the batch and what it holds (tg_context_free). */
void tg_batch_release(tg_context *ctx);

#endif
