/* 3dgen explain: pixels' journeys through the pipeline.
 *
 * The frame is rendered once by tg_render_main with a probe on each pixel
 * asked about, so the fragment numbers (snapped vertices, edge functions,
 * weights, depth, the depth test, the colour) are those the renderer used,
 * recorded by the fragment stage itself. The vertices of the winning
 * triangle are then run through the same vertex-stage functions (position,
 * lighting with its terms, divide and viewport, snap) to show every
 * coordinate system in turn. The story of each pixel is printed as text
 * (explain_text.c) or JSON (explain_json.c). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explain.h"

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

/* The wall run holding triangle tri, or path_count (tg_tube.path_triangles). */
static size_t run_of(const tg_tube *t, size_t tri)
{
    for (size_t r = 0; r < t->path_count; r++)
        if (tri >= t->path_triangles[r] && tri < t->path_triangles[r + 1]) return r;
    return t->path_count;
}

/* Segment `segment` of run `run` as the path's (0-based) and its segment
 * counted from the path's first ring kept, with the rows of the file it
 * was made from (resampling and rounded corners make them other than its
 * number; junctions leave rings out), 1-based in the path, into p. */
static void place_segment(const tg_tube *t, const tg_centreline *line, size_t run, size_t segment, pixel_story *p)
{
    size_t path = t->run_path[run], first = run;
    while (first > 0 && t->run_path[first - 1] == path) first--;
    p->path = path;
    p->segment = segment + t->run_ring[run] - t->run_ring[first] - (run - first);  /* a run's rings, less the joins between */
    size_t ring = t->run_ring[run] + segment;
    for (int i = 0; i < 2 && t->ring_rows; i++) p->rows[i] = t->ring_rows[ring + (size_t)i] - line->paths[path].first + 1;
}

/* A cap's triangle: which end of which path, and its side (the strips of
 * two triangles a side between its rings, then the fan of one a side). */
static void locate_cap(const tg_tube *t, const tg_centreline *line, size_t tri, pixel_story *p)
{
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i], *wall = &t->chunks[c->cap_wall];
        if (!c->cap || tri < c->first_triangle || tri >= c->first_triangle + c->triangle_count) continue;
        size_t k = tri - c->first_triangle, n = (size_t)t->sides, strips = 2 * n * (size_t)(c->cap_rings - 1);
        size_t run = run_of(t, wall->first_triangle);
        p->cap = c->cap;
        place_segment(t, line, run, (wall->first_triangle - t->path_triangles[run]) / (2 * n) + (c->cap == 2 ? (size_t)wall->segments - 1 : 0), p);
        p->side = k < strips ? (k % (2 * n)) / 2 : k - strips;
    }
}

/* A junction piece's triangle: the tree node it joins at (1-based, 0 if none). */
static size_t junction_of(const tg_tube *t, size_t tri)
{
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->junction && tri >= c->first_triangle && tri < c->first_triangle + c->triangle_count) return c->junction;
    }
    return 0;
}

/* The name of p's junction node, as 3dgen info lists it. */
static void name_junction(const tg_centreline *line, pixel_story *p)
{
    tg_tree tree;
    tg_error err;
    snprintf(p->junction_name, sizeof p->junction_name, "node %zu", p->junction);
    if (tg_tree_build(line, "", &tree, &err) != 0) return;
    if (p->junction - 1 < tree.node_count) snprintf(p->junction_name, sizeof p->junction_name, "%s", tree.nodes[p->junction - 1].name);
    tg_tree_free(&tree);
}

/* Where a mesh triangle sits in the tube. */
static void locate(const tg_tube *t, const tg_centreline *line, size_t tri, pixel_story *p)
{
    size_t joins_end = t->wall_triangles + t->cap_triangles + t->join_triangles;
    p->mark = tri >= joins_end;
    p->path = p->segment = p->side = p->rows[0] = p->rows[1] = 0;
    p->junction = 0;
    if (p->mark) return;
    if (tri >= t->wall_triangles + t->cap_triangles) {
        p->junction = junction_of(t, tri);
        name_junction(line, p);
        return;
    }
    if (tri >= t->wall_triangles) {
        locate_cap(t, line, tri, p);
        return;
    }
    size_t run = run_of(t, tri), k = tri - t->path_triangles[run], per = 2 * (size_t)t->sides;
    place_segment(t, line, run, k / per, p);
    p->side = (k % per) / 2;
}

/* The start of the sides s[0..2] of a ring of n, going round (they may
 * straddle side 0), and in *span how far they reach from it. */
