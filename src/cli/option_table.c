/* Every option of the 3dgen command, once: cli_parse reads the command
 * line with this table, cli_print_help writes each command's --help from
 * it, and an option a command does not take is unknown to it. The man page
 * (man/3dgen.1) is written by hand; tests/test_man.c checks it names every
 * option the help does. */
#include <float.h>
#include <stddef.h>
#include <string.h>

#include "option_table.h"

/* The stores: where each value goes once read (CLI_REFUSED: the table's
 * message follows). */
static tg_vec3 vec(const double v[3]) { return tg_v3((float)v[0], (float)v[1], (float)v[2]); }

static int store_at(cli_options *o, const cli_value *v)
{
    o->at = v->number;
    o->at_given = 1;
    return CLI_STORED;
}

static int store_preset(cli_options *o, const cli_value *v)
{
    o->preset = v->word ? TG_PRESET_SEED : TG_PRESET_DEFAULT;
    return CLI_STORED;
}

/* "top-left|none": the top-left rule is on. */
static int store_fill_rule(cli_options *o, const cli_value *v)
{
    o->fill_rule = v->word == 0;
    return CLI_STORED;
}

static int store_pipeline(cli_options *o, const cli_value *v)
{
    o->pipeline = v->word == 0 ? TG_PIPELINE_REFERENCE : TG_PIPELINE_FAST;
    return CLI_STORED;
}

static int store_view(cli_options *o, const cli_value *v)
{
    o->view_kind = (tg_view_kind)(TG_VIEW_FRONT + v->word);  /* front, back, left, right: the enum's order */
    o->view_given = 1;
    return CLI_STORED;
}

/* The words in help's order, then final (the default, not shown). */
static int store_stage(cli_options *o, const cli_value *v)
{
    static const tg_stage STAGES[] = {TG_STAGE_WIREFRAME, TG_STAGE_DEPTH,    TG_STAGE_NORMALS, TG_STAGE_FLAT,
                                      TG_STAGE_UNLIT,     TG_STAGE_OVERDRAW, TG_STAGE_FACING,  TG_STAGE_FINAL};
    o->stage = STAGES[v->word];
    return CLI_STORED;
}

static int store_size(cli_options *o, const cli_value *v)
{
    if (cli_read_size(v->text, &o->width, &o->height) != 0) return CLI_REFUSED;
    o->size_given = 1;
    return CLI_STORED;
}

static int store_turn(cli_options *o, const cli_value *v)
{
    double t[2];
    if (cli_read_list(v->text, 2, -360, 360, t) != 0 || t[1] < -89 || t[1] > 89) return CLI_REFUSED;
    o->turn[0] = t[0], o->turn[1] = t[1];
    return CLI_STORED;
}

static int store_rotate(cli_options *o, const cli_value *v)
{
    return cli_read_list(v->text, 3, -1e6, 1e6, o->rotate) != 0 ? CLI_REFUSED : CLI_STORED;
}

/* The camera's points have the limit of a file's coordinates (TG_MAX_COORD). */
static int read_point(const cli_value *v, tg_vec3 *point)
{
    double t[3];
    if (cli_read_list(v->text, 3, -TG_MAX_COORD, TG_MAX_COORD, t) != 0) return CLI_REFUSED;
    *point = vec(t);
    return CLI_STORED;
}

static int store_eye(cli_options *o, const cli_value *v)
{
    if (read_point(v, &o->eye) != CLI_STORED) return CLI_REFUSED;
    o->eye_given = 1, o->eye_text = v->text;
    return CLI_STORED;
}

static int store_aim(cli_options *o, const cli_value *v)
{
    if (read_point(v, &o->aim) != CLI_STORED) return CLI_REFUSED;
    o->aim_given = 1, o->aim_text = v->text;
    return CLI_STORED;
}

/* x, y or z: that axis is up for every view (and the up of --eye and
 * --aim); X,Y,Z: the up of --eye and --aim, which fly and view have not. */
