/* Stage 7: per-fragment operations (GL 1.5 specification, chapter 4).
 *
 *   1. interpolate depth (linear in window space) and colour
 *      (perspective-correct: weights lambda_i / w_i, spec 3.5.1 eq. 3.7)
 *   2. the depth test, GL_LESS
 *   3. write depth and colour
 *
 * A pixel's numbers depend only on its triangle, its row and its place in
 * the row's span: depth and screen-linear colours are integer planes set
 * up once per triangle (setup.c), stepped exactly along the span; the
 * perspective-correct colours are exact at the ends of 8-pixel runs and
 * stepped, again in integers, between them. So stepping and computing one
 * fragment alone (explain) give the same bits, and the order in which rows
 * or stripes are drawn never matters.
 */
#include "pipeline.h"

#include <math.h>
#include <string.h>

/* Window depth in [0, 1] to the integer depth buffer (spec 2.11.1):
 * round(z * (2^24 - 1)). Truncating a non-negative value is floor. */
static uint32_t depth_to_fixed(double z)
{
    double d = z * TG_DEPTH_MAX + 0.5;
    if (!(d >= 0.0)) return 0;
    if (d >= TG_DEPTH_MAX) return TG_DEPTH_MAX;
    return (uint32_t)d;
}

/* Depth in fixed point (TG_DEPTH_FRACTION bits below a buffer unit) at
 * the first pixel x0 of a span of row `row`, whose edge functions there
 * are e1, e2; see setup.c. */
static int64_t span_depth(const tg_triangle *t, int x0, int row, int64_t e1, int64_t e2)
{
    if (t->depth_plane)
        return t->depth_origin + (int64_t)(row - t->min_row) * t->depth_dy + (int64_t)(x0 - t->min_x) * t->depth_dx;
    double z = t->z[0] + (double)e1 * t->dz[1] + (double)e2 * t->dz[2];
    double unit = (double)TG_DEPTH_MAX * (double)(1 << TG_DEPTH_FRACTION);
    return tg_floor_to_int64(tg_clamp_abs(z * unit, 4.0 * unit));
}

/* The buffer's 24-bit value: rounded, clamped to [0, 2^24 - 1]. */
static uint32_t depth_from_fixed(int64_t z)
{
    if (z <= 0) return 0;
    int64_t d = (z + ((int64_t)1 << (TG_DEPTH_FRACTION - 1))) >> TG_DEPTH_FRACTION;
    return d >= TG_DEPTH_MAX ? TG_DEPTH_MAX : (uint32_t)d;
}

/* Perspective-correct colour at one pixel (spec 3.5.1, eq. 3.7): the
 * weights lambda_i / w_i, normalised (lambda_i = E_i / area2, and area2
 * cancels), in double; the colour sum in float, as the colours are floats. */
static inline void exact_color(const tg_triangle *t, int64_t e0, int64_t e1, int64_t e2, float rgba[4])
{
    double a0 = (double)e0 * t->inv_w[0], a1 = (double)e1 * t->inv_w[1], a2 = (double)e2 * t->inv_w[2];
    double inv_sum = 1.0 / (a0 + a1 + a2);
    float w0 = (float)(a0 * inv_sum), w1 = (float)(a1 * inv_sum), w2 = (float)(a2 * inv_sum);
    for (int k = 0; k < 4; k++) rgba[k] = w0 * t->color[0][k] + w1 * t->color[1][k] + w2 * t->color[2][k];
}

/* The colour along a row's span [x0, x1] is exact (above) at the ends of
 * runs of TG_RUN pixels, the runs aligned to multiples of TG_RUN in x and
 * cut at the span's ends, and linear in between: one division per run
 * instead of one per pixel. GL allows colours to be interpolated linearly
 * in screen space (GL 1.5 spec 3.5.1, and GL_PERSPECTIVE_CORRECTION_HINT,
 * 5.6); this stays within a fraction of a level of the exact value. A
 * pixel's colour depends only on its triangle, row and x, so every path
 * (the span loop below, one fragment for explain) computes the same bits. */
