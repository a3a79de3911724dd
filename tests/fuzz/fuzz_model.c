/* libFuzzer target: parse, build the mesh and render small images of it.
 * The first byte picks the geometry, normals, side count and view. */
#include <stddef.h>
#include <stdint.h>

#include "3dgen/model.h"
#include "3dgen/scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    uint8_t knobs = data[0];
    tg_centreline c;
    tg_error err;
    if (tg_centreline_parse((const char *)data + 1, size - 1, "fuzz", &c, &err) != 0) return 0;
    if (c.row_count > 300) {
        tg_centreline_free(&c);
        return 0;
    }
    tg_tube_options o = tg_tube_defaults(&c);
    o.geometry = knobs & 1 ? TG_GEOMETRY_AUTO : TG_GEOMETRY_SEED;
    o.normals = knobs & 2 ? TG_NORMALS_SEED : TG_NORMALS_SMOOTH;
    o.sides = 3 + (knobs >> 2 & 15);
    o.ring_colors = (knobs >> 6) & 1;
    tg_tube t;
    if (tg_tube_build(&c, &o, &t, &err) == 0) {
        tg_framebuffer fb;
        if (tg_framebuffer_init(&fb, 48, 40) == 0) {
            tg_context ctx;
            tg_context_init(&ctx, &fb);
            tg_scene scene = tg_scene_make(&c, &t);
            tg_style style = tg_style_for(knobs & 128 ? TG_PRESET_SEED : TG_PRESET_DEFAULT);
            tg_view view = tg_view_start();
            tg_render_main(&ctx, &scene, &view, &style);
            view.kind = (tg_view_kind)(TG_VIEW_FRONT + (knobs >> 4 & 3));
            style.stage = (tg_stage)((knobs >> 1) % 7);
            tg_render_main(&ctx, &scene, &view, &style);
            tg_render_layout(&ctx, &scene, &view, &style, (tg_color){0, 0, 0, 1});
            tg_context_free(&ctx);
            tg_framebuffer_free(&fb);
        }
        tg_tube_free(&t);
    }
    tg_centreline_free(&c);
    return 0;
}
