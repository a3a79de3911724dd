/* The 3dgen command: shared option parsing and loading. */
#ifndef TG_CLI_H
#define TG_CLI_H

#include <stdio.h>

#include "3dgen/model.h"
#include "3dgen/pages.h"
#include "3dgen/polylines.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"

#define TG_VERSION "0.1.0"
/* explain: how many --pixel options one run follows (each pixel keeps up
 * to TG_PROBE_MAX fragment records, about 9 KB). */
#define CLI_MAX_PIXELS 1024

enum { EXIT_OK = 0, EXIT_INPUT = 1, EXIT_USAGE = 2 };

typedef struct cli_options {
    const char *command;
    const char *file;
    const char *output;
    int width, height, size_given;
    int at_given;
    double at;               /* 1-based row; a fraction lies between rows */
    double turn[2];          /* --turn YAW,PITCH: look around from the eye */
    int look_back;
    int view_given;
    tg_view_kind view_kind;
    double zoom, fovy;
    double rotate[3];
    int eye_given, aim_given, up_given;
    tg_vec3 eye, aim, up;
    int layout;
    tg_preset preset;
    int sides, geometry, two_sided, marks, normals;  /* -1: the preset decides */
    int background_given;
    tg_color background;
    tg_stage stage;
    int per_row, every, path, frame_first, frame_last, frames_given;  /* fly */
    int threads;
    size_t pixel_count;      /* explain: the --pixel options, in order */
    tg_pixel pixel[CLI_MAX_PIXELS];
    int json;
    int fill_rule;           /* --fill-rule top-left|none (the classroom exercise) */
    int lod;                 /* --lod on|off */
    int inner_cull;          /* --inner-cull on|off */
    const char *radius_array;/* --radius-array NAME: the VTK point array giving the radius */
    double radius;           /* --radius R: a VTK file's radius everywhere (0: not given) */
    int help;
} cli_options;

/* What a VTK file held, for 3dgen info (empty for a text file). */
typedef struct cli_source {
    int is_polylines;
    char format[96];
    char point_arrays[1024], cell_arrays[1024];
    char radius[TG_POLY_NAME + 32];
    char cells[160];
} cli_source;

/* Parses argv[first..] for `command`; `allowed` lists its options (and
 * FILE? when the model file may be left out). On a usage error prints one
 * line and returns -1. */
int cli_parse(cli_options *o, const char *command, int argc, char **argv, int first, const char *allowed);
/* The mesh options of the preset with the command line's overrides. */
tg_tube_options cli_tube_options(const cli_options *o, const tg_centreline *line);
/* Loads o->file and builds its mesh with the options; on failure prints the
 * message and returns -1. */
int cli_load(const cli_options *o, tg_centreline *line, tg_tube *tube);
/* The same, telling what a VTK file held when src is not NULL. Text files
 * go to tg_centreline_load; VTK legacy and XML files (by their first bytes,
 * or by the names .vtk and .vtp) to the readers of 3dgen/polylines.h. */
int cli_load_source(const cli_options *o, tg_centreline *line, tg_tube *tube, cli_source *src);
/* Builds the mesh of a loaded line with the options, on --threads threads;
 * on failure prints "WHO: message", frees the line and returns -1. */
int cli_build_tube(const cli_options *o, tg_centreline *line, tg_tube *tube, const char *who);
/* Where the command's big arrays come from: large pages (3dgen/pages.h)
 * for view and fly, which draw many frames from one mesh; malloc for the
 * commands that draw one frame or none, as the first touch of fresh large
 * pages can cost them more than the pages save (a virtual machine that has
 * handed its free memory back to the host: up to 0.3 s at full detail). */
tg_allocator cli_allocator(const cli_options *o);
tg_style cli_style(const cli_options *o);
/* The view the options describe; -1 (with a message) if --at is outside the data. */
int cli_view(const cli_options *o, const tg_centreline *line, tg_view *view);
int cli_usage_error(const cli_options *o, const char *fmt, ...);
/* Checks that an output path can be written as a PNG: the .png extension
 * (else EXIT_USAGE) and an existing directory (else EXIT_INPUT). */
int cli_check_png_output(const cli_options *o, const char *path);
/* EXIT_INPUT (with a message) unless the directory part of path exists. */
int cli_check_output_directory(const cli_options *o, const char *path);
/* EXIT_INPUT (with a message) unless dir is an existing directory. */
int cli_check_directory(const cli_options *o, const char *dir);

/* Renders the image the options describe into fb (initialised here). */
int cli_render_image(const cli_options *o, const tg_centreline *line, const tg_tube *tube, tg_framebuffer *fb);

/* The worker pool --threads asks for (default: one per processor). */
tg_pool *cli_pool(const cli_options *o);

int cmd_render(int argc, char **argv);
int cmd_info(int argc, char **argv);
int cmd_fly(int argc, char **argv);
int cmd_export(int argc, char **argv);
int cmd_view(int argc, char **argv, int first);
int cmd_explain(int argc, char **argv);

#endif
