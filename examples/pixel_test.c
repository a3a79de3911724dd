/* A pixel-exact test of your own scene: render it, hash the pixels with the
 * library's SHA-256 and compare with the hash you stored when you last
 * looked at the image and found it right.
 *
 *     cc pixel_test.c $(pkg-config --cflags --libs 3dgen) -o pixel_test
 *     ./pixel_test                     compare with EXPECTED below
 *     ./pixel_test SHA256 [OUT.png]    compare with SHA256; on a mismatch
 *                                      write the image to OUT.png to look at
 *
 * Exit 0 when the hashes match, 1 when they do not, 2 for a bad argument.
 * The hash is of the RGBA bytes of fb.color, which are also exactly what a
 * PNG written by tg_png_write decodes to. 3dgen/render.h says when they may
 * change: never in a PATCH release, in a MINOR release only where
 * CHANGELOG.md says so. */
#include <stdio.h>
#include <string.h>

#include "3dgen/image.h"
#include "3dgen/render.h"
#include "3dgen/sha256.h"

/* The scene's hash with lib3dgen 0.9; replace it with your scene's. */
#define EXPECTED "6d496f0e0e8f0f4c8b470a5314ee1a267ff952d6a810550af2bec8630e6218cd"

enum { WIDTH = 160, HEIGHT = 120 };

/* Your scene. Here: a lit square pyramid, each face its own colour. */
static int render_scene(tg_framebuffer *fb)
{
    static const float apex[3] = {0, 1, 0}, base[4][3] = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
    float positions[4 * 3 * 3], normals[4 * 3 * 3], colors[4 * 3 * 4];
    uint32_t indices[4 * 3];
    for (int face = 0; face < 4; face++) {
        const float *corner[3] = {base[face], base[(face + 1) % 4], apex};
        tg_vec3 a = tg_v3(corner[0][0], corner[0][1], corner[0][2]);
        tg_vec3 b = tg_v3(corner[1][0], corner[1][1], corner[1][2]);
        tg_vec3 c = tg_v3(corner[2][0], corner[2][1], corner[2][2]);
        tg_vec3 n = tg_v3_normalize(tg_v3_cross(tg_v3_sub(c, a), tg_v3_sub(b, a)));  /* outward */
        for (int k = 0; k < 3; k++) {
            int v = face * 3 + k;
            memcpy(positions + 3 * v, corner[k], 3 * sizeof(float));
            normals[3 * v] = n.x, normals[3 * v + 1] = n.y, normals[3 * v + 2] = n.z;
            colors[4 * v] = face == 0 || face == 3, colors[4 * v + 1] = face == 1 || face == 3;
            colors[4 * v + 2] = face == 2, colors[4 * v + 3] = 1;
            indices[v] = (uint32_t)(face * 3 + 2 - k);  /* counter-clockwise from outside */
        }
    }
    tg_mesh pyramid = {12, positions, normals, colors, 4, indices};

    tg_framebuffer_clear(fb, (tg_color){0, 0, 0, 1});
    tg_context ctx;
    tg_context_init(&ctx, fb);
    ctx.cull = TG_CULL_BACK;
    ctx.projection = tg_perspective(45, (double)WIDTH / HEIGHT, 0.5, 20);
    ctx.modelview = tg_mat4_mul(tg_look_at(tg_v3(2.0f, 1.6f, 3.0f), tg_v3(0, 0.35f, 0), tg_v3(0, 1, 0)),
                                tg_rotate(20, 0, 1, 0));
    ctx.lighting.enabled = 1;
    ctx.lighting.color_material = 1;
    ctx.lighting.material[0].specular = (tg_color){0.5f, 0.5f, 0.5f, 1};
    ctx.lighting.material[0].shininess = 16;
    ctx.lighting.light[0].enabled = 1;
    tg_light_set_position(&ctx, 0, (tg_vec4){3, 4, 2, 1});
    int rc = tg_draw_mesh(&ctx, &pyramid);
    tg_context_free(&ctx);
    return rc;
}

static int is_sha256(const char *s)
{
    if (strlen(s) != 64) return 0;
    for (const char *p = s; *p; p++)
        if (!strchr("0123456789abcdef", *p)) return 0;
    return 1;
}

int main(int argc, char **argv)
{
    const char *expected = argc > 1 ? argv[1] : EXPECTED;
    if (argc > 3 || !is_sha256(expected)) {
        fprintf(stderr, "pixel_test: expected a SHA-256 of 64 lower-case hexadecimal digits, found '%s'\n", expected);
        return 2;
    }
    tg_framebuffer fb;
    if (tg_framebuffer_init(&fb, WIDTH, HEIGHT) != 0 || render_scene(&fb) != 0) {
        fprintf(stderr, "pixel_test: out of memory\n");
        return 1;
    }
    char actual[65];
    tg_sha256_hex(fb.color, (size_t)WIDTH * HEIGHT * 4, actual);
    int same = strcmp(actual, expected) == 0;
    if (same) {
        printf("pixel_test: pass: the %dx%d pixels hash to %s (lib3dgen %s)\n", WIDTH, HEIGHT, actual, tg_version());
    } else {
        fprintf(stderr, "pixel_test: FAIL: the %dx%d pixels hash to %s, expected %s (lib3dgen %s)\n", WIDTH, HEIGHT,
                actual, expected, tg_version());
        char err[256];
        if (argc > 2 && tg_png_write(argv[2], fb.color, WIDTH, HEIGHT, 6, err, sizeof err) != 0)
            fprintf(stderr, "pixel_test: %s\n", err);
        else if (argc > 2)
            fprintf(stderr, "pixel_test: the image is in %s\n", argv[2]);
    }
    tg_framebuffer_free(&fb);
    return same ? 0 : 1;
}
