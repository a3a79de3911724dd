/* From rings to a triangle mesh: the hollow tube (thesis 4.7.2).
 *
 * tg_tube_build finds the ends to close (tube_cap_ends.c, with caps only),
 * refuses a mesh too large before it takes any memory (tube_size.c), makes
 * the rings (rings_seed.c, rings_auto.c), and builds each path's wall
 * (tube_wall.c) and chunks (tube_chunks.c); after the whole wall come the
 * caps (tube_caps.c), a chunk each, and the reference marks (tube_marks.c,
 * thesis 5.3.3) with one chunk for all of them (two where some paths wind
 * one way and some the other: tg_chunk.winding). Once every vertex is
 * stored: the chunks' spheres and skip errors (tube_chunk_bounds.c), the
 * mesh's box (tube_box.c) and the chunks that repeat an earlier one
 * (tube_repeats.c).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "precision.h"
#include "tube_builder.h"

tg_tube_options tg_tube_defaults(const tg_centreline *c)
{
    tg_tube_options o = {
        .geometry = c->has_angle ? TG_GEOMETRY_SEED : TG_GEOMETRY_AUTO,
        .normals = TG_NORMALS_SMOOTH,
        .sides = 360,
        .ring_colors = 1,
        .marks = 1,
        .sharp_bend = 120.0,
        .resample = 1,
        .caps = TG_CAPS_OFF,
        .junctions = 1,
        .executor = (tg_executor){NULL, NULL, 1},
        .allocator = (tg_allocator){0},
        .check = NULL,
        .check_self = NULL,
    };
    o.sides = tg_tube_auto_sides(c, &o);  /* of the options above: a caller changing them calls it again */
    return o;
}

/* tg_tube.coarse_*: side steps 4 and 8 of the wall's shared ring vertices
 * (the level of detail's 90 and 45 sides of 360), when they divide the
 * side count; the copies cost an eighth and a quarter of the full arrays
 * and save the level of detail a gather per vertex. Allocated here, before
 * the wall is built; note_ring fills them. 0, or -1 out of memory. */
static int allocate_coarse(tg_tube *t, const tg_tube_options *o, size_t wall_vertices)
{
    static const int steps[2] = {4, 8};
    if (!tg_shared_vertices(o)) return 0;
    for (int k = 0; k < 2; k++) {
        size_t count = wall_vertices / (size_t)steps[k];
        if (o->sides % steps[k] != 0 || o->sides / steps[k] < TG_MIN_SIDES) continue;
        t->coarse_step[k] = steps[k];
        t->coarse_positions[k] = tg_alloc(&t->allocator, (count ? count : 1) * 3 * sizeof(float));
        t->coarse_normals[k] = tg_alloc(&t->allocator, (count ? count : 1) * 3 * sizeof(float));
        if (!t->coarse_positions[k] || !t->coarse_normals[k]) return -1;  /* tg_tube_free frees what there is */
    }
    return 0;
}

static int allocate(tg_tube *t, mesh_size s)
{
    t->positions = tg_alloc(&t->allocator, s.vertices * 3 * sizeof(float));
    t->normals = tg_alloc(&t->allocator, s.vertices * 3 * sizeof(float));
    t->colors = tg_alloc(&t->allocator, s.vertices * 4 * sizeof(float));
    t->indices = tg_alloc(&t->allocator, s.triangles * 3 * sizeof(uint32_t));
    t->chunks = malloc((s.chunks + 2) * sizeof *t->chunks);  /* and the marks' one or two */
    return t->positions && t->normals && t->colors && t->indices && t->chunks ? 0 : -1;
}

static int setup_builder(tube_builder *b, const tg_tube_options *o, tg_tube *t)
{
    memset(b, 0, sizeof *b);
    b->opt = o;
    b->n = o->sides;
    b->t = t;
    b->cosines = malloc((size_t)b->n * sizeof(double));
    b->sines = malloc((size_t)b->n * sizeof(double));
    b->face_next = malloc((size_t)b->n * sizeof(dvec3));
    b->face_cur = malloc((size_t)b->n * sizeof(dvec3));
    if (!b->cosines || !b->sines || !b->face_next || !b->face_cur)
        return -1;
    for (int k = 0; k < b->n; k++) {
        b->cosines[k] = tg_cos_deg(360.0 * k / b->n);
        b->sines[k] = tg_sin_deg(360.0 * k / b->n);
    }
    return 0;
}

static void free_builder(tube_builder *b)
{
    free(b->ring_stats);
    free(b->cosines);
    free(b->sines);
    free(b->face_next);
    free(b->face_cur);
}

