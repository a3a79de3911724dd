/* 3dgen explain: one pixel's journey through the pipeline.
 *
 * The frame is rendered by tg_render_main with a probe on the pixel, so the
 * fragment numbers (snapped vertices, edge functions, weights, depth, the
 * depth test, the colour) are those the renderer used, recorded by the
 * fragment stage itself. The vertices of the winning triangle are then run
 * through the same vertex-stage functions (position, lighting with its terms,
 * divide and viewport, snap) to show every coordinate system in turn. */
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

static void print_color(FILE *f, const char *label, tg_color c)
{
    fprintf(f, "%s(%.4f %.4f %.4f)", label, c.r, c.g, c.b);
}

static void text_vertex(FILE *f, int i, const vertex_story *v, const tg_context *ctx)
{
    double iw = v->window.inv_w;
    fprintf(f, "  vertex %d (mesh vertex %zu)\n", i, v->index);
    fprintf(f, "    object   (%.6g, %.6g, %.6g)   normal (%.4f, %.4f, %.4f)\n", v->object.x, v->object.y, v->object.z,
            v->normal.x, v->normal.y, v->normal.z);
    fprintf(f, "    eye      (%.6g, %.6g, %.6g)   eye normal (%.4f, %.4f, %.4f)\n", v->eye.x, v->eye.y, v->eye.z,
            v->eye_normal.x, v->eye_normal.y, v->eye_normal.z);
    fprintf(f, "    clip     (%.6g, %.6g, %.6g, %.6g)\n", v->clip.v[0], v->clip.v[1], v->clip.v[2], v->clip.v[3]);
    fprintf(f, "    ndc      (%.6g, %.6g, %.6g)\n", v->clip.v[0] * iw, v->clip.v[1] * iw, v->clip.v[2] * iw);
    fprintf(f, "    window   (%.4f, %.4f, depth %.8f), image row y %.4f\n", v->window.x,
            (double)ctx->fb->height - v->window.y, v->window.z, v->window.y);
    fprintf(f, "    snapped  (%lld, %lld) in 1/%d pixel\n", (long long)v->snapped[0], (long long)v->snapped[1], TG_SUBPIXEL_ONE);
    if (!v->lit) return;
    for (int side = 0; side < 2; side++) {
        const tg_light_terms *t = side ? &v->back : &v->front;
        fprintf(f, "    lighting (%s face): ", side ? "back" : "front");
        print_color(f, "emission + ambient ", t->base);
        for (int l = 0; l < t->lights; l++) {
            fprintf(f, "\n      light %d: attenuation %.4f spot %.4f N.L %.4f N.H %.4f  ", t->light[l].index,
                    t->light[l].attenuation, t->light[l].spot, t->light[l].n_dot_l, t->light[l].n_dot_h);
            print_color(f, "ambient ", t->light[l].ambient);
            print_color(f, " diffuse ", t->light[l].diffuse);
            print_color(f, " specular ", t->light[l].specular);
        }
        print_color(f, "\n      = ", t->result);
        fprintf(f, " clamped to [0,1]\n");
    }
}

static void json_color(FILE *f, const char *name, tg_color c)
{
    fprintf(f, "\"%s\":[%.6g,%.6g,%.6g,%.6g]", name, c.r, c.g, c.b, c.a);
}

