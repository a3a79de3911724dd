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
 * left unjoined too (the later one, by node); and a joined one is given
 * up when the walls of an unjoined neighbour reach behind one of its
 * ports' planes (they would cross its piece). The rings between a joined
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

#define REACH_TRIES 16   /* reaches tried, each REACH_STEP times the one before */
#define REACH_STEP 1.2
#define CLEARANCE 0.05  /* of the larger radius: between a port's plane and the other arms */

/* Where the search for the reach starts: 1.5 times the largest radius
 * of a branch out, and beyond any ball by three quarters of it. */
static double first_reach(const tg_ring_list *rings, const join_plan *plan, const join_site *s)
{
    double r_max = 0, ball = 0;
    for (size_t i = 0; i < s->arm_count; i++) {
        const join_arm *a = &plan->arms[s->first_arm + i];
        double r = join_ring_radius(&rings->rings[a->near]);
        if (!a->is_ball) r_max = r > r_max ? r : r_max;
        for (size_t k = 0; a->is_ball && k < join_arm_length(a); k++) {
            const tg_ring *q = &rings->rings[join_arm_ring(a, k)];
            double e = join_distance(q->centre, s->centre) + join_ring_radius(q);
            ball = e > ball ? e : ball;
        }
    }
    return 1.5 * r_max > ball + 0.75 * r_max ? 1.5 * r_max : ball + 0.75 * r_max;
}

/* Which way arm a leaves the centre: toward its first ring a radius out. */
static dvec3 arm_direction(const tg_ring_list *rings, const join_arm *a, dvec3 centre)
{
    size_t m = join_arm_length(a);
    for (size_t k = 0; k < m; k++) {
        const tg_ring *r = &rings->rings[join_arm_ring(a, k)];
        if (join_distance(r->centre, centre) >= join_ring_radius(r) || k + 1 == m) return dv_normalize(dv_sub(r->centre, centre));
    }
    return dv(0, 0, 0);
}

/* Whether the arms leave the centre both ways (two of them more than a
 * right angle apart), or there is a ball: else the node is an open end of
 * the tree's surface (VMTK's lines leaving their inlet together, along one
 * trunk), which a piece would close; it is left as it is. */
static int arms_surround(const tg_ring_list *rings, const join_plan *plan, const join_site *s)
{
    for (size_t i = 0; i < s->arm_count; i++) {
        const join_arm *a = &plan->arms[s->first_arm + i];
        if (a->is_ball) return 1;
        for (size_t j = 0; j < i; j++)
            if (dv_dot(arm_direction(rings, a, s->centre), arm_direction(rings, &plan->arms[s->first_arm + j], s->centre)) < 0)
                return 1;
    }
    return 0;
}

/* The rings arm b has inside the junction: those up to its port, or all. */
static size_t inner_count(const join_arm *b)
{
    return b->port == JOIN_NONE ? join_arm_length(b) : (b->port > b->near ? b->port - b->near : b->near - b->port) + 1;
}

/* How far ring q reaches either way from its centre along the unit n:
 * its u and v across, sqrt((u.n)^2 + (v.n)^2). */
static double ring_reach(const tg_ring *q, dvec3 n) { return sqrt(dv_dot(q->u, n) * dv_dot(q->u, n) + dv_dot(q->v, n) * dv_dot(q->v, n)); }

/* Port ring p's plane normal, pointing away from its site's centre. */
static dvec3 port_out(const tg_ring *p, dvec3 centre)
{
    return dv_dot(p->plane_normal, dv_sub(p->centre, centre)) < 0 ? dv_scale(p->plane_normal, -1.0) : p->plane_normal;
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
        if (a->port == JOIN_NONE) continue;
        const tg_ring *p = &rings->rings[a->port];
        dvec3 out = port_out(p, s->centre);
        for (size_t j = 0; j < s->arm_count; j++) {
            const join_arm *b = &plan->arms[s->first_arm + j];
            for (size_t k = 0; j != i && k < inner_count(b); k++) {
                const tg_ring *q = &rings->rings[join_arm_ring(b, k)];
                double r = join_ring_radius(q), big = r > join_ring_radius(p) ? r : join_ring_radius(p);
                if (dv_dot(dv_sub(q->centre, p->centre), out) + ring_reach(q, out) > -CLEARANCE * big) return 0;
            }
        }
    }
    return 1;
}

