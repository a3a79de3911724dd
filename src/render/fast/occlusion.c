/* Culling, part 2: occlusion (thesis 6.2 asks for speed inside the tube).
 *
 * Inside a tube the walls of the next bend hide everything behind them, yet
 * all of it lies in the view frustum. When chunks are drawn nearest first,
 * a chunk whose every fragment would fail the depth test can be skipped:
 *
 *   1. the depth buffer is summarised as the FARTHEST depth stored in each
 *      16x16 tile (tg_occlusion_summarise, at a few points of the frame;
 *      only the tiles the fast path marked as written are read again,
 *      tg_occlusion_mark);
 *   2. a chunk's bounding cube is projected: its window rectangle and its
 *      NEAREST window depth, from the cube's 8 corners (a projective map
 *      sends the cube to a convex solid whose extremes are corner images,
 *      as long as every corner is in front of the eye, w > 0);
 *   3. if every tile under the rectangle holds something nearer than the
 *      chunk's nearest point, GL_LESS would reject all its fragments.
 *
 * The test is conservative, so skipping changes no pixel: the image is
 * bit-identical with or without it, and with a map of any age (stored
 * depths only decrease during a frame). Margins cover the float vertex
 * stage's rounding. Off whenever fragments are observed one by one (the
 * overdraw view, explain, slow motion) or drawn as lines. */
#include "mesh_draw.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TILE TG_TILE
#define RECT_MARGIN 2        /* pixels */
#define DEPTH_MARGIN 16u     /* depth buffer units */

int tg_occlusion_usable(const tg_context *ctx)
{
    return ctx->depth_test && ctx->polygon_mode == TG_FILL && !ctx->fb->overdraw && !ctx->probe && !ctx->slow;
}

#define CACHE_LINE 64

static int reserve_tiles(tg_occlusion *o, int cols, int rows)
{
    size_t stride = ((size_t)cols + CACHE_LINE - 1) / CACHE_LINE * CACHE_LINE;
    size_t need = stride * (size_t)rows;  /* tile_max uses cols per row, dirty stride */
    if (need > o->capacity) {
        uint32_t *p = realloc(o->tile_max, need * sizeof *p);
        if (p) o->tile_max = p;
        uint8_t *q = realloc(o->dirty, need);
        if (q) o->dirty = q;
        if (!p || !q) return -1;
        o->capacity = need;
    }
    o->cols = cols;
    o->rows = rows;
    o->dirty_stride = stride;
    return 0;
}

/* A new frame: nothing summarised, every tile to be read. The fast path
 * marks the tiles it writes from here on (tg_occlusion_mark), so that a
 * summary reads only those. */
void tg_occlusion_begin(tg_context *ctx)
{
    tg_context_internal *in = tg_internal(ctx);
    if (!in) return;  /* no summary: nothing is culled */
    tg_occlusion *o = &in->occlusion;
    o->valid = 0;
    const tg_framebuffer *fb = ctx->fb;
    if (!tg_occlusion_usable(ctx) || reserve_tiles(o, (fb->width + TILE - 1) / TILE, (fb->height + TILE - 1) / TILE) != 0) {
        o->cols = o->rows = 0;  /* no marks: the fragment stage leaves dirty alone */
        return;
    }
    memset(o->dirty, 1, o->dirty_stride * (size_t)o->rows);
}

/* A tile left unmarked keeps its older summary, which can only be farther
 * than the depths now stored: the test stays conservative, and a mark
 * only makes it sharper. So the reference path, which runs no occlusion
 * culling, marks nothing. */
void tg_occlusion_mark(const tg_context *ctx, const tg_triangle *t, int first_row, int last_row)
{
    if (!ctx->internal) return;
    const tg_occlusion *o = &ctx->internal->occlusion;
    if (first_row < t->min_row) first_row = t->min_row;
    if (last_row > t->max_row) last_row = t->max_row;
    if (!o->cols || first_row > last_row) return;
    for (int ty = first_row / TILE; ty <= last_row / TILE; ty++)
        memset(o->dirty + (size_t)ty * o->dirty_stride + (size_t)(t->min_x / TILE), 1,
               (size_t)(t->max_x / TILE - t->min_x / TILE + 1));
}

void tg_occlusion_release(tg_context *ctx)
{
    if (!ctx->internal) return;
    tg_occlusion *o = &ctx->internal->occlusion;
    free(o->tile_max);
    free(o->dirty);
    *o = (tg_occlusion){0};
}

typedef struct { const tg_framebuffer *fb; tg_occlusion *o; } tile_job;

/* One row of tiles: the largest depth under each tile written since. */
static void summarise_tile_row(void *data, size_t task)
{
    const tile_job *job = data;
    const tg_framebuffer *fb = job->fb;
    uint32_t *out = job->o->tile_max + task * (size_t)job->o->cols;
    uint8_t *dirty = job->o->dirty + task * job->o->dirty_stride;
    int r0 = (int)task * TILE, r1 = r0 + TILE < fb->height ? r0 + TILE : fb->height;
    for (int c = 0; c < job->o->cols; c++) {
        if (!dirty[c]) continue;
        dirty[c] = 0;
        int x0 = c * TILE, x1 = x0 + TILE < fb->width ? x0 + TILE : fb->width;
        uint32_t m = 0;
        for (int row = r0; row < r1; row++) {
            const uint32_t *d = fb->depth + (size_t)row * (size_t)fb->width;
            for (int x = x0; x < x1; x++) m = d[x] > m ? d[x] : m;
        }
        out[c] = m;
    }
}

