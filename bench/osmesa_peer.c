#define _POSIX_C_SOURCE 200809L
/* The peer comparison of make bench: the same mesh, camera, lights and size
 * drawn through Mesa's OSMesa (fixed-function OpenGL 1.x with vertex arrays,
 * as the thesis program would run today without a GPU) and through 3Dgen,
 * alternating in one run. Prints both median frame times, their ratio, and
 * how far the images differ. Built only when Debian's libosmesa6-dev is
 * installed. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "3dgen/model.h"
#include "timing.h"
#include "3dgen/pages.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"

/* The GL state 3Dgen's default preset uses (src/scene/frame.c), set on OSMesa. */
static void gl_frame(const tg_context *ctx, const tg_tube *t, tg_color bg)
{
    glViewport(0, 0, ctx->fb->width, ctx->fb->height);
    glClearColor(bg.r, bg.g, bg.b, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(ctx->projection.m);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const tg_lighting *L = &ctx->lighting;
    GLfloat pos[4] = {L->light[0].position.x, L->light[0].position.y, L->light[0].position.z, L->light[0].position.w};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);  /* eye space: loaded with the identity */
    glLoadMatrixf(ctx->modelview.m);
    GLfloat amb[4] = {L->model_ambient.r, L->model_ambient.g, L->model_ambient.b, 1};
    GLfloat dif[4] = {L->light[0].diffuse.r, L->light[0].diffuse.g, L->light[0].diffuse.b, 1};
    GLfloat spe[4] = {L->light[0].specular.r, L->light[0].specular.g, L->light[0].specular.b, 1};
    GLfloat black[4] = {0, 0, 0, 1};
    GLfloat mspe[4] = {L->material[0].specular.r, L->material[0].specular.g, L->material[0].specular.b, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, L->two_sided);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spe);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspe);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, L->material[0].shininess);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, t->positions);
    glNormalPointer(GL_FLOAT, 0, t->normals);
    glColorPointer(4, GL_FLOAT, 0, t->colors);
    glDrawElements(GL_TRIANGLES, (GLsizei)(3 * t->triangle_count), GL_UNSIGNED_INT, t->indices);
    glFinish();
}

int main(int argc, char **argv)
{
    const char *model = argc > 1 ? argv[1] : "data/digestive.txt";
    int frames = argc > 2 ? atoi(argv[2]) : 10;
    const char *view_name = argc > 3 ? argv[3] : "right";
    tg_centreline line;
    tg_error err;
    if (tg_centreline_load(model, &line, &err) != 0) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    tg_tube_options o = tg_tube_defaults(&line);
    o.allocator = tg_large_page_allocator();  /* both renderers read the same arrays */
    tg_tube tube;
    if (tg_tube_build(&line, &o, &tube, &err) != 0) return 1;
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.specular = 1;
    int full = argc > 4 && !strcmp(argv[4], "full");
    style.lod = !full;  /* OSMesa always draws the whole mesh */
    tg_view view = tg_view_start();
    if (!strcmp(view_name, "right")) view.kind = TG_VIEW_RIGHT;
    else if (!strcmp(view_name, "middle")) view.at = (double)(line.paths[0].count / 2);
    enum { W = 500, H = 500 };
    tg_framebuffer fb;
    tg_framebuffer_init_with(&fb, W, H, tg_large_page_allocator());
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    tg_pool *pool = tg_pool_create(0);
    ctx.executor = tg_pool_executor(pool);
    OSMesaContext gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *glbuf = malloc(W * H * 4);
    if (!gl || !OSMesaMakeCurrent(gl, glbuf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "osmesa: cannot make a context\n");
        return 1;
    }
    double *ours = malloc(sizeof(double) * frames), *theirs = malloc(sizeof(double) * frames);
    for (int f = -1; f < frames; f++) {  /* frame -1 warms both up */
        double t0 = bench_now();
        tg_render_main(&ctx, &scene, &view, &style);
        double t1 = bench_now();
        gl_frame(&ctx, &tube, style.background);
        double t2 = bench_now();
        if (f >= 0) ours[f] = t1 - t0, theirs[f] = t2 - t1;
    }
    qsort(ours, (size_t)frames, sizeof *ours, bench_compare);
    qsort(theirs, (size_t)frames, sizeof *theirs, bench_compare);
    /* OSMesa's rows are bottom-up (GL window coordinates). */
    long differ = 0;
    int worst = 0;
    for (int row = 0; row < H; row++)
        for (int x = 0; x < W; x++) {
            const unsigned char *a = fb.color + ((size_t)row * W + x) * 4, *b = glbuf + ((size_t)(H - 1 - row) * W + x) * 4;
            int d = 0;
            for (int k = 0; k < 3; k++) d = abs(a[k] - b[k]) > d ? abs(a[k] - b[k]) : d;
            differ += d > 2;
            if (d > worst) worst = d;
        }
    printf("peer %s %s 500x500 (3dgen at %s): 3dgen %.2f ms, osmesa %.2f ms (median of %d), ratio %.1fx; "
           "%.2f%% of pixels differ by more than 2 levels, largest difference %d\n",
           model, view_name, full ? "full detail" : "its default level of detail", ours[frames / 2] * 1e3, theirs[frames / 2] * 1e3, frames,
           theirs[frames / 2] / ours[frames / 2], 100.0 * differ / (W * H), worst);
    OSMesaDestroyContext(gl);
    tg_context_free(&ctx);
    tg_pool_destroy(pool);
    tg_framebuffer_free(&fb);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return 0;
}
