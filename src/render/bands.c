/* Stage 6d: the batched path, on any number of threads (on one, the tasks
 * run in order on the caller's thread).
 *
 * Draws are collected in a batch (a frame's chunks share one: tg_begin_batch)
 * as parts of at most PART triangles, and the batch is drawn in phases, each
 * a set of tasks that write disjoint memory (but for the wanted faces of
 * phase 1, where tasks may store the same 1 in one atomic byte):
 *
 *   0. vertices: the parts' fills run (tg_draw_mesh_part_filled), then
 *                their vertex ranges, merged, transformed in blocks (but
 *                for grid parts, which do theirs in phase 1);
 *   1. set-up:   each part's triangles set up, in order, into the part's own
 *                slots, with the faces each vertex is wanted lit for marked
 *                in mesh_draw.wanted (vertices whose triangles cover no
 *                pixel, or that the occlusion summary shows hidden, are
 *                never lit). A grid part (tg_draw_grid_part: the strips
 *                between rings of a tube) transforms its rings here, one
 *                after the other into the task's own two rings, and makes
 *                its quads' triangles from them: no index is read, and no
 *                vertex goes through the cache's arrays; it lights the
 *                vertices of its kept triangles itself, strip by strip,
 *                and sets up their colours (READY); quads the caller
 *                left out (tg_quad_arc) are passed over, and the ring
 *                vertices only they use not transformed. Most of its quads
 *                cover no pixel centre, so it is given item slots for the
 *                share that the last batch kept (grid_room); if they run
 *                out, it stops, and after the parts up to it are drawn
 *                the rest of it is set up in slots kept free for that;
 *   2. lighting: the wanted vertices, each once, in blocks of the ranges
 *                (of the parts that are not grids);
 *   3. (serial)  the few triangles that need clipping clipped, their
 *                vertices lit already (a grid part's: lit here, as met);
 *   4. colours:  each part's triangles take their vertices' colours (a
 *                grid part's have them already);
 *   5. pixels:   the triangles sorted into stripes of 32 rows (in order), and
 *                each stripe drawn by one task, so that its part of the
 *                depth and colour buffers stays in the core's cache.
 *
 * A pixel belongs to one task and sees its triangles in the same order as on
 * one thread, and every number is computed by the same functions from the
 * same inputs, so the image is bit-identical for any thread count. */
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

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
 * stripes; 32 is 3-4% faster inside, the same outside. */
#define STRIPE_ROWS (2 * TG_TILE)
#define VERTEX_BLOCK 2048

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

/* ---- phase 1: set-up ---- */

static int in_range(const part *p, const uint32_t idx[3])
{
    for (int k = 0; k < 3; k++)
        if (idx[k] < p->v_first || idx[k] >= p->v_end) return 0;
    return 1;
}

/* Does the occlusion summary show a triangle (its box set up, its
 * vertices' depths z) behind what is drawn already, everywhere
 * (tg_box_hidden)? */
static int hidden(const mesh_draw *d, const tg_triangle *t, const window_depth *const w[3])
{
    double z_min = w[0]->z < w[1]->z ? w[0]->z : w[1]->z;
    z_min = w[2]->z < z_min ? w[2]->z : z_min;
    return tg_box_hidden(d->ctx, t->min_x, t->max_x, t->min_row, t->max_row, z_min);
}

/* Sets up triangle idx, its vertices v (from the vertex stage) and, read
 * only if it covers a pixel centre, w, into *it; 1 if it is kept (SET_UP,
 * or CLIPPED: clipped in phase 3), 0 if it shows nowhere. */
static int set_up_triangle(mesh_draw *d, const part *p, const uint32_t idx[3], const screen_vertex *const v[3],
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
    if (hidden(d, &it->t, w)) return 0;  /* behind what an earlier batch drew: not even lit */
    it->kind = SET_UP;
    for (int k = 0; k < 3; k++) it->z[k] = w[k]->z, it->inv_w[k] = w[k]->inv_w;
    return 1;
}

