/* The data that flows between the pipeline stages, in pipeline order, and
 * the reference stages' functions. Internal to src/render/; the public API
 * is include/3dgen/render.h.
 *
 *   context.c     the state, its defaults, memory and tasks       -> tg_context
 *   vertex.c      object -> eye -> clip space, lighting (light.c) -> tg_clip_vertex
 *   assemble.c    triangles, polygon fans, lines                  -> primitives
 *   clip.c        homogeneous clipping (near, far, guard band)    -> tg_clip_vertex polygon
 *   viewport.c    perspective divide, viewport, image rows        -> tg_window_vertex
 *   setup.c       fixed-point snap, facing, culling, edge functions -> tg_triangle
 *   raster.c      top-left rule coverage of pixel centres         -> fragments
 *   fragment.c    interpolation, depth test, colour write         -> tg_framebuffer
 *   line.c        lines (wireframe stage, layout window)
 *   framebuffer.c the buffers and the frame's clear
 *
 * These make the reference path: with ctx->pipeline ==
 * TG_PIPELINE_REFERENCE a mesh draw takes each triangle through vertex.c,
 * clip.c, viewport.c, setup.c, raster.c and fragment.c on its own
 * (assemble.c, tg_draw_part_reference). The files of fast/ are the fast
 * path's twins of these stages (the vertex cache, batches drawn in
 * phases and stripes, occlusion culling, wide lanes), held to the same
 * bits by tests/test_pipeline.c. The fast ones call these, never the
 * reverse (make check-layers): the mesh draws' entry points, which choose
 * the path, are fast/draw.c's.
 */
#ifndef TG_PIPELINE_H
#define TG_PIPELINE_H

#include <math.h>
#include <stdint.h>

#include "3dgen/render.h"
#include "state.h"

/* Rows and columns of an occlusion tile (fast/occlusion.c). The batched
 * path's stripes are whole tiles (two: fast/batch.h, STRIPE_ROWS), so
 * that a tile's rows are drawn by one task. */
#define TG_TILE 16

#define TG_DEPTH_FRACTION 20

/* Sub-pixel precision of snapped window coordinates (issue: at least 8 bits). */
#define TG_SUBPIXEL_BITS 8
#define TG_SUBPIXEL_ONE (1 << TG_SUBPIXEL_BITS)

/* A vertex after the vertex stage: clip coordinates and the lit colours of
 * both faces. Kept as one float array so clipping interpolates every
 * attribute with a single loop. */
enum { TG_CLIP_X, TG_CLIP_Y, TG_CLIP_Z, TG_CLIP_W, TG_FRONT_R = 4, TG_BACK_R = 8, TG_VARYINGS = 12 };
typedef struct tg_clip_vertex { float v[TG_VARYINGS]; } tg_clip_vertex;

#define TG_CLIP_PLANES 6

/* The clip planes of a draw: keep a*x + b*y + c*z + e*w >= 0. */
typedef struct { float a, b, c, e; } tg_plane;
typedef struct tg_clip_planes { tg_plane p[TG_CLIP_PLANES]; } tg_clip_planes;

/* Matrices the vertex stage needs, computed once per draw call. */
typedef struct tg_transform {
    tg_mat4 modelview, mvp, normal;
} tg_transform;

/* A polygon grows by at most one vertex per clip plane. */
#define TG_MAX_POLY_IN 8
#define TG_MAX_POLY (TG_MAX_POLY_IN + TG_CLIP_PLANES)

/* After the perspective divide and viewport, in IMAGE coordinates:
 * x to the right, y DOWN from the top edge (y_image = height - y_window),
 * z the window depth in [0, 1]. */
typedef struct tg_window_vertex {
    double x, y, z, inv_w;
    const float *front, *back;  /* into the clip vertex it came from */
} tg_window_vertex;

/* A triangle ready to rasterise: snapped vertices, counter-clockwise on the
 * image (positive area with y down), edge function coefficients. The
 * fields the rows and spans of most triangles read come first, together:
 * a batch's triangles can outgrow the core's cache between set-up and the
 * stripes. */
