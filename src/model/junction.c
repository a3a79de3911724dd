/* The junction piece (junction.h), built on the sphere of directions about
 * the junction's centre and carried out onto the surface along each
 * direction's ray.
 *
 *  1. The ports are checked and measured (junction_ports.c): every other
 *     arm wholly behind each port's plane.
 *  2. The directions (junction_sphere.c): each port vertex's own, collars
 *     about each port's cone, a coarse spread over the rest.
 *  3. Their convex hull (junction_hull.c). Points on a sphere are all on
 *     their hull, which is then their spherical Delaunay triangulation: a
 *     closed surface with every direction a vertex. A port's directions
 *     bound a convex cap (the central projection of its convex ring) with
 *     no other direction inside, so its edges (k, k + 1) are hull edges and
 *     the hull's triangles with all three corners on one port are that
 *     cap's, dropped: the port's hole.
 *  4. Each direction but the ports' is carried out along its ray onto the
 *     blended surface of the arms (junction_shape.c); a port vertex is
 *     already on its ray. Moving each vertex along its own ray from the
 *     centre by a positive factor keeps the sign of every triangle's
 *     determinant about the centre, which is the sign of its normal
 *     against the way out: the piece winds outward as the hull did, and as
 *     long as each ray meets the surface once (the surface is star-shaped
 *     about the centre), it is embedded: no fold, no self-intersection.
 *     A vertex carried past a port's plane would run into that arm's wall:
 *     then the ports are refused as overlapping.
 * Only + - * / and sqrt besides the project's own sine and cosine: the
 * same bits everywhere. */
#include "junction_parts.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct build {
    jports ports;
    jshape shape;
    jcone *cones;
    dvec3 *dir;          /* every vertex's direction: the ports' first (port p's vertex k at p * sides + k) */
    dvec3 *at;           /* and its place on the surface */
    jsample *sample;     /* the shape there (extra vertices) */
    size_t count, port_vertices;
    uint32_t *tri;
    size_t triangle_count;
} build;

/* The least radius of the arms whose axis starts at the centre: the ball
 * of that radius is inside the shape, where every ray starts. The
 * tolerance of 1e-7 of the scale is what the vertices' floats hold. */
static double inner_radius(const tg_junction_arm *arms, size_t arm_count, dvec3 centre)
{
    double inner = HUGE_VAL;
    for (size_t i = 0; i < arm_count; i++) {
        dvec3 d = dv_sub(arms[i].axis[0].centre, centre);
        if (dv_dot(d, d) == 0 && arms[i].axis[0].radius < inner) inner = arms[i].axis[0].radius;
    }
    return inner < HUGE_VAL ? inner : 0;
}

static int prepare(build *b, dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides)
{
    int status = tg_jports_measure(centre, centre_radius, arms, arm_count, sides, &b->ports);
    if (status != TG_JUNCTION_OK) return status;
    if (b->ports.count == 0 || tg_jports_overlap(&b->ports, centre, centre_radius)) return TG_JUNCTION_PORTS_OVERLAP;
    double scale = b->ports.scale;
    b->shape = (jshape){centre, centre_radius, arms, arm_count, 2 * scale, 1e-7 * scale, inner_radius(arms, arm_count, centre)};
    if (!(tg_jshape_eval(&b->shape, centre).distance < 0)) return TG_JUNCTION_PORTS_OVERLAP;
    size_t room = tg_jsphere_room(&b->ports);
    b->cones = malloc(b->ports.count * sizeof *b->cones);
    b->dir = malloc(room * sizeof *b->dir);
    b->at = malloc(room * sizeof *b->at);
    b->sample = malloc(room * sizeof *b->sample);
    if (!b->cones || !b->dir || !b->at || !b->sample) return TG_JUNCTION_NO_MEMORY;
    return TG_JUNCTION_OK;
}

/* Step 2: the ports' vertices and directions, then the extra directions. */
static void gather_directions(build *b)
{
    const jports *j = &b->ports;
    for (size_t p = 0; p < j->count; p++) {
        const float *ring = j->arms[j->arm_of[p]].ring;
        for (int k = 0; k < j->sides; k++) {
            const float *v = ring + 3 * (size_t)k;
            dvec3 q = dv(v[0], v[1], v[2]);
            b->at[b->count] = q;
            b->dir[b->count++] = dv_normalize(dv_sub(q, b->shape.centre));
        }
    }
    b->port_vertices = b->count;
    tg_jcones_measure(j, b->shape.centre, b->cones);
    b->count += tg_jsphere_extra(b->cones, j, b->dir + b->count, tg_jsphere_room(j) - b->count);
}

/* The port vertex v belongs to, or -1 for an extra vertex. */
static long port_of(const build *b, uint32_t v) { return v < b->port_vertices ? (long)(v / (uint32_t)b->ports.sides) : -1; }

/* Step 3: the hull less the ports' caps; every port edge then used once
 * (else the ports are refused). */