/* Triangles still in a batch are not in the summary: as they can only
 * bring depths nearer, it stays conservative. */
void tg_occlusion_summarise(tg_context *ctx)
{
    if (!tg_occlusion_usable(ctx)) return;
    tg_complete_clear(ctx);  /* the summary is of the depths stored */
    if (!ctx->internal) return;
    tg_occlusion *o = &ctx->internal->occlusion;
    const tg_framebuffer *fb = ctx->fb;
    if (!o->cols || o->cols != (fb->width + TILE - 1) / TILE || o->rows != (fb->height + TILE - 1) / TILE) return;
    tile_job job = {fb, o};
    tg_run_tasks(ctx, (size_t)o->rows, summarise_tile_row, &job);
    o->valid = 1;
}

/* The window rectangle (image rows) and nearest depth of the cube around a
 * sphere; 0 if a corner is not in front of the eye. */
static int project_cube(const tg_context *ctx, tg_vec3 c, double r, double box[4], double *z_min)
{
    tg_mat4 m = tg_mat4_mul(ctx->projection, ctx->modelview);
    const float *e = m.m;
    const tg_viewport *vp = &ctx->viewport;
    box[0] = box[1] = INFINITY, box[2] = box[3] = -INFINITY;
    *z_min = INFINITY;
    for (int k = 0; k < 8; k++) {
        double p[3] = {c.x + (k & 1 ? r : -r), c.y + (k & 2 ? r : -r), c.z + (k & 4 ? r : -r)};
        double q[4];
        for (int i = 0; i < 4; i++) q[i] = e[i] * p[0] + e[4 + i] * p[1] + e[8 + i] * p[2] + e[12 + i];
        if (!(q[3] > 1e-9)) return 0;
        double x = (q[0] / q[3] + 1) * 0.5 * vp->width + vp->x;
        double y = ctx->fb->height - ((q[1] / q[3] + 1) * 0.5 * vp->height + vp->y);
        double z = q[2] / q[3] * ((ctx->depth_far - ctx->depth_near) / 2.0) + (ctx->depth_near + ctx->depth_far) / 2.0;
        if (x < box[0]) box[0] = x;
        if (y < box[1]) box[1] = y;
        if (x > box[2]) box[2] = x;
        if (y > box[3]) box[3] = y;
        if (z < *z_min) *z_min = z;
    }
    return 1;
}

static int clamp_int(double v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : (int)v); }

/* The buffer value below which nothing at window depth z_min or farther
 * can be, DEPTH_MARGIN under it; 0 when there is none. */
static uint32_t nearest_of(double z_min)
{
    if (!(z_min > 0.0)) return 0;
    double fixed = floor(z_min * TG_DEPTH_MAX);
    if (!(fixed > DEPTH_MARGIN)) return 0;
    return fixed >= TG_DEPTH_MAX ? TG_DEPTH_MAX - DEPTH_MARGIN : (uint32_t)fixed - DEPTH_MARGIN;
}

/* Does every tile under pixels [x0, x1] of rows [r0, r1] (inside the
 * framebuffer) hold only depths nearer than `nearest`? */
static int tiles_nearer(const tg_occlusion *o, int x0, int x1, int r0, int r1, uint32_t nearest)
{
    for (int ty = r0 / TILE; ty <= r1 / TILE; ty++)
        for (int tx = x0 / TILE; tx <= x1 / TILE; tx++)
            if (o->tile_max[(size_t)ty * (size_t)o->cols + (size_t)tx] >= nearest) return 0;
    return 1;
}

/* A triangle's box and the nearest window depth of its vertices: its
 * fragments' depths are interpolated between theirs (the planes' rounding
 * is far under DEPTH_MARGIN), so when every tile under the box is nearer,
 * GL_LESS rejects them all. Asked by the batches' set-up phase, so that
 * a triangle hidden by walls drawn in an earlier batch is neither lit nor
 * rasterised; the summary is only read there. */
int tg_box_hidden(const tg_context *ctx, int x0, int x1, int r0, int r1, double z_min)
{
    if (!ctx->internal) return 0;
    const tg_occlusion *o = &ctx->internal->occlusion;
    if (!o->valid || !tg_occlusion_usable(ctx)) return 0;
    uint32_t nearest = nearest_of(z_min);
    return nearest && tiles_nearer(o, x0, x1, r0, r1, nearest);
}

int tg_sphere_occluded(const tg_context *ctx, tg_vec3 centre, float radius)
{
    if (!ctx->internal) return 0;
    const tg_occlusion *o = &ctx->internal->occlusion;
    if (!o->valid || !tg_occlusion_usable(ctx)) return 0;
    double reach = fabs(centre.x) + fabs(centre.y) + fabs(centre.z) + radius;
    double r = radius * 1.001 + 1e-4 * reach + 1e-6;  /* covers the float vertex stage */
    double box[4], z_min;
    if (!project_cube(ctx, centre, r, box, &z_min)) return 0;
    uint32_t nearest = nearest_of(z_min);
    if (!nearest) return 0;
    const tg_framebuffer *fb = ctx->fb;
    int x0 = clamp_int(floor(box[0]) - RECT_MARGIN, 0, fb->width - 1);
    int x1 = clamp_int(ceil(box[2]) + RECT_MARGIN, 0, fb->width - 1);
    int r0 = clamp_int(floor(box[1]) - RECT_MARGIN, 0, fb->height - 1);
    int r1 = clamp_int(ceil(box[3]) + RECT_MARGIN, 0, fb->height - 1);
    return tiles_nearer(o, x0, x1, r0, r1, nearest);
}
