/* Every option of the 3dgen command, once: cli_parse reads the command
 * line with this table, cli_print_help writes each command's --help from
 * it, and an option a command does not take is unknown to it. The man page
 * (man/3dgen.1) is written by hand; tests/test_man.c checks it names every
 * option the help does. */
#include <float.h>
#include <stddef.h>
#include <string.h>

#include "option_stores.h"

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
    {.name = "--frames", .commands = CLI_FLY, .reading = CLI_TEXT, .store = cli_store_frames, .metavar = "A:B",
     .expected = "A:B, whole frame numbers with A <= B", .help = "only frames A to B (numbering unchanged), to split the work"},
    {.name = "--route", .commands = CLI_FLY | CLI_VIEW | CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = cli_store_route,
     .metavar = "A:B", .expected = "A:B, the names of two end points or junctions (3dgen info lists them)",
     .help = "fly from end point A to B through the network (3dgen info\nnames them; default: from the root to the farthest end point)",
     .variant = {{CLI_VIEW, NULL, "Up and Down step along the route from end point A to B\n(3dgen info names them; default: from the root to the farthest)"},
                 {CLI_RENDER | CLI_EXPLAIN, NULL, "the eye on the route from end point A to B (3dgen info\nnames them), --at counting its rows"}}},
    {.name = "--path", .commands = CLI_FLY, .reading = CLI_WHOLE, .lo = -2000000000.0, .hi = 2000000000.0, .store = cli_store_path,
     .metavar = "P", .expected = "a whole path number", .help = "fly path P alone, from its first row to its last"},
    /* explain's */
    {.name = "--pixel", .commands = CLI_EXPLAIN, .reading = CLI_TEXT, .store = cli_store_pixel, .metavar = "X,Y",
     .expected = "X,Y in whole pixels from the top-left corner",
     .help = "a pixel to follow, from the top-left of the image as in the PNG;\n"
             "up to " CLI_STR(CLI_MAX_PIXELS) ", followed in one render, reported in the order given"},
    {.name = "--json", .commands = CLI_EXPLAIN, .reading = CLI_FLAG, .offset = OFFSET(json),
     .help = "the reports as JSON: an array of the objects, one a line"},
    /* the camera */
    {.name = "--size", .commands = DRAWING, .reading = CLI_TEXT, .store = cli_store_size, .metavar = "WxH",
     .expected = "WIDTHxHEIGHT from 1x1 to " CLI_STR(TG_MAX_SIZE) "x" CLI_STR(TG_MAX_SIZE),
     .help = "image size (default 500x500; 300x300 with --layout)", .variant = {{CLI_EXPLAIN, NULL, "image size (default 500x500)"}}},
    /* Which rows exist depends on the file: cli_view says (exit 1, as for any row the file lacks). */
    {.name = "--at", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_DECIMAL, .lo = -1e300, .hi = 1e300, .store = cli_store_at,
     .metavar = "K", .expected = "a row number such as 4 or 4.5",
     .help = "eye at row K aiming at row K+1 (default 1, the thesis start),\n"
             "K from 1 to the next-to-last row; a fraction such as 4.5\nputs the eye between rows"},
    {.name = "--look", .commands = DRAWING, .reading = CLI_WORD, .offset = OFFSET(look_back), .metavar = "front|back",
     .help = "view direction along the path"},
    {.name = "--turn", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = cli_store_turn, .metavar = "YAW,PITCH",
     .expected = "YAW,PITCH in degrees (pitch from -89 to 89)", .help = "look around from the eye, degrees (as dragging in the viewer)"},
    {.name = "--view", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_WORD, .store = cli_store_view, .metavar = "front|back|left|right",
     .help = "the thesis's external views, framing the whole\nmodel in any units (--preset seed: the thesis's distances)"},
    {.name = "--zoom", .commands = DRAWING, .reading = CLI_DECIMAL, .lo = 0.001, .hi = 1000, .offset = OFFSET(zoom), .metavar = "F",
     .expected = "a factor from 0.001 to 1000", .help = "zoom factor (Zoom IN is 2, Zoom OUT 0.5)"},
    {.name = "--rotate", .commands = DRAWING, .reading = CLI_TEXT, .store = cli_store_rotate, .metavar = "AX,AY,AZ",
     .expected = "AX,AY,AZ in degrees", .help = "spin the model about the world axes, degrees"},
    {.name = "--eye", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = cli_store_eye, .metavar = "X,Y,Z",
     .expected = "X,Y,Z each from -1e7 to 1e7",
     .help = "any other camera: the eye, with --aim (not with --view\nor --at), each coordinate from -1e7 to 1e7"},
    {.name = "--aim", .commands = CLI_RENDER | CLI_EXPLAIN, .reading = CLI_TEXT, .store = cli_store_aim, .metavar = "X,Y,Z",
     .expected = "X,Y,Z each from -1e7 to 1e7", .help = "the point the eye looks at, other than the eye"},
    {.name = "--up", .commands = PICTURE, .reading = CLI_TEXT, .store = cli_store_up, .metavar = "x|y|z|X,Y,Z",
     .expected = "x, y, z or X,Y,Z each from -1e7 to 1e7",
     .help = "x, y or z: the world axis that is up in the external views,\nthe layout and the camera inside (default y); with --eye and\n"
             "--aim, that axis or any direction X,Y,Z (default 0,1,0,\nor 1,0,0 looking up or down)",
     .variant = {{CLI_FLY | CLI_VIEW, "x|y|z", "the world axis that is up for the camera inside, the layout\nand the external views (default y)"}}},
    {.name = "--fov", .commands = DRAWING, .reading = CLI_DECIMAL, .lo = 1, .hi = 179, .offset = OFFSET(fovy), .metavar = "DEG",
     .expected = "degrees from 1 to 179", .help = "vertical field of view (default 90)"},
    {.name = "--layout", .commands = CLI_RENDER | CLI_FLY, .reading = CLI_FLAG, .offset = OFFSET(layout),
     .help = "render the layout window instead", .variant = {{CLI_FLY, NULL, "write the layout window's frames instead"}}},
    /* the style and the mesh */
    {.name = "--preset", .commands = CLI_EVERY, .reading = CLI_WORD, .store = cli_store_preset, .metavar = "default|seed",
     .help = "seed reproduces the thesis program"},
    {.name = "--sides", .commands = CLI_EVERY, .reading = CLI_WHOLE, .lo = TG_MIN_SIDES, .hi = TG_MAX_SIDES, .offset = OFFSET(sides),
     .metavar = "N", .expected = "a whole number from " CLI_STR(TG_MIN_SIDES) " to " CLI_STR(TG_MAX_SIDES),
     .help = "sides of each ring, " CLI_STR(TG_MIN_SIDES) " to " CLI_STR(TG_MAX_SIDES) " (default 360, fewer for a large resampled tree)"},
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
    {.name = "--caps", .commands = CLI_EVERY, .reading = CLI_WORD, .offset = OFFSET(caps), .metavar = "off|on|flat|round",
     .help = "close the tube's open ends: a flat disc or a round dome\n(on: round); ends where paths meet stay open (default off)"},
    {.name = "--junctions", .commands = CLI_EVERY, .reading = CLI_SWITCH, .offset = OFFSET(junctions), .metavar = "on|off",
     .help = "join a tree's tubes where they meet, one piece of wall\na junction (default on; the auto geometry only)"},
    {.name = "--background", .commands = PICTURE, .reading = CLI_TEXT, .store = cli_store_background, .metavar = "R,G,B",
     .expected = "R,G,B from 0 to 1",
     .help = "0 to 1 each, --layout images too (not with the wireframe,\ndepth, overdraw or facing stage, whose backgrounds are\nfixed)",
     .variant = {{CLI_EXPLAIN, NULL, "0 to 1 each (not with the wireframe, depth, overdraw or\nfacing stage, whose backgrounds are fixed)"},
                 {CLI_VIEW, NULL, "0 to 1 each"}}},
    {.name = "--stage", .commands = DRAWING, .reading = CLI_WORD, .also = "final", .store = cli_store_stage,
     .metavar = "wireframe|depth|normals|flat|unlit|overdraw|facing",
     .help = "one pipeline stage\n(facing: white where the wall's outer side faces the eye,\nred where its inner side does)"},
    {.name = "--fill-rule", .commands = DRAWING, .reading = CLI_WORD, .store = cli_store_fill_rule, .metavar = "top-left|none",
     .help = "none draws shared edges twice (a classroom exercise)"},
    /* the machine */
    {.name = "--threads", .commands = CLI_EVERY, .reading = CLI_WHOLE, .lo = 1, .hi = TG_MAX_THREADS, .offset = OFFSET(threads),
     .metavar = "N", .expected = "a count from 1 to " CLI_STR(TG_MAX_THREADS),
     .help = "worker threads, 1 to " CLI_STR(TG_MAX_THREADS) " (images are identical for any N)",
     .variant = {{CLI_FLY, NULL, "frames drawn at once, one per thread (default: one per\nprocessor, at most " CLI_STR(TG_MAX_THREADS) ")"},
                 {CLI_EXPORT | CLI_INFO, NULL,
                  "worker threads building the mesh, 1 to " CLI_STR(TG_MAX_THREADS) " (the same\nmesh for any N)"}}},
    {.name = "--max-memory", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = cli_store_max_memory, .metavar = "SIZE",
     .expected = "a size such as 512M or 8G, of at least 1M",
     .help = "refuse a job needing more (512M, 8G; default 3/4 of the memory)"},
    {.name = "--pipeline", .commands = PICTURE, .reading = CLI_WORD, .store = cli_store_pipeline, .metavar = "reference|fast",
     .help = "reference draws one triangle at a time through the\nstage files alone (docs/pipeline.md); the same image (default fast)",
     .variant = {{CLI_EXPLAIN, NULL, "the path that draws (the same records either way)"},
                 {CLI_VIEW, NULL, "the path that draws (R switches it in the window)"}}},
    /* text files */
    {.name = "--path-column", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = cli_store_path_column, .metavar = "NAME",
     .help = "a text file's column of path ids: a new value starts a\nnew path"},
    /* VTK files */
    {.name = "--radius-array", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = cli_store_radius_array, .metavar = "NAME",
     .help = "a VTK file's point array giving the radius (default:\nMaximumInscribedSphereRadius or Radius)"},
    {.name = "--radius", .commands = CLI_EVERY, .reading = CLI_DECIMAL, .lo = 1e-9, .hi = TG_MAX_COORD, .offset = OFFSET(radius),
     .metavar = "R", .expected = "a radius above 0 and at most 1e7", .help = "a VTK file's radius everywhere (files with no radius array)"},
    /* SimVascular paths */
    {.name = "--contours", .commands = CLI_EVERY, .reading = CLI_TEXT, .store = cli_store_contours, .metavar = "FILE.ctgr",
     .help = "a SimVascular path's contour group giving its radius\n(default: NAME.ctgr beside NAME.pth)"},
    /* colouring by a value */
    {.name = "--color-by", .commands = MESH, .reading = CLI_TEXT, .store = cli_store_color_by, .metavar = "NAME",
     .help = "colour each row by radius, distance (along its path) or a\npoint array of a VTK file (NAME:K its component K; the\n"
             "length by default; any case if only one array matches)"},
    {.name = "--colormap", .commands = MESH, .reading = CLI_WORD, .offset = OFFSET(colormap),
     .metavar = "viridis|magma|inferno|plasma|cividis|grey", .help = "the colours of --color-by, low to high (default viridis)"},
    {.name = "--range", .commands = MESH, .reading = CLI_TEXT, .store = cli_store_range, .metavar = "LO:HI",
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

/* The commands, in the order 3dgen --help lists them, with how their
 * help starts and ends (help.c writes the options between). */
static const cli_command COMMANDS[] = {
    {.name = "view", .bit = CLI_VIEW, .file_optional = 1, .usage = "usage: 3dgen [view] [FILE] [options]",
     .notes = "Opens the main window and the layout window; with no FILE, the built-in\n"
              "digestive model. Press H in the window for the keys.\n"},
    {.name = "render", .bit = CLI_RENDER, .usage = "usage: 3dgen render FILE -o OUT.png [options]",
     .notes = "With --stage overdraw it also prints how many pixels received 0, 1, 2 and 3 or more fragments.\n"},
    {.name = "fly", .bit = CLI_FLY, .usage = "usage: 3dgen fly FILE -o DIR [options]",
     .notes = "Frames are DIR/frame-00001.png, ... (DIR is made if missing; older frames in it\n"
              "outside this run's are left, with a note); ffmpeg -framerate 30 -i DIR/frame-%05d.png fly.mp4\n"
              "makes a video of them.\n"},
    {.name = "export", .bit = CLI_EXPORT, .usage = "usage: 3dgen export FILE -o OUT.obj|OUT.ply|OUT.stl [options]",
     .notes = "OBJ with normals, binary PLY with per-vertex colours, binary STL.\n"},
    {.name = "info", .bit = CLI_INFO, .usage = "usage: 3dgen info FILE [options]",
     .notes = "Says what the file holds (rows, paths, bounds, length, radii) and the mesh it makes.\n"},
    {.name = "explain", .bit = CLI_EXPLAIN, .usage = "usage: 3dgen explain FILE --pixel X,Y [--pixel X,Y ...] [--json] [options]",
     .notes = "Follows the pixel at X,Y (from the top-left of the image, as in the PNG) through every\n"
              "stage: the triangle, its vertices in object, eye, clip, device and window coordinates,\n"
              "the snapped values, clipping, edge functions and the fill rule, lighting terms, the\n"
              "depth test and the colour written. Several --pixel are followed in one render and\n"
              "reported in the order given: text reports separated by a blank line, or with --json\n"
              "an array of the objects, one a line. A number with no value (the divide by w of a\n"
              "vertex with w = 0) is printed as 'undefined (w = 0)', and in JSON as null beside\n"
              "NAME_undefined giving the reason.\n"},
};

const cli_command *cli_commands_table(size_t *count)
{
    *count = sizeof COMMANDS / sizeof COMMANDS[0];
    return COMMANDS;
}

const cli_command *cli_find_command(const char *name)
{
    for (size_t i = 0; i < sizeof COMMANDS / sizeof COMMANDS[0]; i++)
        if (!strcmp(COMMANDS[i].name, name)) return &COMMANDS[i];
    return NULL;
}
