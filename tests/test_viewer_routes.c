/* The viewer on a network, as a state machine without a display
 * (src/viewer/travel.c, junction.c): Up and Down and flying follow the
 * route through the bifurcation of data/bifurcation.vtp, the junction
 * ahead is said and its branches marked for the layout window (drawn in
 * their colours), and J sends the route down the other branch. */
#include "support.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/polylines.h"
#include "viewer/viewer.h"

typedef struct {
    tg_centreline line;
    tg_tube tube;
    tg_scene scene;
    tg_tree tree;
    tg_route route;
    tg_viewer v;
} fixture;

static int setup(void **state)
{
    static fixture f;
    tg_error err;
    f.line = tg_test_load_tree("data/bifurcation.vtp");
    tg_tube_options o = tg_tube_defaults(&f.line);
    o.sides = 24;
    assert_int_equal(tg_tube_build(&f.line, &o, &f.tube, &err), 0);
    f.scene = tg_scene_make(&f.line, &f.tube);
    assert_int_equal(tg_tree_build(&f.line, "data/bifurcation.vtp", &f.tree, &err), 0);
    *state = &f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    tg_tree_free(&f->tree);
    tg_tube_free(&f->tube);
    tg_centreline_free(&f->line);
    return 0;
}

/* Each test from the start of the default route, root to E1. */
static int fresh(void **state)
{
    fixture *f = *state;
    tg_route_free(&f->route);
    assert_int_equal(tg_route_farthest(&f->tree, &f->line, f->tree.root, &f->route), 0);
    tg_viewer_init(&f->v, &f->scene, tg_style_for(TG_PRESET_DEFAULT), 500, 500);
    tg_viewer_set_route(&f->v, &f->tree, &f->route);
    return 0;
}

static int done(void **state)
{
    fixture *f = *state;
    tg_route_free(&f->route);
    return 0;
}

/* Row k (0-based) of path p's centre. */
static tg_vec3 row(const fixture *f, size_t p, size_t k)
{
    const tg_row *r = &f->line.rows[f->line.paths[p].first + k];
    return tg_v3((float)r->x, (float)r->y, (float)r->z);
}

static void assert_eye(const fixture *f, tg_vec3 want)
{
    tg_vec3 e = tg_view_camera(&f->scene, &f->v.view).eye;
    if (e.x != want.x || e.y != want.y || e.z != want.z) fail_msg("eye (%g %g %g), expected (%g %g %g)", e.x, e.y, e.z, want.x, want.y, want.z);
}

static void assert_run(const tg_layout_run *r, size_t path, size_t first, size_t last, tg_color colour)
{
    assert_int_equal(r->path, path);
    assert_int_equal(r->first, first);
    assert_int_equal(r->last, last);
    assert_true(r->color.r == colour.r && r->color.g == colour.g && r->color.b == colour.b);
}

static const tg_color GREEN = {0.2f, 1.0f, 0.3f, 1}, ORANGE = {1.0f, 0.55f, 0.1f, 1};

/* Up along the trunk to the junction, where the message says so, and on
 * into the longer branch, the route's; at its end, no junction ahead. */
static void test_up_goes_through_the_junction(void **state)
{
    fixture *f = *state;
    assert_int_equal(tg_viewer_rows(&f->v), 23);
    tg_layout_run runs[8];
    assert_int_equal(tg_viewer_layout_runs(&f->v, runs, 8), 2);  /* the junction ahead, seen from the start */
    assert_run(&runs[0], 1, 0, 12, GREEN);
    assert_run(&runs[1], 2, 0, 10, ORANGE);
    for (int i = 0; i < 10; i++) tg_viewer_key(&f->v, TG_KEY_UP);
    assert_eye(f, tg_v3(0, 0, 20));
    assert_string_equal(f->v.message, "Junction J1: 2 branches on, J picks one (the layout shows the route's in green)");
    tg_viewer_key(&f->v, TG_KEY_UP);
    assert_eye(f, row(f, 1, 1));
    assert_int_equal(tg_viewer_layout_runs(&f->v, runs, 8), 0);
    for (int i = 0; i < 30; i++) tg_viewer_key(&f->v, TG_KEY_UP);
    assert_string_equal(f->v.message, "At the end of the route");
    assert_eye(f, row(f, 1, 11));
    tg_viewer_key(&f->v, 'j');
    assert_string_equal(f->v.message, "No junction ahead on the route");
    tg_viewer_key(&f->v, TG_KEY_HOME);
    assert_eye(f, row(f, 0, 0));
}

