/* 3dgen: subcommands in the manner of git. */
#include <string.h>

#include "cli.h"

static void usage(FILE *f)
{
    fputs("usage: 3dgen <command> [options]\n"
          "  [view] [FILE]            the interactive viewer (no FILE: the built-in digestive model)\n"
          "  render FILE -o OUT.png   render one image (main or layout window, or a pipeline stage)\n"
          "  fly FILE -o DIR          the internal flythrough as numbered PNG frames\n"
          "  export FILE -o OUT       the mesh as .obj (normals), .ply (colours) or .stl\n"
          "  info FILE                rows, paths, bounds, length, radii, mesh size\n"
          "  explain FILE --pixel X,Y follow one pixel through every stage of the pipeline\n"
          "  --version                print the version\n"
          "FILE is a centreline: text (x y z radius ...), VTK legacy .vtk, VTK XML .vtp,\n"
          "SimVascular path .pth or 3D Slicer markups curve .mrk.json.\n"
          "FILE may be - for standard input; -- ends the options (for a file name that starts with a dash).\n"
          "Every command takes --max-memory SIZE (512M, 8G; default three quarters of the\n"
          "memory): a job that would need more is refused before it takes any.\n"
          "Run '3dgen <command> --help' for a command's options.\n",
          f);
}

int main(int argc, char **argv)
{
    if (argc < 2) return cmd_view(argc, argv, 1);
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--version")) {
        printf("3dgen %s\n", tg_version());
        return EXIT_OK;
    }
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        usage(stdout);
        return EXIT_OK;
    }
    if (!strcmp(cmd, "render")) return cmd_render(argc, argv);
    if (!strcmp(cmd, "info")) return cmd_info(argc, argv);
    if (!strcmp(cmd, "fly")) return cmd_fly(argc, argv);
    if (!strcmp(cmd, "export")) return cmd_export(argc, argv);
    if (!strcmp(cmd, "view")) return cmd_view(argc, argv, 2);
    if (!strcmp(cmd, "explain")) return cmd_explain(argc, argv);
    /* `3dgen FILE` opens the viewer (and reports a file that will not load);
     * so do `3dgen -` (standard input) and `3dgen -- FILE`. */
    if (!strcmp(cmd, "-") || !strcmp(cmd, "--")) return cmd_view(argc, argv, 1);
    if (cmd[0] != '-') {
        FILE *f = fopen(cmd, "rb");
        if (f) fclose(f);
        if (f || strchr(cmd, '.') || strchr(cmd, '/')) return cmd_view(argc, argv, 1);
    }
    char shown[CLI_SHOWN];
    fprintf(stderr, "3dgen: unknown command '%s' (expected view, render, fly, export, info, explain or a model file; see 3dgen --help)\n",
            cli_shown(cmd, shown));
    return EXIT_USAGE;
}
