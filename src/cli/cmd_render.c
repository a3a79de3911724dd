/* 3dgen render FILE -o OUT.png: one image of the main or the layout window. */
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"
#include "cli.h"

static const char RENDER_OPTIONS[] =
    "-o --output --size --at --turn --look --view --zoom --rotate --eye --aim --up --fov --layout --lod --inner-cull --preset "
    "--sides --geometry --normals --two-sided --marks --background --stage --fill-rule --threads --pipeline --radius-array --radius --contours";

static void render_help(void)
{
    puts("usage: 3dgen render FILE -o OUT.png [options]\n"
         "  --size WxH            image size (default 500x500; 300x300 with --layout)\n"
         "  --at K                eye at row K aiming at row K+1 (default 1, the thesis start),\n"
         "                        K from 1 to the next-to-last row; a fraction such as 4.5\n"
         "                        puts the eye between rows\n"
         "  --look front|back     view direction along the path\n"
         "  --turn YAW,PITCH      look around from the eye, degrees (as dragging in the viewer)\n"
         "  --view front|back|left|right   the thesis's external views, framing the whole\n"
         "                        model in any units (--preset seed: the thesis's distances)\n"
         "  --zoom F              zoom factor (Zoom IN is 2, Zoom OUT 0.5)\n"
         "  --rotate AX,AY,AZ     spin the model about the world axes, degrees\n"
         "  --eye X,Y,Z --aim X,Y,Z [--up X,Y,Z]   any other camera: two different points,\n"
         "                        each from -1e7 to 1e7, up across the view\n"
         "                        (default 0,1,0, or 1,0,0 looking up or down)\n"
         "  --fov DEG             vertical field of view (default 90)\n"
         "  --layout              render the layout window instead\n"
         "  --preset default|seed seed reproduces the thesis program\n"
         "  --sides N  --geometry seed|auto  --normals seed|smooth\n"
         "  --lod on|off          fewer ring sides where the tube is small on screen (default on)\n"
         "  --inner-cull on|off   from outside: skip the wall's inner face where it\n"
         "                        can only be hidden (default on)\n"
         "  --two-sided on|off  --marks on|off\n"
         "  --background R,G,B    0 to 1 each, --layout images too (not with the wireframe,\n"
         "                        depth or overdraw stage, whose backgrounds are fixed)\n"
         "  --stage wireframe|depth|normals|flat|unlit|overdraw   one pipeline stage\n"
         "  --fill-rule top-left|none   none draws shared edges twice (a classroom exercise)\n"
         "  --threads N           worker threads, 1 to 64 (images are identical for any N)\n"
         "  --max-memory SIZE     refuse a job needing more (512M, 8G; default 3/4 of the memory)\n"
         "  --pipeline reference|fast   reference draws one triangle at a time through the\n"
         "                        stage files alone (docs/pipeline.md); the same image (default fast)\n"
         "  --radius-array NAME   a VTK file's point array giving the radius (default:\n"
         "                        MaximumInscribedSphereRadius or Radius)\n"
         "  --radius R            a VTK file's radius everywhere (files with no radius array)\n"
         "  --contours FILE       a SimVascular path's contour group (.ctgr) giving its radius\n"
         "                        (default: the .ctgr of the same name beside it or in Segmentations)\n"
         "FILE - reads standard input; -- ends the options. Numbers are decimal, as in model files.");
}

/* Renders the options' image into fb. 0, or an exit code. */
int cli_render_image(const cli_options *o, const tg_centreline *line, const tg_tube *tube, tg_framebuffer *fb)
{
    tg_view view;
    if (cli_view(o, line, &view) != 0) return EXIT_INPUT;
    if (tg_framebuffer_init(fb, o->width, o->height) != 0) {
        fprintf(stderr, "3dgen %s: --size %dx%d: expected a size that fits in memory, found none\n", o->command, o->width, o->height);
        return EXIT_INPUT;
    }
    tg_scene scene = tg_scene_make(line, tube);
    tg_style style = cli_style(o);
    tg_context ctx;
    tg_context_init(&ctx, fb);
    tg_pool *pool = cli_pool(o);
    ctx.executor = tg_pool_executor(pool);
    int rc = 0;
    if (o->layout) tg_render_layout(&ctx, &scene, &view, &style, cli_layout_background(o));
    else rc = tg_render_main(&ctx, &scene, &view, &style);
    tg_context_free(&ctx);
    tg_pool_destroy(pool);
    if (rc != 0) {
        fprintf(stderr, "3dgen %s: out of memory while rendering\n", o->command);
        tg_framebuffer_free(fb);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

int cmd_render(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "render", argc, argv, 2, RENDER_OPTIONS) != 0) return EXIT_USAGE;
    if (o.help) {
        render_help();
        return EXIT_OK;
    }
    if (!o.output) {
        cli_usage_error(&o, "expected -o OUT.png, found no output");
        return EXIT_USAGE;
    }
    int rc = cli_check_png_output(&o, o.output);
    if (rc != EXIT_OK) return rc;
    const tg_temp_hook *hook = cli_temporaries();
    tg_centreline line;
    tg_tube tube;
    if (cli_load(&o, &line, &tube) != 0) return EXIT_INPUT;
    tg_framebuffer fb;
    rc = cli_render_image(&o, &line, &tube, &fb);
    if (rc == EXIT_OK && o.stage == TG_STAGE_OVERDRAW && fb.overdraw) {
        /* The numbers behind the picture, for the fill-rule exercise. */
        size_t count[4] = {0, 0, 0, 0}, n = (size_t)fb.width * fb.height;
        for (size_t i = 0; i < n; i++) count[fb.overdraw[i] > 3 ? 3 : fb.overdraw[i]]++;
        printf("fragments per pixel: 0: %zu, 1: %zu, 2: %zu, 3 or more: %zu\n", count[0], count[1], count[2], count[3]);
    }
    if (rc == EXIT_OK) {
        char err[600];
        if (tg_png_write_with(o.output, fb.color, fb.width, fb.height, 6, hook, err, sizeof err) != 0) {
            fprintf(stderr, "3dgen render: %s\n", err);
            rc = EXIT_INPUT;
        }
        tg_framebuffer_free(&fb);
    }
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return rc;
}
