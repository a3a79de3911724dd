/* Radii and centres that single precision cannot hold (precision.h). */
#include "precision.h"

#include <math.h>
#include <stdio.h>

static double largest_coordinate(double x, double y, double z)
{
    double m = fabs(x);
    if (fabs(y) > m) m = fabs(y);
    if (fabs(z) > m) m = fabs(z);
    return m;
}

/* TG_RADIUS_STEPS float steps at magnitude m (a float has 24 bits). */
static double float_steps(double m)
{
    int e;
    frexp(m, &e);
    return m > 0 ? ldexp(TG_RADIUS_STEPS, e - 24) : 0;
}

double tg_least_radius(double x, double y, double z)
{
    double steps = float_steps(largest_coordinate(x, y, z));
    return steps > TG_RADIUS_FLOOR ? steps : TG_RADIUS_FLOOR;
}

void tg_least_radius_text(double x, double y, double z, char *buf, size_t size)
{
    double m = largest_coordinate(x, y, z), steps = float_steps(m);
    if (steps > TG_RADIUS_FLOOR)
        snprintf(buf, size,
                 "a radius of at least %g for a centre at %g (%d float steps there; smaller rings collapse onto their "
                 "centre in single precision)",
                 steps, m, TG_RADIUS_STEPS);
    else
        snprintf(buf, size, "a radius of at least %g (smaller rings collapse onto their centre in single precision)", TG_RADIUS_FLOOR);
}

int tg_centres_merge_in_float(const tg_row *a, const tg_row *b)
{
    int same = a->x == b->x && a->y == b->y && a->z == b->z;
    return !same && (float)a->x == (float)b->x && (float)a->y == (float)b->y && (float)a->z == (float)b->z;
}

int tg_check_precision(const tg_centreline *c, tg_error *err)
{
    char least[200];
    for (size_t p = 0; p < c->path_count; p++)
        for (size_t i = c->paths[p].first; i < c->paths[p].first + c->paths[p].count; i++) {
            const tg_row *r = &c->rows[i];
            double small = r->minor < r->major ? r->minor : r->major;
            if (!(small >= tg_least_radius(r->x, r->y, r->z))) {
                tg_least_radius_text(r->x, r->y, r->z, least, sizeof least);
                snprintf(err->message, sizeof err->message, "line %d: expected %s, found %g", r->line, least, small);
                return -1;
            }
            if (i > c->paths[p].first && tg_centres_merge_in_float(r - 1, r)) {
                snprintf(err->message, sizeof err->message,
                         "line %d: expected a centre apart from the previous row's (line %d) in single precision, found one "
                         "that rounds to the same point", r->line, r[-1].line);
                return -1;
            }
        }
    return 0;
}
