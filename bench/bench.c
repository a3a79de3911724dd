#define _POSIX_C_SOURCE 200809L /* clock_gettime, getrusage */
/* make bench: mesh build and frame times for the sample models, as a table
 * (or --json). Medians and 95th percentiles over --frames frames (at least
 * 50 by default) per configuration, the views of a configuration taking
 * turns; the peer comparison with Mesa's OSMesa
 * is bench/osmesa_peer.c, run by the same make target when OSMesa exists. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "3dgen/model.h"
#include "timing.h"
#include "3dgen/pages.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"

typedef struct { const char *name; tg_view view; int spin; } bench_view;

typedef struct {
    int frames, json, quick;
    const char *only;   /* --model: one model */
    const char *view;   /* --view: one view */
    tg_pipeline pipeline;  /* --pipeline reference: the reference path's times */
} bench_options;

static void run_model(const char *path, const bench_options *bo, int *first_row)
{
    tg_centreline line;
    tg_error err;
    if (tg_centreline_load(path, &line, &err) != 0) {
        fprintf(stderr, "%s\n", err.message);
        exit(1);
    }
    tg_tube_options topt = tg_tube_defaults(&line);
    tg_pool *build_pool = tg_pool_create(0);  /* the mesh is built on every core */
    topt.executor = tg_pool_executor(build_pool);
    topt.allocator = tg_large_page_allocator();  /* as 3dgen builds it */
    double builds[7];
    tg_tube tube;
    for (int i = 0; i < 7; i++) {
        double t0 = bench_now();
        if (tg_tube_build(&line, &topt, &tube, &err) != 0) exit(1);
        builds[i] = bench_now() - t0;
        if (i < 6) tg_tube_free(&tube);
    }
    double build_ms = bench_percentile(builds, 7, 0.5) * 1e3;
    tg_pool_destroy(build_pool);
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.pipeline = bo->pipeline;
    bench_view views[8];
    int nv = 0;
    tg_view v = tg_view_start();
    views[nv++] = (bench_view){"start", v, 0};
    v.at = (double)(line.paths[0].count / 2);
    views[nv++] = (bench_view){"middle", v, 0};
    views[nv++] = (bench_view){"spinning", v, 1};
    const char *ext[] = {"front", "back", "left", "right"};
    for (int k = 0; k < 4; k++) {
        tg_view e = tg_view_start();
        e.kind = (tg_view_kind)(TG_VIEW_FRONT + k);
        views[nv++] = (bench_view){ext[k], e, 0};
    }
    static const int sizes[][2] = {{500, 500}, {1920, 1080}};
    int thread_counts[2] = {1, tg_cpu_count()};
    for (int s = 0; s < (bo->quick ? 1 : 2); s++)
    for (int lod = 1; lod >= 0; lod--)
    for (int th = 0; th < (thread_counts[1] > 1 ? 2 : 1); th++) {
        style.lod = lod;
        tg_framebuffer fb;
        tg_framebuffer_init_with(&fb, sizes[s][0], sizes[s][1], tg_large_page_allocator());
        tg_context ctx;
        tg_context_init(&ctx, &fb);
        tg_pool *pool = tg_pool_create(thread_counts[th]);
        ctx.executor = tg_pool_executor(pool);
        /* The views take turns, ROUND frames each, so that a slow moment of
         * a shared machine falls on all of them alike rather than on one. */
        enum { ROUND = 5 };
        double *times[8] = {0};
        tg_frame_stats totals[8];
        for (int k = 0; k < nv; k++) {
            totals[k] = (tg_frame_stats){0, 0, 0};
            if (bo->view && strcmp(bo->view, views[k].name)) continue;
            times[k] = malloc((size_t)bo->frames * sizeof *times[k]);
            if (!times[k]) exit(1);
            tg_render_main(&ctx, &scene, &views[k].view, &style);  /* warm up */
        }
        for (int first = 0; first < bo->frames; first += ROUND)
            for (int k = 0; k < nv; k++) {
                if (!times[k]) continue;
                tg_view view = views[k].view;
                for (int f = first; f < first + ROUND && f < bo->frames; f++) {
                    if (views[k].spin) view.turn[0] = (double)(f * 7 % 360);  /* looking round from the eye */
                    double t0 = bench_now();
                    tg_render_main(&ctx, &scene, &view, &style);
                    times[k][f] = bench_now() - t0;
                    totals[k].submitted += ctx.stats.submitted, totals[k].drawn += ctx.stats.drawn;
                    totals[k].fragments += ctx.stats.fragments;
                }
            }
        for (int k = 0; k < nv; k++) {
            if (!times[k]) continue;
            double *t = times[k];
            tg_frame_stats total = totals[k];
            tg_view view = views[k].view;
            double seconds = 0;
            for (int f = 0; f < bo->frames; f++) seconds += t[f];
            double p95 = bench_percentile(t, bo->frames, 0.95) * 1e3, med = bench_percentile(t, bo->frames, 0.5) * 1e3;
            /* How far the level of detail moves the image from full detail:
             * % of pixels differing by more than 2 levels. */
            double differ = 0;
            if (lod) {
                size_t n = (size_t)fb.width * fb.height;
                uint8_t *lod_image = malloc(n * 4);
                if (!lod_image) exit(1);
                if (views[k].spin) view.turn[0] = (double)((bo->frames - 1) * 7 % 360);  /* its last frame */
                tg_render_main(&ctx, &scene, &view, &style);
                memcpy(lod_image, fb.color, n * 4);
                tg_style full = style;
                full.lod = 0;
                tg_render_main(&ctx, &scene, &view, &full);
                differ = bench_percent_off(lod_image, fb.color, n);
                free(lod_image);
            }
            struct rusage ru;
            getrusage(RUSAGE_SELF, &ru);
            /* Per second of frame time, averaged over the frames: triangles
             * submitted (after culling and level of detail), drawn (covering
             * a pixel centre), fragments (covered pixels). */
            double per_frame = (double)bo->frames;
            double sub = total.submitted / seconds / 1e6, drawn = total.drawn / seconds / 1e6, frags = total.fragments / seconds / 1e6;
            if (bo->json) {
                printf("%s{\"model\":\"%s\",\"build_ms\":%.2f,\"size\":\"%dx%d\",\"view\":\"%s\",\"lod\":%s,\"lod_differs_pct\":%.3f,\"threads\":%d,"
                       "\"median_ms\":%.3f,\"p95_ms\":%.3f,\"fps\":%.1f,\"mesh_triangles\":%zu,\"submitted_per_frame\":%.0f,"
                       "\"drawn_per_frame\":%.0f,\"fragments_per_frame\":%.0f,\"msubmitted_per_s\":%.2f,\"mdrawn_per_s\":%.2f,"
                       "\"mfragments_per_s\":%.2f,\"peak_mb\":%.1f}",
                       *first_row ? "" : ",\n", path, build_ms, fb.width, fb.height, views[k].name, lod ? "true" : "false", differ,
                       thread_counts[th], med, p95, 1e3 / med, tube.triangle_count, total.submitted / per_frame,
                       total.drawn / per_frame, total.fragments / per_frame, sub, drawn, frags, ru.ru_maxrss / 1024.0);
            } else {
                if (*first_row)
                    printf("%-22s %8s %9s %-8s %4s %7s %3s %9s %8s %7s %10s %9s %9s %9s %9s %7s\n", "model", "build ms", "size", "view",
                           "lod", "differs", "thr", "median ms", "p95 ms", "fps", "submitted", "Msub/s", "Mdrawn/s", "Mfrag/s", "frag/frame",
                           "peak MB");
                printf("%-22s %8.1f %9s %-8s %4s %6.2f%% %3d %9.2f %8.2f %7.1f %10.0f %9.1f %9.2f %9.1f %10.0f %7.1f\n", path, build_ms,
                       s ? "1920x1080" : "500x500", views[k].name, lod ? "on" : "off", differ, thread_counts[th], med, p95, 1e3 / med,
                       total.submitted / per_frame, sub, drawn, frags, total.fragments / per_frame, ru.ru_maxrss / 1024.0);
            }
            *first_row = 0;
            fflush(stdout);
            free(t);
        }
        tg_context_free(&ctx);
        tg_pool_destroy(pool);
        tg_framebuffer_free(&fb);
    }
    tg_tube_free(&tube);
    tg_centreline_free(&line);
}

