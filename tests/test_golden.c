/* Golden image of a small lit scene, compared as decoded pixels. The same
 * golden must match with every compiler and optimisation level: .ci/run
 * builds this test with gcc -O0, gcc -O2 and clang -O2. */
#include "support.h"

#include <stdlib.h>
#include <string.h>

#include "3dgen/render.h"

enum { S = 160, RING = 24, RINGS = 32 };

/* SHA-256 of the 160x160 RGBA pixels of tests/golden/scene.png. */
#define SCENE_SHA256 "cdd666abf09736c25a32969e686e0b8594aff30fa08f1db81ea32bde573d9968"

/* A torus (major radius 1, minor 0.35) with a colour ramp around it. */
static void build_torus(float *pos, float *nrm, float *col, uint32_t *idx)
{
    for (int i = 0; i < RINGS; i++)
        for (int j = 0; j < RING; j++) {
            double u = 360.0 * i / RINGS, v = 360.0 * j / RING;
            double cu = tg_cos_deg(u), su = tg_sin_deg(u), cv = tg_cos_deg(v), sv = tg_sin_deg(v);
            int k = i * RING + j;
            pos[3 * k] = (float)((1 + 0.35 * cv) * cu);
            pos[3 * k + 1] = (float)(0.35 * sv);
            pos[3 * k + 2] = (float)((1 + 0.35 * cv) * su);
            nrm[3 * k] = (float)(cv * cu);
            nrm[3 * k + 1] = (float)sv;
            nrm[3 * k + 2] = (float)(cv * su);
            col[4 * k] = (float)i / RINGS;
            col[4 * k + 1] = 0.6f;
            col[4 * k + 2] = 1.0f - (float)i / RINGS;
            col[4 * k + 3] = 1;
        }
    int t = 0;
    for (int i = 0; i < RINGS; i++)
        for (int j = 0; j < RING; j++) {
            uint32_t a = i * RING + j, b = i * RING + (j + 1) % RING;
            uint32_t c = ((i + 1) % RINGS) * RING + (j + 1) % RING, d = ((i + 1) % RINGS) * RING + j;
            uint32_t tri[6] = {a, b, c, a, c, d};
            memcpy(idx + 6 * t++, tri, sizeof tri);
        }
}

static void render_scene(tg_framebuffer *fb)
{
    static float pos[RINGS * RING * 3], nrm[RINGS * RING * 3], col[RINGS * RING * 4];
    static uint32_t idx[RINGS * RING * 6];
    build_torus(pos, nrm, col, idx);
    tg_mesh torus = {RINGS * RING, pos, nrm, col, RINGS * RING * 2, idx};

    tg_framebuffer_clear(fb, (tg_color){0.05f, 0.05f, 0.1f, 1});
    tg_context ctx;
    tg_context_init(&ctx, fb);
    ctx.projection = tg_perspective(60, 1, 0.5, 20);
    ctx.modelview = tg_look_at(tg_v3(0.4f, 1.6f, 2.6f), tg_v3(0, 0, 0), tg_v3(0, 1, 0));
    tg_lighting *L = &ctx.lighting;
    L->enabled = 1;
    L->two_sided = 1;
    L->color_material = 1;
    L->material[0].specular = L->material[1].specular = (tg_color){0.4f, 0.4f, 0.4f, 1};
    L->material[0].shininess = L->material[1].shininess = 24;
    L->light[0].enabled = 1;
    tg_light_set_position(&ctx, 0, (tg_vec4){2, 3, 2, 1});
    L->light[1].enabled = 1;
    L->light[1].diffuse = (tg_color){0.3f, 0.2f, 0.1f, 1};
    tg_light_set_position(&ctx, 1, (tg_vec4){-1, 0.5f, -1, 0});
    assert_int_equal(tg_draw_mesh(&ctx, &torus), 0);

    /* A floor that runs behind the camera (near-plane clipping) with a
     * Gouraud ramp, and a flat-shaded triangle through the torus. */
    L->enabled = 0;
    tg_vertex floor[4] = {
        {tg_v3(-3, -0.5f, -3), tg_v3(0, 1, 0), {0.2f, 0.2f, 0.2f, 1}},
        {tg_v3(3, -0.5f, -3), tg_v3(0, 1, 0), {0.5f, 0.2f, 0.2f, 1}},
        {tg_v3(3, -0.5f, 6), tg_v3(0, 1, 0), {0.2f, 0.5f, 0.2f, 1}},
        {tg_v3(-3, -0.5f, 6), tg_v3(0, 1, 0), {0.2f, 0.2f, 0.5f, 1}},
    };
    tg_draw_polygon(&ctx, floor, 4);
    ctx.shade = TG_SHADE_FLAT;
    tg_vertex tri[3] = {
        {tg_v3(-1.5f, -0.2f, 0), tg_v3(0, 0, 1), {1, 1, 0, 1}},
        {tg_v3(1.5f, -0.2f, 0.3f), tg_v3(0, 0, 1), {0, 1, 1, 1}},
        {tg_v3(0, 1.2f, -0.3f), tg_v3(0, 0, 1), {1, 0, 1, 1}},
    };
    tg_draw_polygon(&ctx, tri, 3);
    tg_vertex lines[2] = {{tg_v3(-2, 0.8f, 0), tg_v3(0, 0, 1), {1, 1, 1, 1}},
                          {tg_v3(2, 0.8f, 0), tg_v3(0, 0, 1), {1, 1, 1, 1}}};
    ctx.shade = TG_SHADE_SMOOTH;
    tg_draw_lines(&ctx, lines, 2);
    tg_context_free(&ctx);
}

static void test_lit_scene_matches_golden(void **state)
{
    (void)state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, S, S), 0);
    render_scene(&fb);
    tg_assert_golden("scene", fb.color, S, S);
    tg_framebuffer_free(&fb);
}

/* The exact hash of the decoded golden pixels, so that any change to the
 * renderer's output is noticed even if the golden file were replaced. */
static void test_lit_scene_hash(void **state)
{
    (void)state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, S, S), 0);
    render_scene(&fb);
    char hex[65];
    tg_hash_pixels(fb.color, S, S, hex);
    const char *expect = getenv("TG_UPDATE_GOLDEN") ? hex : SCENE_SHA256;
    assert_string_equal(hex, expect);
    tg_framebuffer_free(&fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lit_scene_matches_golden),
        cmocka_unit_test(test_lit_scene_hash),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