#define TG_RUN 8

/* Colours between the run ends in 16.16 fixed point of the 0..255 scale,
 * stepped by integer additions. */
#define COLOR_ONE 65536
typedef struct run {
    int first, last;          /* its pixels */
    int end;                  /* where the next exact value is taken (-1: no run yet) */
    int32_t at_first[4];      /* exact colour at first, clamped, 16.16 */
    int32_t at_end[4];        /* the same at end */
    int32_t per_pixel[4];     /* (at_end - at_first) / distance, truncated */
} run;

static int32_t color_fixed(float c)
{
    float v = c * (255.0f * COLOR_ONE) + 0.5f;
    if (!(v >= 0.0f)) return 0;
    if (v >= 255.0f * COLOR_ONE) return 255 * COLOR_ONE;
    return (int32_t)v;
}

/* The exact colour d pixels from the pixel whose edge functions are e. */
static inline void exact_fixed(const tg_triangle *t, const int64_t e[3], const int64_t step[3], int64_t d, int32_t out[4])
{
    float c[4];
    exact_color(t, e[0] + d * step[0], e[1] + d * step[1], e[2] + d * step[2], c);
    for (int k = 0; k < 4; k++) out[k] = color_fixed(c[k]);
}

/* The bounds of the run of span [x0, x1] that holds pixel x: its pixels
 * [*first, *last], and *end, where the next exact value is taken. */
static void run_bounds(int x, int x0, int x1, int *first, int *last, int *end)
{
    int start = x / TG_RUN * TG_RUN;  /* x >= 0: pixels are inside the framebuffer */
    *first = start > x0 ? start : x0;
    *last = start + TG_RUN - 1 < x1 ? start + TG_RUN - 1 : x1;
    *end = start + TG_RUN <= x1 ? start + TG_RUN : x1;
}

/* The run of span [x0, x1] that holds pixel x; e: edge functions at x.
 * *r is a run of the same span before it (or has end -1): where that one
 * ended, this one begins, and its exact colour there is taken over. */
static void run_at(const tg_triangle *t, int x, int x0, int x1, const int64_t e[3], const int64_t step[3], run *r)
{
    int first, last, end;
    run_bounds(x, x0, x1, &first, &last, &end);
    if (r->end == first) memcpy(r->at_first, r->at_end, sizeof r->at_first);
    else exact_fixed(t, e, step, first - x, r->at_first);
    r->first = first, r->last = last, r->end = end;
    for (int k = 0; k < 4; k++) r->per_pixel[k] = 0;
    if (r->end == r->first) return;
    exact_fixed(t, e, step, r->end - x, r->at_end);
    for (int k = 0; k < 4; k++) r->per_pixel[k] = tg_divide_small(r->at_end[k] - r->at_first[k], r->end - r->first);
}

/* A run's colour in 16.16 as a byte: between the clamped ends, so 0..255. */
static inline uint8_t run_level(int32_t c) { return (uint8_t)((uint32_t)(c + COLOR_ONE / 2) >> 16); }

/* Pixel x's colour as bytes; between the clamped ends, so in 0..255. */
static inline void run_bytes(const tg_triangle *t, const run *r, int x, uint8_t out[4])
{
    if (t->flat) {
        for (int k = 0; k < 4; k++) out[k] = tg_unit_to_byte(t->color[0][k]);
        return;
    }
    int32_t n = x - r->first;
    for (int k = 0; k < 4; k++) out[k] = run_level(r->at_first[k] + n * r->per_pixel[k]);
}

/* Affine colours (setup.c, color_plane): the integer planes' values at
 * pixel (x, row), in 1/65536 of a level. */
