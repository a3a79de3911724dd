/* Stage 6b: rasterisation with integer edge functions.
 *
 * For edge i, from vertex j = i+1 to k = i+2 (snapped, sub-pixel units),
 *
 *   E_i(p) = (x_k - x_j) * (p.y - y_j) - (y_k - y_j) * (p.x - x_j)
 *
 * is twice the area of the triangle (j, k, p): positive inside. A pixel is
 * covered when its centre has E_i + bias_i >= 0 for all three edges, the bias
 * being the top-left rule of setup.c. Everything is exact in int64_t, so
 * coverage never depends on the order pixels or triangles are visited.
 * E_i / area2 are the barycentric weights the fragment stage interpolates with.
 * Each row's covered span is found by solving the three edge inequalities
 * for the pixel index, again exactly, so long thin triangles cost no more
 * than the pixels they cover.
 */
#include "pipeline.h"

/* The pixels k = 0, 1, ... of a row where e + k * step >= 0, as [lo, hi]
 * intersected into *lo, *hi. Exact: the bound is estimated in double, with
 * inv = 1 / step computed once per triangle (a division per edge and row
 * cost as much as the rest of a short span), and then corrected with the
 * exact integer test, so these are the very pixels that testing each one
 * would find. */
static void clip_span(int64_t e, int64_t step, double inv, int64_t *lo, int64_t *hi)
{
    if (step > 0) {
        if (e >= 0) return;
        double estimate = (double)-e * inv;  /* first k with e + k step >= 0, within one */
        if (estimate > (double)*hi + 1.0) {
            *hi = -1;
            return;
        }
        int64_t k = (int64_t)estimate;
        while (e + k * step < 0) k++;
        while (k > 0 && e + (k - 1) * step >= 0) k--;
        if (k > *lo) *lo = k;
    } else if (step < 0) {
        if (e < 0) {
            *hi = -1;  /* already negative and falling: nothing */
            return;
        }
        double estimate = (double)e * -inv;  /* last k with e + k step >= 0, within one */
        if (estimate >= (double)*hi + 1.0) return;
        int64_t k = (int64_t)estimate;
        while (k >= 0 && e + k * step < 0) k--;
        while (e + (k + 1) * step >= 0) k++;
        if (k < *hi) *hi = k;
    } else if (e < 0) {
        *hi = -1;
    }
}

void tg_rasterise_triangle(tg_context *ctx, const tg_triangle *t)
{
    tg_complete_clear(ctx);  /* one triangle at a time: not in a stripe that clears its rows */
    if (ctx->slow) {  /* slow motion: the frame so far */
        if (ctx->slow->budget && ctx->slow->count >= ctx->slow->budget) return;
        ctx->slow->count++;
    }
    ctx->stats.drawn++;
    ctx->stats.fragments += tg_rasterise_rows(ctx, t, t->min_row, t->max_row);
}

size_t tg_rasterise_rows(const tg_context *ctx, const tg_triangle *t, int first_row, int last_row)
{
    if (first_row < t->min_row) first_row = t->min_row;
    if (last_row > t->max_row) last_row = t->max_row;
    if (first_row > last_row) return 0;
    size_t fragments = 0;
    const int64_t one = TG_SUBPIXEL_ONE, half = TG_SUBPIXEL_ONE / 2;
    int64_t step[3], down[3], e[3];  /* E_i: one pixel right, one row down, at the first row's min_x */
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        step[i] = -(t->y[k] - t->y[j]) * one;
        down[i] = (t->x[k] - t->x[j]) * one;
        e[i] = tg_edge_at(t, i, t->min_x * one + half, first_row * one + half);
    }
    /* Narrow boxes: walking to the run is cheaper than solving for it. */
    int narrow = t->max_x - t->min_x < 8;
    double inv[3] = {0, 0, 0};
    for (int i = 0; i < 3 && !narrow; i++) inv[i] = step[i] ? 1.0 / (double)step[i] : 0.0;
    tg_plane_walk walk;
    int planes = tg_plane_walk_start(ctx, t, first_row, &walk);
    for (int row = first_row; row <= last_row; row++, e[0] += down[0], e[1] += down[1], e[2] += down[2]) {
        if (planes && row > first_row) tg_plane_walk_down(t, &walk);
        int64_t lo = 0, hi = t->max_x - t->min_x;
        if (narrow) {  /* the covered pixels of a row are one run: find its ends */
            int64_t b0 = e[0] + t->bias[0], b1 = e[1] + t->bias[1], b2 = e[2] + t->bias[2];
            while (lo <= hi && (b0 < 0 || b1 < 0 || b2 < 0)) lo++, b0 += step[0], b1 += step[1], b2 += step[2];
            int64_t end = lo;
            while (end <= hi && b0 >= 0 && b1 >= 0 && b2 >= 0) end++, b0 += step[0], b1 += step[1], b2 += step[2];
            hi = end - 1;
        } else {
            for (int i = 0; i < 3; i++) clip_span(e[i] + t->bias[i], step[i], inv[i], &lo, &hi);
        }
        if (lo > hi) continue;
        fragments += (size_t)(hi - lo + 1);
        if (planes) tg_plane_span(ctx, t, &walk, row, t->min_x + (int)lo, t->min_x + (int)hi);
        else tg_triangle_span(ctx, t, row, t->min_x + (int)lo, t->min_x + (int)hi, e[0] + step[0] * lo,
                         e[1] + step[1] * lo, e[2] + step[2] * lo, step);
    }
    return fragments;
}
