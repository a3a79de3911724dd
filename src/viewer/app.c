/* SDL2 for windows, input and presenting pixels only: no SDL renderer, no
 * GPU, no OpenGL. Each window's pixels come from our framebuffer and are
 * blitted to the window surface (SDL's software path). The loop sleeps in
 * SDL_WaitEvent whenever nothing moves, so an idle viewer uses no CPU. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"
#include "3dgen/pages.h"
#include "app.h"

static int window_init(tg_window *w, const char *title, int x, int y, int width, int height)
{
    memset(w, 0, sizeof *w);
    w->window = SDL_CreateWindow(title, x, y, width, height, SDL_WINDOW_RESIZABLE);
    if (!w->window) return -1;
    const tg_allocator big = tg_large_page_allocator();
    if (tg_framebuffer_init_with(&w->scene, width, height, big) != 0 || tg_framebuffer_init(&w->screen, width, height) != 0) return -1;
    tg_context_init(&w->ctx, &w->scene);
    return 0;
}

static void window_free(tg_window *w)
{
    tg_context_free(&w->ctx);
    tg_framebuffer_free(&w->scene);
    tg_framebuffer_free(&w->screen);
    if (w->window) SDL_DestroyWindow(w->window);
    memset(w, 0, sizeof *w);
}

static int window_resize(tg_window *w, int width, int height)
{
    if (width < 1) width = 1;
    if (height < 1) height = 1;
    if (tg_framebuffer_resize(&w->scene, width, height) != 0 || tg_framebuffer_resize(&w->screen, width, height) != 0)
        return -1;
    w->ctx.fb = &w->scene;
    return 0;
}

static void present(tg_window *w)
{
    SDL_Surface *dst = SDL_GetWindowSurface(w->window);
    if (!dst) return;
    SDL_Surface *src = SDL_CreateRGBSurfaceWithFormatFrom(w->screen.color, w->screen.width, w->screen.height, 32,
                                                          w->screen.width * 4, SDL_PIXELFORMAT_RGBA32);
    if (!src) return;
    SDL_BlitSurface(src, NULL, dst, NULL);
    SDL_FreeSurface(src);
    SDL_UpdateWindowSurface(w->window);
}

int tg_app_open(tg_app *app, const tg_scene *scene, tg_style style)
{
    memset(app, 0, sizeof *app);
    app->scene = *scene;
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");  /* a software surface, never GL */
#if !defined(_WIN32) && !defined(__APPLE__)
    /* No X11 or Wayland display named: say so before SDL's drivers try
     * (SDL_VIDEODRIVER=kmsdrm and the like still choose one by hand). */
    if (!SDL_getenv("DISPLAY") && !SDL_getenv("WAYLAND_DISPLAY") && !SDL_getenv("SDL_VIDEODRIVER")) {
        fprintf(stderr, "3dgen: no display available (DISPLAY is not set); 3dgen render and 3dgen fly make images without a window\n");
        return -1;
    }
#endif
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        fprintf(stderr, "3dgen: no display available (%s); 3dgen render and 3dgen fly make images without a window\n",
                SDL_GetError());
        return -1;
    }
    /* With no display SDL falls back to drivers that show nothing; only a
     * test that asks for one by name may use them. */
    const char *driver = SDL_GetCurrentVideoDriver(), *asked = SDL_getenv("SDL_VIDEODRIVER");
    if (driver && (!strcmp(driver, "offscreen") || !strcmp(driver, "dummy")) && !(asked && !strcmp(asked, driver))) {
        fprintf(stderr, "3dgen: no display available; 3dgen render and 3dgen fly make images without a window\n");
        SDL_Quit();
        return -1;
    }
    /* The thesis's windows: "3Dgen" 500x500 at (0,0), "Layout" 300x300 at (510,0). */
    if (window_init(&app->main, "3Dgen", 0, 0, 500, 500) != 0 || window_init(&app->layout, "Layout", 510, 0, 300, 300) != 0) {
        fprintf(stderr, "3dgen: cannot open a window (%s); 3dgen render and 3dgen fly make images without a window\n",
                SDL_GetError());
        tg_app_close(app);
        return -1;
    }
    SDL_RaiseWindow(app->main.window);
    app->layout_visible = 1;
    tg_viewer_init(&app->viewer, &app->scene, style, 500, 500);
    app->last_tick = SDL_GetPerformanceCounter();
    return 0;
}

