/* The batch's phase 1 for a grid part (batch.h; tg_draw_grid_part: the
 * strips between rings of a tube). Its rings go through the vertex stage
 * one after the other into the task's own two rings, and its quads'
 * triangles are made from them in the mesh's order: no index is read, and
 * no vertex goes through the cache's arrays. A quad whose corners lie
 * between the same two pixel centres in x, or in y, is dropped in one test
 * of their cells; the quads the caller left out (tg_quad_arc) are passed
 * over, and the ring vertices only they use not transformed. The part
 * lights the vertices of its kept triangles itself, strip by strip, and
 * sets up their colours (READY). It stops before a quad that might not fit
 * in its item slots (batch.c gives it the rest later). */
#include <stdlib.h>
#include <string.h>

#include "batch.h"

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
size_t tg_batch_set_up_grid(mesh_draw *d, part *p, item *out)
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
                if (tg_batch_set_up_triangle(d, p, first, (const screen_vertex *[3]){a, b, c},
                                    (const window_depth *[3]){za, zb, zc}, &out[items]))
                    if (out[items++].kind == SET_UP) want_lit(reads, lo, hi, &out[items - 1]);
                if (tg_batch_set_up_triangle(d, p, second, (const screen_vertex *[3]){a, c, e},
                                    (const window_depth *[3]){za, zc, ze}, &out[items]))
                    if (out[items++].kind == SET_UP) want_lit(reads, lo, hi, &out[items - 1]);
            }
        }
        colour_strip(d, lo, hi, out, strip_first, items);
    }
    return items;
}
