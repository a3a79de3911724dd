/* Occlusion culling (src/render/fast/occlusion.c): it skips what is hidden, and
 * skipping never changes a pixel. */
#include "support.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/pages.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"
#include "render/pipeline.h"

static uint32_t next_random(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static float uniform(uint32_t *s, float lo, float hi) { return lo + (hi - lo) * (float)next_random(s) / 16777216.0f; }

/* A wall across part of the view, then random spheres: whenever one is
 * reported occluded, triangles inside it must leave colour and depth as
 * they were. Some must be reported occluded and some not. */
static void test_occluded_spheres_change_nothing(void **state)
{
    (void)state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 120, 100), 0);
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    ctx.projection = tg_perspective(60, 1.2, 0.5, 100);
    tg_framebuffer_clear(&fb, (tg_color){0, 0, 0, 1});
    tg_color grey = {0.5f, 0.5f, 0.5f, 1};
    tg_vertex wall[4] = {{tg_v3(-4, -3, -5), tg_v3(0, 0, 1), grey}, {tg_v3(1, -3, -5), tg_v3(0, 0, 1), grey},
                         {tg_v3(1, 3, -4), tg_v3(0, 0, 1), grey}, {tg_v3(-4, 3, -4), tg_v3(0, 0, 1), grey}};
    tg_draw_polygon(&ctx, wall, 4);
    tg_occlusion_begin(&ctx);
    tg_occlusion_refresh(&ctx);
    size_t n = (size_t)fb.width * fb.height;
    uint32_t *depth = malloc(n * sizeof *depth);
    uint8_t *color = malloc(n * 4);
    assert_non_null(depth);
    assert_non_null(color);
    memcpy(depth, fb.depth, n * sizeof *depth);
    memcpy(color, fb.color, n * 4);
    uint32_t seed = 7;
    int occluded = 0, visible = 0;
    for (int i = 0; i < 2000; i++) {
        tg_vec3 c = tg_v3(uniform(&seed, -8, 4), uniform(&seed, -5, 5), uniform(&seed, -20, -3));
        float r = uniform(&seed, 0.05f, 1.5f);
        if (!tg_sphere_occluded(&ctx, c, r)) {
            visible++;
            continue;
        }
        occluded++;
        for (int k = 0; k < 8; k++) {
            tg_color red = {1, 0, 0, 1};
            tg_vertex t[3];
            for (int j = 0; j < 3; j++) {
                tg_vec3 d;
                do d = tg_v3(uniform(&seed, -1, 1), uniform(&seed, -1, 1), uniform(&seed, -1, 1));
                while (tg_v3_dot(d, d) > 1.0f);
                t[j] = (tg_vertex){tg_v3_add(c, tg_v3_scale(d, r)), tg_v3(0, 0, 1), red};
            }
            tg_draw_polygon(&ctx, t, 3);
        }
        assert_memory_equal(fb.depth, depth, n * sizeof *depth);
        assert_memory_equal(fb.color, color, n * 4);
    }
    assert_true(occluded > 100);
    assert_true(visible > 100);
    free(depth);
    free(color);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
}

/* The same wall, then a mesh of small random triangles drawn in one
 * batch, with and without an occlusion summary of the wall: with it, the
 * set-up phase drops the triangles behind the wall (fewer rasterised), and
 * the images are the same bit for bit. */
