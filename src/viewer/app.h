/* The viewer's SDL2 front end: two windows with software surfaces. */
#ifndef TG_APP_H
#define TG_APP_H

#include <SDL.h>

#include "viewer.h"

typedef struct tg_window {
    SDL_Window *window;
    tg_framebuffer scene;   /* what the renderer drew: equal to `3dgen render` */
    tg_framebuffer screen;  /* the scene with the overlays, presented */
    tg_context ctx;
} tg_window;

typedef struct tg_app {
    tg_viewer viewer;
    tg_scene scene;
    tg_window main, layout;
    int layout_visible;
    Uint64 last_tick;
} tg_app;

/* Opens both windows; on failure prints one line (no display, ...) and returns -1. */
int tg_app_open(tg_app *app, const tg_scene *scene, tg_style style);
void tg_app_handle(tg_app *app, const SDL_Event *e);
/* Advances animation and draws whatever changed. */
void tg_app_update(tg_app *app);
/* Runs until Esc, Exit or the close button. */
int tg_app_run(tg_app *app);
void tg_app_close(tg_app *app);

#endif