static int key_for(SDL_Keycode k)
{
    switch (k) {
    case SDLK_UP: return TG_KEY_UP;
    case SDLK_DOWN: return TG_KEY_DOWN;
    case SDLK_LEFT: return TG_KEY_LEFT;
    case SDLK_RIGHT: return TG_KEY_RIGHT;
    case SDLK_ESCAPE: return TG_KEY_ESCAPE;
    case SDLK_RETURN: case SDLK_KP_ENTER: return TG_KEY_RETURN;
    case SDLK_HOME: return TG_KEY_HOME;
    case SDLK_END: return TG_KEY_END;
    case SDLK_F1: return TG_KEY_F1;
    case SDLK_PAGEUP: return TG_KEY_PAGEUP;
    case SDLK_PAGEDOWN: return TG_KEY_PAGEDOWN;
    case SDLK_PLUS: case SDLK_EQUALS: case SDLK_KP_PLUS: return '+';
    case SDLK_MINUS: case SDLK_KP_MINUS: return '-';
    default: return k >= 32 && k < 127 ? (int)k : 0;
    }
}

static int in_main(const tg_app *app, Uint32 window_id) { return window_id == SDL_GetWindowID(app->main.window); }

static void save_images(tg_app *app)
{
    char main_name[64], layout_name[64], err[600], msg[800];
    for (int n = 1; n < 1000; n++) {
        snprintf(main_name, sizeof main_name, "3dgen-main-%03d.png", n);
        snprintf(layout_name, sizeof layout_name, "3dgen-layout-%03d.png", n);
        FILE *f = fopen(main_name, "rb");
        if (!f) break;
        fclose(f);
    }
    if (tg_png_write(main_name, app->main.scene.color, app->main.scene.width, app->main.scene.height, 6, err, sizeof err) != 0 ||
        tg_png_write(layout_name, app->layout.scene.color, app->layout.scene.width, app->layout.scene.height, 6, err, sizeof err) != 0) {
        snprintf(msg, sizeof msg, "Not saved: %s", err);
    } else {
        snprintf(msg, sizeof msg, "Saved %s and %s in the current folder", main_name, layout_name);
    }
    fprintf(stderr, "3dgen: %s\n", msg);
    tg_viewer_say(&app->viewer, msg);
}

void tg_app_handle(tg_app *app, const SDL_Event *e)
{
    tg_viewer *v = &app->viewer;
    switch (e->type) {
    case SDL_QUIT: v->quit = 1; break;
    case SDL_KEYDOWN: {
        int key = key_for(e->key.keysym.sym);
        if (key) tg_viewer_key(v, key);
        break;
    }
    case SDL_MOUSEBUTTONDOWN:
        if (in_main(app, e->button.windowID)) tg_viewer_mouse_down(v, e->button.button == SDL_BUTTON_RIGHT ? 3 : e->button.button, e->button.x, e->button.y);
        break;
    case SDL_MOUSEBUTTONUP:
        if (in_main(app, e->button.windowID)) tg_viewer_mouse_up(v, e->button.button, e->button.x, e->button.y);
        break;
    case SDL_MOUSEMOTION:
        if (in_main(app, e->motion.windowID)) tg_viewer_mouse_move(v, e->motion.x, e->motion.y);
        break;
    case SDL_MOUSEWHEEL: tg_viewer_wheel(v, e->wheel.y); break;
    case SDL_WINDOWEVENT:
        if (e->window.event == SDL_WINDOWEVENT_CLOSE) {
            if (in_main(app, e->window.windowID)) v->quit = 1;
            else v->show_layout = 0;
        } else if (e->window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
            tg_window *w = in_main(app, e->window.windowID) ? &app->main : &app->layout;
            if (window_resize(w, e->window.data1, e->window.data2) != 0) tg_viewer_say(v, "Out of memory resizing");
            if (w == &app->main) tg_viewer_resize(v, e->window.data1, e->window.data2);
            v->dirty = 1;
            v->layout_dirty = 1;
        } else if (e->window.event == SDL_WINDOWEVENT_EXPOSED) {
            v->overlay_dirty = 1;
            v->layout_dirty = 1;
        }
        break;
    default: break;
    }
}

