/* What the parts of the tube's build share (tube.c runs them in order):
 * the builder, which writes the mesh's vertices and triangles in the
 * order of their layouts, the stats of the rings of shared vertices, the
 * mesh's size, and each part's entry. Internal to src/model/. */
#ifndef TG_TUBE_BUILDER_H
#define TG_TUBE_BUILDER_H

#include <stddef.h>

#include "3dgen/tree.h"
#include "junction.h"
#include "rings.h"

#define SEED_PATCHES 5  /* quads a marked segment draws: four of its own, one left over (tube_marks.c) */

/* What the chunks and the mesh's box need of a ring of shared vertices
 * (tube_wall.c's note_ring): its box, and the largest squared step between
 * neighbouring positions (step2) and normals (turn2) around it. */
typedef struct ring_stats { tg_bounds box; float step2, turn2; } ring_stats;

typedef struct tube_builder {
    const tg_tube_options *opt;
    int n;                    /* sides */
    double *cosines, *sines;  /* at 360 k / n degrees */
    tg_tube *t;
    size_t v, tri;            /* next vertex, next triangle */
    dvec3 *face_cur, *face_next;  /* seed face normals of this segment and the next */
    struct ring_stats *ring_stats;  /* shared ring vertices: one per ring (note_ring), else NULL */
} tube_builder;

typedef struct { size_t vertices, triangles, marks, chunks, caps, joins; } mesh_size;  /* joins: the junction pieces' vertices */

/* Which path ends get a cap (tube_cap_ends.c): flags[p] has bit 0 set when
 * path p's first row is closed, bit 1 when its last is; count caps in all.
 * flags is NULL without caps. */
typedef struct cap_ends { unsigned char *flags; size_t count; } cap_ends;

/* One shared vertex per ring side: smooth normals and ring colours. */
static inline int tg_shared_vertices(const tg_tube_options *o) { return o->normals == TG_NORMALS_SMOOTH && o->ring_colors; }

static inline dvec3 ring_point(const tg_ring *r, double c, double s)
{
    return dv_add(r->centre, dv_add(dv_scale(r->u, c), dv_scale(r->v, s)));
}

static inline dvec3 ring_vertex(const tube_builder *b, const tg_ring *r, int k)
{
    k %= b->n;
    return ring_point(r, b->cosines[k], b->sines[k]);
}

static inline void store_vertex(tg_tube *t, size_t i, dvec3 p, dvec3 n, const float rgb[3])
{
    t->positions[3 * i] = (float)p.x, t->positions[3 * i + 1] = (float)p.y, t->positions[3 * i + 2] = (float)p.z;
    t->normals[3 * i] = (float)n.x, t->normals[3 * i + 1] = (float)n.y, t->normals[3 * i + 2] = (float)n.z;
    t->colors[4 * i] = rgb[0], t->colors[4 * i + 1] = rgb[1], t->colors[4 * i + 2] = rgb[2];
    t->colors[4 * i + 3] = 1.0f;
}

static inline void store_quad(tg_tube *t, size_t tri, size_t a, size_t bb, size_t c, size_t d)
{
    uint32_t *idx = t->indices + 3 * tri;
    idx[0] = (uint32_t)a, idx[1] = (uint32_t)bb, idx[2] = (uint32_t)c;
    idx[3] = (uint32_t)a, idx[4] = (uint32_t)c, idx[5] = (uint32_t)d;
}

/* The same, at the builder's next vertex and triangle (the layouts built in order). */
static inline size_t emit_vertex(tube_builder *b, dvec3 p, dvec3 n, const float rgb[3])
{
    size_t i = b->v++;
    store_vertex(b->t, i, p, n, rgb);
    return i;
}

static inline void emit_quad(tube_builder *b, size_t a, size_t bb, size_t c, size_t d)
{
    store_quad(b->t, b->tri, a, bb, c, d);
    b->tri += 2;
}

/* The rings of a cap of each kind: the end ring's and those of the dome
 * (a quarter turn from the rim to the apex in a quarter as many steps as
 * the ring has sides, from 2 to 8); 0 without caps. */
static inline int tg_cap_rings(tg_caps caps, int sides)
{
    int quarter = sides / 4 < 2 ? 2 : (sides / 4 > 8 ? 8 : sides / 4);
    return caps == TG_CAPS_ROUND ? quarter : (caps == TG_CAPS_FLAT ? 1 : 0);
}

/* tube_size.c: the mesh's size before it is built, with `caps` caps. */
int tg_make_rings(const tg_centreline *c, const tg_tube_options *o, tg_ring_list *rings);
int tg_count_rings(const tg_centreline *c, const tg_tube_options *o, tg_ring_list *counts);
mesh_size tg_mesh_size_for(const tg_ring_list *rings, const tg_tube_options *o, size_t caps);
void tg_too_many_vertices(const tg_ring_list *counts, size_t rows, const tg_tube_options *o, size_t caps, tg_error *err);

/* tube_cap_ends.c: the ends to close (0, or -1 out of memory), and their
 * release. */
int tg_cap_ends_find(const tg_centreline *c, tg_caps caps, cap_ends *out);
void tg_cap_ends_free(cap_ends *e);
/* tube_caps.c: every cap, after the whole wall (a chunk each). */
void tg_caps_build(tube_builder *b, const tg_ring_list *rings, const cap_ends *ends);

/* tube_joins.c: the junctions joined (tg_tube_options.junctions). An arm
 * of a junction is one of the tree's edges at it, walked outward over its
 * path's rings from `near` to `far` (ring-list indices, either way), its
 * port the ring where its wall stops (NONE: the arm ends inside, or is a
 * ball: a lone path about the centre, such as an SWC soma). */
