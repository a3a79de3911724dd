/* 3dgen/render.h - a fixed-function software renderer with OpenGL 1.x semantics.
 *
 * Usage:
 *     tg_framebuffer fb;  tg_framebuffer_init(&fb, 500, 500);
 *     tg_context ctx;     tg_context_init(&ctx, &fb);
 *     ctx.projection = tg_perspective(90, 1, 0.1, 200);
 *     ctx.modelview  = tg_look_at(eye, aim, up);
 *     tg_framebuffer_clear(&fb, black);
 *     tg_draw_mesh(&ctx, &mesh);
 *     ... fb.color holds the image: RGBA8, row 0 at the top ...
 *     tg_context_free(&ctx);  tg_framebuffer_free(&fb);
 *
 * All state is in these structs; the library has no globals. A context
 * holds the state a caller sets, GL's; the library's own (its caches and
 * batches, the deferred clear) is behind ctx.internal, opaque. Depends on
 * the C standard library alone (links against libc and libm, for sqrt).
 * The pipeline, stage by stage, is in src/render/ (see src/render/README.md
 * and docs/pipeline.md).
 *
 * What a release promises (the version is in 3dgen/version.h):
 *   - Within one MAJOR.MINOR, a given mesh drawn with a given context state
 *     gives the same pixels (fb.color) and depths (fb.depth), bit for bit,
 *     with every C11 compiler, optimisation level, CPU and thread count,
 *     when the library is built as its Makefile builds it (-std=c11
 *     -ffp-contract=off, never -ffast-math: docs/determinism.md). So
 *     do the meshes of 3dgen/model.h and the views of 3dgen/scene.h.
 *     Compare decoded pixels, not PNG files: their compressed bytes are
 *     zlib's and may differ between zlib versions.
 *   - A PATCH release never changes a pixel or a depth.
 *   - A MINOR release changes images only where CHANGELOG.md says which.
 *   - A PATCH release keeps the API and the ABI. Before 1.0 a MINOR release
 *     may change structs such as tg_context, so a program is rebuilt
 *     against each MINOR release, also one linked to lib3dgen.so.0.
 */
#ifndef TG_RENDER_H
#define TG_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "3dgen/maths.h"
#include "3dgen/version.h"

/* Largest framebuffer side. Keeps every snapped coordinate, guard band
 * included, inside the fixed-point range of the rasteriser (src/render/setup.c). */
#define TG_MAX_SIZE 16384
#define TG_MAX_LIGHTS 8
#define TG_DEPTH_BITS 24
#define TG_DEPTH_MAX ((1u << TG_DEPTH_BITS) - 1u)

typedef struct { float r, g, b, a; } tg_color;

/* A colour component in [0, 1] to 8 bits: round(c * 255) (GL 1.5 spec 2.14.9),
 * clamped; NaN gives 0. */
static inline uint8_t tg_unit_to_byte(float c)
{
    float v = c * 255.0f + 0.5f;
    if (!(v >= 0.0f)) return 0;
    if (v >= 255.0f) return 255;
    return (uint8_t)v;  /* truncating a non-negative value is floor */
}

/* ---- memory (src/render/context.c) ---- */
/* Where the big arrays come from (the mesh, the framebuffer, the context's
 * scratch), supplied by the caller like the executor: alloc(self, size) as
 * malloc, release(self, p) as free (p may be NULL). NULL alloc: the C
 * library's malloc and free. It decides only where memory lies, never what
 * is drawn; 3dgen's programs pass one that asks the system for large pages
 * (3dgen/pages.h). A block is released through the allocator that gave it. */
typedef struct tg_allocator {
    void *(*alloc)(void *self, size_t size);
    void (*release)(void *self, void *p);
    void *self;
} tg_allocator;
void *tg_alloc(const tg_allocator *a, size_t size);
/* A block of zero bytes: calloc for the C library's allocator, which hands
 * a large block over as fresh pages without writing them, so that the
 * pages never used cost neither time nor memory; else alloc and memset. */
void *tg_alloc_zeroed(const tg_allocator *a, size_t size);
void tg_release(const tg_allocator *a, void *p);

