/* A junction's piece (tube_joins.c): what tg_junction_build is given of
 * each arm (its shape near the centre, its port ring as the wall stores
 * it), and the call. */
#include <math.h>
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

/* How far p is outside arm a's tube (its axis samples' cone segments; 0
 * inside), and the tube's least radius. */
static double outside_arm(const tg_junction_arm *a, dvec3 p, double *radius)
{
    double best = HUGE_VAL;
    *radius = HUGE_VAL;
    for (size_t i = 0; i < a->axis_count; i++) {
        const tg_arm_sample *s0 = &a->axis[i], *s1 = &a->axis[i + 1 < a->axis_count ? i + 1 : i];
        dvec3 d = dv_sub(s1->centre, s0->centre);
        double len2 = dv_dot(d, d), t = len2 > 0 ? dv_dot(dv_sub(p, s0->centre), d) / len2 : 0;
        t = t < 0 ? 0 : (t > 1 ? 1 : t);
        double r = s0->radius + t * (s1->radius - s0->radius), out = join_distance(p, dv_add(s0->centre, dv_scale(d, t))) - r;
        best = out < best ? out : best;
        *radius = s0->radius < *radius ? s0->radius : *radius;
    }
    return best > 0 ? best : 0;
}

/* s->colours: each of the piece's own vertices the mean of the arms'
 * colours weighted by 1 / (d^2 + (r / 10)^2)^2 for its distance d outside
 * each arm's tube (r the tube's radius), so that a vertex on one arm's
 * tube has that arm's colour and the colours meet where the tubes do, in
 * the crotch and the neck of a neurite on its soma, smoothly; the ports'
 * vertices their ring's, as the wall. 0, or -1 out of memory. */
static int blend_colours(const tg_ring_list *rings, const join_plan *plan, join_site *s, const tg_junction_arm *arms, size_t fixed)
{
    const tg_junction_mesh *m = &s->mesh;
    float *c = s->colours = malloc(3 * (m->vertex_count ? m->vertex_count : 1) * sizeof *c);
    if (!c) return -1;
    for (size_t v = 0; v < m->vertex_count; v++) {
        const float *own = arm_colour(rings, &plan->arms[s->first_arm + m->arm[v]]);
        if (v < fixed) {
            memcpy(c + 3 * v, own, 3 * sizeof *c);
            continue;
        }
        dvec3 p = dv(m->positions[3 * v], m->positions[3 * v + 1], m->positions[3 * v + 2]);
        double sum[3] = {0, 0, 0}, total = 0;
        for (size_t i = 0; i < s->arm_count; i++) {
            double r, d = outside_arm(&arms[i], p, &r), e = d * d + r * r / 100, w = 1 / (e * e);
            const float *rgb = arm_colour(rings, &plan->arms[s->first_arm + i]);
            for (int k = 0; k < 3; k++) sum[k] += w * ((double)rgb[k] - own[k]);  /* about its own: arms all of one colour give it exactly */
            total += w;
        }
        for (int k = 0; k < 3; k++) c[3 * v + (size_t)k] = total > 0 ? (float)(own[k] + sum[k] / total) : own[k];
    }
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
    if (rc == TG_JUNCTION_OK && blend_colours(rings, plan, s, arms, ports * (size_t)plan->sides) != 0) rc = TG_JUNCTION_NO_MEMORY;
cleanup:
    for (size_t i = 0; in && i < s->arm_count; i++) free(in[i].axis), free(in[i].ring);
    free(in);
    free(arms);
    return rc;
}

