/* 3dgen/scene.h - the thesis program's views of a tube, on top of the
 * renderer: its cameras (internal, external, layout), its light set-up and
 * ours, and the teaching stage views. The command line and the viewer both
 * render through tg_render_main, so their images are the same.
 * C standard library only; no globals. Links against: libc and libm only. */
#ifndef TG_SCENE_H
#define TG_SCENE_H

#include "3dgen/model.h"
#include "3dgen/render.h"
#include "3dgen/tree.h"

typedef enum { TG_VIEW_INTERNAL, TG_VIEW_FRONT, TG_VIEW_BACK, TG_VIEW_LEFT, TG_VIEW_RIGHT, TG_VIEW_CUSTOM } tg_view_kind;

/* Which world axis is up (3dgen --up): y, the thesis's, unless told. The
 * views of a model whose up is x or z are the thesis's views of the model
 * turned so that axis points where y did (src/scene/up_axis.c):
 *   up   front eye   back   left   right   internal camera's up
 *   y    -z          +z     +x     -x      (0, 1, 1)
 *   z    -y          +y     -x     +x      (0, 1, 1)
 *   x    -z          +z     -y     +y      (1, 0, 1)
 * so that from the front, up is up and the remaining axis runs across the
 * image (x to the left with y up, as the thesis's; x to the right with z
 * up, as CAD programs' front views; y to the right with x up). */
typedef enum { TG_UP_Y, TG_UP_X, TG_UP_Z } tg_up;

typedef struct tg_view {
    tg_view_kind kind;
    size_t path;          /* internal: which path */
    double at;            /* internal: eye position in rows from the path's first row (0-based,
                             fractional in a flythrough); the aim is one row further on */
    const tg_route *route;/* internal: not NULL, the eye is on this route instead, `at` its rows
                             from its first (3dgen/tree.h); path is then not used */
    int look_back;        /* View Direction > Back: eye and aim swapped */
    double turn[2];       /* internal: looking around from the eye, yaw and pitch in degrees */
    double zoom;          /* optical zoom: 1 = none, 2 = Zoom IN, 0.5 = Zoom OUT */
    double rotate[3];     /* model spin about the world X, Y and Z axes, degrees */
    tg_vec3 eye, aim, up; /* TG_VIEW_CUSTOM */
    double fovy;          /* degrees; the thesis uses 90 */
    tg_up up_axis;        /* the world's up for the external, layout and internal cameras */
} tg_view;

typedef enum { TG_PRESET_DEFAULT, TG_PRESET_SEED } tg_preset;
typedef enum {
    TG_STAGE_FINAL, TG_STAGE_WIREFRAME, TG_STAGE_DEPTH, TG_STAGE_NORMALS,
    TG_STAGE_FLAT, TG_STAGE_UNLIT, TG_STAGE_OVERDRAW,
    TG_STAGE_FACING  /* unlit, on black: white where a triangle's outer side faces the eye, red where its inner side does */
} tg_stage;

typedef struct tg_style {
    tg_preset preset;
    int two_sided;
    int specular;
    int fit_camera;       /* 1 (default): external views framed on the model's bounding sphere,
                             near and far planes from its size and the eye's distance, so any
                             units give the same image; 0: the thesis's placement, 0.1 and 200 */
    tg_color background;
    tg_stage stage;
    int top_left_rule;    /* 0 only for the classroom exercise: shared edges drawn twice */
    int lod;              /* level of detail by screen size (src/scene/lod_detail.c); 0 = full detail */
    int inner_cull;       /* from outside: the wall's inner face skipped where it must be hidden
                             (src/scene/inner_wall.c), at any detail; 0 draws it */
    tg_pipeline pipeline; /* which path draws the tube (tg_render_main sets the context's): the
                             same image either way (docs/pipeline.md, "Two paths") */
} tg_style;

/* What there is to look at. */
typedef struct tg_scene {
    const tg_centreline *line;
    const tg_tube *tube;
    tg_bounds centres;    /* bounding box of the row centres (the thesis's min/max/mid) */
    tg_vec3 sphere_centre;/* a sphere holding every mesh vertex: the middle of their box ... */
    double sphere_radius; /* ... and its half diagonal (of the centres' box without a tube) */
} tg_scene;

typedef struct tg_camera { tg_vec3 eye, aim, up; } tg_camera;

