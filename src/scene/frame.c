/* One frame of the main window or the layout window.
 *
 * Order as in the thesis's window_display: clear, gluLookAt, place the light
 * at the eye, then the model spin (glRotate X, Y, Z: the light stays with
 * the eye), then the mesh. The stage views change one stage's setting or
 * show one stage's buffer; they never draw by another path. */
#include "3dgen/scene.h"

#include <math.h>

#include "lod.h"

/* gluPerspective with the field of view narrowed by the zoom factor:
 * cot(fov'/2) = zoom * cot(fov/2). */
static tg_mat4 projection(const tg_view *v, double aspect, double n, double f)
{
    double half = v->fovy / 2.0;
    double top = n * tg_sin_deg(half) / tg_cos_deg(half) / (v->zoom > 0 ? v->zoom : 1.0);
    return tg_frustum(-top * aspect, top * aspect, -top, top, n, f);
}

static tg_mat4 model_spin(const tg_view *v)
{
    tg_mat4 m = tg_rotate((float)v->rotate[0], 1, 0, 0);
    m = tg_mat4_mul(m, tg_rotate((float)v->rotate[1], 0, 1, 0));
    return tg_mat4_mul(m, tg_rotate((float)v->rotate[2], 0, 0, 1));
}

/* The smallest tube radius of the rows the internal eye can be nearest:
 * those of the segment it is on and of the next, which it looks along. */
static double radius_at_eye(const tg_scene *s, const tg_view *v)
{
    size_t count = tg_view_rows(s, v);
    size_t first = v->at > 0 ? (size_t)floor(v->at) : 0, last = first + 2;
    if (last > count - 1) last = count - 1;
    double r = -1;
    for (size_t i = first; i <= last; i++) {
        size_t at = v->route ? tg_route_row(v->route, s->line, i) : s->line->paths[v->path].first + i;
        const tg_row *row = &s->line->rows[at];
        double ri = row->minor < row->major ? row->minor : row->major;
        if (r < 0 || ri < r) r = ri;
    }
    return r;
}

/* How much farther than the near plane's depth the frustum's corners are. */
static double corner_factor(const tg_view *v, double aspect)
{
    double half = v->fovy / 2.0;
    double t = tg_sin_deg(half) / tg_cos_deg(half) / (v->zoom > 0 ? v->zoom : 1.0);
    return sqrt(1 + t * t * (1 + aspect * aspect));
}

/* Near and far planes. seed: the thesis's 0.1 and 200, which suit its
 * 10-unit models only. Fitted, so any units give the same image: inside
 * the tube, the wall is at least the tube's radius from the eye, so a near
 * plane whose corners are a quarter of that away never cuts it; outside,
 * the near plane is just short of the model's bounding sphere (centre
 * spun with the model), or a thousandth of its radius with the eye in it;
 * the far plane is just past the sphere. */
static void depth_range(const tg_style *st, const tg_scene *s, const tg_view *v, tg_vec3 eye, double aspect,
                        int inside, double range[2])
{
    if (!st->fit_camera) {
        range[0] = 0.1, range[1] = 200.0;
        return;
    }
    tg_mat4 spin = model_spin(v);
    tg_vec3 centre = tg_mat4_apply_point(&spin, s->sphere_centre);
    double R = s->sphere_radius, corner = corner_factor(v, aspect);
    double dx = (double)centre.x - eye.x, dy = (double)centre.y - eye.y, dz = (double)centre.z - eye.z;
    double distance = sqrt(dx * dx + dy * dy + dz * dz);
    range[1] = (distance + R) * 1.01;
    if (inside) range[0] = 0.25 * radius_at_eye(s, v) / corner;
    else {
        range[0] = 0.9 * (distance - R) / corner;
        if (range[0] < 1e-3 * R) range[0] = 1e-3 * R;
    }
}

/* The facing stage (docs/usage.md): the lighting equation (GL 1.5 spec
 * 2.14.1) with no light, no ambient and no colour material leaves each
 * vertex the emission of its face's material, and with two-sided lighting
 * that is the front material's for a triangle seen from its front and the
 * back material's from its back: white and red, exactly (1 and 0 reach 255
 * and 0 through any interpolation). draw_facing makes the front the outer
 * side. */
