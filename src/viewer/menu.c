/* The right-click popup menu, with the thesis's tree and labels (its main()
 * builds it with glutCreateMenu): View > Internal > View Direction > Front |
 * Back; View > Internal > Start position > Start | End; View > External >
 * Front | Back | Left | Right; Zoom > Zoom IN | Zoom OUT; Exit.
 * Submenus open on hover or with the arrow keys and Enter. */
#include "viewer.h"

enum { MAIN, VIEW, INTERNAL, DIRECTION, EXTERNAL, ZOOM, START };

static const tg_menu_item MAIN_ITEMS[] = {{"View", TG_ACT_SUBMENU, VIEW}, {"Zoom", TG_ACT_SUBMENU, ZOOM}, {"Exit", TG_ACT_EXIT, 0}};
static const tg_menu_item VIEW_ITEMS[] = {{"Internal", TG_ACT_SUBMENU, INTERNAL}, {"External", TG_ACT_SUBMENU, EXTERNAL}};
static const tg_menu_item INTERNAL_ITEMS[] = {{"View Direction", TG_ACT_SUBMENU, DIRECTION}, {"Start position", TG_ACT_SUBMENU, START}};
static const tg_menu_item DIRECTION_ITEMS[] = {{"Front", TG_ACT_DIRECTION_FRONT, 0}, {"Back", TG_ACT_DIRECTION_BACK, 0}};
static const tg_menu_item EXTERNAL_ITEMS[] = {{"Front", TG_ACT_EXTERNAL_FRONT, 0}, {"Back", TG_ACT_EXTERNAL_BACK, 0},
                                              {"Left", TG_ACT_EXTERNAL_LEFT, 0}, {"Right", TG_ACT_EXTERNAL_RIGHT, 0}};
static const tg_menu_item ZOOM_ITEMS[] = {{"Zoom IN", TG_ACT_ZOOM_IN, 0}, {"Zoom OUT", TG_ACT_ZOOM_OUT, 0}};
static const tg_menu_item START_ITEMS[] = {{"Start", TG_ACT_START, 0}, {"End", TG_ACT_END, 0}};

#define COUNT(a) ((int)(sizeof a / sizeof a[0]))

int tg_menu_items(int menu, const tg_menu_item **items)
{
    static const struct { const tg_menu_item *items; int count; } TABLE[] = {
        {MAIN_ITEMS, COUNT(MAIN_ITEMS)}, {VIEW_ITEMS, COUNT(VIEW_ITEMS)}, {INTERNAL_ITEMS, COUNT(INTERNAL_ITEMS)},
        {DIRECTION_ITEMS, COUNT(DIRECTION_ITEMS)}, {EXTERNAL_ITEMS, COUNT(EXTERNAL_ITEMS)},
        {ZOOM_ITEMS, COUNT(ZOOM_ITEMS)}, {START_ITEMS, COUNT(START_ITEMS)},
    };
    *items = TABLE[menu].items;
    return TABLE[menu].count;
}

static int level_height(const tg_menu_level *l)
{
    const tg_menu_item *items;
    return tg_menu_items(l->menu, &items) * TG_MENU_ITEM_HEIGHT;
}

/* Keeps a box inside the window where it fits. */
static void clamp_level(tg_menu_level *l, int width, int height)
{
    int h = level_height(l);
    if (l->x + TG_MENU_WIDTH > width) l->x = width - TG_MENU_WIDTH;
    if (l->y + h > height) l->y = height - h;
    if (l->x < 0) l->x = 0;
    if (l->y < 0) l->y = 0;
}

void tg_menu_open(tg_menu *m, int x, int y, int width, int height)
{
    m->open = 1;
    m->level[0] = (tg_menu_level){MAIN, x, y, -1};
    clamp_level(&m->level[0], width, height);
}

/* Opens the submenu of item i of level k beside it, right or else left. */
static void open_submenu(tg_menu *m, int k, int i, int width, int height, int hover)
{
    const tg_menu_item *items;
    tg_menu_items(m->level[k].menu, &items);
    if (items[i].action != TG_ACT_SUBMENU || k + 1 >= TG_MENU_DEPTH) {
        m->open = k + 1;
        return;
    }
    tg_menu_level sub = {items[i].submenu, m->level[k].x + TG_MENU_WIDTH, m->level[k].y + i * TG_MENU_ITEM_HEIGHT, hover};
    if (sub.x + TG_MENU_WIDTH > width) sub.x = m->level[k].x - TG_MENU_WIDTH;
    clamp_level(&sub, width, height);
    m->level[k + 1] = sub;
    m->open = k + 2;
}