static void compose_main(tg_app *app)
{
    tg_window *w = &app->main;
    memcpy(w->screen.color, w->scene.color, (size_t)w->scene.width * w->scene.height * 4);
    if (app->viewer.has_legend && app->viewer.show_legend) tg_legend_draw(&w->screen, &app->viewer.legend);
    if (app->viewer.show_status) tg_overlay_status(&app->viewer, &w->screen);
    if (app->viewer.show_help) tg_overlay_help(&w->screen);
    tg_menu_draw(&app->viewer.menu, &w->screen);
    present(w);
}

void tg_app_update(tg_app *app)
{
    tg_viewer *v = &app->viewer;
    Uint64 now = SDL_GetPerformanceCounter();
    tg_viewer_tick(v, (double)(now - app->last_tick) / (double)SDL_GetPerformanceFrequency());
    app->last_tick = now;
    if (v->dirty) {
        Uint64 t0 = SDL_GetPerformanceCounter();
        tg_slow_motion slow = {0, 0, 0, NULL};
        size_t pixels = (size_t)app->main.scene.width * app->main.scene.height;
        if (v->slow_motion) {  /* the first slow_budget triangles; the last step's rejections marked */
            slow.budget = v->slow_budget ? v->slow_budget : 1;
            slow.mark_from = slow.budget > v->slow_step ? slow.budget - v->slow_step : 0;
            slow.rejected = calloc(pixels, 1);
            app->main.ctx.slow = &slow;
        }
        if (tg_render_main(&app->main.ctx, &app->scene, &v->view, &v->style) != 0) tg_viewer_say(v, "Out of memory rendering");
        app->main.ctx.slow = NULL;
        if (v->slow_motion) {
            if (slow.count < slow.budget) {
                v->slow_done = 1;
                char msg[96];
                snprintf(msg, sizeof msg, "Slow motion: frame complete, %zu triangles rasterised", slow.count);
                tg_viewer_say(v, msg);
            }
            for (size_t i = 0; slow.rejected && i < pixels; i++)
                if (slow.rejected[i]) memcpy(app->main.scene.color + 4 * i, "\xff\x20\x20\xff", 4);
            free(slow.rejected);
        }
        v->frame_ms = 1000.0 * (double)(SDL_GetPerformanceCounter() - t0) / (double)SDL_GetPerformanceFrequency();
        v->dirty = 0;
        v->overlay_dirty = 1;
    }
    if (v->show_layout != app->layout_visible) {
        if (v->show_layout) SDL_ShowWindow(app->layout.window);
        else SDL_HideWindow(app->layout.window);
        app->layout_visible = v->show_layout;
        v->layout_dirty = v->show_layout;
    }
    if (v->layout_dirty && app->layout_visible) {
        tg_layout_run runs[8];
        size_t marked = tg_viewer_layout_runs(v, runs, sizeof runs / sizeof runs[0]);
        tg_render_layout_runs(&app->layout.ctx, &app->scene, &v->view, &v->style, (tg_color){0, 0, 0, 1}, runs, marked);
        memcpy(app->layout.screen.color, app->layout.scene.color, (size_t)app->layout.scene.width * app->layout.scene.height * 4);
        present(&app->layout);
        v->layout_dirty = 0;
    }
    if (v->save_requested) {
        save_images(app);
        v->save_requested = 0;
    }
    if (v->overlay_dirty) {
        compose_main(app);
        v->overlay_dirty = 0;
    }
}

int tg_app_run(tg_app *app)
{
    tg_viewer *v = &app->viewer;
    tg_app_update(app);
    while (!v->quit) {
        SDL_Event e;
        int timeout = tg_viewer_animating(v) ? 10 : v->message[0] ? 500 : -1;
        int got = timeout < 0 ? SDL_WaitEvent(&e) : SDL_WaitEventTimeout(&e, timeout);
        if (got) {
            tg_app_handle(app, &e);
            while (!v->quit && SDL_PollEvent(&e)) tg_app_handle(app, &e);
        }
        if (!v->quit) tg_app_update(app);
    }
    return 0;
}

void tg_app_close(tg_app *app)
{
    window_free(&app->main);
    window_free(&app->layout);
    SDL_Quit();
}