/* Refuses a mesh with a side count out of range, coordinates float cannot
 * hold, too many vertices, or one the caller's check refuses, before its
 * rings or its arrays take any memory; else its size in *s. 0, or -1 with
 * err filled. */
static int check_size(const tg_centreline *c, const tg_tube_options *o, size_t caps, mesh_size *s, tg_error *err)
{
    if (o->sides < TG_MIN_SIDES || o->sides > TG_MAX_SIDES) {
        snprintf(err->message, sizeof err->message, "expected a side count from %d to %d, found %d", TG_MIN_SIDES,
                 TG_MAX_SIDES, o->sides);
        return -1;
    }
    if (tg_check_precision(c, err) != 0) return -1;  /* files are checked as read; this is for code */
    tg_ring_list counts;
    if (tg_count_rings(c, o, &counts) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory building the rings");
        return -1;
    }
    *s = tg_mesh_size_for(&counts, o, caps);
    size_t ring_total = counts.count;
    int too_many = s->vertices > TG_MAX_VERTICES || s->triangles > ((size_t)-1) / 16;
    if (too_many) tg_too_many_vertices(&counts, c->row_count, o, caps, err);
    free(counts.path_count);
    if (too_many) return -1;
    tg_mesh_need need = {
        .rows = c->row_count,
        .rings = ring_total,
        .vertices = s->vertices,
        .triangles = s->triangles,
        .bytes = tg_tube_bytes(c->row_count, ring_total, s->vertices, s->triangles),
    };
    return o->check && o->check(o->check_self, &need, err) != 0 ? -1 : 0;
}

/* The mesh's arrays and the builder's, for a mesh of size s over the given
 * number of paths: 0, or -1 out of memory. */
static int allocate_all(tg_tube *t, tube_builder *b, const tg_tube_options *o, mesh_size s, size_t paths)
{
    if (allocate(t, s) != 0 || setup_builder(b, o, t) != 0) return -1;
    t->path_triangles = malloc((paths + 1) * sizeof *t->path_triangles);
    if (!t->path_triangles) return -1;
    t->path_count = paths;
    t->sides = o->sides;
    size_t cap_vertices = s.caps * ((size_t)tg_cap_rings(o->caps, o->sides) * (size_t)o->sides + 1);
    size_t wall_vertices = s.vertices - 4 * s.marks - cap_vertices - s.joins;
    if (tg_shared_vertices(o)) b->ring_stats = malloc((wall_vertices / (size_t)o->sides + 1) * sizeof *b->ring_stats);
    if (tg_shared_vertices(o) && !b->ring_stats) return -1;
    return allocate_coarse(t, o, wall_vertices);
}

/* Each run's wall and its chunks, run_vertex[r] its first vertex: 0, or -1 out of memory. */
static int build_walls(tube_builder *b, const tg_ring_list *runs, tg_tube *t, size_t *run_vertex)
{
    for (size_t p = 0; p < runs->path_total; p++) {
        const tg_ring *path = runs->rings + runs->path_first[p];
        size_t m = runs->path_count[p], v_start = b->v, t_start = b->tri;
        t->path_triangles[p] = t_start;
        run_vertex[p] = v_start;
        if (tg_wall_build(b, path, m) != 0) return -1;
        tg_chunks_lay(b, path, m, v_start, t_start);
    }
    t->path_triangles[runs->path_total] = b->tri;
    t->wall_triangles = b->tri;
    return 0;
}

/* The tube's record of its runs: their paths and rings (for explain). */
static int note_runs(tg_tube *t, const wall_runs *w)
{
    const tg_ring_list *runs = &w->walls;
    size_t room = runs->path_total ? runs->path_total : 1;
    t->run_path = malloc(room * sizeof *t->run_path);
    t->run_ring = malloc(room * sizeof *t->run_ring);
    t->ring_count = runs->count;
    t->ring_rows = malloc((runs->count ? runs->count : 1) * sizeof *t->ring_rows);
    if (!t->run_path || !t->run_ring || !t->ring_rows) return -1;
    size_t i = 0;
    for (size_t r = 0; r < runs->path_total; r++) {
        t->run_path[r] = w->run_path[r], t->run_ring[r] = i;
        for (size_t k = 0; k < runs->path_count[r]; k++) t->ring_rows[i++] = runs->rings[runs->path_first[r] + k].row;
    }
    for (size_t s = 0; s < w->joins.site_count; s++) t->junctions += w->joins.sites[s].joined;
    t->unjoined = w->joins.unjoined;
    return 0;
}