static void test_hidden_triangles_are_dropped_unchanged(void **state)
{
    (void)state;
    enum { TRIANGLES = 3000 };
    float *positions = malloc(TRIANGLES * 9 * sizeof *positions), *colors = malloc(TRIANGLES * 12 * sizeof *colors);
    uint32_t *indices = malloc(TRIANGLES * 3 * sizeof *indices);
    assert_non_null(positions);
    assert_non_null(colors);
    assert_non_null(indices);
    uint32_t seed = 11;
    for (int i = 0; i < TRIANGLES; i++) {
        tg_vec3 c = tg_v3(uniform(&seed, -8, 4), uniform(&seed, -5, 5), uniform(&seed, -20, -2));
        for (int j = 0; j < 3; j++) {
            float *p = positions + 9 * i + 3 * j, *q = colors + 12 * i + 4 * j;
            p[0] = c.x + uniform(&seed, -0.3f, 0.3f), p[1] = c.y + uniform(&seed, -0.3f, 0.3f), p[2] = c.z + uniform(&seed, -0.3f, 0.3f);
            q[0] = uniform(&seed, 0, 1), q[1] = uniform(&seed, 0, 1), q[2] = uniform(&seed, 0, 1), q[3] = 1;
            indices[3 * i + j] = (uint32_t)(3 * i + j);
        }
    }
    tg_mesh mesh = {3 * TRIANGLES, positions, NULL, colors, TRIANGLES, indices};
    tg_framebuffer fb[2];
    tg_context ctx[2];
    tg_color grey = {0.5f, 0.5f, 0.5f, 1};
    tg_vertex wall[4] = {{tg_v3(-4, -3, -5), tg_v3(0, 0, 1), grey}, {tg_v3(1, -3, -5), tg_v3(0, 0, 1), grey},
                         {tg_v3(1, 3, -4), tg_v3(0, 0, 1), grey}, {tg_v3(-4, 3, -4), tg_v3(0, 0, 1), grey}};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(tg_framebuffer_init(&fb[k], 120, 100), 0);
        tg_context_init(&ctx[k], &fb[k]);
        ctx[k].projection = tg_perspective(60, 1.2, 0.5, 100);
        tg_clear(&ctx[k], (tg_color){0, 0, 0, 1});
        tg_draw_polygon(&ctx[k], wall, 4);
        tg_occlusion_begin(&ctx[k]);
        if (k == 0) tg_occlusion_refresh(&ctx[k]);  /* the summary: of the wall alone */
        ctx[k].stats = (tg_frame_stats){0, 0, 0};
        assert_int_equal(tg_draw_mesh(&ctx[k], &mesh), 0);
    }
    size_t n = (size_t)fb[0].width * fb[0].height;
    assert_memory_equal(fb[0].depth, fb[1].depth, n * sizeof *fb[0].depth);
    assert_memory_equal(fb[0].color, fb[1].color, n * 4);
    assert_true(ctx[0].stats.drawn > 100);
    assert_true(ctx[0].stats.drawn + 100 < ctx[1].stats.drawn);  /* many were behind the wall */
    for (int k = 0; k < 2; k++) {
        tg_context_free(&ctx[k]);
        tg_framebuffer_free(&fb[k]);
    }
    free(positions);
    free(colors);
    free(indices);
}

/* The digestive model's tube and scene, and a framebuffer of the given
 * size with a context drawing into it, for the tests below. */
typedef struct digestive {
    tg_centreline line;
    tg_tube tube;
    tg_scene scene;
    tg_framebuffer fb;
    tg_context ctx;
} digestive;

static void digestive_load(digestive *d, int width, int height)
{
    tg_error err;
    assert_int_equal(tg_centreline_load("data/digestive.txt", &d->line, &err), 0);
    tg_tube_options opt = tg_tube_defaults(&d->line);
    assert_int_equal(tg_tube_build(&d->line, &opt, &d->tube, &err), 0);
    d->scene = tg_scene_make(&d->line, &d->tube);
    assert_int_equal(tg_framebuffer_init(&d->fb, width, height), 0);
    tg_context_init(&d->ctx, &d->fb);
}

static void digestive_free(digestive *d)
{
    tg_context_free(&d->ctx);
    tg_framebuffer_free(&d->fb);
    tg_tube_free(&d->tube);
    tg_centreline_free(&d->line);
}

/* Inside the digestive tract most of the tube is behind the first bend:
 * the culled frame is the same image as the frame drawn in full (counting
 * overdraw turns culling off), and most chunks are found hidden. */
static void test_inside_view_culls_hidden_chunks(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 200, 200);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    tg_view view = tg_view_start();
    tg_framebuffer *fb = &d.fb;
    tg_context *ctx = &d.ctx;
    assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
    size_t n = (size_t)fb->width * fb->height * 4;
    uint8_t *culled = malloc(n);
    assert_non_null(culled);
    memcpy(culled, fb->color, n);

    tg_occlusion_refresh(ctx);
    size_t hidden = 0;
    for (size_t i = 0; i < d.tube.chunk_count; i++) hidden += (size_t)tg_sphere_occluded(ctx, d.tube.chunks[i].centre, d.tube.chunks[i].radius);
    assert_true(hidden * 2 > d.tube.chunk_count);

    assert_int_equal(tg_framebuffer_count_overdraw(fb), 0);
    assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
    assert_memory_equal(fb->color, culled, n);
    free(culled);
    digestive_free(&d);
}

/* The level of detail keeps the image: in the digestive model, seen from
 * inside and from outside, under 1% of pixels differ from full detail by
 * more than 2 levels at 500x500 (issue 6; the bench prints the same
 * measure). Smaller images show the tube thinner, with relatively more
 * edge pixels: at 300x300 the side views differ in about 1.3%. */
