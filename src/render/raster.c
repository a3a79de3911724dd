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

static int64_t edge_at(const tg_triangle *t, int i, int64_t px, int64_t py)
{
    int j = (i + 1) % 3, k = (i + 2) % 3;
    return (t->x[k] - t->x[j]) * (py - t->y[j]) - (t->y[k] - t->y[j]) * (px - t->x[j]);
}

/* Ceiling division for a positive divisor. */
static int64_t ceil_div(int64_t a, int64_t b) { return -tg_floor_div(-a, b); }

/* The pixels k = 0, 1, ... of a row where e + k * step >= 0, as [lo, hi]
 * intersected into *lo, *hi. Exact integers: the same pixels as testing each
 * one, without walking the empty part of a long thin triangle's box. */
static void clip_span(int64_t e, int64_t step, int64_t *lo, int64_t *hi)
{
    if (step > 0) {
        if (e < 0) {
            int64_t k = ceil_div(-e, step);
            if (k > *lo) *lo = k;
        }
    } else if (step < 0) {
        if (e < 0) {
            *hi = -1;  /* already negative and falling: nothing */
            return;
        }
        int64_t k = tg_floor_div(e, -step);
        if (k < *hi) *hi = k;
    } else if (e < 0) {
        *hi = -1;
    }
}

void tg_rasterise_triangle(const tg_context *ctx, const tg_triangle *t)
{
    if (ctx->slow) {  /* slow motion: the frame so far */
        if (ctx->slow->budget && ctx->slow->count >= ctx->slow->budget) return;
        ctx->slow->count++;
    }
    tg_rasterise_rows(ctx, t, t->min_row, t->max_row);
}

void tg_rasterise_rows(const tg_context *ctx, const tg_triangle *t, int first_row, int last_row)
{
    if (first_row < t->min_row) first_row = t->min_row;
    if (last_row > t->max_row) last_row = t->max_row;
    const int64_t one = TG_SUBPIXEL_ONE, half = TG_SUBPIXEL_ONE / 2;
    int64_t step[3];  /* change of E_i for one pixel to the right */
    for (int i = 0; i < 3; i++) step[i] = -(t->y[(i + 2) % 3] - t->y[(i + 1) % 3]) * one;

    /* Narrow boxes: testing each pixel is cheaper than solving for the span. */
    int narrow = t->max_x - t->min_x < 8;
    for (int row = first_row; row <= last_row; row++) {
        int64_t py = row * one + half, px = t->min_x * one + half;
        int64_t e[3], lo = 0, hi = t->max_x - t->min_x;
        for (int i = 0; i < 3; i++) e[i] = edge_at(t, i, px, py);
        if (narrow) {
            for (int x = t->min_x; x <= t->max_x; x++) {
                if (e[0] + t->bias[0] >= 0 && e[1] + t->bias[1] >= 0 && e[2] + t->bias[2] >= 0)
                    tg_triangle_fragment(ctx, t, x, row, e);
                for (int i = 0; i < 3; i++) e[i] += step[i];
            }
            continue;
        }
        for (int i = 0; i < 3; i++) clip_span(e[i] + t->bias[i], step[i], &lo, &hi);
        for (int i = 0; i < 3; i++) e[i] += step[i] * lo;
        for (int64_t k = lo; k <= hi; k++) {
            tg_triangle_fragment(ctx, t, t->min_x + (int)k, row, e);
            for (int i = 0; i < 3; i++) e[i] += step[i];
        }
    }
}