typedef struct tg_triangle {
    int64_t x[3], y[3];        /* snapped, in 1/TG_SUBPIXEL_ONE pixels */
    int64_t bias[3];           /* 0 on a top or left edge, -1 elsewhere (fill rule) */
    int min_x, min_row, max_x, max_row;  /* pixel bounding box, inclusive, clamped */
    /* Depth is linear in window space: z = z_0 + E_1 dz_1 + E_2 dz_2. A
     * span takes it at its first pixel, in fixed point TG_DEPTH_FRACTION
     * bits below the 24-bit buffer's unit, and adds depth_dx per pixel:
     * exact integers, so a pixel's depth is the same stepped or computed.
     * Most triangles: depth as an integer plane instead, its value at the
     * bounding box's first pixel (min_x, min_row) plus depth_dx per pixel
     * right and depth_dy per row down, rounded once here. (Not for slivers,
     * whose depth can change by more than the whole range from one pixel to
     * the next: they take it per span with dz below.) */
    int depth_plane;
    /* Colours linear in screen space (when 1/w is nearly the same over
     * the triangle, perspective correction changes no level): an integer
     * plane like depth's, per channel, in units of 1/65536 of a level. */
    int affine;
    int64_t depth_dx, depth_origin, depth_dy;
    int64_t color_origin[4], color_dx[4], color_dy[4];
    int flat;                  /* use color[0] everywhere */
    int front;                 /* front-facing */
    int64_t area2;             /* twice the area, > 0 */
    double z[3], inv_w[3];
    double dz[3];
    float color[3][4];         /* colour of the visible face at each vertex */
} tg_triangle;

/* v clamped to [-limit, limit], NaN to -limit: keeps fixed-point values
 * and their products inside int64_t. */
static inline double tg_clamp_abs(double v, double limit)
{
    if (!(v > -limit)) return -limit;
    return v > limit ? limit : v;
}

/* floor(v) for |v| < 2^62, without a library call. */
static inline int64_t tg_floor_to_int64(double v)
{
    int64_t i = (int64_t)v;
    return (double)i > v ? i - 1 : i;
}

/* Edge function i (raster.c) at the point (px, py), in sub-pixel units. */
static inline int64_t tg_edge_at(const tg_triangle *t, int i, int64_t px, int64_t py)
{
    int j = (i + 1) % 3, k = (i + 2) % 3;
    return (t->x[k] - t->x[j]) * (py - t->y[j]) - (t->y[k] - t->y[j]) * (px - t->x[j]);
}

/* A hint that the memory at p will be read soon: no effect on any result. */
#if defined(__GNUC__) || defined(__clang__)
#define TG_PREFETCH(p) __builtin_prefetch(p)
#else
#define TG_PREFETCH(p) ((void)(p))
#endif

/* Floor division for a positive divisor (C's / truncates towards zero). */
static inline int64_t tg_floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/* vertex.c: the position, the colours, or both. */
tg_transform tg_transform_for(const tg_context *ctx);
void tg_vertex_position(const tg_transform *xf, tg_vec3 position, tg_clip_vertex *out);
/* The vertex stage's positions a run of TG_VERTEX_RUN vertices at a time,
 * one array per coordinate, in loops of a fixed length that compilers
 * vectorise: the same numbers as one vertex at a time. */
#define TG_VERTEX_RUN 128
typedef struct tg_clip_run { float x[TG_VERTEX_RUN], y[TG_VERTEX_RUN], z[TG_VERTEX_RUN], w[TG_VERTEX_RUN]; } tg_clip_run;
void tg_vertex_positions(const tg_transform *xf, const float positions[3 * TG_VERTEX_RUN], tg_clip_run *out);
/* faces: which of the colours to compute (the other is left as it was,
 * except that without two-sided lighting both are always the same). */
enum { TG_FACE_FRONT = 1, TG_FACE_BACK = 2 };
void tg_vertex_colors(const tg_context *ctx, const tg_transform *xf, tg_vec3 position, tg_vec3 normal,
                      tg_color color, int faces, tg_clip_vertex *out);
void tg_vertex_stage(const tg_context *ctx, const tg_transform *xf, tg_vec3 position,
                     tg_vec3 normal, tg_color color, tg_clip_vertex *out);
/* light.c: the GL 1.x lighting equation for one face of one vertex; with
 * terms non-NULL it also reports each term (3dgen explain). */
