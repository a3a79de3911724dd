/* A lit triangle to a PNG, with nothing but lib3dgen's public API:
 *     cc hello_triangle.c $(pkg-config --cflags --libs 3dgen) -o hello_triangle
 *     ./hello_triangle triangle.png                                            */
#include <stdio.h>

#include "3dgen/image.h"
#include "3dgen/render.h"

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "triangle.png";
    tg_framebuffer fb;
    if (tg_framebuffer_init(&fb, 128, 128) != 0) return 1;
    tg_framebuffer_clear(&fb, (tg_color){0.1f, 0.1f, 0.2f, 1});
    tg_context ctx;
    tg_context_init(&ctx, &fb);   /* OpenGL's initial state, depth test on */
    ctx.projection = tg_perspective(60, 1, 0.5, 10);
    ctx.modelview = tg_look_at(tg_v3(0, 0, 3), tg_v3(0, 0, 0), tg_v3(0, 1, 0));
    ctx.lighting.enabled = 1;         /* glEnable(GL_LIGHTING) */
    ctx.lighting.color_material = 1;  /* the vertex colours are the material */
    ctx.lighting.light[0].enabled = 1;
    tg_light_set_position(&ctx, 0, (tg_vec4){1, 1, 2, 0});  /* directional */
    tg_vertex triangle[3] = {
        {tg_v3(-1, -0.8f, 0), tg_v3(-0.3f, 0, 1), {1, 0.2f, 0.2f, 1}},
        {tg_v3(1, -0.8f, 0), tg_v3(0.3f, 0, 1), {0.2f, 1, 0.2f, 1}},
        {tg_v3(0, 1, 0), tg_v3(0, 0.3f, 1), {0.2f, 0.2f, 1, 1}},
    };
    tg_draw_polygon(&ctx, triangle, 3);
    char err[256];
    int rc = tg_png_write(path, fb.color, fb.width, fb.height, 6, err, sizeof err);
    if (rc != 0) fprintf(stderr, "hello_triangle: %s\n", err);
    else printf("hello_triangle: wrote %s (lib3dgen %s)\n", path, tg_version());
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    return rc != 0;
}