static int store_up(cli_options *o, const cli_value *v)
{
    static const tg_up AXES[] = {TG_UP_X, TG_UP_Y, TG_UP_Z};
    int axis = cli_read_word(v->text, "x|y|z", NULL);
    if (axis >= 0) {
        o->up_axis = AXES[axis], o->up_is_axis = 1;
        o->up = tg_v3(axis == 0, axis == 1, axis == 2);
    } else {
        char buf[CLI_SHOWN];
        int takes_eye = !strcmp(o->command, "render") || !strcmp(o->command, "explain");
        if (!takes_eye) {
            cli_usage_error(o, "%s: expected x, y or z, found '%s'", v->name, cli_shown(v->text, buf));
            return CLI_REPORTED;
        }
        if (read_point(v, &o->up) != CLI_STORED) return CLI_REFUSED;
        o->up_is_axis = 0;
    }
    o->up_given = 1, o->up_text = v->text;
    return CLI_STORED;
}

static int store_background(cli_options *o, const cli_value *v)
{
    double t[3];
    if (cli_read_list(v->text, 3, 0, 1, t) != 0) return CLI_REFUSED;
    o->background = (tg_color){(float)t[0], (float)t[1], (float)t[2], 1};
    o->background_given = 1;
    return CLI_STORED;
}

/* Which frames exist depends on the file and --per-row: cmd_fly checks A
 * and B against them. */
static int store_frames(cli_options *o, const cli_value *v)
{
    const char *colon = strchr(v->text, ':');
    char first[32], buf[CLI_SHOWN];
    long a, b;
    if (!colon || (size_t)(colon - v->text) >= sizeof first) {
        cli_usage_error(o, "%s: expected A:B, found '%s'", v->name, cli_shown(v->text, buf));
        return CLI_REPORTED;
    }
    memcpy(first, v->text, (size_t)(colon - v->text));
    first[colon - v->text] = 0;
    if (cli_read_whole(first, -2000000000L, 2000000000L, &a) != 0 || cli_read_whole(colon + 1, -2000000000L, 2000000000L, &b) != 0 ||
        b < a)
        return CLI_REFUSED;
    o->frame_first = (int)a, o->frame_last = (int)b, o->frames_given = 1;
    return CLI_STORED;
}

static int store_pixel(cli_options *o, const cli_value *v)
{
    double t[2];
    if (cli_read_list(v->text, 2, 0, TG_MAX_SIZE - 1, t) != 0 || t[0] != (int)t[0] || t[1] != (int)t[1]) return CLI_REFUSED;
    if (o->pixel_count == CLI_MAX_PIXELS) {
        cli_usage_error(o, "%s: expected at most %d pixels in one run, found more", v->name, CLI_MAX_PIXELS);
        return CLI_REPORTED;
    }
    o->pixel[o->pixel_count].x = (int)t[0], o->pixel[o->pixel_count].row = (int)t[1];
    o->pixel_count++;
    return CLI_STORED;
}

static int store_max_memory(cli_options *o, const cli_value *v)
{
    if (cli_read_memory_size(v->text, &o->max_memory) != 0) return CLI_REFUSED;
    o->max_memory_given = 1;
    return CLI_STORED;
}

static int store_path_column(cli_options *o, const cli_value *v)
{
    if (v->text[0] && strlen(v->text) < TG_POLY_NAME) {
        o->path_column = v->text;
        return CLI_STORED;
    }
    char buf[CLI_SHOWN];
    cli_usage_error(o, "%s: expected the name of a column (up to %d bytes), found '%s'", v->name, TG_POLY_NAME - 1,
                    cli_shown(v->text, buf));
    return CLI_REPORTED;
}

static int store_contours(cli_options *o, const cli_value *v)
{
    if (v->text[0]) {
        o->contours = v->text;
        return CLI_STORED;
    }
    cli_usage_error(o, "%s: expected a SimVascular contour group file (.ctgr), found ''", v->name);
    return CLI_REPORTED;
}

