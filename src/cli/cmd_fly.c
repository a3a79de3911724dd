/* 3dgen fly FILE -o DIR: the internal flythrough as numbered PNG frames.
 *
 * The eye moves along a route (3dgen/tree.h: by default from the root to
 * the farthest end point, through the junctions of a network; --route A:B
 * another; --path N one path alone) from its first row to its
 * second-to-last, aiming one row ahead, --per-row frames per row (the camera
 * glides between rows rather than jumping). Frame f (1-based) has its eye
 * (f - 1) / per-row rows along the route, so frame 1 is `render --at 1`, and
 * --frames A:B renders a sub-range with the same numbering, to split a long
 * flythrough across processes. --every N keeps every N-th frame.
 *
 * Frames are independent, so --threads N (default: one per processor) runs
 * N frame workers, each with its own framebuffer and context, drawing a
 * frame on its own thread and writing it: no thread waits for another, and
 * encoding is spread over the cores as well as drawing (a 500x500 frame
 * inside the tract takes about as long to draw on one thread as to encode).
 * A frame's image does not depend on which worker drew it. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "3dgen/image.h"
#include "cli.h"

/* zlib level 1 without row filters (src/io/png.c): the fastest writing that
 * still compresses a frame about ten times. */
#define PNG_LEVEL 1
#define MAX_WORKERS TG_MAX_THREADS

/* What the workers share. Frames are handed out in order under the lock;
 * after a failure none is started, and the failure of the lowest frame is
 * the one reported. */
typedef struct flight {
    const cli_options *o;
    const tg_scene *scene;
    const tg_style *style;
    const tg_temp_hook *hook;
    const tg_legend *legend;  /* --legend: drawn over every frame; NULL */
    tg_view view;
    long next, last, written, wanted;
    int failed;
    long failed_frame;
    char error[700];
    pthread_mutex_t lock;
} flight;

/* The next frame to draw, or 0 when there is none (or a frame failed). */
static long claim_frame(flight *fl)
{
    pthread_mutex_lock(&fl->lock);
    long f = !fl->failed && fl->next <= fl->last ? fl->next : 0;
    if (f) fl->next += fl->o->every;
    pthread_mutex_unlock(&fl->lock);
    return f;
}

static void report(flight *fl, long f, const char *error)
{
    pthread_mutex_lock(&fl->lock);
    if (error) {
        if (!fl->failed || f < fl->failed_frame) {
            snprintf(fl->error, sizeof fl->error, "%s", error);
            fl->failed_frame = f;
        }
        fl->failed = 1;
    } else {
        fl->written++;
        if (fl->written == fl->wanted || fl->written % (fl->wanted / 100 + 1) == 0)  /* a hundred updates at most */
            fprintf(stderr, "\r3dgen fly: frame %ld (%ld of %ld)", f, fl->written, fl->wanted);
    }
    pthread_mutex_unlock(&fl->lock);
}

/* Draws and writes frame f; NULL, or what went wrong. */
static const char *fly_frame(flight *fl, tg_context *ctx, long f, char *err, size_t n)
{
    tg_view view = fl->view;
    view.at = (double)(f - 1) / fl->o->per_row;
    if (fl->o->layout) tg_render_layout(ctx, fl->scene, &view, fl->style, cli_layout_background(fl->o));
    else if (tg_render_main(ctx, fl->scene, &view, fl->style) != 0) return "out of memory while rendering";
    if (fl->legend) tg_legend_draw(ctx->fb, fl->legend);
    char name[4200];
    snprintf(name, sizeof name, "%s/frame-%05ld.png", fl->o->output, f);
    const tg_framebuffer *fb = ctx->fb;
    return tg_png_write_with(name, fb->color, fb->width, fb->height, PNG_LEVEL, fl->hook, err, n) != 0 ? err : NULL;
}

static void *fly_worker(void *arg)
{
    flight *fl = arg;
    tg_framebuffer fb;
    if (tg_framebuffer_init_with(&fb, fl->o->width, fl->o->height, cli_allocator(fl->o)) != 0) {
        report(fl, 0, "out of memory for a framebuffer");  /* 0: before any frame, so it is the one reported */
        return NULL;
    }
    tg_context ctx;
    tg_context_init(&ctx, &fb);  /* one thread: the frame is this worker's alone */
    for (long f; (f = claim_frame(fl)) != 0;) {
        char err[600];
        report(fl, f, fly_frame(fl, &ctx, f, err, sizeof err));
    }
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    return NULL;
}

