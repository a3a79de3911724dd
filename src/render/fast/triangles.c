/* The batch's triangle phases (batch.h) for the parts that are not grids:
 * phase 1 sets up each part's triangles, in order, into its own slots and
 * marks the faces their vertices are wanted lit for; phase 3 clips the few
 * that need it (serial); phase 4 gives each part's set-up triangles their
 * vertices' colours. */
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"

/* ---- phase 1: set-up ---- */

static int in_range(const part *p, const uint32_t idx[3])
{
    for (int k = 0; k < 3; k++)
        if (idx[k] < p->v_first || idx[k] >= p->v_end) return 0;
    return 1;
}

/* Marks the faces a kept triangle's vertices are to be lit for in phase 2:
 * the face it shows, or both when it is clipped (in phase 3). */
static void mark_wanted(mesh_draw *d, const item *it)
{
    for (int k = 0; k < 3; k++)
        for (size_t f = 0; f < 2; f++) {
            if (it->kind == SET_UP && f != (it->front ? 0u : 1u)) continue;
            _Atomic unsigned char *w = &d->wanted[2 * it->idx[k] + f];
            /* a load first: most are wanted already, by a neighbouring triangle */
            if (!atomic_load_explicit(w, memory_order_relaxed)) atomic_store_explicit(w, 1, memory_order_relaxed);
        }
}

size_t tg_batch_set_up_indexed(batch *b, const part *p, item *out)
{
    mesh_draw *d = b->d;
    size_t n = 0;
    for (size_t i = p->first_triangle; i < p->first_triangle + p->count; i++) {
        const uint32_t *idx = b->mesh.indices + 3 * i;
        if (!in_range(p, idx)) continue;
        const screen_vertex *v[3] = {&d->screen[idx[0]], &d->screen[idx[1]], &d->screen[idx[2]]};
        const window_depth *w[3] = {&d->depth[idx[0]], &d->depth[idx[1]], &d->depth[idx[2]]};
        if (tg_batch_set_up_triangle(d, p, idx, v, w, &out[n])) mark_wanted(d, &out[n++]);
    }
    return n;
}

/* ---- phase 3 (serial): clipping ---- */

static int add_piece(batch *b, const tg_triangle *t)
{
    if (b->piece_count == b->piece_capacity) {
        size_t cap = b->piece_capacity ? 2 * b->piece_capacity : 256;
        tg_triangle *p = realloc(b->pieces, cap * sizeof *p);
        if (!p) return -1;
        b->pieces = p;
        b->piece_capacity = cap;
    }
    b->pieces[b->piece_count++] = *t;
    return 0;
}

static void emit_piece(void *sink, const tg_triangle *t) { (void)add_piece(sink, t); }  /* out of memory: a piece is lost */

static void clip_item(batch *b, item *it)
{
    mesh_draw *d = b->d;
    tg_clip_vertex tri[3];
    for (int k = 0; k < 3; k++) tg_cache_clip_vertex(d, it->idx[k], &tri[k]);
    it->piece0 = b->piece_count;
    tg_clip_and_emit(d->ctx, &d->planes, tri, 3, 2, emit_piece, b);  /* GL_TRIANGLES: the last vertex provokes */
    it->pieces = b->piece_count - it->piece0;
}

void tg_batch_clip(batch *b)
{
    tg_context *ctx = b->d->ctx;
    const tg_cull_mode own = ctx->cull;
    for (size_t i = b->first_part; i < b->end_part; i++) {
        const part *p = &b->parts[i];
        ctx->cull = p->cull;  /* set-up of the pieces reads it there; no task runs now */
        for (size_t k = 0; k < p->items; k++)
            if (b->items[p->slot + k].kind == CLIPPED) clip_item(b, &b->items[p->slot + k]);
    }
    ctx->cull = own;
}

/* ---- phase 4: colours ---- */

void tg_batch_colour_part(void *data, size_t task)
{
    batch *b = data;
    mesh_draw *d = b->d;
    part *p = &b->parts[b->first_part + task];
    size_t drawn = 0;  /* counted here, stored once: neighbouring parts share cache lines */
    for (size_t k = 0; k < p->items; k++) {
        item *it = &b->items[p->slot + k];
        if (it->kind == CLIPPED) drawn += it->pieces;
        if (it->kind == READY) drawn++;
        if (it->kind != SET_UP) continue;
        const lit_vertex *v[3] = {&d->lit[it->idx[0]], &d->lit[it->idx[1]], &d->lit[it->idx[2]]};
        int face = it->front ? TG_FACE_FRONT : TG_FACE_BACK;
        if ((v[0]->bad | v[1]->bad | v[2]->bad) & face) {
            it->kind = SKIP;
            continue;
        }
        tg_set_up_colors(d, &it->t, it->idx, it->z, it->inv_w, it->order, it->front);
        drawn++;
    }
    p->drawn = drawn;
    if (b->stripes) tg_batch_count_part(b, b->first_part + task);
}
