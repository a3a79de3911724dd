/* The viewer as a state machine: keys, mouse and menu actions change the
 * view (a tg_view, exactly what `3dgen render` is given), and flags say what
 * must be drawn again. No SDL here, so every sequence can be tested.
 *
 * Thesis controls (program-facts.md, sections 4.3 to 4.10): Up/Down step the
 * camera one row along the centreline in the view direction; X, Y, Z toggle
 * a continuous spin about that world axis; Left/Right change the spin speed
 * by 5 degrees per tick; Esc exits; the right-click menu. Beyond the thesis:
 * zoom by wheel and +/-, drag to orbit or look around, Space to fly, Home and
 * End, B, 1-4 and I, P to save, H or F1 for help, L for the layout window,
 * R for the reference pipeline, C for the colour legend of --color-by, J for
 * the next branch at a junction. Moving along the path or the route:
 * travel.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "viewer.h"

#define ZOOM_MIN 0.05
#define ZOOM_MAX 64.0

void tg_viewer_say(tg_viewer *v, const char *message)
{
    snprintf(v->message, sizeof v->message, "%s", message);
    v->message_age = 0;
    v->overlay_dirty = 1;
}

void tg_viewer_changed(tg_viewer *v)
{
    v->dirty = 1;
    v->layout_dirty = 1;
}

void tg_viewer_init(tg_viewer *v, const tg_scene *scene, tg_style style, int width, int height)
{
    memset(v, 0, sizeof *v);
    v->scene = scene;
    v->view = tg_view_start();
    v->style = style;
    v->width = width;
    v->height = height;
    v->spin_speed = 5;
    v->slow_step = 8;
    v->fly_speed = 4.0;
    v->show_layout = 1;
    v->show_status = 1;
    tg_viewer_changed(v);
    tg_viewer_say(v, "Right-click for the menu, H for help");
}

void tg_viewer_go_inside(tg_viewer *v)
{
    if (v->view.kind != TG_VIEW_INTERNAL) {
        v->view.kind = TG_VIEW_INTERNAL;
        tg_viewer_changed(v);
    }
}

static void set_direction(tg_viewer *v, int back)
{
    if (v->view.kind == TG_VIEW_INTERNAL && v->view.look_back == back) {
        tg_viewer_say(v, back ? "View direction is already back" : "View direction is already front");
        return;
    }
    tg_viewer_go_inside(v);
    v->view.look_back = back;
    tg_viewer_changed(v);
    tg_viewer_say(v, back ? "View direction is back" : "View direction is front");
}

static void set_external(tg_viewer *v, tg_view_kind kind, const char *name)
{
    v->view.kind = kind;
    v->flying = 0;
    tg_viewer_changed(v);
    char msg[64];
    snprintf(msg, sizeof msg, "External view: %s", name);
    tg_viewer_say(v, msg);
}

static void zoom_by(tg_viewer *v, double factor)
{
    double z = v->view.zoom * factor;
    if (z < ZOOM_MIN) z = ZOOM_MIN;
    if (z > ZOOM_MAX) z = ZOOM_MAX;
    if (z == v->view.zoom) return;
    v->view.zoom = z;
    tg_viewer_changed(v);
    char msg[64];
    snprintf(msg, sizeof msg, "Zoom %.2fx", z);
    tg_viewer_say(v, msg);
}

void tg_viewer_do(tg_viewer *v, tg_action a)
{
    switch (a) {
    case TG_ACT_DIRECTION_FRONT: set_direction(v, 0); break;
    case TG_ACT_DIRECTION_BACK: set_direction(v, 1); break;
    case TG_ACT_START: tg_viewer_go_to(v, 0); break;
    case TG_ACT_END: tg_viewer_go_to(v, 1); break;
    case TG_ACT_EXTERNAL_FRONT: set_external(v, TG_VIEW_FRONT, "Front"); break;
    case TG_ACT_EXTERNAL_BACK: set_external(v, TG_VIEW_BACK, "Back"); break;
    case TG_ACT_EXTERNAL_LEFT: set_external(v, TG_VIEW_LEFT, "Left"); break;
    case TG_ACT_EXTERNAL_RIGHT: set_external(v, TG_VIEW_RIGHT, "Right"); break;
    case TG_ACT_ZOOM_IN: zoom_by(v, 2.0); break;   /* thesis 4.4.6: factor 2 */
    case TG_ACT_ZOOM_OUT: zoom_by(v, 0.5); break;  /* and 0.5 */
    case TG_ACT_EXIT: v->quit = 1; break;
    default: break;
    }
}

static void toggle_spin(tg_viewer *v, int axis)
{
    static const char *names[] = {"X", "Y", "Z"};
    v->spin[axis] = !v->spin[axis];
    char msg[64];
    snprintf(msg, sizeof msg, "Spin about %s %s (%d degrees per tick)", names[axis], v->spin[axis] ? "on" : "off", v->spin_speed);
    tg_viewer_say(v, msg);
}

