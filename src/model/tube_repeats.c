/* Chunks that repeat an earlier one (tg_chunk.repeats): the same
 * triangles at the same place, bit for bit (a path going back and forth
 * over itself). Drawn after the chunk it repeats, every fragment of such a
 * chunk fails the depth test (GL_LESS at equal depth), so the scene leaves
 * it out.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

static int same_triangles(const tg_tube *t, const tg_chunk *a, const tg_chunk *b)
{
    if (a->vertex_count != b->vertex_count || a->triangle_count != b->triangle_count) return 0;
    if (memcmp(t->positions + 3 * a->first_vertex, t->positions + 3 * b->first_vertex, 3 * a->vertex_count * sizeof(float)) != 0)
        return 0;
    const uint32_t *ia = t->indices + 3 * a->first_triangle, *ib = t->indices + 3 * b->first_triangle;
    for (size_t k = 0; k < 3 * a->triangle_count; k++)
        if (ia[k] - a->first_vertex != ib[k] - b->first_vertex) return 0;
    return 1;
}

/* A chunk's key: its sphere and sizes, which equal chunks share. */
static uint64_t chunk_key(const tg_chunk *c)
{
    float f[4] = {c->centre.x, c->centre.y, c->centre.z, c->radius};
    uint32_t bits[4];
    memcpy(bits, f, sizeof bits);
    uint64_t h = 1469598103934665603u;  /* FNV-1a over the words */
    for (int i = 0; i < 4; i++) h = (h ^ bits[i]) * 1099511628211u;
    h = (h ^ (uint64_t)c->vertex_count) * 1099511628211u;
    return (h ^ (uint64_t)c->triangle_count) * 1099511628211u;
}

/* Chunks are looked up by key in an open-addressed table; candidates are
 * compared in full, so a shared key never marks different chunks. Without
 * memory for the table nothing is marked, which only costs time. */
void tg_chunks_mark_repeats(tg_tube *t)
{
    size_t slots = 16;
    while (slots < 2 * t->chunk_count) slots *= 2;
    size_t *table = calloc(slots, sizeof *table);  /* chunk index + 1; 0 empty */
    if (!table) return;
    for (size_t i = 0; i < t->chunk_count; i++) {
        tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles) continue;  /* the marks' chunk */
        size_t s = (size_t)(chunk_key(c) & (slots - 1));
        for (; table[s]; s = (s + 1) & (slots - 1))
            if (same_triangles(t, &t->chunks[table[s] - 1], c)) break;
        if (table[s]) c->repeats = 1;
        else table[s] = i + 1;
    }
    free(table);
}
