/* 3dgen explain: pixels' journeys through the pipeline.
 *
 * The frame is rendered once by tg_render_main with a probe on each pixel
 * asked about, so the
 * fragment numbers (snapped vertices, edge functions, weights, depth, the
 * depth test, the colour) are those the renderer used, recorded by the
 * fragment stage itself. The vertices of the winning triangle are then run
 * through the same vertex-stage functions (position, lighting with its terms,
 * divide and viewport, snap) to show every coordinate system in turn. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../render/pipeline.h"
#include "3dgen/scene.h"

typedef struct vertex_story {
    size_t index;
    tg_vec3 object, normal, eye, eye_normal;
    tg_clip_vertex clip;
    tg_window_vertex window;
    double ndc[3];
    const char *undefined;   /* why ndc, window and snapped are undefined (w = 0), or NULL */
    int64_t snapped[2];
    tg_light_terms front, back;
    int lit;
} vertex_story;

static const char *PLANE_NAMES[TG_CLIP_PLANES] = {"near", "far", "left", "right", "bottom", "top"};

static tg_vec3 mesh3(const float *a, size_t i) { return tg_v3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); }

static void tell_vertex(tg_context *ctx, const tg_mesh *mesh, size_t index, vertex_story *v)
{
    tg_transform xf = tg_transform_for(ctx);
    v->index = index;
    v->object = mesh3(mesh->positions, index);
    v->normal = mesh->normals ? mesh3(mesh->normals, index) : tg_v3(0, 0, 1);
    v->eye = tg_mat4_apply_point(&xf.modelview, v->object);
    v->eye_normal = tg_mat4_apply_normal(&xf.normal, v->normal);
    if (ctx->normalize) v->eye_normal = tg_v3_normalize(v->eye_normal);
    tg_vertex_position(&xf, v->object, &v->clip);
    v->window = tg_to_window(ctx, &v->clip);
    /* On the eye's plane the divide has no value; the clipper cuts such a
     * vertex away (near plane) before anything uses it. */
    v->undefined = v->clip.v[TG_CLIP_W] == 0.0f ? "w = 0" : NULL;
    for (int i = 0; i < 3; i++) v->ndc[i] = v->clip.v[i] * v->window.inv_w;  /* as tg_to_window divides */
    v->snapped[0] = tg_snap(v->window.x);
    v->snapped[1] = tg_snap(v->window.y);
    const float *c = mesh->colors + 4 * index;
    tg_color colour = {c[0], c[1], c[2], c[3]};
    v->lit = ctx->lighting.enabled && ctx->vertex_output == TG_VERTEX_COLOR;
    if (v->lit) {
        tg_light_vertex_terms(&ctx->lighting, 0, v->eye, v->eye_normal, colour, &v->front);
        tg_light_vertex_terms(&ctx->lighting, 1, v->eye, v->eye_normal, colour, &v->back);
    }
}

/* Where a mesh triangle sits in the tube. */
static void locate(const tg_tube *t, size_t tri, size_t *path, size_t *segment, size_t *side, int *mark)
{
    *mark = tri >= t->wall_triangles;
    *path = *segment = *side = 0;
    if (*mark) return;
    for (size_t p = 0; p < t->path_count; p++)
        if (tri >= t->path_triangles[p] && tri < t->path_triangles[p + 1]) {
            size_t k = tri - t->path_triangles[p], per = 2 * (size_t)t->sides;
            *path = p, *segment = k / per, *side = (k % per) / 2;
        }
}

static int final_record(const tg_probe *p)
{
    int last = -1;
    for (int i = 0; i < p->count; i++)
        if (p->record[i].passed) last = i;
    return last;
}

