/* Stage 8: the framebuffer: an RGBA8 colour buffer stored top row first
 * (as PNG files and SDL surfaces are), a 24-bit depth buffer, and an
 * optional per-pixel fragment counter for the overdraw stage view. */
#include "3dgen/render.h"

#include <stdlib.h>
#include <string.h>

static int valid_size(int width, int height)
{
    return width > 0 && height > 0 && width <= TG_MAX_SIZE && height <= TG_MAX_SIZE;
}

int tg_framebuffer_init(tg_framebuffer *fb, int width, int height)
{
    memset(fb, 0, sizeof *fb);
    if (!valid_size(width, height)) return -1;
    size_t n = (size_t)width * (size_t)height;
    fb->color = malloc(n * 4u);
    fb->depth = malloc(n * sizeof *fb->depth);
    if (!fb->color || !fb->depth) {
        tg_framebuffer_free(fb);
        return -1;
    }
    fb->width = width;
    fb->height = height;
    return 0;
}

int tg_framebuffer_count_overdraw(tg_framebuffer *fb)
{
    free(fb->overdraw);
    fb->overdraw = calloc((size_t)fb->width * (size_t)fb->height, sizeof *fb->overdraw);
    return fb->overdraw ? 0 : -1;
}

int tg_framebuffer_resize(tg_framebuffer *fb, int width, int height)
{
    if (!valid_size(width, height)) return -1;
    if (width == fb->width && height == fb->height) return 0;
    int overdraw = fb->overdraw != NULL;
    tg_framebuffer fresh;
    if (tg_framebuffer_init(&fresh, width, height) != 0) return -1;
    if (overdraw && tg_framebuffer_count_overdraw(&fresh) != 0) {
        tg_framebuffer_free(&fresh);
        return -1;
    }
    tg_framebuffer_free(fb);
    *fb = fresh;
    return 0;
}

void tg_framebuffer_free(tg_framebuffer *fb)
{
    free(fb->color);
    free(fb->depth);
    free(fb->overdraw);
    memset(fb, 0, sizeof *fb);
}

void tg_framebuffer_clear(tg_framebuffer *fb, tg_color c)
{
    size_t n = (size_t)fb->width * (size_t)fb->height;
    uint8_t rgba[4] = {tg_unit_to_byte(c.r), tg_unit_to_byte(c.g), tg_unit_to_byte(c.b), tg_unit_to_byte(c.a)};
    for (size_t i = 0; i < n; i++) memcpy(fb->color + 4 * i, rgba, 4);
    for (size_t i = 0; i < n; i++) fb->depth[i] = TG_DEPTH_MAX;
    if (fb->overdraw) memset(fb->overdraw, 0, n * sizeof *fb->overdraw);
}

void tg_fill_rect(tg_framebuffer *fb, int x, int row, int width, int height, tg_color c)
{
    uint8_t rgba[4] = {tg_unit_to_byte(c.r), tg_unit_to_byte(c.g), tg_unit_to_byte(c.b), tg_unit_to_byte(c.a)};
    int x0 = x < 0 ? 0 : x, r0 = row < 0 ? 0 : row;
    int x1 = x + width > fb->width ? fb->width : x + width;
    int r1 = row + height > fb->height ? fb->height : row + height;
    for (int r = r0; r < r1; r++)
        for (int i = x0; i < x1; i++) memcpy(fb->color + ((size_t)r * fb->width + i) * 4u, rgba, 4);
}
