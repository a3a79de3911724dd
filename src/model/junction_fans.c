/* The port rings put back into the piece: the hull and the refinement
 * used only every few vertices of a port (its coarse vertices), so that
 * the piece away from the ports has the coarse edges it needs; here each
 * chord between two neighbouring coarse vertices, used by exactly one
 * triangle, becomes the fan from that triangle's third corner over the
 * port's own vertices between them. The port is convex and the corner
 * behind its plane, so the fan's triangles neither fold nor overlap, and
 * each port edge is used once, in the direction the chord was. */
#include "junction_parts.h"

#include <stdlib.h>

/* The port vertex k steps round from v (same port). */
static uint32_t round_ring(uint32_t v, long k, int sides)
{
    long base = (long)(v / (uint32_t)sides) * sides, at = (long)v - base;
    return (uint32_t)(base + ((at + k) % sides + sides) % sides);
}

/* Edge a -> b as a chord: +1 walked forward round the ring (a's coarse
 * place then b's), -1 backward, 0 not two vertices of one port, 2 two
 * vertices of one port that are not neighbouring coarse vertices. */
static int chord_way(const jmesh *m, uint32_t a, uint32_t b, const int32_t *coarse, const int32_t *coarse_count)
{
    if (m->ring[a] == TG_JUNCTION_NO_RING || m->ring[a] != m->ring[b]) return 0;
    int32_t ca = coarse[a], cb = coarse[b], c = coarse_count[m->ring[a]];
    if (ca < 0 || cb < 0) return 2;
    if (cb == (ca + 1) % c) return 1;
    if (ca == (cb + 1) % c) return -1;
    return 2;
}

/* How many port edges the chord from coarse vertex a forward spans. */
static long chord_span(uint32_t a, uint32_t b, int sides)
{
    long d = ((long)b - (long)a) % sides;
    return d <= 0 ? d + sides : d;
}

static int check_chords(const jmesh *m, int sides, size_t ports, const int32_t *coarse, const int32_t *coarse_count)
{
    size_t n = ports * (size_t)sides;
    unsigned char *used = calloc(n ? n : 1, 1);
    if (!used) return TG_JUNCTION_NO_MEMORY;
    int status = TG_JUNCTION_OK;
    for (size_t t = 0; t < m->triangle_count && status == TG_JUNCTION_OK; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->tri[3 * t + (size_t)k], b = m->tri[3 * t + (size_t)(k + 1) % 3];
            int way = chord_way(m, a, b, coarse, coarse_count);
            if (way == 2) status = TG_JUNCTION_PORTS_OVERLAP;
            else if (way != 0 && used[way > 0 ? a : b]++) status = TG_JUNCTION_PORTS_OVERLAP;
        }
    for (size_t v = 0; v < n && status == TG_JUNCTION_OK; v++)
        if (coarse[v] >= 0 && used[v] != 1) status = TG_JUNCTION_PORTS_OVERLAP;
    free(used);
    return status;
}

/* Triangle t's pieces: itself, or the fan over its chord. */
static int fan_triangle(jmesh *m, const uint32_t *t, int sides, const int32_t *coarse, const int32_t *coarse_count)
{
    for (int k = 0; k < 3; k++) {
        uint32_t a = t[k], b = t[(k + 1) % 3], x = t[(k + 2) % 3];
        int way = chord_way(m, a, b, coarse, coarse_count);
        if (way == 0) continue;
        long span = way > 0 ? chord_span(a, b, sides) : chord_span(b, a, sides);
        for (long s = 0; s < span; s++) {
            uint32_t p = round_ring(a, way * s, sides), q = round_ring(a, way * (s + 1), sides);
            if (tg_jmesh_add_triangle(m, p, q, x) != 0) return -1;
        }
        return 0;
    }
    return tg_jmesh_add_triangle(m, t[0], t[1], t[2]);
}

int tg_jmesh_graft_ports(jmesh *m, int sides, size_t ports, const int32_t *coarse, const int32_t *coarse_count)
{
    int status = check_chords(m, sides, ports, coarse, coarse_count);
    if (status != TG_JUNCTION_OK) return status;
    size_t old = m->triangle_count;
    uint32_t *tri = m->tri;
    m->tri = NULL, m->triangle_count = m->triangle_cap = 0;
    for (size_t t = 0; t < old && status == TG_JUNCTION_OK; t++)
        if (fan_triangle(m, tri + 3 * t, sides, coarse, coarse_count) != 0) status = TG_JUNCTION_NO_MEMORY;
    free(tri);
    return status;
}
