/* The thesis program's cameras (program-facts.md, "Camera and windows";
 * thesis sections 4.4.2 to 4.4.5).
 *
 * Internal: the eye at row k, aiming at row k+1, up (0, 1, 1); the arrow
 * keys step k. Back swaps eye and aim. A fractional k (flythrough) moves the
 * eye and the aim along the centreline between rows. The rows are a path's,
 * or a route's through the network (3dgen/tree.h), whose rows run on from
 * one path into the next at a junction.
 * External: the aim at the middle of the centres' bounding box, up (0,1,0),
 * and the eye in front of, behind, left or right of the model.
 *
 * The thesis's external distances suit its models of about 10 units; the
 * default preset instead frames the model's bounding sphere from the same
 * four sides (tg_style_camera), so a model in metres or micrometres, or one
 * with no height, is seen whole. With another axis up (--up), every camera
 * is the one of the model turned so that axis points where y does
 * (up_axis.c).
 */
#include "3dgen/scene.h"

#include <float.h>
#include <math.h>

tg_scene tg_scene_make(const tg_centreline *line, const tg_tube *tube)
{
    tg_scene s = {
        .line = line,
        .tube = tube,
        .centres = tg_centreline_bounds(line),
        .sphere_centre = tg_v3(0, 0, 0),
        .sphere_radius = 0,
    };
    const tg_bounds *b = tube ? &tube->bounds : &s.centres;
    double lo[3] = {b->min.x, b->min.y, b->min.z}, hi[3] = {b->max.x, b->max.y, b->max.z};
    double centre[3], reach = 0, shift = 0;
    for (int k = 0; k < 3; k++) {
        double half = (hi[k] - lo[k]) / 2;
        centre[k] = lo[k] + half;
        reach += half * half;
    }
    s.sphere_centre = tg_v3((float)centre[0], (float)centre[1], (float)centre[2]);
    /* The centre rounded to float moves by shift; the radius grows by it so
     * that every vertex stays inside. */
    double moved[3] = {s.sphere_centre.x - centre[0], s.sphere_centre.y - centre[1], s.sphere_centre.z - centre[2]};
    for (int k = 0; k < 3; k++) shift += moved[k] * moved[k];
    s.sphere_radius = sqrt(reach) + sqrt(shift);
    return s;
}

tg_view tg_view_start(void)
{
    tg_view v = {0};
    v.kind = TG_VIEW_INTERNAL;
    v.zoom = 1.0;
    v.fovy = 90.0;
    v.up = tg_v3(0, 1, 1);
    return v;
}

static tg_vec3 row_point(const tg_row *r) { return tg_v3((float)r->x, (float)r->y, (float)r->z); }

size_t tg_view_rows(const tg_scene *s, const tg_view *v) { return v->route ? v->route->row_count : s->line->paths[v->path].count; }

/* Row k of the internal eye's way: of its route, or of its path. */
static const tg_row *way_row(const tg_scene *s, const tg_view *v, size_t k)
{
    return &s->line->rows[v->route ? tg_route_row(v->route, s->line, k) : s->line->paths[v->path].first + k];
}

/* The centreline of the eye's way at fractional row u, clamped to its ends. */
static tg_vec3 way_point(const tg_scene *s, const tg_view *v, double u)
{
    size_t count = tg_view_rows(s, v);
    double last = (double)(count - 1);
    if (u < 0) u = 0;
    if (u > last) u = last;
    size_t i = (size_t)floor(u);
    if (i >= count - 1) return row_point(way_row(s, v, count - 1));
    double f = u - (double)i;
    tg_vec3 a = row_point(way_row(s, v, i)), b = row_point(way_row(s, v, i + 1));
    if (f == 0.0) return a;
    return tg_v3((float)(a.x + f * (b.x - a.x)), (float)(a.y + f * (b.y - a.y)), (float)(a.z + f * (b.z - a.z)));
}

size_t tg_view_row(const tg_scene *s, const tg_view *v)
{
    size_t k = (size_t)floor(v->at);
    return v->route ? tg_route_row(v->route, s->line, k) : s->line->paths[v->path].first + k;
}

static tg_vec3 mid(const tg_bounds *b)
{
    return tg_v3((b->min.x + b->max.x) / 2, (b->min.y + b->max.y) / 2, (b->min.z + b->max.z) / 2);
}

/* The thesis's placement, worked out in its frame (y up) and turned into
 * the world whose up is the view's (up_axis.c). */
static tg_camera external_camera(const tg_scene *s, const tg_view *v)
{
    tg_bounds b = tg_up_bounds_from_world(v->up_axis, s->centres);
    tg_vec3 m = mid(&b);
    float back_off = (b.max.y - b.min.y) / 2 + 2;
    float side = 1.5f * fabsf(m.y - b.max.y);
    tg_camera c = {m, m, tg_v3(0, 1, 0)};
    switch (v->kind) {
    case TG_VIEW_FRONT: c.eye = tg_v3(m.x, m.y, b.min.z - back_off); break;
    case TG_VIEW_BACK: c.eye = tg_v3(m.x, m.y, b.max.z + back_off); break;
    case TG_VIEW_LEFT: c.eye = tg_v3(m.x + side, m.y, m.z); break;
    default: c.eye = tg_v3(m.x - side, m.y, m.z); break;
    }
    return (tg_camera){tg_up_to_world(v->up_axis, c.eye), tg_up_to_world(v->up_axis, c.aim), tg_up_to_world(v->up_axis, c.up)};
}