static void test_level_of_detail_keeps_the_image(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 500, 500);  /* the size the issue sets the 1% at */
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    tg_framebuffer *fb = &d.fb;
    tg_context *ctx = &d.ctx;
    size_t n = (size_t)fb->width * fb->height;
    uint8_t *lod = malloc(n * 4);
    assert_non_null(lod);
    for (int k = 0; k < 4; k++) {
        tg_view view = tg_view_start();
        if (k == 1) view.at = 1250;
        if (k == 2) view.kind = TG_VIEW_LEFT;
        if (k == 3) view.kind = TG_VIEW_FRONT;
        style.lod = 1;
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        size_t submitted = ctx->stats.submitted;
        memcpy(lod, fb->color, n * 4);
        style.lod = 0;
        style.inner_cull = 0;  /* the reference: every triangle of the mesh, every face */
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        style.inner_cull = 1;
        assert_true(submitted * 2 < ctx->stats.submitted);  /* it does draw less */
        size_t off = tg_pixels_off(lod, fb->color, n);
        print_message("view %d: %zu of %zu pixels more than 2 levels off, %zu of %zu triangles\n", k, off, n, submitted,
                      ctx->stats.submitted);
        assert_true(off * 100 < n);
    }
    free(lod);
    digestive_free(&d);
}

/* The centre of ring r of the digestive tube's first chunk (vertices k and
 * k + n/2 of a ring are opposite ends of a diameter). */
static tg_vec3 ring_centre(const tg_tube *t, size_t r)
{
    size_t n = (size_t)t->sides, a = t->chunks[0].first_vertex + r * n, b = a + n / 2;
    const float *p = t->positions + 3 * a, *q = t->positions + 3 * b;
    return tg_v3((p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2);
}

/* The wall's inner face is culled from outside the tube (src/scene/
 * inner_wall.c), and only there: not with the eye inside the tube, not
 * looking into an open end, not in the wireframe stage. */
static void test_inner_wall_culled_only_from_outside(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 200, 200);
    tg_context *ctx = &d.ctx;
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    int way;
    for (int k = 0; k < 4; k++) {
        tg_view outside = tg_view_start();
        outside.kind = (tg_view_kind)(TG_VIEW_FRONT + k);
        assert_int_equal(tg_render_main(ctx, &d.scene, &outside, &style), 0);
        assert_int_equal(tg_inner_wall_cull(ctx, &d.tube, &way), TG_CULL_BACK);
        assert_int_not_equal(way, 0);
    }
    tg_view inside = tg_view_start();
    inside.at = 1250;
    assert_int_equal(tg_render_main(ctx, &d.scene, &inside, &style), 0);
    assert_int_equal(tg_inner_wall_cull(ctx, &d.tube, &way), TG_CULL_NONE);

    tg_vec3 c0 = ring_centre(&d.tube, 0), c1 = ring_centre(&d.tube, 1);
    tg_vec3 back = tg_v3_normalize(tg_v3_sub(c0, c1));
    tg_view mouth = tg_view_start();
    mouth.kind = TG_VIEW_CUSTOM;
    mouth.eye = tg_v3_add(c0, tg_v3_scale(back, 4 * d.tube.chunks[0].tube_radius));
    mouth.aim = c0;
    mouth.up = fabsf(back.y) < 0.9f ? tg_v3(0, 1, 0) : tg_v3(1, 0, 0);
    assert_int_equal(tg_render_main(ctx, &d.scene, &mouth, &style), 0);
    assert_int_equal(tg_inner_wall_cull(ctx, &d.tube, &way), TG_CULL_NONE);

    tg_view side = tg_view_start();
    side.kind = TG_VIEW_LEFT;
    style.stage = TG_STAGE_WIREFRAME;
    assert_int_equal(tg_render_main(ctx, &d.scene, &side, &style), 0);
    assert_int_equal(tg_inner_wall_cull(ctx, &d.tube, &way), TG_CULL_NONE);
    digestive_free(&d);
}

/* Culling the inner face from outside draws far fewer triangles and keeps
 * the image: only pixels that a line of sight grazes exactly along the
 * silhouette may change (over the four external views and eight spun or
 * zoomed ones at 300x300: at most 2 pixels a view; one of them changes by
 * 10 levels), with the level of detail and at full detail alike. The
 * quads wholly on the far side are not even submitted. Where an open end
 * is in sight nothing is culled. */
