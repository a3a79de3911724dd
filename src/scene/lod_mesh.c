/* The frame's own mesh: each chunk drawn at its level of detail
 * (lod_detail.c), its used vertices copied in and its strips written.
 *
 * No cracks: the side counts form a chain N, N/2, ... in which each divides
 * the one before (360, 180, 90, 45), so a coarse ring's vertices are some
 * of the fine ring's, the mesh's own vertices and normals are used as they
 * are, and a ring shared by two chunks takes the coarser of their counts,
 * the finer chunk stitching its first (or last) strip to it. Rings skipped
 * inside a chunk are seen by no other chunk, and its first and last rings
 * are always drawn, so skipping opens no crack either. At full detail
 * the indices are exactly the mesh's own, in the same order. */
#include <stdlib.h>
#include <string.h>

#include "lod.h"

/* Where a chunk's used rings begin in the frame mesh, and their steps. */
#define FAR_VERTICES 4096  /* the most a chunk's far-side marks cover (9 rings of 360 here) */
typedef struct strip_writer {
    frame_mesh *f;
    int n;                                  /* vertices of a full ring */
    size_t base[TG_CHUNK_SEGMENTS + 1];     /* first frame vertex of each used local ring */
    int step[TG_CHUNK_SEGMENTS + 1];        /* its side step */
    const unsigned char *far;               /* NULL, or per frame vertex from base[0] on: on the far side (far_side) */
} strip_writer;

/* Is a quad wholly on the far side, so that with the inner face culled
 * none of its triangles could be drawn? */
static int far_quad(const strip_writer *w, uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    const unsigned char *f = w->far;
    size_t o = w->base[0];
    return f && f[a - o] && f[b - o] && f[c - o] && f[d - o];
}

/* Side k (0 <= k <= n) of local ring `ring`, as a frame vertex. */
static uint32_t at(const strip_writer *w, int ring, int k) { return (uint32_t)(w->base[ring] + (size_t)((k == w->n ? 0 : k) / w->step[ring])); }

static void tri(strip_writer *w, uint32_t a, uint32_t b, uint32_t c)
{
    uint32_t *o = w->f->indices + 3 * w->f->triangles++;
    o[0] = a, o[1] = b, o[2] = c;
}

/* The strip between local rings r and q (q > r: the rings between are
 * skipped), with side steps sa and sb. Winding as the mesh's quads
 * (a, b, c), (a, c, d). */
static void strip(strip_writer *w, int r, int q, int sa, int sb)
{
    int n = w->n;
    if (sa == sb) {  /* the same as at() gives, counted instead of divided: the usual case */
        uint32_t count = (uint32_t)(n / sa), ra = (uint32_t)w->base[r], qa = (uint32_t)w->base[q];
        for (uint32_t j = 0; j < count; j++) {
            uint32_t j1 = j + 1 == count ? 0 : j + 1;
            uint32_t a = ra + j, b = ra + j1, c = qa + j1, d = qa + j;
            if (far_quad(w, a, b, c, d)) continue;
            tri(w, a, b, c);
            tri(w, a, c, d);
        }
    } else if (sa > sb) {  /* ring r coarse: fans from its vertices */
        for (int k = 0; k < n; k += sa) {
            uint32_t c0 = at(w, r, k), c1 = at(w, r, k + sa);
            tri(w, c0, c1, at(w, q, k + sa));
            for (int j = k; j < k + sa; j += sb) tri(w, c0, at(w, q, j + sb), at(w, q, j));
        }
    } else {               /* ring r+1 coarse */
        for (int k = 0; k < n; k += sb) {
            uint32_t d0 = at(w, q, k), d1 = at(w, q, k + sb);
            for (int j = k; j < k + sb; j += sa) tri(w, at(w, r, j), at(w, r, j + sa), d0);
            tri(w, at(w, r, k + sb), d1, d0);
        }
    }
}

static int max_int(int a, int b) { return a > b ? a : b; }

/* The side steps of a chunk's first ring, its inner rings and its last
 * ring: the ends take the coarser of their own and the neighbour's, a
 * junction's port every side. */
typedef struct { int first, inner, last, segments; } ring_steps;

static ring_steps steps_of(const tg_tube *t, size_t i, const lod_detail *details)
{
    const tg_chunk *c = &t->chunks[i];
    int inner = details[i].side_step;
    ring_steps s = {c->first_of_path || i == 0 ? inner : max_int(inner, details[i - 1].side_step), inner,
                    c->last_of_path || i + 1 == t->chunk_count ? inner : max_int(inner, details[i + 1].side_step), c->segments};
    if (c->joined & 1) s.first = 1;  /* a junction's port: as its piece, every side (tg_chunk.joined) */
    if (c->joined & 2) s.last = 1;
    return s;
}

/* The side step of local ring r. */
static int step_at(const ring_steps *s, int r) { return r == 0 ? s->first : (r == s->segments ? s->last : s->inner); }

