/* Caps seen (tg_tube_options.caps): from outside a capped tube no back
 * face shows, at full detail and with the level of detail (whose coarser
 * rings the caps follow, src/scene/lod_caps.c), and the wall's inner face
 * is culled looking into a capped end (src/scene/inner_wall.c) with the
 * same image. The mesh itself: test_caps.c. */
#include "support.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/scene.h"
#include "scene/lod.h"

typedef struct capped {
    tg_centreline line;
    tg_tube tube;
    tg_scene scene;
    tg_framebuffer fb;
    tg_context ctx;
} capped;

static void capped_load(capped *m, const char *path, tg_caps caps, int marks, int size)
{
    tg_error err;
    if (tg_centreline_load(path, &m->line, &err) != 0) fail_msg("%s", err.message);
    tg_tube_options o = tg_tube_defaults(&m->line);
    o.caps = caps, o.marks = marks;
    if (tg_tube_build(&m->line, &o, &m->tube, &err) != 0) fail_msg("%s", err.message);
    m->scene = tg_scene_make(&m->line, &m->tube);
    assert_int_equal(tg_framebuffer_init(&m->fb, size, size), 0);
    tg_context_init(&m->ctx, &m->fb);
}

static void capped_free(capped *m)
{
    tg_context_free(&m->ctx);
    tg_framebuffer_free(&m->fb);
    tg_tube_free(&m->tube);
    tg_centreline_free(&m->line);
}

/* The culling that drops the faces turned from the eye: the back faces
 * when the wall winds counter-clockwise seen from outside (its chunks'
 * outward), the front faces otherwise. */
static tg_cull_mode inner_faces(const tg_tube *t)
{
    int way = 0;
    for (size_t i = 0; i < t->chunk_count; i++)
        if (t->chunks[i].first_triangle < t->wall_triangles && t->chunks[i].outward) {
            if (way) assert_int_equal(t->chunks[i].outward, way);
            way = t->chunks[i].outward;
        }
    assert_int_not_equal(way, 0);
    return way > 0 ? TG_CULL_BACK : TG_CULL_FRONT;
}

/* A view from `distance` radii beyond an end of path p (its first row,
 * or its last), looking into that end, a little from the side. */
static tg_view into_end(const tg_centreline *c, size_t p, int last, double distance)
{
    const tg_path *path = &c->paths[p];
    const tg_row *end = &c->rows[last ? path->first + path->count - 1 : path->first], *inner = last ? end - 1 : end + 1;
    double d[3] = {end->x - inner->x, end->y - inner->y, end->z - inner->z};
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), r = end->major;
    tg_view v = tg_view_start();
    v.kind = TG_VIEW_CUSTOM;
    v.eye = tg_v3((float)(end->x + distance * r * (d[0] / len + 0.3)), (float)(end->y + distance * r * (d[1] / len + 0.2)),
                  (float)(end->z + distance * r * d[2] / len));
    v.aim = tg_v3((float)end->x, (float)end->y, (float)end->z);
    v.up = fabs(d[1] / len) < 0.9 ? tg_v3(0, 1, 0) : tg_v3(1, 0, 0);
    return v;
}

/* Pixels of the view that change when the faces turned from the eye are
 * culled: where one shows, the image loses it. */
static size_t back_face_pixels(capped *m, const tg_view *view, const tg_style *style)
{
    size_t n = (size_t)m->fb.width * m->fb.height * 4, changed = 0;
    uint8_t *all = malloc(n);
    assert_non_null(all);
    m->ctx.cull = TG_CULL_NONE;
    assert_int_equal(tg_render_main(&m->ctx, &m->scene, view, style), 0);
    memcpy(all, m->fb.color, n);
    m->ctx.cull = inner_faces(&m->tube);
    assert_int_equal(tg_render_main(&m->ctx, &m->scene, view, style), 0);
    m->ctx.cull = TG_CULL_NONE;
    for (size_t i = 0; i < n; i += 4) changed += memcmp(all + i, m->fb.color + i, 4) != 0;
    free(all);
    return changed;
}

/* The frame mesh the level of detail draws with these details: every
 * chunk in order into f (the copies made at once, outside a batch), as
 * lod.c's pass does; how many caps were drawn with a side step over 1. */