static void test_inner_wall_culling_keeps_the_image(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 300, 300);
    tg_framebuffer *fb = &d.fb;
    tg_context *ctx = &d.ctx;
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    size_t n = (size_t)fb->width * fb->height;
    uint8_t *culled = malloc(n * 4);
    assert_non_null(culled);
    int culled_views = 0, third_left_out = 0;
    for (int k = 0; k < 24; k++) {
        tg_view view = tg_view_start();
        view.kind = (tg_view_kind)(TG_VIEW_FRONT + k % 4);
        if (k % 12 >= 4) view.rotate[0] = 37.0 * k, view.rotate[1] = 71.0 * k, view.zoom = k % 12 >= 8 ? 2.0 : 1.0;
        style.lod = k < 12;  /* then full detail */
        style.inner_cull = 1;
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        size_t drawn = ctx->stats.drawn, submitted = ctx->stats.submitted;
        memcpy(culled, fb->color, n * 4);
        int way, applies = tg_inner_wall_cull(ctx, &d.tube, &way) != TG_CULL_NONE;
        style.inner_cull = 0;
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        size_t changed = 0;
        for (size_t i = 0; i < n; i++) changed += memcmp(culled + 4 * i, fb->color + 4 * i, 4) != 0;
        if (applies) {
            culled_views++;
            assert_true(drawn * 10 < ctx->stats.drawn * 7);
            /* the far side is not even submitted; at full detail, where the
             * far side is one arc of sides for a whole chunk (far_arcs.c), less of
             * it where chunks turn from the eye, but up to a third in views
             * across the tube */
            if (style.lod) assert_true(submitted * 20 < ctx->stats.submitted * 17);
            else assert_true(submitted * 20 < ctx->stats.submitted * 19), third_left_out += submitted * 4 < ctx->stats.submitted * 3;
            assert_true(changed <= 2);
        } else {
            assert_int_equal(drawn, ctx->stats.drawn);  /* an open end in sight: nothing culled */
            assert_int_equal(submitted, ctx->stats.submitted);
            assert_int_equal(changed, 0);
        }
    }
    assert_true(culled_views >= 16);
    assert_true(third_left_out >= 4);
    free(culled);
    digestive_free(&d);
}

/* Draws every chunk of the wall at full detail, in index order, as grids
 * (tg_draw_grid_part) or through their indices, in one batch, with the
 * frame's camera and lights as tg_render_main set them. */
enum { INDEXED, GRIDS, BOUNDED_GRIDS };
static void draw_wall(tg_context *ctx, const tg_tube *t, int as_grids, tg_color background)
{
    tg_clear(ctx, background);
    ctx->stats = (tg_frame_stats){0, 0, 0};
    tg_begin_batch(ctx);
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles) continue;
        size_t rings = (size_t)c->segments + 1;
        int rc = as_grids == BOUNDED_GRIDS ? tg_draw_grid_part_bounded(ctx, &t->mesh, c->first_vertex, t->sides, rings,
                                                                       c->first_triangle, c->centre, c->radius, (tg_quad_arc){0, 0})
                 : as_grids == GRIDS ? tg_draw_grid_part(ctx, &t->mesh, c->first_vertex, t->sides, rings, c->first_triangle)
                                     : tg_draw_mesh_part(ctx, &t->mesh, c->first_vertex, c->vertex_count,
                                                         c->first_triangle, c->triangle_count);
        assert_int_equal(rc, 0);
    }
    tg_end_batch(ctx);
}

/* View k of the grid tests: the four outside views (the front one spun
 * and zoomed), then the start and three inside views along the tube. */
static tg_view grid_test_view(int k)
{
    tg_view view = tg_view_start();
    if (k < 4) view.kind = (tg_view_kind)(TG_VIEW_FRONT + k);
    if (k == 1) view.rotate[0] = 40, view.zoom = 2;
    if (k == 5) view.at = 600, view.turn[0] = 80;
    if (k == 6) view.at = 1800.5, view.look_back = 1;
    if (k == 7) view.at = 2400, view.turn[1] = -60;
    return view;
}

/* A tube's chunks drawn as grids, without their indices being read, give
 * the very pixels and counts that drawing them through their indices does:
 * from outside (where most quads fall between pixel centres), from inside
 * (the near plane cutting the wall: clipped triangles), on one thread and
 * on three, and when parts run out of item room and are resumed; and so
 * do grids that give a bounding sphere (tg_draw_grid_part_bounded, the
 * clip-plane tests left out where the sphere is inside), with each way of
 * lighting. And the wall's indices are the grid's: tube_wall.c and the grid
 * agree. */