typedef struct join_arm { size_t path, near, far; int far_is_tip, is_ball; size_t port, far_node; } join_arm;  /* far_node: the tree's, at far */
typedef struct join_site {
    size_t node;              /* the tree's node (3dgen/tree.h) */
    dvec3 centre;
    size_t first_arm, arm_count;
    int built, status;        /* its piece built (in mesh); the last tg_junction_build's TG_JUNCTION_* */
    int joined;               /* 1: its piece is in mesh, its arms' rings before the ports left out */
    tg_junction_mesh mesh;
    float *colours;           /* the piece's, 3 a vertex (tube_join_piece.c) */
} join_site;
typedef struct join_plan {
    int sides;
    double *cosines, *sines;  /* as the builder's */
    join_site *sites;
    size_t site_count;
    join_arm *arms;
    size_t arm_count, arm_room;
    size_t unjoined;          /* sites left as separate tubes */
} join_plan;
/* What the junctions' files share: a ring's larger radius, a distance,
 * and ring k along arm a from its near end, of the arm's count. */
#define JOIN_NONE ((size_t)-1)
static inline double join_ring_radius(const tg_ring *r)
{
    double u = sqrt(dv_dot(r->u, r->u)), v = sqrt(dv_dot(r->v, r->v));
    return u > v ? u : v;
}
static inline double join_distance(dvec3 a, dvec3 b) { dvec3 d = dv_sub(a, b); return sqrt(dv_dot(d, d)); }
static inline size_t join_arm_ring(const join_arm *a, size_t k) { return a->near <= a->far ? a->near + k : a->near - k; }
static inline size_t join_arm_length(const join_arm *a) { return (a->near <= a->far ? a->far - a->near : a->near - a->far) + 1; }
/* tube_join_sites.c: the sites of the tree's junctions and their arms
 * (sites and arms in plan); tube_join_piece.c: site s's piece with its
 * ports as placed (TG_JUNCTION_*). */
int tg_join_sites_find(const tg_centreline *c, const tg_tree *tree, const tg_ring_list *rings, join_plan *plan);
/* tube_join_merge.c: sites one ring apart made one (0, or -1 out of memory). */
int tg_join_sites_merge(join_plan *plan, size_t node_count);
int tg_join_piece_build(const tg_ring_list *rings, const join_plan *plan, join_site *s);
/* The sites of c's tree over its rings; owner[ring] (rings->count of them)
 * is 1 + the site that leaves the ring out of the walls, 0 for a ring the
 * walls keep. 0, or -1 out of memory. */
int tg_joins_find(const tg_centreline *c, const tg_ring_list *rings, int sides, const tg_executor *executor, join_plan *plan,
                  size_t *owner);
void tg_joins_free(join_plan *plan);

/* tube_runs.c: the walls' runs of rings (a path's rings between its ends
 * and the ports of joined junctions), as a ring list of its own over the
 * full list's rings (walls.rings is borrowed), with the path of each run
 * and the ends of each to cap. With junctions off every path is one run. */
typedef struct wall_runs {
    tg_ring_list walls;
    size_t *run_path;
    cap_ends caps;
    join_plan joins;
} wall_runs;
int tg_runs_make(const tg_centreline *c, const tg_tube_options *o, const tg_ring_list *rings, const cap_ends *ends,
                 wall_runs *out);
void tg_runs_free(wall_runs *w);
/* tube_size.c: the mesh's size from the runs, the junctions' pieces with it. */
mesh_size tg_runs_size(const wall_runs *w, const tg_tube_options *o);
/* The joined sites' pieces, after the caps: a chunk each. run_vertex[r]
 * is run r's first wall vertex (its rings' shared vertices in order). */
void tg_joins_build(tube_builder *b, const wall_runs *w, const size_t *run_vertex);

/* tube_wall.c: the wall of a path of m rings; 0, or -1 out of memory. */
int tg_wall_build(tube_builder *b, const tg_ring *rings, size_t m);
/* tube_marks.c: the reference marks of a path whose wall starts at vertex wall. */
void tg_marks_build(tube_builder *b, const tg_ring *rings, size_t m, size_t wall);

/* tube_chunks.c: the chunks of a path whose wall was built from vertex
 * v_start and triangle t_start on; one chunk of the given ranges. */
void tg_chunks_lay(tube_builder *b, const tg_ring *rings, size_t m, size_t v_start, size_t t_start);
tg_chunk *tg_chunk_add(tg_tube *t, size_t v0, size_t v1, size_t t0, size_t t1);
/* The way most of path p's wall segments wind (tg_chunk.winding), for its marks. */
int tg_path_winding(const tg_tube *t, size_t p);
/* tube_chunk_bounds.c: every chunk's sphere and skip errors, once all
 * vertices are stored (rings: the ring stats, or NULL). */
void tg_chunks_finish(tg_tube *t, const tg_executor *executor, const ring_stats *rings);
/* tube_repeats.c: tg_chunk.repeats. */
void tg_chunks_mark_repeats(tg_tube *t);

/* tube_box.c: the box of vertices [v0, v1) (v0 < v1), of two boxes, and
 * the mesh's (0, or -1 out of memory). */
tg_bounds tg_vertex_box(const tg_tube *t, size_t v0, size_t v1);
tg_bounds tg_box_union(tg_bounds a, tg_bounds b);
int tg_tube_box(tg_tube *t, const tg_executor *executor, const ring_stats *rings, size_t wall_vertices);

#endif