/* Runs the workers, the caller's thread being one of them. */
static void fly_all(flight *fl, int workers)
{
    pthread_t threads[MAX_WORKERS];
    int started = 0;
    while (started < workers - 1 && pthread_create(&threads[started], NULL, fly_worker, fl) == 0) started++;
    fly_worker(fl);
    for (int i = 0; i < started; i++) pthread_join(threads[i], NULL);
}

/* Which way through a network the frames go, before they are drawn. */
static void say_route(const cli_way *w)
{
    const tg_route *r = &w->route;
    fprintf(stderr, "3dgen fly: following %s to %s (%zu rows, %zu piece%s; 3dgen info lists the end points for --route A:B)\n",
            w->tree.nodes[r->from].name, w->tree.nodes[r->to].name, r->row_count, r->piece_count, r->piece_count == 1 ? "" : "s");
}

static double seconds_now(void)
{
    struct timespec t;
    timespec_get(&t, TIME_UTC);  /* C11; the wall clock is enough for a progress report */
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

int cmd_fly(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "fly", argc, argv, 2) != 0) return EXIT_USAGE;
    if (o.help) {
        cli_help(&o);
        return EXIT_OK;
    }
    if (!o.output) {
        cli_usage_error(&o, "expected -o DIR, found no output directory");
        return EXIT_USAGE;
    }
    int rc = cli_check_frame_directory(&o, o.output);
    if (rc != EXIT_OK) return rc;
    tg_centreline line;
    tg_tube tube;
    cli_source src;
    if (cli_load_source(&o, &line, &tube, &src) != 0) return EXIT_INPUT;
    cli_way way;
    rc = cli_way_open(&o, &line, &way);
    long total = rc == EXIT_OK ? (long)(way.route.row_count - 2) * o.per_row + 1 : 0;
    long first = o.frames_given ? o.frame_first : 1, last = o.frames_given ? o.frame_last : total;
    if (rc == EXIT_OK && (first < 1 || last > total)) {  /* first <= last: cli_parse checked */
        fprintf(stderr, "3dgen fly: --frames: expected frames from 1 to %ld, found %ld:%ld\n", total, first, last);
        rc = EXIT_INPUT;
    }
    tg_framebuffer probe;  /* the size must fit in memory once at least */
    if (rc == EXIT_OK && tg_framebuffer_init(&probe, o.width, o.height) != 0) {
        fprintf(stderr, "3dgen fly: --size %dx%d: expected a size that fits in memory, found none\n", o.width, o.height);
        rc = EXIT_INPUT;
    } else if (rc == EXIT_OK)
        tg_framebuffer_free(&probe);
    long every = o.every;
    cli_frames run = {first, first + (last - first) / every * every, every};
    if (rc == EXIT_OK) rc = cli_make_frame_directory(&o, o.output);
    if (rc == EXIT_OK) rc = cli_check_frames(&o, o.output, &run);
    if (rc != EXIT_OK) {
        cli_way_close(&way);
        tg_tube_free(&tube);
        tg_centreline_free(&line);
        return rc;
    }
    if (line.path_count > 1 && !o.path_given) say_route(&way);
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = cli_style(&o);
    flight fl;
    memset(&fl, 0, sizeof fl);
    fl.o = &o, fl.scene = &scene, fl.style = &style, fl.hook = cli_temporaries();
    fl.legend = o.legend ? &src.legend : NULL;
    cli_view(&o, &line, &fl.view);
    fl.view.kind = TG_VIEW_INTERNAL;
    fl.view.route = &way.route;
    fl.next = first, fl.last = last, fl.wanted = (last - first) / o.every + 1;
    pthread_mutex_init(&fl.lock, NULL);
    int workers = o.threads > 0 ? o.threads : tg_cpu_count();
    if (workers > MAX_WORKERS) workers = MAX_WORKERS;
    if ((long)workers > fl.wanted) workers = (int)fl.wanted;
    double seconds = seconds_now();
    fly_all(&fl, workers);
    seconds = seconds_now() - seconds;
    pthread_mutex_destroy(&fl.lock);
    if (fl.failed) {
        fprintf(stderr, "\n3dgen fly: %s\n", fl.error);
        rc = EXIT_INPUT;
    } else
        fprintf(stderr, "\n3dgen fly: wrote %ld frames to %s in %.2f s (%.0f frames a second)\n", fl.written, o.output,
                seconds, seconds > 0 ? (double)fl.written / seconds : 0.0);
    cli_way_close(&way);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
