/* Stages 2 and 5, four vertices at a time: the wide twin of
 * tg_vertex_positions followed by tg_window_snapped_inside, for a run of
 * vertices inside the clip volume (most of the wall from outside at full
 * detail: a million vertices a frame).
 *
 * Lane k does exactly what the scalar code does for vertex k, operation by
 * operation and in the same order: the float products and sums of the
 * clip position (vertex.c's clip_of; its last term e[12 + r] * 1.0f is
 * e[12 + r] itself), its conversion to double, the division for 1/w, the
 * window products and sums (viewport.c), and the snap, whose scalar
 * truncate-and-correct is floor(s) for the numbers that reach it (inside
 * the snap limit) and is floor(s) here. IEEE 754 rounds each of these the
 * same in a vector lane as in a scalar register, and nothing is fused (no
 * FMA is enabled here, and -ffp-contract=off): the same bits, which the
 * tests check against the scalar path (ctx->wide_vertex = 0).
 *
 * Built with AVX2 on x86-64 with GCC or Clang (TG_WIDE_LANES, pipeline.h),
 * and used only where the processor has it (tg_wide_vertex_available,
 * ctx->wide_vertex); elsewhere tg_vertex_window_inside runs the scalar
 * code. */
#include "../pipeline.h"

#include <string.h>

#if TG_WIDE_LANES
#include <immintrin.h>

/* The window map of viewport.c, as lanes. */
typedef struct wide_map { __m256d half_w, x0, half_h, y0, height, z_scale, z_offset, subpixel, half, one; } wide_map;

__attribute__((target("avx2"))) static wide_map wide_map_of(const tg_context *ctx)
{
    const tg_viewport *vp = &ctx->viewport;
    double half_w = vp->width / 2.0, half_h = vp->height / 2.0;
    wide_map m;
    m.half_w = _mm256_set1_pd(half_w), m.x0 = _mm256_set1_pd(vp->x + half_w);
    m.half_h = _mm256_set1_pd(half_h), m.y0 = _mm256_set1_pd(vp->y + half_h);
    m.height = _mm256_set1_pd((double)ctx->fb->height);
    m.z_scale = _mm256_set1_pd((ctx->depth_far - ctx->depth_near) / 2.0);
    m.z_offset = _mm256_set1_pd((ctx->depth_near + ctx->depth_far) / 2.0);
    m.subpixel = _mm256_set1_pd((double)TG_SUBPIXEL_ONE), m.half = _mm256_set1_pd(0.5), m.one = _mm256_set1_pd(1.0);
    return m;
}

/* clip row r of four points: ((e[r] x + e[4 + r] y) + e[8 + r] z) + e[12 + r]. */
__attribute__((target("avx2"))) static __m128 clip_row(const float *e, int r, __m128 x, __m128 y, __m128 z)
{
    __m128 s = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(e[r]), x), _mm_mul_ps(_mm_set1_ps(e[4 + r]), y));
    s = _mm_add_ps(s, _mm_mul_ps(_mm_set1_ps(e[8 + r]), z));
    return _mm_add_ps(s, _mm_set1_ps(e[12 + r]));
}

/* snap_unclamped: floor(coordinate * TG_SUBPIXEL_ONE + 0.5). */
__attribute__((target("avx2"))) static __m128i snap4(const wide_map *m, __m256d coordinate)
{
    __m256d s = _mm256_add_pd(_mm256_mul_pd(coordinate, m->subpixel), m->half);
    return _mm256_cvttpd_epi32(_mm256_round_pd(s, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
}

__attribute__((target("avx2"))) static void wide_run(const tg_context *ctx, const tg_transform *xf, const float *positions,
                                                    size_t n, int32_t sx[TG_VERTEX_RUN], int32_t sy[TG_VERTEX_RUN],
                                                    double z[TG_VERTEX_RUN], double inv_w[TG_VERTEX_RUN])
{
    const float *e = xf->mvp.m;
    const wide_map m = wide_map_of(ctx);
    float last[12];  /* a last group of fewer than four, padded with its first point */
    for (size_t i = 0; i < TG_VERTEX_RUN; i += 4) {
        const float *p = positions + 3 * i;
        if (i + 4 > n) {
            size_t have = i < n ? n - i : 0;
            for (size_t k = 0; k < 4; k++) memcpy(last + 3 * k, positions + 3 * (k < have ? i + k : 0), 3 * sizeof(float));
            p = last;
        }
        __m128 px = _mm_setr_ps(p[0], p[3], p[6], p[9]), py = _mm_setr_ps(p[1], p[4], p[7], p[10]),
               pz = _mm_setr_ps(p[2], p[5], p[8], p[11]);
        __m256d cx = _mm256_cvtps_pd(clip_row(e, 0, px, py, pz)), cy = _mm256_cvtps_pd(clip_row(e, 1, px, py, pz));
        __m256d cz = _mm256_cvtps_pd(clip_row(e, 2, px, py, pz)), cw = _mm256_cvtps_pd(clip_row(e, 3, px, py, pz));
        __m256d inv = _mm256_div_pd(m.one, cw);
        __m256d wx = _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(cx, inv), m.half_w), m.x0);
        __m256d wy = _mm256_sub_pd(m.height, _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(cy, inv), m.half_h), m.y0));
        __m256d wz = _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(cz, inv), m.z_scale), m.z_offset);
        _mm_storeu_si128((__m128i *)(sx + i), snap4(&m, wx));
        _mm_storeu_si128((__m128i *)(sy + i), snap4(&m, wy));
        _mm256_storeu_pd(z + i, wz);
        _mm256_storeu_pd(inv_w + i, inv);
    }
}

#endif

void tg_vertex_window_inside(const tg_context *ctx, const tg_transform *xf, const float *positions, size_t n,
                             int32_t sx[TG_VERTEX_RUN], int32_t sy[TG_VERTEX_RUN], double z[TG_VERTEX_RUN],
                             double inv_w[TG_VERTEX_RUN])
{
#if TG_WIDE_LANES
    if (ctx->wide_vertex) {
        wide_run(ctx, xf, positions, n, sx, sy, z, inv_w);
        return;
    }
#endif
    float padded[3 * TG_VERTEX_RUN];
    if (n < TG_VERTEX_RUN) {  /* a short run, padded with its first point (inside too) */
        for (size_t k = 0; k < TG_VERTEX_RUN; k++) memcpy(padded + 3 * k, positions + 3 * (k < n ? k : 0), 3 * sizeof(float));
        positions = padded;
    }
    tg_clip_run clip;
    tg_vertex_positions(xf, positions, &clip);
    tg_window_snapped_inside(ctx, &clip, sx, sy, z, inv_w);
}
