/* The junction piece (junction.h): the ports measured and checked
 * (junction_ports.c); the convex hull of a coarse subset of each port's
 * vertices and of a few points of the shape (junction_hull.c), less the
 * ports' own faces, joins the ports; its long edges are split and every
 * new vertex projected onto the blended surface (junction_refine.c,
 * junction_shape.c); last, each coarse chord of a port is replaced by the
 * fan of the port's own edges it spans (junction_fans.c), so that the
 * piece's boundary is the port rings exactly. */
#include "junction_parts.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Shape points nearer a port's plane or a kept point than this fraction
 * of the target edge would only make slivers. */
#define EXTRA_CLEARANCE 0.5

/* The 12 directions of an icosahedron's vertices (0, +-1, +-phi) and
 * their cyclic turns: points of the shape around the centre, so that the
 * hull wraps a ball and arms that end inside the junction. */
static dvec3 icosahedron(int k)
{
    const double phi = 1.6180339887498949;
    double a = (k & 1) ? -1.0 : 1.0, b = (k & 2) ? -phi : phi;
    dvec3 d = k < 4 ? dv(0, a, b) : (k < 8 ? dv(a, b, 0) : dv(b, 0, a));
    return dv_normalize(d);
}

typedef struct hull_input { dvec3 *p; uint32_t *vertex; size_t count; } hull_input;

static int far_enough(const jports *j, const hull_input *in, dvec3 p)
{
    double clear = EXTRA_CLEARANCE * j->max_edge;
    for (size_t i = 0; i < j->count; i++)
        if (tg_jport_height(j, i, p) > -clear) return 0;
    for (size_t i = 0; i < in->count; i++) {
        dvec3 d = dv_sub(in->p[i], p);
        if (dv_dot(d, d) < clear * clear) return 0;
    }
    return 1;
}

/* The shape's points along the icosahedron's directions and along each
 * arm without a port, those clear of the ports. */
static void add_shape_points(const jports *j, const jshape *s, hull_input *in)
{
    size_t extra = 12 + j->arm_count;
    for (size_t k = 0; k < extra; k++) {
        dvec3 dir;
        if (k < 12) {
            dir = icosahedron((int)k);
        } else {
            const tg_junction_arm *a = &j->arms[k - 12];
            if (a->ring) continue;
            const tg_arm_sample *tip = &a->axis[a->axis_count - 1];
            dir = dv_sub(tip->centre, s->centre);
            if (!(dv_dot(dir, dir) > 0)) continue;
            dir = dv_normalize(dir);
        }
        dvec3 on;
        jsample at;
        if (tg_jshape_project(s, dv_add(s->centre, dv_scale(dir, s->reach / 2)), &on, &at) != 0) continue;
        if (far_enough(j, in, on)) in->p[in->count] = on, in->vertex[in->count++] = UINT32_MAX;
    }
}

/* Each port's coarse vertices: about max_edge apart, the first its
 * vertex 0; coarse[p * sides + k] is vertex k's place among them, or -1. */
static void choose_coarse(const jports *j, int32_t *coarse, int32_t *coarse_count)
{
    for (size_t p = 0; p < j->count; p++) {
        double turn = 2 * 3.14159265358979323846 * j->radius[p];
        long want = (long)ceil(turn / j->max_edge - 1e-9);
        int c = want < 3 ? 3 : (want > j->sides ? j->sides : (int)want);
        for (int k = 0; k < j->sides; k++) coarse[p * (size_t)j->sides + (size_t)k] = -1;
        for (int q = 0; q < c; q++) coarse[p * (size_t)j->sides + (size_t)((long)q * j->sides / c)] = q;
        coarse_count[p] = c;
    }
}

static int out_of_memory_or(int status) { return status == -1 ? TG_JUNCTION_NO_MEMORY : status; }

