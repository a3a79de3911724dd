/* A junction's piece (tube_joins.c): what tg_junction_build is given of
 * each arm (its shape near the centre, its port ring as the wall stores
 * it), and the call. */
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

/* What tg_junction_build is given of one arm, in a scratch of its own. */
typedef struct arm_input {
    tg_arm_sample *axis;
    float *ring, *normals;
} arm_input;

/* Ring r's vertices as the wall stores them (tube_builder.h's
 * ring_vertex, rounded to float), with its normals from its centre. */
static void port_floats(const join_plan *plan, const tg_ring *r, float *xyz, float *normals)
{
    for (int k = 0; k < plan->sides; k++) {
        dvec3 p = ring_point(r, plan->cosines[k], plan->sines[k]), n = dv_normalize(dv_sub(p, r->centre));
        xyz[3 * k] = (float)p.x, xyz[3 * k + 1] = (float)p.y, xyz[3 * k + 2] = (float)p.z;
        normals[3 * k] = (float)n.x, normals[3 * k + 1] = (float)n.y, normals[3 * k + 2] = (float)n.z;
    }
}

/* Arm a as the piece sees it: the centre, its rings out to its port and
 * one beyond (all of them when it has no port), and the port ring. */
static int arm_for_piece(const tg_ring_list *rings, const join_plan *plan, const join_site *s, const join_arm *a,
                         arm_input *in, tg_junction_arm *out)
{
    size_t m = join_arm_length(a), count = m;
    if (a->port != JOIN_NONE) {
        count = (a->port > a->near ? a->port - a->near : a->near - a->port) + 2;
        count = count < m ? count : m;
    }
    size_t n = (size_t)plan->sides;
    in->axis = malloc((count + 1) * sizeof *in->axis);
    in->ring = a->port != JOIN_NONE ? malloc(6 * n * sizeof(float)) : NULL;
    if (!in->axis || (a->port != JOIN_NONE && !in->ring)) return -1;
    /* The axis through every ring half a radius on from the last taken
     * (rings a fifth of a radius apart bend little over that), the port
     * and the rings about it always, and a ball's every ring (a sphere: its
     * chords would dent it): the shape's cost is its segments. */
    in->axis[0] = (tg_arm_sample){s->centre, join_ring_radius(&rings->rings[a->near])};
    size_t taken = 1;
    for (size_t k = 0; k < count; k++) {
        const tg_ring *r = &rings->rings[join_arm_ring(a, k)];
        tg_arm_sample last = in->axis[taken - 1];
        int keep = a->is_ball || k + 2 >= count || k == 0 || join_distance(r->centre, last.centre) >= 0.5 * last.radius;
        if (keep) in->axis[taken++] = (tg_arm_sample){r->centre, join_ring_radius(r)};
    }
    memset(out, 0, sizeof *out);
    out->axis = a->is_ball ? in->axis + 1 : in->axis;  /* a ball's rings are its shape, not the centre */
    out->axis_count = a->is_ball ? taken - 1 : taken;
    if (a->port != JOIN_NONE) {
        const tg_ring *p = &rings->rings[a->port];
        in->normals = in->ring + 3 * n;
        port_floats(plan, p, in->ring, in->normals);
        dvec3 normal = p->plane_normal;
        if (dv_dot(normal, dv_sub(p->centre, s->centre)) < 0) normal = dv_scale(normal, -1.0);
        out->ring = in->ring, out->ring_normals = in->normals;
        out->port_centre = p->centre, out->port_normal = normal;
    }
    return 0;
}

/* The colour of arm a's part of the piece: its port's, or (no port) its nearest ring's. */
static const float *arm_colour(const tg_ring_list *rings, const join_arm *a)
{
    return rings->rings[a->port != JOIN_NONE ? a->port : a->near].rgb;
}

#define COLOUR_PASSES 6

