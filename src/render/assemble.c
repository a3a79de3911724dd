/* Stage 3: primitive assembly (GL 1.5 specification, 2.6.1).
 *
 * Indexed triangles (GL_TRIANGLES), convex polygons as fans (GL_POLYGON,
 * GL_QUADS) and line segments (GL_LINES). Each primitive is clipped, taken
 * to window coordinates and handed to triangle setup and the rasteriser, or,
 * in the wireframe stage view (glPolygonMode GL_LINE), its clipped outline
 * to the line rasteriser.
 */
#include "pipeline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int tg_is_finite_vertex(const tg_clip_vertex *v)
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
void tg_draw_clip_polygon(tg_context *ctx, const tg_clip_planes *planes, const tg_clip_vertex *v, int n, int provoking)
{
    tg_clip_and_emit(ctx, planes, v, n, provoking, NULL, NULL);
}

void tg_clip_and_emit(tg_context *ctx, const tg_clip_planes *planes, const tg_clip_vertex *v, int n, int provoking,
                      tg_emit_fn emit, void *sink)
{
    for (int i = 0; i < n; i++)
        if (!tg_is_finite_vertex(&v[i])) return;  /* GL leaves this undefined; we draw nothing */
    tg_clip_vertex clipped[TG_MAX_POLY];
    int m = tg_clip_polygon(planes, v, n, clipped);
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
        if (!tg_setup_triangle(ctx, &w[0], &w[i], &w[i + 1], &v[provoking], &t)) continue;
        if (emit) emit(sink, &t);
        else tg_rasterise_triangle(ctx, &t);
    }
}

/* Runs a draw's fill at once; returns the triangles it wrote. */
size_t tg_fill_now(tg_context *ctx, const tg_fill *fill, size_t triangle_count)
{
    size_t written = fill->run(fill->data, fill->job);
    ctx->stats.submitted -= triangle_count - written;  /* counted when submitted */
    return written;
}

/* ---- The reference path (ctx->pipeline == TG_PIPELINE_REFERENCE) ----
 *
 * One triangle at a time, in the order the draw lists them, through the
 * stage files alone: its three vertices through the vertex stage and
 * lighting (vertex.c, light.c), then clipping (clip.c), the viewport
 * (viewport.c), set-up (setup.c), rasterisation (raster.c) and the
 * fragments (fragment.c). No vertex cache, no batch, no wide lanes: the
 * fast path must give the same bits (tests/test_pipeline.c). The mesh
 * draws' entry points (src/render/fast/draw.c) check a draw's ranges and
 * come here when ctx->pipeline asks for this path. */

/* Vertex i of a mesh as the vertex stage takes it (GL's defaults where the
 * mesh has no array). */
static tg_vertex mesh_vertex(const tg_mesh *mesh, size_t i)
{
    tg_vertex v = {tg_v3(0, 0, 0), tg_v3(0, 0, 1), {1, 1, 1, 1}};
    if (mesh->positions) v.position = tg_v3(mesh->positions[3 * i], mesh->positions[3 * i + 1], mesh->positions[3 * i + 2]);
    if (mesh->normals) v.normal = tg_v3(mesh->normals[3 * i], mesh->normals[3 * i + 1], mesh->normals[3 * i + 2]);
    if (mesh->colors) {
        const float *c = mesh->colors + 4 * i;
        v.color = (tg_color){c[0], c[1], c[2], c[3]};
    }
    return v;
}

/* Triangle t of a grid of rings of n vertices from first_vertex, its
 * triangles from first_triangle, formed as tg_draw_grid_part defines them:
 * quad (a, b, c, d) between ring r side k and ring r + 1 is (a, b, c), (a, c, d). */
static void grid_triangle(size_t n, size_t first_vertex, size_t first_triangle, size_t t, uint32_t idx[3])
{
    size_t q = t - first_triangle, r = q / 2 / n, k = q / 2 % n, k1 = k + 1 == n ? 0 : k + 1;
    size_t ring = first_vertex + r * n, next = ring + n;
    size_t a = ring + k, b = ring + k1, c = next + k1, d = next + k;
    idx[0] = (uint32_t)a;
    idx[1] = (uint32_t)(q % 2 ? c : b);
    idx[2] = (uint32_t)(q % 2 ? d : c);
}