/* Arm a's port at `reach`: its first ring that far out with a ring after
 * it. When there is none, an arm that ends at another junction has its
 * port halfway along (the middle ring, or the nearer of the two middle
 * ones): the junction at its other end, short of room too, takes the
 * middle from its side, the same ring or the next (two pieces meeting at
 * one ring with no wall between, or a wall of one segment). JOIN_NONE for
 * an arm to a tip that ends first, or an edge too short for a middle. */
static size_t find_port(const tg_ring_list *rings, const join_arm *a, dvec3 centre, double reach)
{
    size_t m = join_arm_length(a), half = (m - 1) / 2;
    for (size_t k = 0; k + 1 < m; k++)
        if (join_distance(rings->rings[join_arm_ring(a, k)].centre, centre) >= reach) return join_arm_ring(a, k);
    return a->far_is_tip || half == 0 ? JOIN_NONE : join_arm_ring(a, half);
}

/* Every arm's port at the reach: 0, or 1 if an arm that ends at another
 * junction is too short for a port. */
static int place_ports(const tg_ring_list *rings, join_plan *plan, join_site *s, double reach)
{
    for (size_t i = 0; i < s->arm_count; i++) {
        join_arm *a = &plan->arms[s->first_arm + i];
        a->port = a->is_ball ? JOIN_NONE : find_port(rings, a, s->centre, reach);
        if (a->port == JOIN_NONE && !a->far_is_tip && !a->is_ball) return 1;
    }
    return 0;
}

/* The rings arm a leaves out: those before its port, or all. */
static size_t claim_count(const join_arm *a) { return a->port == JOIN_NONE ? join_arm_length(a) : (a->port > a->near ? a->port - a->near : a->near - a->port); }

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
            if (!commit && a->port != JOIN_NONE && owner[a->port]) return 1;  /* two sites may share a port: no wall between */
            if (commit && a->port != JOIN_NONE) port_of[a->port] = site + 1;
            for (size_t k = 0; k < claim_count(a); k++) {
                size_t r = join_arm_ring(a, k);
                if (!commit && ((owner[r] && owner[r] != site + 1) || (port_of[r] && port_of[r] != site + 1))) return 1;
                if (commit) owner[r] = site + 1;
            }
        }
    return 0;
}

/* Site s's piece, if it can have one (see the top): its ports placed and
 * the piece built (s->built), or the site given up; s->status is
 * TG_JUNCTION_NO_MEMORY if memory ran out. A site's search reads the
 * rings and writes only its own arms and piece, so the sites are searched
 * a task each, on any thread, with the same result. */
typedef struct search_job { const tg_ring_list *rings; join_plan *plan; } search_job;

static void search_site(void *data, size_t task)
{
    const search_job *job = data;
    join_site *s = &job->plan->sites[task];
    if (!arms_surround(job->rings, job->plan, s)) return;
    double reach = first_reach(job->rings, job->plan, s);
    for (int attempt = 0; attempt < REACH_TRIES && !s->built; attempt++, reach *= REACH_STEP) {
        if (place_ports(job->rings, job->plan, s, reach) != 0) break;  /* an arm to another junction is too short */
        if (!ports_clear(job->rings, job->plan, s)) continue;
        s->status = tg_join_piece_build(job->rings, job->plan, s);
        if (s->status == TG_JUNCTION_NO_MEMORY) break;
        s->built = s->status == TG_JUNCTION_OK;
    }
}

static void give_up(join_site *s)
{
    s->joined = 0;
    tg_junction_mesh_free(&s->mesh), free(s->colours), s->colours = NULL;
}

/* Whether a wall of unjoined site j (a kept ring of an arm other than
 * `edge`, the one through port ring `port` of joined site i) reaches
 * behind that port's plane within the ball the piece of i lies in. */