/* The thesis's four sides: the direction from the model to the eye. */
static tg_vec3 external_side(tg_view_kind kind)
{
    switch (kind) {
    case TG_VIEW_FRONT: return tg_v3(0, 0, -1);
    case TG_VIEW_BACK: return tg_v3(0, 0, 1);
    case TG_VIEW_LEFT: return tg_v3(1, 0, 0);
    default: return tg_v3(-1, 0, 0);
    }
}

/* The whole bounding sphere in view: at distance D its silhouette's half
 * angle is asin(R / D), so D = margin R / sin(h) for the narrower half field
 * of view h (before zoom; zooming in then crops, as a lens would). */
#define FRAME_MARGIN 1.05
static tg_camera framed_camera(const tg_scene *s, const tg_view *v, double aspect)
{
    double half = v->fovy / 2.0;
    double t = tg_sin_deg(half) / tg_cos_deg(half);
    if (aspect < 1) t *= aspect;
    double distance = FRAME_MARGIN * s->sphere_radius * sqrt(1 + t * t) / t;
    tg_vec3 m = s->sphere_centre, side = tg_up_to_world(v->up_axis, external_side(v->kind));
    tg_camera c = {m, m, tg_up_to_world(v->up_axis, tg_v3(0, 1, 0))};
    c.eye = tg_v3((float)(m.x + side.x * distance), (float)(m.y + side.y * distance), (float)(m.z + side.z * distance));
    return c;
}

tg_camera tg_style_camera(const tg_scene *s, const tg_view *v, const tg_style *st, double aspect)
{
    int external = v->kind != TG_VIEW_INTERNAL && v->kind != TG_VIEW_CUSTOM;
    if (!st->fit_camera || !external) return tg_view_camera(s, v);
    return framed_camera(s, v, aspect);
}

int tg_camera_eye_at_aim(tg_camera c)
{
    /* gluLookAt normalises aim - eye in float: a length whose square is
     * below FLT_MIN has no direction left. */
    tg_vec3 f = tg_v3_sub(c.aim, c.eye);
    return !(tg_v3_dot(f, f) >= FLT_MIN);
}

int tg_camera_up_along_view(tg_camera c)
{
    /* In double, so the test itself neither underflows nor rounds. */
    double f[3] = {(double)c.aim.x - c.eye.x, (double)c.aim.y - c.eye.y, (double)c.aim.z - c.eye.z};
    double u[3] = {c.up.x, c.up.y, c.up.z};
    double x[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]};
    double ff = f[0] * f[0] + f[1] * f[1] + f[2] * f[2], uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    double xx = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    /* sin^2 of the angle between them, against sin^2(0.01 degrees). */
    return !(uu > 0) || xx <= 3.0462e-8 * ff * uu;
}

/* Looking around: the view direction turned by yaw about the camera's up
 * and by pitch about its right-hand axis, at the same distance. */
static tg_vec3 turned_aim(const tg_camera *c, const double turn[2])
{
    tg_vec3 f = tg_v3_sub(c->aim, c->eye);
    float length = tg_v3_length(f);
    tg_vec3 d = tg_v3_normalize(f);
    tg_vec3 right = tg_v3_normalize(tg_v3_cross(d, c->up));
    tg_vec3 up = tg_v3_cross(right, d);
    float cy = (float)tg_cos_deg(turn[0]), sy = (float)tg_sin_deg(turn[0]);
    float cp = (float)tg_cos_deg(turn[1]), sp = (float)tg_sin_deg(turn[1]);
    tg_vec3 yawed = tg_v3_add(tg_v3_scale(d, cy), tg_v3_scale(right, -sy));
    tg_vec3 dir = tg_v3_add(tg_v3_scale(yawed, cp), tg_v3_scale(up, sp));
    return tg_v3_add(c->eye, tg_v3_scale(dir, length));
}

tg_camera tg_view_camera(const tg_scene *s, const tg_view *v)
{
    tg_camera c;
    switch (v->kind) {
    case TG_VIEW_INTERNAL:
        c.eye = way_point(s, v, v->at);
        c.aim = way_point(s, v, v->at + 1.0);
        c.up = tg_up_to_world(v->up_axis, tg_v3(0, 1, 1));
        if (v->look_back) {
            tg_vec3 t = c.eye;
            c.eye = c.aim;
            c.aim = t;
        }
        break;
    case TG_VIEW_CUSTOM:
        c.eye = v->eye, c.aim = v->aim, c.up = v->up;
        break;
    default:
        c = external_camera(s, v);
    }
    if (v->kind == TG_VIEW_INTERNAL && (v->turn[0] != 0 || v->turn[1] != 0)) c.aim = turned_aim(&c, v->turn);
    /* gluLookAt is undefined when up is parallel to the view direction; the
     * thesis data never does that, other paths may. */
    tg_vec3 f = tg_v3_sub(c.aim, c.eye);
    tg_vec3 side = tg_v3_cross(f, c.up);
    if (tg_v3_dot(side, side) <= 1e-12f * tg_v3_dot(f, f) * tg_v3_dot(c.up, c.up)) {
        c.up = fabsf(f.y) < fabsf(f.x) ? tg_v3(0, 1, 0) : tg_v3(1, 0, 0);
        if (tg_v3_length(tg_v3_cross(f, c.up)) == 0) c.up = tg_v3(0, 0, 1);
    }
    return c;
}
