/* determinism: prints SHA-256 hashes of every stage of a set of golden views,
 * for `make check-determinism`, which builds this one file with many
 * compilers, C libraries and CPUs (and runs it with several thread counts)
 * and requires the same output everywhere: one expected list,
 * tests/golden/determinism.txt, never one per platform.
 *
 * Per view: "vertex" (clip coordinates, as float bits), "snapped" (fixed-point
 * window positions), "coverage" (fragments per pixel), "depth" (the z-buffer)
 * and "colour" (the image) of the reference path (--pipeline reference), and
 * "fast-depth" and "fast-colour" of the default fast path as users run it,
 * which must equal the reference path's. The first line that differs names the stage
 * where two platforms part. Uses only the core and the thread pool, so it
 * cross-compiles without libpng. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"
#include "3dgen/sha256.h"
#include "../src/render/internal.h"  /* tg_probe_vertices */

enum { SIZE = 160, SIDES = 90 };

static void hash_line(const char *name, const char *stage, const void *data, size_t size)
{
    char hex[65];
    tg_sha256_hex(data, size, hex);
    printf("%s %s %s\n", name, stage, hex);
}

/* Bytes in a fixed order: little-endian whatever the CPU. */
static unsigned char *le32(const void *words, size_t count)
{
    const uint32_t *w = words;
    unsigned char *b = malloc(count * 4);
    for (size_t i = 0; i < count; i++)
        for (int k = 0; k < 4; k++) b[4 * i + (size_t)k] = (unsigned char)(w[i] >> (8 * k));
    return b;
}

/* The image and depth buffer of the fast path as users run it: no
 * overdraw counter (which would switch off the hot span loops and the
 * occlusion culling), wide lanes where the processor has them. */
static void render_fast(const tg_scene *scene, const tg_view *view, const tg_style *style, tg_executor ex,
                        tg_framebuffer *fb)
{
    tg_style fast = *style;
    fast.pipeline = TG_PIPELINE_FAST;
    if (tg_framebuffer_init(fb, SIZE, SIZE) != 0) exit(1);
    if (style->stage == TG_STAGE_OVERDRAW && tg_framebuffer_count_overdraw(fb) != 0) exit(1);
    tg_context ctx;
    tg_context_init(&ctx, fb);
    ctx.executor = ex;
    if (tg_render_main(&ctx, scene, view, &fast) != 0) exit(1);
    tg_context_free(&ctx);
}

/* Per view: the reference path's coverage, depth and colour (with the
 * overdraw counter, which only it may carry without changing its work),
 * then the fast path's depth and colour, which must be the same bytes
 * (exit 1 otherwise), then the vertex stage's clip and snapped values. */
static void check_view(const char *name, const tg_scene *scene, const tg_view *view, const tg_style *style, tg_executor ex)
{
    tg_framebuffer fb, fast;
    if (tg_framebuffer_init(&fb, SIZE, SIZE) != 0 || tg_framebuffer_count_overdraw(&fb) != 0) exit(1);
    tg_style reference = *style;
    reference.pipeline = TG_PIPELINE_REFERENCE;
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    ctx.executor = ex;
    if (tg_render_main(&ctx, scene, view, &reference) != 0) exit(1);
    size_t nv = scene->tube->vertex_count, np = (size_t)SIZE * SIZE;
    /* The depth and coverage of the render; the stage views replace the colours,
     * so the vertex probe runs after it with the same matrices. */
    unsigned char *b = le32(fb.overdraw, np);
    hash_line(name, "coverage", b, np * 4);
    free(b);
    b = le32(fb.depth, np);
    hash_line(name, "depth", b, np * 4);
    free(b);
    hash_line(name, "colour", fb.color, np * 4);
    render_fast(scene, view, style, ex, &fast);
    b = le32(fast.depth, np);
    hash_line(name, "fast-depth", b, np * 4);
    free(b);
    hash_line(name, "fast-colour", fast.color, np * 4);
    if (memcmp(fast.depth, fb.depth, np * 4) != 0 || memcmp(fast.color, fb.color, np * 4) != 0) {
        fprintf(stderr, "%s: the fast path's image or depth differs from the reference path's\n", name);
        exit(1);
    }
    tg_framebuffer_free(&fast);
    float *clip = malloc(nv * 4 * sizeof *clip);
    int32_t *snapped = malloc(nv * 2 * sizeof *snapped);
    if (!clip || !snapped || tg_probe_vertices(&ctx, &scene->tube->mesh, clip, snapped) != 0) exit(1);
    b = le32(clip, nv * 4);
    hash_line(name, "vertex", b, nv * 16);
    free(b);
    b = le32(snapped, nv * 2);
    hash_line(name, "snapped", b, nv * 8);
    free(b);
    free(clip);
    free(snapped);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
}

