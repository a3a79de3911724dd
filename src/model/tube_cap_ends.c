/* Which ends of the paths the caps close (tg_tube_options.caps): every
 * first and last row whose centre no other row of the file has. An end at
 * another row's centre is where paths meet (an SWC branch point, a VTK
 * polyline's shared point, VMTK's lines from one inlet) or where a loop
 * closes on itself: a cap there would lie inside the other tube, or face
 * the loop's other end, so those ends stay open. Consecutive rows of a
 * path never share a centre (the parser refuses them), so "another row"
 * needs no exception for an end's neighbour.
 *
 * The ends are put in a hash table by centre (exact coordinates, -0 as 0)
 * and every row looked up in it: the time of one pass over the rows, the
 * memory of the paths' ends only.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

/* splitmix64's finaliser: every input bit moves every output bit, so that
 * coordinates with zero low bits (whole numbers) still spread. */
static uint64_t mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static uint64_t centre_hash(const tg_row *r)
{
    const double xyz[3] = {r->x + 0.0, r->y + 0.0, r->z + 0.0};  /* + 0.0: -0 becomes 0, equal as they compare */
    uint64_t h = 0;
    for (int k = 0; k < 3; k++) {
        uint64_t bits;
        memcpy(&bits, &xyz[k], sizeof bits);
        h = mix(h ^ bits) + (uint64_t)k;
    }
    return h;
}

static int same_centre(const tg_row *a, const tg_row *b) { return a->x == b->x && a->y == b->y && a->z == b->z; }

/* End e (2p: path p's first row, 2p + 1: its last) as a row index. */
static size_t end_row(const tg_centreline *c, size_t e)
{
    const tg_path *p = &c->paths[e / 2];
    return e % 2 ? p->first + p->count - 1 : p->first;
}

typedef struct end_table { size_t *slot; size_t mask; } end_table;  /* slot: end + 1, 0 empty */

static void insert_end(end_table *t, const tg_centreline *c, size_t e)
{
    size_t s = (size_t)centre_hash(&c->rows[end_row(c, e)]) & t->mask;
    while (t->slot[s]) s = (s + 1) & t->mask;
    t->slot[s] = e + 1;
}

/* Marks in junction[] every end that row i, not that end's own row, shares a centre with. */
static void mark_meetings(const end_table *t, const tg_centreline *c, size_t i, unsigned char *junction)
{
    const tg_row *row = &c->rows[i];
    for (size_t s = (size_t)centre_hash(row) & t->mask; t->slot[s]; s = (s + 1) & t->mask) {
        size_t e = t->slot[s] - 1, r = end_row(c, e);
        if (r != i && same_centre(&c->rows[r], row)) junction[e] = 1;
    }
}

int tg_cap_ends_find(const tg_centreline *c, tg_caps caps, cap_ends *out)
{
    memset(out, 0, sizeof *out);
    if (caps == TG_CAPS_OFF || c->path_count == 0) return 0;
    size_t ends = 2 * c->path_count, slots = 16;
    while (slots < 2 * ends) slots *= 2;
    end_table t = {calloc(slots, sizeof *t.slot), slots - 1};
    unsigned char *junction = calloc(ends, 1);
    out->flags = calloc(c->path_count, 1);
    int rc = -1;
    if (!t.slot || !junction || !out->flags) goto cleanup;
    for (size_t e = 0; e < ends; e++) insert_end(&t, c, e);
    for (size_t i = 0; i < c->row_count; i++) mark_meetings(&t, c, i, junction);
    for (size_t e = 0; e < ends; e++)
        if (!junction[e]) out->flags[e / 2] |= (unsigned char)(1u << (e % 2)), out->count++;
    rc = 0;
cleanup:
    free(t.slot);
    free(junction);
    if (rc != 0) tg_cap_ends_free(out);
    return rc;
}

void tg_cap_ends_free(cap_ends *e)
{
    free(e->flags);
    memset(e, 0, sizeof *e);
}