static int store_radius_array(cli_options *o, const cli_value *v)
{
    if (v->text[0] && strlen(v->text) < TG_POLY_NAME) {
        o->radius_array = v->text;
        return CLI_STORED;
    }
    char buf[CLI_SHOWN];
    cli_usage_error(o, "%s: expected the name of a point array (up to %d bytes), found '%s'", v->name, TG_POLY_NAME - 1,
                    cli_shown(v->text, buf));
    return CLI_REPORTED;
}

static int store_color_by(cli_options *o, const cli_value *v)
{
    if (v->text[0] && strlen(v->text) < TG_POLY_NAME + 8) {
        o->color_by = v->text;
        return CLI_STORED;
    }
    char buf[CLI_SHOWN];
    cli_usage_error(o, "%s: expected radius, distance or the name of a point array (up to %d bytes), found '%s'", v->name, TG_POLY_NAME - 1,
                    cli_shown(v->text, buf));
    return CLI_REPORTED;
}

/* LO:HI, two numbers with LO below HI (any finite numbers: the scale
 * works in halves, 3dgen/colormap.h). */
static int store_range(cli_options *o, const cli_value *v)
{
    const char *colon = strchr(v->text, ':');
    char first[160];
    if (!colon || (size_t)(colon - v->text) >= sizeof first) return CLI_REFUSED;
    memcpy(first, v->text, (size_t)(colon - v->text));
    first[colon - v->text] = 0;
    double lo, hi;
    if (cli_read_decimal(first, -DBL_MAX, DBL_MAX, &lo) != 0 || cli_read_decimal(colon + 1, -DBL_MAX, DBL_MAX, &hi) != 0 || !(lo < hi))
        return CLI_REFUSED;
    o->range[0] = lo, o->range[1] = hi, o->range_given = 1;
    return CLI_STORED;
}

/* The commands that draw a view the options set (fly: its frames), and
 * those with a screen or an image at all. */
#define DRAWING (CLI_RENDER | CLI_FLY | CLI_EXPLAIN)
#define PICTURE (DRAWING | CLI_VIEW)
#define MESH (PICTURE | CLI_EXPORT)
#define OFFSET(field) offsetof(cli_options, field)

