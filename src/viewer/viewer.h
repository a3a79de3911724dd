/* The interactive viewer: the thesis's two windows, menus and keys.
 *
 * Everything but app.c is plain C on top of the renderer: the state machine
 * (state.c, with moving along a path or a route in travel.c and the
 * junctions of a network in junction.c), the popup menu (menu.c), the
 * overlays (overlay.c) and the font (font.c) are tested without a display. app.c connects them to SDL2, which
 * is used for windows, input and presenting pixels only. */
#ifndef TG_VIEWER_H
#define TG_VIEWER_H

#include "3dgen/colormap.h"
#include "3dgen/scene.h"

/* ---- font.c ---- */
#define TG_GLYPH_ADVANCE 6
#define TG_GLYPH_HEIGHT 7
int tg_text_width(const char *text, int scale);
void tg_text_draw(tg_framebuffer *fb, int x, int row, const char *text, tg_color colour, int scale);

/* ---- legend.c: the key to --color-by's colours ---- */
typedef struct tg_legend {
    tg_color_scale scale;
    char name[160];        /* what the colours show: "radius", "distance", an array's name */
} tg_legend;
/* A vertical bar of the scale's map, high values at the top, with the name
 * above it and the values at its ends and middle beside it, on a dark
 * panel in the top-right corner of fb; drawn over whatever is there, so
 * after the scene. Sizes are whole pixels, larger in large images. */
void tg_legend_draw(tg_framebuffer *fb, const tg_legend *legend);

/* ---- keys, independent of SDL ---- */
enum {
    TG_KEY_UP = 256, TG_KEY_DOWN, TG_KEY_LEFT, TG_KEY_RIGHT, TG_KEY_ESCAPE, TG_KEY_RETURN,
    TG_KEY_HOME, TG_KEY_END, TG_KEY_F1, TG_KEY_PAGEUP, TG_KEY_PAGEDOWN
};
/* Printable keys are their ASCII code: 'x', '+', '1', ' ' ... */

/* ---- menu.c: the thesis's popup menu (section 4.4, glutCreateMenu tree) ---- */
typedef enum {
    TG_ACT_NONE, TG_ACT_SUBMENU,
    TG_ACT_DIRECTION_FRONT, TG_ACT_DIRECTION_BACK, TG_ACT_START, TG_ACT_END,
    TG_ACT_EXTERNAL_FRONT, TG_ACT_EXTERNAL_BACK, TG_ACT_EXTERNAL_LEFT, TG_ACT_EXTERNAL_RIGHT,
    TG_ACT_ZOOM_IN, TG_ACT_ZOOM_OUT, TG_ACT_EXIT
} tg_action;

typedef struct tg_menu_item {
    const char *label;
    tg_action action;
    int submenu;  /* index into the menu table when action is TG_ACT_SUBMENU */
} tg_menu_item;

#define TG_MENU_DEPTH 4
#define TG_MENU_ITEM_HEIGHT 14
#define TG_MENU_WIDTH 110

typedef struct tg_menu_level {
    int menu;      /* which menu of the table */
    int x, y;      /* top-left corner in window pixels */
    int hover;     /* highlighted item, -1 for none */
} tg_menu_level;

typedef struct tg_menu {
    int open;      /* levels open; 0 = closed */
    tg_menu_level level[TG_MENU_DEPTH];
} tg_menu;

int tg_menu_items(int menu, const tg_menu_item **items);  /* item count */
void tg_menu_open(tg_menu *m, int x, int y, int width, int height);
/* Mouse motion: highlights and opens submenus on hover. */
void tg_menu_hover(tg_menu *m, int x, int y, int width, int height);
/* A click: the action of the item under it (the menu closes), TG_ACT_SUBMENU
 * when it only opened a submenu, TG_ACT_NONE outside (the menu closes). */
tg_action tg_menu_click(tg_menu *m, int x, int y, int width, int height);
/* Arrow keys, Enter and Esc while the menu is open. */
tg_action tg_menu_key(tg_menu *m, int key, int width, int height);
void tg_menu_draw(const tg_menu *m, tg_framebuffer *fb);

