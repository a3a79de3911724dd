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

tg_window_vertex tg_to_window(const tg_context *ctx, const tg_clip_vertex *v)
{
    const tg_viewport *vp = &ctx->viewport;
    double inv_w = 1.0 / (double)v->v[TG_CLIP_W];
    double nx = (double)v->v[TG_CLIP_X] * inv_w;
    double ny = (double)v->v[TG_CLIP_Y] * inv_w;
    double nz = (double)v->v[TG_CLIP_Z] * inv_w;
    double half_w = vp->width / 2.0, half_h = vp->height / 2.0;
    tg_window_vertex out;
    out.x = nx * half_w + (vp->x + half_w);
    out.y = ctx->fb->height - (ny * half_h + (vp->y + half_h));
    out.z = nz * ((ctx->depth_far - ctx->depth_near) / 2.0) + (ctx->depth_near + ctx->depth_far) / 2.0;
    out.inv_w = inv_w;
    out.front = v->v + TG_FRONT_R;
    out.back = v->v + TG_BACK_R;
    return out;
}
