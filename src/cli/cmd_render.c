/* 3dgen render FILE -o OUT.png: one image of the main or the layout window. */
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"
#include "cli.h"

/* Renders the options' image into fb. 0, or an exit code. */
int cli_render_image(const cli_options *o, const tg_centreline *line, const tg_tube *tube, tg_framebuffer *fb)
{
    tg_view view;
    cli_way way;
    int rc = cli_view_on_way(o, line, &way, &view);
    if (rc != EXIT_OK) return rc;
    if (tg_framebuffer_init(fb, o->width, o->height) != 0) {
        fprintf(stderr, "3dgen %s: --size %dx%d: expected a size that fits in memory, found none\n", o->command, o->width, o->height);
        rc = EXIT_INPUT;
        goto done;
    }
    tg_scene scene = tg_scene_make(line, tube);
    tg_style style = cli_style(o);
    tg_context ctx;
    tg_context_init(&ctx, fb);
    tg_pool *pool = cli_pool(o);
    ctx.executor = tg_pool_executor(pool);
    if (o->layout) tg_render_layout(&ctx, &scene, &view, &style, cli_layout_background(o));
    else rc = tg_render_main(&ctx, &scene, &view, &style);
    tg_context_free(&ctx);
    tg_pool_destroy(pool);
    if (rc != 0) {
        fprintf(stderr, "3dgen %s: out of memory while rendering\n", o->command);
        tg_framebuffer_free(fb);
        rc = EXIT_INPUT;
    }
done:
    cli_way_close(&way);
    return rc;
}

int cmd_render(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "render", argc, argv, 2) != 0) return EXIT_USAGE;
    if (o.help) {
        cli_help(&o);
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
    cli_source src;
    if (cli_load_source(&o, &line, &tube, &src) != 0) return EXIT_INPUT;
    tg_framebuffer fb;
    rc = cli_render_image(&o, &line, &tube, &fb);
    if (rc == EXIT_OK && o.legend) tg_legend_draw(&fb, &src.legend);  /* over the scene, as the viewer draws it */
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
