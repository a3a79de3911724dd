/* The caps (tg_chunk.cap) at the level of detail.
 *
 * A cap's first ring is its end ring's vertices, the same positions and
 * normals, and the wall draws that ring with the side step of its chunk
 * (lod_mesh.c: a path's first and last rings take their chunk's own step).
 * A cap drawn with all its sides beside a coarser ring would leave slivers
 * open between the ring's chords and the cap's rim, through which the
 * inside shows; so each cap is drawn with the side step of the chunk it
 * closes (tg_chunk.cap_wall): every step-th vertex of each of its rings,
 * the strips and the fan as the mesh has them (src/model/tube_caps.c), and
 * its rim is then the very vertices the wall's ring is drawn with. Its
 * dome's rings, seen by no other chunk, open no crack. With a step of 1
 * these are the mesh's own triangles, in the same order. */
#include <string.h>

#include "lod.h"

static size_t cap_step(const tg_chunk *c, const lod_detail *details) { return (size_t)details[c->cap_wall].side_step; }

void tg_cap_coarse_size(const tg_tube *t, const tg_chunk *c, const lod_detail *details, size_t *vertices, size_t *triangles)
{
    size_t per_ring = (size_t)t->sides / cap_step(c, details), rings = (size_t)c->cap_rings;
    *vertices = rings * per_ring + 1;
    *triangles = (rings - 1) * 2 * per_ring + per_ring;
}

/* Tube vertex `from` to frame vertex `to`. */
static void copy_vertex(frame_mesh *f, const tg_mesh *m, size_t from, size_t to)
{
    tg_frame_source(f, from, to);
    memcpy(f->positions + 3 * to, m->positions + 3 * from, 3 * sizeof(float));
    if (f->normals) memcpy(f->normals + 3 * to, m->normals + 3 * from, 3 * sizeof(float));
    if (f->colors) memcpy(f->colors + 4 * to, m->colors + 4 * from, 4 * sizeof(float));
}

/* Triangle (a, b, c) of the frame mesh, or (a, c, b) for a first ring's cap (reversed). */
static void cap_triangle(frame_mesh *f, int reversed, size_t a, size_t b, size_t c)
{
    uint32_t *o = f->indices + 3 * f->triangles++;
    o[0] = (uint32_t)a, o[1] = (uint32_t)(reversed ? c : b), o[2] = (uint32_t)(reversed ? b : c);
}

int tg_draw_cap_coarse(tg_context *ctx, const tg_tube *t, const tg_chunk *c, const lod_detail *details, frame_mesh *f)
{
    size_t n = (size_t)t->sides, step = cap_step(c, details), per_ring = n / step, rings = (size_t)c->cap_rings;
    size_t v0 = f->vertices, t0 = f->triangles;
    for (size_t j = 0; j < rings; j++)
        for (size_t k = 0; k < per_ring; k++) copy_vertex(f, &t->mesh, c->first_vertex + j * n + k * step, v0 + j * per_ring + k);
    size_t apex = v0 + rings * per_ring;
    copy_vertex(f, &t->mesh, c->first_vertex + rings * n, apex);
    f->vertices = apex + 1;
    int reversed = c->cap == 1;
    for (size_t j = 0; j + 1 < rings; j++)
        for (size_t k = 0; k < per_ring; k++) {
            size_t k1 = k + 1 == per_ring ? 0 : k + 1, a = v0 + j * per_ring + k, b = v0 + j * per_ring + k1;
            cap_triangle(f, reversed, a, b, b + per_ring);
            cap_triangle(f, reversed, a, b + per_ring, a + per_ring);
        }
    size_t last = v0 + (rings - 1) * per_ring;
    for (size_t k = 0; k < per_ring; k++) cap_triangle(f, reversed, last + k, last + (k + 1 == per_ring ? 0 : k + 1), apex);
    return tg_draw_mesh_part(ctx, &f->mesh, v0, f->vertices - v0, t0, f->triangles - t0);
}
