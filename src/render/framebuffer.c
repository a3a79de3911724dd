/* Stage 8: the framebuffer: an RGBA8 colour buffer stored top row first
 * (as PNG files and SDL surfaces are), a 24-bit depth buffer, and an
 * optional per-pixel fragment counter for the overdraw stage view. */
#include "pipeline.h"

#include <stdlib.h>
#include <string.h>

static int valid_size(int width, int height)
{
    return width > 0 && height > 0 && width <= TG_MAX_SIZE && height <= TG_MAX_SIZE;
}

int tg_framebuffer_init(tg_framebuffer *fb, int width, int height)
{
    return tg_framebuffer_init_with(fb, width, height, (tg_allocator){0});
}

int tg_framebuffer_init_with(tg_framebuffer *fb, int width, int height, tg_allocator allocator)
{
    memset(fb, 0, sizeof *fb);
    fb->allocator = allocator;
    if (!valid_size(width, height)) return -1;
    size_t n = (size_t)width * (size_t)height;
    fb->color = tg_alloc(&allocator, n * 4u);
    fb->depth = tg_alloc(&allocator, n * sizeof *fb->depth);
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
    if (tg_framebuffer_init_with(&fresh, width, height, fb->allocator) != 0) return -1;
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
    tg_release(&fb->allocator, fb->color);
    tg_release(&fb->allocator, fb->depth);
    free(fb->overdraw);
    memset(fb, 0, sizeof *fb);
}

/* Rows [r0, r1) cleared. */
static void clear_rows(tg_framebuffer *fb, tg_color c, int r0, int r1)
{
    size_t first = (size_t)r0 * (size_t)fb->width, end = (size_t)r1 * (size_t)fb->width;
    uint8_t rgba[4] = {tg_unit_to_byte(c.r), tg_unit_to_byte(c.g), tg_unit_to_byte(c.b), tg_unit_to_byte(c.a)};
    for (size_t i = first; i < end; i++) memcpy(fb->color + 4 * i, rgba, 4);
    for (size_t i = first; i < end; i++) fb->depth[i] = TG_DEPTH_MAX;
    if (fb->overdraw) memset(fb->overdraw + first, 0, (end - first) * sizeof *fb->overdraw);
}

void tg_framebuffer_clear(tg_framebuffer *fb, tg_color c) { clear_rows(fb, c, 0, fb->height); }

/* A large framebuffer is 16 MB to write: bands of rows, one task each. */
#define CLEAR_ROWS 64
typedef struct { tg_framebuffer *fb; tg_color c; } clear_job;

static void clear_band(void *data, size_t task)
{
    const clear_job *job = data;
    int r0 = (int)task * CLEAR_ROWS, r1 = r0 + CLEAR_ROWS < job->fb->height ? r0 + CLEAR_ROWS : job->fb->height;
    clear_rows(job->fb, job->c, r0, r1);
}

static void clear_in_bands(tg_context *ctx, tg_color c)
{
    clear_job job = {ctx->fb, c};
    tg_executor_run(&ctx->executor, (size_t)(ctx->fb->height + CLEAR_ROWS - 1) / CLEAR_ROWS, clear_band, &job);
}

void tg_clear(tg_context *ctx, tg_color c)
{
    tg_context_internal *in = tg_internal(ctx);
    if (!in) {  /* nowhere to note it: done now */
        clear_in_bands(ctx, c);
        return;
    }
    in->occlusion.valid = 0;  /* the summary was of the depths just cleared */
    in->clear_pending = 1;
    in->clear_color = c;
}

void tg_clear_pending_rows(const tg_context *ctx, int r0, int r1)
{
    const tg_context_internal *in = ctx->internal;
    if (in && in->clear_pending) clear_rows(ctx->fb, in->clear_color, r0, r1 < ctx->fb->height ? r1 : ctx->fb->height);
}

void tg_clear_pending_done(tg_context *ctx)
{
    if (ctx->internal) ctx->internal->clear_pending = 0;
}

void tg_complete_clear(tg_context *ctx)
{
    tg_context_internal *in = ctx->internal;
    if (!in || !in->clear_pending) return;
    in->clear_pending = 0;
    clear_in_bands(ctx, in->clear_color);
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