/* ---- Numbers and strings, as the two formats print them ----
 *
 * Every real number of the report goes through these, so that neither
 * format ever shows inf or nan (which no JSON parser takes, RFC 8259 having
 * no such numbers). A value the pipeline leaves undefined (the divide by w
 * of a vertex on the eye's plane, w = 0, which the clipper replaces before
 * anything uses it) or one that is not finite is printed as
 * "undefined (REASON)" in the text and in JSON as null beside a member
 * NAME_undefined holding the reason. */

/* Why the n values cannot be printed: the caller's cause when it knows
 * they are undefined, else what is wrong with the first one that is not
 * finite; NULL when they are all numbers. */
static const char *undefined_reason(const double *v, int n, const char *cause)
{
    if (cause) return cause;
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return isnan(v[i]) ? "not a number" : "infinite";
    return NULL;
}

/* How the text prints a group of numbers: "(a, b, c)" and the like. */
typedef struct number_style {
    const char *open, *separator, *close;
    int fixed;          /* %.*f, else %.*g */
    int precision;
} number_style;

static const number_style POINT = {"(", ", ", ")", 0, 6};      /* object, eye, clip, ndc */
static const number_style UNIT = {"(", ", ", ")", 1, 4};       /* normals */
static const number_style RGB = {"(", " ", ")", 1, 4};         /* colours */
static const number_style RGBA6 = {"(", " ", ")", 1, 6};

/* The n values in the style, or "undefined (REASON)"; 1 if they were
 * undefined. */
static int text_numbers(FILE *f, const number_style *style, const double *v, int n, const char *cause)
{
    const char *why = undefined_reason(v, n, cause);
    if (why) {
        fprintf(f, "undefined (%s)", why);
        return 1;
    }
    fputs(style->open, f);
    for (int i = 0; i < n; i++)
        fprintf(f, style->fixed ? "%s%.*f" : "%s%.*g", i ? style->separator : "", style->precision, v[i]);
    fputs(style->close, f);
    return 0;
}

static int text_number(FILE *f, double v, int fixed, int precision)
{
    const number_style style = {"", "", "", fixed, precision};
    return text_numbers(f, &style, &v, 1, NULL);
}

static void text_color(FILE *f, const char *label, tg_color c)
{
    const double rgb[3] = {c.r, c.g, c.b};
    fputs(label, f);
    text_numbers(f, &RGB, rgb, 3, NULL);
}

/* A JSON string: quotes, backslashes and control bytes escaped. */
static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\') fprintf(f, "\\%c", *p);
        else if (*p < 0x20 || *p == 0x7f) fprintf(f, "\\u%04x", *p);
        else fputc(*p, f);
    }
    fputc('"', f);
}

/* "name":null,"name_undefined":"REASON" and 1 when the n values cannot be
 * printed; else "name": and 0. */
static int json_member(FILE *f, const char *name, const double *v, int n, const char *cause)
{
    const char *why = undefined_reason(v, n, cause);
    if (!why) {
        fprintf(f, "\"%s\":", name);
        return 0;
    }
    fprintf(f, "\"%s\":null,\"%s_undefined\":", name, name);
    json_string(f, why);
    return 1;
}

/* "name":[a,b,...] with significant digits, or null with its reason. */
static void json_numbers(FILE *f, const char *name, const double *v, int n, int digits, const char *cause)
{
    if (json_member(f, name, v, n, cause)) return;
    fputc('[', f);
    for (int i = 0; i < n; i++) fprintf(f, "%s%.*g", i ? "," : "", digits, v[i]);
    fputc(']', f);
}

static void json_number(FILE *f, const char *name, double v, int digits)
{
    if (!json_member(f, name, &v, 1, NULL)) fprintf(f, "%.*g", digits, v);
}

/* Whole numbers cannot be undefined by themselves, but are when what they
 * come from is (the snapped values of an undefined window position). */
static void json_integers(FILE *f, const char *name, const int64_t *v, int n, const char *cause)
{
    if (cause) {
        fprintf(f, "\"%s\":null,\"%s_undefined\":", name, name);
        json_string(f, cause);
        return;
    }
    fprintf(f, "\"%s\":[", name);
    for (int i = 0; i < n; i++) fprintf(f, "%s%lld", i ? "," : "", (long long)v[i]);
    fputc(']', f);
}