static void test_grid_draws_match_indexed_draws(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 300, 300);
    tg_context *ctx = &d.ctx;
    const tg_tube *t = &d.tube;
    size_t n = (size_t)t->sides;
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles) continue;
        for (size_t r = 0; r < (size_t)c->segments; r++)
            for (size_t k = 0; k < n; k++) {
                const uint32_t *q = t->mesh.indices + 3 * (c->first_triangle + 2 * (r * n + k));
                size_t a = c->first_vertex + r * n + k, b = c->first_vertex + r * n + (k + 1) % n;
                assert_true(q[0] == a && q[1] == b && q[2] == b + n && q[3] == a && q[4] == b + n && q[5] == a + n);
            }
    }
    size_t pixels = (size_t)d.fb.width * d.fb.height;
    uint8_t *indexed = malloc(pixels * 4);
    assert_non_null(indexed);
    tg_pool *pool = tg_pool_create(3);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.lod = 0;
    /* An eye a twentieth of the radius inside the wall, looking along it:
     * the near plane cuts the wall beside it. */
    const float *w2 = t->positions + 3 * (t->chunks[0].first_vertex + 2 * n), *w6 = t->positions + 3 * (t->chunks[0].first_vertex + 6 * n);
    tg_vec3 c2 = ring_centre(t, 2), c6 = ring_centre(t, 6);
    tg_view close = tg_view_start();
    close.kind = TG_VIEW_CUSTOM;
    close.eye = tg_v3(c2.x + 0.95f * (w2[0] - c2.x), c2.y + 0.95f * (w2[1] - c2.y), c2.z + 0.95f * (w2[2] - c2.z));
    close.aim = tg_v3(c6.x + 0.95f * (w6[0] - c6.x), c6.y + 0.95f * (w6[1] - c6.y), c6.z + 0.95f * (w6[2] - c6.z));
    close.up = tg_v3(c2.x - close.eye.x, c2.y - close.eye.y, c2.z - close.eye.z);
    size_t resumed = 0;
    for (int k = 0; k < 9; k++) {
        tg_view view = k == 8 ? close : grid_test_view(k);
        ctx->executor = k % 2 ? tg_pool_executor(pool) : (tg_executor){0};
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);  /* the camera and lights */
        draw_wall(ctx, t, INDEXED, style.background);
        memcpy(indexed, d.fb.color, pixels * 4);
        tg_frame_stats before = ctx->stats;
        for (int way = GRIDS; way <= BOUNDED_GRIDS; way++) {
            size_t rounds = tg_batch_rounds(ctx);
            draw_wall(ctx, t, way, style.background);
            resumed += tg_batch_rounds(ctx) - rounds;
            assert_memory_equal(d.fb.color, indexed, pixels * 4);
            assert_int_equal(ctx->stats.submitted, before.submitted);
            assert_int_equal(ctx->stats.drawn, before.drawn);
            assert_int_equal(ctx->stats.fragments, before.fragments);
        }
        assert_true(before.drawn > 1000);
    }
    /* Inside views after outside ones: grid parts ran out of the room the
     * outside shares gave them, and were resumed (src/render/fast/batch.c). */
    assert_true(resumed > 0);
    /* Grid parts light their vertices themselves: the same colours with
     * one-sided lighting (the thesis's preset), flat shading, no lighting,
     * and normals as colours, from outside and from inside the wall. */
    for (int k = 0; k < 8; k++) {
        tg_style other = tg_style_for(k % 4 == 0 ? TG_PRESET_SEED : TG_PRESET_DEFAULT);
        other.lod = 0;
        other.stage = k % 4 == 1 ? TG_STAGE_FLAT : k % 4 == 2 ? TG_STAGE_UNLIT : k % 4 == 3 ? TG_STAGE_NORMALS : TG_STAGE_FINAL;
        tg_view view = tg_view_start();
        if (k < 4) view.kind = TG_VIEW_LEFT;
        else view = close;
        ctx->executor = tg_pool_executor(pool);
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &other), 0);
        draw_wall(ctx, t, INDEXED, other.background);
        memcpy(indexed, d.fb.color, pixels * 4);
        size_t drawn = ctx->stats.drawn;
        draw_wall(ctx, t, BOUNDED_GRIDS, other.background);
        assert_memory_equal(d.fb.color, indexed, pixels * 4);
        assert_int_equal(ctx->stats.drawn, drawn);
        assert_true(drawn > 1000);
    }
    ctx->executor = (tg_executor){0};
    tg_pool_destroy(pool);
    free(indexed);
    digestive_free(&d);
}