static void plane_color(const tg_triangle *t, int x, int row, int64_t c[4])
{
    int64_t down = row - t->min_row, right = x - t->min_x;
    for (int k = 0; k < 4; k++) c[k] = t->color_origin[k] + down * t->color_dy[k] + right * t->color_dx[k];
}

static inline uint8_t level_byte(int64_t c)
{
    if (c <= 0) return 0;
    if (c >= 255 * COLOR_ONE) return 255;
    return (uint8_t)((uint64_t)(c + COLOR_ONE / 2) >> 16);  /* COLOR_ONE is 2^16 */
}

/* THE Z-TEST: GL_LESS, the fragment passes if it is nearer than what is stored. */
static int depth_test_passes(uint32_t fragment_depth, uint32_t stored_depth)
{
    return fragment_depth < stored_depth;
}

/* Runs the depth test for a fragment and updates the depth buffer; 1 if the
 * colour is to be written. Counts the fragment for the overdraw view. */
static int depth_stage(const tg_context *ctx, int x, int row, uint32_t d)
{
    tg_framebuffer *fb = ctx->fb;
    size_t i = (size_t)row * (size_t)fb->width + (size_t)x;
    if (fb->overdraw) fb->overdraw[i]++;
    if (!ctx->depth_test) return 1;
    if (!depth_test_passes(d, fb->depth[i])) {
        const tg_slow_motion *slow = ctx->slow;
        if (slow && slow->rejected && slow->count > slow->mark_from) slow->rejected[i] = 1;  /* shown flashing */
        return 0;
    }
    if (ctx->depth_write) fb->depth[i] = d;
    return 1;
}

static uint8_t *pixel(const tg_context *ctx, int x, int row)
{
    return ctx->fb->color + ((size_t)row * (size_t)ctx->fb->width + (size_t)x) * 4u;
}

void tg_fragment(const tg_context *ctx, int x, int row, double z, const float rgba[4])
{
    if (!depth_stage(ctx, x, row, depth_to_fixed(z))) return;
    uint8_t *p = pixel(ctx, x, row);
    for (int k = 0; k < 4; k++) p[k] = tg_unit_to_byte(rgba[k]);
}

/* 3dgen explain: the numbers of this fragment, as used, when its pixel is
 * one of those followed (NULL when not, or when its records are full). */
static tg_fragment_record *probe_record(const tg_context *ctx, const tg_triangle *t, int x, int row, const int64_t e[3],
                                        int64_t z)
{
    const tg_probes *probes = ctx->probe;
    uint32_t slot = probes->slot[(size_t)row * (size_t)ctx->fb->width + (size_t)x];
    if (slot == 0) return NULL;
    tg_probe *p = &probes->pixel[slot - 1];
    p->total++;
    if (p->count == TG_PROBE_MAX) return NULL;
    tg_fragment_record *r = &p->record[p->count++];
    r->primitive = probes->primitive;
    r->mesh = probes->mesh;
    r->coarse = 0;
    r->clipped = probes->clipping;
    for (int i = 0; i < 3; i++) {
        r->x[i] = t->x[i], r->y[i] = t->y[i], r->bias[i] = t->bias[i], r->edge[i] = e[i];
        r->weight[i] = (double)e[i] / (double)t->area2;
        r->vertex_z[i] = t->z[i], r->vertex_inv_w[i] = t->inv_w[i];
        for (int k = 0; k < 4; k++) r->vertex_color[i][k] = t->color[i][k];
    }
    r->area2 = t->area2;
    r->z = (double)z / ((double)TG_DEPTH_MAX * (double)(1 << TG_DEPTH_FRACTION));
    r->depth = depth_from_fixed(z);
    r->depth_before = ctx->fb->depth[(size_t)p->row * (size_t)ctx->fb->width + (size_t)p->x];
    r->flat = t->flat;
    r->linear = t->affine;
    r->front = t->front;
    r->passed = 0;
    return r;
}

