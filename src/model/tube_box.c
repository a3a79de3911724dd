/* Bounding boxes of the tube's vertices: of a range, and of the whole
 * mesh (tg_tube.bounds). Minima and maxima are exact, so any grouping of
 * the vertices gives the same box.
 */
#include <stdlib.h>

#include "tube_builder.h"

/* The bounding box of vertices [v0, v1) (v0 < v1). */
tg_bounds tg_vertex_box(const tg_tube *t, size_t v0, size_t v1)
{
    const float *p = t->positions + 3 * v0;
    tg_bounds b = {tg_v3(p[0], p[1], p[2]), tg_v3(p[0], p[1], p[2])};
    for (size_t i = v0 + 1; i < v1; i++) {
        p = t->positions + 3 * i;
        b.min = tg_v3(p[0] < b.min.x ? p[0] : b.min.x, p[1] < b.min.y ? p[1] : b.min.y, p[2] < b.min.z ? p[2] : b.min.z);
        b.max = tg_v3(p[0] > b.max.x ? p[0] : b.max.x, p[1] > b.max.y ? p[1] : b.max.y, p[2] > b.max.z ? p[2] : b.max.z);
    }
    return b;
}

tg_bounds tg_box_union(tg_bounds a, tg_bounds b)
{
    a.min = tg_v3(b.min.x < a.min.x ? b.min.x : a.min.x, b.min.y < a.min.y ? b.min.y : a.min.y,
                  b.min.z < a.min.z ? b.min.z : a.min.z);
    a.max = tg_v3(b.max.x > a.max.x ? b.max.x : a.max.x, b.max.y > a.max.y ? b.max.y : a.max.y,
                  b.max.z > a.max.z ? b.max.z : a.max.z);
    return a;
}

/* The whole mesh's box from boxes of blocks of vertices: minima and maxima
 * are exact, so any split gives the same box. */
#define BOUNDS_BLOCK 65536
typedef struct { const tg_tube *t; size_t first; tg_bounds *block; } bounds_job;

static void bound_block(void *data, size_t task)
{
    const bounds_job *job = data;
    size_t v0 = job->first + task * BOUNDS_BLOCK, end = job->t->vertex_count;
    job->block[task] = tg_vertex_box(job->t, v0, v0 + BOUNDS_BLOCK < end ? v0 + BOUNDS_BLOCK : end);
}

/* The mesh's box: with ring stats, from the rings' boxes for the wall's
 * shared vertices [0, wall_vertices) and from the vertices after them. */
int tg_tube_box(tg_tube *t, const tg_executor *executor, const ring_stats *rings, size_t wall_vertices)
{
    t->bounds = (tg_bounds){tg_v3(0, 0, 0), tg_v3(0, 0, 0)};
    size_t first = rings ? wall_vertices : 0, ring_count = rings ? wall_vertices / (size_t)t->sides : 0;
    size_t blocks = (t->vertex_count - first + BOUNDS_BLOCK - 1) / BOUNDS_BLOCK;
    if (blocks == 0 && ring_count == 0) return 0;
    bounds_job job = {t, first, malloc((blocks ? blocks : 1) * sizeof *job.block)};
    if (!job.block) return -1;
    tg_executor_run(executor, blocks, bound_block, &job);
    t->bounds = ring_count ? rings[0].box : job.block[0];
    for (size_t i = 1; i < ring_count; i++) t->bounds = tg_box_union(t->bounds, rings[i].box);
    for (size_t i = ring_count ? 0 : 1; i < blocks; i++) t->bounds = tg_box_union(t->bounds, job.block[i]);
    free(job.block);
    return 0;
}
