/* 3dgen/model.h - centreline files and the hollow tube meshes built from them.
 *
 *   tg_centreline line;  tg_error err;
 *   if (tg_centreline_load("data/model2.txt", &line, &err) != 0) puts(err.message);
 *   tg_tube tube;  tg_tube_options opt = tg_tube_defaults(&line);
 *   tg_tube_build(&line, &opt, &tube, &err);
 *   tg_draw_mesh(&ctx, &tube.mesh);
 *
 * C standard library only; no globals. Links against: libc and libm only.
 */
#ifndef TG_MODEL_H
#define TG_MODEL_H

#include <stddef.h>
#include <stdint.h>

#include "3dgen/render.h"

/* Limits, enforced with a clear error rather than an out-of-memory crash. */
#define TG_MAX_LINE 8192              /* bytes in one line */
#define TG_MAX_FILE (512u << 20)      /* bytes in one file */
#define TG_MAX_ROWS 20000000u         /* rows in one file */
#define TG_MAX_COORD 1e7              /* |x|, |y|, |z|, radius */
#define TG_MAX_SIDES 3600
#define TG_MIN_SIDES 3
/* Mesh vertices: about 40 bytes each in the mesh and 88 in the renderer's
 * scratch, so this bounds a model at about 4 GB. */
#define TG_MAX_VERTICES 32000000u

typedef struct tg_error {
    char message[600];  /* "FILE:LINE:COLUMN: what was expected, what was found" */
} tg_error;

/* One slice of the tube (thesis Table 4.1 / 5.1). */
typedef struct tg_row {
    double x, y, z;
    double angle;         /* degrees; 0 when the file has no angle column */
    double major, minor;  /* radii; equal unless the file gives both */
    float r, g, b;
    int line;             /* where it came from, for messages */
} tg_row;

typedef struct tg_path { size_t first, count; } tg_path;  /* rows [first, first + count) */

typedef struct tg_centreline {
    tg_row *rows;
    size_t row_count;
    tg_path *paths;
    size_t path_count;
    int has_angle;   /* the thesis formats */
    int has_minor;   /* separate major and minor radii (Table 5.1) */
    int has_color;
} tg_centreline;

/* Parses text (size bytes, need not be NUL-terminated); `name` is used in
 * messages. 0 on success; -1 with err filled and *out empty otherwise. */
int tg_centreline_parse(const char *text, size_t size, const char *name, tg_centreline *out, tg_error *err);
int tg_centreline_load(const char *path, tg_centreline *out, tg_error *err);
/* The rows a valid file's text holds at most (its lines with content, less
 * its header lines; VMTK's repeated centres are dropped later), counted
 * without storing any: a file with errors may hold fewer, and its parse
 * fails. */
size_t tg_centreline_rows_in(const char *text, size_t size);
/* Called before any row is stored with the rows tg_centreline_rows_in
 * counts: non-zero (with err filled) refuses the file, which has then taken
 * no more memory than its text. It can refuse a job too big for its limits. */
typedef int (*tg_rows_check)(void *self, size_t rows, tg_error *err);

/* How a text centreline is read beyond its own lines (docs/formats.md). */
typedef struct tg_parse_options {
    /* A header column holding path ids: where its text changes from one
     * row to the next, a new path starts (as a blank line starts one).
     * Compared without case, quotes removed. NULL: none. */
    const char *path_column;
    /* Told each warning, "FILE:LINE:COLUMN: warning: ...": a VMTK or
     * ParaView export's repeated centres dropped (said once, with how many
     * and the first) and its paths split at jumps (one each). The library
     * prints nothing. NULL: not told. */
    void (*warn)(void *self, const char *message);
    void *warn_self;
    tg_rows_check check;  /* NULL: none */
    void *check_self;
} tg_parse_options;
/* tg_centreline_parse and _load with options (NULL: none); 0, or -1 with
 * err filled and *out empty. */