static size_t first_side(const size_t s[3], size_t n, size_t *span)
{
    for (int c = 0; c < 3; c++) {
        size_t reach = 0;
        for (int j = 0; j < 3; j++) {
            size_t d = (s[j] + n - s[c]) % n;
            reach = d > reach ? d : reach;
        }
        if (reach <= n / 2) {
            *span = reach;
            return s[c];
        }
    }
    *span = 0;
    return s[0];
}

/* A triangle of a cap or a mark drawn from the frame's mesh: the tube's
 * triangle with the same corners (a mark, or a cap at full detail), else
 * the first of its chunk's that has its first corner. */
static size_t copied_triangle(const tg_tube *t, const uint32_t v[3])
{
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->first_triangle < t->wall_triangles || v[0] < c->first_vertex || v[0] >= c->first_vertex + c->vertex_count) continue;
        size_t touching = SIZE_MAX;
        for (size_t k = c->first_triangle; k < c->first_triangle + c->triangle_count; k++) {
            const uint32_t *idx = t->indices + 3 * k;
            if (idx[0] == v[0] && idx[1] == v[1] && idx[2] == v[2]) return k;
            if (touching == SIZE_MAX && (idx[0] == v[0] || idx[1] == v[0] || idx[2] == v[0])) touching = k;
        }
        if (touching != SIZE_MAX) return touching;
    }
    return t->triangle_count;  /* not found: told as a mark, the mesh's last part */
}

/* Where a triangle drawn at the level of detail sits, from the tube
 * vertices its corners copy (ring v / sides, side v % sides on the wall,
 * whose rings share their vertices); *tri becomes the tube triangle at its
 * first segment and side, (a, b, c) of that quad if two corners are on
 * the lower ring, else (a, c, d). */
static void locate_coarse(const tg_tube *t, const tg_centreline *line, const uint32_t v[3], size_t *tri, pixel_story *p)
{
    size_t n = (size_t)t->sides, ring[3], side[3], low = SIZE_MAX, high = 0, on_low = 0;
    if (v[0] >= t->ring_count * n || v[1] >= t->ring_count * n || v[2] >= t->ring_count * n) {
        *tri = copied_triangle(t, v);
        locate(t, line, *tri, p);
        return;
    }
    for (int j = 0; j < 3; j++) {
        ring[j] = v[j] / n, side[j] = v[j] % n;
        low = ring[j] < low ? ring[j] : low, high = ring[j] > high ? ring[j] : high;
    }
    for (int j = 0; j < 3; j++) on_low += ring[j] == low;
    size_t run = 0;
    while (run + 1 < t->path_count && t->run_ring[run + 1] <= low) run++;
    size_t start = first_side(side, n, &p->side_span);
    *tri = t->path_triangles[run] + 2 * ((low - t->run_ring[run]) * n + start) + (on_low == 2 ? 0 : 1);
    locate(t, line, *tri, p);
    p->segment_span = high - low;
    if (t->ring_rows) p->rows[1] = t->ring_rows[high] - line->paths[t->run_path[run]].first + 1;
}

static int final_record(const tg_probe *p)
{
    int last = -1;
    for (int i = 0; i < p->count; i++)
        if (p->record[i].passed) last = i;
    return last;
}

static void tell_pixel(tg_context *ctx, const tg_scene *s, const tg_probe *probe, pixel_story *p)
{
    memset(p, 0, sizeof *p);
    p->probe = probe;
    p->written = tg_framebuffer_pixel(ctx->fb, probe->x, probe->row);
    p->winner = final_record(probe);
    p->r = p->winner >= 0 ? &probe->record[p->winner] : NULL;
    if (!p->r) return;
    size_t tri = p->r->primitive;
    p->coarse = p->r->coarse;
    if (p->coarse) locate_coarse(s->tube, s->line, p->r->vertex, &tri, p);
    if (p->junction) p->coarse = 0;  /* a junction's piece is drawn whole: the triangle is the tube's own */
    const uint32_t *idx = p->coarse ? p->r->vertex : s->tube->mesh.indices + 3 * tri;
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    for (int i = 0; i < 3; i++) {
        tell_vertex(ctx, &s->tube->mesh, idx[i], &p->v[i]);
        p->planes |= tg_outcode(&planes, &p->v[i].clip);
    }
    if (!p->coarse) locate(s->tube, s->line, tri, p);
    p->triangle = tri;
}

/* The report of one followed pixel, from its records. */
static void report_pixel(tg_context *ctx, const tg_scene *s, const tg_probe *probe, int json, FILE *out)
{
    pixel_story p;
    tell_pixel(ctx, s, probe, &p);
    if (json) tg_explain_json(out, ctx, s, &p);
    else tg_explain_text(out, ctx, s, &p);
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
    tg_probes probes = {.primitive = 0, .clipping = 0, .pixel = NULL, .count = 0, .slot = NULL};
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