static const tg_color FACING_OUTER = {1, 1, 1, 1}, FACING_INNER = {1, 0, 0, 1}, NO_EMISSION = {0, 0, 0, 1};

static void set_lights(tg_context *ctx, const tg_style *st)
{
    tg_lighting *L = &ctx->lighting;
    int facing = st->stage == TG_STAGE_FACING;
    L->enabled = st->stage != TG_STAGE_UNLIT;
    L->color_material = !facing;
    L->two_sided = st->two_sided || facing;
    L->light[0].enabled = !facing;
    L->light[0].ambient = (tg_color){0, 0, 0, 1};
    if (st->preset == TG_PRESET_SEED) {
        L->model_ambient = (tg_color){0.65f, 0.65f, 0.65f, 1};
        L->light[0].diffuse = (tg_color){0.5f, 0.5f, 0.5f, 1};
        L->light[0].specular = (tg_color){0.5f, 0.5f, 0.5f, 1};
    } else {
        L->model_ambient = (tg_color){0.35f, 0.35f, 0.35f, 1};
        L->light[0].diffuse = (tg_color){0.75f, 0.75f, 0.75f, 1};
        L->light[0].specular = (tg_color){0.5f, 0.5f, 0.5f, 1};
    }
    if (facing) L->model_ambient = (tg_color){0, 0, 0, 1};
    for (int side = 0; side < 2; side++) {
        float k = st->specular ? 0.5f : 0.0f;
        L->material[side].specular = (tg_color){k, k, k, 1};
        L->material[side].shininess = st->specular ? 24.0f : 10.0f;
        L->material[side].emission = !facing ? NO_EMISSION : side == 0 ? FACING_OUTER : FACING_INNER;
    }
    /* At the eye: position (0,0,0,1) given with the modelview of gluLookAt. */
    L->light[0].position = (tg_vec4){0, 0, 0, 1};
}

/* The facing stage's draw: GL's front face (glFrontFace) is the outer side
 * of each chunk's wall, counter-clockwise where it winds so seen from
 * outside (tg_chunk.winding, always for the auto geometry) and clockwise
 * where it winds the other way (seed rows running against their angles):
 * a tube of either kind is drawn in one pass, one of both kinds in two,
 * the depth buffer shared. A triangle that folds over (rings that cross)
 * is wound against its chunk and shows the other colour. */
static int draw_facing(tg_context *ctx, const tg_tube *t, const tg_style *st, int inside)
{
    int kinds = 0, rc = 0, own = ctx->front_ccw;
    for (size_t i = 0; i < t->chunk_count; i++) kinds |= t->chunks[i].winding < 0 ? 2 : 1;
    for (int way = 1; way >= -1 && rc == 0; way -= 2) {
        if (kinds && !(kinds & (way > 0 ? 1 : 2))) continue;
        ctx->front_ccw = way > 0;
        rc = tg_render_chunks_winding(ctx, t, st->lod, inside, st->inner_cull && !inside, kinds == 3 ? way : 0);
        if (kinds != 3) break;
    }
    ctx->front_ccw = own;
    return rc;
}

/* Depth stage: the z-buffer as grey, stretched over the range present
 * (near white, far dark); untouched pixels black. */
static void show_depth(tg_framebuffer *fb)
{
    size_t n = (size_t)fb->width * fb->height;
    uint32_t lo = TG_DEPTH_MAX, hi = 0;
    for (size_t i = 0; i < n; i++)
        if (fb->depth[i] != TG_DEPTH_MAX) {
            if (fb->depth[i] < lo) lo = fb->depth[i];
            if (fb->depth[i] > hi) hi = fb->depth[i];
        }
    for (size_t i = 0; i < n; i++) {
        uint8_t g = 0;
        if (fb->depth[i] != TG_DEPTH_MAX) {
            double t = hi > lo ? (double)(fb->depth[i] - lo) / (double)(hi - lo) : 0.0;
            g = (uint8_t)floor(255.0 - 215.0 * t + 0.5);  /* 255 near .. 40 far */
        }
        uint8_t *p = fb->color + 4 * i;
        p[0] = p[1] = p[2] = g;
        p[3] = 255;
    }
}