/* Marks the faces a kept triangle's vertices are to be lit for in phase 2:
 * the face it shows, or both when it is clipped (in phase 3). */
static void mark_wanted(mesh_draw *d, const item *it)
{
    for (int k = 0; k < 3; k++)
        for (size_t f = 0; f < 2; f++) {
            if (it->kind == SET_UP && f != (it->front ? 0u : 1u)) continue;
            _Atomic unsigned char *w = &d->wanted[2 * it->idx[k] + f];
            /* a load first: most are wanted already, by a neighbouring triangle */
            if (!atomic_load_explicit(w, memory_order_relaxed)) atomic_store_explicit(w, 1, memory_order_relaxed);
        }
}

#define QUAD_BLOCK 16  /* quads tested at once for holding a pixel centre (quads_with_centres) */

/* One of a grid set-up task's two rings: its vertices through the vertex
 * stage (the same bits as the cache's), where each lies among the pixel
 * centres (cell_of), and the colours of those its kept triangles show,
 * lit here rather than in phase 2 (ring_lighting). */
typedef struct ring {
    size_t first;                          /* its first vertex in the mesh */
    screen_vertex screen[TG_GRID_MAX_SIDES];
    window_depth depth[TG_GRID_MAX_SIDES];
    int32_t cell_x[TG_GRID_MAX_SIDES + QUAD_BLOCK], cell_y[TG_GRID_MAX_SIDES + QUAD_BLOCK];  /* [sides]: [0] again */
    unsigned char lit[TG_GRID_MAX_SIDES];  /* TG_FACE_* bits: wanted, then lit */
    unsigned char bad[TG_GRID_MAX_SIDES];  /* TG_FACE_* bits of colours that are not finite */
    float color[TG_GRID_MAX_SIDES][2][4];  /* front and back */
    uint32_t wanted[2][TG_GRID_MAX_SIDES]; /* per face: the vertices to light next */
    size_t wanted_count[2];
} ring;

/* A snapped coordinate's place among pixel centres (i + 1/2): twice the
 * number of the last centre at or before it, plus 1 if it is on that
 * centre. A span of coordinates holds no centre exactly when all of them
 * have the same even cell: then their least is not on a centre and their
 * greatest is before the next (tg_holds_centre's test, taken apart per
 * vertex). A vertex outside a clip plane gets the odd cell 1. */
static int32_t cell_of(int32_t v, unsigned code)
{
    const int32_t positive = (int32_t)4 << 24;  /* beyond the snap limit, a multiple of TG_SUBPIXEL_ONE */
    int32_t t = v - TG_SUBPIXEL_ONE / 2 + positive;
    return code ? 1 : (t >> TG_SUBPIXEL_BITS) * 2 + ((t & (TG_SUBPIXEL_ONE - 1)) == 0);
}

/* Sides [from, end) of the ring from vertex `first` through the vertex stage. */
static void transform_sides(const mesh_draw *d, size_t first, size_t from, size_t end, int inside, ring *out)
{
    screen_run run;
    int32_t cx[TG_VERTEX_RUN], cy[TG_VERTEX_RUN];
    for (size_t begin = from; begin < end; begin += TG_VERTEX_RUN) {
        size_t n = end - begin < TG_VERTEX_RUN ? end - begin : TG_VERTEX_RUN;
        tg_cache_transform_run(d, first + begin, n, inside, &run);
        for (size_t k = 0; k < TG_VERTEX_RUN; k++)  /* the whole run, a loop compilers vectorise */
            cx[k] = cell_of(run.sx[k], run.code[k]), cy[k] = cell_of(run.sy[k], run.code[k]);
        memcpy(out->cell_x + begin, cx, n * sizeof *cx);
        memcpy(out->cell_y + begin, cy, n * sizeof *cy);
        for (size_t k = 0; k < n; k++) {
            out->screen[begin + k] = (screen_vertex){run.sx[k], run.sy[k], run.code[k], d->generation};
            out->depth[begin + k] = (window_depth){run.z[k], run.inv_w[k]};
        }
    }
}

