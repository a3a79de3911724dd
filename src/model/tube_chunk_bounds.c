/* What culling and the level of detail know of each chunk, found once all
 * vertices are stored, a task a chunk: its bounding sphere, what drawing
 * it with fewer rings would cost (tg_chunk.skip_*), and how far apart
 * neighbouring vertices and normals are around its rings (side_step and
 * side_turn).
 */
#include <math.h>

#include "tube_builder.h"

/* The largest of |a + (b - a) f - q| over the three coordinates at a, b
 * and q (float triples), as a length. */
static double stray(const float *a, const float *b, const float *q, double f)
{
    double d2 = 0;
    for (int k = 0; k < 3; k++) {
        double d = a[k] + (b[k] - a[k]) * f - q[k];
        d2 += d * d;
    }
    return sqrt(d2);
}

#define SKIP_SAMPLES 16  /* vertices sampled around a ring */

/* tg_chunk.skip_*: chunk c's rings from vertex v0 on, n to a ring, drawn
 * with every step-th ring (its first and last always, as lod_mesh.c does). */
static void chunk_skip_errors(const tg_tube *t, tg_chunk *c, size_t v0, size_t n)
{
    /* Rings of fewer sides than samples: each vertex once (the samples
     * j * n / SKIP_SAMPLES are every vertex, some of them again). */
    size_t samples = n < SKIP_SAMPLES ? n : SKIP_SAMPLES;
    for (int level = 0; level < TG_CHUNK_SKIP_LEVELS; level++) {
        int step = 2 << level;
        double offset = 0, turn = 0, colour = 0;
        for (int a = 0; a < c->segments; a += step) {
            int e = a + step < c->segments ? a + step : c->segments;
            for (int q = a + 1; q < e; q++) {
                double f = (double)(q - a) / (double)(e - a);
                for (size_t j = 0; j < samples; j++) {
                    size_t k = j * n / samples, va = v0 + (size_t)a * n + k, ve = v0 + (size_t)e * n + k,
                           vq = v0 + (size_t)q * n + k;
                    double o = stray(t->positions + 3 * va, t->positions + 3 * ve, t->positions + 3 * vq, f);
                    double u = stray(t->normals + 3 * va, t->normals + 3 * ve, t->normals + 3 * vq, f);
                    offset = o > offset ? o : offset;
                    turn = u > turn ? u : turn;
                }
                for (int k = 0; k < 4; k++) {  /* a ring has one colour */
                    const float *ca = t->colors + 4 * (v0 + (size_t)a * n), *ce = t->colors + 4 * (v0 + (size_t)e * n),
                                *cq = t->colors + 4 * (v0 + (size_t)q * n);
                    double d = fabs(ca[k] + (ce[k] - ca[k]) * f - cq[k]);
                    colour = d > colour ? d : colour;
                }
            }
        }
        c->skip_offset[level] = (float)offset, c->skip_turn[level] = (float)turn, c->skip_colour[level] = (float)colour;
    }
}

/* tg_chunk.side_step and side_turn from the ring stats of chunk c's
 * rings: a little over (a part in ten thousand), never under. */
static void chunk_side_bounds(tg_chunk *c, const ring_stats *rings)
{
    float step2 = 0, turn2 = 0;
    for (int r = 0; r <= c->segments; r++) {
        step2 = rings[r].step2 > step2 ? rings[r].step2 : step2;
        turn2 = rings[r].turn2 > turn2 ? rings[r].turn2 : turn2;
    }
    c->side_step = (float)(sqrt(step2) * 1.0001), c->side_turn = (float)(sqrt(turn2) * 1.0001);
}

/* A chunk's box: from its rings' stats (NULL: its rings do not share
 * vertices, or there are none) or from its vertices. */
static tg_bounds chunk_box(const tg_tube *t, const tg_chunk *c, const ring_stats *rings)
{
    if (!rings) return tg_vertex_box(t, c->first_vertex, c->first_vertex + c->vertex_count);
    tg_bounds box = rings[0].box;
    for (int r = 1; r <= c->segments; r++) box = tg_box_union(box, rings[r].box);
    return box;
}

/* A chunk's bounding sphere (centred in its box, through its farthest
 * vertex) and what skipping its rings would cost. */
typedef struct { const tg_tube *t; const ring_stats *rings; } finish_job;

static void finish_chunk(void *data, size_t task)
{
    const finish_job *job = data;
    const tg_tube *t = job->t;
    tg_chunk *c = &t->chunks[task];
    size_t v0 = c->first_vertex, v1 = v0 + c->vertex_count;
    const ring_stats *rings = job->rings && c->lod_ok ? job->rings + v0 / (size_t)t->sides : NULL;
    tg_bounds box = chunk_box(t, c, rings);
    c->centre = tg_v3_scale(tg_v3_add(box.min, box.max), 0.5f);
    float r2 = 0;  /* sqrt is monotonic: the root of the largest square is the largest distance */
    for (size_t i = v0; i < v1; i++) {
        const float *p = t->positions + 3 * i;
        tg_vec3 d = tg_v3_sub(tg_v3(p[0], p[1], p[2]), c->centre);
        float d2 = tg_v3_dot(d, d);
        if (d2 > r2) r2 = d2;
    }
    c->radius = sqrtf(r2) * 1.0001f + 1e-6f;  /* a little over, never under */
    if (rings) chunk_skip_errors(t, c, v0, (size_t)t->sides), chunk_side_bounds(c, rings);
}

void tg_chunks_finish(tg_tube *t, const tg_executor *executor, const ring_stats *rings)
{
    finish_job finish = {t, rings};
    tg_executor_run(executor, t->chunk_count, finish_chunk, &finish);
}
