#define _POSIX_C_SOURCE 200809L /* timing.h's clock_gettime */
/* make lod-sweep: how far the level of detail moves the image from full
 * detail over many views from inside the tube, not only the bench's three.
 *
 *   lod_sweep MODEL [--size WxH] [--rows N] [--yaw DEG]
 *
 * The eye at every N-th row of the first path (default: some 120 places
 * along it), looking round
 * in steps of DEG degrees (default 60), level and 60 degrees up and down.
 * For each view: the % of pixels whose colour differs by more than 2
 * levels in any channel between the default level of detail and full
 * detail (the bench's measure). Prints the worst view and the mean. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/pages.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"
#include "timing.h"

typedef struct { double worst, sum; int views; tg_view at_worst; } sweep_result;

static void sweep_view(tg_context *ctx, const tg_scene *scene, tg_style style, const tg_view *view, uint8_t *lod_image,
                       sweep_result *r)
{
    size_t pixels = (size_t)ctx->fb->width * (size_t)ctx->fb->height;
    style.lod = 1;
    tg_render_main(ctx, scene, view, &style);
    memcpy(lod_image, ctx->fb->color, 4 * pixels);
    style.lod = 0;
    tg_render_main(ctx, scene, view, &style);
    double p = bench_percent_off(lod_image, ctx->fb->color, pixels);
    r->sum += p;
    r->views++;
    if (p > r->worst || r->views == 1) r->worst = p, r->at_worst = *view;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: lod_sweep MODEL [--size WxH] [--rows N] [--yaw DEG]\n");
        return 2;
    }
    int width = 500, height = 500, rows = 0, yaw_step = 60;
    for (int a = 2; a + 1 < argc; a += 2) {
        if (!strcmp(argv[a], "--size") && sscanf(argv[a + 1], "%dx%d", &width, &height) == 2) continue;
        if (!strcmp(argv[a], "--rows") && (rows = atoi(argv[a + 1])) > 0) continue;
        if (!strcmp(argv[a], "--yaw") && (yaw_step = atoi(argv[a + 1])) > 0) continue;
        fprintf(stderr, "lod_sweep: expected --size WxH, --rows N or --yaw DEG, found '%s %s'\n", argv[a], argv[a + 1]);
        return 2;
    }
    tg_centreline line;
    tg_error err;
    if (tg_centreline_load(argv[1], &line, &err) != 0) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    tg_tube_options options = tg_tube_defaults(&line);
    options.allocator = tg_large_page_allocator();
    tg_tube tube;
    if (tg_tube_build(&line, &options, &tube, &err) != 0) {
        fprintf(stderr, "%s: %s\n", argv[1], err.message);
        return 1;
    }
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    tg_framebuffer fb;
    if (tg_framebuffer_init_with(&fb, width, height, tg_large_page_allocator()) != 0) return 1;
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    tg_pool *pool = tg_pool_create(0);
    ctx.executor = tg_pool_executor(pool);
    uint8_t *lod_image = malloc((size_t)width * (size_t)height * 4);
    if (!lod_image) return 1;
    sweep_result r = {0, 0, 0, tg_view_start()};
    size_t count = line.paths[0].count;
    if (rows == 0) rows = count / 120 > 1 ? (int)(count / 120) : 1;
    for (size_t k = 1; k + 2 < count; k += (size_t)rows)
        for (int yaw = 0; yaw < 360; yaw += yaw_step)
            for (int pitch = -60; pitch <= 60; pitch += 60) {
                tg_view view = tg_view_start();
                view.at = (double)k, view.turn[0] = yaw, view.turn[1] = pitch;
                sweep_view(&ctx, &scene, style, &view, lod_image, &r);
            }
    printf("%s %dx%d: %d inside views, worst %.2f%% of pixels more than 2 levels off "
           "(render --at %.0f --turn %.0f,%.0f), mean %.3f%%\n",
           argv[1], width, height, r.views, r.worst, r.at_worst.at + 1, r.at_worst.turn[0], r.at_worst.turn[1],
           r.views ? r.sum / r.views : 0.0);
    free(lod_image);
    tg_pool_destroy(pool);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return 0;
}