typedef struct tg_light_terms {
    tg_color base;                     /* emission + material ambient x model ambient */
    int lights;
    struct { int index; float attenuation, spot, n_dot_l, n_dot_h; tg_color ambient, diffuse, specular; } light[TG_MAX_LIGHTS];
    tg_color result;                   /* clamped */
} tg_light_terms;
tg_color tg_light_vertex(const tg_lighting *lighting, int back_face, tg_vec3 eye_position,
                         tg_vec3 eye_normal, tg_color vertex_color);
tg_color tg_light_vertex_terms(const tg_lighting *lighting, int back_face, tg_vec3 eye_position,
                               tg_vec3 eye_normal, tg_color vertex_color, tg_light_terms *terms);
/* The same for TG_LIGHT_RUN vertices at once (one face each, the normals
 * already turned to it), to the same bits, when tg_light_runs_apply says
 * so for the face's material and the lights. In: eye positions, normals
 * and vertex colours; out: the lit colours (r, g, b, a). */
#define TG_LIGHT_RUN 16
typedef struct tg_light_lanes {
    float px[TG_LIGHT_RUN], py[TG_LIGHT_RUN], pz[TG_LIGHT_RUN];
    float nx[TG_LIGHT_RUN], ny[TG_LIGHT_RUN], nz[TG_LIGHT_RUN];
    float r[TG_LIGHT_RUN], g[TG_LIGHT_RUN], b[TG_LIGHT_RUN], a[TG_LIGHT_RUN];
} tg_light_lanes;
int tg_light_runs_apply(const tg_lighting *lighting, int face);
void tg_light_run(const tg_lighting *lighting, int back_face, const tg_light_lanes *in, tg_light_lanes *out);
/* assemble.c */
/* Clips, sets up and hands each resulting triangle to emit (NULL: rasterise now). */
typedef void (*tg_emit_fn)(void *sink, const tg_triangle *t);
void tg_draw_clip_polygon(tg_context *ctx, const tg_clip_planes *planes, const tg_clip_vertex *v, int n, int provoking);
void tg_clip_and_emit(tg_context *ctx, const tg_clip_planes *planes, const tg_clip_vertex *v, int n, int provoking,
                      tg_emit_fn emit, void *sink);
int tg_is_finite_vertex(const tg_clip_vertex *v);
/* Runs a draw's fill now and takes the triangles it did not write off the
 * frame's count; returns those it wrote. */
size_t tg_fill_now(tg_context *ctx, const tg_fill *fill, size_t triangle_count);
/* What a mesh draw knows of a grid (tg_draw_grid_part): sides 0 if it is
 * not one; `batched`: the batch may draw it without reading its indices;
 * `inside`: tg_draw_grid_part_bounded's; `arc`: its quads left out. */
typedef struct tg_grid_shape { size_t sides; int batched, inside; tg_quad_arc arc; } tg_grid_shape;
/* Is triangle t of a grid of rings of n vertices from first_triangle in a
 * quad of the arc left out? */
static inline int tg_grid_left_out(tg_quad_arc arc, size_t n, size_t first_triangle, size_t t)
{
    size_t k = (t - first_triangle) / 2 % n;
    return (k + n - arc.first % n) % n < arc.count;
}
/* The triangles a draw submits (counted in ctx->stats): all of them but
 * the quads a grid leaves out. */
static inline size_t tg_part_submitted(size_t triangle_count, size_t vertex_count, tg_grid_shape g)
{
    return triangle_count - (g.sides ? 2 * g.arc.count * (vertex_count / g.sides - 1) : 0);
}
/* A mesh draw on the reference path, its ranges checked (the mesh draws'
 * entry points, fast/draw.c, choose the path). */
int tg_draw_part_reference(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                           size_t first_triangle, size_t triangle_count, const tg_fill *fill, tg_grid_shape g);
/* clip.c: the planes, once per draw; a vertex's outcode (bit i: outside
 * plane i); the clipped polygon's vertex count (0 if nothing is left). */
void tg_clip_planes_for(const tg_context *ctx, tg_clip_planes *out);
unsigned tg_outcode(const tg_clip_planes *planes, const tg_clip_vertex *v);
void tg_outcodes(const tg_clip_planes *planes, const tg_clip_run *run, unsigned codes[TG_VERTEX_RUN]);
int tg_clip_polygon(const tg_clip_planes *planes, const tg_clip_vertex *in, int n, tg_clip_vertex *out);
int tg_clip_line(const tg_clip_planes *planes, tg_clip_vertex *a, tg_clip_vertex *b);
/* viewport.c */
tg_window_vertex tg_to_window(const tg_context *ctx, const tg_clip_vertex *v);
/* tg_snap of tg_to_window's x and y for a run of points (meaningful where
 * the outcode is 0). */
