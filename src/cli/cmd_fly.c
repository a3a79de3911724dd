/* 3dgen fly FILE -o DIR: the internal flythrough as numbered PNG frames.
 *
 * The eye moves along the centreline of a path from its first row to its
 * second-to-last, aiming one row ahead, --per-row frames per row (the camera
 * glides between rows rather than jumping). Frame f (1-based) has its eye
 * (f - 1) / per-row rows along the path, so frame 1 is `render --at 1`, and
 * --frames A:B renders a sub-range with the same numbering, to split a long
 * flythrough across processes. --every N keeps every N-th frame. */
#include <stdio.h>
#include <string.h>

#include "3dgen/image.h"
#include "cli.h"

/* zlib level 1 without row filters (src/io/png.c): the fastest writing that
 * still compresses a frame about ten times. */
#define PNG_LEVEL 1

static const char FLY_OPTIONS[] =
    "-o --output --size --look --zoom --rotate --fov --lod --preset --sides --geometry --normals --two-sided --marks "
    "--background --stage --fill-rule --per-row --every --frames --path --threads --layout";

static void fly_help(void)
{
    puts("usage: 3dgen fly FILE -o DIR [options]\n"
         "  --per-row N     frames per row of the centreline (default 8)\n"
         "  --every N       keep every N-th frame (default 1: all)\n"
         "  --frames A:B    only frames A to B (numbering unchanged), to split the work\n"
         "  --path P        which path of a network to fly (default 1)\n"
         "  --layout        write the layout window's frames instead\n"
         "  and the image options of 3dgen render (--size, --look, --zoom, --preset, --stage, ...)\n"
         "Frames are DIR/frame-00001.png, ...; ffmpeg -framerate 30 -i DIR/frame-%05d.png fly.mp4\n"
         "makes a video of them.");
}

int cmd_fly(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "fly", argc, argv, 2, FLY_OPTIONS) != 0) return EXIT_USAGE;
    if (o.help) {
        fly_help();
        return EXIT_OK;
    }
    if (!o.output) {
        cli_usage_error(&o, "expected -o DIR, found no output directory");
        return EXIT_USAGE;
    }
    int rc = cli_check_directory(&o, o.output);
    if (rc != EXIT_OK) return rc;
    tg_centreline line;
    tg_tube tube;
    if (cli_load(&o, &line, &tube) != 0) return EXIT_INPUT;
    rc = EXIT_OK;
    if ((size_t)o.path > line.path_count) {
        fprintf(stderr, "3dgen fly: --path %d: expected a path from 1 to %zu\n", o.path, line.path_count);
        rc = EXIT_INPUT;
    }
    const tg_path *path = rc == EXIT_OK ? &line.paths[o.path - 1] : NULL;
    long total = path ? (long)(path->count - 2) * o.per_row + 1 : 0;
    long first = o.frames_given ? o.frame_first : 1, last = o.frames_given ? o.frame_last : total;
    if (rc == EXIT_OK && (first > total || last > total)) {
        fprintf(stderr, "3dgen fly: --frames %ld:%ld: expected frames from 1 to %ld\n", first, last, total);
        rc = EXIT_INPUT;
    }
    tg_framebuffer fb;
    if (rc == EXIT_OK && tg_framebuffer_init(&fb, o.width, o.height) != 0) {
        fprintf(stderr, "3dgen fly: --size %dx%d: expected a size that fits in memory, found none\n", o.width, o.height);
        rc = EXIT_INPUT;
    }
    if (rc != EXIT_OK) {
        tg_tube_free(&tube);
        tg_centreline_free(&line);
        return rc;
    }
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = cli_style(&o);
    tg_view view;
    cli_view(&o, &line, &view);
    view.kind = TG_VIEW_INTERNAL;
    view.path = (size_t)o.path - 1;
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    tg_pool *pool = cli_pool(&o);
    ctx.executor = tg_pool_executor(pool);
    /* Each frame is encoded on a writer thread while the next is drawn. */
    tg_png_queue *queue = tg_png_queue_create(fb.width, fb.height, PNG_LEVEL);
    long written = 0, wanted = (last - first) / o.every + 1;
    for (long f = first; f <= last && rc == EXIT_OK; f += o.every) {
        view.at = (double)(f - 1) / o.per_row;
        if (o.layout) tg_render_layout(&ctx, &scene, &view);
        else if (tg_render_main(&ctx, &scene, &view, &style) != 0) {
            fprintf(stderr, "\n3dgen fly: out of memory while rendering\n");
            rc = EXIT_INPUT;
            break;
        }
        char name[4200], err[600];
        snprintf(name, sizeof name, "%s/frame-%05ld.png", o.output, f);
        int w = queue ? tg_png_queue_put(queue, name, fb.color, err, sizeof err)
                      : tg_png_write(name, fb.color, fb.width, fb.height, PNG_LEVEL, err, sizeof err);
        if (w != 0) {
            fprintf(stderr, "\n3dgen fly: %s\n", err);
            rc = EXIT_INPUT;
            break;
        }
        written++;
        if (written == wanted || written % (wanted / 100 + 1) == 0)  /* a hundred updates at most */
            fprintf(stderr, "\r3dgen fly: frame %ld (%ld of %ld)", f, written, wanted);
    }
    if (queue) {
        char err[600];
        if (tg_png_queue_finish(queue, err, sizeof err) != 0 && rc == EXIT_OK) {
            fprintf(stderr, "\n3dgen fly: %s\n", err);
            rc = EXIT_INPUT;
            written--;  /* the last frame handed over was not written */
        }
    }
    if (rc == EXIT_OK) fprintf(stderr, "\n3dgen fly: wrote %ld frames to %s\n", written, o.output);
    tg_context_free(&ctx);
    tg_pool_destroy(pool);
    tg_framebuffer_free(&fb);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
