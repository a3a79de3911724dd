/* The viewer's input and menu logic as a state machine, without a display. */
#include "support.h"

#include <math.h>
#include <string.h>

#include "viewer/viewer.h"

typedef struct {
    tg_centreline line;
    tg_tube tube;
    tg_scene scene;
    tg_viewer v;
} fixture;

static int setup(void **state)
{
    static fixture f;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/model2.txt", &f.line, &err), 0);
    tg_tube_options o = tg_tube_defaults(&f.line);
    o.sides = 24;
    assert_int_equal(tg_tube_build(&f.line, &o, &f.tube, &err), 0);
    f.scene = tg_scene_make(&f.line, &f.tube);
    tg_viewer_init(&f.v, &f.scene, tg_style_for(TG_PRESET_DEFAULT), 500, 500);
    *state = &f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    tg_tube_free(&f->tube);
    tg_centreline_free(&f->line);
    return 0;
}

static int fresh(void **state)
{
    fixture *f = *state;
    tg_viewer_init(&f->v, &f->scene, tg_style_for(TG_PRESET_DEFAULT), 500, 500);
    return 0;
}

static void assert_vec(tg_vec3 a, tg_vec3 b)
{
    if (fabsf(a.x - b.x) > 1e-6f || fabsf(a.y - b.y) > 1e-6f || fabsf(a.z - b.z) > 1e-6f)
        fail_msg("(%g %g %g) != (%g %g %g)", a.x, a.y, a.z, b.x, b.y, b.z);
}

static tg_vec3 row(const fixture *f, int k) /* 1-based, as the thesis counts */
{
    const tg_row *r = &f->line.rows[k - 1];
    return tg_v3((float)r->x, (float)r->y, (float)r->z);
}

static void test_three_up_presses_put_the_eye_at_row_4(void **state)
{
    fixture *f = *state;
    for (int i = 0; i < 3; i++) tg_viewer_key(&f->v, TG_KEY_UP);
    tg_camera c = tg_view_camera(&f->scene, &f->v.view);
    assert_vec(c.eye, row(f, 4));
    assert_vec(c.aim, row(f, 5));
    assert_vec(c.up, tg_v3(0, 1, 1));
    tg_viewer_key(&f->v, TG_KEY_DOWN);
    assert_vec(tg_view_camera(&f->scene, &f->v.view).eye, row(f, 3));
    /* Movement stops at the ends of the data. */
    for (int i = 0; i < 40; i++) tg_viewer_key(&f->v, TG_KEY_UP);
    c = tg_view_camera(&f->scene, &f->v.view);
    assert_vec(c.eye, row(f, 27));
    assert_vec(c.aim, row(f, 28));
    for (int i = 0; i < 40; i++) tg_viewer_key(&f->v, TG_KEY_DOWN);
    assert_vec(tg_view_camera(&f->scene, &f->v.view).eye, row(f, 1));
}

static void test_back_swaps_eye_and_aim_and_up_follows_it(void **state)
{
    fixture *f = *state;
    tg_viewer_key(&f->v, TG_KEY_UP);
    tg_camera before = tg_view_camera(&f->scene, &f->v.view);
    tg_viewer_do(&f->v, TG_ACT_DIRECTION_BACK);
    tg_camera after = tg_view_camera(&f->scene, &f->v.view);
    assert_vec(after.eye, before.aim);
    assert_vec(after.aim, before.eye);
    assert_string_equal(f->v.message, "View direction is back");
    tg_viewer_do(&f->v, TG_ACT_DIRECTION_BACK);
    assert_string_equal(f->v.message, "View direction is already back");
    /* Up now moves the way the camera looks: towards row 1. */
    tg_viewer_key(&f->v, TG_KEY_UP);
    after = tg_view_camera(&f->scene, &f->v.view);
    assert_vec(after.eye, row(f, 2));
    assert_vec(after.aim, row(f, 1));
    tg_viewer_key(&f->v, 'b');
    assert_int_equal(f->v.view.look_back, 0);
}

