/* libFuzzer target: the pipeline fed raw triangles. The input is read as
 * floats (so NaN, infinities, huge, tiny and denormal values all occur),
 * after one byte of state switches: culling, flat shading, wireframe,
 * lighting, two-sided, projection. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "3dgen/render.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    uint8_t knobs = data[0];
    data++, size--;
    tg_framebuffer fb;
    if (tg_framebuffer_init(&fb, 37, 29) != 0) return 0;
    tg_framebuffer_count_overdraw(&fb);
    tg_framebuffer_clear(&fb, (tg_color){0, 0, 0, 1});
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    ctx.cull = (tg_cull_mode)(knobs % 3);
    ctx.shade = knobs & 4 ? TG_SHADE_FLAT : TG_SHADE_SMOOTH;
    ctx.polygon_mode = knobs & 8 ? TG_LINE : TG_FILL;
    ctx.lighting.enabled = (knobs & 16) != 0;
    ctx.lighting.light[0].enabled = 1;
    ctx.lighting.two_sided = (knobs & 32) != 0;
    ctx.lighting.material[0].shininess = 7.5f;
    ctx.projection = knobs & 64 ? tg_ortho(-2, 2, -2, 2, -5, 5) : tg_perspective(75, 37.0 / 29.0, 0.01, 50);
    ctx.modelview = tg_look_at(tg_v3(0, 0, 2), tg_v3(0, 0, 0), tg_v3(0, 1, 0));
    /* Each vertex: position, normal, colour rgb: 9 floats. */
    enum { FLOATS = 9 };
    size_t vertices = size / (FLOATS * sizeof(float));
    tg_vertex tri[3];
    for (size_t i = 0; i + 3 <= vertices; i += 3) {
        for (int k = 0; k < 3; k++) {
            float f[FLOATS];
            memcpy(f, data + (i + (size_t)k) * sizeof f, sizeof f);
            tri[k].position = tg_v3(f[0], f[1], f[2]);
            tri[k].normal = tg_v3(f[3], f[4], f[5]);
            tri[k].color = (tg_color){f[6], f[7], f[8], 1};
        }
        tg_draw_polygon(&ctx, tri, 3);
        tg_draw_lines(&ctx, tri, 2);
    }
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    return 0;
}
