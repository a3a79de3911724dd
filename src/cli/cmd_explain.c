/* 3dgen explain FILE --pixel X,Y... [camera options]: pixels' journeys. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char EXPLAIN_OPTIONS[] =
    "--pixel --json --size --at --turn --look --view --zoom --rotate --eye --aim --up --fov --lod --preset --sides --geometry "
    "--normals --two-sided --marks --background --stage --fill-rule --threads --pipeline --radius-array --radius --contours";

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
    if (cli_parse(&o, "explain", argc, argv, 2, EXPLAIN_OPTIONS) != 0) return EXIT_USAGE;
    if (o.help) {
        printf("usage: 3dgen explain FILE --pixel X,Y [--pixel X,Y ...] [--json] [options]\n"
               "  options as in 3dgen render: --size --at --turn --look --view --zoom --rotate --eye --aim --up\n"
               "  --fov --lod --preset --sides --geometry --normals --two-sided --marks --background --stage\n"
               "  --fill-rule --threads --pipeline --radius-array --radius --contours. FILE - reads standard input;\n"
               "  -- ends the options.\n"
               "  Follows the pixel at X,Y (from the top-left of the image, as in the PNG) through every\n"
               "  stage: the triangle, its vertices in object, eye, clip, device and window coordinates,\n"
               "  the snapped values, clipping, edge functions and the fill rule, lighting terms, the\n"
               "  depth test and the colour written.\n"
               "  Several --pixel (up to %d) are followed in one render and reported in the order given:\n"
               "  text reports separated by a blank line, or with --json an array of the objects, one a line.\n"
               "  A number with no value (the divide by w of a vertex with w = 0) is printed as\n"
               "  'undefined (w = 0)', and in JSON as null beside NAME_undefined giving the reason.\n"
               "  --pipeline reference|fast   the path that draws (the same records either way)\n",
               CLI_MAX_PIXELS);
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
    int rc = EXIT_OK;
    tg_view view;
    if (cli_view(&o, &line, &view) != 0) rc = EXIT_INPUT;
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
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