void tg_window_snapped(const tg_context *ctx, const tg_clip_run *run, int32_t sx[TG_VERTEX_RUN], int32_t sy[TG_VERTEX_RUN],
                       double z[TG_VERTEX_RUN], double inv_w[TG_VERTEX_RUN]);
/* The same for a run whose every point is inside the clip planes (w > 0,
 * x and y within the guard band) when tg_window_within_snap_limit holds:
 * the clamp could change nothing, and is left out. */
int tg_window_within_snap_limit(const tg_context *ctx);
void tg_window_snapped_inside(const tg_context *ctx, const tg_clip_run *run, int32_t sx[TG_VERTEX_RUN],
                              int32_t sy[TG_VERTEX_RUN], double z[TG_VERTEX_RUN], double inv_w[TG_VERTEX_RUN]);
/* framebuffer.c: rows [r0, r1) of a pending tg_clear done (a raster
 * stripe's task, just before it draws them), and the clear marked done
 * once every stripe's task has run. */
void tg_clear_pending_rows(const tg_context *ctx, int r0, int r1);
void tg_clear_pending_done(tg_context *ctx);

/* fast/vertex_wide.c: tg_vertex_positions and then tg_window_snapped_inside
 * for the n <= TG_VERTEX_RUN points at `positions`, a run inside the clip
 * volume; the outputs past them are those of the first point. Four
 * vertices at a time, to the same bits, where ctx->wide_vertex is set (and
 * tg_wide_vertex_available); else the scalar code. The wide lanes are
 * built with AVX2 on x86-64 with GCC or Clang (TG_WIDE_LANES), and
 * context.c's tg_wide_vertex_available says whether this processor runs
 * them (the default of ctx->wide_vertex). */
#if (defined(__x86_64__) || defined(_M_X64)) && (defined(__GNUC__) || defined(__clang__)) && !defined(TG_NO_WIDE)
#define TG_WIDE_LANES 1
#else
#define TG_WIDE_LANES 0
#endif
int tg_wide_vertex_available(void);
void tg_vertex_window_inside(const tg_context *ctx, const tg_transform *xf, const float *positions, size_t n,
                             int32_t sx[TG_VERTEX_RUN], int32_t sy[TG_VERTEX_RUN], double z[TG_VERTEX_RUN],
                             double inv_w[TG_VERTEX_RUN]);
/* setup.c, in two phases so that a triangle covering no pixel costs no
 * lighting: geometry (snapped vertices: area, facing, culling, fill-rule
 * biases, bounding box; 0 if nothing can be covered), then attributes.
 * order[] says which input vertex became triangle vertex i. */
int tg_setup_geometry(const tg_context *ctx, tg_cull_mode cull, const int64_t x[3], const int64_t y[3], tg_triangle *t,
                      int order[3], int *front);
void tg_setup_attributes(const tg_context *ctx, tg_triangle *t, const int order[3], int front, const double z[3],
                         const double inv_w[3], const float *colors[][2], const float *const provoking[2]);
/* Both phases for a clipped triangle; 1 if it is visible and *t is ready. */
int tg_setup_triangle(const tg_context *ctx, const tg_window_vertex *a, const tg_window_vertex *b,
                      const tg_window_vertex *c, const tg_clip_vertex *provoking, tg_triangle *t);
/* Snapped coordinates stay within +-2^24 sub-pixels (2^16 pixels): edge
 * function products then fit in 50 bits, far inside int64_t. The guard band
 * and TG_MAX_SIZE keep real coordinates well inside this clamp. */
#define TG_SNAP_LIMIT ((double)(1 << 24))
static inline int64_t tg_snap(double coordinate)
{
    double s = coordinate * TG_SUBPIXEL_ONE + 0.5;
    if (!(s > -TG_SNAP_LIMIT)) s = -TG_SNAP_LIMIT;  /* also catches NaN */
    if (s > TG_SNAP_LIMIT) s = TG_SNAP_LIMIT;
    int64_t t = (int64_t)s;                          /* towards zero... */
    return (double)t > s ? t - 1 : t;                /* ...so this is floor(s), without a call */
}
/* n / d as C divides (truncating) for |n| < 2^24 and 1 <= d <= 8 (the
 * colour steps of fragment.c's runs), by a multiply: with m = ceil(2^32 / d),
 * n m / 2^32 exceeds n / d by less than n / 2^32, under the 1/d that
 * separates n / d from the next whole number when n < 2^32 / d. */
