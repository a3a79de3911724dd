/* Joined junctions (tg_tube_options.junctions): where the paths of a
 * tree meet (3dgen/tree.h), each wall stops a little short of the
 * junction, at its port ring, and one piece of wall (junction.h) joins the
 * ports, so that the walls and the pieces are one closed surface with no
 * collar, rim or wall left inside the lumen.
 *
 * Per junction (a node two or more paths have a row at):
 *  - its arms: the tree's edges at the node, each walked outward from it
 *    over its path's rings; a path that meets nothing and lies wholly in
 *    the junction's reach (an SWC soma's ball about the root) is an arm
 *    too, with no port;
 *  - its reach: how far out the ports are. Two arms of radius r at an
 *    angle theta stop overlapping (each port ring wholly behind the other's
 *    plane) at r cot(theta / 2) from the centre; the reach is 1.2 times
 *    that for the closest pair at the largest radius, at least 1.5 radii,
 *    and beyond any ball by three quarters of a radius;
 *  - each arm's port: its first ring at least the reach from the centre,
 *    with a ring beyond it on the same edge. An edge too short for that
 *    ends at a tip inside the reach (the arm is wrapped, no port) or at
 *    another junction (then this one is left as separate tubes);
 *  - the piece (tg_junction_build); where the ports overlap, once more at
 *    half as far again, then separate tubes.
 * A junction whose ports would cross a neighbour's on the edge between is
 * left unjoined too (the later one, by node). The rings between a joined
 * junction's centre and its ports are left out of the walls, which so run
 * from port to port (tube_runs.c).
 *
 * Only the auto geometry with shared ring vertices is joined: the seed
 * geometry is the thesis's, whose sample paths never meet.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/tree.h"
#include "tube_builder.h"

#define NONE ((size_t)-1)
#define REACH_TRIES 16   /* reaches tried, each REACH_STEP times the one before */
#define REACH_STEP 1.2
#define CLEARANCE 0.05  /* of the larger radius: between a port's plane and the other arms */

static double ring_radius(const tg_ring *r)
{
    double u = sqrt(dv_dot(r->u, r->u)), v = sqrt(dv_dot(r->v, r->v));
    return u > v ? u : v;
}

static double distance(dvec3 a, dvec3 b) { dvec3 d = dv_sub(a, b); return sqrt(dv_dot(d, d)); }

/* The rings [*r0, *r1] of path p (ring-list indices) made from its rows
 * first to last (0-based in the path); 0 if there are none. */
static int rings_of_rows(const tg_centreline *c, const tg_ring_list *rings, size_t p, size_t first, size_t last, size_t *r0,
                         size_t *r1)
{
    size_t base = rings->path_first[p], m = rings->path_count[p], g0 = c->paths[p].first + first, g1 = c->paths[p].first + last;
    size_t lo = 0, hi = m;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (rings->rings[base + mid].row < g0) lo = mid + 1;
        else hi = mid;
    }
    size_t a = lo;
    while (lo < m && rings->rings[base + lo].row <= g1) lo++;
    if (lo == a) return 0;
    *r0 = base + a, *r1 = base + lo - 1;
    return 1;
}

/* An arm from the node over rings `near` .. `far` (either way along the list). */
static int add_arm(join_plan *plan, size_t path, size_t near, size_t far, int far_is_tip)
{
    if (plan->arm_count == plan->arm_room) {
        size_t room = plan->arm_room ? 2 * plan->arm_room : 16;
        join_arm *grown = realloc(plan->arms, room * sizeof *grown);
        if (!grown) return -1;
        plan->arms = grown, plan->arm_room = room;
    }
    plan->arms[plan->arm_count++] = (join_arm){path, near, far, far_is_tip, 0, NONE};
    return 0;
}

/* The arms of node n: each of its edges, from the node's end. */
static int node_arms(const tg_centreline *c, const tg_tree *tree, const tg_ring_list *rings, size_t n, join_plan *plan)
{
    for (size_t i = tree->node_first[n]; i < tree->node_first[n + 1]; i++) {
        const tg_tree_edge *e = &tree->edges[tree->node_edges[i]];
        size_t r0, r1;
        if (!rings_of_rows(c, rings, e->path, e->first, e->last, &r0, &r1)) continue;
        /* a loop's edge is in the list twice: once from each end */
        int from_here = e->from == n && (e->to != n || i == tree->node_first[n] || tree->node_edges[i - 1] != tree->node_edges[i]);
        size_t far = tg_tree_far_node(tree, tree->node_edges[i], n);
        int tip = tree->nodes[far].degree == 1;
        if (add_arm(plan, e->path, from_here ? r0 : r1, from_here ? r1 : r0, tip) != 0) return -1;
    }
    return 0;
}