/* ---- framebuffer (src/render/framebuffer.c) ---- */
typedef struct tg_framebuffer {
    int width, height;
    uint8_t *color;      /* RGBA8, width * height * 4; row 0 is the TOP row of the image */
    uint32_t *depth;     /* 24-bit window depth, 0 = near plane, TG_DEPTH_MAX = far */
    uint32_t *overdraw;  /* fragments received per pixel; NULL unless tg_framebuffer_count_overdraw */
    tg_allocator allocator;  /* of color and depth (tg_framebuffer_init_with) */
} tg_framebuffer;

int tg_framebuffer_init(tg_framebuffer *fb, int width, int height);   /* 0, or -1 (size or memory) */
int tg_framebuffer_init_with(tg_framebuffer *fb, int width, int height, tg_allocator allocator);
int tg_framebuffer_resize(tg_framebuffer *fb, int width, int height); /* contents undefined after */
int tg_framebuffer_count_overdraw(tg_framebuffer *fb);                /* allocate and zero the counter */
void tg_framebuffer_free(tg_framebuffer *fb);
/* Colour to `clear`, depth to TG_DEPTH_MAX (glClearDepth(1)), overdraw to 0. */
void tg_framebuffer_clear(tg_framebuffer *fb, tg_color clear);
/* Pixel (x, row) counted from the top-left corner of the image. */
static inline const uint8_t *tg_framebuffer_pixel(const tg_framebuffer *fb, int x, int row)
{
    return fb->color + ((size_t)row * (size_t)fb->width + (size_t)x) * 4u;
}

/* ---- lighting state (GL 1.5 spec, section 2.14) ---- */
typedef struct tg_light {
    int enabled;
    tg_color ambient, diffuse, specular;
    tg_vec4 position;        /* EYE space, as GL stores it; w = 0 is a directional light */
    tg_vec3 spot_direction;  /* eye space */
    float spot_exponent, spot_cutoff;  /* cutoff 180 = no spot */
    float constant_attenuation, linear_attenuation, quadratic_attenuation;
} tg_light;

typedef struct tg_material {
    tg_color emission, ambient, diffuse, specular;
    float shininess;
} tg_material;

typedef struct tg_lighting {
    int enabled;             /* GL_LIGHTING */
    tg_color model_ambient;  /* GL_LIGHT_MODEL_AMBIENT */
    int local_viewer;        /* GL_LIGHT_MODEL_LOCAL_VIEWER */
    int two_sided;           /* GL_LIGHT_MODEL_TWO_SIDE */
    int color_material;      /* GL_COLOR_MATERIAL, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE */
    tg_material material[2]; /* [0] front, [1] back */
    tg_light light[TG_MAX_LIGHTS];
} tg_lighting;

/* ---- context ---- */
typedef enum { TG_CULL_NONE, TG_CULL_BACK, TG_CULL_FRONT } tg_cull_mode;
typedef enum { TG_SHADE_SMOOTH, TG_SHADE_FLAT } tg_shade_model;
typedef enum { TG_FILL, TG_LINE } tg_polygon_mode;  /* glPolygonMode */
/* What the vertex stage sends down the pipeline as the vertex colour. */
typedef enum { TG_VERTEX_COLOR, TG_VERTEX_NORMAL } tg_vertex_output;

typedef struct tg_viewport { int x, y, width, height; } tg_viewport;

/* Parallel work, supplied by the caller (the core has no threads of its
 * own: it needs only the C library). run(pool, n, fn, data) must call
 * fn(data, i) once for every task i in [0, n), on any threads, and return
 * when all are done. Tasks write disjoint memory, so the result is the same
 * for any thread count. NULL run: tasks run in order on the caller's thread. */
typedef void (*tg_task_fn)(void *data, size_t task);
typedef struct tg_executor {
    void (*run)(void *pool, size_t n, tg_task_fn fn, void *data);
    void *pool;
    int threads;
} tg_executor;
/* Runs the n tasks on ex: through ex->run when it has one and there is more
 * than one task, else in order on the caller's thread. */
void tg_executor_run(const tg_executor *ex, size_t n, tg_task_fn fn, void *data);

/* Following pixels through the pipeline (3dgen explain): when a context
 * has probes, the fragment stage records every triangle fragment at each
 * followed pixel, in order, with the numbers it used. Filled by the same
 * code that renders; costs one test per fragment when absent. */
