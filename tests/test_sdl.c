#define _POSIX_C_SOURCE 200809L
/* The viewer under SDL's dummy video driver, with injected events: after a
 * sequence of keys the main window's image equals the matching `3dgen
 * render` image exactly, so does the legend of --color-by, and the menu
 * appears where clicked. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"
#include "viewer/app.h"

static tg_centreline line;
static tg_tube tube;
static tg_app app;

static int setup(void **state)
{
    (void)state;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/model2.txt", &line, &err), 0);
    tg_tube_options o = tg_tube_defaults(&line);
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), 0);
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    tg_scene scene = tg_scene_make(&line, &tube);
    assert_int_equal(tg_app_open(&app, &scene, tg_style_for(TG_PRESET_DEFAULT)), 0);
    tg_app_update(&app);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    tg_app_close(&app);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return 0;
}

static void push_key(SDL_Keycode k)
{
    SDL_Event e;
    memset(&e, 0, sizeof e);
    e.type = SDL_KEYDOWN;
    e.key.windowID = SDL_GetWindowID(app.main.window);
    e.key.keysym.sym = k;
    SDL_PushEvent(&e);
}

static void push_click(int button, int x, int y)
{
    SDL_Event e;
    memset(&e, 0, sizeof e);
    e.type = SDL_MOUSEBUTTONDOWN;
    e.button.windowID = SDL_GetWindowID(app.main.window);
    e.button.button = (Uint8)button;
    e.button.x = x;
    e.button.y = y;
    SDL_PushEvent(&e);
}

static void pump(void)
{
    SDL_Event e;
    while (SDL_PollEvent(&e)) tg_app_handle(&app, &e);
    tg_app_update(&app);
}

static void assert_matches_render(const tg_framebuffer *fb, const char *args)
{
    const char *bin = getenv("BIN") ? getenv("BIN") : "build/3dgen";
    char cmd[512], err[600];
    assert_int_equal(system("mkdir -p build/test-output"), 0);
    snprintf(cmd, sizeof cmd, "%s render data/model2.txt %s -o build/test-output/sdl-expected.png", bin, args);
    assert_int_equal(system(cmd), 0);
    tg_image img;
    assert_int_equal(tg_png_read("build/test-output/sdl-expected.png", &img, err, sizeof err), 0);
    assert_int_equal(img.width, fb->width);
    assert_int_equal(img.height, fb->height);
    assert_memory_equal(img.rgba, fb->color, (size_t)img.width * img.height * 4);
    tg_image_free(&img);
}

static void test_keys_give_the_render_image(void **state)
{
    (void)state;
    assert_matches_render(&app.main.scene, "--at 1");
    push_key(SDLK_UP);
    push_key(SDLK_UP);
    push_key(SDLK_UP);
    pump();
    assert_matches_render(&app.main.scene, "--at 4");
    push_key(SDLK_b);
    pump();
    assert_matches_render(&app.main.scene, "--at 4 --look back");
    push_key(SDLK_4);
    pump();
    assert_matches_render(&app.main.scene, "--view right");
    assert_false(app.viewer.quit);
}

/* --color-by's legend over the main window is render --legend's, pixel
 * for pixel: its panel (61 x 195 at x 431, row 8, and its frame, for
 * "radius" from 0.5 to 0.706 in a 500 x 500 window) is opaque; C hides it. */
static void test_legend_is_the_render_legend(void **state)
{
    (void)state;
    tg_legend legend = {.scale = {TG_COLORMAP_VIRIDIS, 0.5, 0.706}, .name = "radius"};
    tg_viewer_set_legend(&app.viewer, &legend);
    pump();
    const char *bin = getenv("BIN") ? getenv("BIN") : "build/3dgen";
    char cmd[512], err[600];
    snprintf(cmd, sizeof cmd, "%s render data/model2.txt --view right --color-by radius --legend -o build/test-output/sdl-legend.png", bin);
    assert_int_equal(system(cmd), 0);
    tg_image img;
    assert_int_equal(tg_png_read("build/test-output/sdl-legend.png", &img, err, sizeof err), 0);
    for (int row = 7; row < 7 + 197; row++)
        assert_memory_equal(img.rgba + 4 * ((size_t)row * img.width + 430), tg_framebuffer_pixel(&app.main.screen, 430, row), 4 * 63);
    assert_true(memcmp(tg_framebuffer_pixel(&app.main.screen, 440, 100), tg_framebuffer_pixel(&app.main.scene, 440, 100), 4) != 0);
    push_key(SDLK_c);
    pump();
    assert_false(app.viewer.show_legend);
    for (int row = 7; row < 7 + 197; row++)
        assert_memory_equal(tg_framebuffer_pixel(&app.main.scene, 430, row), tg_framebuffer_pixel(&app.main.screen, 430, row), 4 * 63);
    tg_image_free(&img);
}

static void test_menu_appears_where_clicked(void **state)
{
    (void)state;
    push_click(SDL_BUTTON_RIGHT, 40, 70);
    pump();
    assert_int_equal(app.viewer.menu.open, 1);
    /* The menu's face colour just inside its top-left corner, the image
     * elsewhere, and the scene itself untouched. */
    const uint8_t *inside = tg_framebuffer_pixel(&app.main.screen, 42, 72);
    assert_int_equal(inside[0], tg_unit_to_byte(0.86f));
    const uint8_t *border = tg_framebuffer_pixel(&app.main.screen, 39, 69);
    assert_int_equal(border[0], tg_unit_to_byte(0.35f));
    const uint8_t *outside = tg_framebuffer_pixel(&app.main.screen, 30, 60);
    assert_memory_equal(outside, tg_framebuffer_pixel(&app.main.scene, 30, 60), 4);
    assert_matches_render(&app.main.scene, "--view right");
    /* Zoom > Zoom IN by keys, then the image is the zoomed render. */
    push_key(SDLK_DOWN);
    push_key(SDLK_DOWN);
    push_key(SDLK_RIGHT);
    push_key(SDLK_RETURN);
    pump();
    assert_int_equal(app.viewer.menu.open, 0);
    assert_matches_render(&app.main.scene, "--view right --zoom 2");
    push_key(SDLK_ESCAPE);
    pump();
    assert_true(app.viewer.quit);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_keys_give_the_render_image),
        cmocka_unit_test(test_legend_is_the_render_legend),
        cmocka_unit_test(test_menu_appears_where_clicked),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
