/* The library's own entry points beyond the public API (3dgen/render.h),
 * for src/scene (a tube's chunks: grids, copies made as a batch is drawn,
 * occlusion culling) and the tests. Not installed, and no promise of
 * stability: they follow the renderer. */
#ifndef TG_RENDER_INTERNAL_H
#define TG_RENDER_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "3dgen/render.h"

/* ---- memory (context.c) ---- */
/* A block kept from draw to draw. */
typedef struct tg_scratch { void *data; size_t capacity; } tg_scratch;
/* A block of at least `need` bytes in s, from a: the old one if it is large
 * enough, else a new one, whose contents are undefined. 0, or -1 (out of
 * memory: s is unchanged). */
int tg_scratch_reserve(tg_scratch *s, const tg_allocator *a, size_t need);
/* The same, a new block all zero bytes (tg_alloc_zeroed). */
int tg_scratch_reserve_zeroed(tg_scratch *s, const tg_allocator *a, size_t need);
/* A block kept in the context from frame to frame for its caller (the
 * scene's frame mesh), from ctx->allocator, freed with the context; NULL
 * out of memory. */
tg_scratch *tg_caller_scratch(tg_context *ctx);

/* ---- a tube's chunks (fast/draw.c) ---- */
/* A part of a mesh that is a grid: `rings` rings of `sides` vertices
 * from first_vertex, and from first_triangle the quads between
 * consecutive rings, two triangles each, (a, b, c) and (a, c, d) for a =
 * ring r side k, b = ring r side k + 1 (side 0 after the last), c = ring
 * r + 1 side k + 1, d = ring r + 1 side k, ring by ring and side by side:
 * a tube's strips. The mesh's indices there must be exactly those: they are
 * not read when the draw is batched (the same pixels, less memory read). */
int tg_draw_grid_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, int sides, size_t rings,
                      size_t first_triangle);
/* Quads left out of every strip of a grid: sides first, first + 1, ...,
 * first + count - 1 (counted on past the last side from side 0). */
typedef struct tg_quad_arc { size_t first, count; } tg_quad_arc;
/* The same for a grid whose vertices all lie within `radius` of `centre`:
 * where that sphere is inside the clip volume (tg_sphere_inside), its
 * vertices are not tested against the clip planes one by one (the same
 * pixels, less work). The quads of `left_out` (count 0: none) are not
 * drawn at all, nor counted as submitted, and the ring vertices only they
 * use are not transformed: for a caller that knows they could only be
 * culled or hidden (the far side of a tube seen from outside). */
int tg_draw_grid_part_bounded(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, int sides, size_t rings,
                              size_t first_triangle, tg_vec3 centre, float radius, tg_quad_arc left_out);
/* A part whose vertices and triangles are not written yet: fill(data, job)
 * writes them (and nothing another fill reads or writes) before they are
 * read, and returns how many of the part's triangles it wrote, from the
 * first on (at most triangle_count: the rest are not drawn). In a batch
 * the fills run when it is drawn, on the executor's threads, so that a
 * frame's copying is shared out too; otherwise at once. */
typedef struct tg_fill { size_t (*run)(void *data, size_t job); void *data; size_t job; } tg_fill;
int tg_draw_mesh_part_filled(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                             size_t first_triangle, size_t triangle_count, tg_fill fill);
/* For the determinism checks: runs the vertex stage of ctx over a mesh and
 * writes each vertex's clip coordinates (4 floats) and snapped window
 * position (2 int32, both INT32_MIN when the vertex needs clipping), by the
 * very code tg_draw_mesh uses. 0, or -1 out of memory. */
int tg_probe_vertices(tg_context *ctx, const tg_mesh *mesh, float *clip, int32_t *snapped);

/* ---- batches and occlusion culling (fast/batch.c, fast/occlusion.c) ---- */
/* The batches drawn so far (each flush), for a caller that summarises
 * the depth buffer after each (tg_occlusion_summarise); the second and
 * later set-up rounds of batches (a grid part that ran out of room). */
size_t tg_batches_drawn(const tg_context *ctx);
size_t tg_batch_rounds(const tg_context *ctx);
/* Occlusion culling for chunks drawn nearest first: forget the summary
 * (at the start of a frame), summarise the depth buffer as it is now, and
 * ask whether a sphere's contents would fail the depth test everywhere
 * (1: drawing it could not change a pixel). */
void tg_occlusion_begin(tg_context *ctx);
void tg_occlusion_refresh(tg_context *ctx);
/* The same without drawing what a batch holds first: a summary of what is
 * drawn so far, for a caller that has just seen a batch drawn. */
void tg_occlusion_summarise(tg_context *ctx);
int tg_sphere_occluded(const tg_context *ctx, tg_vec3 centre, float radius);
/* 1 if every point within `radius` of `centre`, taken through the vertex
 * stage's float arithmetic, lands inside all the clip planes (the near and
 * far planes and the guard band): no vertex there needs clipping. */
int tg_sphere_inside(const tg_context *ctx, tg_vec3 centre, float radius);

#endif