/* At most two ranges [first, end) of a ring's sides or a strip's quads. */
typedef struct index_ranges { size_t first[2], end[2]; int count; } index_ranges;

/* The sides of a ring of n that quads outside `arc` use: all but those
 * after its first and up to its last quad (arc.first + 1 to arc.first +
 * arc.count - 1, round the ring), that is from arc.first + arc.count
 * round to arc.first. arc.first < n. */
static index_ranges sides_used(tg_quad_arc arc, size_t n)
{
    if (arc.count < 2) return (index_ranges){{0, 0}, {n, n}, 1};
    size_t from = (arc.first + arc.count) % n, end = arc.first + 1;
    if (from < end) return (index_ranges){{from, 0}, {end, 0}, 1};
    return (index_ranges){{0, from}, {end, n}, 2};
}

/* The ring of `sides` vertices from `first` through the vertex stage, but
 * for the sides that only the quads of `arc` use. */
static void transform_ring(const mesh_draw *d, size_t first, size_t sides, tg_quad_arc arc, int inside, ring *out)
{
    out->first = first;
    out->wanted_count[0] = out->wanted_count[1] = 0;
    memset(out->lit, 0, sides);
    memset(out->bad, 0, sides);
    const index_ranges used = sides_used(arc, sides);
    for (int i = 0; i < used.count; i++) transform_sides(d, first, used.first[i], used.end[i], inside, out);
    /* side 0 again after the last, for the last quad, and a block's worth
     * more for quads_with_centres to read (their quads are not drawn) */
    for (size_t k = sides; k < sides + QUAD_BLOCK; k++) out->cell_x[k] = out->cell_y[k] = 0;
    out->cell_x[sides] = out->cell_x[0], out->cell_y[sides] = out->cell_y[0];
}

/* Asks for the positions transform_ring will read of the ring from vertex
 * `first`, a cache line at a time. */
static void prefetch_ring(const mesh_draw *d, size_t first, size_t sides, tg_quad_arc arc)
{
    const char *p = (const char *)(d->mesh->positions + 3 * first);
    const index_ranges used = sides_used(arc, sides);
    for (int i = 0; i < used.count; i++)
        for (size_t o = 12 * used.first[i]; o < 12 * used.end[i]; o += 64) TG_PREFETCH(p + o);
}

/* The quads of one strip not left out, in order: [0, n) less the arc, as
 * at most two spans. */
static index_ranges spans_outside(tg_quad_arc arc, size_t n)
{
    size_t s = arc.first, e = arc.first + arc.count;
    if (!arc.count) return (index_ranges){{0, 0}, {n, n}, 1};
    if (e <= n) return (index_ranges){{0, e}, {s, n}, 2};
    return (index_ranges){{e - n, 0}, {s, 0}, 1};
}

/* Do the four corners of a quad, all inside the clip volume, span no pixel
 * centre in x, or none in y? Then neither of its triangles covers one (each
 * one's box lies in the quad's), and set-up would drop both: one test for
 * the two. From outside at full detail that is most quads. Their cells
 * differ, or are odd, exactly when this is not 0. */
static int32_t cells_apart(int32_t a, int32_t b, int32_t c, int32_t d) { return (a ^ b) | (a ^ c) | (a ^ d) | (a & 1); }

/* pass[k] = 1 for the quads k of the strip between lo and hi (n sides)
 * that may hold a pixel centre, and pass[k] = 0 for those between centres
 * in x or in y: QUAD_BLOCK at a time, in loops of a fixed length that
 * compilers vectorise (the rings' cells end with side 0 again). pass has
 * room for n rounded up to the block. */