static void draw_reference_triangle(tg_context *ctx, const tg_transform *xf, const tg_clip_planes *planes,
                                    const tg_mesh *mesh, const uint32_t idx[3], size_t primitive)
{
    tg_clip_vertex v[3];
    for (int k = 0; k < 3; k++) {
        tg_vertex in = mesh_vertex(mesh, idx[k]);
        tg_vertex_stage(ctx, xf, in.position, in.normal, in.color, &v[k]);
    }
    if (ctx->probe) {
        ctx->probe->primitive = primitive;
        ctx->probe->mesh = mesh;
        ctx->probe->clipping = (tg_outcode(planes, &v[0]) | tg_outcode(planes, &v[1]) | tg_outcode(planes, &v[2])) != 0;
    }
    tg_draw_clip_polygon(ctx, planes, v, 3, 2);  /* GL_TRIANGLES: the last vertex provokes */
}

int tg_draw_part_reference(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                           size_t first_triangle, size_t triangle_count, const tg_fill *fill, tg_grid_shape g)
{
    ctx->stats.submitted += tg_part_submitted(triangle_count, vertex_count, g);
    if (fill) triangle_count = tg_fill_now(ctx, fill, triangle_count);
    tg_transform xf = tg_transform_for(ctx);
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    size_t v_end = first_vertex + vertex_count;
    for (size_t t = first_triangle; t < first_triangle + triangle_count; t++) {
        uint32_t idx[3];
        if (g.sides) grid_triangle(g.sides, first_vertex, first_triangle, t, idx);
        else memcpy(idx, mesh->indices + 3 * t, sizeof idx);
        if (idx[0] < first_vertex || idx[1] < first_vertex || idx[2] < first_vertex || idx[0] >= v_end ||
            idx[1] >= v_end || idx[2] >= v_end || (g.arc.count && tg_grid_left_out(g.arc, g.sides, first_triangle, t)))
            continue;
        draw_reference_triangle(ctx, &xf, &planes, mesh, idx, t);
    }
    return 0;
}

void tg_draw_polygon(tg_context *ctx, const tg_vertex *v, int n)
{
    if (n < 3 || n > TG_MAX_POLY_IN) return;
    tg_transform xf = tg_transform_for(ctx);
    tg_clip_vertex c[TG_MAX_POLY_IN];
    for (int i = 0; i < n; i++) tg_vertex_stage(ctx, &xf, v[i].position, v[i].normal, v[i].color, &c[i]);
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    tg_draw_clip_polygon(ctx, &planes, c, n, 0);  /* GL_POLYGON: the first vertex provokes */
}

void tg_draw_lines(tg_context *ctx, const tg_vertex *v, int n)
{
    tg_transform xf = tg_transform_for(ctx);
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    tg_lighting saved = ctx->lighting;
    ctx->lighting.enabled = 0;  /* lines carry their own colour */
    for (int i = 0; i + 1 < n; i += 2) {
        tg_clip_vertex a, b;
        tg_vertex_stage(ctx, &xf, v[i].position, v[i].normal, v[i].color, &a);
        tg_vertex_stage(ctx, &xf, v[i + 1].position, v[i + 1].normal, v[i + 1].color, &b);
        if (!tg_is_finite_vertex(&a) || !tg_is_finite_vertex(&b) || !tg_clip_line(&planes, &a, &b)) continue;
        if (!(a.v[TG_CLIP_W] > 0.0f) || !(b.v[TG_CLIP_W] > 0.0f)) continue;
        tg_window_vertex wa = tg_to_window(ctx, &a), wb = tg_to_window(ctx, &b);
        tg_rasterise_line(ctx, &wa, &wb);
    }
    ctx->lighting = saved;
}
