/* A centreline's rows coloured by a value of each (3dgen/colormap.h):
 * the values 3dgen itself knows of every file (the radius, the distance
 * along the path), and the colours set from any values on a scale. The
 * tube takes its colours from the rows, so colouring them before the
 * build colours the wall, ring by ring. */
#include <math.h>

#include "3dgen/colormap.h"

void tg_row_radii(const tg_centreline *c, double *out)
{
    for (size_t i = 0; i < c->row_count; i++) out[i] = (c->rows[i].major + c->rows[i].minor) / 2;
}

void tg_row_distances(const tg_centreline *c, double *out)
{
    for (size_t p = 0; p < c->path_count; p++) {
        const tg_path *path = &c->paths[p];
        double length = 0;
        out[path->first] = 0;
        for (size_t i = path->first + 1; i < path->first + path->count; i++) {
            const tg_row *a = &c->rows[i - 1], *b = &c->rows[i];
            double dx = b->x - a->x, dy = b->y - a->y, dz = b->z - a->z;
            length += sqrt(dx * dx + dy * dy + dz * dz);
            out[i] = length;
        }
    }
}

void tg_values_range(const double *values, size_t n, double *lo, double *hi)
{
    *lo = *hi = values[0];
    for (size_t i = 1; i < n; i++) {
        if (values[i] < *lo) *lo = values[i];
        if (values[i] > *hi) *hi = values[i];
    }
}

void tg_color_rows(tg_centreline *c, const double *values, const tg_color_scale *s)
{
    for (size_t i = 0; i < c->row_count; i++) {
        tg_color k = tg_color_scale_at(s, values[i]);
        c->rows[i].r = k.r, c->rows[i].g = k.g, c->rows[i].b = k.b;
    }
}