static size_t lod_frame(tg_context *ctx, const tg_tube *t, const lod_detail *details, frame_mesh *f)
{
    size_t n = t->chunk_count, coarse_caps = 0;
    chunk_order *order = malloc(n * sizeof *order);
    chunk_copy *copies = malloc(n * sizeof *copies);
    assert_non_null(order);
    assert_non_null(copies);
    for (size_t i = 0; i < n; i++) order[i] = (chunk_order){0, i};
    assert_int_equal(tg_frame_mesh_init(f, ctx, t, details, order, n), 0);
    copy_list l = {.t = t, .details = details, .f = f, .copies = copies, .count = 0, .eye = {0, 0, 0}, .reference = 0};
    for (size_t i = 0; i < n; i++) {
        const tg_chunk *c = &t->chunks[i];
        assert_true(c->lod_ok || c->cap);  /* no marks */
        if (c->cap) coarse_caps += details[c->cap_wall].side_step > 1;
        assert_int_equal(c->cap ? tg_draw_cap_coarse(ctx, t, c, details, f) : tg_draw_chunk_coarse(ctx, i, 0, &l), 0);
    }
    free(order);
    free(copies);
    return coarse_caps;
}

static void expect_closed_frame(const frame_mesh *f, const char *what)
{
    char why[200] = "";
    if (!tg_closed_manifold(f->positions, f->vertices, f->indices, f->triangles, why, sizeof why)) fail_msg("%s: %s", what, why);
}

/* With the level of detail a chunk's rings lose sides (every 2nd, 4th,
 * 8th vertex of 360) and rings, and a capped end ring with them: the caps
 * follow their end ring's side step, so the mesh a frame draws is still
 * closed, whatever the steps of the chunks beside each other: as the
 * external views choose them, and with every chunk given steps of its own.
 * A cap drawn whole beside a coarser ring would leave slivers open
 * between the ring's chords and the cap's rim (under a pixel wide where
 * the level of detail chooses, so a test of pixels would rarely see
 * them). */
static void test_level_of_detail_keeps_caps_closed(void **state)
{
    (void)state;
    static const int side_steps[] = {1, 2, 4, 8}, ring_steps[] = {1, 2, 4};
    for (int shape = TG_CAPS_FLAT; shape <= TG_CAPS_ROUND; shape++) {
        capped m;
        capped_load(&m, "data/network.txt", (tg_caps)shape, 0, 300);
        tg_style style = tg_style_for(TG_PRESET_DEFAULT);
        lod_detail *details = malloc(m.tube.chunk_count * sizeof *details);
        assert_non_null(details);
        size_t coarse = 0;
        for (int k = 0; k < 5; k++) {
            tg_view view = tg_view_start();
            view.kind = (tg_view_kind)(TG_VIEW_FRONT + k % 4);
            assert_int_equal(tg_render_main(&m.ctx, &m.scene, &view, &style), 0);  /* the camera */
            tg_lod_details(&m.ctx, &m.tube, 1, 0, details);
            if (k == 4)
                for (size_t i = 0; i < m.tube.chunk_count; i++)
                    details[i] = (lod_detail){side_steps[(i * 7) % 4], ring_steps[i % 3]};
            frame_mesh f;
            coarse += lod_frame(&m.ctx, &m.tube, details, &f);
            expect_closed_frame(&f, k == 4 ? "steps of their own" : "an external view");
        }
        assert_true(coarse >= 8);
        free(details);
        capped_free(&m);
    }
}

/* Whether p is more than two radii from every segment of the centreline:
 * outside every tube and cap. */
