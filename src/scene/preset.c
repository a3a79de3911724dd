/* The two looks: the thesis program's (--preset seed) and ours.
 *
 * seed (program-facts.md, "Lighting"): model ambient 0.65, LIGHT0 diffuse
 * 0.5 at the eye, colour material, material specular left at GL's (0,0,0)
 * so there is no highlight, one-sided, thesis normals (inward for the sample
 * data) and segment colours, gluPerspective(90, aspect, 0.1, 200), black.
 * Net effect: colour * (0.65 + 0.5 max(N.L, 0)).
 *
 * default: the same head-light, but two-sided lighting so the inside and the
 * outside are both shaded, smooth outward normals, each ring its own colour,
 * the auto geometry's rows resampled (src/model/resample.c),
 * a modest highlight, and a camera fitted to the model: external views framed
 * on its bounding sphere, near and far planes from its size (src/scene/frame.c).
 */
#include "3dgen/scene.h"

tg_style tg_style_for(tg_preset preset)
{
    tg_style s;
    s.preset = preset;
    s.stage = TG_STAGE_FINAL;
    s.top_left_rule = 1;
    s.lod = 1;
    s.inner_cull = 1;
    s.pipeline = TG_PIPELINE_FAST;
    if (preset == TG_PRESET_SEED) {
        s.two_sided = 0;
        s.specular = 0;
        s.fit_camera = 0;
        s.background = (tg_color){0, 0, 0, 1};
    } else {
        s.two_sided = 1;
        s.specular = 1;
        s.fit_camera = 1;
        s.background = (tg_color){0.06f, 0.07f, 0.10f, 1};
    }
    return s;
}

tg_tube_options tg_preset_tube_options(tg_preset preset, const tg_centreline *line)
{
    tg_tube_options o = tg_tube_defaults(line);
    if (preset == TG_PRESET_SEED) {  /* the thesis program's: a ring per row, whatever the geometry */
        o.normals = TG_NORMALS_SEED;
        o.ring_colors = 0;
        o.resample = 0;
    }
    return o;
}
