/* The mesh draws' entry points (tg_draw_mesh, its parts and grids), and
 * the one place where a draw takes its path: the reference path
 * (assemble.c, tg_draw_part_reference) or the fast one, the twins in this
 * folder. The reference files never call the fast ones (make
 * check-layers), so the choice is made here, above both.
 *
 * The fast path adds a draw to the context's batch (batch.c); where the
 * batch cannot be used (fragments watched one at a time: explain, slow
 * motion; outlines; out of memory), it draws one triangle at a time here,
 * each vertex through the vertex cache once (cache.c). Either way it marks
 * the occlusion tiles it writes (occlusion.c).
 *
 * All the memory a context holds is the fast path's (the reference path
 * draws from the stack) or its caller's: tg_context_free is here too. */
#include <stdint.h>
#include <string.h>

#include "mesh_draw.h"

static const tg_grid_shape not_a_grid = {0, 0, 0, {0, 0}};

/* A set-up triangle drawn now, its tiles marked first (tg_emit_fn). */
static void rasterise_marked(void *sink, const tg_triangle *t)
{
    tg_context *ctx = sink;
    tg_occlusion_mark(ctx, t, t->min_row, t->max_row);
    tg_rasterise_triangle(ctx, t);
}

/* A triangle wholly inside the clip volume: set up straight from the cached
 * window positions, and light its vertices only if it covers something.
 * Gives exactly what the clipping path would (clip.c returns such a
 * triangle unchanged). */
static void draw_inside(mesh_draw *d, const uint32_t idx[3])
{
    const screen_vertex *v[3] = {&d->screen[idx[0]], &d->screen[idx[1]], &d->screen[idx[2]]};
    int64_t x[3] = {v[0]->sx, v[1]->sx, v[2]->sx}, y[3] = {v[0]->sy, v[1]->sy, v[2]->sy};
    tg_triangle t;
    int order[3], front;
    if (!tg_setup_geometry(d->ctx, d->ctx->cull, x, y, &t, order, &front)) return;
    int face = front ? TG_FACE_FRONT : TG_FACE_BACK;  /* only the colour that shows */
    for (int k = 0; k < 3; k++)
        if (!tg_cache_light(d, idx[k], face)) return;
    double z[3], inv_w[3];
    for (int k = 0; k < 3; k++) z[k] = d->depth[idx[k]].z, inv_w[k] = d->depth[idx[k]].inv_w;
    tg_set_up_colors(d, &t, idx, z, inv_w, order, front);
    rasterise_marked(d->ctx, &t);
}

static void draw_triangle(mesh_draw *d, const uint32_t idx[3])
{
    for (int k = 0; k < 3; k++)
        if (!tg_cache_has(d, idx[k])) tg_cache_transform(d, idx[k]);
    const screen_vertex *v[3] = {&d->screen[idx[0]], &d->screen[idx[1]], &d->screen[idx[2]]};
    if (d->ctx->probe) {
        d->ctx->probe->primitive = (size_t)(idx - d->mesh->indices) / 3;
        d->ctx->probe->mesh = d->mesh;
        d->ctx->probe->clipping = (v[0]->code | v[1]->code | v[2]->code) != 0;
    }
    if (v[0]->code & v[1]->code & v[2]->code) return;  /* wholly outside one plane */
    if (!(v[0]->code | v[1]->code | v[2]->code) && d->ctx->polygon_mode == TG_FILL) {
        draw_inside(d, idx);
        return;
    }
    tg_clip_vertex tri[3];
    for (int k = 0; k < 3; k++) tg_cache_clip_vertex(d, idx[k], &tri[k]);
    tg_clip_and_emit(d->ctx, &d->planes, tri, 3, 2, rasterise_marked, d->ctx);  /* GL_TRIANGLES: the last vertex provokes */
}

/* The vertex cache's arrays for a draw of mesh; a batch that points into
 * them is drawn first if they are about to move. */
static int begin_draw(mesh_draw *d, tg_context *ctx, const tg_mesh *mesh)
{
    if (tg_cache_must_grow(ctx, mesh->vertex_count)) tg_flush_batch(ctx);
    return tg_begin_draw(d, ctx, mesh);
}

/* The fast path. The vertex stage runs over the whole vertex range first,
 * in blocks (in the batch's phase 0, or here), then the triangles are
 * drawn. */