/* The arc of quads chunk i leaves out in test_left_out_arcs_are_not_drawn:
 * none, one, all but one, some through side 0, some not. */
static tg_quad_arc test_arc(size_t i, size_t n)
{
    size_t counts[5] = {0, 1, n - 1, n / 2, n / 3};
    return (tg_quad_arc){(i * 37) % n, counts[i % 5]};
}

/* Draws the wall as bounded grids with test_arc left out, or, through the
 * indices, each strip's quads outside the arc as their own draws. */
static void draw_wall_less_arcs(tg_context *ctx, const tg_tube *t, int as_grids, tg_color background)
{
    tg_clear(ctx, background);
    ctx->stats = (tg_frame_stats){0, 0, 0};
    size_t n = (size_t)t->sides;
    tg_begin_batch(ctx);
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles) continue;
        tg_quad_arc arc = test_arc(i, n);
        if (as_grids) {
            assert_int_equal(tg_draw_grid_part_bounded(ctx, &t->mesh, c->first_vertex, t->sides, (size_t)c->segments + 1,
                                                       c->first_triangle, c->centre, c->radius, arc),
                             0);
            continue;
        }
        for (size_t r = 0; r < (size_t)c->segments; r++)
            for (size_t k = 0; k < n;) {  /* each run of quads outside the arc as one draw */
                size_t end = k;
                while (end < n && (end + n - arc.first) % n >= arc.count) end++;
                if (end > k)
                    assert_int_equal(tg_draw_mesh_part(ctx, &t->mesh, c->first_vertex, c->vertex_count,
                                                       c->first_triangle + 2 * (r * n + k), 2 * (end - k)),
                                     0);
                k = end + 1;
            }
    }
    tg_end_batch(ctx);
}

/* Quads left out of a grid (tg_draw_grid_part_bounded's left_out, whose
 * ring vertices only they use are not transformed) are neither drawn nor
 * counted: the same pixels and counts as drawing the other quads through
 * their indices, from outside and from inside, on one thread and on
 * three, filled and as outlines (drawn one triangle at a time). */
static void test_left_out_arcs_are_not_drawn(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 300, 300);
    tg_context *ctx = &d.ctx;
    const tg_tube *t = &d.tube;
    size_t pixels = (size_t)d.fb.width * d.fb.height;
    uint8_t *indexed = malloc(pixels * 4);
    assert_non_null(indexed);
    tg_pool *pool = tg_pool_create(3);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.lod = 0;
    for (int k = 0; k < 6; k++) {
        tg_view view = grid_test_view(k);
        ctx->executor = k % 2 ? tg_pool_executor(pool) : (tg_executor){0};
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);  /* the camera and lights */
        if (k == 2) ctx->polygon_mode = TG_LINE;
        draw_wall_less_arcs(ctx, t, 0, style.background);
        memcpy(indexed, d.fb.color, pixels * 4);
        tg_frame_stats before = ctx->stats;
        draw_wall_less_arcs(ctx, t, 1, style.background);
        ctx->polygon_mode = TG_FILL;
        assert_memory_equal(d.fb.color, indexed, pixels * 4);
        assert_int_equal(ctx->stats.submitted, before.submitted);
        assert_int_equal(ctx->stats.drawn, before.drawn);
        assert_int_equal(ctx->stats.fragments, before.fragments);
        tg_clear(ctx, style.background);
        tg_complete_clear(ctx);  /* read before anything is drawn */
        size_t shown = 0;  /* pixels the wall covers (outlines are not counted as drawn) */
        for (size_t i = 0; i < pixels; i++) shown += memcmp(d.fb.color + 4 * i, indexed + 4 * i, 4) != 0;
        assert_true(shown > 1000);
        assert_true(k == 2 || before.drawn > 1000);
    }
    ctx->executor = (tg_executor){0};
    tg_pool_destroy(pool);
    free(indexed);
    digestive_free(&d);
}

/* Frames drawn with the vertex stage's wide twin (where the processor has
 * it) and without are the same, bit for bit: full detail from outside,
 * spun and zoomed, and from inside (the grid tests' views). */
