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

/* A box of at most 2x2 pixels: its centres are tested here and now. */
static int few_centres(const tg_triangle *t) { return (t->max_x - t->min_x + 1) * (t->max_row - t->min_row + 1) <= 4; }

/* Does the triangle cover one of its box's pixel centres (raster.c's test,
 * fill rule included)? From outside, most triangles of a tube that reach
 * this far are slivers passing between centres: dropped here, they cost no
 * lighting, no attribute set-up and no binning, and draw the same pixels. */
static int covers_a_centre(const tg_triangle *t)
{
    const int64_t one = TG_SUBPIXEL_ONE, half = TG_SUBPIXEL_ONE / 2;
    for (int row = t->min_row; row <= t->max_row; row++)
        for (int x = t->min_x; x <= t->max_x; x++) {
            int64_t px = x * one + half, py = row * one + half;
            if (tg_edge_at(t, 0, px, py) + t->bias[0] >= 0 && tg_edge_at(t, 1, px, py) + t->bias[1] >= 0 &&
                tg_edge_at(t, 2, px, py) + t->bias[2] >= 0)
                return 1;
        }
    return 0;
}

int tg_setup_geometry(const tg_context *ctx, tg_cull_mode cull, const int64_t x[3], const int64_t y[3], tg_triangle *t,
                      int order[3], int *front)
{
    /* Most triangles of a distant tube are smaller than a pixel and fall
     * between centres: they are dropped here, before any other work. */
    if (!tg_box_holds_centre(x, y)) return 0;
    int64_t area2 = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area2 == 0) return 0;  /* degenerate: covers no pixel centre */
    *front = ctx->front_ccw ? area2 < 0 : area2 > 0;
    if ((cull == TG_CULL_BACK && !*front) || (cull == TG_CULL_FRONT && *front)) return 0;
    /* Make the orientation positive: if needed, swap vertices 1 and 2. */
    int swap = area2 < 0;
    order[0] = 0, order[1] = swap ? 2 : 1, order[2] = swap ? 1 : 2;
    for (int i = 0; i < 3; i++) t->x[i] = x[order[i]], t->y[i] = y[order[i]];
    t->area2 = swap ? -area2 : area2;
    for (int i = 0; i < 3; i++) {
        /* Edge i runs from vertex i+1 to vertex i+2 (opposite vertex i). */
        int j = (i + 1) % 3, k = (i + 2) % 3;
        int top_left = is_top_left(t->x[k] - t->x[j], t->y[k] - t->y[j]);
        t->bias[i] = (top_left || !ctx->top_left_rule) ? 0 : -1;
    }
    return bounding_box(ctx, t) && (few_centres(t) ? covers_a_centre(t) : 1);
}

/* What the planes below share: 1 / area2, the change of E_1 and E_2 one
 * pixel to the right (raster.c's step) and one row down, and their values
 * at the centre of the bounding box's first pixel. */
typedef struct plane_basis { double inv_area, right1, right2, down1, down2, origin1, origin2; } plane_basis;

static plane_basis basis_of(const tg_triangle *t)
{
    const int64_t one = TG_SUBPIXEL_ONE, half = TG_SUBPIXEL_ONE / 2;
    int64_t ox = t->min_x * one + half, oy = t->min_row * one + half;
    plane_basis p = {.inv_area = 1.0 / (double)t->area2,
                     .right1 = -(double)(t->y[0] - t->y[2]) * (double)one,
                     .right2 = -(double)(t->y[1] - t->y[0]) * (double)one,
                     .down1 = (double)(t->x[0] - t->x[2]) * (double)one,
                     .down2 = (double)(t->x[1] - t->x[0]) * (double)one,
                     .origin1 = (double)tg_edge_at(t, 1, ox, oy),
                     .origin2 = (double)tg_edge_at(t, 2, ox, oy)};
    return p;
}

/* An integer plane: v0 + E_1 d1 + E_2 d2 (d1, d2 per unit of E, in the
 * plane's fixed point) at the first pixel, and its steps right and down,
 * each rounded once. 0 when a step exceeds max_step, the plane of a sliver:
 * the caller then keeps its per-span path. Otherwise every value it can
 * reach in a framebuffer (at most 2^15 steps from the first pixel) stays
 * within max_step 2^16 of the plane's range, far inside int64_t. */
static inline int integer_plane(double v0, double d1, double d2, const plane_basis *p, double max_step,
                                int64_t *origin, int64_t *dx, int64_t *dy)
{
    double right = p->right1 * d1 + p->right2 * d2, down = p->down1 * d1 + p->down2 * d2;
    if (!(right >= -max_step && right <= max_step && down >= -max_step && down <= max_step)) return 0;
    double at = v0 + p->origin1 * d1 + p->origin2 * d2;
    const double limit = max_step * 65536.0 * 2.0;
    *origin = tg_floor_to_int64(tg_clamp_abs(at, limit) + 0.5);
    *dx = tg_floor_to_int64(right + 0.5);
    *dy = tg_floor_to_int64(down + 0.5);
    return 1;
}

