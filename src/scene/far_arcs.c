/* Full detail: the far side left out.
 *
 * Where the inner face is culled, a quad whose four corners are all turned
 * away from the eye (turned_away) cannot show, as with the level of
 * detail's far_side; at full detail the renderer is told to leave such
 * quads out of a grid chunk (tg_draw_grid_part_bounded), one arc of sides
 * for all its rings, and transforms only the ring vertices other quads
 * use: from outside 27-42% of the wall in the bench's views. The margin is
 * FULL_FAR_MARGIN, some 6 degrees past the silhouette, not the level of
 * detail's 14: at full detail a quad's sides turn by about a degree, and
 * its faces lie that close to its vertices' normals. Even a tiny far-side
 * triangle that snapping to the subpixel grid turned front-facing could
 * not show: the eye is on the inner side of its plane, by some 5 degrees
 * and more, so every line of sight to it crossed the wall's outer face
 * nearer the eye first (inner_wall.c's conditions: not through an open
 * end), well in front of it, and that face is drawn. Over 192 outside
 * views (500x500, 300x300 and 1000x1000, spun and zoomed) no pixel
 * changed.
 *
 * The arc is found from every FAR_STEP-th vertex of each ring (the tube's
 * copy of them, read in order), not from all of them: between two
 * neighbouring vertices of a ring the cosine turned_away tests changes by at
 * most L = |n' - n| + 2 |p' - p| / |eye - p| (unit normals n, n'; the unit
 * vector towards the eye turns by at most twice the step over the
 * distance), which the chunk bounds (side_turn, side_step and its bounding
 * sphere). Every vertex lies within FAR_STEP / 2 sides of a sample, so two
 * neighbouring samples whose cosines are below -(FULL_FAR_MARGIN + FAR_STEP / 2
 * * L) vouch for every vertex between them. */
#include <math.h>
#include <string.h>

#include "lod.h"

#define FAR_STEP 8
#define FAR_MAX_SAMPLES 128
#define FULL_FAR_MARGIN 0.1

/* Is vertex (p, n), n not 0, turned from the eye by a cosine below -margin? */
static int turned_away(const double eye[3], const float *p, const float *n, double margin)
{
    double d[3] = {eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]};
    double facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2], d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double n2 = (double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2];
    return (facing < 0.0) & (facing * facing > margin * margin * d2 * n2);  /* no branch: samples in a row */
}

/* The longest run of set flags round a circle of m; its first index in *first. */
static size_t longest_run(const unsigned char *flags, size_t m, size_t *first)
{
    size_t best = 0, run = 0;
    *first = 0;
    for (size_t i = 0; i < 2 * m; i++) {  /* twice round, for a run through the end */
        run = flags[i < m ? i : i - m] ? run + 1 : 0;
        if (run > best && run <= m) best = run, *first = i + 1 - run < m ? i + 1 - run : i + 1 - run - m;
    }
    return best;
}

/* The quads of grid chunk c wholly on the far side from `eye` (the tube's
 * coordinates), as one arc; count 0 when none can be vouched for. */
static tg_quad_arc far_arc(const tg_tube *t, const tg_chunk *c, const double eye[3])
{
    tg_quad_arc none = {0, 0};
    size_t n = (size_t)t->sides, m = n / FAR_STEP;
    if (t->coarse_step[1] != FAR_STEP || !t->coarse_positions[1] || m > FAR_MAX_SAMPLES || m < 3) return none;
    double to_centre[3] = {eye[0] - c->centre.x, eye[1] - c->centre.y, eye[2] - c->centre.z};
    double reach = sqrt(to_centre[0] * to_centre[0] + to_centre[1] * to_centre[1] + to_centre[2] * to_centre[2]) - c->radius;
    if (!(reach > 0.0)) return none;
    double L = (double)c->side_turn * 1.0001 + 1e-5 + 2.0 * c->side_step / reach;  /* 1e-5: normals are unit to float rounding */
    double margin = FULL_FAR_MARGIN + FAR_STEP / 2 * L;
    if (!(margin < 0.9)) return none;
    unsigned char far[FAR_MAX_SAMPLES], here[FAR_MAX_SAMPLES + 1];
    memset(far, 1, m);
    size_t left = m;  /* samples intervals still far */
    for (int r = 0; r <= c->segments && left; r++) {
        size_t first = (c->first_vertex + (size_t)r * n) / FAR_STEP;  /* a multiple of n, so of the step */
        const float *p = t->coarse_positions[1] + 3 * first, *nm = t->coarse_normals[1] + 3 * first;
        for (size_t j = 0, before = m - 1; j < m; before = j++)  /* the samples that still bound a far interval */
            here[j] = (unsigned char)(turned_away(eye, p + 3 * j, nm + 3 * j, margin) & (far[j] | far[before]));
        here[m] = here[0];
        left = 0;
        for (size_t j = 0; j < m; j++) far[j] &= here[j] & here[j + 1], left += far[j];  /* samples j and j + 1 */
    }
    size_t from, run = longest_run(far, m, &from);
    if (run == m) run = m - 1;  /* all turned away: any arc will do, but one that leaves a quad */
    return run ? (tg_quad_arc){from * FAR_STEP, run * FAR_STEP} : none;
}

/* Full detail with the inner face culled: the far arcs of the wall chunks
 * order[0, walls) that are grids with the inner face culled (the others'
 * count 0), FAR_TASK chunks a task on the executor's threads. */
#define FAR_TASK 16
typedef struct far_job {
    const tg_tube *t;
    const chunk_order *order;
    size_t walls;
    int way;
    const double *eye;
    tg_quad_arc *arcs;
} far_job;

static void far_arcs_task(void *data, size_t task)
{
    const far_job *job = data;
    size_t end = (task + 1) * FAR_TASK < job->walls ? (task + 1) * FAR_TASK : job->walls;
    for (size_t k = task * FAR_TASK; k < end; k++) {
        const tg_chunk *c = &job->t->chunks[job->order[k].index];
        job->arcs[k] = c->outward == job->way && tg_chunk_is_grid(job->t, c) ? far_arc(job->t, c, job->eye) : (tg_quad_arc){0, 0};
    }
}

void tg_far_arcs(const tg_context *ctx, const tg_tube *t, const chunk_order *order, size_t walls, int way, const double eye[3],
                 tg_quad_arc *arcs)
{
    far_job job = {.t = t, .order = order, .walls = walls, .way = way, .eye = eye, .arcs = arcs};
    tg_executor_run(&ctx->executor, (walls + FAR_TASK - 1) / FAR_TASK, far_arcs_task, &job);
}
