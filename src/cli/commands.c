/* The 3dgen command's subcommands, once: their names, the bits the option
 * table (option_table.c) marks the options each takes with, and how their
 * help starts and ends (help.c writes the options between). */
#include <stddef.h>
#include <string.h>

#include "option_table.h"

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