/* The marks of every path, after the whole wall, in one chunk: those of
 * the paths whose wall winds counter-clockwise seen from outside, then in
 * a chunk of their own any of paths that wind the other way, so that each
 * chunk winds one way as the wall's do (the marks wind as their wall). */
static void build_marks(tube_builder *b, const tg_ring_list *rings, tg_tube *t)
{
    for (int way = 1; way >= -1; way -= 2) {
        size_t first_vertex = b->v, first_triangle = b->tri;
        for (size_t p = 0; p < rings->path_total; p++) {
            if (tg_path_winding(t, p) != way) continue;
            int has_wall = t->path_triangles[p] < t->path_triangles[p + 1];
            size_t wall = has_wall ? t->indices[3 * t->path_triangles[p]] : 0;  /* the path's first wall vertex */
            tg_marks_build(b, rings->rings + rings->path_first[p], rings->path_count[p], wall);
        }
        if (b->tri > first_triangle) tg_chunk_add(t, first_vertex, b->v, first_triangle, b->tri)->winding = way;
    }
}

/* The mesh of size s from the runs of rings, with caps on the ends given
 * and the junctions' pieces: 0, or -1 out of memory. */
static int build_mesh(const tg_tube_options *o, mesh_size s, const wall_runs *w, tube_builder *b, tg_tube *t)
{
    const tg_ring_list *runs = &w->walls;
    size_t *run_vertex = malloc((runs->path_total ? runs->path_total : 1) * sizeof *run_vertex);
    int ok = run_vertex && allocate_all(t, b, o, s, runs->path_total) == 0 && build_walls(b, runs, t, run_vertex) == 0;
    ok = ok && note_runs(t, w) == 0;
    size_t wall_vertices = b->v;
    if (ok && w->caps.flags) tg_caps_build(b, runs, &w->caps);
    if (ok) tg_joins_build(b, w, run_vertex);
    if (ok && o->marks) build_marks(b, runs, t);
    free(run_vertex);
    if (!ok) return -1;
    t->vertex_count = b->v;
    t->triangle_count = b->tri;
    tg_chunks_finish(t, &o->executor, b->ring_stats);
    if (tg_tube_box(t, &o->executor, b->ring_stats, wall_vertices) != 0) return -1;
    tg_chunks_mark_repeats(t);
    t->mesh = (tg_mesh){
        .vertex_count = t->vertex_count,
        .positions = t->positions,
        .normals = t->normals,
        .colors = t->colors,
        .triangle_count = t->triangle_count,
        .indices = t->indices,
    };
    return 0;
}

int tg_tube_build(const tg_centreline *c, const tg_tube_options *o, tg_tube *t, tg_error *err)
{
    memset(t, 0, sizeof *t);
    t->allocator = o->allocator;
    mesh_size s;
    cap_ends ends;
    if (tg_cap_ends_find(c, o->caps, &ends) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory finding the ends to close");
        return -1;
    }
    tg_ring_list rings = {0};
    tube_builder b;
    memset(&b, 0, sizeof b);
    int rc = -1;
    if (check_size(c, o, ends.count, &s, err) != 0) goto cleanup;
    if (tg_make_rings(c, o, &rings) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory building the rings");
        goto cleanup;
    }
    wall_runs runs;
    if (tg_runs_make(c, o, &rings, &ends, &runs) != 0) {
        snprintf(err->message, sizeof err->message, "out of memory joining the junctions");
        goto cleanup;
    }
    s = tg_runs_size(&runs, o);
    if (s.vertices > TG_MAX_VERTICES)
        snprintf(err->message, sizeof err->message, "expected a mesh of at most %u vertices, found %zu with the junctions",
                 TG_MAX_VERTICES, s.vertices);
    else if ((rc = build_mesh(o, s, &runs, &b, t)) != 0)
        snprintf(err->message, sizeof err->message, "out of memory for a mesh of %zu triangles", s.triangles);
    tg_runs_free(&runs);
cleanup:
    tg_cap_ends_free(&ends);
    free_builder(&b);
    tg_rings_free(&rings);
    if (rc != 0) tg_tube_free(t);
    return rc;
}

void tg_tube_free(tg_tube *t)
{
    const tg_allocator *a = &t->allocator;
    for (int k = 0; k < 2; k++) tg_release(a, t->coarse_positions[k]), tg_release(a, t->coarse_normals[k]);
    tg_release(a, t->positions);
    tg_release(a, t->normals);
    tg_release(a, t->colors);
    tg_release(a, t->indices);
    free(t->chunks);
    free(t->path_triangles);
    free(t->run_path);
    free(t->run_ring);
    free(t->ring_rows);
    memset(t, 0, sizeof *t);
}
