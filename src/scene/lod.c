/* The tube's chunks drawn (tg_render_chunks): those in view, the wall's
 * nearest first (its caps and the junctions' pieces among it) and the
 * marks last, each at its level of detail
 * (lod_detail.c, copied into the frame's own mesh by lod_mesh.c) or at
 * full detail, where the wall's far side is left out when its inner face
 * is culled (far_arcs.c). Chunks that the depth buffer's summary shows
 * hidden behind the walls already drawn are skipped
 * (src/render/fast/occlusion.c). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "lod.h"

static int nearer_first(const void *pa, const void *pb)
{
    const chunk_order *a = pa, *b = pb;
    if (a->distance != b->distance) return a->distance < b->distance ? -1 : 1;
    return a->index < b->index ? -1 : (a->index > b->index);
}

/* The marks' chunks are drawn after everything else (thesis 5.3.3: the
 * program draws them after the wall). The caps and the junctions' pieces
 * are wall too: sorted with it, so that from inside a soma, whose piece
 * surrounds the eye, the piece is drawn first and hides what lies beyond. */
size_t tg_chunks_in_order(const tg_context *ctx, const tg_tube *t, int winding, chunk_order *order, size_t *wall_chunks)
{
    size_t n = 0, walls;
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (winding && c->winding != winding) continue;
        if (tg_chunk_is_marks(t, c) || !tg_sphere_visible(ctx, c->centre, c->radius)) continue;
        if (c->repeats && ctx->depth_test && ctx->depth_write) continue;  /* hidden by the chunk it repeats */
        tg_vec3 e = tg_mat4_apply_point(&ctx->modelview, c->centre);
        order[n++] = (chunk_order){sqrt((double)e.x * e.x + (double)e.y * e.y + (double)e.z * e.z) - c->radius, i};
    }
    walls = n;
    *wall_chunks = walls;
    qsort(order, walls, sizeof *order, nearer_first);
    for (size_t i = 0; i < t->chunk_count; i++)
        if (tg_chunk_is_marks(t, &t->chunks[i]) && (!winding || t->chunks[i].winding == winding) &&
            tg_sphere_visible(ctx, t->chunks[i].centre, t->chunks[i].radius))
            order[n++] = (chunk_order){0, i};
    return n;
}

/* The eye in the tube's coordinates: -A^-1 t for the modelview's linear
 * part A and translation t, with A^-1 the transpose of the normal matrix
 * (A^-1 transposed). */
static void eye_in_tube(const tg_context *ctx, double eye[3])
{
    tg_mat4 nm = tg_normal_matrix(&ctx->modelview);
    const float *e = nm.m, *m = ctx->modelview.m;
    for (int i = 0; i < 3; i++) eye[i] = -((double)e[4 * i] * m[12] + (double)e[4 * i + 1] * m[13] + (double)e[4 * i + 2] * m[14]);
}

/* One frame's pass over the chunks: what tg_render_chunks allocates, and
 * what its loop keeps. */
typedef struct chunk_pass {
    const tg_tube *t;
    int lod, inside, inner_cull;  /* tg_render_chunks's */
    int winding;                  /* only the chunks of this winding (0: all) */
    /* The reference path draws every chunk in view, and all of each: what
     * the fast path leaves out (chunks hidden by the occlusion summary, the
     * far side's quads) it draws, for the depth test and culling to
     * reject. The level of detail (which rings and sides) and the frustum
     * test stay: they choose what is drawn, not how. */
    int reference;
    lod_detail *details;          /* one per chunk */
    chunk_order *order;           /* the chunks in view, in drawing order */
    chunk_copy *copies;
    tg_quad_arc *arcs;            /* full detail: the far sides left out (NULL with the level of detail) */
    size_t n, walls;              /* chunks in view; the wall's are order[0, walls) */
    frame_mesh f;                 /* with the level of detail */
    size_t next_refresh, seen;    /* occlusion summaries (hidden) */
} chunk_pass;

/* Each chunk's detail, the chunks in view in drawing order, and with the
 * level of detail room for them in the frame mesh: 0, or -1 out of memory. */
static int plan_pass(tg_context *ctx, chunk_pass *p)
{
    tg_lod_details(ctx, p->t, p->lod, p->inside, p->details);
    p->n = tg_chunks_in_order(ctx, p->t, p->winding, p->order, &p->walls);
    return p->lod ? tg_frame_mesh_init(&p->f, ctx, p->t, p->details, p->order, p->n) : 0;
}

/* Whether the k-th chunk in order, c, is hidden by what is drawn. The
 * occlusion summaries are made after every batch drawn (it costs no extra
 * flush) and, from inside, where the walls of the next bend soon hide the
 * rest, also after 4, 8, 16, ... chunks. From outside those extra flushes
 * cost 8-12% at 500x500 and hid no chunk there (at 1920x1080 the front and
 * back views hide as many with the batches' summaries alone). */
