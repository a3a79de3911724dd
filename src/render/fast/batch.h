/* The batched path, the fast twin of stages 3 to 7, on any number of
 * threads (on one, the tasks run in order on the caller's thread).
 *
 * Draws are collected in a batch (a frame's chunks share one: tg_begin_batch)
 * as parts of at most PART triangles, and the batch is drawn in phases, each
 * a set of tasks that write disjoint memory (but for the wanted faces of
 * phase 1, where tasks may store the same 1 in one atomic byte):
 *
 *   0. vertices (vertices.c): the parts' fills run
 *      (tg_draw_mesh_part_filled), then their vertex ranges, merged,
 *      transformed in blocks (but for grid parts, which do theirs in phase
 *      1);
 *   1. set-up (triangles.c, grid.c): each part's triangles set up, in
 *      order, into the part's own slots, with the faces each vertex is wanted
 *      lit for marked in mesh_draw.wanted (vertices whose triangles cover no
 *      pixel, or that the occlusion summary shows hidden, are never lit). A
 *      grid part (tg_draw_grid_part: the strips between rings of a tube)
 *      transforms its rings here, one after the other into the task's own two
 *      rings, and makes its quads' triangles from them: no index is read, and
 *      no vertex goes through the cache's arrays; it lights the vertices of
 *      its kept triangles itself, strip by strip, and sets up their colours
 *      (READY); quads the caller left out (tg_quad_arc) are passed over, and
 *      the ring vertices only they use not transformed. Most of its quads
 *      cover no pixel centre, so it is given item slots for the share that
 *      the last batch kept (grid_room); if they run out, it stops, and after
 *      the parts up to it are drawn the rest of it is set up in slots kept
 *      free for that;
 *   2. lighting (vertices.c): the wanted vertices, each once, in blocks of
 *      the ranges (of the parts that are not grids);
 *   3. clipping (triangles.c, serial): the few triangles that need
 *      clipping clipped, their vertices lit already (a grid part's: lit here,
 *      as met);
 *   4. colours (triangles.c): each part's triangles take their vertices'
 *      colours (a grid part's have them already);
 *   5. pixels (stripes.c): the triangles sorted into stripes of 32 rows
 *      (in order), and each stripe drawn by one task, so that its part of the
 *      depth and colour buffers stays in the core's cache.
 *
 * A pixel belongs to one task and sees its triangles in the same order as on
 * one thread, and every number is computed by the same functions from the
 * same inputs, so the image is bit-identical for any thread count. */
#ifndef TG_FAST_BATCH_H
#define TG_FAST_BATCH_H

#include "mesh_draw.h"

#define PART 2048            /* triangles per part: the unit of set-up work */
/* Triangles per grid part, in whole strips. A grid part transforms its
 * first and last rings, which its neighbours transform too: at 360 sides
 * it has 5 strips, and a tube's chunk of 9 strips transforms 11 rings
 * (with PART, 2 strips a part, 15). Twice as many strips are used where a
 * batch holds many parts (strips_per_part). */
#define GRID_PART (2 * PART)
#define BATCH (16 * PART)    /* triangle slots per batch (some 15 MB of them) */
#define MAX_PARTS (BATCH / 64 + 64)
/* Rows per raster task: whole tile rows, so that a tile's dirty mark is
 * one task's (occlusion.c). Two of them: inside the tube a triangle spans
 * some ten rows, and with one tile row (16) most are started in two
 * stripes. */
#define STRIPE_ROWS (2 * TG_TILE)

/* READY: a grid part's, its colours set up in phase 1 already */
enum { SKIP, SET_UP, CLIPPED, READY };

typedef struct item {
    tg_triangle t;
    uint32_t idx[3];
    double z[3], inv_w[3];   /* SET_UP: its vertices' window depth and 1/w, taken at set-up */
    int order[3], front;
    int kind;                /* SKIP, SET_UP (t is ready after phase 4), CLIPPED */
    size_t piece0, pieces;   /* CLIPPED: its pieces in the batch's piece list */
} item;

typedef struct part {
    size_t first_triangle, count;  /* of the batch's mesh */
    size_t v_first, v_end;         /* the vertex range its indices must lie in */
    size_t slot, room;             /* its item slots: room from slot (count, but for grid parts) */
    size_t items;                  /* used by phase 1 */
    size_t drawn;                  /* phase 4: its triangles to rasterise, clipped pieces each */
    tg_cull_mode cull;             /* the context's when it was added */
    /* 0, or a grid part: its triangles are the quads of grid_strips strips
     * between rings of grid_sides vertices from v_first (tg_draw_grid_part),
     * from quad first_quad of the first strip on. If its room runs out,
     * phase 1 stops before quad `stop` (counted from the part's first
     * quad) and sets `stopped`. The quads of `left_out` in each strip are
     * not drawn (tg_draw_grid_part_bounded). */
    size_t grid_sides, grid_strips, first_quad, stop;
    tg_quad_arc left_out;
    int stopped;
    int inside;                    /* a grid part wholly inside the clip planes (tg_cache_transform_run) */
} part;

typedef struct range { size_t first, end; } range;

/* A fill and the parts [first_part, end_part) of its draw, whose triangles
 * start at first_triangle; written: what the fill wrote. */