static void json_vertex(FILE *f, const vertex_story *v)
{
    double iw = v->window.inv_w;
    fprintf(f, "{\"mesh_vertex\":%zu,\"object\":[%.9g,%.9g,%.9g],\"normal\":[%.9g,%.9g,%.9g],\"eye\":[%.9g,%.9g,%.9g],"
               "\"clip\":[%.9g,%.9g,%.9g,%.9g],\"ndc\":[%.9g,%.9g,%.9g],\"window\":[%.9g,%.9g,%.9g],\"snapped\":[%lld,%lld]",
            v->index, v->object.x, v->object.y, v->object.z, v->normal.x, v->normal.y, v->normal.z, v->eye.x, v->eye.y,
            v->eye.z, v->clip.v[0], v->clip.v[1], v->clip.v[2], v->clip.v[3], v->clip.v[0] * iw, v->clip.v[1] * iw,
            v->clip.v[2] * iw, v->window.x, v->window.y, v->window.z, (long long)v->snapped[0], (long long)v->snapped[1]);
    if (v->lit) {
        for (int side = 0; side < 2; side++) {
            const tg_light_terms *t = side ? &v->back : &v->front;
            fprintf(f, ",\"lighting_%s\":{", side ? "back" : "front");
            json_color(f, "emission_plus_ambient", t->base);
            fprintf(f, ",\"lights\":[");
            for (int l = 0; l < t->lights; l++) {
                fprintf(f, "%s{\"light\":%d,\"attenuation\":%.6g,\"spot\":%.6g,\"n_dot_l\":%.6g,\"n_dot_h\":%.6g,", l ? "," : "",
                        t->light[l].index, t->light[l].attenuation, t->light[l].spot, t->light[l].n_dot_l, t->light[l].n_dot_h);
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
    fputc('}', f);
}

static const char *edge_verdict(const tg_fragment_record *r, int i)
{
    if (r->edge[i] > 0) return "inside";
    if (r->edge[i] < 0) return "outside";
    return r->bias[i] == 0 ? "on the edge, taken: a top or left edge" : "on the edge, left to the neighbour: not top or left";
}

/* The report of one followed pixel, from its records. */
static void report_pixel(tg_context *ctx, const tg_scene *s, const tg_probe *probe, int json, FILE *out)
{
    int x = probe->x, row = probe->row, width = ctx->fb->width, height = ctx->fb->height;
    const uint8_t *px = tg_framebuffer_pixel(ctx->fb, x, row);
    int k = final_record(probe);
    const tg_fragment_record *r = k >= 0 ? &probe->record[k] : NULL;
    vertex_story v[3];
    size_t path = 0, segment = 0, side = 0;
    int mark = 0;
    unsigned codes[3] = {0, 0, 0};
    if (r) {
        const uint32_t *idx = s->tube->mesh.indices + 3 * r->primitive;
        tg_clip_planes planes;
        tg_clip_planes_for(ctx, &planes);
        for (int i = 0; i < 3; i++) {
            tell_vertex(ctx, &s->tube->mesh, idx[i], &v[i]);
            codes[i] = tg_outcode(&planes, &v[i].clip);
        }
        locate(s->tube, r->primitive, &path, &segment, &side, &mark);
    }
    double cx = x + 0.5, cy = row + 0.5;
    if (!json) {
        fprintf(out, "pixel (%d, %d) from the top-left of a %dx%d image (window pixel (%d, %d), centre at (%.1f, %.1f))\n", x,
                row, width, height, x, height - 1 - row, cx, cy);
        fprintf(out, "%d fragment%s reached it", probe->total, probe->total == 1 ? "" : "s");
        if (!r) {
            fprintf(out, "; none passed the depth test, so it keeps the background.\n");
        } else {
            fprintf(out, "; the last to pass the depth test, number %d, wrote it.\n\n", k + 1);
            if (mark) fprintf(out, "triangle %zu of the mesh: a reference mark (thesis 5.3.3)\n", r->primitive);
            else fprintf(out, "triangle %zu of the mesh: path %zu, segment %zu (rows %zu-%zu), side %zu of %d\n", r->primitive,
                         path + 1, segment + 1, segment + 1, segment + 2, side + 1, s->tube->sides);
            for (int i = 0; i < 3; i++) text_vertex(out, i, &v[i], ctx);
            unsigned any = codes[0] | codes[1] | codes[2];
            fprintf(out, "clipping: ");
            if (!any) fprintf(out, "none, every vertex inside the near and far planes and the guard band\n");
            else {
                fprintf(out, "the triangle crosses");
                for (int p = 0; p < TG_CLIP_PLANES; p++)
                    if (any & (1u << p)) fprintf(out, " %s", PLANE_NAMES[p]);
                fprintf(out, "; this fragment comes from a piece of the clipped polygon, rasterised as:\n");
            }
            fprintf(out, "rasterised triangle (snapped, counter-clockwise on the image), twice its area %lld:\n", (long long)r->area2);
            for (int i = 0; i < 3; i++)
                fprintf(out, "  (%lld, %lld) = (%.4f, %.4f) px, depth %.8f, 1/w %.6g%s\n", (long long)r->x[i], (long long)r->y[i],
                        (double)r->x[i] / TG_SUBPIXEL_ONE, (double)r->y[i] / TG_SUBPIXEL_ONE, r->vertex_z[i], r->vertex_inv_w[i],
                        r->front ? "" : " (back face)");
            fprintf(out, "edge functions at the pixel centre (%lld, %lld):\n", (long long)(x * TG_SUBPIXEL_ONE + TG_SUBPIXEL_ONE / 2),
                    (long long)(row * TG_SUBPIXEL_ONE + TG_SUBPIXEL_ONE / 2));
            for (int i = 0; i < 3; i++)
                fprintf(out, "  E%d = %lld (bias %lld): %s\n", i, (long long)r->edge[i], (long long)r->bias[i], edge_verdict(r, i));
            fprintf(out, "barycentric weights E_i / area: %.9f %.9f %.9f (sum %.12f)\n", r->weight[0], r->weight[1], r->weight[2],
                    r->weight[0] + r->weight[1] + r->weight[2]);
            fprintf(out, "depth: z = %.9f -> %u of %u; the buffer held %u: %s (GL_LESS)\n", r->z, r->depth, TG_DEPTH_MAX,
                    r->depth_before, r->passed ? "passed" : "failed");
            for (int i = 0; i < probe->count; i++)
                if (i != k)
                    fprintf(out, "  fragment %d of triangle %zu: depth %u, %s\n", i + 1, probe->record[i].primitive,
                            probe->record[i].depth, probe->record[i].passed ? "passed, later overwritten" : "lost the depth test");
            fprintf(out, "colour: %s of the %s-face vertex colours (%.4f %.4f %.4f) (%.4f %.4f %.4f) (%.4f %.4f %.4f)\n",
                    r->flat     ? "flat, the provoking vertex's"
                    : r->linear ? "Gouraud interpolation linear in screen space (1/w varies too little over this triangle for perspective to move a level)"
                                : "perspective-correct Gouraud interpolation (exact at the ends of 8-pixel runs, linear between)",
                    r->front ? "front" : "back",
                    r->vertex_color[0][0], r->vertex_color[0][1], r->vertex_color[0][2], r->vertex_color[1][0],
                    r->vertex_color[1][1], r->vertex_color[1][2], r->vertex_color[2][0], r->vertex_color[2][1], r->vertex_color[2][2]);
            fprintf(out, "  = (%.6f %.6f %.6f %.6f)\n", r->color[0], r->color[1], r->color[2], r->color[3]);
        }
        fprintf(out, "final RGBA written: %u %u %u %u\n", px[0], px[1], px[2], px[3]);
    } else {
        fprintf(out, "{\"pixel\":[%d,%d],\"size\":[%d,%d],\"fragments\":%d", x, row, width, height, probe->total);
        if (r) {
            fprintf(out, ",\"triangle\":%zu,\"mark\":%s,\"path\":%zu,\"segment\":%zu,\"side\":%zu,\"sides\":%d,\"vertices\":[",
                    r->primitive, mark ? "true" : "false", path + 1, segment + 1, side + 1, s->tube->sides);
            for (int i = 0; i < 3; i++) {
                if (i) fputc(',', out);
                json_vertex(out, &v[i]);
            }
            fprintf(out, "],\"clipped\":%s,\"clip_planes\":[", (codes[0] | codes[1] | codes[2]) ? "true" : "false");
            int first = 1;
            for (int p = 0; p < TG_CLIP_PLANES; p++)
                if ((codes[0] | codes[1] | codes[2]) & (1u << p)) fprintf(out, "%s\"%s\"", first ? "" : ",", PLANE_NAMES[p]), first = 0;
            fprintf(out, "],\"rasterised\":{\"snapped\":[[%lld,%lld],[%lld,%lld],[%lld,%lld]],\"area2\":%lld,\"front\":%s},",
                    (long long)r->x[0], (long long)r->y[0], (long long)r->x[1], (long long)r->y[1], (long long)r->x[2],
                    (long long)r->y[2], (long long)r->area2, r->front ? "true" : "false");
            fprintf(out, "\"edges\":[%lld,%lld,%lld],\"bias\":[%lld,%lld,%lld],\"weights\":[%.17g,%.17g,%.17g],", (long long)r->edge[0],
                    (long long)r->edge[1], (long long)r->edge[2], (long long)r->bias[0], (long long)r->bias[1], (long long)r->bias[2],
                    r->weight[0], r->weight[1], r->weight[2]);
            fprintf(out, "\"depth\":{\"z\":%.17g,\"fixed\":%u,\"stored_before\":%u,\"passed\":%s},\"others\":[", r->z, r->depth,
                    r->depth_before, r->passed ? "true" : "false");
            first = 1;
            for (int i = 0; i < probe->count; i++)
                if (i != k) {
                    fprintf(out, "%s{\"triangle\":%zu,\"depth\":%u,\"passed\":%s}", first ? "" : ",", probe->record[i].primitive,
                            probe->record[i].depth, probe->record[i].passed ? "true" : "false");
                    first = 0;
                }
            fprintf(out, "],\"color\":[%.9g,%.9g,%.9g,%.9g]", r->color[0], r->color[1], r->color[2], r->color[3]);
        }
        fprintf(out, ",\"final\":[%u,%u,%u,%u]}", px[0], px[1], px[2], px[3]);
    }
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