static void json_color(FILE *f, const char *name, tg_color c)
{
    const double rgba[4] = {c.r, c.g, c.b, c.a};
    json_numbers(f, name, rgba, 4, 6, NULL);
}

/* ---- A vertex of the triangle ---- */

static void vec3_values(tg_vec3 a, double out[3]) { out[0] = a.x, out[1] = a.y, out[2] = a.z; }

static void clip_values(const tg_clip_vertex *c, double out[4])
{
    for (int i = 0; i < 4; i++) out[i] = c->v[i];
}

static void text_lighting(FILE *f, const vertex_story *v)
{
    for (int side = 0; side < 2; side++) {
        const tg_light_terms *t = side ? &v->back : &v->front;
        fprintf(f, "    lighting (%s face): ", side ? "back" : "front");
        text_color(f, "emission + ambient ", t->base);
        for (int l = 0; l < t->lights; l++) {
            fprintf(f, "\n      light %d: attenuation ", t->light[l].index);
            text_number(f, t->light[l].attenuation, 1, 4);
            fputs(" spot ", f);
            text_number(f, t->light[l].spot, 1, 4);
            fputs(" N.L ", f);
            text_number(f, t->light[l].n_dot_l, 1, 4);
            fputs(" N.H ", f);
            text_number(f, t->light[l].n_dot_h, 1, 4);
            text_color(f, "  ambient ", t->light[l].ambient);
            text_color(f, " diffuse ", t->light[l].diffuse);
            text_color(f, " specular ", t->light[l].specular);
        }
        text_color(f, "\n      = ", t->result);
        fprintf(f, " clamped to [0,1]\n");
    }
}

static void text_vertex(FILE *f, int i, const vertex_story *v, const tg_context *ctx)
{
    double object[3], normal[3], eye[3], eye_normal[3], clip[4];
    vec3_values(v->object, object), vec3_values(v->normal, normal);
    vec3_values(v->eye, eye), vec3_values(v->eye_normal, eye_normal);
    clip_values(&v->clip, clip);
    fprintf(f, "  vertex %d (mesh vertex %zu)\n", i, v->index);
    fputs("    object   ", f);
    text_numbers(f, &POINT, object, 3, NULL);
    fputs("   normal ", f);
    text_numbers(f, &UNIT, normal, 3, NULL);
    fputs("\n    eye      ", f);
    text_numbers(f, &POINT, eye, 3, NULL);
    fputs("   eye normal ", f);
    text_numbers(f, &UNIT, eye_normal, 3, NULL);
    fputs("\n    clip     ", f);
    text_numbers(f, &POINT, clip, 4, NULL);
    fputs("\n    ndc      ", f);
    text_numbers(f, &POINT, v->ndc, 3, v->undefined);
    /* window x, y up, depth, then the image row the pipeline works in */
    const double window[4] = {v->window.x, (double)ctx->fb->height - v->window.y, v->window.z, v->window.y};
    const number_style XY = {"(", ", ", "", 1, 4}, DEPTH = {", depth ", "", ")", 1, 8}, ROW = {", image row y ", "", "", 1, 4};
    fputs("\n    window   ", f);
    if (!text_numbers(f, &XY, window, 2, v->undefined)) {
        text_numbers(f, &DEPTH, window + 2, 1, NULL);
        text_numbers(f, &ROW, window + 3, 1, NULL);
    }
    fputs("\n    snapped  ", f);
    if (v->undefined) fprintf(f, "undefined (%s)\n", v->undefined);
    else fprintf(f, "(%lld, %lld) in 1/%d pixel\n", (long long)v->snapped[0], (long long)v->snapped[1], TG_SUBPIXEL_ONE);
    if (v->lit) text_lighting(f, v);
}