static void test_wide_vertex_stage_gives_the_same_frames(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 300, 300);
    tg_context *ctx = &d.ctx;
    size_t pixels = (size_t)d.fb.width * d.fb.height;
    uint8_t *wide = malloc(pixels * 4);
    assert_non_null(wide);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.lod = 0;
    const int available = ctx->wide_vertex;
    for (int k = 0; k < 8; k++) {
        tg_view view = grid_test_view(k);
        ctx->wide_vertex = available;
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        memcpy(wide, d.fb.color, pixels * 4);
        size_t drawn = ctx->stats.drawn;
        ctx->wide_vertex = 0;
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        assert_memory_equal(d.fb.color, wide, pixels * 4);
        assert_int_equal(ctx->stats.drawn, drawn);
        assert_true(drawn > 1000);
    }
    ctx->wide_vertex = available;
    free(wide);
    digestive_free(&d);
}

/* tg_clear is deferred (the first batch's raster stripes clear their own
 * rows) but never lost: frames drawn over a framebuffer of garbage are the
 * frames drawn over a cleared one, from outside and inside, on one thread
 * and on three, at a height that is not a whole number of stripes; and a
 * clear followed by an empty batch, or by a line drawn on its own, leaves
 * every other pixel cleared. */
static void test_a_deferred_clear_is_never_lost(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 300, 290);
    tg_context *ctx = &d.ctx;
    size_t pixels = (size_t)d.fb.width * d.fb.height;
    uint8_t *clean = malloc(pixels * 4);
    assert_non_null(clean);
    tg_pool *pool = tg_pool_create(3);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    for (int k = 0; k < 8; k++) {
        tg_view view = grid_test_view(k);
        style.lod = k % 3 != 0;
        ctx->executor = k % 2 ? tg_pool_executor(pool) : (tg_executor){0};
        tg_framebuffer_clear(&d.fb, (tg_color){0, 0, 0, 1});
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        memcpy(clean, d.fb.color, pixels * 4);
        memset(d.fb.color, 0x5a, pixels * 4);
        memset(d.fb.depth, 0, pixels * sizeof *d.fb.depth);  /* nearer than anything: would hide the whole frame */
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);
        assert_memory_equal(d.fb.color, clean, pixels * 4);
    }
    ctx->executor = (tg_executor){0};
    const tg_color bg = {0.2f, 0.4f, 0.6f, 1};
    const uint8_t want[4] = {tg_unit_to_byte(bg.r), tg_unit_to_byte(bg.g), tg_unit_to_byte(bg.b), 255};
    for (int line = 0; line < 2; line++) {
        memset(d.fb.color, 0x5a, pixels * 4);
        memset(d.fb.depth, 0, pixels * sizeof *d.fb.depth);
        ctx->modelview = ctx->projection = tg_mat4_identity();
        ctx->lighting.enabled = 0;
        tg_clear(ctx, bg);
        tg_begin_batch(ctx);
        tg_end_batch(ctx);
        const tg_vertex ends[2] = {{tg_v3(-1, 0.5f, 0), tg_v3(0, 0, 1), {1, 1, 1, 1}}, {tg_v3(1, 0.5f, 0), tg_v3(0, 0, 1), {1, 1, 1, 1}}};
        if (line) tg_draw_lines(ctx, ends, 2);
        size_t cleared = 0, deepest = 0;
        for (size_t i = 0; i < pixels; i++) {
            cleared += !memcmp(d.fb.color + 4 * i, want, 4);
            deepest += d.fb.depth[i] == TG_DEPTH_MAX;
        }
        assert_int_equal(cleared, line ? pixels - (size_t)d.fb.width : pixels);  /* a line across: one pixel a column */
        assert_int_equal(deepest, line ? pixels - (size_t)d.fb.width : pixels);
    }
    tg_pool_destroy(pool);
    free(clean);
    digestive_free(&d);
}

/* The big arrays' allocator decides where memory lies, never a pixel: a
 * tube, framebuffer and context scratch from a counting allocator, and
 * from the large-page one (3dgen/pages.h), give malloc's frames at full
 * detail and at the default level of detail, from outside and inside; and
 * every counted block goes back. */