tg_scene tg_scene_make(const tg_centreline *line, const tg_tube *tube);
tg_view tg_view_start(void);                 /* --at 1: the thesis's start view */
tg_style tg_style_for(tg_preset preset);
/* Mesh options of a preset for this file (seed: thesis normals and colours). */
tg_tube_options tg_preset_tube_options(tg_preset preset, const tg_centreline *line);

/* A direction or point of the thesis's frame (y up) in the world whose up
 * is `up`, and back: a turn that only swaps and negates coordinates, so it
 * is exact, and nothing at all for TG_UP_Y. */
tg_vec3 tg_up_to_world(tg_up up, tg_vec3 v);
tg_vec3 tg_up_from_world(tg_up up, tg_vec3 v);
tg_bounds tg_up_bounds_from_world(tg_up up, tg_bounds world);

/* Eye, aim and up of a view (program-facts.md, "Camera and windows"). */
tg_camera tg_view_camera(const tg_scene *scene, const tg_view *view);
/* The camera a style gives a view in an image of aspect width / height: with
 * fit_camera, an external view looks at the bounding sphere's centre from
 * where the whole sphere fits the narrower field of view with a margin;
 * otherwise, and for the other views, tg_view_camera's. */
tg_camera tg_style_camera(const tg_scene *scene, const tg_view *view, const tg_style *style, double aspect);
/* Cameras gluLookAt cannot orient: no view direction (the eye at the aim,
 * or too close to it for single precision), or up along the view direction
 * (within about 0.01 degrees, or up of length 0). */
int tg_camera_eye_at_aim(tg_camera c);
int tg_camera_up_along_view(tg_camera c);
/* Renders the main window's image into ctx->fb, whose overdraw counter is
 * allocated here for the overdraw stage. Returns 0, or -1 out of memory. */
int tg_render_main(tg_context *ctx, const tg_scene *scene, const tg_view *view, const tg_style *style);
/* Draws the tube's chunks that can be seen, at their level of detail when
 * lod is set (src/scene/lod.c); inside: the eye is known to be inside the
 * tube (the wall then has no silhouette, and coarser rings do); inner_cull:
 * the wall's inner face may be culled where tg_inner_wall_cull finds it
 * hidden. 0, or -1 out of memory. */
int tg_render_chunks(tg_context *ctx, const tg_tube *tube, int lod, int inside, int inner_cull);
/* The culling that drops the wall's inner face in the chunks whose
 * outward is *way, when seen from where the eye is it could only lose the
 * depth test (src/scene/inner_wall.c); TG_CULL_NONE when that cannot be
 * shown. */
tg_cull_mode tg_inner_wall_cull(const tg_context *ctx, const tg_tube *tube, int *way);
/* The layout window: centreline in white, a yellow square at the camera,
 * on `background` (the thesis's is black); the seed preset's exactly as
 * the thesis draws it. */
void tg_render_layout(tg_context *ctx, const tg_scene *scene, const tg_view *view, const tg_style *style,
                      tg_color background);
/* A run of a path's rows (0-based within it, first < last) that the layout
 * window draws in a colour of its own instead of white: the viewer marks
 * the branches at a junction so. */
typedef struct tg_layout_run { size_t path, first, last; tg_color color; } tg_layout_run;
/* tg_render_layout with those runs (a segment in two of them has the later's colour). */
void tg_render_layout_runs(tg_context *ctx, const tg_scene *scene, const tg_view *view, const tg_style *style,
                           tg_color background, const tg_layout_run *runs, size_t count);
/* Row index (0-based, global) of the internal eye, rounded down. */
size_t tg_view_row(const tg_scene *scene, const tg_view *view);
/* The rows the internal eye's way has: its route's, else its path's. */
size_t tg_view_rows(const tg_scene *scene, const tg_view *view);

/* 3dgen explain: renders the view at width x height once and reports how
 * each of the n pixels (each inside the image, counted from the top-left)
 * came to be, in the order given: as text, the reports separated by a blank
 * line, or as JSON, one object per pixel whose "final" member is the RGBA
 * written (several pixels: an array of them, one a line). 0, or -1 out of
 * memory or for a pixel outside the image. */
#include <stdio.h>
typedef struct tg_pixel { int x, row; } tg_pixel;
int tg_explain(const tg_scene *scene, const tg_view *view, const tg_style *style, int width, int height,
               const tg_pixel *pixels, size_t n, int json, FILE *out, tg_executor executor);

#endif