static void change_speed(tg_viewer *v, int delta)
{
    v->spin_speed += delta;
    if (v->spin_speed > 180) v->spin_speed = 180;
    if (v->spin_speed < -180) v->spin_speed = -180;
    char msg[64];
    snprintf(msg, sizeof msg, "Spin speed %d degrees per tick", v->spin_speed);
    tg_viewer_say(v, msg);
}

static void cycle_stage(tg_viewer *v)
{
    static const tg_stage cycle[] = {TG_STAGE_FINAL, TG_STAGE_DEPTH, TG_STAGE_NORMALS, TG_STAGE_WIREFRAME, TG_STAGE_FACING};
    static const char *names[] = {"final image", "depth stage", "normals stage", "wireframe stage",
                                  "facing stage: white the wall's outer side, red its inner side"};
    v->stage_index = (v->stage_index + 1) % 5;
    v->style.stage = cycle[v->stage_index];
    tg_viewer_changed(v);
    tg_viewer_say(v, names[v->stage_index]);
}

/* The reference path and the fast one draw the same image: the frame time
 * in the status line is what changes. */
static void switch_pipeline(tg_viewer *v)
{
    int reference = v->style.pipeline != TG_PIPELINE_REFERENCE;
    v->style.pipeline = reference ? TG_PIPELINE_REFERENCE : TG_PIPELINE_FAST;
    tg_viewer_changed(v);
    tg_viewer_say(v, reference ? "Reference pipeline: one triangle at a time through the stage files"
                               : "Fast pipeline: batches, vertex cache, occlusion, wide lanes");
}

void tg_viewer_set_legend(tg_viewer *v, const tg_legend *legend)
{
    v->legend = *legend;
    v->has_legend = v->show_legend = 1;
    v->overlay_dirty = 1;
}

static void toggle_legend(tg_viewer *v)
{
    if (!v->has_legend) {
        tg_viewer_say(v, "No colour legend: the colours are the file's (start with --color-by NAME)");
        return;
    }
    v->show_legend = !v->show_legend;
    tg_viewer_say(v, v->show_legend ? "Colour legend shown" : "Colour legend hidden");
}

static void menu_key(tg_viewer *v, int key)
{
    tg_action a = tg_menu_key(&v->menu, key, v->width, v->height);
    v->overlay_dirty = 1;
    if (a != TG_ACT_NONE && a != TG_ACT_SUBMENU) tg_viewer_do(v, a);
}

void tg_viewer_key(tg_viewer *v, int key)
{
    if (v->menu.open) {
        menu_key(v, key);
        return;
    }
    switch (key) {
    case TG_KEY_ESCAPE:
        if (v->show_help) {
            v->show_help = 0;
            v->overlay_dirty = 1;
        } else {
            v->quit = 1;
        }
        break;
    case TG_KEY_UP: tg_viewer_step(v, 1); break;
    case TG_KEY_DOWN: tg_viewer_step(v, 0); break;
    case 'j': tg_viewer_next_branch(v); break;
    case TG_KEY_LEFT: change_speed(v, -5); break;
    case TG_KEY_RIGHT: change_speed(v, 5); break;
    case 'x': case 'y': case 'z': toggle_spin(v, key - 'x'); break;
    case '+': case '=': zoom_by(v, 1.25); break;
    case '-': zoom_by(v, 0.8); break;
    case ' ':
        tg_viewer_go_inside(v);
        v->flying = !v->flying;
        tg_viewer_say(v, v->flying ? "Flying (Space stops, [ and ] change speed)" : "Stopped");
        break;
    case '[': case ']': {
        v->fly_speed *= key == ']' ? 1.5 : 1 / 1.5;
        char msg[64];
        snprintf(msg, sizeof msg, "Flying speed %.2f rows per second", v->fly_speed);
        tg_viewer_say(v, msg);
        break;
    }
    case TG_KEY_HOME: tg_viewer_do(v, TG_ACT_START); break;
    case TG_KEY_END: tg_viewer_do(v, TG_ACT_END); break;
    case 'b': set_direction(v, !v->view.look_back); break;
    case '1': tg_viewer_do(v, TG_ACT_EXTERNAL_FRONT); break;
    case '2': tg_viewer_do(v, TG_ACT_EXTERNAL_BACK); break;
    case '3': tg_viewer_do(v, TG_ACT_EXTERNAL_LEFT); break;
    case '4': tg_viewer_do(v, TG_ACT_EXTERNAL_RIGHT); break;
    case 'i':
        tg_viewer_go_inside(v);
        tg_viewer_say(v, "Internal view");
        break;
    case 'p': v->save_requested = 1; break;
    case 'h': case TG_KEY_F1:
        v->show_help = !v->show_help;
        v->overlay_dirty = 1;
        break;
    case 'l':
        v->show_layout = !v->show_layout;
        tg_viewer_say(v, v->show_layout ? "Layout window shown" : "Layout window hidden");
        break;
    case 's': cycle_stage(v); break;
    case 'c': toggle_legend(v); break;
    case 'r': switch_pipeline(v); break;
    case 't':
        v->slow_motion = !v->slow_motion;
        v->slow_budget = 0, v->slow_done = 0;
        tg_viewer_changed(v);
        tg_viewer_say(v, v->slow_motion ? "Slow motion: triangle by triangle, < > for speed; rejected fragments flash red"
                                        : "Slow motion off");
        break;
    case ',': case '.': {
        if (key == '.' && v->slow_step < TG_SLOW_STEP_MAX) v->slow_step *= 2;
        else if (key == ',' && v->slow_step > 1) v->slow_step /= 2;
        char msg[64];
        snprintf(msg, sizeof msg, "Slow motion: %zu triangle%s per tick%s", v->slow_step, v->slow_step == 1 ? "" : "s",
                 v->slow_step == TG_SLOW_STEP_MAX ? " (the most)" : v->slow_step == 1 ? " (the fewest)" : "");
        tg_viewer_say(v, msg);
        break;
    }
    default: break;
    }
}