/* Ring k steps along arm a from its near end (its far end at most). */
static size_t arm_ring(const join_arm *a, size_t k) { return a->near <= a->far ? a->near + k : a->near - k; }
static size_t arm_length(const join_arm *a) { return (a->near <= a->far ? a->far - a->near : a->near - a->far) + 1; }

/* Where the search for the reach starts: 1.5 times the largest radius
 * of a branch out, and beyond any ball by three quarters of it. */
static double first_reach(const tg_ring_list *rings, const join_plan *plan, const join_site *s)
{
    double r_max = 0, ball = 0;
    for (size_t i = 0; i < s->arm_count; i++) {
        const join_arm *a = &plan->arms[s->first_arm + i];
        double r = ring_radius(&rings->rings[a->near]);
        if (!a->is_ball) r_max = r > r_max ? r : r_max;
        for (size_t k = 0; a->is_ball && k < arm_length(a); k++) {
            const tg_ring *q = &rings->rings[arm_ring(a, k)];
            double e = distance(q->centre, s->centre) + ring_radius(q);
            ball = e > ball ? e : ball;
        }
    }
    return 1.5 * r_max > ball + 0.75 * r_max ? 1.5 * r_max : ball + 0.75 * r_max;
}

/* The rings arm b has inside the junction: those up to its port, or all. */
static size_t inner_count(const join_arm *b)
{
    return b->port == NONE ? arm_length(b) : (b->port > b->near ? b->port - b->near : b->near - b->port) + 1;
}

/* Every other arm of s, up to its port, wholly behind each port's plane
 * by CLEARANCE of the larger radius (each of its rings, u and v across,
 * reaches sqrt((u.n)^2 + (v.n)^2) along the plane's normal n): the ports
 * then face out of the piece, no arm pokes through another's port, and
 * each port ring is a face of their hull. */
static int ports_clear(const tg_ring_list *rings, const join_plan *plan, const join_site *s)
{
    for (size_t i = 0; i < s->arm_count; i++) {
        const join_arm *a = &plan->arms[s->first_arm + i];
        if (a->port == NONE) continue;
        const tg_ring *p = &rings->rings[a->port];
        dvec3 out = p->plane_normal;
        if (dv_dot(out, dv_sub(p->centre, s->centre)) < 0) out = dv_scale(out, -1.0);
        for (size_t j = 0; j < s->arm_count; j++) {
            const join_arm *b = &plan->arms[s->first_arm + j];
            for (size_t k = 0; j != i && k < inner_count(b); k++) {
                const tg_ring *q = &rings->rings[arm_ring(b, k)];
                double r = ring_radius(q), big = r > ring_radius(p) ? r : ring_radius(p);
                double across = sqrt(dv_dot(q->u, out) * dv_dot(q->u, out) + dv_dot(q->v, out) * dv_dot(q->v, out));
                if (dv_dot(dv_sub(q->centre, p->centre), out) + across > -CLEARANCE * big) return 0;
            }
        }
    }
    return 1;
}

/* Arm a's port at `reach`: its first ring that far out with a ring after
 * it; NONE when the arm ends first. */
static size_t find_port(const tg_ring_list *rings, const join_arm *a, dvec3 centre, double reach)
{
    size_t m = arm_length(a);
    for (size_t k = 0; k + 1 < m; k++)
        if (distance(rings->rings[arm_ring(a, k)].centre, centre) >= reach) return arm_ring(a, k);
    return NONE;
}

/* Every arm's port at the reach: 0, or 1 if an arm that ends at another
 * junction is too short. */
static int place_ports(const tg_ring_list *rings, join_plan *plan, join_site *s, double reach)
{
    for (size_t i = 0; i < s->arm_count; i++) {
        join_arm *a = &plan->arms[s->first_arm + i];
        a->port = a->is_ball ? NONE : find_port(rings, a, s->centre, reach);
        if (a->port == NONE && !a->far_is_tip && !a->is_ball) return 1;
    }
    return 0;
}