static void quads_with_centres(const ring *lo, const ring *hi, size_t n, unsigned char *pass)
{
    for (size_t block = 0; block < n; block += QUAD_BLOCK)
        for (size_t j = 0; j < QUAD_BLOCK; j++) {
            size_t k = block + j;
            int32_t x = cells_apart(lo->cell_x[k], lo->cell_x[k + 1], hi->cell_x[k + 1], hi->cell_x[k]);
            int32_t y = cells_apart(lo->cell_y[k], lo->cell_y[k + 1], hi->cell_y[k + 1], hi->cell_y[k]);
            pass[k] = (unsigned char)((x != 0) & (y != 0));
        }
}

/* The first k in [k, end) with pass[k] set, else end: eight at a time
 * over runs of quads between centres. */
static size_t next_pass(const unsigned char *pass, size_t k, size_t end)
{
    for (;;) {
        while (k + 8 <= end) {
            uint64_t eight;
            memcpy(&eight, pass + k, 8);
            if (eight) break;
            k += 8;
        }
        if (k >= end || pass[k]) return k;
        k++;
    }
}

/* ---- a grid part's colours, in its own set-up task ----
 *
 * A grid part lights the vertices of its kept triangles itself, strip by
 * strip, in its two rings: no vertex is marked wanted, none goes through
 * the lighting phase or the cache's records, and the colours are the same
 * numbers (tg_cache_light_into). A vertex of the rings shared with the
 * neighbouring parts is lit by each of them alike. */

/* The ring and side of mesh vertex v, a corner of a quad between lo and hi. */
static ring *ring_of(ring *lo, ring *hi, uint32_t v, size_t *side)
{
    ring *r = v >= hi->first ? hi : lo;
    *side = v - r->first;
    return r;
}

/* The mesh's normals and colours (either may be NULL), for prefetching. */
typedef struct mesh_reads { const float *normals, *colors; } mesh_reads;

static void want_lit(mesh_reads m, ring *lo, ring *hi, const item *it)
{
    int face = it->front ? TG_FACE_FRONT : TG_FACE_BACK;
    for (int k = 0; k < 3; k++) {
        size_t side;
        ring *r = ring_of(lo, hi, it->idx[k], &side);
        if (r->lit[side] & face) continue;
        if (!r->lit[side]) {  /* its normal and colour, read when the strip is lit: asked for now */
            if (m.normals) TG_PREFETCH(m.normals + 3 * (size_t)it->idx[k]);
            if (m.colors) TG_PREFETCH(m.colors + 4 * (size_t)it->idx[k]);
        }
        r->lit[side] |= (unsigned char)face;
        r->wanted[face == TG_FACE_BACK][r->wanted_count[face == TG_FACE_BACK]++] = it->idx[k];
    }
}

/* The vertices both rings want lit, face by face, in one list each (so
 * that the lighting's runs are full). */
static void light_rings(const mesh_draw *d, ring *lo, ring *hi)
{
    uint32_t vertices[2 * TG_GRID_MAX_SIDES];
    float colors[2 * TG_GRID_MAX_SIDES][4];
    unsigned char bad[2 * TG_GRID_MAX_SIDES];
    ring *both[2] = {lo, hi};
    for (int f = 0; f < 2; f++) {
        size_t n = 0;
        for (int r = 0; r < 2; r++) {
            memcpy(vertices + n, both[r]->wanted[f], both[r]->wanted_count[f] * sizeof *vertices);
            n += both[r]->wanted_count[f];
        }
        if (!n) continue;
        tg_cache_light_into(d, vertices, n, f ? TG_FACE_BACK : TG_FACE_FRONT, colors, bad);
        for (size_t k = 0; k < n; k++) {
            size_t side;
            ring *r = ring_of(lo, hi, vertices[k], &side);
            memcpy(r->color[side][f], colors[k], sizeof colors[k]);
            if (bad[k]) r->bad[side] |= (unsigned char)(f ? TG_FACE_BACK : TG_FACE_FRONT);
        }
        lo->wanted_count[f] = hi->wanted_count[f] = 0;
    }
}

