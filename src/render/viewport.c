/* Stage 5: perspective divide and viewport transform (GL 1.5 spec, 2.11.1).
 *
 *   ndc    = clip.xyz / clip.w
 *   window = (ndc.x * w/2 + x + w/2,  ndc.y * h/2 + y + h/2,
 *             ndc.z * (f - n)/2 + (n + f)/2)           glViewport, glDepthRange
 *
 * Window coordinates have their origin at the bottom-left corner, y up. Images
 * (PNG, SDL surfaces) store the top row first, so the pipeline works from here
 * on in IMAGE coordinates: x_image = x_window, y_image = height - y_window.
 * Pixel (column i, row j) of the image has its centre at (i + 0.5, j + 0.5),
 * which is window pixel (i, height - 1 - j).
 */
#include "pipeline.h"

#include <math.h>

/* The viewport's numbers, as the formulas above use them. */
typedef struct window_map { double half_w, x0, half_h, y0, height; } window_map;

static window_map map_of(const tg_context *ctx)
{
    const tg_viewport *vp = &ctx->viewport;
    double half_w = vp->width / 2.0, half_h = vp->height / 2.0;
    window_map m = {.half_w = half_w, .x0 = vp->x + half_w, .half_h = half_h, .y0 = vp->y + half_h,
                    .height = (double)ctx->fb->height};
    return m;
}

/* Window x and y (image rows) of a clip-space point (cx, cy), given 1/w. */
static inline double window_x(const window_map *m, float cx, double inv_w) { return (double)cx * inv_w * m->half_w + m->x0; }
static inline double window_y(const window_map *m, float cy, double inv_w)
{
    return m->height - ((double)cy * inv_w * m->half_h + m->y0);
}

/* Window depth from clip z, given 1/w (glDepthRange). */
static inline double window_z(const tg_context *ctx, float cz, double inv_w)
{
    double nz = (double)cz * inv_w;
    return nz * ((ctx->depth_far - ctx->depth_near) / 2.0) + (ctx->depth_near + ctx->depth_far) / 2.0;
}

tg_window_vertex tg_to_window(const tg_context *ctx, const tg_clip_vertex *v)
{
    double inv_w = 1.0 / (double)v->v[TG_CLIP_W];
    window_map m = map_of(ctx);
    tg_window_vertex out;
    out.x = window_x(&m, v->v[TG_CLIP_X], inv_w);
    out.y = window_y(&m, v->v[TG_CLIP_Y], inv_w);
    out.z = window_z(ctx, v->v[TG_CLIP_Z], inv_w);
    out.inv_w = inv_w;
    out.front = v->v + TG_FRONT_R;
    out.back = v->v + TG_BACK_R;
    return out;
}

/* tg_snap for a coordinate known to be well inside the snap limit (and a
 * number): the clamp would change nothing, so it is left out. */
static inline int32_t snap_unclamped(double coordinate)
{
    double s = coordinate * TG_SUBPIXEL_ONE + 0.5;
    int32_t t = (int32_t)s;  /* towards zero... */
    return t - ((double)t > s); /* ...so this is floor(s) */
}

int tg_window_within_snap_limit(const tg_context *ctx)
{
    const tg_viewport *vp = &ctx->viewport;
    double g = ctx->guard_band + 1.0, h = (double)ctx->fb->height;  /* a pixel more for rounding at the planes */
    double ends[4] = {vp->x - g, (double)vp->x + vp->width + g, h - ((double)vp->y + vp->height + g), h - (vp->y - g)};
    for (int i = 0; i < 4; i++)
        if (!(fabs(ends[i]) * TG_SUBPIXEL_ONE < TG_SNAP_LIMIT / 2)) return 0;
    return 1;
}

void tg_window_snapped_inside(const tg_context *ctx, const tg_clip_run *run, int32_t sx[TG_VERTEX_RUN],
                              int32_t sy[TG_VERTEX_RUN], double z[TG_VERTEX_RUN], double inv_w[TG_VERTEX_RUN])
{
    const window_map m = map_of(ctx);
    for (int i = 0; i < TG_VERTEX_RUN; i++) {
        inv_w[i] = 1.0 / (double)run->w[i];
        sx[i] = snap_unclamped(window_x(&m, run->x[i], inv_w[i]));
        sy[i] = snap_unclamped(window_y(&m, run->y[i], inv_w[i]));
        z[i] = window_z(ctx, run->z[i], inv_w[i]);
    }
}

void tg_window_snapped(const tg_context *ctx, const tg_clip_run *run, int32_t sx[TG_VERTEX_RUN], int32_t sy[TG_VERTEX_RUN],
                       double z[TG_VERTEX_RUN], double inv_w[TG_VERTEX_RUN])
{
    const window_map m = map_of(ctx);
    for (int i = 0; i < TG_VERTEX_RUN; i++) {
        inv_w[i] = 1.0 / (double)run->w[i];
        sx[i] = (int32_t)tg_snap(window_x(&m, run->x[i], inv_w[i]));
        sy[i] = (int32_t)tg_snap(window_y(&m, run->y[i], inv_w[i]));
        z[i] = window_z(ctx, run->z[i], inv_w[i]);
    }
}