/* Window depth is linear in window space (GL 1.5 spec 3.5.1): z = z0 +
 * (E1 (z1 - z0) + E2 (z2 - z0)) / area2, E_i the edge functions. Most
 * triangles take it as an integer plane; a sliver, whose depth may jump by
 * more than the whole range between neighbouring pixels, per span from
 * its first pixel with the step per pixel to the right, clamped: inside a
 * triangle z stays in [0, 1], so two pixels of one span differ by less
 * than the whole range, and a larger step belongs to a sliver whose spans
 * are single pixels. */
static void depth_plane(tg_triangle *t, const plane_basis *p)
{
    t->dz[0] = 0.0;
    t->dz[1] = (t->z[1] - t->z[0]) * p->inv_area;
    t->dz[2] = (t->z[2] - t->z[0]) * p->inv_area;
    const double unit = (double)TG_DEPTH_MAX * (double)(1 << TG_DEPTH_FRACTION);
    t->depth_plane = integer_plane(t->z[0] * unit, t->dz[1] * unit, t->dz[2] * unit, p, unit, &t->depth_origin,
                                   &t->depth_dx, &t->depth_dy);
    if (t->depth_plane) return;
    double right = (p->right1 * t->dz[1] + p->right2 * t->dz[2]) * unit;
    t->depth_dx = tg_floor_to_int64(tg_clamp_abs(right, 2.0 * unit) + 0.5);
}

/* Most triangles of a tube are a few pixels big, with colours a few levels
 * apart. Linear interpolation in screen space (GL 1.5 spec 3.5.1 allows it
 * for colours) then differs from the perspective-correct value by at most
 * about (w_max / w_min - 1) / 4 of the colours' spread; when that is under
 * half a level the triangle takes the linear colours as integer planes,
 * without a division per run of pixels. */
static void color_plane(tg_triangle *t, const plane_basis *p)
{
    double lo = t->inv_w[0], hi = t->inv_w[0];
    float spread = 0.0f;
    for (int i = 1; i < 3; i++) {
        lo = t->inv_w[i] < lo ? t->inv_w[i] : lo;
        hi = t->inv_w[i] > hi ? t->inv_w[i] : hi;
    }
    for (int k = 0; k < 4; k++) {
        float cl = t->color[0][k], ch = t->color[0][k];
        for (int i = 1; i < 3; i++) {
            cl = t->color[i][k] < cl ? t->color[i][k] : cl;
            ch = t->color[i][k] > ch ? t->color[i][k] : ch;
        }
        spread = ch - cl > spread ? ch - cl : spread;
    }
    /* (hi / lo - 1) / 4 * spread * 255 <= 0.5, without dividing */
    t->affine = !t->flat && lo > 0.0 && (hi - lo) * (double)spread * 255.0 <= 2.0 * lo;
    const double unit = 255.0 * 65536.0;
    for (int k = 0; k < 4 && t->affine; k++) {
        double d1 = ((double)t->color[1][k] - t->color[0][k]) * p->inv_area * unit;
        double d2 = ((double)t->color[2][k] - t->color[0][k]) * p->inv_area * unit;
        t->affine = integer_plane((double)t->color[0][k] * unit, d1, d2, p, 2.0 * unit, &t->color_origin[k],
                                  &t->color_dx[k], &t->color_dy[k]);
    }
}

void tg_setup_attributes(const tg_context *ctx, tg_triangle *t, const int order[3], int front, const double z[3],
                         const double inv_w[3], const float *colors[][2], const float *const provoking[2])
{
    for (int i = 0; i < 3; i++) {
        t->z[i] = z[order[i]];
        t->inv_w[i] = inv_w[order[i]];
        copy4(t->color[i], colors[order[i]][front ? 0 : 1]);
    }
    plane_basis basis = basis_of(t);
    depth_plane(t, &basis);
    t->flat = ctx->shade == TG_SHADE_FLAT;
    t->front = front;
    if (t->flat) copy4(t->color[0], provoking[front ? 0 : 1]);
    color_plane(t, &basis);
}

int tg_setup_triangle(const tg_context *ctx, const tg_window_vertex *a, const tg_window_vertex *b,
                      const tg_window_vertex *c, const tg_clip_vertex *provoking, tg_triangle *t)
{
    const tg_window_vertex *v[3] = {a, b, c};
    int64_t x[3], y[3];
    double z[3], inv_w[3];
    const float *colors[3][2];
    for (int i = 0; i < 3; i++) {
        x[i] = tg_snap(v[i]->x);
        y[i] = tg_snap(v[i]->y);
        z[i] = v[i]->z;
        inv_w[i] = v[i]->inv_w;
        colors[i][0] = v[i]->front;
        colors[i][1] = v[i]->back;
    }
    int order[3], front;
    if (!tg_setup_geometry(ctx, ctx->cull, x, y, t, order, &front)) return 0;
    const float *prov[2] = {provoking->v + TG_FRONT_R, provoking->v + TG_BACK_R};
    tg_setup_attributes(ctx, t, order, front, z, inv_w, colors, prov);
    return 1;
}
