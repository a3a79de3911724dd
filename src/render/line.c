/* Stage 6c: line rasterisation (GL_LINES, the wireframe stage view, the
 * layout window's centreline).
 *
 * A digital differential analyser in fixed point: along the major axis, one
 * pixel for every pixel centre in the half-open span [start, end) of the
 * segment, so the segments of a monotonic polyline meet without a gap or a
 * double pixel; the minor coordinate is the exact integer line through the
 * snapped endpoints at that centre. A line exactly between two pixels
 * lights the one to its left (a steep line) or above it (a flat one), as
 * Mesa's one-pixel-wide line rectangle with its top-left fill rule does:
 * the GL diamond rule leaves that case open (GL 1.5 section 3.4.1), and
 * the thesis's layout window draws its path on such lines. Depth and colour are interpolated
 * linearly along the segment and go through the usual depth test.
 */
#include "pipeline.h"

static int inside_viewport(const tg_context *ctx, int x, int64_t row)
{
    const tg_viewport *vp = &ctx->viewport;
    int64_t top = (int64_t)ctx->fb->height - vp->y - vp->height;
    return x >= 0 && x < ctx->fb->width && row >= 0 && row < ctx->fb->height && x >= vp->x &&
           x < vp->x + vp->width && row >= top && row < top + vp->height;
}

static void plot(const tg_context *ctx, const tg_window_vertex *a, const tg_window_vertex *b,
                 double t, int64_t major, int64_t minor, int x_major)
{
    int x = (int)(x_major ? major : minor);
    int64_t row = x_major ? minor : major;
    if (!inside_viewport(ctx, x, row)) return;
    float rgba[4];
    for (int k = 0; k < 4; k++) rgba[k] = (float)(a->front[k] + t * (b->front[k] - a->front[k]));
    tg_fragment(ctx, x, (int)row, a->z + t * (b->z - a->z), rgba);
}

void tg_rasterise_line(tg_context *ctx, const tg_window_vertex *a, const tg_window_vertex *b)
{
    tg_complete_clear(ctx);  /* drawn here and now: not in a stripe that clears its rows */
    const int64_t one = TG_SUBPIXEL_ONE, half = TG_SUBPIXEL_ONE / 2;
    int64_t ax = tg_snap(a->x), ay = tg_snap(a->y), bx = tg_snap(b->x), by = tg_snap(b->y);
    int64_t dx = bx - ax, dy = by - ay;
    int x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    /* Work along the major axis u, with the minor axis v. */
    int64_t u0 = x_major ? ax : ay, v0 = x_major ? ay : ax;
    int64_t du = x_major ? dx : dy, dv = x_major ? dy : dx;
    if (du == 0) return;  /* shorter than a sub-pixel */
    int64_t sign = du > 0 ? 1 : -1;
    /* Pixel centres c = p * one + half with u0 <= c < u0 + du (or mirrored). */
    int64_t first = sign > 0 ? tg_floor_div(u0 - half + one - 1, one) : tg_floor_div(u0 - half, one);
    int64_t limit = sign > 0 ? tg_floor_div(u0 + du - half + one - 1, one) : tg_floor_div(u0 + du - half, one);
    for (int64_t p = first; p != limit; p += sign) {
        int64_t c = p * one + half;
        int64_t off = (c - u0) * sign, len = du * sign;            /* both >= 0 */
        int64_t v = v0 + tg_floor_div(off * dv + len / 2, len);
        plot(ctx, a, b, (double)off / (double)len, p, tg_floor_div(x_major ? v : v - 1, one), x_major);
    }
}