/* The kept triangles items[first, end) of a strip between lo and hi take
 * their vertices' colours (tg_set_up_colors' numbers): READY, or SKIP where
 * a colour they show is not finite. */
static void colour_strip(mesh_draw *d, ring *lo, ring *hi, item *items, size_t first, size_t end)
{
    light_rings(d, lo, hi);
    for (size_t i = first; i < end; i++) {
        item *it = &items[i];
        if (it->kind != SET_UP) continue;
        int face = it->front ? TG_FACE_FRONT : TG_FACE_BACK;
        const float *colors[3][2];
        int bad = 0;
        for (int k = 0; k < 3; k++) {
            size_t side;
            ring *r = ring_of(lo, hi, it->idx[k], &side);
            colors[k][0] = r->color[side][0], colors[k][1] = r->color[side][1];
            bad |= r->bad[side] & face;
        }
        if (bad) {
            it->kind = SKIP;
            continue;
        }
        const float *provoking[2] = {colors[2][0], colors[2][1]};  /* GL_TRIANGLES: the last vertex */
        tg_setup_attributes(d->ctx, &it->t, it->order, it->front, it->z, it->inv_w, colors, provoking);
        it->kind = READY;
    }
}

/* A grid part: its rings transformed one after the other, each strip's
 * quads (a, b, c), (a, c, d) set up in the mesh's own order, from a = ring r
 * side k, b = side k + 1, c = ring r + 1 side k + 1, d = ring r + 1 side k,
 * and coloured. It stops before a quad that might not fit in its room. */
static size_t set_up_grid(mesh_draw *d, part *p, item *out)
{
    const size_t n = p->grid_sides;
    const index_ranges spans = spans_outside(p->left_out, n);
    ring rings[2];
    unsigned char pass[TG_GRID_MAX_SIDES + QUAD_BLOCK];
    const mesh_reads reads = {d->mesh->normals, d->mesh->colors};
    size_t items = 0;
    p->stopped = 0;
    transform_ring(d, p->v_first, n, p->left_out, p->inside, &rings[0]);
    for (size_t r = 0; r < p->grid_strips && !p->stopped; r++) {
        ring *lo = &rings[r & 1], *hi = &rings[!(r & 1)];  /* ring r, ring r + 1 */
        const size_t base = p->v_first + r * n, strip_first = items;
        transform_ring(d, base + n, n, p->left_out, p->inside, hi);
        if (r + 1 < p->grid_strips) prefetch_ring(d, base + 2 * n, n, p->left_out);  /* transformed after this strip */
        quads_with_centres(lo, hi, n, pass);
        for (int span = 0; span < spans.count && !p->stopped; span++) {
            size_t k = !r && p->first_quad > spans.first[span] ? p->first_quad : spans.first[span], end = spans.end[span];
            for (; (k = next_pass(pass, k, end)) < end; k++) {
                if (items + 2 > p->room) {
                    p->stopped = 1, p->stop = r * n + k - p->first_quad;  /* counted from the part's first quad */
                    break;
                }
                size_t k1 = k + 1 == n ? 0 : k + 1;
                const uint32_t first[3] = {(uint32_t)(base + k), (uint32_t)(base + k1), (uint32_t)(base + n + k1)};
                const uint32_t second[3] = {first[0], first[2], (uint32_t)(base + n + k)};
                const screen_vertex *a = &lo->screen[k], *b = &lo->screen[k1], *c = &hi->screen[k1], *e = &hi->screen[k];
                const window_depth *za = &lo->depth[k], *zb = &lo->depth[k1], *zc = &hi->depth[k1], *ze = &hi->depth[k];
                if (set_up_triangle(d, p, first, (const screen_vertex *[3]){a, b, c},
                                    (const window_depth *[3]){za, zb, zc}, &out[items]))
                    if (out[items++].kind == SET_UP) want_lit(reads, lo, hi, &out[items - 1]);
                if (set_up_triangle(d, p, second, (const screen_vertex *[3]){a, c, e},
                                    (const window_depth *[3]){za, zc, ze}, &out[items]))
                    if (out[items++].kind == SET_UP) want_lit(reads, lo, hi, &out[items - 1]);
            }
        }
        colour_strip(d, lo, hi, out, strip_first, items);
    }
    return items;
}

