/* 3dgen export FILE -o OUT.obj|.ply|.stl: the generated mesh for CAD tools. */
#include "3dgen/export.h"
#include "cli.h"

static const char EXPORT_OPTIONS[] = "-o --output --threads --preset --sides --geometry --normals --marks --radius-array --radius --contours";

int cmd_export(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "export", argc, argv, 2, EXPORT_OPTIONS) != 0) return EXIT_USAGE;
    if (o.help) {
        puts("usage: 3dgen export FILE -o OUT.obj|OUT.ply|OUT.stl [--preset default|seed] [--sides N]\n"
             "       [--geometry seed|auto] [--normals seed|smooth] [--marks on|off] [--threads N]\n"
             "       [--radius-array NAME] [--radius R]   (VTK files: which radius)\n"
             "       [--contours FILE.ctgr]   (a SimVascular path's radius)\n"
             "  OBJ with normals, binary PLY with per-vertex colours, binary STL.\n"
             "  FILE - reads standard input; -- ends the options.");
        return EXIT_OK;
    }
    if (!o.output) {
        cli_usage_error(&o, "expected -o OUT.obj, OUT.ply or OUT.stl, found no output");
        return EXIT_USAGE;
    }
    int format = tg_export_format_for(o.output);
    if (format < 0) {
        char shown[CLI_SHOWN];
        cli_usage_error(&o, "-o: expected a file name ending in .obj, .ply or .stl, found '%s'", cli_shown(o.output, shown));
        return EXIT_USAGE;
    }
    int rc = cli_check_output_file(&o, o.output);
    if (rc != EXIT_OK) return rc;
    const tg_temp_hook *hook = cli_temporaries();
    tg_centreline line;
    tg_tube tube;
    if (cli_load(&o, &line, &tube) != 0) return EXIT_INPUT;
    char err[600];
    rc = EXIT_OK;
    if (tg_export_with(o.output, (tg_export_format)format, &tube, hook, err, sizeof err) != 0) {
        fprintf(stderr, "3dgen export: %s\n", err);
        rc = EXIT_INPUT;
    }
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
