/* The OpenGL 1.x lighting equation, against values computed by hand. */
#include "support.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/pipeline.h"

#define TOL (0.5 / 255.0)

static void assert_rgb(tg_color c, double r, double g, double b)
{
    if (fabs(c.r - r) > TOL || fabs(c.g - g) > TOL || fabs(c.b - b) > TOL)
        fail_msg("got (%.5f %.5f %.5f), expected (%.5f %.5f %.5f)", c.r, c.g, c.b, r, g, b);
}

/* The thesis light set-up (program-facts.md): model ambient 0.65, LIGHT0
 * diffuse and specular 0.5 at the eye, colour material, no specular material. */
static tg_lighting thesis_lighting(void)
{
    tg_framebuffer fb = {0};
    fb.width = fb.height = 1;
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    tg_lighting L = ctx.lighting;
    L.enabled = 1;
    L.color_material = 1;
    L.model_ambient = (tg_color){0.65f, 0.65f, 0.65f, 1};
    L.light[0].enabled = 1;
    L.light[0].diffuse = (tg_color){0.5f, 0.5f, 0.5f, 1};
    L.light[0].specular = (tg_color){0.5f, 0.5f, 0.5f, 1};
    L.light[0].position = (tg_vec4){0, 0, 0, 1};
    L.material[0].shininess = L.material[1].shininess = 10;
    tg_context_free(&ctx);
    return L;
}

static const tg_color PINK = {0.977f, 0.507f, 0.608f, 1};

static void test_thesis_lighting_facing_the_light(void **state)
{
    (void)state;
    tg_lighting L = thesis_lighting();
    tg_color c = tg_light_vertex(&L, 0, tg_v3(0, 0, -2), tg_v3(0, 0, 1), PINK);
    assert_rgb(c, 1.0, 0.507 * 1.15, 0.608 * 1.15);  /* colour * (0.65 + 0.5), clamped */
    assert_true(c.a == 1.0f);
}

static void test_thesis_lighting_at_sixty_degrees_and_behind(void **state)
{
    (void)state;
    tg_lighting L = thesis_lighting();
    tg_vec3 n60 = tg_v3((float)tg_sin_deg(60), 0, (float)tg_cos_deg(60));
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(0, 0, -2), n60, PINK), 0.977 * 0.9, 0.507 * 0.9, 0.608 * 0.9);
    /* Facing away: ambient only (the dark outside of the thesis models). */
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(0, 0, -2), tg_v3(0, 0, -1), PINK), 0.977 * 0.65, 0.507 * 0.65,
               0.608 * 0.65);
}

static void test_two_sided_back_face_uses_flipped_normal(void **state)
{
    (void)state;
    tg_lighting L = thesis_lighting();
    L.two_sided = 1;
    tg_color back = tg_light_vertex(&L, 1, tg_v3(0, 0, -2), tg_v3(0, 0, -1), PINK);
    assert_rgb(back, 1.0, 0.507 * 1.15, 0.608 * 1.15);
}

static tg_lighting specular_lighting(void)
{
    tg_lighting L = thesis_lighting();
    L.color_material = 0;
    L.model_ambient = (tg_color){0, 0, 0, 1};
    L.material[0].diffuse = (tg_color){0.5f, 0.5f, 0.5f, 1};
    L.material[0].specular = (tg_color){1, 1, 1, 1};
    L.light[0].diffuse = (tg_color){1, 1, 1, 1};
    L.light[0].specular = (tg_color){1, 1, 1, 1};
    L.light[0].position = (tg_vec4){0, 0, 1, 0}; /* directional, along +z */
    return L;
}

static void test_specular_infinite_and_local_viewer(void **state)
{
    (void)state;
    tg_lighting L = specular_lighting();
    tg_vec3 n = tg_v3(0.5f, 0, (float)tg_cos_deg(30));  /* 30 degrees off the light */
    double ndl = cos(30 * TG_PI / 180);
    /* Infinite viewer: h = normalize(L + (0,0,1)) = (0,0,1). */
    double expect = 0.5 * ndl + pow(ndl, 10);
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(1, 0, -1), n, PINK), expect, expect, expect);
    /* Local viewer at the origin, vertex at (1,0,-1): h = normalize((0,0,1) + (-1,0,1)/sqrt 2). */
    L.local_viewer = 1;
    double hx = -1 / sqrt(2.0), hz = 1 + 1 / sqrt(2.0), hl = sqrt(hx * hx + hz * hz);
    double ndh = (0.5 * hx + ndl * hz) / hl;
    expect = 0.5 * ndl + pow(ndh, 10);
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(1, 0, -1), n, PINK), expect, expect, expect);
}