void tg_triangle_fragment(const tg_context *ctx, const tg_triangle *t, int x, int row, const int64_t e[3], int x0, int x1,
                          const int64_t step[3])
{
    int64_t back = x - x0;  /* to the span's first pixel */
    int64_t z = span_depth(t, x0, row, e[1] - back * step[1], e[2] - back * step[2]) + back * t->depth_dx;
    tg_fragment_record *record = NULL;
    if (ctx->probe) record = probe_record(ctx, t, x, row, e, z);
    if (!depth_stage(ctx, x, row, depth_from_fixed(z))) return;
    uint8_t *p = pixel(ctx, x, row);
    if (t->affine) {
        int64_t c[4];
        plane_color(t, x, row, c);
        for (int k = 0; k < 4; k++) p[k] = level_byte(c[k]);
    } else {
        run r = {.first = 0, .last = -1, .end = -1};
        if (!t->flat) run_at(t, x, x0, x1, e, step, &r);
        run_bytes(t, &r, x, p);
    }
    if (record) {
        record->passed = 1;
        for (int k = 0; k < 4; k++) record->color[k] = p[k] / 255.0f;
    }
}

/* The pixels [x0, x1] of a row (its depth and colour buffer rows) with
 * affine colours; z and c are the planes' values at x0, stepped: exact
 * integers, the same as the planes evaluated at each x. */
static inline void affine_pixels(const tg_triangle *t, uint32_t *depth, uint8_t *color, int x0, int x1, int64_t z,
                                 const int64_t c[4])
{
    /* four locals, not an array, so that they stay in registers */
    const int64_t dz = t->depth_dx, d0 = t->color_dx[0], d1 = t->color_dx[1], d2 = t->color_dx[2], d3 = t->color_dx[3];
    int64_t c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
    for (int x = x0; x <= x1; x++, z += dz, c0 += d0, c1 += d1, c2 += d2, c3 += d3) {
        uint32_t d = depth_from_fixed(z);
        if (!depth_test_passes(d, depth[x])) continue;
        depth[x] = d;
        uint8_t *p = color + 4 * x;
        p[0] = level_byte(c0), p[1] = level_byte(c1), p[2] = level_byte(c2), p[3] = level_byte(c3);
    }
}

/* The pixels [x0, x1] of a row (its depth and colour buffer rows) with
 * perspective-correct colours, in the runs of run_at and with its numbers:
 * RUN_BATCH runs at a time, the exact colours at their ends first (each
 * independent of the others, so that their divisions overlap), then their
 * pixels, the colour stepped (at_first + n per_pixel, exact integers, as
 * run_bytes). z: the depth at x0, e: the edge functions there. */
#define RUN_BATCH 16
static void perspective_pixels(const tg_triangle *t, uint32_t *depth, uint8_t *color, int x0, int x1, int64_t z,
                               const int64_t e[3], const int64_t step[3])
{
    const int64_t dz = t->depth_dx;
    int32_t at_first[4];
    exact_fixed(t, e, step, 0, at_first);
    for (int x = x0; x <= x1;) {
        int first[RUN_BATCH], last[RUN_BATCH], end[RUN_BATCH], n = 0;
        for (int p = x; n < RUN_BATCH && p <= x1; p = last[n++] + 1) run_bounds(p, x0, x1, &first[n], &last[n], &end[n]);
        int32_t at_end[RUN_BATCH][4];
        for (int i = 0; i < n; i++)
            if (end[i] != first[i]) exact_fixed(t, e, step, end[i] - x0, at_end[i]);
        for (int i = 0; i < n; i++) {
            int32_t c0 = at_first[0], c1 = at_first[1], c2 = at_first[2], c3 = at_first[3], d0 = 0, d1 = 0, d2 = 0, d3 = 0;
            if (end[i] != first[i]) {
                int apart = end[i] - first[i];
                d0 = tg_divide_small(at_end[i][0] - c0, apart), d1 = tg_divide_small(at_end[i][1] - c1, apart);
                d2 = tg_divide_small(at_end[i][2] - c2, apart), d3 = tg_divide_small(at_end[i][3] - c3, apart);
                memcpy(at_first, at_end[i], sizeof at_first);  /* where this run ends, the next begins */
            }
            for (int px = first[i]; px <= last[i]; px++, z += dz, c0 += d0, c1 += d1, c2 += d2, c3 += d3) {
                uint32_t d = depth_from_fixed(z);
                if (!depth_test_passes(d, depth[px])) continue;
                depth[px] = d;
                uint8_t *p = color + 4 * px;
                p[0] = run_level(c0), p[1] = run_level(c1), p[2] = run_level(c2), p[3] = run_level(c3);
            }
        }
        x = last[n - 1] + 1;
    }
}