static void test_allocators_change_no_pixel(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 300, 300);
    size_t bytes = (size_t)d.fb.width * d.fb.height * 4;
    tg_counted_memory m;
    const tg_allocator allocators[2] = {tg_counting_allocator(&m, -1), tg_large_page_allocator()};
    for (int a = 0; a < 2; a++) {
        tg_tube_options opt = tg_tube_defaults(&d.line);
        opt.allocator = allocators[a];
        tg_tube tube;
        tg_error err;
        assert_int_equal(tg_tube_build(&d.line, &opt, &tube, &err), 0);
        tg_scene scene = tg_scene_make(&d.line, &tube);
        tg_framebuffer fb;
        assert_int_equal(tg_framebuffer_init_with(&fb, d.fb.width, d.fb.height, allocators[a]), 0);
        tg_context ctx;
        tg_context_init(&ctx, &fb);  /* its scratch from the framebuffer's allocator */
        tg_style style = tg_style_for(TG_PRESET_DEFAULT);
        for (int lod = 0; lod < 2; lod++)
            for (int k = 0; k < 8; k++) {
                tg_view view = grid_test_view(k);
                style.lod = lod;
                assert_int_equal(tg_render_main(&d.ctx, &d.scene, &view, &style), 0);
                assert_int_equal(tg_render_main(&ctx, &scene, &view, &style), 0);
                assert_memory_equal(fb.color, d.fb.color, bytes);
                assert_int_equal(ctx.stats.drawn, d.ctx.stats.drawn);
            }
        if (a == 0) assert_true(m.live >= 8);  /* the tube's, the framebuffer's two, the scratch */
        tg_context_free(&ctx);
        tg_framebuffer_free(&fb);
        tg_tube_free(&tube);
        if (a == 0) assert_int_equal(m.live, 0);
    }
    digestive_free(&d);
}

/* tg_sphere_inside is sound: wherever it says a chunk's sphere is inside
 * the clip planes, every vertex of the chunk, through the vertex stage,
 * has outcode 0; from outside it says so of most chunks, and near the
 * frame's edges and from inside (the near plane cutting the tube) of
 * some but not all. */
static void test_sphere_inside_means_no_vertex_is_clipped(void **state)
{
    (void)state;
    digestive d;
    digestive_load(&d, 200, 200);
    tg_context *ctx = &d.ctx;
    const tg_tube *t = &d.tube;
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    for (int k = 0; k < 8; k++) {
        tg_view view = tg_view_start();
        if (k < 4) view.kind = (tg_view_kind)(TG_VIEW_FRONT + k);
        if (k == 1) view.zoom = 3;  /* the model overflows the frame */
        if (k == 2) view.rotate[1] = 50;  /* and the guard band too */
        if (k == 2) view.zoom = 60;
        if (k == 5) view.at = 600, view.turn[0] = 80;
        if (k == 6) view.at = 1800.5, view.look_back = 1;
        assert_int_equal(tg_render_main(ctx, &d.scene, &view, &style), 0);  /* the camera */
        tg_transform xf = tg_transform_for(ctx);
        tg_clip_planes planes;
        tg_clip_planes_for(ctx, &planes);
        size_t inside = 0, clipped = 0;
        for (size_t i = 0; i < t->chunk_count; i++) {
            const tg_chunk *c = &t->chunks[i];
            if (!tg_sphere_inside(ctx, c->centre, c->radius)) continue;
            inside++;
            for (size_t v = c->first_vertex; v < c->first_vertex + c->vertex_count; v++) {
                const float *p = t->mesh.positions + 3 * v;
                tg_clip_vertex clip;
                tg_vertex_position(&xf, tg_v3(p[0], p[1], p[2]), &clip);
                clipped += tg_outcode(&planes, &clip) != 0;
            }
        }
        assert_int_equal(clipped, 0);
        /* And the default guard band keeps the snap's clamp idle inside the
         * planes (tg_window_snapped_inside), but one wider than the snap
         * limit does not. */
        assert_true(tg_window_within_snap_limit(ctx));
        double band = ctx->guard_band;
        ctx->guard_band = 70000;
        assert_false(tg_window_within_snap_limit(ctx));
        ctx->guard_band = band;
        if (k == 0 || k == 3) assert_true(inside * 10 > t->chunk_count * 9);
        if (k == 2 || k >= 4) assert_true(inside > 0 && inside < t->chunk_count);
    }
    digestive_free(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_occluded_spheres_change_nothing),
        cmocka_unit_test(test_hidden_triangles_are_dropped_unchanged),
        cmocka_unit_test(test_inside_view_culls_hidden_chunks),
        cmocka_unit_test(test_level_of_detail_keeps_the_image),
        cmocka_unit_test(test_inner_wall_culled_only_from_outside),
        cmocka_unit_test(test_inner_wall_culling_keeps_the_image),
        cmocka_unit_test(test_grid_draws_match_indexed_draws),
        cmocka_unit_test(test_left_out_arcs_are_not_drawn),
        cmocka_unit_test(test_wide_vertex_stage_gives_the_same_frames),
        cmocka_unit_test(test_sphere_inside_means_no_vertex_is_clipped),
        cmocka_unit_test(test_allocators_change_no_pixel),
        cmocka_unit_test(test_a_deferred_clear_is_never_lost),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