int main(int argc, char **argv)
{
    int threads = argc > 2 && !strcmp(argv[1], "--threads") ? atoi(argv[2]) : 1;
    tg_pool *pool = tg_pool_create(threads);
    tg_executor ex = tg_pool_executor(pool);
    static const char *models[] = {"data/model2.txt", "data/model3.txt", "data/digestive-3d.txt"};
    static const char *views[] = {"at1", "at4", "back", "front", "left", "right"};
    for (int m = 0; m < 3; m++) {
        tg_centreline line;
        tg_error err;
        if (tg_centreline_load(models[m], &line, &err) != 0) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        for (int p = 0; p < 2; p++) {
            tg_preset preset = p ? TG_PRESET_SEED : TG_PRESET_DEFAULT;
            tg_tube_options o = tg_preset_tube_options(preset, &line);
            o.sides = m == 2 ? 12 : SIDES;
            tg_tube tube;
            if (tg_tube_build(&line, &o, &tube, &err) != 0) return 1;
            tg_scene scene = tg_scene_make(&line, &tube);
            for (int v = 0; v < 6; v++) {
                tg_view view = tg_view_start();
                if (v == 1) view.at = 3;
                if (v == 2) view.look_back = 1;
                if (v >= 3) view.kind = (tg_view_kind)(TG_VIEW_FRONT + (v - 3 == 0 ? 0 : v - 2));
                if (v == 5) view.rotate[1] = 30, view.zoom = 1.5;
                tg_style style = tg_style_for(preset);
                char name[128];
                snprintf(name, sizeof name, "%s:%s:%s", models[m] + 5, p ? "seed" : "default", views[v]);
                check_view(name, &scene, &view, &style, ex);
            }
            for (int v = 0; v < 2 && p == 0; v++) {  /* full detail: the wall drawn as grids (tg_draw_grid_part) */
                tg_view view = tg_view_start();
                if (v == 1) view.kind = TG_VIEW_LEFT;
                tg_style style = tg_style_for(preset);
                style.lod = 0;
                char name[128];
                snprintf(name, sizeof name, "%s:default:%s-full", models[m] + 5, v ? "left" : "at1");
                check_view(name, &scene, &view, &style, ex);
            }
            if (m == 0 && p == 0) {
                static const tg_stage stages[] = {TG_STAGE_WIREFRAME, TG_STAGE_DEPTH, TG_STAGE_NORMALS, TG_STAGE_FLAT, TG_STAGE_UNLIT};
                static const char *stage_names[] = {"wireframe", "depth", "normals", "flat", "unlit"};
                for (int s = 0; s < 5; s++) {
                    tg_view view = tg_view_start();
                    view.at = 3;
                    tg_style style = tg_style_for(preset);
                    style.stage = stages[s];
                    char name[128];
                    snprintf(name, sizeof name, "model2.txt:stage-%s", stage_names[s]);
                    check_view(name, &scene, &view, &style, ex);
                }
            }
            tg_tube_free(&tube);
        }
        tg_centreline_free(&line);
    }
    tg_pool_destroy(pool);
    return 0;
}