#define TG_PROBE_MAX 32
typedef struct tg_fragment_record {
    size_t primitive;        /* mesh triangle index (or the call's polygon) */
    const struct tg_mesh *mesh;  /* the mesh drawn (NULL for a polygon) */
    /* Set by the scene for a triangle of its level of detail's own mesh
     * (src/scene/lod_mesh.c): mesh is then the tube's, vertex[] the tube
     * vertices the drawn triangle's corners are copies of, drawn its index
     * in the frame's mesh, and primitive is left for the caller to find
     * (3dgen explain: the tube triangle it stands for). 0 elsewhere. */
    int coarse;
    uint32_t vertex[3];
    size_t drawn;
    int clipped;             /* it went through the clipper */
    int64_t x[3], y[3];      /* the rasterised triangle, snapped, positive orientation */
    int64_t area2, bias[3], edge[3];   /* edge functions at the pixel centre */
    double weight[3];        /* barycentric weights e_i / area2 */
    double z;                /* interpolated window depth */
    uint32_t depth, depth_before;      /* 24-bit, and what the buffer held */
    int passed;              /* the depth test */
    int front;               /* facing */
    float color[4];          /* interpolated colour (when passed) */
    float vertex_color[3][4];/* the colours at its three vertices */
    double vertex_z[3], vertex_inv_w[3];
    int flat;
    int linear;              /* colours linear in screen space (1/w varies too little to matter) */
} tg_fragment_record;

typedef struct tg_probe {    /* one followed pixel */
    int x, row;              /* the pixel, from the image's top-left */
    int count;               /* records kept (at most TG_PROBE_MAX) */
    int total;               /* fragments seen */
    tg_fragment_record record[TG_PROBE_MAX];
} tg_probe;

typedef struct tg_probes {
    size_t primitive;        /* set by assembly before each primitive */
    const struct tg_mesh *mesh;  /* the mesh it is of, set with it */
    int clipping;            /* set while a clipped primitive is rasterised */
    tg_probe *pixel;         /* the followed pixels, each once */
    size_t count;
    uint32_t *slot;          /* the framebuffer's width x height, row-major: 0 for a pixel
                                not followed, else 1 + its index in pixel[] */
} tg_probes;

/* Slow motion (the viewer's T key): rasterise only the first `budget`
 * triangles that reach the rasteriser, and mark in `rejected` the pixels
 * where fragments of triangles numbered from `mark_from` on failed the
 * depth test, so they can be shown flashing. */
typedef struct tg_slow_motion {
    size_t budget;           /* 0: no limit */
    size_t count;            /* triangles rasterised so far in this frame */
    size_t mark_from;
    uint8_t *rejected;       /* width * height, or NULL */
} tg_slow_motion;

/* What a frame cost, for make bench: triangles handed to the draws,
 * triangles that covered a pixel centre and were rasterised (clipped
 * pieces counted each), and fragments (covered pixels, before the depth
 * test). The caller zeroes it; the draws add to it. */
typedef struct tg_frame_stats { size_t submitted, drawn, fragments; } tg_frame_stats;

/* Which path a mesh draw takes (docs/pipeline.md, "Two paths"). The
 * reference path draws one triangle at a time through the stage files
 * alone: vertex and lighting, assembly, clipping, viewport, set-up,
 * rasterisation, fragments. The fast path's batches, vertex cache,
 * occlusion culling and wide lanes are its twins: the same bits. */
typedef enum { TG_PIPELINE_FAST, TG_PIPELINE_REFERENCE } tg_pipeline;

/* The library's own part of a context: the fast path's memory (vertex
 * cache, batch, occlusion summary), the deferred clear, the draws'
 * numbers. Opaque: made on first use, freed by tg_context_free. */
typedef struct tg_context_internal tg_context_internal;

/* The state a caller sets, as GL 1.x keeps it (tg_context_init gives GL's
 * defaults), and the frame's counts; the rest is the library's own. */
typedef struct tg_context {
    tg_framebuffer *fb;
    tg_mat4 modelview, projection;
    tg_viewport viewport;        /* glViewport, window coordinates (origin bottom-left) */
    double depth_near, depth_far;/* glDepthRange */
    tg_lighting lighting;
    int normalize;               /* GL_NORMALIZE (on by default here) */
    int depth_test, depth_write; /* GL_DEPTH_TEST with GL_LESS; glDepthMask */
    tg_cull_mode cull;
    int front_ccw;               /* glFrontFace(GL_CCW) */
    tg_shade_model shade;
    tg_polygon_mode polygon_mode;
    tg_vertex_output vertex_output;
    int top_left_rule;           /* 1: the fill rule; 0 only for the classroom exercise */
    double guard_band;           /* pixels beyond the viewport kept before clipping x and y */
    tg_executor executor;
    tg_allocator allocator;      /* of the context's memory: the framebuffer's by default; set before the first draw, then left alone */
    int wide_vertex;             /* the vertex stage four vertices at a time where the processor can (the same bits) */
    tg_pipeline pipeline;        /* TG_PIPELINE_FAST (the default) or TG_PIPELINE_REFERENCE */
    tg_probes *probe;            /* NULL unless pixels are being explained */
    tg_slow_motion *slow;        /* NULL unless the frame is shown filling up */
    tg_frame_stats stats;
    tg_context_internal *internal;  /* the library's; NULL until it is needed */
} tg_context;