/* The deepest open level under (x, y) and the item there; -1 if none. */
static int hit(const tg_menu *m, int x, int y, int *item)
{
    for (int k = m->open - 1; k >= 0; k--) {
        const tg_menu_level *l = &m->level[k];
        if (x >= l->x && x < l->x + TG_MENU_WIDTH && y >= l->y && y < l->y + level_height(l)) {
            *item = (y - l->y) / TG_MENU_ITEM_HEIGHT;
            return k;
        }
    }
    return -1;
}

void tg_menu_hover(tg_menu *m, int x, int y, int width, int height)
{
    int item, k = hit(m, x, y, &item);
    if (k < 0) return;
    if (m->level[k].hover == item && m->open > k + 1) return;  /* already showing its submenu */
    m->level[k].hover = item;
    open_submenu(m, k, item, width, height, -1);
}

tg_action tg_menu_click(tg_menu *m, int x, int y, int width, int height)
{
    int item, k = hit(m, x, y, &item);
    if (k < 0) {
        m->open = 0;
        return TG_ACT_NONE;
    }
    const tg_menu_item *items;
    tg_menu_items(m->level[k].menu, &items);
    m->level[k].hover = item;
    if (items[item].action == TG_ACT_SUBMENU) {
        open_submenu(m, k, item, width, height, -1);
        return TG_ACT_SUBMENU;
    }
    m->open = 0;
    return items[item].action;
}

tg_action tg_menu_key(tg_menu *m, int key, int width, int height)
{
    int k = m->open - 1;
    tg_menu_level *l = &m->level[k];
    const tg_menu_item *items;
    int n = tg_menu_items(l->menu, &items);
    switch (key) {
    case TG_KEY_UP: l->hover = l->hover <= 0 ? n - 1 : l->hover - 1; m->open = k + 1; return TG_ACT_NONE;
    case TG_KEY_DOWN: l->hover = l->hover < 0 || l->hover >= n - 1 ? 0 : l->hover + 1; m->open = k + 1; return TG_ACT_NONE;
    case TG_KEY_LEFT:
        if (k > 0) m->open = k;
        return TG_ACT_NONE;
    case TG_KEY_ESCAPE: m->open = 0; return TG_ACT_NONE;
    case TG_KEY_RIGHT: case TG_KEY_RETURN:
        if (l->hover < 0) {
            l->hover = 0;
            return TG_ACT_NONE;
        }
        if (items[l->hover].action == TG_ACT_SUBMENU) {
            open_submenu(m, k, l->hover, width, height, 0);
            return TG_ACT_SUBMENU;
        }
        if (key == TG_KEY_RIGHT) return TG_ACT_NONE;
        m->open = 0;
        return items[l->hover].action;
    default: return TG_ACT_NONE;
    }
}

void tg_menu_draw(const tg_menu *m, tg_framebuffer *fb)
{
    const tg_color face = {0.86f, 0.86f, 0.84f, 1}, edge = {0.35f, 0.35f, 0.38f, 1};
    const tg_color ink = {0.05f, 0.05f, 0.08f, 1}, select = {0.18f, 0.33f, 0.62f, 1}, white = {1, 1, 1, 1};
    for (int k = 0; k < m->open; k++) {
        const tg_menu_level *l = &m->level[k];
        const tg_menu_item *items;
        int n = tg_menu_items(l->menu, &items), h = n * TG_MENU_ITEM_HEIGHT;
        tg_fill_rect(fb, l->x - 1, l->y - 1, TG_MENU_WIDTH + 2, h + 2, edge);
        tg_fill_rect(fb, l->x, l->y, TG_MENU_WIDTH, h, face);
        for (int i = 0; i < n; i++) {
            int row = l->y + i * TG_MENU_ITEM_HEIGHT;
            int lit = i == l->hover;
            if (lit) tg_fill_rect(fb, l->x, row, TG_MENU_WIDTH, TG_MENU_ITEM_HEIGHT, select);
            tg_color c = lit ? white : ink;
            tg_text_draw(fb, l->x + 8, row + 4, items[i].label, c, 1);
            if (items[i].action == TG_ACT_SUBMENU) tg_text_draw(fb, l->x + TG_MENU_WIDTH - 12, row + 4, ">", c, 1);
        }
    }
}