static void set_up_part(void *data, size_t task)
{
    batch *b = data;
    mesh_draw *d = b->d;
    part *p = &b->parts[b->first_part + task];
    item *out = b->items + p->slot;
    if (p->grid_sides) {
        p->items = set_up_grid(d, p, out);
        return;
    }
    size_t n = 0;
    for (size_t i = p->first_triangle; i < p->first_triangle + p->count; i++) {
        const uint32_t *idx = b->mesh.indices + 3 * i;
        if (!in_range(p, idx)) continue;
        const screen_vertex *v[3] = {&d->screen[idx[0]], &d->screen[idx[1]], &d->screen[idx[2]]};
        const window_depth *w[3] = {&d->depth[idx[0]], &d->depth[idx[1]], &d->depth[idx[2]]};
        if (set_up_triangle(d, p, idx, v, w, &out[n])) mark_wanted(d, &out[n++]);
    }
    p->items = n;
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

/* ---- phase 3 (serial): clipping ---- */

static int add_piece(batch *b, const tg_triangle *t)
{
    if (b->piece_count == b->piece_capacity) {
        size_t cap = b->piece_capacity ? 2 * b->piece_capacity : 256;
        tg_triangle *p = realloc(b->pieces, cap * sizeof *p);
        if (!p) return -1;
        b->pieces = p;
        b->piece_capacity = cap;
    }
    b->pieces[b->piece_count++] = *t;
    return 0;
}

static void emit_piece(void *sink, const tg_triangle *t) { (void)add_piece(sink, t); }  /* out of memory: a piece is lost */

static void clip_item(batch *b, item *it)
{
    mesh_draw *d = b->d;
    tg_clip_vertex tri[3];
    for (int k = 0; k < 3; k++) tg_cache_clip_vertex(d, it->idx[k], &tri[k]);
    it->piece0 = b->piece_count;
    tg_clip_and_emit(d->ctx, &d->planes, tri, 3, 2, emit_piece, b);  /* GL_TRIANGLES: the last vertex provokes */
    it->pieces = b->piece_count - it->piece0;
}

static void clip_items(batch *b)
{
    tg_context *ctx = b->d->ctx;
    const tg_cull_mode own = ctx->cull;
    for (size_t i = b->first_part; i < b->end_part; i++) {
        const part *p = &b->parts[i];
        ctx->cull = p->cull;  /* set-up of the pieces reads it there; no task runs now */
        for (size_t k = 0; k < p->items; k++)
            if (b->items[p->slot + k].kind == CLIPPED) clip_item(b, &b->items[p->slot + k]);
    }
    ctx->cull = own;
}

/* ---- phase 4: colours ---- */

static void count_part(batch *b, size_t part_index);  /* phase 5's binning, below */

static void colour_part(void *data, size_t task)
{
    batch *b = data;
    mesh_draw *d = b->d;
    part *p = &b->parts[b->first_part + task];
    size_t drawn = 0;  /* counted here, stored once: neighbouring parts share cache lines */
    for (size_t k = 0; k < p->items; k++) {
        item *it = &b->items[p->slot + k];
        if (it->kind == CLIPPED) drawn += it->pieces;
        if (it->kind == READY) drawn++;
        if (it->kind != SET_UP) continue;
        const lit_vertex *v[3] = {&d->lit[it->idx[0]], &d->lit[it->idx[1]], &d->lit[it->idx[2]]};
        int face = it->front ? TG_FACE_FRONT : TG_FACE_BACK;
        if ((v[0]->bad | v[1]->bad | v[2]->bad) & face) {
            it->kind = SKIP;
            continue;
        }
        tg_set_up_colors(d, &it->t, it->idx, it->z, it->inv_w, it->order, it->front);
        drawn++;
    }
    p->drawn = drawn;
    if (b->stripes) count_part(b, b->first_part + task);
}

/* ---- phase 5: pixels ---- */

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

static void count_part(batch *b, size_t part_index)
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
static int prepare_bins(batch *b, int stripes)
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

static void raster_stripe(void *data, size_t task)
{
    batch *b = data;
    const tg_context *ctx = b->d->ctx;
    int r0 = (int)task * STRIPE_ROWS;
    size_t fragments = 0;
    tg_clear_pending_rows(ctx, r0, r0 + STRIPE_ROWS);  /* the frame's first batch: its rows, now in the cache */
    for (size_t i = b->bin[task]; i < b->bin[task + 1]; i++)
        fragments += tg_rasterise_rows(ctx, b->binned[i], r0, r0 + STRIPE_ROWS - 1);
    b->fragments[task] = fragments;
}

/* Without memory for the bins: every stripe task walks all triangles. */
static void raster_in_stripe(batch *b, const tg_triangle *t, size_t stripe)
{
    int r0 = (int)stripe * STRIPE_ROWS;
    if (t->max_row >= r0 && t->min_row <= r0 + STRIPE_ROWS - 1) tg_rasterise_rows(b->d->ctx, t, r0, r0 + STRIPE_ROWS - 1);
}

static void raster_stripe_unbinned(void *data, size_t task)
{
    batch *b = data;
    tg_clear_pending_rows(b->d->ctx, (int)task * STRIPE_ROWS, (int)(task + 1) * STRIPE_ROWS);
    for (size_t i = b->first_part; i < b->end_part; i++) each_triangle_of(b, i, raster_in_stripe, task);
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
    clip_items(b);
    int stripes = (ctx->fb->height + STRIPE_ROWS - 1) / STRIPE_ROWS;
    b->stripes = prepare_bins(b, stripes) == 0 ? stripes : 0;
    tg_run_tasks(ctx, b->end_part - b->first_part, colour_part, b);
    tg_context *owner = b->d->ctx;  /* the caller's context, for what it keeps when no task runs */
    if (b->stripes && bin_stripes(b) == 0) {
        tg_run_tasks(ctx, (size_t)stripes, raster_stripe, b);
        for (size_t i = b->first_part; i < b->end_part; i++) owner->stats.drawn += b->parts[i].drawn;
        for (int s = 0; s < stripes; s++) owner->stats.fragments += b->fragments[s];
    } else {
        tg_run_tasks(ctx, (size_t)stripes, raster_stripe_unbinned, b);  /* uncounted */
    }
    owner->clear_pending = 0;  /* every stripe's task has cleared its rows */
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
    run_fills(b);
    vertex_blocks(b);
    tg_run_tasks(ctx, b->block_count, transform_block, b);
    b->first_part = 0;
    tg_run_tasks(ctx, b->part_count, set_up_part, b);
    double kept = -1.0;  /* the largest share kept, if the batch has grid parts */
    for (size_t i = 0; i < b->part_count; i++)
        if (b->parts[i].grid_sides) kept = larger_kept(kept, &b->parts[i]);
    if (b->blocks_ok) tg_run_tasks(ctx, b->block_count, light_block, b);
    else light_unblocked(b);
    for (;;) {
        b->end_part = drawable_end(b);
        draw_set_up(b);
        size_t last = b->end_part - 1;
        if (!b->parts[last].grid_sides || !b->parts[last].stopped) break;
        set_up_the_rest(b, last);
        kept = larger_kept(kept, &b->parts[last]);
        b->d->ctx->batch_rounds++;  /* the caller's context: no task runs now */
    }
    if (kept >= 0) b->grid_kept = grid_estimate(b->grid_seen ? b->grid_kept : 0.0, kept), b->grid_seen = 1;
    b->d->ctx->batches_drawn++;  /* the caller's context: no task runs now */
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
    tg_scratch *s = &ctx->batch_scratch;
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
    b->parts[b->part_count++] =
        (part){first, count, v_first, v_end, b->slots_used, room, 0, 0, d->ctx->cull, grid_sides, grid_strips, 0, 0, left_out, 0, inside};
    b->slots_used += room;
}

/* Item slots for a grid part of `count` triangles: twice the largest share
 * kept in the last batch (from outside at full detail, a few in a hundred)
 * and GRID_SPARE more, so that it rarely runs out; all of them until a
 * batch of this frame has been seen. At least 2, so it always advances.
 * From outside a batch then holds some ten times as many triangles, and a
 * frame has a tenth of the phases (17% faster at 500x500, 2 threads). */
#define GRID_SPARE 64
static size_t grid_room(const batch *b, size_t count)
{
    if (!b->grid_seen) return count;
    double want = (double)count * b->grid_kept * 2.0 + GRID_SPARE;
    return want < (double)count ? (size_t)want : count;
}

/* Where set-up keeps few of a grid's triangles (from outside at full
 * detail), a batch holds dozens of parts, and parts of twice the strips
 * share out as well while transforming fewer rings twice: 6-7% faster
 * there. Where it keeps many (inside), a batch holds only a few parts, and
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
    if (!d->ctx->batch_open) b->grid_seen = 0;
    size_t per_part = strips_per_part(b, sides);
    for (size_t r = 0; r + 1 < rings; r += per_part) {
        size_t strips = rings - 1 - r < per_part ? rings - 1 - r : per_part;
        size_t v_first = first_vertex + r * sides;
        size_t count = 2 * sides * strips;
        add_part(b, d, first_triangle + 2 * sides * r, count, v_first, v_first + (strips + 1) * sides,
                 grid_room(b, count), sides, strips, inside, left_out);
    }
    if (!d->ctx->batch_open) flush_batch(b);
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
        *f = (filled){*fill, b->part_count, b->part_count, first_triangle, 0};
    }
    for (size_t t = first_triangle; t < first_triangle + triangle_count; t += PART) {
        size_t count = first_triangle + triangle_count - t < PART ? first_triangle + triangle_count - t : PART;
        add_part(b, d, t, count, v_first, v_end, count, 0, 0, 0, (tg_quad_arc){0, 0});
    }
    if (f) f->end_part = b->part_count;
    if (!d->ctx->batch_open) flush_batch(b);
    return 1;
}

void tg_begin_batch(tg_context *ctx)
{
    if (ctx->batch_open) return;
    ctx->batch_open = 1;
    ctx->batch_generation = tg_next_generation(ctx);
    if (ctx->batch_scratch.data) ((batch *)ctx->batch_scratch.data)->grid_seen = 0;
    ctx->batch_positions = NULL;
}

void tg_flush_batch(tg_context *ctx)
{
    tg_scratch *s = &ctx->batch_scratch;
    if (!s->data || !((batch *)s->data)->part_count) return;
    batch *b = context_batch(ctx);
    if (b) flush_batch(b);
}

void tg_end_batch(tg_context *ctx)
{
    if (!ctx->batch_open) return;
    tg_flush_batch(ctx);
    tg_complete_clear(ctx);  /* a batch with nothing drawn: what follows may read the framebuffer */
    ctx->batch_open = 0;
}

void tg_batch_release(tg_context *ctx)
{
    tg_scratch *s = &ctx->batch_scratch;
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