static int wall_behind_port(const tg_ring_list *rings, const join_plan *plan, size_t i, size_t j, size_t edge, size_t port,
                            const size_t *owner)
{
    const join_site *si = &plan->sites[i], *sj = &plan->sites[j];
    const tg_ring *p = &rings->rings[port];
    dvec3 out = port_out(p, si->centre);
    double ball = join_distance(p->centre, si->centre) + join_ring_radius(p);
    for (size_t k = 0; k < sj->arm_count; k++) {
        const join_arm *b = &plan->arms[sj->first_arm + k];
        for (size_t m = 0; k != edge && m < join_arm_length(b); m++) {
            const tg_ring *q = &rings->rings[join_arm_ring(b, m)];
            if (owner[join_arm_ring(b, m)] || join_distance(q->centre, si->centre) - join_ring_radius(q) > ball) continue;
            if (dv_dot(dv_sub(q->centre, p->centre), out) - ring_reach(q, out) < 0) return 1;
        }
    }
    return 0;
}

/* Site i given up: the rings it left out back in the walls. */
static void release_rings(join_plan *plan, size_t i, size_t *owner, size_t *port_of, size_t ring_count)
{
    give_up(&plan->sites[i]);
    plan->unjoined++;
    for (size_t r = 0; r < ring_count; r++) {
        if (owner[r] == i + 1) owner[r] = 0;
        if (port_of[r] == i + 1) port_of[r] = 0;
    }
}

/* A site left unjoined keeps its arms' walls up to its centre; where such
 * a wall reaches behind the plane of a joined neighbour's port on the edge
 * between (the two sites close together), it would run through that
 * neighbour's piece, so the neighbour is given up too: two junctions left
 * as separate tubes rather than a piece crossed by a wall. How many were
 * given up (each gives its walls back, which may cross a piece next to
 * it in turn: the caller passes again until none is). */
static size_t give_up_crossed(const tg_ring_list *rings, join_plan *plan, size_t *owner, size_t *port_of)
{
    size_t given_up = 0;
    for (size_t j = 0; j < plan->site_count; j++) {
        const join_site *sj = &plan->sites[j];
        for (size_t k = 0; !sj->joined && k < sj->arm_count; k++) {
            const join_arm *b = &plan->arms[sj->first_arm + k];
            for (size_t m = 0; m < join_arm_length(b); m++) {
                size_t r = join_arm_ring(b, m), i = port_of[r] ? port_of[r] - 1 : j;
                if (i != j && plan->sites[i].joined && wall_behind_port(rings, plan, i, j, k, r, owner))
                    release_rings(plan, i, owner, port_of, rings->count), given_up++;
            }
        }
    }
    return given_up;
}

/* Then, site by site in order, each built piece's rings claimed: the
 * site joined, or (its ports crossing an earlier site's) given up; then
 * those a neighbour's walls would cross. */
static int claim_sites(const tg_ring_list *rings, join_plan *plan, size_t *owner, size_t *port_of)
{
    for (size_t i = 0; i < plan->site_count; i++) {
        join_site *s = &plan->sites[i];
        if (s->status == TG_JUNCTION_NO_MEMORY) return -1;
        s->joined = s->built && claim_rings(plan, i, owner, port_of) == 0;
        if (!s->joined) give_up(s);
        plan->unjoined += !s->joined;
    }
    while (give_up_crossed(rings, plan, owner, port_of) > 0) continue;
    return 0;
}

int tg_joins_find(const tg_centreline *c, const tg_ring_list *rings, int sides, const tg_executor *executor, join_plan *plan,
                  size_t *owner)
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
    rc = tg_join_sites_find(c, &tree, rings, plan);
    search_job job = {rings, plan};
    if (rc == 0) tg_executor_run(executor, plan->site_count, search_site, &job);
    if (rc == 0) rc = claim_sites(rings, plan, owner, port_of);
    tg_tree_free(&tree);
cleanup:
    free(port_of);
    if (rc != 0) tg_joins_free(plan);
    return rc;
}

void tg_joins_free(join_plan *plan)
{
    for (size_t i = 0; i < plan->site_count; i++) tg_junction_mesh_free(&plan->sites[i].mesh), free(plan->sites[i].colours);
    free(plan->sites), free(plan->arms), free(plan->cosines), free(plan->sines);
    memset(plan, 0, sizeof *plan);
}