/* Overdraw stage: fragments per pixel, 0 black, then blue, green, yellow,
 * red, white for 5 or more. */
static void show_overdraw(tg_framebuffer *fb)
{
    static const uint8_t ramp[6][3] = {{0, 0, 0}, {30, 60, 200}, {40, 180, 60}, {230, 210, 40}, {230, 60, 30}, {255, 255, 255}};
    size_t n = (size_t)fb->width * fb->height;
    for (size_t i = 0; i < n; i++) {
        uint32_t k = fb->overdraw[i] > 5 ? 5 : fb->overdraw[i];
        uint8_t *p = fb->color + 4 * i;
        p[0] = ramp[k][0], p[1] = ramp[k][1], p[2] = ramp[k][2], p[3] = 255;
    }
}

static void configure_stage(tg_context *ctx, const tg_style *st)
{
    ctx->polygon_mode = st->stage == TG_STAGE_WIREFRAME ? TG_LINE : TG_FILL;
    ctx->shade = st->stage == TG_STAGE_FLAT ? TG_SHADE_FLAT : TG_SHADE_SMOOTH;
    ctx->vertex_output = st->stage == TG_STAGE_NORMALS ? TG_VERTEX_NORMAL : TG_VERTEX_COLOR;
    ctx->top_left_rule = st->top_left_rule;
}

int tg_render_main(tg_context *ctx, const tg_scene *s, const tg_view *v, const tg_style *st)
{
    tg_framebuffer *fb = ctx->fb;
    if (st->stage == TG_STAGE_OVERDRAW && !fb->overdraw && tg_framebuffer_count_overdraw(fb) != 0) return -1;
    int fixed_black = st->stage == TG_STAGE_WIREFRAME || st->stage == TG_STAGE_FACING;
    tg_color bg = fixed_black ? (tg_color){0, 0, 0, 1} : st->background;
    tg_clear(ctx, bg);
    ctx->stats = (tg_frame_stats){0, 0, 0};
    double aspect = (double)fb->width / fb->height, range[2];
    tg_camera cam = tg_style_camera(s, v, st, aspect);
    /* On the path, unspun: inside the tube (an eye at a row's centre). */
    int inside = v->kind == TG_VIEW_INTERNAL && v->rotate[0] == 0 && v->rotate[1] == 0 && v->rotate[2] == 0;
    depth_range(st, s, v, cam.eye, aspect, inside, range);
    ctx->viewport = (tg_viewport){0, 0, fb->width, fb->height};
    ctx->projection = projection(v, aspect, range[0], range[1]);
    ctx->modelview = tg_look_at(cam.eye, cam.aim, cam.up);
    set_lights(ctx, st);
    ctx->modelview = tg_mat4_mul(ctx->modelview, model_spin(v));
    configure_stage(ctx, st);
    ctx->pipeline = st->pipeline;
    int rc = st->stage == TG_STAGE_FACING ? draw_facing(ctx, s->tube, st, inside)
                                          : tg_render_chunks(ctx, s->tube, st->lod, inside, st->inner_cull && !inside);
    tg_complete_clear(ctx);  /* for a frame with nothing drawn */
    if (st->stage == TG_STAGE_DEPTH) show_depth(fb);
    if (st->stage == TG_STAGE_OVERDRAW) show_overdraw(fb);
    return rc;
}

