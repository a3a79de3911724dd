/* The level of detail on trees (src/scene/lod.c, lod_detail.c): the
 * sample neuron (data/neuron.swc) from inside its soma and from outside.
 * Measured: the junctions' pieces are sorted with the wall, so that the
 * soma's piece, around the eye, is drawn first and the occlusion test has
 * it to hide the rest behind (before, the pieces came after every wall
 * chunk and hid nothing); the tubes thin on screen are drawn with fewer
 * sides than a highlight needs, and the image stays within 1% of full
 * detail (pixels more than 2 levels off, the bench's measure). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support.h"

#include "3dgen/render.h"
#include "3dgen/scene.h"
#include "scene/lod.h"

#define SIZE 500

typedef struct neuron {
    tg_centreline line;
    tg_tube tube;
    tg_scene scene;
    tg_framebuffer fb;
    tg_context ctx;
} neuron;

static void neuron_load(neuron *n)
{
    n->line = tg_test_load_tree("data/neuron.swc");
    n->tube = tg_test_build(&n->line, tg_tube_defaults(&n->line));
    assert_true(n->tube.junctions > 0);
    n->scene = tg_scene_make(&n->line, &n->tube);
    assert_int_equal(tg_framebuffer_init(&n->fb, SIZE, SIZE), 0);
    tg_context_init(&n->ctx, &n->fb);
}

static void neuron_free(neuron *n)
{
    tg_context_free(&n->ctx);
    tg_framebuffer_free(&n->fb);
    tg_tube_free(&n->tube);
    tg_centreline_free(&n->line);
}

/* The start view's eye is inside the soma: its piece is the first chunk
 * drawn, the pieces are among the wall's chunks, the marks after them. */
static void test_the_soma_around_the_eye_is_drawn_first(void **state)
{
    (void)state;
    neuron n;
    neuron_load(&n);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    tg_view view = tg_view_start();
    assert_int_equal(tg_render_main(&n.ctx, &n.scene, &view, &style), 0);  /* leaves the view's matrices */
    chunk_order *order = malloc(n.tube.chunk_count * sizeof *order);
    assert_non_null(order);
    size_t walls, count = tg_chunks_in_order(&n.ctx, &n.tube, 0, order, &walls);
    assert_true(walls > 1 && count >= walls);
    const tg_chunk *first = &n.tube.chunks[order[0].index];
    assert_true(first->junction != 0);
    assert_true(order[0].distance < 0);  /* the eye inside its sphere */
    size_t pieces = 0;
    for (size_t k = 0; k < count; k++) {
        const tg_chunk *c = &n.tube.chunks[order[k].index];
        assert_int_equal(tg_chunk_is_marks(&n.tube, c), k >= walls);
        if (k > 0 && k < walls) assert_true(order[k - 1].distance <= order[k].distance);
        pieces += c->junction != 0;
    }
    assert_true(pieces > 1);
    free(order);
    neuron_free(&n);
}

/* From outside, the neuron's finest dendrites are under 2 pixels across:
 * their wall chunks are drawn with fewer than 40 sides (the floor for
 * tubes wide enough to show a highlight), and the four external views
 * stay within 1% of full detail (0.13 to 0.22% measured). */
static void test_thin_tubes_take_fewer_sides(void **state)
{
    (void)state;
    neuron n;
    neuron_load(&n);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    size_t pixels = (size_t)SIZE * SIZE;
    uint8_t *lod = malloc(4 * pixels);
    lod_detail *details = malloc(n.tube.chunk_count * sizeof *details);
    assert_true(lod && details);
    for (int k = 0; k < 4; k++) {
        tg_view view = tg_view_start();
        view.kind = (tg_view_kind)(TG_VIEW_FRONT + k);
        style.lod = 1;
        assert_int_equal(tg_render_main(&n.ctx, &n.scene, &view, &style), 0);
        memcpy(lod, n.fb.color, 4 * pixels);
        tg_lod_details(&n.ctx, &n.tube, 1, 0, details);
        size_t thin = 0, walls = 0;
        for (size_t i = 0; i < n.tube.chunk_count; i++) {
            if (!n.tube.chunks[i].lod_ok) continue;
            walls++;
            thin += n.tube.sides / details[i].side_step < 40;
        }
        style.lod = 0;
        assert_int_equal(tg_render_main(&n.ctx, &n.scene, &view, &style), 0);
        double off = 100.0 * (double)tg_pixels_off(lod, n.fb.color, pixels) / (double)pixels;
        print_message("view %d: %zu of %zu wall chunks under 40 sides, %.3f%% of pixels off\n", k, thin, walls, off);
        assert_true(thin * 5 > walls);  /* the finest dendrites: over a fifth of the chunks */
        assert_true(off < 1.0);
    }
    free(details);
    free(lod);
    neuron_free(&n);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_soma_around_the_eye_is_drawn_first),
        cmocka_unit_test(test_thin_tubes_take_fewer_sides),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