static inline int32_t tg_divide_small(int32_t n, int d)
{
    static const uint64_t m[9] = {0,          4294967296u, 2147483648u, 1431655766u, 1073741824u,
                                  858993460u, 715827883u,  613566757u,  536870912u};
    uint64_t q = ((uint64_t)(n < 0 ? -n : n) * m[d]) >> 32;
    return n < 0 ? -(int32_t)q : (int32_t)q;
}

/* Does [lo, hi] (sub-pixel units, inside the snap limit) hold a pixel
 * centre, i + 1/2 for an integer i? Asked of every triangle's box, so in
 * shifts of numbers made positive instead of floor divisions: the first
 * centre at or after lo is not after the last at or before hi. */
static inline int tg_holds_centre(int64_t lo, int64_t hi)
{
    const int64_t positive = (int64_t)4 << 24, half = TG_SUBPIXEL_ONE / 2;  /* beyond 2^24, a multiple of ONE */
    return (lo - half + TG_SUBPIXEL_ONE - 1 + positive) >> TG_SUBPIXEL_BITS <= (hi - half + positive) >> TG_SUBPIXEL_BITS;
}

/* Does a triangle's box (snapped vertices) hold a pixel centre in x and in y? */
static inline int tg_box_holds_centre(const int64_t x[3], const int64_t y[3])
{
    int64_t x_lo = x[0], x_hi = x[0], y_lo = y[0], y_hi = y[0];
    for (int i = 1; i < 3; i++) {
        x_lo = x[i] < x_lo ? x[i] : x_lo, x_hi = x[i] > x_hi ? x[i] : x_hi;
        y_lo = y[i] < y_lo ? y[i] : y_lo, y_hi = y[i] > y_hi ? y[i] : y_hi;
    }
    return tg_holds_centre(x_lo, x_hi) && tg_holds_centre(y_lo, y_hi);
}

/* raster.c; _rows draws only rows [first_row, last_row] (a stripe of a
 * batch: each stripe is one task's). */
void tg_rasterise_triangle(tg_context *ctx, const tg_triangle *t);
/* Returns the number of fragments (covered pixels). */
size_t tg_rasterise_rows(const tg_context *ctx, const tg_triangle *t, int first_row, int last_row);
/* fragment.c: e[i] are the edge functions at the pixel centre (unbiased). */
/* The covered pixels [x0, x1] of one row, e the edge functions at x0. */
void tg_triangle_span(const tg_context *ctx, const tg_triangle *t, int row, int x0, int x1, int64_t e0, int64_t e1,
                      int64_t e2, const int64_t step[3]);
/* The common case in fewer steps: a triangle whose depth and colours are
 * both integer planes, drawn while nobody watches single fragments. The
 * walk holds the planes' values at (min_x, row), stepped a row at a time;
 * tg_plane_walk_start returns 0 (use tg_triangle_span) when it does not
 * apply. The same numbers as tg_triangle_span, pixel for pixel. */
typedef struct tg_plane_walk { int64_t z, c[4]; } tg_plane_walk;
int tg_plane_walk_start(const tg_context *ctx, const tg_triangle *t, int first_row, tg_plane_walk *w);
void tg_plane_span(const tg_context *ctx, const tg_triangle *t, const tg_plane_walk *w, int row, int x0, int x1);
static inline void tg_plane_walk_down(const tg_triangle *t, tg_plane_walk *w)
{
    w->z += t->depth_dy;
    for (int k = 0; k < 4; k++) w->c[k] += t->color_dy[k];
}
/* One fragment of the span [x0, x1] of its row (its colour depends on where
 * it lies in the span); e: the edge functions at x, step: per pixel right. */
void tg_triangle_fragment(const tg_context *ctx, const tg_triangle *t, int x, int row, const int64_t e[3], int x0, int x1,
                          const int64_t step[3]);
void tg_fragment(const tg_context *ctx, int x, int row, double z, const float rgba[4]);
/* line.c */
void tg_rasterise_line(tg_context *ctx, const tg_window_vertex *a, const tg_window_vertex *b);

#endif
