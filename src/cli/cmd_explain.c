/* 3dgen explain FILE --pixel X,Y [camera options]: one pixel's journey. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char EXPLAIN_OPTIONS[] =
    "--pixel --json --size --at --turn --look --view --zoom --rotate --eye --aim --up --fov --lod --preset --sides --geometry "
    "--normals --two-sided --marks --background --stage --fill-rule --threads";

int cmd_explain(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "explain", argc, argv, 2, EXPLAIN_OPTIONS) != 0) return EXIT_USAGE;
    if (o.help) {
        puts("usage: 3dgen explain FILE --pixel X,Y [--json] [options]\n"
             "  options as in 3dgen render: --size --at --turn --look --view --zoom --rotate --eye --aim --up\n"
             "  --fov --lod --preset --sides --geometry --normals --two-sided --marks --background --stage\n"
             "  --fill-rule --threads. FILE - reads standard input; -- ends the options.\n"
             "  Follows the pixel at X,Y (from the top-left of the image, as in the PNG) through every\n"
             "  stage: the triangle, its vertices in object, eye, clip, device and window coordinates,\n"
             "  the snapped values, clipping, edge functions and the fill rule, lighting terms, the\n"
             "  depth test and the colour written.");
        return EXIT_OK;
    }
    if (!o.pixel_given) {
        cli_usage_error(&o, "expected --pixel X,Y, found none");
        return EXIT_USAGE;
    }
    if (o.pixel[0] >= o.width || o.pixel[1] >= o.height) {
        cli_usage_error(&o, "--pixel: expected X from 0 to %d and Y from 0 to %d, found %d,%d", o.width - 1, o.height - 1,
                        o.pixel[0], o.pixel[1]);
        return EXIT_USAGE;
    }
    tg_centreline line;
    tg_tube tube;
    if (cli_load(&o, &line, &tube) != 0) return EXIT_INPUT;
    int rc = EXIT_OK;
    tg_view view;
    if (cli_view(&o, &line, &view) != 0) rc = EXIT_INPUT;
    if (rc == EXIT_OK) {
        tg_scene scene = tg_scene_make(&line, &tube);
        tg_style style = cli_style(&o);
        tg_pool *pool = cli_pool(&o);
        if (tg_explain(&scene, &view, &style, o.width, o.height, o.pixel[0], o.pixel[1], o.json, stdout,
                       tg_pool_executor(pool)) != 0) {
            fprintf(stderr, "3dgen explain: out of memory\n");
            rc = EXIT_INPUT;
        }
        tg_pool_destroy(pool);
    }
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