/* The local rings drawn (0, ring_step, 2 ring_step, ..., segments). */
static int next_ring(const tg_chunk *c, lod_detail d, int r) { return r + d.ring_step < c->segments ? r + d.ring_step : c->segments; }

/* Vertices and triangles chunk i adds to the frame mesh. */
static void chunk_size(const tg_tube *t, size_t i, const lod_detail *details, size_t *vertices, size_t *triangles)
{
    const tg_chunk *c = &t->chunks[i];
    int n = t->sides;
    ring_steps s = steps_of(t, i, details);
    *vertices = (size_t)(n / s.first), *triangles = 0;
    for (int r = 0; r < c->segments; r = next_ring(c, details[i], r)) {
        int q = next_ring(c, details[i], r);
        *vertices += (size_t)(n / step_at(&s, q));
        *triangles += (size_t)(n / step_at(&s, r) + n / step_at(&s, q));
    }
}

/* A wall vertex surely on the far side of the tube from the eye: its
 * outward normal turned from the eye by over FAR_MARGIN (the cosine; some
 * 14 degrees past the silhouette). A quad of four such vertices faces away
 * by more than the few degrees its sides turn, in window space too (the
 * eye on the inner side of its plane), so where the inner face is culled
 * none of its triangles is drawn: leaving them out of the frame mesh
 * spares their set-up, and no pixel changes. */
#define FAR_MARGIN 0.25
static int far_side(const double eye[3], const float *p, const float *n)
{
    double d[3] = {eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]};
    double facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2], d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double n2 = (double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2];
    return facing < 0.0 && facing * facing > FAR_MARGIN * FAR_MARGIN * d2 * n2;
}

/* The used vertices of local ring r, from the tube's copy of every
 * step-th vertex if it has one (read in order), to frame vertex `to`. */
static void copy_ring(const frame_mesh *f, const tg_tube *t, const tg_chunk *c, int r, int step, size_t to)
{
    size_t n = (size_t)t->sides, first = c->first_vertex + (size_t)r * n;  /* a multiple of n, so of step */
    const float *positions = f->tube->positions, *normals = f->tube->normals;
    size_t from = first, stride = (size_t)step;
    for (int j = 0; j < 2; j++)
        if (t->coarse_positions[j] && step == t->coarse_step[j])
            positions = t->coarse_positions[j], normals = t->coarse_normals[j], from = first / (size_t)step, stride = 1;
    /* A ring has one colour (lod_ok: ring colours): read once, not once a vertex. */
    const float *ring_color = f->colors ? f->tube->colors + 4 * first : NULL;
    for (size_t k = 0; k < n; k += (size_t)step, from += stride, to++) {
        if (f->source) f->source[to] = (uint32_t)(first + k);
        memcpy(f->positions + 3 * to, positions + 3 * from, 3 * sizeof(float));
        if (f->normals) memcpy(f->normals + 3 * to, normals + 3 * from, 3 * sizeof(float));
        if (ring_color) memcpy(f->colors + 4 * to, ring_color, 4 * sizeof(float));
    }
}

/* Copies the used vertices of a chunk into its room in the frame mesh and
 * writes its triangles there (a tg_fill: any thread, any order); returns
 * how many (those wholly on the far side left out where the inner face is
 * culled). */
static size_t copy_chunk(void *data, size_t job)
{
    const copy_list *l = data;
    const chunk_copy *cc = &l->copies[job];
    const tg_tube *t = l->t;
    const tg_chunk *c = &t->chunks[cc->chunk];
    int n = t->sides;
    ring_steps s = steps_of(t, cc->chunk, l->details);
    frame_mesh room = *l->f;  /* its counters at the chunk's room: this task's alone */
    room.vertices = cc->v0, room.triangles = cc->t0;
    strip_writer w = {.f = &room, .n = n, .base = {0}, .step = {0}, .far = NULL};
    const lod_detail d = l->details[cc->chunk];
    for (int r = 0;; r = next_ring(c, d, r)) {
        int step = step_at(&s, r);
        w.base[r] = room.vertices, w.step[r] = step;
        copy_ring(&room, t, c, r, step, room.vertices);
        room.vertices += (size_t)(n / step);
        if (r == c->segments) break;
    }
    unsigned char far[FAR_VERTICES];
    size_t used = room.vertices - cc->v0;
    if (cc->inner_culled && used <= FAR_VERTICES && room.normals && !l->reference) {
        for (size_t v = 0; v < used; v++)
            far[v] = (unsigned char)far_side(l->eye, room.positions + 3 * (cc->v0 + v), room.normals + 3 * (cc->v0 + v));
        w.far = far;
    }
    for (int r = 0; r < c->segments; r = next_ring(c, d, r)) {
        int q = next_ring(c, d, r);
        strip(&w, r, q, step_at(&s, r), step_at(&s, q));
    }
    return room.triangles - cc->t0;
}

/* Sets room aside in the frame mesh for chunk i and draws it, the copy
 * being made when the batch is (copy_chunk). */
