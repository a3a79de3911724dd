/* The walls' runs: each path's rings, cut where joined junctions leave
 * rings out (tube_joins.c), into the runs of rings the walls are built
 * from, each from a path end or a port to a path end or a port; and,
 * after the caps, the junctions' pieces themselves (a chunk each).
 *
 * Without junctions (the option off, the seed geometry, a single path)
 * every path is one run and the tube is built as it always was.
 */
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

static int joins_wanted(const tg_centreline *c, const tg_tube_options *o)
{
    return o->junctions && o->geometry == TG_GEOMETRY_AUTO && tg_shared_vertices(o) && c->path_count > 1;
}

/* Runs of kept rings (owner 0; all when owner is NULL), two rings at
 * least, path by path: counted (out NULL) or written. */
static size_t lay_runs(const tg_ring_list *rings, const size_t *owner, const cap_ends *ends, wall_runs *out)
{
    size_t runs = 0;
    for (size_t p = 0; p < rings->path_total; p++) {
        size_t first = rings->path_first[p], m = rings->path_count[p];
        for (size_t i = 0; i < m;) {
            while (i < m && owner && owner[first + i]) i++;
            size_t start = i;
            while (i < m && !(owner && owner[first + i])) i++;
            if (i - start < 2) continue;
            if (out) {
                unsigned char end_flags = ends->flags ? ends->flags[p] : 0, flags = 0;
                if (start == 0) flags |= end_flags & 1;
                if (i == m) flags |= end_flags & 2;
                out->walls.path_first[runs] = first + start, out->walls.path_count[runs] = i - start;
                out->walls.count += i - start;
                out->run_path[runs] = p;
                if (out->caps.flags) out->caps.flags[runs] = flags, out->caps.count += (flags & 1) + (flags >> 1);
            }
            runs++;
        }
    }
    return runs;
}

int tg_runs_make(const tg_centreline *c, const tg_tube_options *o, const tg_ring_list *rings, const cap_ends *ends,
                 wall_runs *out)
{
    memset(out, 0, sizeof *out);
    size_t *owner = NULL;
    if (joins_wanted(c, o)) {
        owner = malloc((rings->count ? rings->count : 1) * sizeof *owner);
        if (!owner || tg_joins_find(c, rings, o->sides, &o->executor, &out->joins, owner) != 0) return free(owner), -1;
    }
    size_t runs = lay_runs(rings, owner, ends, NULL), room = runs ? runs : 1;
    out->walls.rings = rings->rings;
    out->walls.path_total = runs;
    out->walls.path_first = malloc(room * sizeof(size_t));
    out->walls.path_count = malloc(room * sizeof(size_t));
    out->run_path = malloc(room * sizeof(size_t));
    out->caps.flags = ends->flags ? calloc(room, 1) : NULL;
    int ok = out->walls.path_first && out->walls.path_count && out->run_path && (!ends->flags || out->caps.flags);
    if (ok) lay_runs(rings, owner, ends, out);
    free(owner);
    if (!ok) tg_runs_free(out);
    return ok ? 0 : -1;
}

void tg_runs_free(wall_runs *w)
{
    free(w->walls.path_first), free(w->walls.path_count), free(w->run_path), free(w->caps.flags);
    tg_joins_free(&w->joins);
    memset(w, 0, sizeof *w);
}

/* ---- the pieces ---- */

/* The wall vertex of side 0 of ring `ring`, or (size_t)-1 if no run has it. */
static size_t wall_vertex_of(const wall_runs *w, const size_t *run_vertex, int sides, size_t ring)
{
    size_t lo = 0, hi = w->walls.path_total;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (w->walls.path_first[mid] + w->walls.path_count[mid] <= ring) lo = mid + 1;
        else hi = mid;
    }
    if (lo == w->walls.path_total || w->walls.path_first[lo] > ring) return (size_t)-1;
    return run_vertex[lo] + (ring - w->walls.path_first[lo]) * (size_t)sides;
}

/* tg_chunk.joined: the run's end chunk whose end ring starts at wall vertex wall. */
static void mark_joined(tg_tube *t, size_t wall)
{
    size_t n = (size_t)t->sides;
    for (size_t i = 0; i < t->chunk_count; i++) {
        tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles || !c->lod_ok) continue;
        if (c->first_of_path && c->first_vertex == wall) c->joined |= 1;
        if (c->last_of_path && c->first_vertex + (size_t)c->segments * n == wall) c->joined |= 2;
    }
}

static void build_piece(tube_builder *b, const wall_runs *w, const join_site *s, const size_t *run_vertex)
{
    tg_tube *t = b->t;
    const tg_junction_mesh *m = &s->mesh;
    size_t v0 = b->v, t0 = b->tri, n = (size_t)b->n, port_vertices = 0;
    for (size_t i = 0; i < m->vertex_count; i++) {
        const float *p = m->positions + 3 * i, *q = m->normals + 3 * i;
        store_vertex(t, b->v++, dv(p[0], p[1], p[2]), dv(q[0], q[1], q[2]), s->colours + 3 * i);
    }
    /* the ports' normals the wall's own, so that the shading runs on across the seam */
    for (size_t k = 0; k < s->arm_count; k++) {
        const join_arm *a = &w->joins.arms[s->first_arm + k];
        if (a->port == (size_t)-1) continue;
        size_t wall = wall_vertex_of(w, run_vertex, b->n, a->port);
        if (wall != (size_t)-1) memcpy(t->normals + 3 * (v0 + port_vertices), t->normals + 3 * wall, 3 * n * sizeof(float));
        if (wall != (size_t)-1) mark_joined(t, wall);
        port_vertices += n;
    }
    for (size_t i = 0; i < 3 * m->triangle_count; i++) t->indices[3 * t0 + i] = (uint32_t)(v0 + m->indices[i]);
    b->tri += m->triangle_count;
    tg_chunk *c = tg_chunk_add(t, v0, b->v, t0, b->tri);
    c->junction = s->node + 1;
    c->winding = 1;  /* counter-clockwise seen from outside, as the auto geometry's wall */
}

void tg_joins_build(tube_builder *b, const wall_runs *w, const size_t *run_vertex)
{
    size_t t0 = b->tri;
    for (size_t i = 0; i < w->joins.site_count; i++)
        if (w->joins.sites[i].joined) build_piece(b, w, &w->joins.sites[i], run_vertex);
    b->t->join_triangles = b->tri - t0;
}
