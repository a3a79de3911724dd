/* The 3dgen command: shared option parsing and loading. */
#ifndef TG_CLI_H
#define TG_CLI_H

#include <stdio.h>

#include "3dgen/colormap.h"
#include "3dgen/image.h"
#include "3dgen/model.h"
#include "3dgen/pages.h"
#include "3dgen/polylines.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"
#include "../viewer/viewer.h"

/* explain: how many --pixel options one run follows (each pixel keeps up
 * to TG_PROBE_MAX fragment records, about 9 KB). */
#define CLI_MAX_PIXELS 1024

enum { EXIT_OK = 0, EXIT_INPUT = 1, EXIT_USAGE = 2 };

/* --threads: at most this many (a worker, its stack and, for fly, its own
 * framebuffer each). */
#define TG_MAX_THREADS 64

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
    const char *eye_text, *aim_text, *up_text;  /* as given, for messages */
    int up_is_axis;          /* --up x|y|z (up then holds that axis) rather than X,Y,Z */
    tg_up up_axis;           /* the world's up for every view (default y) */
    int layout;
    tg_preset preset;
    int sides, geometry, two_sided, marks, normals;  /* -1: the preset decides */
    int resample;            /* --resample on|off; -1: the preset decides (on, off with --preset seed) */
    int junctions;           /* --junctions on|off; -1: on */
    int caps;                /* --caps off|on|flat|round: the word's place (0, off, by default) */
    int background_given;
    tg_color background;
    tg_stage stage;
    int per_row, every, path, frame_first, frame_last, frames_given;  /* fly */
    int path_given;          /* --path N: that path alone, not a route */
    const char *route;       /* --route A:B as given (two names, checked by the parser) */
    int threads;
    size_t pixel_count;      /* explain: the --pixel options, in order */
    tg_pixel pixel[CLI_MAX_PIXELS];
    int json;
    int fill_rule;           /* --fill-rule top-left|none (the classroom exercise) */
    int lod;                 /* --lod on|off */
    int inner_cull;          /* --inner-cull on|off */
    size_t max_memory;       /* --max-memory, in bytes */
    int max_memory_given;
    tg_pipeline pipeline;    /* --pipeline reference|fast */
    const char *radius_array;/* --radius-array NAME: the VTK point array giving the radius */
    double radius;           /* --radius R: a VTK file's radius everywhere (0: not given) */
    const char *path_column; /* --path-column NAME: a text file's column of path ids */
    const char *contours;    /* --contours FILE: the SimVascular contour group giving a .pth's radius */
    const char *color_by;    /* --color-by NAME (NULL: the file's colours) */
    int colormap;            /* --colormap, a tg_colormap; -1: not given (viridis) */
    int range_given;
    double range[2];         /* --range LO:HI */
    int legend;              /* --legend */
    int help;
} cli_options;

/* A job's memory checks (memory.c): before the rows are stored and before
 * the mesh is built. own_message: the refusal is a whole line, not one to
 * put after the file's name. */
typedef struct cli_job { const cli_options *o; int own_message; } cli_job;
int cli_rows_check(void *self, size_t rows, tg_error *err);
int cli_mesh_check(void *self, const tg_mesh_need *mesh, tg_error *err);
/* --max-memory SIZE (512M, 8G, at least 1M): the bytes, or -1. */
int cli_read_memory_size(const char *value, size_t *bytes);
/* Three quarters of the physical memory (4 GiB where it cannot be read). */
size_t cli_default_max_memory(void);

/* What a VTK or SWC file held, for 3dgen info (empty for a text file). */
typedef struct cli_source {
    int is_polylines;
    char format[96];
    char point_arrays[1024], cell_arrays[1024];
    char radius[TG_POLY_NAME + 32];
    char cells[160];
    size_t shared_lines;     /* line cells sharing a trunk (VMTK's raw centrelines), the shared rows kept once */
    char details[512];       /* the reader's own lines (an SWC file's samples, somas, types), or "" */
    int colored;             /* --color-by coloured the rows: the legend says how */
    tg_legend legend;
} cli_source;

/* Parses argv[first..] for `command` ("render"...) with the option table
 * (option_table.c), which says the options each command takes. On a usage
 * error prints one line and returns -1. */
int cli_parse(cli_options *o, const char *command, int argc, char **argv, int first);
/* The command's --help, on standard output (help.c, from the same table). */
void cli_help(const cli_options *o);
/* The mesh options of the preset with the command line's overrides. */
tg_tube_options cli_tube_options(const cli_options *o, const tg_centreline *line);
/* Loads o->file and builds its mesh with the options; on failure prints the
 * message and returns -1. */