static void json_lighting(FILE *f, const vertex_story *v)
{
    for (int side = 0; side < 2; side++) {
        const tg_light_terms *t = side ? &v->back : &v->front;
        fprintf(f, ",\"lighting_%s\":{", side ? "back" : "front");
        json_color(f, "emission_plus_ambient", t->base);
        fprintf(f, ",\"lights\":[");
        for (int l = 0; l < t->lights; l++) {
            fprintf(f, "%s{\"light\":%d,", l ? "," : "", t->light[l].index);
            json_number(f, "attenuation", t->light[l].attenuation, 6);
            fputc(',', f);
            json_number(f, "spot", t->light[l].spot, 6);
            fputc(',', f);
            json_number(f, "n_dot_l", t->light[l].n_dot_l, 6);
            fputc(',', f);
            json_number(f, "n_dot_h", t->light[l].n_dot_h, 6);
            fputc(',', f);
            json_color(f, "ambient", t->light[l].ambient);
            fputc(',', f);
            json_color(f, "diffuse", t->light[l].diffuse);
            fputc(',', f);
            json_color(f, "specular", t->light[l].specular);
            fputc('}', f);
        }
        fprintf(f, "],");
        json_color(f, "result", t->result);
        fputc('}', f);
    }
}

static void json_vertex(FILE *f, const vertex_story *v)
{
    double object[3], normal[3], eye[3], clip[4];
    vec3_values(v->object, object), vec3_values(v->normal, normal), vec3_values(v->eye, eye);
    clip_values(&v->clip, clip);
    const double window[3] = {v->window.x, v->window.y, v->window.z};
    fprintf(f, "{\"mesh_vertex\":%zu,", v->index);
    json_numbers(f, "object", object, 3, 9, NULL);
    fputc(',', f);
    json_numbers(f, "normal", normal, 3, 9, NULL);
    fputc(',', f);
    json_numbers(f, "eye", eye, 3, 9, NULL);
    fputc(',', f);
    json_numbers(f, "clip", clip, 4, 9, NULL);
    fputc(',', f);
    json_numbers(f, "ndc", v->ndc, 3, 9, v->undefined);
    fputc(',', f);
    json_numbers(f, "window", window, 3, 9, v->undefined);
    fputc(',', f);
    json_integers(f, "snapped", v->snapped, 2, v->undefined);
    if (v->lit) json_lighting(f, v);
    fputc('}', f);
}

static const char *edge_verdict(const tg_fragment_record *r, int i)
{
    if (r->edge[i] > 0) return "inside";
    if (r->edge[i] < 0) return "outside";
    return r->bias[i] == 0 ? "on the edge, taken: a top or left edge" : "on the edge, left to the neighbour: not top or left";
}

/* ---- One pixel ---- */

/* What the report of one pixel says, gathered from its probe. */
typedef struct pixel_story {
    const tg_probe *probe;
    const uint8_t *written;             /* the RGBA in the framebuffer */
    int winner;                         /* the record that wrote it, or -1 */
    const tg_fragment_record *r;        /* that record, or NULL (the background) */
    vertex_story v[3];
    size_t path, segment, side;
    int mark;
    unsigned planes;                    /* the clip planes the triangle crosses, one bit each */
} pixel_story;

static void tell_pixel(tg_context *ctx, const tg_scene *s, const tg_probe *probe, pixel_story *p)
{
    memset(p, 0, sizeof *p);
    p->probe = probe;
    p->written = tg_framebuffer_pixel(ctx->fb, probe->x, probe->row);
    p->winner = final_record(probe);
    p->r = p->winner >= 0 ? &probe->record[p->winner] : NULL;
    if (!p->r) return;
    const uint32_t *idx = s->tube->mesh.indices + 3 * p->r->primitive;
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    for (int i = 0; i < 3; i++) {
        tell_vertex(ctx, &s->tube->mesh, idx[i], &p->v[i]);
        p->planes |= tg_outcode(&planes, &p->v[i].clip);
    }
    locate(s->tube, p->r->primitive, &p->path, &p->segment, &p->side, &p->mark);
}