static int outside_every_tube(const tg_centreline *c, tg_vec3 p)
{
    for (size_t k = 0; k < c->path_count; k++)
        for (size_t i = c->paths[k].first; i + 1 < c->paths[k].first + c->paths[k].count; i++) {
            const tg_row *a = &c->rows[i], *b = a + 1;
            double ab[3] = {b->x - a->x, b->y - a->y, b->z - a->z}, ap[3] = {p.x - a->x, p.y - a->y, p.z - a->z};
            double along = (ab[0] * ap[0] + ab[1] * ap[1] + ab[2] * ap[2]) / (ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
            along = along < 0 ? 0 : along > 1 ? 1 : along;
            double d2 = 0, r = a->major > b->major ? a->major : b->major;
            for (int j = 0; j < 3; j++) d2 += (ap[j] - along * ab[j]) * (ap[j] - along * ab[j]);
            if (d2 <= 4 * r * r) return 0;
        }
    return 1;
}

/* From outside the capped network no face turned from the eye shows: the
 * external views and views into every end from near and far (the level of
 * detail choosing fewer sides there), at most the pixel or two where a
 * line of sight grazes a silhouette (test_culling.c) and none in these.
 * Without caps, the views into the ends show the inside. */
static void test_no_back_face_shows_from_outside(void **state)
{
    (void)state;
    static const double distances[] = {6, 30, 120};
    for (int shape = TG_CAPS_OFF; shape <= TG_CAPS_ROUND; shape++) {
        capped m;
        capped_load(&m, "data/network.txt", (tg_caps)shape, 1, 300);
        tg_style style = tg_style_for(TG_PRESET_DEFAULT);
        size_t views = 0, open_views = 0;
        for (int k = 0; k < 4; k++) {
            tg_view view = tg_view_start();
            view.kind = (tg_view_kind)(TG_VIEW_FRONT + k);
            size_t changed = back_face_pixels(&m, &view, &style);
            if (shape != TG_CAPS_OFF) assert_true(changed == 0), views++;
        }
        for (size_t p = 0; p < m.line.path_count; p++)
            for (int last = 0; last < 2; last++)
                for (int d = 0; d < 3; d++) {
                    tg_view view = into_end(&m.line, p, last, distances[d]);
                    if (!outside_every_tube(&m.line, view.eye)) continue;
                    size_t changed = back_face_pixels(&m, &view, &style);
                    if (shape == TG_CAPS_OFF) open_views += changed > 100;
                    else assert_true(changed == 0), views++;
                }
        if (shape == TG_CAPS_OFF) assert_true(open_views >= 8);
        else assert_true(views >= 20);
        capped_free(&m);
    }
}

/* Looking into a capped end from outside, the wall's inner face is culled
 * (the cap closes the way in, src/scene/inner_wall.c), where looking into
 * an open end it is not, and the image is the one drawn with every face. */
static void test_inner_face_culled_looking_into_caps(void **state)
{
    (void)state;
    for (int shape = TG_CAPS_OFF; shape <= TG_CAPS_ROUND; shape++) {
        capped m;
        capped_load(&m, "data/network.txt", (tg_caps)shape, 1, 300);
        tg_style style = tg_style_for(TG_PRESET_DEFAULT);
        size_t n = (size_t)m.fb.width * m.fb.height * 4, culled_views = 0;
        uint8_t *culled = malloc(n);
        assert_non_null(culled);
        for (int last = 0; last < 2; last++)
            for (int lod = 0; lod < 2; lod++) {
                tg_view view = into_end(&m.line, 0, last, 30);  /* the main line's ends */
                assert_true(outside_every_tube(&m.line, view.eye));
                style.lod = lod, style.inner_cull = 1;
                assert_int_equal(tg_render_main(&m.ctx, &m.scene, &view, &style), 0);
                int way;
                tg_cull_mode mode = tg_inner_wall_cull(&m.ctx, &m.tube, &way);
                size_t drawn = m.ctx.stats.drawn, changed = 0;
                memcpy(culled, m.fb.color, n);
                style.inner_cull = 0;
                assert_int_equal(tg_render_main(&m.ctx, &m.scene, &view, &style), 0);
                for (size_t i = 0; i < n; i += 4) changed += memcmp(culled + i, m.fb.color + i, 4) != 0;
                assert_true(changed <= 2);
                if (shape == TG_CAPS_OFF) {
                    assert_int_equal(mode, TG_CULL_NONE);
                    continue;
                }
                assert_int_not_equal(mode, TG_CULL_NONE);
                assert_true(drawn * 10 < m.ctx.stats.drawn * 7);
                culled_views++;
            }
        assert_int_equal(culled_views, shape == TG_CAPS_OFF ? 0 : 4);
        free(culled);
        capped_free(&m);
    }
}
int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_level_of_detail_keeps_caps_closed),
        cmocka_unit_test(test_no_back_face_shows_from_outside),
        cmocka_unit_test(test_inner_face_culled_looking_into_caps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
