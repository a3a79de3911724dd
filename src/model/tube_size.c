/* The mesh's size, known from the rings' count before the rings or the
 * mesh take any memory: its vertices, triangles, marks and chunks, the
 * bytes the build holds at its peak, and the advice when it is too large.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

mesh_size tg_mesh_size_for(const tg_ring_list *rings, const tg_tube_options *o, size_t caps)
{
    mesh_size s = {0, 0, 0, 0, 0, 0};
    size_t n = (size_t)o->sides;
    for (size_t p = 0; p < rings->path_total; p++) {
        size_t m = rings->path_count[p], segments = m - 1;
        s.chunks += (segments + TG_CHUNK_SEGMENTS - 1) / TG_CHUNK_SEGMENTS;
        s.vertices += tg_shared_vertices(o) ? m * n : segments * n * (o->normals == TG_NORMALS_SEED ? 4 : 2);
        s.triangles += segments * n * 2;
        if (o->marks) s.marks += o->normals == TG_NORMALS_SEED ? SEED_PATCHES * (m / 2) : segments / 2;
    }
    s.vertices += 4 * s.marks;
    s.triangles += 2 * s.marks;
    /* A cap: its rings and its apex; the strips between the rings and the
     * fan to the apex (tube_caps.c); a chunk of its own. */
    size_t cap_rings = (size_t)tg_cap_rings(o->caps, o->sides);
    if (cap_rings) {
        s.caps = caps;
        s.vertices += caps * (cap_rings * n + 1);
        s.triangles += caps * ((cap_rings - 1) * 2 * n + n);
        s.chunks += caps;
    }
    return s;
}

int tg_make_rings(const tg_centreline *c, const tg_tube_options *o, tg_ring_list *rings)
{
    return o->geometry == TG_GEOMETRY_SEED ? tg_rings_seed(c, rings) : tg_rings_auto(c, o->sharp_bend, o->resample, rings);
}

/* Each path's ring count (in path_count, path_total and count; the rest
 * left empty), as tg_make_rings would make them. */
int tg_count_rings(const tg_centreline *c, const tg_tube_options *o, tg_ring_list *counts)
{
    memset(counts, 0, sizeof *counts);
    counts->path_count = malloc((c->path_count ? c->path_count : 1) * sizeof *counts->path_count);
    if (!counts->path_count) return -1;
    counts->path_total = c->path_count;
    if (o->geometry == TG_GEOMETRY_AUTO) {
        if (tg_rings_auto_count(c, o->sharp_bend, o->resample, counts->path_count, &counts->count) == 0) return 0;
        free(counts->path_count);
        counts->path_count = NULL;
        return -1;
    }
    for (size_t p = 0; p < c->path_count; p++) counts->path_count[p] = c->paths[p].count, counts->count += c->paths[p].count;
    return 0;
}

mesh_size tg_runs_size(const wall_runs *w, const tg_tube_options *o)
{
    mesh_size s = tg_mesh_size_for(&w->walls, o, w->caps.count);
    for (size_t i = 0; i < w->joins.site_count; i++) {
        const join_site *site = &w->joins.sites[i];
        if (!site->joined) continue;
        s.vertices += site->mesh.vertex_count, s.joins += site->mesh.vertex_count;
        s.triangles += site->mesh.triangle_count;
        s.chunks++;
    }
    return s;
}

size_t tg_tube_triangle_count(const tg_centreline *c, const tg_tube_options *o)
{
    tg_ring_list rings;
    cap_ends ends;
    wall_runs runs;
    if (tg_cap_ends_find(c, o->caps, &ends) != 0) return 0;
    size_t triangles = 0;
    if (tg_make_rings(c, o, &rings) == 0) {
        if (tg_runs_make(c, o, &rings, &ends, &runs) == 0) triangles = tg_runs_size(&runs, o).triangles, tg_runs_free(&runs);
        tg_rings_free(&rings);
    }
    tg_cap_ends_free(&ends);
    return triangles;
}

/* The advice of a mesh over TG_MAX_VERTICES: the sides that would fit, or,
 * when not even the fewest do, that the file has too many rows. */
void tg_too_many_vertices(const tg_ring_list *counts, size_t rows, const tg_tube_options *o, size_t caps, tg_error *err)
{
    mesh_size s = tg_mesh_size_for(counts, o, caps);
    size_t marks = 4 * s.marks + s.caps;  /* the marks' vertices and the caps' apexes are the same at any side count */
    size_t per_side = (s.vertices - marks + (size_t)o->sides - 1) / (size_t)o->sides;
    size_t fit = marks < TG_MAX_VERTICES && per_side ? (TG_MAX_VERTICES - marks) / per_side : 0;
    if (fit >= TG_MIN_SIDES) {
        snprintf(err->message, sizeof err->message, "expected a mesh of at most %u vertices, found %zu: use --sides %zu or fewer",
                 TG_MAX_VERTICES, s.vertices, fit);
        return;
    }
    tg_tube_options fewest = *o;
    fewest.sides = TG_MIN_SIDES;
    mesh_size least = tg_mesh_size_for(counts, &fewest, caps);
    char also[80] = "";
    if (o->sides != TG_MIN_SIDES) snprintf(also, sizeof also, " and %zu even at --sides %d", least.vertices, TG_MIN_SIDES);
    snprintf(err->message, sizeof err->message,
             "expected a mesh of at most %u vertices, found %zu at --sides %d%s, the fewest: too many rows "
             "(%zu rows make %zu rings with the rounded corners; about %.0f such rows fit)",
             TG_MAX_VERTICES, s.vertices, o->sides, also, rows, counts->count,
             (double)rows * TG_MAX_VERTICES / (double)least.vertices);
}

size_t tg_tube_bytes(size_t rows, size_t rings, size_t vertices, size_t triangles)
{
    /* The rows, the rings (and the row of each), and per vertex its position, normal and colour
     * (40 bytes) and the coarse copies for the level of detail (9 bytes);
     * three indices a triangle; a chunk per TG_CHUNK_SEGMENTS rings. */
    double bytes = (double)rows * sizeof(tg_row) + (double)rings * (sizeof(tg_ring) + sizeof(ring_stats) + sizeof(size_t)) +
                   (double)vertices * 49.0 + (double)triangles * 3 * sizeof(uint32_t) +
                   ((double)rings / TG_CHUNK_SEGMENTS + 2) * sizeof(tg_chunk);
    return bytes < (double)((size_t)-1 / 2) ? (size_t)bytes : (size_t)-1 / 2;
}
