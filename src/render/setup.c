/* Stage 6a: triangle setup.
 *
 * Window coordinates are snapped to fixed point with TG_SUBPIXEL_BITS
 * fractional bits, so that everything after this point is exact integer
 * arithmetic. The signed area gives the facing (GL 1.5 spec, 2.14.1: with
 * glFrontFace(GL_CCW) a polygon is front-facing when it is counter-clockwise
 * in window coordinates, i.e. clockwise in image coordinates, where y points
 * down), which drives culling and the two-sided colour choice.
 *
 * The fill rule is the top-left rule (as in Direct3D and Mesa's llvmpipe): a
 * pixel centre exactly on an edge belongs to the triangle only if that edge
 * is a top edge (horizontal, interior below) or a left edge. Two triangles
 * sharing an edge see it with opposite directions, so exactly one takes it.
 */
#include "pipeline.h"

#include <math.h>

/* Snapped coordinates stay within +-2^24 sub-pixels (2^16 pixels): edge
 * function products then fit in 50 bits, far inside int64_t. The guard band
 * and TG_MAX_SIZE keep real coordinates well inside this clamp. */
#define SNAP_LIMIT ((double)(1 << 24))

int64_t tg_snap(double coordinate)
{
    double s = floor(coordinate * TG_SUBPIXEL_ONE + 0.5);
    if (!(s > -SNAP_LIMIT)) s = -SNAP_LIMIT;  /* also catches NaN */
    if (s > SNAP_LIMIT) s = SNAP_LIMIT;
    return (int64_t)s;
}

static void copy4(float dst[4], const float *src)
{
    for (int k = 0; k < 4; k++) dst[k] = src[k];
}

/* Top edge: horizontal with the interior below; left edge: going up the
 * screen (for the positive orientation of tg_triangle). */
static int is_top_left(int64_t dx, int64_t dy) { return dy < 0 || (dy == 0 && dx > 0); }

/* Pixels whose centres (i + 0.5) can lie in [lo, hi] (sub-pixel units). */
static void pixel_span(int64_t lo, int64_t hi, int64_t *first, int64_t *last)
{
    const int64_t half = TG_SUBPIXEL_ONE / 2;
    *first = tg_floor_div(lo - half + TG_SUBPIXEL_ONE - 1, TG_SUBPIXEL_ONE);
    *last = tg_floor_div(hi - half, TG_SUBPIXEL_ONE);
}

static int64_t min3(int64_t a, int64_t b, int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }
static int64_t max3(int64_t a, int64_t b, int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

/* The bounding box, clamped to the viewport (which our guard band clipping
 * has not cut to) and to the framebuffer. 0 if it is empty. */
static int bounding_box(const tg_context *ctx, tg_triangle *t)
{
    int64_t x0, x1, r0, r1;
    pixel_span(min3(t->x[0], t->x[1], t->x[2]), max3(t->x[0], t->x[1], t->x[2]), &x0, &x1);
    pixel_span(min3(t->y[0], t->y[1], t->y[2]), max3(t->y[0], t->y[1], t->y[2]), &r0, &r1);
    const tg_viewport *vp = &ctx->viewport;
    int64_t vx0 = vp->x, vx1 = (int64_t)vp->x + vp->width - 1;
    int64_t vr0 = (int64_t)ctx->fb->height - vp->y - vp->height, vr1 = (int64_t)ctx->fb->height - vp->y - 1;
    if (vx0 < 0) vx0 = 0;
    if (vr0 < 0) vr0 = 0;
    if (vx1 > ctx->fb->width - 1) vx1 = ctx->fb->width - 1;
    if (vr1 > ctx->fb->height - 1) vr1 = ctx->fb->height - 1;
    if (x0 < vx0) x0 = vx0;
    if (r0 < vr0) r0 = vr0;
    if (x1 > vx1) x1 = vx1;
    if (r1 > vr1) r1 = vr1;
    if (x0 > x1 || r0 > r1) return 0;
    t->min_x = (int)x0;
    t->max_x = (int)x1;
    t->min_row = (int)r0;
    t->max_row = (int)r1;
    return 1;
}

int tg_setup_triangle(const tg_context *ctx, const tg_window_vertex *a, const tg_window_vertex *b,
                      const tg_window_vertex *c, const tg_clip_vertex *provoking, tg_triangle *t)
{
    const tg_window_vertex *v[3] = {a, b, c};
    for (int i = 0; i < 3; i++) {
        t->x[i] = tg_snap(v[i]->x);
        t->y[i] = tg_snap(v[i]->y);
    }
    int64_t area2 = (t->x[1] - t->x[0]) * (t->y[2] - t->y[0]) - (t->y[1] - t->y[0]) * (t->x[2] - t->x[0]);
    if (area2 == 0) return 0;  /* degenerate: covers no pixel centre */

    int front = ctx->front_ccw ? area2 < 0 : area2 > 0;
    if ((ctx->cull == TG_CULL_BACK && !front) || (ctx->cull == TG_CULL_FRONT && front)) return 0;

    if (area2 < 0) {  /* make the orientation positive: swap vertices 1 and 2 */
        const tg_window_vertex *tmp = v[1];
        v[1] = v[2];
        v[2] = tmp;
        int64_t tx = t->x[1], ty = t->y[1];
        t->x[1] = t->x[2], t->y[1] = t->y[2];
        t->x[2] = tx, t->y[2] = ty;
        area2 = -area2;
    }
    t->area2 = area2;
    for (int i = 0; i < 3; i++) {
        t->z[i] = v[i]->z;
        t->inv_w[i] = v[i]->inv_w;
        copy4(t->color[i], front ? v[i]->front : v[i]->back);
        /* Edge i runs from vertex i+1 to vertex i+2 (opposite vertex i). */
        int j = (i + 1) % 3, k = (i + 2) % 3;
        int top_left = is_top_left(t->x[k] - t->x[j], t->y[k] - t->y[j]);
        t->bias[i] = (top_left || !ctx->top_left_rule) ? 0 : -1;
    }
    t->flat = ctx->shade == TG_SHADE_FLAT;
    if (t->flat) copy4(t->color[0], provoking->v + (front ? TG_FRONT_R : TG_BACK_R));
    return bounding_box(ctx, t);
}