/* J before the junction: the route now goes down the other branch, to E2,
 * the layout's green with it; J again comes back. The eye stays put. */
static void test_j_picks_the_other_branch(void **state)
{
    fixture *f = *state;
    tg_viewer_key(&f->v, TG_KEY_UP);
    tg_viewer_key(&f->v, 'j');
    assert_string_equal(f->v.message, "Junction J1: branch 2 of 2, on to E2 (21 rows)");
    assert_int_equal(f->route.to, tg_tree_find(&f->tree, "E2"));
    assert_int_equal(tg_viewer_rows(&f->v), 21);
    assert_eye(f, row(f, 0, 1));
    tg_layout_run runs[8];
    assert_int_equal(tg_viewer_layout_runs(&f->v, runs, 8), 2);
    assert_run(&runs[0], 1, 0, 12, ORANGE);
    assert_run(&runs[1], 2, 0, 10, GREEN);
    for (int i = 0; i < 10; i++) tg_viewer_key(&f->v, TG_KEY_UP);
    assert_eye(f, row(f, 2, 1));  /* into path 3 */
    tg_viewer_key(&f->v, TG_KEY_END);
    assert_eye(f, row(f, 2, 9));
    tg_viewer_key(&f->v, TG_KEY_HOME);
    tg_viewer_key(&f->v, 'j');
    assert_string_equal(f->v.message, "Junction J1: branch 1 of 2, on to E1 (23 rows)");
    assert_int_equal(tg_viewer_rows(&f->v), 23);
    /* Outside, J says where it works. */
    tg_viewer_key(&f->v, '1');
    tg_viewer_key(&f->v, 'j');
    assert_string_equal(f->v.message, "J picks a branch inside: press I");
}

/* Flying goes on through the junction and stops at the route's end. */
static void test_flying_follows_the_route(void **state)
{
    fixture *f = *state;
    tg_viewer_key(&f->v, ' ');
    tg_viewer_tick(&f->v, 3.0);  /* 4 rows a second */
    assert_true(fabs(f->v.view.at - 12.0) < 1e-9);
    assert_eye(f, row(f, 1, 2));
    tg_viewer_tick(&f->v, 10.0);
    assert_false(f->v.flying);
    assert_string_equal(f->v.message, "Flight ended at the end of the route");
    assert_true(f->v.view.at == 21.0);
}

/* Pixels of the layout window near colour c. */
static size_t pixels_near(const tg_framebuffer *fb, tg_color c)
{
    size_t n = 0;
    for (int y = 0; y < fb->height; y++)
        for (int x = 0; x < fb->width; x++) {
            const uint8_t *p = tg_framebuffer_pixel(fb, x, y);
            n += abs(p[0] - (int)(c.r * 255)) < 8 && abs(p[1] - (int)(c.g * 255)) < 8 && abs(p[2] - (int)(c.b * 255)) < 8;
        }
    return n;
}

/* The layout window draws the marked branches in their colours, and with
 * no marks none of them. */
static void test_the_layout_marks_the_branches(void **state)
{
    fixture *f = *state;
    tg_framebuffer fb;
    assert_int_equal(tg_framebuffer_init(&fb, 300, 300), 0);
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    tg_layout_run runs[8];
    size_t n = tg_viewer_layout_runs(&f->v, runs, 8);
    tg_render_layout_runs(&ctx, &f->scene, &f->v.view, &f->v.style, (tg_color){0, 0, 0, 1}, runs, n);
    size_t green = pixels_near(&fb, GREEN), orange = pixels_near(&fb, ORANGE), white = pixels_near(&fb, (tg_color){1, 1, 1, 1});
    assert_true(green > 20 && orange > 20 && white > 20);
    tg_render_layout(&ctx, &f->scene, &f->v.view, &f->v.style, (tg_color){0, 0, 0, 1});
    assert_int_equal(pixels_near(&fb, GREEN) + pixels_near(&fb, ORANGE), 0);
    assert_true(pixels_near(&fb, (tg_color){1, 1, 1, 1}) > white + green / 2);
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_up_goes_through_the_junction, fresh, done),
        cmocka_unit_test_setup_teardown(test_j_picks_the_other_branch, fresh, done),
        cmocka_unit_test_setup_teardown(test_flying_follows_the_route, fresh, done),
        cmocka_unit_test_setup_teardown(test_the_layout_marks_the_branches, fresh, done),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