/* GL's initial state, a viewport covering fb, depth test on, lighting off;
 * the context's memory from fb's allocator. tg_context_free frees what the
 * context took (tg_clear and the draws take memory; init takes none). */
void tg_context_init(tg_context *ctx, tg_framebuffer *fb);
void tg_context_free(tg_context *ctx);
/* About the most memory a context and its framebuffer take drawing a mesh
 * of that many vertices and triangles at width x height (for a caller's
 * memory limit, before anything is allocated). */
size_t tg_context_bytes(size_t vertices, size_t triangles, int width, int height);
/* glClear of the context's framebuffer (tg_framebuffer_clear), deferred:
 * the first batch drawn clears each stripe of rows in the stripe's own
 * raster task, just before drawing into it, so that the rows are in the
 * cache when the fragments come; a triangle or line drawn on its own
 * (outside a batch), tg_end_batch, the occlusion summary and
 * tg_complete_clear do what is left, in bands of rows on the executor.
 * Until one of them, the framebuffer holds what it held. (Without memory
 * for the context's own state, the clear is done at once.) */
void tg_clear(tg_context *ctx, tg_color clear);
void tg_complete_clear(tg_context *ctx);
/* glLightfv(GL_POSITION): the position is transformed by the current modelview. */
void tg_light_set_position(tg_context *ctx, int index, tg_vec4 object_position);
void tg_light_init(tg_light *light, int index);  /* GL defaults for GL_LIGHTi */

/* ---- drawing ---- */
typedef struct tg_vertex { tg_vec3 position, normal; tg_color color; } tg_vertex;

/* An indexed triangle mesh: arrays of xyz floats and rgba floats. */
typedef struct tg_mesh {
    size_t vertex_count;
    const float *positions;   /* 3 per vertex */
    const float *normals;     /* 3 per vertex, or NULL (then (0,0,1)) */
    const float *colors;      /* 4 per vertex, or NULL (then white) */
    size_t triangle_count;
    const uint32_t *indices;  /* 3 per triangle */
} tg_mesh;

/* Returns 0, or -1 when scratch memory cannot be had (nothing drawn). */
int tg_draw_mesh(tg_context *ctx, const tg_mesh *mesh);
/* Part of a mesh: triangles [first_triangle, +triangle_count), whose indices
 * all lie in vertices [first_vertex, +vertex_count). */
int tg_draw_mesh_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                      size_t first_triangle, size_t triangle_count);
/* Many draws of parts of one mesh with the same state (the chunks of a
 * frame): their triangles are collected in one batch and drawn in phases,
 * the threads woken once per phase. tg_end_batch draws what is left. The
 * image is the same as without. */
void tg_begin_batch(tg_context *ctx);
void tg_end_batch(tg_context *ctx);
/* Draws what a batch holds so far and keeps it open. */
void tg_flush_batch(tg_context *ctx);
/* The six planes of the view volume of ctx's projection * modelview, in
 * object space (Gribb and Hartmann), for culling: 0 if a sphere lies wholly
 * outside one of them, so that drawing it could not change a pixel. */
int tg_sphere_visible(const tg_context *ctx, tg_vec3 centre, float radius);
/* A convex polygon (GL_POLYGON; a quad is n = 4), drawn as a fan. */
void tg_draw_polygon(tg_context *ctx, const tg_vertex *v, int n);
/* GL_LINES: segment i joins v[2i] and v[2i+1]. Lines are not lit. */
void tg_draw_lines(tg_context *ctx, const tg_vertex *v, int n);
/* A filled rectangle in image pixels (x right, row down), no depth test. */
void tg_fill_rect(tg_framebuffer *fb, int x, int row, int width, int height, tg_color c);

#endif
