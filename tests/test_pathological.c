/* Pathological but valid input: a path going back and forth between two
 * points, every segment on the same spot. Each segment seen from inside
 * covers the whole image, so drawing them all cost fragments in proportion
 * to rows x pixels (47.6 s for 100k rows at 3 sides). A chunk that repeats
 * an earlier one exactly is left out (tg_chunk.repeats), which changes no
 * pixel: the work is bounded by the distinct chunks, the rows and the
 * pixels. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/scene.h"

/* rows rows alternately at (0,0,0) and (0,0,1), radius 0.5. */
static char *back_and_forth(long rows, size_t *size)
{
    static const char pair[] = "0 0 0 0.5\n0 0 1 0.5\n";
    size_t n = sizeof pair - 1;
    char *text = malloc((size_t)(rows / 2) * n + 1);
    assert_non_null(text);
    for (long i = 0; i < rows / 2; i++) memcpy(text + (size_t)i * n, pair, n);
    *size = (size_t)(rows / 2) * n;
    return text;
}

static void build(long rows, int marks, tg_centreline *line, tg_tube *tube)
{
    size_t size;
    char *text = back_and_forth(rows, &size);
    tg_error err;
    assert_int_equal(tg_centreline_parse(text, size, "zigzag", line, &err), 0);
    free(text);
    tg_tube_options o = tg_tube_defaults(line);
    o.sides = 3;
    o.marks = marks;
    assert_int_equal(tg_tube_build(line, &o, tube, &err), 0);
}

/* One frame from the start (inside) or from the right (outside); its
 * stats in *stats and the pixels' hash in hash. */
static void render(const tg_centreline *line, const tg_tube *tube, int outside, int lod, tg_frame_stats *stats, char hash[65])
{
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 200, 200), 0);
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    tg_scene scene = tg_scene_make(line, tube);
    tg_view view = tg_view_start();
    if (outside) {  /* from the side, a little above */
        view.kind = TG_VIEW_CUSTOM;
        view.eye = tg_v3(2.5f, 0.8f, 0.5f), view.aim = tg_v3(0, 0, 0.5f), view.up = tg_v3(0, 1, 0);
    }
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.lod = lod;
    assert_int_equal(tg_render_main(&ctx, &scene, &view, &style), 0);
    *stats = ctx.stats;
    tg_hash_pixels(fb.color, fb.width, fb.height, hash);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
}

/* The chunks left out change no pixel, inside and out, with and without
 * the level of detail: the same frame as with every chunk drawn. */
static void test_repeated_chunks_change_no_pixel(void **state)
{
    (void)state;
    for (int view = 0; view < 2; view++)
        for (int lod = 0; lod < 2; lod++) {
            tg_centreline line;
            tg_tube tube;
            build(400, 1, &line, &tube);
            size_t repeats = 0;
            for (size_t i = 0; i < tube.chunk_count; i++) repeats += (size_t)tube.chunks[i].repeats;
            assert_true(repeats > tube.chunk_count * 8 / 10);
            tg_frame_stats fewer, all;
            char a[65], b[65];
            render(&line, &tube, view, lod, &fewer, a);
            for (size_t i = 0; i < tube.chunk_count; i++) tube.chunks[i].repeats = 0;
            render(&line, &tube, view, lod, &all, b);
            print_message("%s, lod %s: %zu fragments, %zu with every chunk\n", view ? "outside" : "inside", lod ? "on" : "off",
                          fewer.fragments, all.fragments);
            assert_string_equal(a, b);
            assert_true(fewer.fragments < all.fragments);
            tg_tube_free(&tube);
            tg_centreline_free(&line);
        }
}

/* Ordinary models have no repeated chunk: nothing of theirs is left out. */
static void test_ordinary_models_repeat_nothing(void **state)
{
    (void)state;
    const char *models[] = {"data/model2.txt", "data/model3.txt", "data/digestive.txt", "data/digestive-3d.txt"};
    for (int m = 0; m < 4; m++) {
        tg_centreline line;
        tg_error err;
        assert_int_equal(tg_centreline_load(models[m], &line, &err), 0);
        tg_tube_options o = tg_tube_defaults(&line);
        tg_tube tube;
        assert_int_equal(tg_tube_build(&line, &o, &tube, &err), 0);
        for (size_t i = 0; i < tube.chunk_count; i++) assert_int_equal(tube.chunks[i].repeats, 0);
        tg_tube_free(&tube);
        tg_centreline_free(&line);
    }
}

/* 100k rows at 3 sides: the triangles drawn and the fragments stay within
 * a bound of rows x sides plus the pixels, inside and out. */
static void test_work_bounded_by_rows_and_pixels(void **state)
{
    (void)state;
    const long rows = 100000;
    const double pixels = 200.0 * 200.0;
    tg_centreline line;
    tg_tube tube;
    build(rows, 1, &line, &tube);
    for (int view = 0; view < 2; view++) {
        tg_frame_stats stats;
        char hash[65];
        render(&line, &tube, view, 1, &stats, hash);
        print_message("%s: %zu submitted, %zu drawn, %zu fragments\n", view ? "outside" : "inside", stats.submitted, stats.drawn,
                      stats.fragments);
        assert_true(stats.fragments > 0);
        assert_true((double)stats.submitted <= 4.0 * rows * 3);
        assert_true((double)stats.drawn <= 4.0 * rows * 3);
        assert_true((double)stats.fragments <= 4.0 * rows * 3 + 64 * pixels);
    }
    tg_tube_free(&tube);
    tg_centreline_free(&line);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_repeated_chunks_change_no_pixel),
        cmocka_unit_test(test_ordinary_models_repeat_nothing),
        cmocka_unit_test(test_work_bounded_by_rows_and_pixels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