int main(int argc, char **argv)
{
    bench_options bo = {50, 0, 0, NULL, NULL, TG_PIPELINE_FAST};
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json")) bo.json = 1;
        else if (!strcmp(argv[i], "--quick")) bo.quick = 1, bo.frames = 10;
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc) bo.frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--model") && i + 1 < argc) bo.only = argv[++i];
        else if (!strcmp(argv[i], "--view") && i + 1 < argc) bo.view = argv[++i];
        else if (!strcmp(argv[i], "--pipeline") && i + 1 < argc && !strcmp(argv[i + 1], "reference")) bo.pipeline = TG_PIPELINE_REFERENCE, i++;
        else if (!strcmp(argv[i], "--pipeline") && i + 1 < argc && !strcmp(argv[i + 1], "fast")) bo.pipeline = TG_PIPELINE_FAST, i++;
        else {
            fprintf(stderr, "usage: bench [--json] [--quick] [--frames N] [--model FILE] [--view NAME] [--pipeline reference|fast]\n");
            return 2;
        }
    }
    if (bo.frames < 1) bo.frames = 1;
    const char *models[] = {"data/model2.txt", "data/model3.txt", "data/digestive.txt", "data/digestive-3d.txt"};
    int first = 1;
    if (bo.json) printf("[\n");
    for (int m = 0; m < 4; m++)
        if (!bo.only || !strcmp(bo.only, models[m])) run_model(models[m], &bo, &first);
    if (bo.json) printf("\n]\n");
    return 0;
}