/* One pass: each vertex but the first `fixed` takes the mean of its
 * neighbours' colours in `was`. Each edge is taken once, from its
 * lower-numbered end (an edge between two triangles is in both, walked
 * both ways; a port's edges, in one, join fixed vertices only). */
static void blend_pass(const tg_junction_mesh *m, const float *was, const float *degree, float *sum, float *c, size_t fixed)
{
    size_t nv = m->vertex_count;
    memset(sum, 0, 3 * nv * sizeof *sum);
    for (size_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *f = m->indices + 3 * t;
        for (int e = 0; e < 3; e++) {
            uint32_t a = f[e], b = f[e == 2 ? 0 : e + 1];
            if (a > b) continue;
            for (int k = 0; k < 3; k++) sum[3 * a + (size_t)k] += was[3 * b + (size_t)k], sum[3 * b + (size_t)k] += was[3 * a + (size_t)k];
        }
    }
    for (size_t v = fixed; v < nv; v++)
        for (int k = 0; k < 3 && degree[v] > 0; k++) c[3 * v + (size_t)k] = sum[3 * v + (size_t)k] / degree[v];
}

/* s->colours: the piece's colours blended from its ports' across it. Each
 * vertex starts with its nearest arm's colour; then each but the ports'
 * (fixed, so that the colour runs on from the walls) takes the mean of
 * its neighbours' over COLOUR_PASSES passes, each from the pass before
 * (the same whatever the order). 0, or -1 out of memory. */
static int blend_colours(const tg_ring_list *rings, const join_plan *plan, join_site *s, size_t fixed)
{
    const tg_junction_mesh *m = &s->mesh;
    size_t nv = m->vertex_count;
    float *c = s->colours = malloc(3 * nv * sizeof *c), *sum = malloc(3 * nv * sizeof *sum), *was = malloc(3 * nv * sizeof *was);
    float *degree = calloc(nv ? nv : 1, sizeof *degree);
    if (!c || !sum || !was || !degree) return free(sum), free(was), free(degree), -1;
    for (size_t v = 0; v < nv; v++) memcpy(c + 3 * v, arm_colour(rings, &plan->arms[s->first_arm + m->arm[v]]), 3 * sizeof *c);
    for (size_t t = 0; t < m->triangle_count; t++)
        for (int e = 0; e < 3; e++) {
            uint32_t a = m->indices[3 * t + (size_t)e], b = m->indices[3 * t + (size_t)(e == 2 ? 0 : e + 1)];
            if (a < b) degree[a] += 1, degree[b] += 1;
        }
    for (int pass = 0; pass < COLOUR_PASSES; pass++) {
        memcpy(was, c, 3 * nv * sizeof *was);
        blend_pass(m, was, degree, sum, c, fixed);
    }
    free(sum), free(was), free(degree);
    return 0;
}

/* The piece of site s with its ports as placed, and its colours: TG_JUNCTION_*. */
int tg_join_piece_build(const tg_ring_list *rings, const join_plan *plan, join_site *s)
{
    tg_junction_arm *arms = calloc(s->arm_count, sizeof *arms);
    arm_input *in = calloc(s->arm_count, sizeof *in);
    int rc = TG_JUNCTION_NO_MEMORY;
    if (!arms || !in) goto cleanup;
    for (size_t i = 0; i < s->arm_count; i++)
        if (arm_for_piece(rings, plan, s, &plan->arms[s->first_arm + i], &in[i], &arms[i]) != 0) goto cleanup;
    rc = tg_junction_build(s->centre, 0.0, arms, s->arm_count, plan->sides, &s->mesh);
    size_t ports = 0;
    for (size_t i = 0; i < s->arm_count; i++) ports += arms[i].ring != NULL;
    if (rc == TG_JUNCTION_OK && blend_colours(rings, plan, s, ports * (size_t)plan->sides) != 0) rc = TG_JUNCTION_NO_MEMORY;
cleanup:
    for (size_t i = 0; in && i < s->arm_count; i++) free(in[i].axis), free(in[i].ring);
    free(in);
    free(arms);
    return rc;
}