static void test_attenuation_spot_and_emission(void **state)
{
    (void)state;
    tg_framebuffer fb = {0};
    fb.width = fb.height = 1;
    tg_context ctx;
    tg_context_init(&ctx, &fb);  /* GL defaults: material ambient .2 diffuse .8, model ambient .2 */
    tg_lighting L = ctx.lighting;
    L.enabled = 1;
    L.light[0].enabled = 1;
    L.light[0].position = (tg_vec4){0, 0, 0, 1};
    L.light[0].linear_attenuation = 0.5f;
    L.light[0].quadratic_attenuation = 0.25f;
    /* distance 2: 1 / (1 + 1 + 1) */
    double e = 0.04 + 0.8 / 3.0;
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(0, 0, -2), tg_v3(0, 0, 1), PINK), e, e, e);

    L.light[0].linear_attenuation = L.light[0].quadratic_attenuation = 0;
    L.light[0].spot_cutoff = 30;
    L.light[0].spot_exponent = 2;
    /* Inside the cone: cos = 2/sqrt 5, spot = 0.8; n.L = 2/sqrt 5. */
    e = 0.04 + 0.8 * (2 / sqrt(5.0)) * 0.8;
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(1, 0, -2), tg_v3(0, 0, 1), PINK), e, e, e);
    /* Outside the cone (45 degrees): the global ambient only. */
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(2, 0, -2), tg_v3(0, 0, 1), PINK), 0.04, 0.04, 0.04);
    L.material[0].emission = (tg_color){0.1f, 0.2f, 0.3f, 1};
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(2, 0, -2), tg_v3(0, 0, 1), PINK), 0.14, 0.24, 0.34);
    /* Two lights add. */
    L.light[1].enabled = 1;
    L.light[1].diffuse = (tg_color){0.5f, 0.5f, 0.5f, 1};
    L.light[1].position = (tg_vec4){0, 0, 1, 0};
    assert_rgb(tg_light_vertex(&L, 0, tg_v3(2, 0, -2), tg_v3(0, 0, 1), PINK), 0.14 + 0.4, 0.24 + 0.4, 0.34 + 0.4);
    tg_context_free(&ctx);
}

/* Through the whole pipeline: a lit square facing the camera, the light at
 * the eye, read back as RGBA8. */
/* A small deterministic generator for the lanes' inputs. */
static float lane_value(unsigned *seed, float lo, float hi)
{
    *seed = *seed * 1103515245u + 12345u;
    return lo + (hi - lo) * (float)((*seed >> 8) & 0xFFFF) / 65535.0f;
}

static int same_bits(float a, float b) { return memcmp(&a, &b, sizeof a) == 0; }

/* tg_light_run must give every lane the bits tg_light_vertex gives it:
 * one positional light with and without attenuation, a directional one,
 * both faces, normals facing away, a vertex at the light, a zero normal. */