/* ---- the piece ---- */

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
    size_t m = arm_length(a), count = m;
    if (a->port != NONE) {
        count = (a->port > a->near ? a->port - a->near : a->near - a->port) + 2;
        count = count < m ? count : m;
    }
    size_t n = (size_t)plan->sides;
    in->axis = malloc((count + 1) * sizeof *in->axis);
    in->ring = a->port != NONE ? malloc(6 * n * sizeof(float)) : NULL;
    if (!in->axis || (a->port != NONE && !in->ring)) return -1;
    in->axis[0] = (tg_arm_sample){s->centre, ring_radius(&rings->rings[a->near])};
    for (size_t k = 0; k < count; k++) {
        const tg_ring *r = &rings->rings[arm_ring(a, k)];
        in->axis[k + 1] = (tg_arm_sample){r->centre, ring_radius(r)};
    }
    memset(out, 0, sizeof *out);
    out->axis = a->is_ball ? in->axis + 1 : in->axis;  /* a ball's rings are its shape, not the centre */
    out->axis_count = a->is_ball ? count : count + 1;
    if (a->port != NONE) {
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

/* The piece of site s with its ports as placed: TG_JUNCTION_*. */
static int build_piece(const tg_ring_list *rings, join_plan *plan, join_site *s)
{
    tg_junction_arm *arms = calloc(s->arm_count, sizeof *arms);
    arm_input *in = calloc(s->arm_count, sizeof *in);
    int rc = TG_JUNCTION_NO_MEMORY;
    if (!arms || !in) goto cleanup;
    for (size_t i = 0; i < s->arm_count; i++)
        if (arm_for_piece(rings, plan, s, &plan->arms[s->first_arm + i], &in[i], &arms[i]) != 0) goto cleanup;
    rc = tg_junction_build(s->centre, 0.0, arms, s->arm_count, plan->sides, &s->mesh);
cleanup:
    for (size_t i = 0; in && i < s->arm_count; i++) free(in[i].axis), free(in[i].ring);
    free(in);
    free(arms);
    return rc;
}

/* ---- sites ---- */

/* Lone path p as a ball of site s: every ring of it within its largest
 * radius (and a hundredth) of the centre. */
static int ball_of(const tg_ring_list *rings, size_t p, dvec3 centre)
{
    const tg_ring *r = rings->rings + rings->path_first[p];
    size_t m = rings->path_count[p];
    double big = 0;
    for (size_t k = 0; k < m; k++) big = ring_radius(&r[k]) > big ? ring_radius(&r[k]) : big;
    for (size_t k = 0; k < m; k++)
        if (distance(r[k].centre, centre) > 1.01 * big) return 0;
    return m >= 2;
}

/* The rings arm a leaves out: those before its port, or all. */
static size_t claim_count(const join_arm *a) { return a->port == NONE ? arm_length(a) : (a->port > a->near ? a->port - a->near : a->near - a->port); }

/* The rings site s leaves out of the walls given to owner[] (site + 1)
 * and its ports to port_of[]: 0; or 1, and nothing given, when it would
 * leave out a ring another site left out or has for a port, or its port is
 * one another left out. */
static int claim_rings(const join_plan *plan, size_t site, size_t *owner, size_t *port_of)
{
    const join_site *s = &plan->sites[site];
    for (int commit = 0; commit < 2; commit++)
        for (size_t i = 0; i < s->arm_count; i++) {
            const join_arm *a = &plan->arms[s->first_arm + i];
            if (!commit && a->port != NONE && owner[a->port]) return 1;  /* two sites may share a port: no wall between */
            if (commit && a->port != NONE) port_of[a->port] = site + 1;
            for (size_t k = 0; k < claim_count(a); k++) {
                size_t r = arm_ring(a, k);
                if (!commit && ((owner[r] && owner[r] != site + 1) || (port_of[r] && port_of[r] != site + 1))) return 1;
                if (commit) owner[r] = site + 1;
            }
        }
    return 0;
}

/* Site s joined if it can be (see the top): its piece built, its rings claimed. */
static int join_site_rings(const tg_ring_list *rings, join_plan *plan, size_t site, size_t *owner, size_t *port_of)
{
    join_site *s = &plan->sites[site];
    double reach = first_reach(rings, plan, s);
    for (int attempt = 0; attempt < REACH_TRIES && !s->joined; attempt++, reach *= REACH_STEP) {
        if (place_ports(rings, plan, s, reach) != 0) break;  /* an arm to another junction is too short */
        if (!ports_clear(rings, plan, s)) continue;
        int rc = build_piece(rings, plan, s);
        if (rc == TG_JUNCTION_NO_MEMORY) return -1;
        if (rc != TG_JUNCTION_OK) continue;
        if (claim_rings(plan, site, owner, port_of) == 0) s->joined = 1;
        else tg_junction_mesh_free(&s->mesh);
        break;
    }
    plan->unjoined += !s->joined;
    return 0;
}

static int add_site(join_plan *plan, const tg_centreline *c, const tg_tree *tree, size_t n)
{
    const tg_tree_node *node = &tree->nodes[n];
    const tg_row *row = &c->rows[c->paths[node->path].first + node->row];
    plan->sites[plan->site_count++] = (join_site){.node = n, .centre = dv(row->x, row->y, row->z), .first_arm = plan->arm_count};
    return 0;
}

/* The lone paths (one edge, meeting nothing): lone[p] = 1. */
static unsigned char *lone_paths(const tg_tree *tree, size_t paths)
{
    unsigned char *lone = calloc(paths ? paths : 1, 1);
    size_t *edges = calloc(paths ? paths : 1, sizeof *edges);
    if (!lone || !edges) return free(lone), free(edges), NULL;
    for (size_t e = 0; e < tree->edge_count; e++) edges[tree->edges[e].path]++;
    for (size_t e = 0; e < tree->edge_count; e++) {
        const tg_tree_edge *d = &tree->edges[e];
        lone[d->path] = edges[d->path] == 1 && d->from != d->to && tree->nodes[d->from].paths == 1 && tree->nodes[d->to].paths == 1;
    }
    free(edges);
    return lone;
}

/* The sites and their arms, balls among them (each lone path to the first site it is a ball of). */
static int find_sites(const tg_centreline *c, const tg_tree *tree, const tg_ring_list *rings, join_plan *plan)
{
    plan->sites = calloc(tree->node_count ? tree->node_count : 1, sizeof *plan->sites);
    unsigned char *lone = lone_paths(tree, c->path_count);
    if (!plan->sites || !lone) return free(lone), -1;
    int rc = 0;
    for (size_t n = 0; n < tree->node_count && rc == 0; n++) {
        if (tree->nodes[n].paths < 2) continue;
        add_site(plan, c, tree, n);
        join_site *s = &plan->sites[plan->site_count - 1];
        rc = node_arms(c, tree, rings, n, plan);
        for (size_t p = 0; p < c->path_count && rc == 0; p++)
            if (lone[p] && ball_of(rings, p, s->centre)) {
                size_t first = rings->path_first[p];
                rc = add_arm(plan, p, first, first + rings->path_count[p] - 1, 1);
                if (rc == 0) plan->arms[plan->arm_count - 1].is_ball = 1, lone[p] = 0;
            }
        s->arm_count = plan->arm_count - s->first_arm;
    }
    free(lone);
    return rc;
}

int tg_joins_find(const tg_centreline *c, const tg_ring_list *rings, int sides, join_plan *plan, size_t *owner)
{
    memset(plan, 0, sizeof *plan);
    memset(owner, 0, (rings->count ? rings->count : 1) * sizeof *owner);
    plan->sides = sides;
    plan->cosines = malloc((size_t)sides * sizeof(double));
    plan->sines = malloc((size_t)sides * sizeof(double));
    size_t *port_of = calloc(rings->count ? rings->count : 1, sizeof *port_of);
    tg_tree tree;
    tg_error err;
    int rc = -1;
    if (!plan->cosines || !plan->sines || !port_of || tg_tree_build(c, "", &tree, &err) != 0) goto cleanup;
    for (int k = 0; k < sides; k++) {  /* as tube.c's setup_builder, so that the ports are the wall's bits */
        plan->cosines[k] = tg_cos_deg(360.0 * k / sides);
        plan->sines[k] = tg_sin_deg(360.0 * k / sides);
    }
    rc = find_sites(c, &tree, rings, plan);
    for (size_t i = 0; i < plan->site_count && rc == 0; i++) rc = join_site_rings(rings, plan, i, owner, port_of);
    tg_tree_free(&tree);
cleanup:
    free(port_of);
    if (rc != 0) tg_joins_free(plan);
    return rc;
}

void tg_joins_free(join_plan *plan)
{
    for (size_t i = 0; i < plan->site_count; i++) tg_junction_mesh_free(&plan->sites[i].mesh);
    free(plan->sites), free(plan->arms), free(plan->cosines), free(plan->sines);
    memset(plan, 0, sizeof *plan);
}
