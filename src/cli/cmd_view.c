/* 3dgen [view] [FILE]: the interactive viewer. With no file, the digestive
 * model built into the binary. Load errors, and a --route the file has not,
 * are reported before any window opens. Up and Down follow the route
 * (src/cli/route.c). */
#include <stdlib.h>
#include <string.h>

#include "../viewer/app.h"
#include "cli.h"

static int load_builtin(const cli_options *o, tg_centreline *line, tg_tube *tube, cli_source *src)
{
    size_t size;
    char *text = tg_digestive_model(0, &size);
    tg_error err;
    memset(src, 0, sizeof *src);
    if (!text || tg_centreline_parse(text, size, "built-in digestive model", line, &err) != 0) {
        fprintf(stderr, "3dgen: cannot make the built-in model\n");
        free(text);
        return -1;
    }
    free(text);
    src->colored = o->color_by != NULL;
    if (cli_color_rows(o, "built-in digestive model", line, NULL, NULL, &src->legend, &err) != 0) {
        fprintf(stderr, "%s\n", err.message);
        tg_centreline_free(line);
        return -1;
    }
    return cli_build_tube(o, line, tube, "3dgen");
}

/* The windows on the loaded model, the camera inside on the way's route. */
static int run_viewer(const cli_options *o, const tg_centreline *line, const tg_tube *tube, const cli_source *src, cli_way *way)
{
    tg_scene scene = tg_scene_make(line, tube);
    tg_app app;
    int rc = EXIT_INPUT;
    tg_pool *pool = cli_pool(o);
    if (tg_app_open(&app, &scene, cli_style(o)) == 0) {
        app.main.ctx.executor = tg_pool_executor(pool);
        app.viewer.view.up_axis = o->up_axis;
        tg_viewer_set_route(&app.viewer, &way->tree, &way->route);
        if (src->colored) tg_viewer_set_legend(&app.viewer, &src->legend);
        rc = tg_app_run(&app) == 0 ? EXIT_OK : EXIT_INPUT;
        tg_app_close(&app);
    }
    tg_pool_destroy(pool);
    return rc;
}

int cmd_view(int argc, char **argv, int first)
{
    cli_options o;
    if (cli_parse(&o, "view", argc, argv, first) != 0) return EXIT_USAGE;
    if (o.help) {
        cli_help(&o);
        return EXIT_OK;
    }
    tg_centreline line;
    tg_tube tube;
    cli_source src;
    int loaded = o.file ? cli_load_source(&o, &line, &tube, &src) : load_builtin(&o, &line, &tube, &src);
    if (loaded != 0) return EXIT_INPUT;
    cli_way way;
    int rc = cli_way_open(&o, &line, &way);
    if (rc == EXIT_OK) rc = run_viewer(&o, &line, &tube, &src, &way);
    cli_way_close(&way);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