/* ---- state.c: the viewer as a state machine ---- */
typedef struct tg_viewer {
    const tg_scene *scene;
    tg_view view;
    tg_style style;
    int width, height;         /* main window */
    int spin[3];               /* X, Y, Z keys: continuous spin about that world axis */
    int spin_speed;            /* degrees per tick (thesis: Left/Right change it by 5) */
    int flying;                /* Space */
    double fly_speed;          /* rows per second */
    int show_help, show_layout, show_status;
    tg_menu menu;
    int dragging;
    int drag_x, drag_y;
    char message[160];
    double message_age;        /* seconds the message has been shown */
    double frame_ms;           /* last frame time, for the status line */
    int quit, save_requested;
    int dirty;                 /* the main image must be rendered again */
    int layout_dirty;
    int overlay_dirty;         /* only the overlays changed */
    int stage_index;           /* the stage views cycled by S */
    int slow_motion;           /* T: the frame fills triangle by triangle */
    size_t slow_budget;        /* triangles shown so far */
    size_t slow_step;          /* triangles added per tick (, and . change it), 1 to TG_SLOW_STEP_MAX */
    int slow_done;             /* the whole frame is drawn */
    int has_legend, show_legend;  /* --color-by: its legend, and C showing it */
    tg_legend legend;
    const tg_tree *tree;       /* the network of the paths (NULL: the view's path alone) */
    tg_route *route;           /* the route Up, Down and flying follow, the caller's: J changes it */
} tg_viewer;

/* The most triangles slow motion adds in a tick: 2^20, 31 million a second,
 * more than a whole frame of the digestive model at full detail. Doubling
 * without a limit wrapped to 0 after 64 presses and froze the frame. */
#define TG_SLOW_STEP_MAX ((size_t)1 << 20)

void tg_viewer_init(tg_viewer *v, const tg_scene *scene, tg_style style, int width, int height);
void tg_viewer_key(tg_viewer *v, int key);
void tg_viewer_mouse_down(tg_viewer *v, int button, int x, int y);  /* 1 left, 3 right */
void tg_viewer_mouse_up(tg_viewer *v, int button, int x, int y);
void tg_viewer_mouse_move(tg_viewer *v, int x, int y);
void tg_viewer_wheel(tg_viewer *v, int steps);                      /* > 0 zooms in */
void tg_viewer_resize(tg_viewer *v, int width, int height);
/* Advances spins and flight by `seconds`; the thesis spins once per idle
 * tick, here ticks are 1/30 s. */
void tg_viewer_tick(tg_viewer *v, double seconds);
int tg_viewer_animating(const tg_viewer *v);
void tg_viewer_say(tg_viewer *v, const char *message);
void tg_viewer_do(tg_viewer *v, tg_action action);
/* What must be drawn again after the view changed: both windows. */
void tg_viewer_changed(tg_viewer *v);
/* The internal view, if another was shown. */
void tg_viewer_go_inside(tg_viewer *v);
/* The colours are --color-by's: their legend, shown until C hides it. */
void tg_viewer_set_legend(tg_viewer *v, const tg_legend *legend);

/* ---- travel.c: along the path or the route inside ---- */

/* The row count of the path or the route the internal camera is on. */
size_t tg_viewer_rows(const tg_viewer *v);
/* From now on the camera inside follows `route` through `tree` (both the
 * caller's, kept until the viewer's last use), from its first row. */
void tg_viewer_set_route(tg_viewer *v, const tg_tree *tree, tg_route *route);
/* Up and Down: one row on, forward being the view direction. */
void tg_viewer_step(tg_viewer *v, int forward);
/* Home (0) and End (1): the first or the last place of the way. */
void tg_viewer_go_to(tg_viewer *v, int end);
/* Flying (Space): `seconds` of flight on, stopping at an end. */
void tg_viewer_fly(tg_viewer *v, double seconds);

/* The junction ahead on the route: the first of its rows from the eye's
 * (rounded up) towards the route's end where the network offers a branch
 * other than the one the route came in by and the one it goes on along
 * (or, at the route's last row, any branch on). */
typedef struct tg_junction {
    size_t node;       /* the tree's node */
    size_t row;        /* the route's row there */
    size_t arriving;   /* the edge the route comes in by (TG_NO_NODE at its first row) */
    size_t leaving;    /* the edge it goes on along (TG_NO_NODE at its last row) */
    size_t branches;   /* the node's edges but `arriving`: the branches J picks from */
} tg_junction;
/* 1 with *j filled when there is a junction ahead, else 0. */
int tg_viewer_junction(const tg_viewer *v, tg_junction *j);
/* J: the route takes the next branch at the junction ahead, in the order of
 * the node's edges, and goes on from it to the farthest end point. */
void tg_viewer_next_branch(tg_viewer *v);
/* The layout window's marks: the junction ahead's branches, the one the
 * route takes green, the others each in a colour of its own (up to max). */
size_t tg_viewer_layout_runs(const tg_viewer *v, tg_layout_run *runs, size_t max);

/* ---- overlay.c ---- */
void tg_overlay_status(const tg_viewer *v, tg_framebuffer *fb);
void tg_overlay_help(tg_framebuffer *fb);

#endif
