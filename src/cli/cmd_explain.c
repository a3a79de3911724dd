/* 3dgen explain FILE --pixel X,Y... [camera options]: pixels' journeys. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* Every --pixel inside the image; else the message for the first outside. */
static int pixels_inside(const cli_options *o)
{
    for (size_t i = 0; i < o->pixel_count; i++)
        if (o->pixel[i].x >= o->width || o->pixel[i].row >= o->height) {
            cli_usage_error(o, "--pixel: expected X from 0 to %d and Y from 0 to %d, found %d,%d", o->width - 1, o->height - 1,
                            o->pixel[i].x, o->pixel[i].row);
            return 0;
        }
    return 1;
}

int cmd_explain(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "explain", argc, argv, 2) != 0) return EXIT_USAGE;
    if (o.help) {
        cli_help(&o);
        return EXIT_OK;
    }
    if (o.pixel_count == 0) {
        cli_usage_error(&o, "expected --pixel X,Y, found none");
        return EXIT_USAGE;
    }
    if (!pixels_inside(&o)) return EXIT_USAGE;
    tg_centreline line;
    tg_tube tube;
    if (cli_load(&o, &line, &tube) != 0) return EXIT_INPUT;
    int rc;
    tg_view view;
    cli_way way;
    rc = cli_view_on_way(&o, &line, &way, &view);
    if (rc == EXIT_OK) {
        tg_scene scene = tg_scene_make(&line, &tube);
        tg_style style = cli_style(&o);
        tg_pool *pool = cli_pool(&o);
        if (tg_explain(&scene, &view, &style, o.width, o.height, o.pixel, o.pixel_count, o.json, stdout,
                       tg_pool_executor(pool)) != 0) {
            fprintf(stderr, "3dgen explain: out of memory\n");
            rc = EXIT_INPUT;
        }
        tg_pool_destroy(pool);
    }
    cli_way_close(&way);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
