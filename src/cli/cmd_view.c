/* 3dgen [view] [FILE]: the interactive viewer. With no file, the digestive
 * model built into the binary. Load errors are reported before any window
 * opens. */
#include <stdlib.h>
#include <string.h>

#include "../viewer/app.h"
#include "cli.h"

static const char VIEW_OPTIONS[] = "FILE? --lod --preset --sides --geometry --normals --two-sided --marks --background --threads --pipeline --radius-array --radius --contours";

static int load_builtin(const cli_options *o, tg_centreline *line, tg_tube *tube)
{
    size_t size;
    char *text = tg_digestive_model(0, &size);
    tg_error err;
    if (!text || tg_centreline_parse(text, size, "built-in digestive model", line, &err) != 0) {
        fprintf(stderr, "3dgen: cannot make the built-in model\n");
        free(text);
        return -1;
    }
    free(text);
    return cli_build_tube(o, line, tube, "3dgen");
}

int cmd_view(int argc, char **argv, int first)
{
    cli_options o;
    if (cli_parse(&o, "view", argc, argv, first, VIEW_OPTIONS) != 0) return EXIT_USAGE;
    if (o.help) {
        puts("usage: 3dgen [view] [FILE] [--preset default|seed] [--sides N] [--geometry seed|auto]\n"
             "       [--normals seed|smooth] [--lod on|off] [--two-sided on|off] [--marks on|off]\n"
             "       [--background R,G,B] [--threads N]\n"
             "  FILE - reads standard input; -- ends the options.\n"
             "  Opens the main window and the layout window. With no FILE, the built-in\n"
             "  digestive model. Press H in the window for the keys. FILE may be VTK\n"
             "  (.vtk, .vtp): --radius-array NAME or --radius R choose its radius;\n"
             "  a SimVascular path (.pth): --contours FILE.ctgr or --radius R.\n"
             "  --pipeline reference|fast   the path that draws (R switches it in the window)");
        return EXIT_OK;
    }
    tg_centreline line;
    tg_tube tube;
    int loaded = o.file ? cli_load(&o, &line, &tube) : load_builtin(&o, &line, &tube);
    if (loaded != 0) return EXIT_INPUT;
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_app app;
    int rc = EXIT_INPUT;
    tg_pool *pool = cli_pool(&o);
    if (tg_app_open(&app, &scene, cli_style(&o)) == 0) {
        app.main.ctx.executor = tg_pool_executor(pool);
        rc = tg_app_run(&app) == 0 ? EXIT_OK : EXIT_INPUT;
        tg_app_close(&app);
    }
    tg_pool_destroy(pool);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