/* Are fragments drawn without anyone watching them one by one, with the
 * usual depth state? Then the hot loops below apply. */
static int fragments_unobserved(const tg_context *ctx)
{
    return !ctx->probe && !ctx->slow && !ctx->fb->overdraw && ctx->depth_test && ctx->depth_write;
}

int tg_plane_walk_start(const tg_context *ctx, const tg_triangle *t, int first_row, tg_plane_walk *w)
{
    if (!t->depth_plane || !t->affine || !fragments_unobserved(ctx)) return 0;
    w->z = t->depth_origin + (int64_t)(first_row - t->min_row) * t->depth_dy;
    plane_color(t, t->min_x, first_row, w->c);
    return 1;
}

void tg_plane_span(const tg_context *ctx, const tg_triangle *t, const tg_plane_walk *w, int row, int x0, int x1)
{
    const tg_framebuffer *fb = ctx->fb;
    int64_t right = x0 - t->min_x, c[4];
    for (int k = 0; k < 4; k++) c[k] = w->c[k] + right * t->color_dx[k];
    affine_pixels(t, fb->depth + (size_t)row * (size_t)fb->width, fb->color + (size_t)row * (size_t)fb->width * 4u, x0,
                  x1, w->z + right * t->depth_dx, c);
}

/* A row's span. When nobody watches single fragments (explain, slow
 * motion, the overdraw count) this is the hot loop of the renderer: the
 * same numbers as tg_triangle_fragment, with the buffers' row pointers and
 * the state tests hoisted out, and each run's colours computed once. */
void tg_triangle_span(const tg_context *ctx, const tg_triangle *t, int row, int x0, int x1, int64_t e0, int64_t e1,
                      int64_t e2, const int64_t step[3])
{
    tg_framebuffer *fb = ctx->fb;
    if (!fragments_unobserved(ctx)) {
        for (int x = x0; x <= x1; x++, e0 += step[0], e1 += step[1], e2 += step[2]) {
            int64_t e[3] = {e0, e1, e2};
            tg_triangle_fragment(ctx, t, x, row, e, x0, x1, step);
        }
        return;
    }
    uint32_t *depth = fb->depth + (size_t)row * (size_t)fb->width;
    uint8_t *color = fb->color + (size_t)row * (size_t)fb->width * 4u;
    int64_t z = span_depth(t, x0, row, e1, e2);
    const int64_t dz = t->depth_dx;
    if (t->affine) {  /* small triangles, most of them: no division at all */
        int64_t c[4];
        plane_color(t, x0, row, c);
        affine_pixels(t, depth, color, x0, x1, z, c);
        return;
    }
    if (t->flat) {
        run r = {.first = 0, .last = -1, .end = -1};
        for (int x = x0; x <= x1; x++, z += dz) {
            uint32_t d = depth_from_fixed(z);
            if (!depth_test_passes(d, depth[x])) continue;
            depth[x] = d;
            run_bytes(t, &r, x, color + 4 * x);
        }
        return;
    }
    int64_t e[3] = {e0, e1, e2};
    perspective_pixels(t, depth, color, x0, x1, z, e, step);
}