static void test_menu_items_do_what_the_thesis_says(void **state)
{
    fixture *f = *state;
    tg_viewer_do(&f->v, TG_ACT_END);
    tg_camera c = tg_view_camera(&f->scene, &f->v.view);
    assert_vec(c.eye, row(f, 27));  /* the second-to-last row, aiming at the last */
    assert_vec(c.aim, row(f, 28));
    tg_viewer_do(&f->v, TG_ACT_START);
    assert_vec(tg_view_camera(&f->scene, &f->v.view).eye, row(f, 1));
    /* External views: aim at the middle of the centres' box, up (0,1,0). */
    tg_bounds b = tg_centreline_bounds(&f->line);
    tg_vec3 mid = tg_v3((b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2, (b.min.z + b.max.z) / 2);
    float back_off = (b.max.y - b.min.y) / 2 + 2, side = 1.5f * fabsf(mid.y - b.max.y);
    struct { tg_action a; tg_vec3 eye; } ext[] = {
        {TG_ACT_EXTERNAL_FRONT, tg_v3(mid.x, mid.y, b.min.z - back_off)},
        {TG_ACT_EXTERNAL_BACK, tg_v3(mid.x, mid.y, b.max.z + back_off)},
        {TG_ACT_EXTERNAL_LEFT, tg_v3(mid.x + side, mid.y, mid.z)},
        {TG_ACT_EXTERNAL_RIGHT, tg_v3(mid.x - side, mid.y, mid.z)},
    };
    for (int i = 0; i < 4; i++) {
        tg_viewer_do(&f->v, ext[i].a);
        c = tg_view_camera(&f->scene, &f->v.view);
        assert_vec(c.eye, ext[i].eye);
        assert_vec(c.aim, mid);
        assert_vec(c.up, tg_v3(0, 1, 0));
    }
    tg_viewer_do(&f->v, TG_ACT_DIRECTION_FRONT);  /* back inside, where it was */
    assert_int_equal(f->v.view.kind, TG_VIEW_INTERNAL);
    tg_viewer_do(&f->v, TG_ACT_EXIT);
    assert_true(f->v.quit);
}

static void render_into(const fixture *f, const tg_viewer *v, tg_framebuffer *fb)
{
    tg_context ctx;
    tg_context_init(&ctx, fb);
    assert_int_equal(tg_render_main(&ctx, &f->scene, &v->view, &v->style), 0);
    tg_context_free(&ctx);
}

static void test_zoom_in_then_out_restores_the_view(void **state)
{
    fixture *f = *state;
    tg_framebuffer a, b;
    assert_int_equal(tg_framebuffer_init(&a, 64, 64), 0);
    assert_int_equal(tg_framebuffer_init(&b, 64, 64), 0);
    tg_viewer_do(&f->v, TG_ACT_EXTERNAL_RIGHT);
    render_into(f, &f->v, &a);
    tg_viewer_do(&f->v, TG_ACT_ZOOM_IN);
    assert_true(f->v.view.zoom == 2.0);
    render_into(f, &f->v, &b);
    assert_memory_not_equal(a.color, b.color, 64 * 64 * 4);
    tg_viewer_do(&f->v, TG_ACT_ZOOM_OUT);
    assert_true(f->v.view.zoom == 1.0);
    render_into(f, &f->v, &b);
    assert_memory_equal(a.color, b.color, 64 * 64 * 4);
    tg_viewer_wheel(&f->v, 3);
    tg_viewer_wheel(&f->v, -3);
    assert_true(fabs(f->v.view.zoom - 1.0) < 1e-12);
    tg_framebuffer_free(&a);
    tg_framebuffer_free(&b);
}

static void test_resize_keeps_the_aspect(void **state)
{
    fixture *f = *state;
    tg_viewer_resize(&f->v, 800, 400);
    assert_true(f->v.dirty);
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 800, 400), 0);
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    assert_int_equal(tg_render_main(&ctx, &f->scene, &f->v.view, &f->v.style), 0);
    /* x scale / y scale of the projection is height / width: square pixels. */
    assert_true(fabsf(ctx.projection.m[0] / ctx.projection.m[5] - 0.5f) < 1e-6f);
    assert_int_equal(ctx.viewport.width, 800);
    assert_int_equal(ctx.viewport.height, 400);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
}