int tg_draw_chunk_coarse(tg_context *ctx, size_t i, int inner_culled, copy_list *l)
{
    size_t vertices, triangles;
    chunk_size(l->t, i, l->details, &vertices, &triangles);
    frame_mesh *f = l->f;
    size_t job = l->count++;
    l->copies[job] = (chunk_copy){i, f->vertices, f->triangles, inner_culled};
    f->vertices += vertices, f->triangles += triangles;
    tg_fill fill = {copy_chunk, l, job};
    return tg_draw_mesh_part_filled(ctx, &f->mesh, l->copies[job].v0, vertices, l->copies[job].t0, triangles, fill);
}

int tg_draw_chunk_copied(tg_context *ctx, const tg_tube *t, const tg_chunk *c, frame_mesh *f)
{
    size_t v0 = f->vertices, t0 = f->triangles, n = c->vertex_count;
    memcpy(f->positions + 3 * v0, t->mesh.positions + 3 * c->first_vertex, 3 * n * sizeof(float));
    if (f->normals) memcpy(f->normals + 3 * v0, t->mesh.normals + 3 * c->first_vertex, 3 * n * sizeof(float));
    if (f->colors) memcpy(f->colors + 4 * v0, t->mesh.colors + 4 * c->first_vertex, 4 * n * sizeof(float));
    for (size_t i = 0; i < n && f->source; i++) f->source[v0 + i] = (uint32_t)(c->first_vertex + i);
    const uint32_t *from = t->mesh.indices + 3 * c->first_triangle;
    for (size_t i = 0; i < 3 * c->triangle_count; i++)
        f->indices[3 * t0 + i] = (uint32_t)(from[i] - c->first_vertex + v0);
    f->vertices += n, f->triangles += c->triangle_count;
    return tg_draw_mesh_part(ctx, &f->mesh, v0, n, t0, c->triangle_count);
}

/* Room in the frame mesh for every chunk that may be drawn, in the
 * context's caller scratch: kept from frame to frame, so that a frame does
 * not pay for fresh pages. */
int tg_frame_mesh_init(frame_mesh *f, tg_context *ctx, const tg_tube *t, const lod_detail *details, const chunk_order *order,
                       size_t n)
{
    size_t vertices = 0, triangles = 0;
    for (size_t k = 0; k < n; k++) {
        size_t v, tr;
        const tg_chunk *c = &t->chunks[order[k].index];
        if (c->lod_ok) chunk_size(t, order[k].index, details, &v, &tr);
        else if (c->cap) tg_cap_coarse_size(t, c, details, &v, &tr);
        else if (tg_chunk_copied_whole(t, c)) v = c->vertex_count, tr = c->triangle_count;
        else continue;
        vertices += v, triangles += tr;
    }
    memset(f, 0, sizeof *f);
    f->tube = &t->mesh;
    size_t per_vertex = (3 + (t->mesh.normals ? 3 : 0) + (t->mesh.colors ? 4 : 0)) * sizeof(float);
    size_t need = vertices * per_vertex + triangles * 3 * sizeof(uint32_t) + 1;
    tg_scratch *s = tg_caller_scratch(ctx);
    if (!s || tg_scratch_reserve(s, &ctx->allocator, need) != 0) return -1;
    if (ctx->probe && !(f->source = malloc((vertices ? vertices : 1) * sizeof *f->source))) return -1;
    float *next = s->data;
    f->positions = next, next += 3 * vertices;
    if (t->mesh.normals) f->normals = next, next += 3 * vertices;
    if (t->mesh.colors) f->colors = next, next += 4 * vertices;
    f->indices = (uint32_t *)next;  /* floats and uint32_t are both 4 bytes, 4-aligned */
    f->mesh = (tg_mesh){
        .vertex_count = vertices,
        .positions = f->positions,
        .normals = f->normals,
        .colors = f->colors,
        .triangle_count = triangles,
        .indices = f->indices,
    };
    return 0;
}


/* 3dgen explain with the level of detail: a fragment's triangle index is
 * the frame mesh's, which names nothing in the tube (and is reused by the
 * next frame). While the frame mesh is still whole, each record of it is
 * told by the tube vertices its corners copy (bit for bit: positions,
 * normals, and the ring's one colour), for explain to find the tube
 * triangle it stands for. */
void tg_frame_mesh_probes(tg_context *ctx, frame_mesh *f, const tg_tube *t)
{
    const tg_probes *probes = ctx->probe;
    for (size_t i = 0; probes && f->source && i < probes->count; i++)
        for (int k = 0; k < probes->pixel[i].count; k++) {
            tg_fragment_record *r = &probes->pixel[i].record[k];
            if (r->mesh != &f->mesh || r->coarse) continue;
            for (int j = 0; j < 3; j++) r->vertex[j] = f->source[f->indices[3 * r->primitive + (size_t)j]];
            r->mesh = &t->mesh;
            r->coarse = 1;
            r->drawn = r->primitive;
        }
    free(f->source);
    f->source = NULL;
}
