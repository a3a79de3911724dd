/* Stage 3: primitive assembly (GL 1.5 specification, 2.6.1).
 *
 * Indexed triangles (GL_TRIANGLES), convex polygons as fans (GL_POLYGON,
 * GL_QUADS) and line segments (GL_LINES). Each primitive is clipped, taken
 * to window coordinates and handed to triangle setup and the rasteriser, or,
 * in the wireframe stage view (glPolygonMode GL_LINE), its clipped outline
 * to the line rasteriser.
 */
#include "pipeline.h"

#include <stdlib.h>

static int is_finite_vertex(const tg_clip_vertex *v)
{
    for (int k = 0; k < TG_VARYINGS; k++)
        if (v->v[k] - v->v[k] != 0.0f) return 0;  /* NaN or infinity */
    return 1;
}

static void draw_outline(tg_context *ctx, const tg_window_vertex *w, int n)
{
    for (int i = 0; i < n; i++) {
        tg_window_vertex a = w[i], b = w[(i + 1) % n];
        tg_rasterise_line(ctx, &a, &b);
    }
}

/* Clip one polygon, then fill it as a fan (0, i, i+1). `provoking` names the
 * vertex whose colour flat shading uses (GL 1.5 Table 2.13). */
void tg_draw_clip_polygon(tg_context *ctx, const tg_clip_vertex *v, int n, int provoking)
{
    for (int i = 0; i < n; i++)
        if (!is_finite_vertex(&v[i])) return;  /* GL leaves this undefined; we draw nothing */
    tg_clip_vertex clipped[TG_MAX_POLY];
    int m = tg_clip_polygon(ctx, v, n, clipped);
    if (m < 3) return;

    tg_window_vertex w[TG_MAX_POLY];
    for (int i = 0; i < m; i++) {
        if (!(clipped[i].v[TG_CLIP_W] > 0.0f)) return;  /* only a degenerate all-zero vertex */
        w[i] = tg_to_window(ctx, &clipped[i]);
    }
    if (ctx->polygon_mode == TG_LINE) {
        draw_outline(ctx, w, m);
        return;
    }
    for (int i = 1; i + 1 < m; i++) {
        tg_triangle t;
        if (tg_setup_triangle(ctx, &w[0], &w[i], &w[i + 1], &v[provoking], &t))
            tg_rasterise_triangle(ctx, &t);
    }
}

static int reserve_scratch(tg_context *ctx, size_t vertices)
{
    size_t need = vertices * sizeof(tg_clip_vertex);
    if (vertices > (size_t)-1 / sizeof(tg_clip_vertex)) return -1;
    if (need <= ctx->scratch.capacity) return 0;
    void *p = realloc(ctx->scratch.data, need);
    if (!p) return -1;
    ctx->scratch.data = p;
    ctx->scratch.capacity = need;
    return 0;
}

static tg_vec3 read3(const float *a, size_t i, tg_vec3 fallback)
{
    return a ? tg_v3(a[3 * i], a[3 * i + 1], a[3 * i + 2]) : fallback;
}

static tg_color read_color(const float *a, size_t i)
{
    tg_color white = {1, 1, 1, 1};
    if (!a) return white;
    tg_color c = {a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]};
    return c;
}

int tg_draw_mesh(tg_context *ctx, const tg_mesh *mesh)
{
    if (reserve_scratch(ctx, mesh->vertex_count) != 0) return -1;
    tg_clip_vertex *out = ctx->scratch.data;
    tg_transform xf = tg_transform_for(ctx);
    for (size_t i = 0; i < mesh->vertex_count; i++)
        tg_vertex_stage(ctx, &xf, read3(mesh->positions, i, tg_v3(0, 0, 0)),
                        read3(mesh->normals, i, tg_v3(0, 0, 1)), read_color(mesh->colors, i), &out[i]);

    for (size_t t = 0; t < mesh->triangle_count; t++) {
        const uint32_t *idx = mesh->indices + 3 * t;
        if (idx[0] >= mesh->vertex_count || idx[1] >= mesh->vertex_count || idx[2] >= mesh->vertex_count)
            continue;
        tg_clip_vertex tri[3] = {out[idx[0]], out[idx[1]], out[idx[2]]};
        tg_draw_clip_polygon(ctx, tri, 3, 2);  /* GL_TRIANGLES: the last vertex provokes */
    }
    return 0;
}

void tg_draw_polygon(tg_context *ctx, const tg_vertex *v, int n)
{
    if (n < 3 || n > TG_MAX_POLY_IN) return;
    tg_transform xf = tg_transform_for(ctx);
    tg_clip_vertex c[TG_MAX_POLY_IN];
    for (int i = 0; i < n; i++) tg_vertex_stage(ctx, &xf, v[i].position, v[i].normal, v[i].color, &c[i]);
    tg_draw_clip_polygon(ctx, c, n, 0);  /* GL_POLYGON: the first vertex provokes */
}

void tg_draw_lines(tg_context *ctx, const tg_vertex *v, int n)
{
    tg_transform xf = tg_transform_for(ctx);
    tg_lighting saved = ctx->lighting;
    ctx->lighting.enabled = 0;  /* lines carry their own colour */
    for (int i = 0; i + 1 < n; i += 2) {
        tg_clip_vertex a, b;
        tg_vertex_stage(ctx, &xf, v[i].position, v[i].normal, v[i].color, &a);
        tg_vertex_stage(ctx, &xf, v[i + 1].position, v[i + 1].normal, v[i + 1].color, &b);
        if (!is_finite_vertex(&a) || !is_finite_vertex(&b) || !tg_clip_line(ctx, &a, &b)) continue;
        if (!(a.v[TG_CLIP_W] > 0.0f) || !(b.v[TG_CLIP_W] > 0.0f)) continue;
        tg_window_vertex wa = tg_to_window(ctx, &a), wb = tg_to_window(ctx, &b);
        tg_rasterise_line(ctx, &wa, &wb);
    }
    ctx->lighting = saved;
}