static void test_popup_menu_by_mouse_and_keys(void **state)
{
    fixture *f = *state;
    tg_viewer_mouse_down(&f->v, 3, 50, 60);
    assert_int_equal(f->v.menu.open, 1);
    assert_int_equal(f->v.menu.level[0].x, 50);  /* where clicked */
    assert_int_equal(f->v.menu.level[0].y, 60);
    /* Hover "View": its submenu opens beside it; then Internal, View Direction. */
    tg_viewer_mouse_move(&f->v, 60, 60 + 3);
    assert_int_equal(f->v.menu.open, 2);
    assert_int_equal(f->v.menu.level[1].x, 50 + TG_MENU_WIDTH);
    tg_viewer_mouse_move(&f->v, 50 + TG_MENU_WIDTH + 5, 60 + 3);
    assert_int_equal(f->v.menu.open, 3);
    tg_viewer_mouse_move(&f->v, 50 + 2 * TG_MENU_WIDTH + 5, 60 + 3);
    assert_int_equal(f->v.menu.open, 4);
    /* Click "Back" (the second item of View Direction). */
    tg_viewer_mouse_down(&f->v, 1, 50 + 3 * TG_MENU_WIDTH + 5, 60 + TG_MENU_ITEM_HEIGHT + 3);
    assert_int_equal(f->v.menu.open, 0);
    assert_int_equal(f->v.view.look_back, 1);
    /* Keys: Down to Zoom, Right opens it, Enter on Zoom IN. */
    tg_viewer_mouse_down(&f->v, 3, 200, 200);
    tg_viewer_key(&f->v, TG_KEY_DOWN);  /* View */
    tg_viewer_key(&f->v, TG_KEY_DOWN);  /* Zoom */
    tg_viewer_key(&f->v, TG_KEY_RIGHT);
    assert_int_equal(f->v.menu.open, 2);
    tg_viewer_key(&f->v, TG_KEY_RETURN);
    assert_int_equal(f->v.menu.open, 0);
    assert_true(f->v.view.zoom == 2.0);
    /* Esc or a click elsewhere closes it, without doing anything else. */
    tg_viewer_mouse_down(&f->v, 3, 200, 200);
    tg_viewer_key(&f->v, TG_KEY_ESCAPE);
    assert_int_equal(f->v.menu.open, 0);
    assert_false(f->v.quit);
    tg_viewer_mouse_down(&f->v, 3, 200, 200);
    tg_viewer_mouse_down(&f->v, 1, 10, 10);
    assert_int_equal(f->v.menu.open, 0);
    /* Near the window edge the menu is moved to fit. */
    tg_viewer_mouse_down(&f->v, 3, 490, 495);
    assert_true(f->v.menu.level[0].x + TG_MENU_WIDTH <= 500);
    assert_true(f->v.menu.level[0].y + 3 * TG_MENU_ITEM_HEIGHT <= 500);
    tg_viewer_key(&f->v, TG_KEY_ESCAPE);
    tg_viewer_key(&f->v, TG_KEY_ESCAPE);  /* with the menu closed, Esc exits */
    assert_true(f->v.quit);
}

static void test_spin_fly_and_other_keys(void **state)
{
    fixture *f = *state;
    tg_viewer_key(&f->v, 'x');
    tg_viewer_key(&f->v, TG_KEY_RIGHT);  /* 5 -> 10 degrees per tick */
    assert_int_equal(f->v.spin_speed, 10);
    assert_true(tg_viewer_animating(&f->v));
    tg_viewer_tick(&f->v, 1.0 / 30.0);
    assert_true(f->v.view.rotate[0] == 10.0);
    tg_viewer_tick(&f->v, 1.0 / 30.0);
    assert_true(f->v.view.rotate[0] == 20.0 && f->v.view.rotate[1] == 0.0);
    tg_viewer_key(&f->v, 'x');
    assert_false(tg_viewer_animating(&f->v));
    /* Space flies, smoothly between rows, and stops at the end. */
    tg_viewer_key(&f->v, ' ');
    tg_viewer_tick(&f->v, 0.25);
    assert_true(fabs(f->v.view.at - 1.0) < 1e-12);  /* 4 rows a second */
    tg_viewer_tick(&f->v, 0.1);
    assert_true(f->v.view.at > 1.0 && f->v.view.at < 2.0);
    tg_viewer_tick(&f->v, 100);
    assert_true(f->v.view.at == 26.0);
    assert_false(f->v.flying);
    tg_viewer_key(&f->v, TG_KEY_HOME);
    assert_true(f->v.view.at == 0.0);
    tg_viewer_key(&f->v, '3');
    assert_int_equal(f->v.view.kind, TG_VIEW_LEFT);
    tg_viewer_key(&f->v, TG_KEY_UP);  /* outside, Up does not move */
    assert_string_equal(f->v.message, "Up and Down move the camera inside: press I");
    tg_viewer_key(&f->v, 'i');
    assert_int_equal(f->v.view.kind, TG_VIEW_INTERNAL);
    tg_viewer_key(&f->v, 'l');
    assert_false(f->v.show_layout);
    tg_viewer_key(&f->v, 'h');
    assert_true(f->v.show_help);
    tg_viewer_key(&f->v, TG_KEY_ESCAPE);  /* closes the help first */
    assert_false(f->v.show_help);
    assert_false(f->v.quit);
    tg_viewer_key(&f->v, 'p');
    assert_true(f->v.save_requested);
    /* T: slow motion grows its triangle budget every tick, at a set speed. */
    tg_viewer_key(&f->v, 't');
    assert_true(f->v.slow_motion && tg_viewer_animating(&f->v));
    tg_viewer_key(&f->v, '.');
    tg_viewer_tick(&f->v, 1.0 / 30.0);
    tg_viewer_tick(&f->v, 1.0 / 30.0);
    assert_int_equal(f->v.slow_budget, 32);
    tg_viewer_key(&f->v, 't');
    assert_false(f->v.slow_motion);
    /* R: the reference pipeline and back; the frame is drawn again. */
    assert_int_equal(f->v.style.pipeline, TG_PIPELINE_FAST);
    f->v.dirty = 0;
    tg_viewer_key(&f->v, 'r');
    assert_int_equal(f->v.style.pipeline, TG_PIPELINE_REFERENCE);
    assert_true(f->v.dirty);
    assert_string_equal(f->v.message, "Reference pipeline: one triangle at a time through the stage files");
    tg_viewer_key(&f->v, 'r');
    assert_int_equal(f->v.style.pipeline, TG_PIPELINE_FAST);
    assert_string_equal(f->v.message, "Fast pipeline: batches, vertex cache, occlusion, wide lanes");
}

