/* Seed geometry: rings exactly as the thesis builds them (section 4.7.1,
 * program-facts.md). Row n with centre P, angle theta and radius r gives
 *
 *     P + r cos(phi) X + r sin(phi) (cos(theta) Y + sin(theta) Z)
 *
 * so every ring's plane holds the world X axis: a model can bend only in the
 * YZ plane (thesis 5.3.3). With the revised format (Table 5.1) the minor
 * radius lies along X and the major along (0, cos theta, sin theta). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rings.h"

int tg_rings_alloc(tg_ring_list *list, size_t rings, size_t paths)
{
    memset(list, 0, sizeof *list);
    list->rings = malloc((rings ? rings : 1) * sizeof *list->rings);
    list->path_first = malloc((paths ? paths : 1) * sizeof *list->path_first);
    list->path_count = malloc((paths ? paths : 1) * sizeof *list->path_count);
    if (!list->rings || !list->path_first || !list->path_count) {
        tg_rings_free(list);
        return -1;
    }
    return 0;
}

void tg_rings_free(tg_ring_list *list)
{
    free(list->rings);
    free(list->path_first);
    free(list->path_count);
    memset(list, 0, sizeof *list);
}

int tg_rings_seed(const tg_centreline *c, tg_ring_list *out)
{
    if (tg_rings_alloc(out, c->row_count, c->path_count) != 0) return -1;
    for (size_t i = 0; i < c->row_count; i++) {
        const tg_row *row = &c->rows[i];
        tg_ring *ring = &out->rings[i];
        double ct = tg_cos_deg(row->angle), st = tg_sin_deg(row->angle);
        ring->centre = dv(row->x, row->y, row->z);
        ring->u = dv(row->minor, 0, 0);
        ring->v = dv(0, row->major * ct, row->major * st);
        ring->plane_normal = dv(0, -st, ct);  /* X cross (0, cos, sin) */
        ring->rgb[0] = row->r, ring->rgb[1] = row->g, ring->rgb[2] = row->b;
        ring->row = i;
    }
    for (size_t p = 0; p < c->path_count; p++) {
        out->path_first[p] = c->paths[p].first;
        out->path_count[p] = c->paths[p].count;
    }
    out->count = c->row_count;
    out->path_total = c->path_count;
    return 0;
}