/* The hull's faces but the ports' own, as the mesh's first triangles, and
 * the shape points they use as its vertices. The centre must be inside
 * every face, or rays from it would not cover the piece once. */
static int hull_to_mesh(const hull_input *in, const uint32_t *tri, size_t count, const jshape *s, jmesh *m)
{
    double margin = 1e-9 * s->reach;
    for (size_t t = 0; t < count; t++) {
        const uint32_t *f = tri + 3 * t;
        dvec3 a = in->p[f[0]], n = dv_normalize(dv_cross(dv_sub(in->p[f[1]], a), dv_sub(in->p[f[2]], a)));
        if (!(dv_dot(n, dv_sub(s->centre, a)) < -margin)) return TG_JUNCTION_PORTS_OVERLAP;
        uint32_t v[3];
        for (int k = 0; k < 3; k++) {
            uint32_t i = f[k];
            if (in->vertex[i] == UINT32_MAX) {
                if (tg_jmesh_add_vertex(m, in->p[i], TG_JUNCTION_NO_RING) != 0) return TG_JUNCTION_NO_MEMORY;
                in->vertex[i] = (uint32_t)m->vertex_count - 1;
            }
            v[k] = in->vertex[i];
        }
        if (m->ring[v[0]] != TG_JUNCTION_NO_RING && m->ring[v[0]] == m->ring[v[1]] && m->ring[v[0]] == m->ring[v[2]])
            continue;  /* a port's own face */
        if (tg_jmesh_add_triangle(m, v[0], v[1], v[2]) != 0) return TG_JUNCTION_NO_MEMORY;
    }
    return TG_JUNCTION_OK;
}

typedef struct build {
    jports ports;
    jshape shape;
    jmesh mesh;
    hull_input in;
    int32_t *coarse, *coarse_count;
} build;

/* The mesh's first vertices, every port's, in order; the coarse ones
 * also the hull's first points. */
static int add_ports(build *b)
{
    const jports *j = &b->ports;
    for (size_t p = 0; p < j->count; p++) {
        const float *ring = j->arms[j->arm_of[p]].ring;
        for (int k = 0; k < j->sides; k++) {
            const float *v = ring + 3 * (size_t)k;
            if (tg_jmesh_add_vertex(&b->mesh, dv(v[0], v[1], v[2]), (uint16_t)p) != 0) return TG_JUNCTION_NO_MEMORY;
            if (b->coarse[p * (size_t)j->sides + (size_t)k] < 0) continue;
            b->in.p[b->in.count] = b->mesh.p[b->mesh.vertex_count - 1];
            b->in.vertex[b->in.count++] = (uint32_t)(b->mesh.vertex_count - 1);
        }
    }
    return TG_JUNCTION_OK;
}

static int make_piece(build *b)
{
    uint32_t *tri = NULL;
    size_t count = 0;
    int status = tg_jhull(b->in.p, b->in.count, b->shape.reach, &tri, &count);
    if (status == 1) status = TG_JUNCTION_PORTS_OVERLAP;
    if (status == 0) status = hull_to_mesh(&b->in, tri, count, &b->shape, &b->mesh);
    free(tri);
    if (status == 0) status = tg_jmesh_refine(&b->mesh, &b->shape, b->ports.max_edge);
    if (status == 1) status = TG_JUNCTION_PORTS_OVERLAP;
    if (status == 0)
        status = tg_jmesh_graft_ports(&b->mesh, b->ports.sides, b->ports.count, b->coarse, b->coarse_count);
    return out_of_memory_or(status);
}

/* The mesh in floats: the ports' vertices and normals copied, the others'
 * normals the shape's gradient, each vertex's arm its nearest. */