int tg_centreline_parse_with(const char *text, size_t size, const char *name, const tg_parse_options *opt, tg_centreline *out,
                             tg_error *err);
int tg_centreline_load_with(const char *path, const tg_parse_options *opt, tg_centreline *out, tg_error *err);
/* The same with only the check (opt.check = check, opt.check_self = self). */
int tg_centreline_load_checked(const char *path, tg_rows_check check, void *self, tg_centreline *out, tg_error *err);
/* The same for text already in memory (standard input), `name` in messages. */
int tg_centreline_parse_checked(const char *text, size_t size, const char *name, tg_rows_check check, void *self,
                                tg_centreline *out, tg_error *err);
void tg_centreline_free(tg_centreline *c);

typedef struct tg_bounds { tg_vec3 min, max; } tg_bounds;
tg_bounds tg_centreline_bounds(const tg_centreline *c);  /* of the row centres */
tg_bounds tg_path_bounds(const tg_centreline *c, const tg_path *p);  /* of one path's centres */
double tg_path_length(const tg_centreline *c, const tg_path *p);

/* ---- the tube mesh ---- */
typedef enum { TG_GEOMETRY_SEED, TG_GEOMETRY_AUTO } tg_geometry;
typedef enum { TG_NORMALS_SEED, TG_NORMALS_SMOOTH } tg_normals;
/* The tube's open ends (docs/usage.md, --caps): left open, as the thesis
 * draws them (the view from inside looks out of them); closed by a flat
 * disc in the end ring's plane; or by a rounded dome, half an ellipsoid on
 * the end ring as deep as the ring's smaller radius. Only ends that meet no
 * other row of the file are closed: an end at the centre of another row
 * (a junction of paths, or a loop closing on itself) stays open. */
typedef enum { TG_CAPS_OFF, TG_CAPS_FLAT, TG_CAPS_ROUND } tg_caps;

/* What a mesh will take, known before any of its memory is: from `rows`
 * rows, `rings` rings and the vertices and triangles; `bytes` is about all
 * the build holds at its peak (tg_tube_bytes). */
typedef struct tg_mesh_need { size_t rows, rings, vertices, triangles, bytes; } tg_mesh_need;
size_t tg_tube_bytes(size_t rows, size_t rings, size_t vertices, size_t triangles);

typedef struct tg_tube_options {
    tg_geometry geometry;
    tg_normals normals;
    int sides;             /* ring vertices; the thesis uses 360 (1 degree); default tg_tube_auto_sides */
    int ring_colors;       /* 1: each ring its own row's colour; 0: a segment its first row's (thesis) */
    int marks;             /* the thesis's white reference patches (section 5.3.3) */
    double sharp_bend;     /* auto geometry: bends sharper than this (degrees) get a rounded corner */
    /* Auto geometry: 1 thins the rows to rings about a fifth of a radius apart
     * and drops those whose rings would cross their neighbours'
     * (src/model/resample.c); 0 makes a ring of every row as given. The
     * seed geometry's rings are always the rows. */
    int resample;
    tg_caps caps;          /* the open ends closed or not (TG_CAPS_OFF) */
    /* Auto geometry with shared ring vertices: 1 joins the paths of a tree
     * where they meet (3dgen/tree.h), each junction one piece of wall
     * (src/model/tube_joins.c): the walls stop short of it and the piece
     * closes the gap, a soma's ball wrapped in it; 0 builds each path's
     * tube on its own, overlapping at the junctions. */
    int junctions;
    tg_executor executor;  /* threads for building rings (none by default); the mesh is the same */
    tg_allocator allocator;/* of the mesh's arrays (the C library's by default); the mesh is the same */
    /* Called with the mesh's size before any of its memory is taken (NULL:
     * none): non-zero, with err filled, refuses the build, as a caller's
     * memory limit does. */
    int (*check)(void *self, const tg_mesh_need *need, tg_error *err);
    void *check_self;
} tg_tube_options;