void tg_viewer_mouse_down(tg_viewer *v, int button, int x, int y)
{
    if (button == 3) {
        tg_menu_open(&v->menu, x, y, v->width, v->height);
        v->overlay_dirty = 1;
        return;
    }
    if (v->menu.open) {
        tg_action a = tg_menu_click(&v->menu, x, y, v->width, v->height);
        v->overlay_dirty = 1;
        if (a != TG_ACT_NONE && a != TG_ACT_SUBMENU) tg_viewer_do(v, a);
        return;
    }
    if (button == 1) {
        v->dragging = 1;
        v->drag_x = x, v->drag_y = y;
    }
}

void tg_viewer_mouse_up(tg_viewer *v, int button, int x, int y)
{
    (void)x, (void)y;
    if (button == 1) v->dragging = 0;
}

static double wrap_degrees(double a)
{
    while (a >= 360) a -= 360;
    while (a < 0) a += 360;
    return a;
}

void tg_viewer_mouse_move(tg_viewer *v, int x, int y)
{
    if (v->menu.open) {
        tg_menu hovered = v->menu;
        tg_menu_hover(&v->menu, x, y, v->width, v->height);
        if (memcmp(&hovered, &v->menu, sizeof hovered) != 0) v->overlay_dirty = 1;
        return;
    }
    if (!v->dragging) return;
    int dx = x - v->drag_x, dy = y - v->drag_y;
    v->drag_x = x, v->drag_y = y;
    if (dx == 0 && dy == 0) return;
    if (v->view.kind == TG_VIEW_INTERNAL) {  /* look around from the eye */
        v->view.turn[0] -= dx * 0.25;
        v->view.turn[1] -= dy * 0.25;
        if (v->view.turn[1] > 85) v->view.turn[1] = 85;
        if (v->view.turn[1] < -85) v->view.turn[1] = -85;
    } else {                                 /* orbit: spin the model */
        v->view.rotate[1] = wrap_degrees(v->view.rotate[1] + dx * 0.5);
        v->view.rotate[0] = wrap_degrees(v->view.rotate[0] + dy * 0.5);
    }
    tg_viewer_changed(v);
}

void tg_viewer_wheel(tg_viewer *v, int steps)
{
    double f = 1.0;
    for (int i = 0; i < (steps < 0 ? -steps : steps); i++) f *= steps > 0 ? 1.1 : 1 / 1.1;
    zoom_by(v, f);
}

void tg_viewer_resize(tg_viewer *v, int width, int height)
{
    if (width == v->width && height == v->height) return;
    v->width = width;
    v->height = height;
    v->dirty = 1;
}

int tg_viewer_animating(const tg_viewer *v)
{
    int spinning = (v->spin[0] || v->spin[1] || v->spin[2]) && v->spin_speed != 0;
    return spinning || v->flying || (v->slow_motion && !v->slow_done);
}

#define TICK (1.0 / 30.0)

void tg_viewer_tick(tg_viewer *v, double seconds)
{
    if (v->message[0]) {
        v->message_age += seconds;
        if (v->message_age > 4.0) {
            v->message[0] = 0;
            v->overlay_dirty = 1;
        }
    }
    if ((v->spin[0] || v->spin[1] || v->spin[2]) && v->spin_speed != 0) {
        /* The thesis adds the speed once per idle tick; we tick 30 times a second. */
        int ticks = (int)floor(seconds / TICK + 0.5);
        if (ticks < 1) ticks = 1;
        for (int a = 0; a < 3; a++)
            if (v->spin[a]) v->view.rotate[a] = wrap_degrees(v->view.rotate[a] + (double)v->spin_speed * ticks);
        tg_viewer_changed(v);
    }
    if (v->slow_motion && !v->slow_done) {
        v->slow_budget += v->slow_step;
        v->dirty = 1;
    }
    if (v->flying && v->view.kind == TG_VIEW_INTERNAL) tg_viewer_fly(v, seconds);
}