typedef struct filled {
    tg_fill fill;
    size_t first_part, end_part, first_triangle, written;
} filled;

typedef struct batch {
    mesh_draw *d;            /* points at draw below */
    mesh_draw draw;          /* the draws' common state */
    tg_mesh mesh;            /* their mesh (a caller's struct may be gone by the flush) */
    part parts[MAX_PARTS];
    size_t part_count, slots_used;
    size_t first_part, end_part;  /* phases 3-5 draw these parts (flush_batch) */
    /* The largest share of a grid part's triangles that set-up kept in the
     * last batch drawn that had grid parts (if grid_seen): their room. Only
     * a batch of the same tg_begin_batch counts, so that a frame's counts
     * (submitted, drawn) do not depend on the frame before. */
    double grid_kept;
    int grid_seen;
    size_t spare;            /* slots kept free at the end: the largest part that may run out of room */
    item *items;             /* BATCH slots */
    tg_triangle *pieces;     /* clipped triangles' pieces */
    size_t piece_count, piece_capacity;
    filled fills[MAX_PARTS]; /* phase 0's first tasks: every fill has its parts here */
    size_t fill_count;
    range *blocks;           /* the vertex ranges of the parts that are not grid parts, in blocks: phase 0's and 2's tasks */
    size_t block_count, block_capacity;
    int blocks_ok;           /* 0: out of memory for them */
    const tg_triangle **binned;  /* phase 5: the triangles of stripe s are binned[bin[s] .. bin[s + 1]) */
    size_t *bin, bin_slots, binned_capacity;
    size_t *fragments;           /* phase 5: counted per stripe (one task each), summed after */
    size_t *cells;               /* per part and stripe: its triangles there, then where they go in binned */
    size_t cell_capacity;
    int stripes;                 /* of the image; 0 when the bins could not be had */
} batch;

/* Phase 1 for one triangle, of a grid part or not (inline: the set-up
 * tasks' inner loop). */
/* Does the occlusion summary show a triangle (its box set up, its
 * vertices' depths z) behind what is drawn already, everywhere
 * (tg_box_hidden)? */
static inline int tg_batch_hidden(const mesh_draw *d, const tg_triangle *t, const window_depth *const w[3])
{
    double z_min = w[0]->z < w[1]->z ? w[0]->z : w[1]->z;
    z_min = w[2]->z < z_min ? w[2]->z : z_min;
    return tg_box_hidden(d->ctx, t->min_x, t->max_x, t->min_row, t->max_row, z_min);
}

/* Sets up triangle idx, its vertices v (from the vertex stage) and, read
 * only if it covers a pixel centre, w, into *it; 1 if it is kept (SET_UP,
 * or CLIPPED: clipped in phase 3), 0 if it shows nowhere. */
static inline int tg_batch_set_up_triangle(mesh_draw *d, const part *p, const uint32_t idx[3], const screen_vertex *const v[3],
                                           const window_depth *const w[3], item *it)
{
    if (v[0]->code & v[1]->code & v[2]->code) return 0;  /* wholly outside one plane */
    for (int k = 0; k < 3; k++) it->idx[k] = idx[k];
    if (v[0]->code | v[1]->code | v[2]->code) {
        it->kind = CLIPPED;
        return 1;
    }
    int64_t x[3] = {v[0]->sx, v[1]->sx, v[2]->sx}, y[3] = {v[0]->sy, v[1]->sy, v[2]->sy};
    if (!tg_box_holds_centre(x, y)) return 0;  /* most, from outside: set-up's first test, without the call */
    if (!tg_setup_geometry(d->ctx, p->cull, x, y, &it->t, it->order, &it->front)) return 0;
    if (tg_batch_hidden(d, &it->t, w)) return 0;  /* behind what an earlier batch drew: not even lit */
    it->kind = SET_UP;
    for (int k = 0; k < 3; k++) it->z[k] = w[k]->z, it->inv_w[k] = w[k]->inv_w;
    return 1;
}

/* The files of the batch, each one job; batch.c holds the batch and runs
 * the phases in order, calling the others, which never call it back. */

/* vertices.c: phase 0 (the fills, then the vertex ranges transformed in
 * blocks) and phase 2 (the wanted vertices lit, block by block). */
void tg_batch_vertices(batch *b);
void tg_batch_light(batch *b);
/* triangles.c: phase 1 for one part that is not a grid; phase 3, the
 * triangles that need clipping clipped (serial); phase 4's task, a part's
 * triangles taking their colours. */
size_t tg_batch_set_up_indexed(batch *b, const part *p, item *out);
void tg_batch_clip(batch *b);
void tg_batch_colour_part(void *data, size_t task);
/* grid.c: phase 1 for a grid part; returns the items it wrote. */
size_t tg_batch_set_up_grid(mesh_draw *d, part *p, item *out);
/* stripes.c: phase 5. Room for the counts per part and stripe (0, or -1
 * out of memory: then no bins); one part's triangles counted per stripe
 * (in phase 4's task); the stripes drawn, one task each. */
int tg_batch_prepare_bins(batch *b, int stripes);
void tg_batch_count_part(batch *b, size_t part_index);
void tg_batch_draw_stripes(batch *b, int stripes);

#endif