/* The layout window (program-facts.md, "Camera and windows"): no
 * lighting, black (or the caller's --background), a white line between each pair of row centres and a
 * yellow square at the main camera's eye.
 *
 * seed: exactly the thesis's window_display1. gluPerspective(90, w/h, 0.1,
 * 200), the eye at (mid.x - 1.5 |mid.y - max.y|, mid.y, mid.z) looking at
 * mid with up (0, 1, 0), depth test GL_LESS on, and the square of
 * half-size 0.8 in the YZ plane drawn after the lines. In the External
 * Right view the main eye is this very eye: the square lies in the eye's
 * plane (w = 0) and the clipper removes it whole, as GL does.
 *
 * default: the same, but the eye far enough to show the whole box of the
 * path and the main camera's eye (paths flat in y would put the thesis's
 * eye on the model); paths in 3D (files without the thesis's angle column)
 * are seen from a corner of their box, so that depth shows, with the
 * square facing that eye and drawn over the lines, as a marker should,
 * and nearer than mid it shrinks to keep the size it has at mid on screen.
 *
 * Either, with another axis up (--up x or z): the same of the model turned
 * so that axis points where y does, turned back. */
typedef struct layout_frame {
    tg_vec3 eye, middle, toward;  /* the layout camera, what it looks at, and from that to the eye */
    tg_vec3 up, across;           /* the world's up, and the square's side in the thesis's view */
    double far;
    float half;           /* the square's half-size */
    int oblique, over_lines;
} layout_frame;

static tg_vec3 box_middle(const tg_bounds *b)
{
    return tg_v3((b->min.x + b->max.x) / 2, (b->min.y + b->max.y) / 2, (b->min.z + b->max.z) / 2);
}

/* Worked out in the thesis's frame (y up), the model turned there when
 * another axis is up (--up; up_axis.c). */
static layout_frame layout_frame_in_thesis_axes(const tg_bounds *b, tg_preset preset, tg_vec3 main_eye, int oblique)
{
    tg_vec3 m = box_middle(b);
    double d = 1.5 * fabs(m.y - b->max.y);
    layout_frame f = {
        .eye = tg_v3_add(m, tg_v3((float)-d, 0, 0)),
        .middle = m,
        .toward = tg_v3(-1, 0, 0),
        .up = tg_v3(0, 1, 0),
        .across = tg_v3(0, 0, 1),
        .far = 200,
        .half = 0.8f,
        .oblique = 0,
        .over_lines = 0,
    };
    if (preset == TG_PRESET_SEED) return f;
    double box = tg_v3_length(tg_v3_sub(b->max, m)), reach = 1.2 * box + 0.8;
    double eye = tg_v3_length(tg_v3_sub(main_eye, m));
    if (eye > box) reach += 2.0 * (eye - box);  /* the main eye outside the box: in view, not on the lens */
    if (d < reach) d = reach;
    f.oblique = oblique;
    f.toward = f.oblique ? tg_v3_normalize(tg_v3(-0.75f, 0.45f, 0.5f)) : tg_v3(-1, 0, 0);
    f.eye = tg_v3_add(m, tg_v3_scale(f.toward, (float)d));
    f.far = d > 100 ? 2 * d : 200;
    /* The thesis's 0.8 suits its 10-unit models; larger ones get a marker that stays visible. */
    f.half = reach * 0.04 > 0.8 ? (float)(reach * 0.04) : 0.8f;
    f.over_lines = 1;
    return f;
}

static layout_frame layout_frame_for(const tg_scene *s, const tg_view *v, tg_preset preset, tg_vec3 main_eye)
{
    tg_up up = v->up_axis;
    tg_bounds b = tg_up_bounds_from_world(up, s->centres);
    layout_frame f = layout_frame_in_thesis_axes(&b, preset, tg_up_from_world(up, main_eye), !s->line->has_angle);
    f.eye = tg_up_to_world(up, f.eye), f.middle = tg_up_to_world(up, f.middle), f.toward = tg_up_to_world(up, f.toward);
    f.up = tg_up_to_world(up, f.up), f.across = tg_up_to_world(up, f.across);
    return f;
}

/* The colour of the segment from row j - 1 to row j of path p: the last
 * run's that holds it, else white. */
static tg_color segment_colour(size_t p, size_t j, const tg_layout_run *runs, size_t count)
{
    tg_color colour = {1, 1, 1, 1};
    for (size_t k = 0; k < count; k++)
        if (runs[k].path == p && runs[k].first < j && j <= runs[k].last) colour = runs[k].color;
    return colour;
}