static int hidden(tg_context *ctx, chunk_pass *p, size_t k, const tg_chunk *c)
{
    if (k == p->next_refresh) {
        tg_occlusion_refresh(ctx);
        p->next_refresh *= 2;
    } else if (tg_batches_drawn(ctx) != p->seen) {
        tg_occlusion_summarise(ctx);
    }
    p->seen = tg_batches_drawn(ctx);
    return tg_sphere_occluded(ctx, c->centre, c->radius);
}

/* The k-th chunk in order, as its kind and the detail have it drawn. */
static int draw_one(tg_context *ctx, chunk_pass *p, copy_list *copy, size_t k, int inner_culled)
{
    const tg_tube *t = p->t;
    const tg_chunk *c = &t->chunks[p->order[k].index];
    if (p->lod && c->lod_ok) return tg_draw_chunk_coarse(ctx, p->order[k].index, inner_culled, copy);
    if (p->lod && c->cap) return tg_draw_cap_coarse(ctx, t, c, p->details, &p->f);
    if (p->lod && tg_chunk_copied_whole(t, c)) return tg_draw_chunk_copied(ctx, t, c, &p->f);
    if (tg_chunk_is_grid(t, c))
        return tg_draw_grid_part_bounded(ctx, &t->mesh, c->first_vertex, t->sides, (size_t)c->segments + 1, c->first_triangle,
                                         c->centre, c->radius, inner_culled && !p->reference ? p->arcs[k] : (tg_quad_arc){0, 0});
    return tg_draw_mesh_part(ctx, &t->mesh, c->first_vertex, c->vertex_count, c->first_triangle, c->triangle_count);
}

/* The chunks in view, in order, each with the culling its wall allows. */
static int draw_pass(tg_context *ctx, chunk_pass *p)
{
    p->next_refresh = p->inside ? 4 : SIZE_MAX, p->seen = tg_batches_drawn(ctx);
    if (!p->reference) tg_occlusion_begin(ctx);
    /* From outside, with the level of detail, the wall's inner face is
     * not drawn where it could only be hidden (inner_wall.c); the marks
     * keep the caller's culling. */
    const tg_cull_mode own_cull = ctx->cull;
    int way = 0;
    tg_cull_mode wall_cull = p->inner_cull ? tg_inner_wall_cull(ctx, p->t, &way) : TG_CULL_NONE;
    copy_list copy = {.t = p->t, .details = p->details, .f = &p->f, .copies = p->copies, .count = 0, .reference = p->reference};
    eye_in_tube(ctx, copy.eye);
    if (p->arcs && wall_cull != TG_CULL_NONE && !p->reference) tg_far_arcs(ctx, p->t, p->order, p->walls, way, copy.eye, p->arcs);
    if (!p->reference) tg_begin_batch(ctx);
    int rc = 0;
    for (size_t k = 0; k < p->n && rc == 0; k++) {
        const tg_chunk *c = &p->t->chunks[p->order[k].index];
        int inner_culled = wall_cull != TG_CULL_NONE && c->first_triangle < p->t->wall_triangles && c->outward == way;
        ctx->cull = inner_culled ? wall_cull : own_cull;
        if (!p->reference && hidden(ctx, p, k, c)) continue;
        rc = draw_one(ctx, p, &copy, k, inner_culled);
    }
    ctx->cull = own_cull;
    tg_end_batch(ctx);  /* before the frame mesh and the copy list go */
    return rc;
}

int tg_render_chunks(tg_context *ctx, const tg_tube *t, int lod, int inside, int inner_cull)
{
    return tg_render_chunks_winding(ctx, t, lod, inside, inner_cull, 0);
}

int tg_render_chunks_winding(tg_context *ctx, const tg_tube *t, int lod, int inside, int inner_cull, int winding)
{
    size_t slots = t->chunk_count ? t->chunk_count : 1;
    chunk_pass p = {
        .t = t,
        .lod = lod,
        .inside = inside,
        .inner_cull = inner_cull,
        .winding = winding,
        .reference = ctx->pipeline == TG_PIPELINE_REFERENCE,
        .details = malloc(slots * sizeof(lod_detail)),
        .order = malloc(slots * sizeof(chunk_order)),
        .copies = malloc(slots * sizeof(chunk_copy)),
        .arcs = lod ? NULL : malloc(slots * sizeof(tg_quad_arc)),
    };
    int rc = p.details && p.order && p.copies && (lod || p.arcs) ? 0 : -1;
    if (rc == 0) rc = plan_pass(ctx, &p);
    if (rc == 0) rc = draw_pass(ctx, &p);
    if (p.lod) tg_frame_mesh_probes(ctx, &p.f, t);
    free(p.details);
    free(p.order);
    free(p.copies);
    free(p.arcs);
    return rc;
}