static int write_mesh(const build *b, tg_junction_mesh *out)
{
    const jmesh *m = &b->mesh;
    size_t nv = m->vertex_count, nt = m->triangle_count, sides = (size_t)b->ports.sides;
    out->positions = malloc(3 * nv * sizeof *out->positions);
    out->normals = malloc(3 * nv * sizeof *out->normals);
    out->arm = malloc(nv * sizeof *out->arm);
    out->indices = malloc(3 * (nt ? nt : 1) * sizeof *out->indices);
    if (!out->positions || !out->normals || !out->arm || !out->indices) return TG_JUNCTION_NO_MEMORY;
    for (size_t v = 0; v < nv; v++) {
        float *p = out->positions + 3 * v, *n = out->normals + 3 * v;
        if (m->ring[v] != TG_JUNCTION_NO_RING) {
            const tg_junction_arm *a = &b->ports.arms[b->ports.arm_of[m->ring[v]]];
            memcpy(p, a->ring + 3 * (v % sides), 3 * sizeof *p);
            memcpy(n, a->ring_normals + 3 * (v % sides), 3 * sizeof *n);
            out->arm[v] = (uint16_t)b->ports.arm_of[m->ring[v]];
            continue;
        }
        jsample at = tg_jshape_eval(&b->shape, m->p[v]);
        p[0] = (float)m->p[v].x, p[1] = (float)m->p[v].y, p[2] = (float)m->p[v].z;
        n[0] = (float)at.gradient.x, n[1] = (float)at.gradient.y, n[2] = (float)at.gradient.z;
        out->arm[v] = (uint16_t)at.arm;
    }
    memcpy(out->indices, m->tri, 3 * nt * sizeof *out->indices);
    out->vertex_count = nv, out->triangle_count = nt;
    return TG_JUNCTION_OK;
}

static int prepare(build *b, dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides)
{
    int status = tg_jports_measure(centre, centre_radius, arms, arm_count, sides, &b->ports);
    if (status != TG_JUNCTION_OK) return status;
    if (tg_jports_overlap(&b->ports, centre, centre_radius)) return TG_JUNCTION_PORTS_OVERLAP;
    double scale = b->ports.scale;
    b->shape = (jshape){centre, centre_radius, arms, arm_count, 2 * scale, 1e-10 * scale};
    if (!(tg_jshape_eval(&b->shape, centre).distance < 0)) return TG_JUNCTION_PORTS_OVERLAP;
    size_t ports = b->ports.count, hull_max = ports * (size_t)sides + 12 + arm_count;
    b->coarse = malloc((ports * (size_t)sides + 1) * sizeof *b->coarse);
    b->coarse_count = malloc((ports + 1) * sizeof *b->coarse_count);
    b->in.p = malloc(hull_max * sizeof *b->in.p);
    b->in.vertex = malloc(hull_max * sizeof *b->in.vertex);
    if (!b->coarse || !b->coarse_count || !b->in.p || !b->in.vertex) return TG_JUNCTION_NO_MEMORY;
    choose_coarse(&b->ports, b->coarse, b->coarse_count);
    status = add_ports(b);
    if (status == TG_JUNCTION_OK) add_shape_points(&b->ports, &b->shape, &b->in);
    return status;
}

int tg_junction_build(dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides,
                      tg_junction_mesh *out)
{
    memset(out, 0, sizeof *out);
    build b;
    memset(&b, 0, sizeof b);
    int status = prepare(&b, centre, centre_radius, arms, arm_count, sides);
    if (status == TG_JUNCTION_OK) status = make_piece(&b);
    if (status == TG_JUNCTION_OK) status = write_mesh(&b, out);
    if (status != TG_JUNCTION_OK) tg_junction_mesh_free(out);
    tg_jports_free(&b.ports);
    free(b.mesh.p), free(b.mesh.ring), free(b.mesh.tri);
    free(b.in.p), free(b.in.vertex), free(b.coarse), free(b.coarse_count);
    return status;
}

void tg_junction_mesh_free(tg_junction_mesh *m)
{
    free(m->positions), free(m->normals), free(m->arm), free(m->indices);
    memset(m, 0, sizeof *m);
}
