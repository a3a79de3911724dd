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
 */
#include "pipeline.h"

static int64_t edge_at(const tg_triangle *t, int i, int64_t px, int64_t py)
{
    int j = (i + 1) % 3, k = (i + 2) % 3;
    return (t->x[k] - t->x[j]) * (py - t->y[j]) - (t->y[k] - t->y[j]) * (px - t->x[j]);
}

void tg_rasterise_triangle(const tg_context *ctx, const tg_triangle *t)
{
    const int64_t one = TG_SUBPIXEL_ONE, half = TG_SUBPIXEL_ONE / 2;
    int64_t step[3];  /* change of E_i for one pixel to the right */
    for (int i = 0; i < 3; i++) step[i] = -(t->y[(i + 2) % 3] - t->y[(i + 1) % 3]) * one;

    for (int row = t->min_row; row <= t->max_row; row++) {
        int64_t py = row * one + half, px = t->min_x * one + half;
        int64_t e[3];
        for (int i = 0; i < 3; i++) e[i] = edge_at(t, i, px, py);
        for (int x = t->min_x; x <= t->max_x; x++) {
            if (e[0] + t->bias[0] >= 0 && e[1] + t->bias[1] >= 0 && e[2] + t->bias[2] >= 0)
                tg_triangle_fragment(ctx, t, x, row, e);
            for (int i = 0; i < 3; i++) e[i] += step[i];
        }
    }
}