static void draw_centreline(tg_context *ctx, const tg_centreline *c, const tg_layout_run *runs, size_t count)
{
    for (size_t p = 0; p < c->path_count; p++)
        for (size_t i = c->paths[p].first + 1; i < c->paths[p].first + c->paths[p].count; i++) {
            tg_color colour = segment_colour(p, i - c->paths[p].first, runs, count);
            tg_vertex seg[2] = {
                {tg_v3((float)c->rows[i - 1].x, (float)c->rows[i - 1].y, (float)c->rows[i - 1].z), tg_v3(0, 0, 1), colour},
                {tg_v3((float)c->rows[i].x, (float)c->rows[i].y, (float)c->rows[i].z), tg_v3(0, 0, 1), colour},
            };
            tg_draw_lines(ctx, seg, 2);
        }
}

/* The square at e: the thesis's corners (y + 0.8, z - 0.8), (y + 0.8,
 * z + 0.8), (y - 0.8, z + 0.8), (y - 0.8, z - 0.8), or the same across the
 * oblique view. */
static void draw_marker(tg_context *ctx, const layout_frame *f, tg_vec3 e)
{
    const tg_color yellow = {1, 1, 0, 1};
    tg_vec3 across = f->oblique ? tg_v3_normalize(tg_v3_cross(f->toward, f->up)) : f->across;
    tg_vec3 upward = f->oblique ? tg_v3_normalize(tg_v3_cross(across, f->toward)) : f->up;
    float half = f->half;
    if (f->over_lines) {  /* the size it has at mid wherever it is, so a near eye does not hide the path */
        float depth = -tg_v3_dot(tg_v3_sub(e, f->eye), f->toward), mid = tg_v3_length(tg_v3_sub(f->middle, f->eye));
        if (depth > 0 && mid > 0 && depth < mid) half *= depth / mid;
    }
    across = tg_v3_scale(across, half), upward = tg_v3_scale(upward, half);
    tg_vertex q[4] = {
        {tg_v3_sub(tg_v3_add(e, upward), across), f->toward, yellow}, {tg_v3_add(tg_v3_add(e, upward), across), f->toward, yellow},
        {tg_v3_add(tg_v3_sub(e, upward), across), f->toward, yellow}, {tg_v3_sub(tg_v3_sub(e, upward), across), f->toward, yellow},
    };
    int depth_test = ctx->depth_test;
    if (f->over_lines) ctx->depth_test = 0;
    tg_draw_polygon(ctx, q, 4);
    ctx->depth_test = depth_test;
}

void tg_render_layout(tg_context *ctx, const tg_scene *s, const tg_view *v, const tg_style *st, tg_color background)
{
    tg_render_layout_runs(ctx, s, v, st, background, NULL, 0);
}

void tg_render_layout_runs(tg_context *ctx, const tg_scene *s, const tg_view *v, const tg_style *st, tg_color background,
                           const tg_layout_run *runs, size_t count)
{
    tg_framebuffer *fb = ctx->fb;
    tg_framebuffer_clear(fb, background);
    /* Where the main camera is: its style's placement (the main window's
     * shape is not known here; the square one of the thesis is taken). */
    tg_vec3 main_eye = tg_style_camera(s, v, st, 1.0).eye;
    layout_frame f = layout_frame_for(s, v, st->preset, main_eye);
    ctx->viewport = (tg_viewport){0, 0, fb->width, fb->height};
    ctx->projection = tg_perspective(90, (double)fb->width / fb->height, 0.1, f.far);
    ctx->modelview = tg_look_at(f.eye, f.middle, f.up);
    ctx->lighting.enabled = 0;
    ctx->polygon_mode = TG_FILL;
    ctx->shade = TG_SHADE_SMOOTH;
    ctx->vertex_output = TG_VERTEX_COLOR;
    draw_centreline(ctx, s->line, runs, count);
    draw_marker(ctx, &f, main_eye);
}