static const char *colour_rule(const tg_fragment_record *r)
{
    if (r->flat) return "flat, the provoking vertex's";
    if (r->linear)
        return "Gouraud interpolation linear in screen space (1/w varies too little over this triangle for perspective to move a level)";
    return "perspective-correct Gouraud interpolation (exact at the ends of 8-pixel runs, linear between)";
}

static void text_rasterised(FILE *out, const tg_fragment_record *r)
{
    fprintf(out, "rasterised triangle (snapped, counter-clockwise on the image), twice its area %lld:\n", (long long)r->area2);
    for (int i = 0; i < 3; i++) {
        const double px[2] = {(double)r->x[i] / TG_SUBPIXEL_ONE, (double)r->y[i] / TG_SUBPIXEL_ONE};
        fprintf(out, "  (%lld, %lld) = ", (long long)r->x[i], (long long)r->y[i]);
        text_numbers(out, &UNIT, px, 2, NULL);
        fputs(" px, depth ", out);
        text_number(out, r->vertex_z[i], 1, 8);
        fputs(", 1/w ", out);
        text_number(out, r->vertex_inv_w[i], 0, 6);
        fprintf(out, "%s\n", r->front ? "" : " (back face)");
    }
}

static void text_fragment(FILE *out, const pixel_story *p, int x, int row)
{
    const tg_fragment_record *r = p->r;
    const tg_probe *probe = p->probe;
    fprintf(out, "edge functions at the pixel centre (%lld, %lld):\n", (long long)(x * TG_SUBPIXEL_ONE + TG_SUBPIXEL_ONE / 2),
            (long long)(row * TG_SUBPIXEL_ONE + TG_SUBPIXEL_ONE / 2));
    for (int i = 0; i < 3; i++)
        fprintf(out, "  E%d = %lld (bias %lld): %s\n", i, (long long)r->edge[i], (long long)r->bias[i], edge_verdict(r, i));
    const number_style WEIGHTS = {"", " ", "", 1, 9}, SUM = {" (sum ", "", ")", 1, 12};
    const double sum = r->weight[0] + r->weight[1] + r->weight[2];
    fputs("barycentric weights E_i / area: ", out);
    if (!text_numbers(out, &WEIGHTS, r->weight, 3, NULL)) text_numbers(out, &SUM, &sum, 1, NULL);
    fputs("\ndepth: z = ", out);
    text_number(out, r->z, 1, 9);
    fprintf(out, " -> %u of %u; the buffer held %u: %s (GL_LESS)\n", r->depth, TG_DEPTH_MAX, r->depth_before,
            r->passed ? "passed" : "failed");
    for (int i = 0; i < probe->count; i++)
        if (i != p->winner)
            fprintf(out, "  fragment %d of triangle %zu: depth %u, %s\n", i + 1, probe->record[i].primitive, probe->record[i].depth,
                    probe->record[i].passed ? "passed, later overwritten" : "lost the depth test");
    fprintf(out, "colour: %s of the %s-face vertex colours", colour_rule(r), r->front ? "front" : "back");
    for (int i = 0; i < 3; i++) {
        const double rgb[3] = {r->vertex_color[i][0], r->vertex_color[i][1], r->vertex_color[i][2]};
        fputc(' ', out);
        text_numbers(out, &RGB, rgb, 3, NULL);
    }
    const double rgba[4] = {r->color[0], r->color[1], r->color[2], r->color[3]};
    fputs("\n  = ", out);
    text_numbers(out, &RGBA6, rgba, 4, NULL);
    fputc('\n', out);
}