static int draw_part_fast(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                          size_t first_triangle, size_t triangle_count, const tg_fill *fill, tg_grid_shape g)
{
    /* A vertex is transformed once per draw, or once per batch of draws
     * of the same mesh (and matrices): the cache is indexed by vertex, so
     * another mesh starts a new batch. */
    tg_context_internal *in = ctx->internal;
    if (in && in->batch_open && in->batch_positions != mesh->positions) {
        tg_flush_batch(ctx);
        in->batch_generation = tg_next_generation(ctx);
        in->batch_positions = mesh->positions;
    }
    mesh_draw d;
    if (begin_draw(&d, ctx, mesh) != 0) return -1;
    size_t v_end = first_vertex + vertex_count;
    ctx->stats.submitted += tg_part_submitted(triangle_count, vertex_count, g);
    in = ctx->internal;  /* made by tg_begin_draw */
    d.generation = in->batch_open ? in->batch_generation : tg_next_generation(ctx);
    /* (a grid the batch cannot draw as one, with quads left out: one at a time) */
    if (tg_use_batches(ctx) && (g.batched || !g.arc.count) &&
        (g.batched ? tg_draw_batched_grid(&d, first_vertex, g.sides, vertex_count / g.sides, first_triangle, g.inside, g.arc)
                    : tg_draw_batched(&d, first_triangle, triangle_count, first_vertex, v_end, fill)))
        return 0;
    tg_flush_batch(ctx);  /* what an open batch holds comes first */
    if (fill) triangle_count = tg_fill_now(ctx, fill, triangle_count);
    tg_cache_transform_range(&d, first_vertex, v_end);
    for (size_t t = first_triangle; t < first_triangle + triangle_count; t++) {
        const uint32_t *idx = mesh->indices + 3 * t;
        if (idx[0] < first_vertex || idx[1] < first_vertex || idx[2] < first_vertex || idx[0] >= v_end ||
            idx[1] >= v_end || idx[2] >= v_end || (g.arc.count && tg_grid_left_out(g.arc, g.sides, first_triangle, t)))
            continue;
        draw_triangle(&d, idx);
    }
    return 0;
}

/* Every mesh draw: its ranges checked, then the path it takes. */
static int draw_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                     size_t first_triangle, size_t triangle_count, const tg_fill *fill, tg_grid_shape g)
{
    if (first_vertex > mesh->vertex_count || vertex_count > mesh->vertex_count - first_vertex) return -1;
    if (first_triangle > mesh->triangle_count || triangle_count > mesh->triangle_count - first_triangle) return -1;
    if (ctx->pipeline == TG_PIPELINE_REFERENCE) {
        tg_flush_batch(ctx);  /* a fast draw's batch, if one is open, comes first */
        return tg_draw_part_reference(ctx, mesh, first_vertex, vertex_count, first_triangle, triangle_count, fill, g);
    }
    return draw_part_fast(ctx, mesh, first_vertex, vertex_count, first_triangle, triangle_count, fill, g);
}

int tg_draw_mesh(tg_context *ctx, const tg_mesh *mesh)
{
    return tg_draw_mesh_part(ctx, mesh, 0, mesh->vertex_count, 0, mesh->triangle_count);
}

int tg_draw_mesh_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                      size_t first_triangle, size_t triangle_count)
{
    return draw_part(ctx, mesh, first_vertex, vertex_count, first_triangle, triangle_count, NULL, not_a_grid);
}

static int draw_grid(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, int sides, size_t rings,
                     size_t first_triangle, int inside, tg_quad_arc arc)
{
    if (sides < 3 || rings < 2 || rings > SIZE_MAX / (size_t)sides / 2 || arc.count >= (size_t)sides) return -1;
    size_t n = (size_t)sides;
    arc.first %= n;
    tg_grid_shape g = {n, n <= TG_GRID_MAX_SIDES && mesh->positions, inside, arc};
    return draw_part(ctx, mesh, first_vertex, rings * n, first_triangle, 2 * n * (rings - 1), NULL, g);
}

int tg_draw_grid_part(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, int sides, size_t rings,
                      size_t first_triangle)
{
    return draw_grid(ctx, mesh, first_vertex, sides, rings, first_triangle, 0, (tg_quad_arc){0, 0});
}

int tg_draw_grid_part_bounded(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, int sides, size_t rings,
                              size_t first_triangle, tg_vec3 centre, float radius, tg_quad_arc left_out)
{
    /* Inside, the vertex stage also leaves out the snap's clamp, which the
     * guard band keeps idle unless it or the viewport is set very wide. */
    int inside = tg_window_within_snap_limit(ctx) && tg_sphere_inside(ctx, centre, radius);
    return draw_grid(ctx, mesh, first_vertex, sides, rings, first_triangle, inside, left_out);
}

int tg_draw_mesh_part_filled(tg_context *ctx, const tg_mesh *mesh, size_t first_vertex, size_t vertex_count,
                             size_t first_triangle, size_t triangle_count, tg_fill fill)
{
    return draw_part(ctx, mesh, first_vertex, vertex_count, first_triangle, triangle_count, &fill, not_a_grid);
}

/* The vertex stage's numbers for the determinism checks, by the code the
 * draws use (the vertex cache). */
int tg_probe_vertices(tg_context *ctx, const tg_mesh *mesh, float *clip, int32_t *snapped)
{
    mesh_draw d;
    if (begin_draw(&d, ctx, mesh) != 0) return -1;
    for (size_t i = 0; i < mesh->vertex_count; i++) {
        tg_cache_transform(&d, i);
        tg_clip_vertex c;
        tg_cache_position(&d, i, &c);
        for (int k = 0; k < 4; k++) clip[4 * i + (size_t)k] = c.v[k];
        snapped[2 * i] = d.screen[i].code ? INT32_MIN : d.screen[i].sx;
        snapped[2 * i + 1] = d.screen[i].code ? INT32_MIN : d.screen[i].sy;
    }
    return 0;
}

void tg_context_free(tg_context *ctx)
{
    tg_cache_release(ctx);
    tg_batch_release(ctx);
    tg_occlusion_release(ctx);
    tg_internal_release(ctx);
}