static int connect(build *b)
{
    uint32_t *tri = NULL;
    size_t count = 0;
    int status = tg_jhull(b->dir, b->count, 1.0, &tri, &count);
    if (status != 0) return status < 0 ? TG_JUNCTION_NO_MEMORY : TG_JUNCTION_PORTS_OVERLAP;
    size_t kept = 0, sides = (size_t)b->ports.sides;
    unsigned char *used = calloc(b->port_vertices + 1, 1);
    if (!used) return free(tri), TG_JUNCTION_NO_MEMORY;
    int ok = 1;
    for (size_t t = 0; t < count; t++) {
        const uint32_t *f = tri + 3 * t;
        long p = port_of(b, f[0]);
        if (p >= 0 && p == port_of(b, f[1]) && p == port_of(b, f[2])) continue;  /* a port's cap */
        for (int e = 0; e < 3; e++) {
            uint32_t u = f[e], w = f[(e + 1) % 3];
            if (port_of(b, u) < 0 || port_of(b, u) != port_of(b, w)) continue;
            size_t ku = u % sides, kw = w % sides;
            if (kw == (ku + 1) % sides) ok &= !used[u]++;       /* edge k -> k + 1 */
            else if (ku == (kw + 1) % sides) ok &= !used[w]++;  /* edge k + 1 -> k: counted at k */
            else ok = 0;                                          /* a chord across a port: not its hole */
        }
        memmove(tri + 3 * kept++, f, 3 * sizeof *f);
    }
    for (size_t v = 0; v < b->port_vertices; v++) ok &= used[v] == 1;
    free(used);
    b->tri = tri, b->triangle_count = kept;
    return ok ? TG_JUNCTION_OK : TG_JUNCTION_PORTS_OVERLAP;
}

/* Step 4: the extra directions onto the surface, behind every port's plane. */
static int carry_out(build *b)
{
    for (size_t v = b->port_vertices; v < b->count; v++) {
        dvec3 guess = dv_add(b->shape.centre, dv_scale(b->dir[v], b->shape.reach / 4));
        if (tg_jshape_project(&b->shape, guess, &b->at[v], &b->sample[v]) != 0) return TG_JUNCTION_PORTS_OVERLAP;
        for (size_t p = 0; p < b->ports.count; p++)
            if (!(tg_jport_height(&b->ports, p, b->at[v]) < 0)) return TG_JUNCTION_PORTS_OVERLAP;
    }
    return TG_JUNCTION_OK;
}

/* The mesh in floats: the ports' vertices and normals copied, the others'
 * normals the shape's gradient, each vertex's arm its nearest. */
static int write_mesh(const build *b, tg_junction_mesh *out)
{
    size_t nv = b->count, nt = b->triangle_count, sides = (size_t)b->ports.sides;
    out->positions = malloc(3 * nv * sizeof *out->positions);
    out->normals = malloc(3 * nv * sizeof *out->normals);
    out->arm = malloc(nv * sizeof *out->arm);
    out->indices = malloc(3 * (nt ? nt : 1) * sizeof *out->indices);
    if (!out->positions || !out->normals || !out->arm || !out->indices) return TG_JUNCTION_NO_MEMORY;
    for (size_t v = 0; v < nv; v++) {
        float *p = out->positions + 3 * v, *n = out->normals + 3 * v;
        if (v < b->port_vertices) {
            size_t arm = b->ports.arm_of[v / sides];
            const tg_junction_arm *a = &b->ports.arms[arm];
            memcpy(p, a->ring + 3 * (v % sides), 3 * sizeof *p);
            memcpy(n, a->ring_normals + 3 * (v % sides), 3 * sizeof *n);
            out->arm[v] = (uint16_t)arm;
            continue;
        }
        const jsample *at = &b->sample[v];
        p[0] = (float)b->at[v].x, p[1] = (float)b->at[v].y, p[2] = (float)b->at[v].z;
        n[0] = (float)at->gradient.x, n[1] = (float)at->gradient.y, n[2] = (float)at->gradient.z;
        out->arm[v] = (uint16_t)at->arm;
    }
    memcpy(out->indices, b->tri, 3 * nt * sizeof *out->indices);
    out->vertex_count = nv, out->triangle_count = nt;
    return TG_JUNCTION_OK;
}

int tg_junction_build(dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides,
                      tg_junction_mesh *out)
{
    memset(out, 0, sizeof *out);
    build b;
    memset(&b, 0, sizeof b);
    int status = prepare(&b, centre, centre_radius, arms, arm_count, sides);
    if (status == TG_JUNCTION_OK) gather_directions(&b), status = connect(&b);
    if (status == TG_JUNCTION_OK) status = carry_out(&b);
    if (status == TG_JUNCTION_OK) status = write_mesh(&b, out);
    if (status != TG_JUNCTION_OK) tg_junction_mesh_free(out);
    tg_jports_free(&b.ports);
    free(b.cones), free(b.dir), free(b.at), free(b.sample), free(b.tri);
    return status;
}

void tg_junction_mesh_free(tg_junction_mesh *m)
{
    free(m->positions), free(m->normals), free(m->arm), free(m->indices);
    memset(m, 0, sizeof *m);
}