/* Defaults: seed geometry for files with an angle column, auto otherwise
 * (resampled); smooth outward normals; tg_tube_auto_sides sides (360 but
 * for a large resampled tree); ring colours; marks on; open ends;
 * junctions joined; one thread; malloc. */
tg_tube_options tg_tube_defaults(const tg_centreline *c);

/* The default side count for c built with options o: with the auto
 * geometry resampled (the build choosing the rings), the largest of 360,
 * 240, 180, 120, 96, 72, 48 and 32 for which the wall's rings x sides is at
 * most TG_AUTO_SIDES_VERTICES (32 when none is); 360, the thesis's, where
 * the rings are the rows as given (the seed geometry, resample 0). It
 * counts the rings without making them (a pass over the rows). Call it
 * again after changing o's geometry, resample or sharp_bend; a side count
 * the caller chooses needs none of it. */
#define TG_AUTO_SIDES_VERTICES (1u << 19)
int tg_tube_auto_sides(const tg_centreline *c, const tg_tube_options *o);

/* A run of consecutive segments with its bounding sphere, so that a view
 * can skip the parts of the tube it cannot see (frustum culling). */
#define TG_CHUNK_SKIP_LEVELS 3  /* ring steps 2, 4, 8 within TG_CHUNK_SEGMENTS */
typedef struct tg_chunk {
    size_t first_vertex, vertex_count, first_triangle, triangle_count;
    tg_vec3 centre;
    float radius;
    /* Level of detail: where the chunk's rings share vertices (smooth
     * normals, ring colours), it is `segments` segments between rings of
     * `sides` vertices from first_vertex on, all vertices of a ring have the
     * ring's colour, and its ring radius is at most tube_radius; lod_ok is 0
     * elsewhere (and for the marks). */
    int lod_ok;
    int segments;
    int first_of_path, last_of_path;
    float tube_radius;
    float ring_spacing;      /* the largest distance between its consecutive ring centres */
    /* Where lod_ok: the largest distance between neighbouring vertices of a
     * ring (sides k and k + 1, and the last and the first), and the largest
     * length of the difference of their normals, so that what changes
     * smoothly around a ring can be bounded between samples (far_arcs.c:
     * the far side at full detail). */
    float side_step, side_turn;
    tg_vec3 axis;            /* unit vector from its first ring centre to its last (0 if they meet) */
    /* +1 if its wall is seen counter-clockwise from outside the tube, -1
     * clockwise, and each ring lies wholly beyond the plane of the one
     * before (no fold between them); 0 if that was not shown. From outside
     * such a wall, its inner face shows only through the tube's open ends
     * (src/scene/inner_wall.c). */
    int outward;
    /* +1 if its wall winds counter-clockwise seen from outside the tube
     * where it does not fold, -1 clockwise: the side GL calls front is
     * then the outer one (+1) or the inner one (-1). Always +1 for the auto
     * geometry, whose rings turn with the path; for the seed geometry +1
     * where the rows run the way their rings' planes face (the angle
     * column's), as in every sample model, and -1 where they run against
     * it. Of its segments' ways the more common (+1 if as many); a cap's
     * chunk has its wall's, and a marks' chunk holds the marks of paths
     * that wind one way. The facing stage reads it. */
    int winding;
    /* For skipping rings (lod_detail.c), with ring step 2, 4 and 8 (level k for
     * step 2^(k+1)), where lod_ok: how far the skipped rings stray from the
     * strips drawn instead, at most (sampled around each ring, each skipped
     * vertex against the point between the kept ones): in position (units
     * of length), in normal (the length of the difference of unit
     * normals, about the angle) and in colour (0..1, any channel). */
    float skip_offset[TG_CHUNK_SKIP_LEVELS], skip_turn[TG_CHUNK_SKIP_LEVELS], skip_colour[TG_CHUNK_SKIP_LEVELS];
    /* 1 if an earlier wall chunk has exactly the same triangles: the same
     * vertex positions, bit for bit, joined by the same indices (a path
     * going back and forth over itself). It has the same sphere and so is
     * drawn after that one, and with the depth test on and depth writes
     * every fragment of it fails (GL_LESS at equal depth): lod.c leaves it
     * out, so that such a path costs per distinct chunk, not per row. */
    int repeats;
    /* Caps (tg_tube_options.caps): cap is 1 for a chunk closing its path's
     * first ring, 2 for one closing its last, 0 elsewhere. A cap's vertices
     * are cap_rings rings of `sides` vertices, the first where the end ring
     * is, then its apex; its triangles are the strips between those rings,
     * then the fan to the apex (src/model/tube_caps.c). cap_wall is the wall
     * chunk holding the end ring, whose side step the level of detail draws
     * the cap with. On a wall chunk, capped has bit 0 set when its path's
     * first ring (in the chunk) is closed, bit 1 when its last is. */
    int cap, cap_rings, capped;
    size_t cap_wall;
    /* A junction's piece (tg_tube_options.junctions): 1 + the tree node it
     * joins the walls at (3dgen/tree.h); 0 for every other chunk. */
    size_t junction;
    /* On a wall chunk: bit 0 set when its run's first ring is a junction's
     * port (joined to a piece, which is drawn whole), bit 1 its last. The
     * level of detail draws such a ring with every side, so that no crack
     * opens between a coarser ring and the piece. */
    int joined;
} tg_chunk;