/* Issue 21: 64 presses of '.' doubled the step past size_t to 0 triangles a
 * tick, and ',' could not bring it back. It stops at TG_SLOW_STEP_MAX. */
static void test_slow_motion_speed_is_clamped(void **state)
{
    fixture *f = *state;
    tg_viewer_key(&f->v, 't');
    for (int i = 0; i < 64; i++) tg_viewer_key(&f->v, '.');
    assert_int_equal(f->v.slow_step, TG_SLOW_STEP_MAX);
    assert_string_equal(f->v.message, "Slow motion: 1048576 triangles per tick (the most)");
    size_t before = f->v.slow_budget;
    tg_viewer_tick(&f->v, 1.0 / 30.0);
    assert_int_equal(f->v.slow_budget - before, TG_SLOW_STEP_MAX);  /* the frame still grows */
    tg_viewer_key(&f->v, ',');
    assert_int_equal(f->v.slow_step, TG_SLOW_STEP_MAX / 2);
    assert_string_equal(f->v.message, "Slow motion: 524288 triangles per tick");
    for (int i = 0; i < 64; i++) tg_viewer_key(&f->v, ',');
    assert_int_equal(f->v.slow_step, 1);
    assert_string_equal(f->v.message, "Slow motion: 1 triangle per tick (the fewest)");
    tg_viewer_key(&f->v, '.');
    assert_int_equal(f->v.slow_step, 2);
}

static void test_drag_orbits_outside_and_looks_around_inside(void **state)
{
    fixture *f = *state;
    tg_viewer_mouse_down(&f->v, 1, 100, 100);
    tg_viewer_mouse_move(&f->v, 120, 90);
    assert_true(f->v.view.turn[0] == -5.0 && f->v.view.turn[1] == 2.5);
    tg_viewer_mouse_up(&f->v, 1, 120, 90);
    tg_viewer_key(&f->v, '4');
    tg_viewer_mouse_down(&f->v, 1, 100, 100);
    tg_viewer_mouse_move(&f->v, 110, 104);
    assert_true(f->v.view.rotate[1] == 5.0 && f->v.view.rotate[0] == 2.0);
}

static void test_font_and_overlays_draw_inside_the_image(void **state)
{
    fixture *f = *state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 120, 40), 0);
    tg_framebuffer_clear(&fb, (tg_color){0, 0, 0, 1});
    tg_text_draw(&fb, 2, 2, "H", (tg_color){1, 1, 1, 1}, 1);
    /* H: the left and right columns of rows 0-6, and the bar in row 3. */
    assert_int_equal(tg_framebuffer_pixel(&fb, 2, 2)[0], 255);
    assert_int_equal(tg_framebuffer_pixel(&fb, 6, 8)[0], 255);
    assert_int_equal(tg_framebuffer_pixel(&fb, 4, 5)[0], 255);
    assert_int_equal(tg_framebuffer_pixel(&fb, 4, 4)[0], 0);
    assert_int_equal(tg_text_width("abc", 2), 36);
    tg_overlay_status(&f->v, &fb);
    tg_overlay_help(&fb);   /* larger than the image: clipped, no crash */
    tg_menu m;
    tg_menu_open(&m, 100, 30, 120, 40);
    tg_menu_draw(&m, &fb);
    tg_framebuffer_free(&fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_three_up_presses_put_the_eye_at_row_4, fresh),
        cmocka_unit_test_setup(test_slow_motion_speed_is_clamped, fresh),
        cmocka_unit_test_setup(test_back_swaps_eye_and_aim_and_up_follows_it, fresh),
        cmocka_unit_test_setup(test_menu_items_do_what_the_thesis_says, fresh),
        cmocka_unit_test_setup(test_zoom_in_then_out_restores_the_view, fresh),
        cmocka_unit_test_setup(test_resize_keeps_the_aspect, fresh),
        cmocka_unit_test_setup(test_popup_menu_by_mouse_and_keys, fresh),
        cmocka_unit_test_setup(test_spin_fly_and_other_keys, fresh),
        cmocka_unit_test_setup(test_drag_orbits_outside_and_looks_around_inside, fresh),
        cmocka_unit_test_setup(test_font_and_overlays_draw_inside_the_image, fresh),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