static const cli_option OPTIONS[] = {
    {.name = "--output", .alias = "-o", .commands = CLI_RENDER | CLI_FLY | CLI_EXPORT, .reading = CLI_TEXT, .offset = OFFSET(output),
     .metavar = "OUT.png", .help = "the image to write",
     .variant = {{CLI_FLY, "DIR", "the folder of the frames (made if missing)"},
                 {CLI_EXPORT, "OUT.obj|OUT.ply|OUT.stl", "the mesh to write, in the format its name ends in"}}},
    /* fly's */
    {.name = "--per-row", .commands = CLI_FLY, .reading = CLI_WHOLE, .lo = 1, .hi = 1000, .offset = OFFSET(per_row),
     .metavar = "N", .expected = "frames per row from 1 to 1000", .help = "frames per row of the centreline (default 8)"},
    {.name = "--every", .commands = CLI_FLY, .reading = CLI_WHOLE, .lo = 1, .hi = 1000000, .offset = OFFSET(every),
     .metavar = "N", .expected = "a whole number from 1 to 1000000", .help = "keep every N-th frame (default 1: all)"},
    {.name = "--frames", .commands = CLI_FLY, .reading = CLI_TEXT, .store = store_frames, .metavar = "A:B",
     .expected = "A:B, whole frame numbers with A <= B", .help = "only frames A to B (numbering unchanged), to split the work"},
    /* The range is the file's: cmd_fly checks it. */
    {.name = "--path", .commands = CLI_FLY, .reading = CLI_WHOLE, .lo = -2000000000.0, .hi = 2000000000.0, .offset = OFFSET(path),
     .metavar = "P", .expected = "a whole path number", .help = "which path of a network to fly (default 1)"},
    /* explain's */
    {.name = "--pixel", .commands = CLI_EXPLAIN, .reading = CLI_TEXT, .store = store_pixel, .metavar = "X,Y",
     .expected = "X,Y in whole pixels from the top-left corner",
     .help = "a pixel to follow, from the top-left of the image as in the PNG;\n"
             "up to " CLI_STR(CLI_MAX_PIXELS) ", followed in one render, reported in the order given"},
    {.name = "--json", .commands = CLI_EXPLAIN, .reading = CLI_FLAG, .offset = OFFSET(json),
     .help = "the reports as JSON: an array of the objects, one a line"},
    /* the camera */
    {.name = "--size", .commands = DRAWING, .reading = CLI_TEXT, .store = store_size, .metavar = "WxH",
     .expected = "WIDTHxHEIGHT from 1x1 to " CLI_STR(TG_MAX_SIZE) "x" CLI_STR(TG_MAX_SIZE),
     .help = "image size (default 500x500; 300x300 with --layout)", .variant = {{CLI_EXPLAIN, NULL, "image size (default 500x500)"}}},
    /* Which rows exist depends on the file: cli_view says (exit 1, as for any row the file lacks). */
    {.name = "--at", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_DECIMAL, .lo = -1e300, .hi = 1e300, .store = store_at,
     .metavar = "K", .expected = "a row number such as 4 or 4.5",
     .help = "eye at row K aiming at row K+1 (default 1, the thesis start),\n"
             "K from 1 to the next-to-last row; a fraction such as 4.5\nputs the eye between rows"},
    {.name = "--look", .commands = DRAWING, .reading = CLI_WORD, .offset = OFFSET(look_back), .metavar = "front|back",
     .help = "view direction along the path"},
    {.name = "--turn", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = store_turn, .metavar = "YAW,PITCH",
     .expected = "YAW,PITCH in degrees (pitch from -89 to 89)", .help = "look around from the eye, degrees (as dragging in the viewer)"},
    {.name = "--view", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_WORD, .store = store_view, .metavar = "front|back|left|right",
     .help = "the thesis's external views, framing the whole\nmodel in any units (--preset seed: the thesis's distances)"},
    {.name = "--zoom", .commands = DRAWING, .reading = CLI_DECIMAL, .lo = 0.001, .hi = 1000, .offset = OFFSET(zoom), .metavar = "F",
     .expected = "a factor from 0.001 to 1000", .help = "zoom factor (Zoom IN is 2, Zoom OUT 0.5)"},
    {.name = "--rotate", .commands = DRAWING, .reading = CLI_TEXT, .store = store_rotate, .metavar = "AX,AY,AZ",
     .expected = "AX,AY,AZ in degrees", .help = "spin the model about the world axes, degrees"},
    {.name = "--eye", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = store_eye, .metavar = "X,Y,Z",
     .expected = "X,Y,Z each from -1e7 to 1e7",
     .help = "any other camera: the eye, with --aim (not with --view\nor --at), each coordinate from -1e7 to 1e7"},
    {.name = "--aim", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = store_aim, .metavar = "X,Y,Z",
     .expected = "X,Y,Z each from -1e7 to 1e7", .help = "the point the eye looks at, other than the eye"},
    {.name = "--up", .commands = PICTURE, .reading = CLI_TEXT, .store = store_up, .metavar = "x|y|z|X,Y,Z",
     .expected = "x, y, z or X,Y,Z each from -1e7 to 1e7",
     .help = "x, y or z: the world axis that is up in the external views,\nthe layout and the camera inside (default y); with --eye and\n"
             "--aim, that axis or any direction X,Y,Z (default 0,1,0,\nor 1,0,0 looking up or down)",
     .variant = {{CLI_FLY | CLI_VIEW, "x|y|z", "the world axis that is up for the camera inside, the layout\nand the external views (default y)"}}},
    {.name = "--fov", .commands = DRAWING, .reading = CLI_DECIMAL, .lo = 1, .hi = 179, .offset = OFFSET(fovy), .metavar = "DEG",
     .expected = "degrees from 1 to 179", .help = "vertical field of view (default 90)"},
    {.name = "--layout", .commands = CLI_RENDER | CLI_FLY, .reading = CLI_FLAG, .offset = OFFSET(layout),
     .help = "render the layout window instead", .variant = {{CLI_FLY, NULL, "write the layout window's frames instead"}}},
    /* the style and the mesh */
    {.name = "--preset", .commands = CLI_EVERY, .reading = CLI_WORD, .store = store_preset, .metavar = "default|seed",
     .help = "seed reproduces the thesis program"},
    {.name = "--sides", .commands = CLI_EVERY, .reading = CLI_WHOLE, .lo = TG_MIN_SIDES, .hi = TG_MAX_SIDES, .offset = OFFSET(sides),
     .metavar = "N", .expected = "a whole number from " CLI_STR(TG_MIN_SIDES) " to " CLI_STR(TG_MAX_SIDES),
     .help = "sides of each ring, " CLI_STR(TG_MIN_SIDES) " to " CLI_STR(TG_MAX_SIDES) " (default 360)"},
    {.name = "--geometry", .commands = CLI_EVERY, .reading = CLI_WORD, .offset = OFFSET(geometry), .metavar = "seed|auto",
     .help = "the rings as the thesis builds them, or turning with the\npath (default: seed for files with an angle column)"},
    {.name = "--resample", .commands = CLI_EVERY, .reading = CLI_SWITCH, .offset = OFFSET(resample), .metavar = "on|off",
     .help = "auto geometry: rings a fifth of a radius apart that do\nnot cross, from dense or noisy rows (default on; off with\n"
             "--preset seed); off makes a ring of every row"},
    {.name = "--normals", .commands = CLI_EVERY, .reading = CLI_WORD, .offset = OFFSET(normals), .metavar = "seed|smooth",
     .help = "the thesis's normals or smooth outward ones (default\nsmooth; seed with --preset seed)"},
    {.name = "--lod", .commands = PICTURE, .reading = CLI_SWITCH, .offset = OFFSET(lod), .metavar = "on|off",
     .help = "fewer ring sides where the tube is small on screen (default on)"},
    {.name = "--inner-cull", .commands = CLI_RENDER | CLI_FLY, .reading = CLI_SWITCH, .offset = OFFSET(inner_cull), .metavar = "on|off",
     .help = "from outside: skip the wall's inner face where it\ncan only be hidden (default on)"},
    {.name = "--two-sided", .commands = PICTURE, .reading = CLI_SWITCH, .offset = OFFSET(two_sided), .metavar = "on|off",
     .help = "light both faces of the wall (default on; off with --preset seed)"},
    {.name = "--marks", .commands = CLI_EVERY, .reading = CLI_SWITCH, .offset = OFFSET(marks), .metavar = "on|off",
     .help = "the reference marks on the tube (default on)"},
    {.name = "--background", .commands = PICTURE, .reading = CLI_TEXT, .store = store_background, .metavar = "R,G,B",
     .expected = "R,G,B from 0 to 1",
     .help = "0 to 1 each, --layout images too (not with the wireframe,\ndepth, overdraw or facing stage, whose backgrounds are\nfixed)",
     .variant = {{CLI_EXPLAIN, NULL, "0 to 1 each (not with the wireframe, depth, overdraw or\nfacing stage, whose backgrounds are fixed)"},
                 {CLI_VIEW, NULL, "0 to 1 each"}}},
    {.name = "--stage", .commands = DRAWING, .reading = CLI_WORD, .also = "final", .store = store_stage,
     .metavar = "wireframe|depth|normals|flat|unlit|overdraw|facing",
     .help = "one pipeline stage\n(facing: white where the wall's outer side faces the eye,\nred where its inner side does)"},
    {.name = "--fill-rule", .commands = DRAWING, .reading = CLI_WORD, .store = store_fill_rule, .metavar = "top-left|none",
     .help = "none draws shared edges twice (a classroom exercise)"},
    /* the machine */
    {.name = "--threads", .commands = CLI_EVERY, .reading = CLI_WHOLE, .lo = 1, .hi = TG_MAX_THREADS, .offset = OFFSET(threads),
     .metavar = "N", .expected = "a count from 1 to " CLI_STR(TG_MAX_THREADS),
     .help = "worker threads, 1 to " CLI_STR(TG_MAX_THREADS) " (images are identical for any N)",
     .variant = {{CLI_FLY, NULL, "frames drawn at once, one per thread (default: one per\nprocessor, at most " CLI_STR(TG_MAX_THREADS) ")"},
                 {CLI_EXPORT | CLI_INFO, NULL,
                  "worker threads building the mesh, 1 to " CLI_STR(TG_MAX_THREADS) " (the same\nmesh for any N)"}}},
    {.name = "--max-memory", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = store_max_memory, .metavar = "SIZE",
     .expected = "a size such as 512M or 8G, of at least 1M",
     .help = "refuse a job needing more (512M, 8G; default 3/4 of the memory)"},
    {.name = "--pipeline", .commands = PICTURE, .reading = CLI_WORD, .store = store_pipeline, .metavar = "reference|fast",
     .help = "reference draws one triangle at a time through the\nstage files alone (docs/pipeline.md); the same image (default fast)",
     .variant = {{CLI_EXPLAIN, NULL, "the path that draws (the same records either way)"},
                 {CLI_VIEW, NULL, "the path that draws (R switches it in the window)"}}},
    /* text files */
    {.name = "--path-column", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = store_path_column, .metavar = "NAME",
     .help = "a text file's column of path ids: a new value starts a\nnew path"},
    /* VTK files */
    {.name = "--radius-array", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = store_radius_array, .metavar = "NAME",
     .help = "a VTK file's point array giving the radius (default:\nMaximumInscribedSphereRadius or Radius)"},
    {.name = "--radius", .commands = CLI_EVERY, .reading = CLI_DECIMAL, .lo = 1e-9, .hi = TG_MAX_COORD, .offset = OFFSET(radius),
     .metavar = "R", .expected = "a radius above 0 and at most 1e7", .help = "a VTK file's radius everywhere (files with no radius array)"},
    /* SimVascular paths */
    {.name = "--contours", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = store_contours, .metavar = "FILE.ctgr",
     .help = "a SimVascular path's contour group giving its radius\n(default: NAME.ctgr beside NAME.pth)"},
    /* colouring by a value */
    {.name = "--color-by", .commands = MESH, .reading = CLI_TEXT, .store = store_color_by, .metavar = "NAME",
     .help = "colour each row by radius, distance (along its path) or a\npoint array of a VTK file (NAME:K its component K; the\n"
             "length by default; any case if only one array matches)"},
    {.name = "--colormap", .commands = MESH, .reading = CLI_WORD, .offset = OFFSET(colormap),
     .metavar = "viridis|magma|inferno|plasma|cividis|grey", .help = "the colours of --color-by, low to high (default viridis)"},
    {.name = "--range", .commands = MESH, .reading = CLI_TEXT, .store = store_range, .metavar = "LO:HI",
     .expected = "LO:HI, two numbers with LO below HI",
     .help = "the values at the ends of the colour map (default: the\nleast and the greatest of --color-by's; beyond: the ends)"},
    {.name = "--legend", .commands = CLI_RENDER | CLI_FLY, .reading = CLI_FLAG, .offset = OFFSET(legend),
     .help = "draw --color-by's colour bar, name and values in the\ntop-right corner", .variant = {{CLI_FLY, NULL,
     "draw --color-by's colour bar, name and values in the\ntop-right corner of every frame"}}},
    {.name = "--help", .alias = "-h", .commands = CLI_EVERY, .reading = CLI_FLAG, .offset = OFFSET(help), .help = "print this help"},
};

const cli_option *cli_options_table(size_t *count)
{
    *count = sizeof OPTIONS / sizeof OPTIONS[0];
    return OPTIONS;
}

const cli_option *cli_find_option(const char *name)
{
    for (size_t i = 0; i < sizeof OPTIONS / sizeof OPTIONS[0]; i++)
        if (!strcmp(OPTIONS[i].name, name) || (OPTIONS[i].alias && !strcmp(OPTIONS[i].alias, name))) return &OPTIONS[i];
    return NULL;
}
