/* What the viewer draws over the image: the status line (the thesis printed
 * its messages to the console) and the help overlay. */
#include <stdio.h>
#include <string.h>

#include "viewer.h"

#define STATUS_HEIGHT 13

static const char *view_name(const tg_view *v)
{
    switch (v->kind) {
    case TG_VIEW_FRONT: return "External Front";
    case TG_VIEW_BACK: return "External Back";
    case TG_VIEW_LEFT: return "External Left";
    case TG_VIEW_RIGHT: return "External Right";
    default: return "Custom";
    }
}

void tg_overlay_status(const tg_viewer *v, tg_framebuffer *fb)
{
    char where[96], line[400];
    if (v->view.kind == TG_VIEW_INTERNAL)
        snprintf(where, sizeof where, "row %.4g of %zu, looking %s", v->view.at + 1, tg_viewer_rows(v),
                 v->view.look_back ? "back" : "front");
    else
        snprintf(where, sizeof where, "%s", view_name(&v->view));
    snprintf(line, sizeof line, "%s | zoom %.2fx | %.1f ms%s%s", where, v->view.zoom, v->frame_ms,
             v->message[0] ? " | " : "", v->message);
    int row = fb->height - STATUS_HEIGHT;
    tg_fill_rect(fb, 0, row, fb->width, STATUS_HEIGHT, (tg_color){0, 0, 0, 1});
    tg_text_draw(fb, 4, row + 3, line, (tg_color){0.9f, 0.9f, 0.8f, 1}, 1);
}

static const char *const HELP[] = {
    "3Dgen keys",
    "",
    "Up / Down      one row forward / back along the route",
    "J              next branch at the junction ahead (layout: green)",
    "Space          fly along the route; [ ] speed",
    "Home / End     start / end of the route",
    "B              turn round (view direction)",
    "1 2 3 4        external Front Back Left Right",
    "I              back inside",
    "X Y Z          spin about that axis",
    "Left / Right   spin speed -5 / +5 degrees",
    "+ - wheel      zoom",
    "drag           look around / orbit",
    "S              depth, normals, wireframe, facing stages",
    "T              slow motion: fill triangle by triangle",
    "R              reference / fast pipeline (the same image)",
    "C              colour legend of --color-by, on or off",
    ", .            slow motion slower / faster (1 to 2^20 a tick)",
    "P              save main and layout as PNG",
    "L              show or hide the layout window",
    "H F1           this help",
    "right-click    the menu",
    "Esc            close help / exit",
};

void tg_overlay_help(tg_framebuffer *fb)
{
    int n = (int)(sizeof HELP / sizeof HELP[0]), w = 0;
    for (int i = 0; i < n; i++) {
        int tw = tg_text_width(HELP[i], 1);
        if (tw > w) w = tw;
    }
    int bw = w + 24, bh = n * 11 + 16;
    int x = (fb->width - bw) / 2, row = (fb->height - bh) / 2;
    tg_fill_rect(fb, x - 1, row - 1, bw + 2, bh + 2, (tg_color){0.6f, 0.6f, 0.65f, 1});
    tg_fill_rect(fb, x, row, bw, bh, (tg_color){0.08f, 0.09f, 0.12f, 1});
    for (int i = 0; i < n; i++)
        tg_text_draw(fb, x + 12, row + 8 + i * 11, HELP[i], i == 0 ? (tg_color){1, 0.85f, 0.3f, 1} : (tg_color){0.9f, 0.9f, 0.9f, 1}, 1);
}