int cli_load(const cli_options *o, tg_centreline *line, tg_tube *tube);
/* The same, telling what a VTK or SWC file held when src is not NULL. Text
 * files go to tg_centreline_load; VTK legacy and XML and SWC files (by
 * their first bytes, or by the names .vtk, .vtp and .swc) to the readers
 * of 3dgen/polylines.h. */
int cli_load_source(const cli_options *o, tg_centreline *line, tg_tube *tube, cli_source *src);
/* --color-by (color_by.c): each row's colour from the value NAME gives it,
 * on --colormap from --range (default: the values' least and greatest);
 * pl and point_of_row (the point each row came from) for a VTK file's
 * arrays, NULL for a text file. 0 with the legend filled (nothing done
 * without --color-by); -1 with err ("WHO: --color-by: expected ...") when
 * NAME is not there or its values are not numbers. */
int cli_color_rows(const cli_options *o, const char *who, tg_centreline *line, const tg_polylines *pl, const size_t *point_of_row,
                   tg_legend *legend, tg_error *err);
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
/* The layout window's background: --background, else the thesis's black. */
tg_color cli_layout_background(const cli_options *o);
/* The view the options describe; -1 (with a message) if --at is outside the data. */
int cli_view(const cli_options *o, const tg_centreline *line, tg_view *view);

/* The way the camera inside follows (route.c): the file's network, and
 * the route through it --route A:B names, the path --path N names alone,
 * or by default the route from the root to the farthest end point. */
typedef struct cli_way {
    tg_tree tree;
    tg_route route;
} cli_way;
/* EXIT_OK, or an exit code after a message (a name the file lacks, no
 * route between the two, a path it lacks, out of memory). */
int cli_way_open(const cli_options *o, const tg_centreline *line, cli_way *way);
void cli_way_close(cli_way *way);
/* The node names of a network as a message lists them: "root, E1 to E4
 * and J1". */
const char *cli_node_names(const tg_tree *t, char *buf, size_t size);
/* The view the options describe, on --route's route (way opened here,
 * closed by the caller after the view's last use) when it is given: --at
 * then counts the route's rows. An exit code, after a message. */
int cli_view_on_way(const cli_options *o, const tg_centreline *line, cli_way *way, tg_view *view);
/* 3dgen info's lines on the network: end points, junctions, parts and
 * the default route (tree_info.c). */
void cli_print_network(const cli_options *o, const tg_centreline *line);
int cli_usage_error(const cli_options *o, const char *fmt, ...);
/* An argument as messages quote it: escaped (3dgen/text.h), shortened. */
#define CLI_SHOWN 256
const char *cli_shown(const char *text, char buf[CLI_SHOWN]);
/* The name messages give a model file: "<stdin>" for "-". */
const char *cli_file_name(const cli_options *o);
/* The checks on outputs (outputs.c), before any work: each prints its
 * message and returns an exit code, EXIT_OK when all is well. */
/* An output file: a name that fits, in an existing directory, not a
 * directory, not the input file (o->file) under any name. */
int cli_check_output_file(const cli_options *o, const char *path);
/* The same for a PNG, whose name must end in .png (else EXIT_USAGE). */
int cli_check_png_output(const cli_options *o, const char *path);
/* EXIT_INPUT (with a message) unless dir is an existing directory. */
int cli_check_directory(const cli_options *o, const char *dir);
/* fly's folder: a name that leaves room for the frames' names, and a
 * directory if it exists (cli_make_frame_directory makes it, as mkdir -p). */
int cli_check_frame_directory(const cli_options *o, const char *dir);
int cli_make_frame_directory(const cli_options *o, const char *dir);
/* The frames a fly run writes: first, first + every, ..., last. */
typedef struct cli_frames { long first, last, every; } cli_frames;
/* Refuses a run that would overwrite the input (a frame it writes is that
 * file), and notes the frames in dir this run leaves as they were (from an
 * earlier run: a video of dir would mix them in). */
int cli_check_frames(const cli_options *o, const char *dir, const cli_frames *run);

/* The hook that tells the registry of temporary files (temporaries.c) of
 * each output being written, so that SIGINT, SIGTERM or SIGHUP removes the
 * temporary files before the program dies; the first call installs the
 * signal handlers. */
const tg_temp_hook *cli_temporaries(void);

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
