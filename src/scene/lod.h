/* What the parts of tg_render_chunks share (lod.c draws the chunks in
 * view, nearest first; lod_detail.c chooses how much of each to draw,
 * lod_mesh.c copies that much into the frame's own mesh, far_arcs.c
 * leaves out the far side at full detail). Internal to src/scene/. */
#ifndef TG_SCENE_LOD_H
#define TG_SCENE_LOD_H

#include <stddef.h>
#include <stdint.h>

#include "3dgen/scene.h"
#include "../render/internal.h"

/* How much of a chunk to draw: every side_step-th vertex of its rings, and
 * every ring_step-th ring (its first and last rings always). */
typedef struct { int side_step, ring_step; } lod_detail;

/* Drawing order: nearest chunk first, so that occlusion culling has walls
 * in the depth buffer to test the farther chunks against. The marks stay
 * last, as the thesis draws them after the wall. Ties go by index, so the
 * order is a function of the view alone. */
typedef struct { double distance; size_t index; } chunk_order;

/* lod.c: the chunks in view of ctx's matrices (of those whose winding is
 * `winding`, or all for 0) into order, in drawing order: the wall's, its
 * caps and the junctions' pieces nearest first (the first *wall_chunks),
 * then the marks'; returns how many. */
size_t tg_chunks_in_order(const tg_context *ctx, const tg_tube *t, int winding, chunk_order *order, size_t *wall_chunks);

/* The frame's own mesh: the vertices each drawn chunk uses, copied side by
 * side (a coarse chunk uses every 8th vertex of every 2nd ring: reaching
 * them in the tube's arrays would cost a cache miss each, in the vertex
 * stage and again in triangle setup), and their triangles. Sized before the
 * first draw and never moved, as a batch keeps pointers into it until
 * tg_end_batch. */
typedef struct frame_mesh {
    const tg_mesh *tube;
    float *positions, *normals, *colors;
    uint32_t *indices;
    size_t vertices, triangles;  /* used so far */
    tg_mesh mesh;                /* the arrays, as a mesh to draw */
    /* Only while pixels are followed (3dgen explain): the tube vertex each
     * frame vertex is a copy of, so that a fragment of the frame's mesh can
     * be told as the tube's (tg_frame_mesh_probes). NULL otherwise. */
    uint32_t *source;
} frame_mesh;

/* The frame vertex `to` is a copy of tube vertex `from` (for explain). */
static inline void tg_frame_source(frame_mesh *f, size_t from, size_t to)
{
    if (f->source) f->source[to] = (uint32_t)from;
}

/* A chunk's copy, made when its batch is drawn (tg_draw_mesh_part_filled):
 * the chunks of a batch are copied side by side on the executor's threads,
 * each into the room tg_draw_chunk_coarse set aside for it. */
typedef struct chunk_copy {
    size_t chunk, v0, t0;
    int inner_culled;    /* drawn with the inner face culled (inner_wall.c) */
} chunk_copy;

typedef struct copy_list {
    const tg_tube *t;
    const lod_detail *details;
    frame_mesh *f;
    chunk_copy *copies;  /* one per chunk drawn, in order */
    size_t count;
    double eye[3];       /* in the tube's coordinates */
    int reference;       /* the reference path: the far side's quads kept (far_side) */
} copy_list;

/* tg_render_chunks of the chunks whose tg_chunk.winding is `winding`
 * alone (0: all of them), for the facing stage (frame.c). */
int tg_render_chunks_winding(tg_context *ctx, const tg_tube *tube, int lod, int inside, int inner_cull, int winding);

/* The chunks after the wall: the caps (drawn into the frame mesh at their
 * wall's side step, lod_caps.c) and the marks' chunk, a few thousand small
 * quads with their own vertices, copied into the frame mesh as they are.
 * Drawing them from the tube's arrays instead would size the vertex cache
 * for the whole tube, their vertices being its last. */
static inline int tg_chunk_copied_whole(const tg_tube *t, const tg_chunk *c) { return c->first_triangle >= t->wall_triangles; }

/* A marks' chunk: after the wall, and neither a cap nor a junction's piece. */
static inline int tg_chunk_is_marks(const tg_tube *t, const tg_chunk *c)
{
    return tg_chunk_copied_whole(t, c) && !c->cap && !c->junction;
}

/* A chunk of the wall whose rings share their vertices (lod_ok): its
 * triangles are the strips between its rings in the order
 * tg_draw_grid_part draws them (src/model/tube_wall.c), so at full detail the renderer
 * need not read its indices. */
static inline int tg_chunk_is_grid(const tg_tube *t, const tg_chunk *c)
{
    size_t n = (size_t)t->sides, rings = (size_t)c->segments + 1;
    return c->lod_ok && !tg_chunk_copied_whole(t, c) && c->vertex_count == rings * n && c->triangle_count == 2 * n * (rings - 1);
}

/* lod_detail.c: each chunk's detail (full detail everywhere when lod is 0;
 * inside: the eye is inside the tube). */
void tg_lod_details(const tg_context *ctx, const tg_tube *t, int lod, int inside, lod_detail *details);

/* lod_mesh.c: room in the frame mesh for the n chunks of order (0, or -1
 * out of memory); a chunk drawn at its detail through the copy list, or
 * copied whole (the marks). */
int tg_frame_mesh_init(frame_mesh *f, tg_context *ctx, const tg_tube *t, const lod_detail *details, const chunk_order *order,
                       size_t n);
int tg_draw_chunk_coarse(tg_context *ctx, size_t i, int inner_culled, copy_list *l);
int tg_draw_chunk_copied(tg_context *ctx, const tg_tube *t, const tg_chunk *c, frame_mesh *f);
/* After the frame mesh's draws: each followed pixel's records of it told
 * as the tube's (tg_fragment_record.coarse), and f->source freed. */
void tg_frame_mesh_probes(tg_context *ctx, frame_mesh *f, const tg_tube *t);

/* lod_caps.c: the room a cap takes in the frame mesh, and the cap drawn
 * with the side step of the wall chunk it closes. */
void tg_cap_coarse_size(const tg_tube *t, const tg_chunk *c, const lod_detail *details, size_t *vertices, size_t *triangles);
int tg_draw_cap_coarse(tg_context *ctx, const tg_tube *t, const tg_chunk *c, const lod_detail *details, frame_mesh *f);

/* far_arcs.c: the far arcs of the wall chunks order[0, walls) whose wall
 * winds `way` (the others' count 0), eye in the tube's coordinates. */
void tg_far_arcs(const tg_context *ctx, const tg_tube *t, const chunk_order *order, size_t walls, int way, const double eye[3],
                 tg_quad_arc *arcs);

#endif
