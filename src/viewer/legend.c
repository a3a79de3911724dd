/* The legend of --color-by: which colour is which value. `3dgen render
 * --legend` draws it into the image after the scene, and the viewer over
 * its main window (C shows or hides it), with the viewer's own bitmap font
 * (font.c), so the image is as exact as the scene under it: whole pixels,
 * colours from the map itself, numbers printed by the C library.
 *
 *   +---------------+
 *   | radius        |     the name
 *   | ##-  3        |     the bar (high at the top), and a tick and the
 *   | ##            |     value level with its top, middle and bottom row
 *   | ##-  2.23     |
 *   | ##            |
 *   | ##-  1.46     |
 *   +---------------+
 */
#include <stdio.h>
#include <string.h>

#include "viewer.h"

#define NAME_SHOWN 40  /* characters of the name, at most */

/* The size of everything, in whole pixels, from the image's. */
typedef struct legend_box {
    int unit;               /* pixels of the font's pixel: 1, or more in large images */
    int x, row, width, height;
    int bar_x, bar_row, bar_width, bar_height;
    int label_x;
    int middle;             /* room for the middle value */
} legend_box;

/* A value as the labels write it: four significant digits, no "-0". */
static void label(double v, char buf[32])
{
    if (v == 0) v = 0;
    snprintf(buf, 32, "%.4g", v);
}

static void labels(const tg_legend *l, char text[3][32])
{
    label(l->scale.hi, text[0]);
    label(l->scale.lo / 2 + l->scale.hi / 2, text[1]);  /* in halves, as the scale's place is */
    label(l->scale.lo, text[2]);
}

/* The name, cut to NAME_SHOWN characters with "..." when longer. */
static void shown_name(const tg_legend *l, char buf[NAME_SHOWN + 1])
{
    const char *end = memchr(l->name, 0, sizeof l->name);
    size_t n = end ? (size_t)(end - l->name) : sizeof l->name;
    if (n <= NAME_SHOWN) {
        memcpy(buf, l->name, n);
        buf[n] = 0;
        return;
    }
    memcpy(buf, l->name, NAME_SHOWN - 3);
    memcpy(buf + NAME_SHOWN - 3, "...", 4);
}

static legend_box layout(const tg_framebuffer *fb, const char *name, char text[3][32])
{
    int side = fb->width < fb->height ? fb->width : fb->height;
    legend_box b = {.unit = 1 + side / 1000};
    if (b.unit > 4) b.unit = 4;
    int u = b.unit, pad = 6 * u, glyph = TG_GLYPH_HEIGHT * u;
    b.bar_width = 12 * u;
    b.bar_height = fb->height / 3 > 2 * glyph ? fb->height / 3 : 2 * glyph;
    b.middle = b.bar_height >= 3 * glyph + 4 * u;
    int labels_width = 0;
    for (int i = 0; i < 3; i++) {
        int w = tg_text_width(text[i], u);
        if (w > labels_width) labels_width = w;
    }
    int body = b.bar_width + 7 * u + labels_width, title = tg_text_width(name, u);
    b.width = pad + (body > title ? body : title) + pad;
    /* The end values are centred on the bar's end rows: half a line of
     * room above the bar and below it. */
    b.height = pad + glyph + 4 * u + glyph / 2 + b.bar_height + glyph / 2 + pad;
    b.x = fb->width - 8 * u - b.width, b.row = 8 * u;
    b.bar_x = b.x + pad, b.bar_row = b.row + pad + glyph + 4 * u + glyph / 2;
    b.label_x = b.bar_x + b.bar_width + 7 * u;
    return b;
}

/* The bar, one colour a row of pixels: the top row is the map at 1, the
 * bottom row at 0, and each row between at its place. */
static void draw_bar(tg_framebuffer *fb, const legend_box *b, tg_colormap map)
{
    int u = b->unit;
    const tg_color frame = {0.9f, 0.9f, 0.9f, 1};
    tg_fill_rect(fb, b->bar_x - u, b->bar_row - u, b->bar_width + 2 * u, b->bar_height + 2 * u, frame);
    for (int r = 0; r < b->bar_height; r++) {
        double t = (double)(b->bar_height - 1 - r) / (double)(b->bar_height - 1);
        tg_fill_rect(fb, b->bar_x, b->bar_row + r, b->bar_width, 1, tg_colormap_at(map, t));
    }
}

/* A tick level with bar row `at`, and the value centred on it. */
static void draw_label(tg_framebuffer *fb, const legend_box *b, int at, const char *text)
{
    const tg_color ink = {0.9f, 0.9f, 0.9f, 1};
    int u = b->unit;
    tg_fill_rect(fb, b->bar_x + b->bar_width + u, b->bar_row + at, 2 * u, u, ink);
    tg_text_draw(fb, b->label_x, b->bar_row + at - (TG_GLYPH_HEIGHT * u) / 2, text, ink, u);
}

void tg_legend_draw(tg_framebuffer *fb, const tg_legend *legend)
{
    char name[NAME_SHOWN + 1], text[3][32];
    shown_name(legend, name);
    labels(legend, text);
    legend_box b = layout(fb, name, text);
    int u = b.unit;
    tg_fill_rect(fb, b.x - u, b.row - u, b.width + 2 * u, b.height + 2 * u, (tg_color){0.6f, 0.6f, 0.65f, 1});
    tg_fill_rect(fb, b.x, b.row, b.width, b.height, (tg_color){0.08f, 0.09f, 0.12f, 1});
    tg_text_draw(fb, b.bar_x, b.row + 6 * u, name, (tg_color){1, 0.85f, 0.3f, 1}, u);
    draw_bar(fb, &b, legend->scale.map);
    draw_label(fb, &b, 0, text[0]);
    if (b.middle) draw_label(fb, &b, b.bar_height / 2, text[1]);
    draw_label(fb, &b, b.bar_height - u, text[2]);
}
