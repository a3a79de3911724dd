/* What a parsed centreline is made of: its extent and lengths, and its end. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"

void tg_centreline_free(tg_centreline *c)
{
    free(c->rows);
    free(c->paths);
    memset(c, 0, sizeof *c);
}

tg_bounds tg_centreline_bounds(const tg_centreline *c)
{
    tg_path all = {0, c->row_count};
    return tg_path_bounds(c, &all);
}

tg_bounds tg_path_bounds(const tg_centreline *c, const tg_path *path)
{
    tg_bounds b = {tg_v3(0, 0, 0), tg_v3(0, 0, 0)};
    for (size_t i = path->first; i < path->first + path->count; i++) {
        tg_vec3 p = tg_v3((float)c->rows[i].x, (float)c->rows[i].y, (float)c->rows[i].z);
        if (i == path->first) b.min = b.max = p;
        if (p.x < b.min.x) b.min.x = p.x;
        if (p.y < b.min.y) b.min.y = p.y;
        if (p.z < b.min.z) b.min.z = p.z;
        if (p.x > b.max.x) b.max.x = p.x;
        if (p.y > b.max.y) b.max.y = p.y;
        if (p.z > b.max.z) b.max.z = p.z;
    }
    return b;
}

double tg_path_length(const tg_centreline *c, const tg_path *p)
{
    double length = 0;
    for (size_t i = p->first + 1; i < p->first + p->count; i++) {
        double dx = c->rows[i].x - c->rows[i - 1].x, dy = c->rows[i].y - c->rows[i - 1].y,
               dz = c->rows[i].z - c->rows[i - 1].z;
        length += sqrt(dx * dx + dy * dy + dz * dz);
    }
    return length;
}