static void text_report(FILE *out, const tg_context *ctx, const tg_scene *s, const pixel_story *p)
{
    const tg_probe *probe = p->probe;
    const tg_fragment_record *r = p->r;
    int x = probe->x, row = probe->row, width = ctx->fb->width, height = ctx->fb->height;
    const double centre[2] = {x + 0.5, row + 0.5};
    const number_style CENTRE = {"(", ", ", ")", 1, 1};
    fprintf(out, "pixel (%d, %d) from the top-left of a %dx%d image (window pixel (%d, %d), centre at ", x, row, width, height, x,
            height - 1 - row);
    text_numbers(out, &CENTRE, centre, 2, NULL);
    fprintf(out, ")\n%d fragment%s reached it", probe->total, probe->total == 1 ? "" : "s");
    if (!r) {
        fprintf(out, "; none passed the depth test, so it keeps the background.\n");
    } else {
        fprintf(out, "; the last to pass the depth test, number %d, wrote it.\n\n", p->winner + 1);
        if (p->mark) fprintf(out, "triangle %zu of the mesh: a reference mark (thesis 5.3.3)\n", r->primitive);
        else fprintf(out, "triangle %zu of the mesh: path %zu, segment %zu (rows %zu-%zu), side %zu of %d\n", r->primitive,
                     p->path + 1, p->segment + 1, p->segment + 1, p->segment + 2, p->side + 1, s->tube->sides);
        for (int i = 0; i < 3; i++) text_vertex(out, i, &p->v[i], ctx);
        fprintf(out, "clipping: ");
        if (!p->planes) fprintf(out, "none, every vertex inside the near and far planes and the guard band\n");
        else {
            fprintf(out, "the triangle crosses");
            for (int k = 0; k < TG_CLIP_PLANES; k++)
                if (p->planes & (1u << k)) fprintf(out, " %s", PLANE_NAMES[k]);
            fprintf(out, "; this fragment comes from a piece of the clipped polygon, rasterised as:\n");
        }
        text_rasterised(out, r);
        text_fragment(out, p, x, row);
    }
    const uint8_t *px = p->written;
    fprintf(out, "final RGBA written: %u %u %u %u\n", px[0], px[1], px[2], px[3]);
}

static void json_fragment(FILE *out, const pixel_story *p)
{
    const tg_fragment_record *r = p->r;
    fprintf(out, ",\"clipped\":%s,\"clip_planes\":[", p->planes ? "true" : "false");
    int first = 1;
    for (int k = 0; k < TG_CLIP_PLANES; k++)
        if (p->planes & (1u << k)) {
            if (!first) fputc(',', out);
            json_string(out, PLANE_NAMES[k]);
            first = 0;
        }
    fprintf(out, "],\"rasterised\":{\"snapped\":[[%lld,%lld],[%lld,%lld],[%lld,%lld]],\"area2\":%lld,\"front\":%s},",
            (long long)r->x[0], (long long)r->y[0], (long long)r->x[1], (long long)r->y[1], (long long)r->x[2], (long long)r->y[2],
            (long long)r->area2, r->front ? "true" : "false");
    json_integers(out, "edges", r->edge, 3, NULL);
    fputc(',', out);
    json_integers(out, "bias", r->bias, 3, NULL);
    fputc(',', out);
    json_numbers(out, "weights", r->weight, 3, 17, NULL);
    fputs(",\"depth\":{", out);
    json_number(out, "z", r->z, 17);
    fprintf(out, ",\"fixed\":%u,\"stored_before\":%u,\"passed\":%s},\"others\":[", r->depth, r->depth_before,
            r->passed ? "true" : "false");
    first = 1;
    for (int i = 0; i < p->probe->count; i++)
        if (i != p->winner) {
            const tg_fragment_record *o = &p->probe->record[i];
            fprintf(out, "%s{\"triangle\":%zu,\"depth\":%u,\"passed\":%s}", first ? "" : ",", o->primitive, o->depth,
                    o->passed ? "true" : "false");
            first = 0;
        }
    const double rgba[4] = {r->color[0], r->color[1], r->color[2], r->color[3]};
    fputs("],", out);
    json_numbers(out, "color", rgba, 4, 9, NULL);
}