#define TG_CHUNK_SEGMENTS 8

typedef struct tg_tube {
    tg_mesh mesh;            /* a view of the arrays below, ready for tg_draw_mesh */
    float *positions, *normals, *colors;
    uint32_t *indices;
    size_t vertex_count, triangle_count;
    size_t wall_triangles;   /* triangles [0, wall_triangles) are the wall; then the caps, the junctions, the marks */
    size_t cap_triangles;    /* the caps are triangles [wall_triangles, wall_triangles + cap_triangles) */
    size_t join_triangles;   /* the junctions' pieces: the join_triangles after the caps */
    size_t junctions, unjoined;  /* junctions joined by a piece, and those left as separate tubes */
    tg_bounds bounds;        /* of the vertices */
    tg_chunk *chunks;        /* in drawing order: the wall's, one a cap, then the marks' (two if paths wind both ways) */
    size_t chunk_count;
    /* The wall in runs: a path's rings from an end or a junction's port to
     * the next (one run a path without junctions). Run r's wall is
     * triangles [path_triangles[r], path_triangles[r+1]), of run_path[r]'s
     * path (0-based), its rings ring_rows[run_ring[r]] on. */
    size_t *path_triangles;
    size_t path_count;       /* runs */
    size_t *run_path, *run_ring;
    size_t ring_count;       /* rings the wall was built from (resampling may make fewer than rows) */
    size_t *ring_rows;       /* ring i's row of the file, 0-based in the whole file; the runs' rings in order */
    int sides;               /* each segment is sides quads, 2 triangles each */
    /* For the level of detail (src/scene/lod_mesh.c): with shared ring vertices,
     * every coarse_step[k]-th wall vertex's position and normal, side by
     * side (vertex v, a multiple of the step, at v / step), so that a chunk
     * drawn with that side step reads them in order, not one cache line
     * apart each. NULL when not built. */
    int coarse_step[2];
    float *coarse_positions[2], *coarse_normals[2];
    tg_allocator allocator;  /* the options', which gave the arrays above; tg_tube_free releases them through it */
} tg_tube;

int tg_tube_build(const tg_centreline *c, const tg_tube_options *opt, tg_tube *out, tg_error *err);
void tg_tube_free(tg_tube *t);
/* Triangles (and vertices) a build would make, without building it. */
size_t tg_tube_triangle_count(const tg_centreline *c, const tg_tube_options *opt);

/* The sample human digestive system as centreline text (src/model/digestive.c):
 * three_d 0 gives data/digestive.txt, 1 gives data/digestive-3d.txt. malloc'd. */
char *tg_digestive_model(int three_d, size_t *size);

#endif