static void test_light_runs_match_one_vertex_at_a_time(void **state)
{
    (void)state;
    unsigned seed = 7;
    for (int setup = 0; setup < 4; setup++) {
        tg_lighting L = thesis_lighting();
        L.material[0].specular = L.material[1].specular = (tg_color){0.5f, 0.5f, 0.5f, 1};
        L.material[0].shininess = 24, L.material[1].shininess = 10;
        L.material[1].emission = (tg_color){0.1f, 0.0f, 0.05f, 1};
        if (setup == 1) L.light[0].linear_attenuation = 0.3f, L.light[0].quadratic_attenuation = 0.05f;
        if (setup == 2) L.light[0].position = (tg_vec4){0.3f, 0.5f, 1.0f, 0};
        if (setup == 3) L.light[1] = L.light[0], L.light[1].enabled = 1, L.light[1].position = (tg_vec4){2, 1, -3, 2};
        for (int face = 0; face < 2; face++) {
            assert_true(tg_light_runs_apply(&L, face));
            for (int round = 0; round < 50; round++) {
                tg_light_lanes in, out;
                for (int l = 0; l < TG_LIGHT_RUN; l++) {
                    in.px[l] = lane_value(&seed, -4, 4), in.py[l] = lane_value(&seed, -4, 4), in.pz[l] = lane_value(&seed, -9, 1);
                    in.nx[l] = lane_value(&seed, -1, 1), in.ny[l] = lane_value(&seed, -1, 1), in.nz[l] = lane_value(&seed, -1, 1);
                    tg_vec3 n = tg_v3_normalize(tg_v3(in.nx[l], in.ny[l], in.nz[l]));
                    in.nx[l] = n.x, in.ny[l] = n.y, in.nz[l] = n.z;
                    in.r[l] = lane_value(&seed, 0, 1), in.g[l] = lane_value(&seed, 0, 1), in.b[l] = lane_value(&seed, 0, 1);
                    in.a[l] = lane_value(&seed, 0, 1);
                }
                in.px[0] = in.py[0] = in.pz[0] = 0;  /* at the light */
                in.nx[1] = in.ny[1] = in.nz[1] = 0;  /* no normal */
                tg_light_run(&L, face, &in, &out);
                for (int l = 0; l < TG_LIGHT_RUN; l++) {
                    /* the run takes the normal already turned to the face; tg_light_vertex turns it itself */
                    tg_vec3 m = tg_v3(in.nx[l], in.ny[l], in.nz[l]);
                    tg_color c = tg_light_vertex(&L, face, tg_v3(in.px[l], in.py[l], in.pz[l]),
                                                 face ? tg_v3_scale(m, -1.0f) : m, (tg_color){in.r[l], in.g[l], in.b[l], in.a[l]});
                    if (!same_bits(c.r, out.r[l]) || !same_bits(c.g, out.g[l]) || !same_bits(c.b, out.b[l]) ||
                        !same_bits(c.a, out.a[l]))
                        fail_msg("set-up %d face %d lane %d: run (%a %a %a %a), one vertex (%a %a %a %a)", setup, face, l,
                                 out.r[l], out.g[l], out.b[l], out.a[l], c.r, c.g, c.b, c.a);
                }
            }
        }
    }
}

static void test_lit_pixel_through_the_pipeline(void **state)
{
    (void)state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 32, 32), 0);
    tg_framebuffer_clear(&fb, (tg_color){0, 0, 0, 1});
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    ctx.lighting = thesis_lighting();
    ctx.projection = tg_perspective(90, 1, 0.1, 200);
    tg_vertex q[4];
    float xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; i++) q[i] = (tg_vertex){tg_v3(xy[i][0], xy[i][1], -0.5f), tg_v3(0, 0, 1), PINK};
    tg_draw_polygon(&ctx, q, 4);
    /* At a corner vertex, N.L = 0.5 / |(1,1,-0.5)| = 1/3; at the centre N.L ~ 1. */
    /* Lighting is per vertex (Gouraud), so the centre has the corner colour,
     * not the brighter colour it would have if lit per pixel. */
    const uint8_t *centre = tg_framebuffer_pixel(&fb, 16, 16);
    double corner = 0.65 + 0.5 / 3.0;
    assert_true(abs(centre[0] - (int)floor(0.977 * corner * 255 + 0.5)) <= 1);
    assert_true(abs(centre[1] - (int)floor(0.507 * corner * 255 + 0.5)) <= 1);
    assert_true(abs(centre[2] - (int)floor(0.608 * corner * 255 + 0.5)) <= 1);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thesis_lighting_facing_the_light),
        cmocka_unit_test(test_thesis_lighting_at_sixty_degrees_and_behind),
        cmocka_unit_test(test_two_sided_back_face_uses_flipped_normal),
        cmocka_unit_test(test_specular_infinite_and_local_viewer),
        cmocka_unit_test(test_attenuation_spot_and_emission),
        cmocka_unit_test(test_light_runs_match_one_vertex_at_a_time),
        cmocka_unit_test(test_lit_pixel_through_the_pipeline),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