static void json_report(FILE *out, const tg_context *ctx, const tg_scene *s, const pixel_story *p)
{
    const tg_fragment_record *r = p->r;
    fprintf(out, "{\"pixel\":[%d,%d],\"size\":[%d,%d],\"fragments\":%d", p->probe->x, p->probe->row, ctx->fb->width, ctx->fb->height,
            p->probe->total);
    if (r) {
        fprintf(out, ",\"triangle\":%zu,\"mark\":%s,\"path\":%zu,\"segment\":%zu,\"side\":%zu,\"sides\":%d,\"vertices\":[",
                r->primitive, p->mark ? "true" : "false", p->path + 1, p->segment + 1, p->side + 1, s->tube->sides);
        for (int i = 0; i < 3; i++) {
            if (i) fputc(',', out);
            json_vertex(out, &p->v[i]);
        }
        fputc(']', out);
        json_fragment(out, p);
    }
    const uint8_t *px = p->written;
    fprintf(out, ",\"final\":[%u,%u,%u,%u]}", px[0], px[1], px[2], px[3]);
}

/* The report of one followed pixel, from its records. */
static void report_pixel(tg_context *ctx, const tg_scene *s, const tg_probe *probe, int json, FILE *out)
{
    pixel_story p;
    tell_pixel(ctx, s, probe, &p);
    if (json) json_report(out, ctx, s, &p);
    else text_report(out, ctx, s, &p);
}

/* The probes of the n pixels, each followed once however often it is
 * asked for; 0, or -1 out of memory or for a pixel outside the image. */
static int follow_pixels(tg_probes *probes, const tg_pixel *pixels, size_t n, int width, int height)
{
    for (size_t i = 0; i < n; i++)
        if (pixels[i].x < 0 || pixels[i].x >= width || pixels[i].row < 0 || pixels[i].row >= height) return -1;
    probes->pixel = calloc(n, sizeof *probes->pixel);
    probes->slot = calloc((size_t)width * (size_t)height, sizeof *probes->slot);
    if (!probes->pixel || !probes->slot) return -1;
    for (size_t i = 0; i < n; i++) {
        uint32_t *slot = &probes->slot[(size_t)pixels[i].row * (size_t)width + (size_t)pixels[i].x];
        if (*slot) continue;
        tg_probe *p = &probes->pixel[probes->count++];
        p->x = pixels[i].x, p->row = pixels[i].row;
        *slot = (uint32_t)probes->count;
    }
    return 0;
}

int tg_explain(const tg_scene *s, const tg_view *view, const tg_style *style, int width, int height, const tg_pixel *pixels,
               size_t n, int json, FILE *out, tg_executor executor)
{
    tg_framebuffer fb;
    if (tg_framebuffer_init(&fb, width, height) != 0) return -1;
    tg_probes probes = {0, 0, NULL, 0, NULL};
    tg_context ctx;
    tg_context_init(&ctx, &fb);
    ctx.executor = executor;
    ctx.probe = &probes;
    int rc = follow_pixels(&probes, pixels, n, width, height);
    if (rc == 0) rc = tg_render_main(&ctx, s, view, style);
    if (rc == 0) {
        if (json && n > 1) fputs("[\n", out);
        for (size_t i = 0; i < n; i++) {
            const tg_probe *p = &probes.pixel[probes.slot[(size_t)pixels[i].row * (size_t)width + (size_t)pixels[i].x] - 1];
            if (i && !json) fputc('\n', out);  /* a blank line between text reports */
            report_pixel(&ctx, s, p, json, out);
            if (json) fputs(i + 1 < n ? ",\n" : "\n", out);
        }
        if (json && n > 1) fputs("]\n", out);
    }
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    free(probes.pixel);
    free(probes.slot);
    return rc == 0 ? 0 : -1;
}
