/* Moving inside along the way the camera is on: a path, or a route
 * through a network (3dgen/tree.h), whose rows run from one path into the
 * next at a junction. Up and Down step one row (thesis 4.3), Home and End go
 * to its ends, Space flies along it. The junctions: junction.c. */
#include <math.h>
#include <stdio.h>

#include "viewer.h"

size_t tg_viewer_rows(const tg_viewer *v) { return tg_view_rows(v->scene, &v->view); }

static double last_position(const tg_viewer *v) { return (double)(tg_viewer_rows(v) - 2); }

/* What the messages call the way: a route through more than one path. */
static const char *way_name(const tg_viewer *v) { return v->route && v->route->piece_count > 1 ? "route" : "path"; }

void tg_viewer_set_route(tg_viewer *v, const tg_tree *tree, tg_route *route)
{
    v->tree = tree;
    v->route = route;
    v->view.route = route;
    v->view.at = 0;
    tg_viewer_changed(v);
}

/* Arriving at a junction: which key picks the branch. */
static void say_junction(tg_viewer *v)
{
    tg_junction j;
    if (!v->route || !tg_viewer_junction(v, &j) || (double)j.row != v->view.at) return;
    char msg[160];
    snprintf(msg, sizeof msg, "Junction %s: %zu branches on, J picks one (the layout shows the route's in green)",
             v->tree->nodes[j.node].name, j.branches);
    tg_viewer_say(v, msg);
}

void tg_viewer_step(tg_viewer *v, int forward)
{
    if (v->view.kind != TG_VIEW_INTERNAL) {
        tg_viewer_say(v, "Up and Down move the camera inside: press I");
        return;
    }
    int towards_higher = forward != v->view.look_back;
    double at = v->view.at;
    double next = towards_higher ? floor(at) + 1 : ceil(at) - 1;
    if (next < 0 || next > last_position(v)) {
        char msg[64];
        snprintf(msg, sizeof msg, "At the %s of the %s", towards_higher ? "end" : "start", way_name(v));
        tg_viewer_say(v, msg);
        return;
    }
    v->view.at = next;
    tg_viewer_changed(v);
    say_junction(v);
}

void tg_viewer_go_to(tg_viewer *v, int end)
{
    tg_viewer_go_inside(v);
    v->view.at = end ? last_position(v) : 0, v->view.look_back = 0;
    tg_viewer_changed(v);
    tg_viewer_say(v, end ? "End position" : "Start position");
}

void tg_viewer_fly(tg_viewer *v, double seconds)
{
    double d = v->fly_speed * seconds * (v->view.look_back ? -1 : 1);
    double at = v->view.at + d, end = last_position(v);
    if (at <= 0 || at >= end) {
        at = at <= 0 ? 0 : end;
        v->flying = 0;
        char msg[64];
        snprintf(msg, sizeof msg, "Flight ended at the end of the %s", way_name(v));
        tg_viewer_say(v, msg);
    }
    v->view.at = at;
    tg_viewer_changed(v);
}
