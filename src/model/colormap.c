/* The colour maps and scales of 3dgen/colormap.h. A map is its published
 * table of 256 colours (colormap_data.c), entry k standing at t = k / 255,
 * and a colour between two entries is the straight line between them in
 * RGB, as matplotlib's ListedColormap resampled linearly gives. */
#include "3dgen/colormap.h"

#include <math.h>

#include "colormap_data.h"

tg_color tg_colormap_at(tg_colormap map, double t)
{
    if (!(t > 0)) t = 0;  /* NaN too */
    if (t > 1) t = 1;
    if ((unsigned)map >= TG_COLORMAP_TABLE_COUNT) {  /* grey */
        float g = (float)t;
        return (tg_color){g, g, g, 1};
    }
    const double (*table)[3] = TG_COLORMAP_TABLES[map];
    double x = t * 255.0;
    size_t k = (size_t)floor(x);
    if (k >= 255) return (tg_color){(float)table[255][0], (float)table[255][1], (float)table[255][2], 1};
    double f = x - (double)k;
    const double *a = table[k], *b = table[k + 1];
    return (tg_color){(float)(a[0] + f * (b[0] - a[0])), (float)(a[1] + f * (b[1] - a[1])), (float)(a[2] + f * (b[2] - a[2])), 1};
}

double tg_color_scale_place(const tg_color_scale *s, double value)
{
    /* In halves, so that neither the span nor the distance from lo can
     * overflow for finite numbers; halving is exact, so for every other
     * value this is (value - lo) / (hi - lo) to the bit. */
    double span = s->hi / 2 - s->lo / 2;
    if (!(span > 0)) return 0;
    double t = (value / 2 - s->lo / 2) / span;
    if (!(t > 0)) return 0;
    return t < 1 ? t : 1;
}

tg_color tg_color_scale_at(const tg_color_scale *s, double value) { return tg_colormap_at(s->map, tg_color_scale_place(s, value)); }
