/* What 3dgen info says of an SWC file: its samples, roots, somas (by
 * kind), branches and the samples of each structure type, e.g.
 *   somas:        three-point (balls) 1
 *   types:        soma 3, axon 120, basal dendrite 200, other 4 (types 0, 7) */
#include "swc.h"

#include <stdio.h>

#define SHOWN_TYPES 6  /* the other types named, at most */

typedef struct tally {
    size_t roots, alone, one_point, three_point, several, named[5], others;
    long other[SHOWN_TYPES];  /* the other types seen, ascending */
    int other_count, more;
} tally;

static void note_type(tally *t, long type)
{
    if (type >= 1 && type <= 4) {
        t->named[type]++;
        return;
    }
    t->others++;
    int k = 0;
    while (k < t->other_count && t->other[k] < type) k++;
    if (k < t->other_count && t->other[k] == type) return;
    if (t->other_count == SHOWN_TYPES) {
        t->more = 1;
        return;
    }
    for (int j = t->other_count++; j > k; j--) t->other[j] = t->other[j - 1];
    t->other[k] = type;
}

static tally count(const swc_file *f)
{
    tally t = {0};
    for (size_t i = 0; i < f->count; i++) {
        int root = f->up[i] == SWC_NONE, role = f->role[i];
        t.roots += root;
        t.alone += root && role == SWC_PLAIN && swc_drawn_children(f, i) == 0;
        t.one_point += role == SWC_BALL_ONE;
        t.three_point += role == SWC_BALL_THREE;
        t.several += f->s[i].type == 1 && role == SWC_PLAIN && (root || f->s[f->up[i]].type != 1);
        note_type(&t, f->s[i].type);
    }
    return t;
}

/* "WHAT N" appended to the list in buf (of size bytes, `used` of them
 * taken); the bytes then taken. */
static size_t add(char *buf, size_t size, size_t used, const char *what, size_t n)
{
    if (used >= size) return used;
    int k = snprintf(buf + used, size - used, "%s%s %zu", used ? ", " : "", what, n);
    return k < 0 ? used : used + (size_t)k;
}

static void somas_text(const tally *t, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = 0;
    if (t->one_point) used = add(buf, size, used, "one-point (balls)", t->one_point);
    if (t->three_point) used = add(buf, size, used, "three-point (balls)", t->three_point);
    if (t->several) used = add(buf, size, used, "of several samples (branches)", t->several);
    if (!used) snprintf(buf, size, "none");
}

static void types_text(const tally *t, char *buf, size_t size)
{
    static const char *const NAME[5] = {"", "soma", "axon", "basal dendrite", "apical dendrite"};
    size_t used = 0;
    buf[0] = 0;
    for (int k = 1; k <= 4; k++)
        if (t->named[k]) used = add(buf, size, used, NAME[k], t->named[k]);
    if (!t->others) return;
    used = add(buf, size, used, "other", t->others);
    for (int k = 0; k < t->other_count && used < size; k++)
        used += (size_t)snprintf(buf + used, size - used, "%s%ld", k ? ", " : t->other_count == 1 ? " (type " : " (types ", t->other[k]);
    if (used < size) snprintf(buf + used, size - used, "%s)", t->more ? " and more" : "");
}

void swc_describe(const swc_file *f, size_t branches, tg_polylines *pl)
{
    tally t = count(f);
    char somas[160], types[200], alone[64] = "";
    somas_text(&t, somas, sizeof somas);
    types_text(&t, types, sizeof types);
    if (t.alone) snprintf(alone, sizeof alone, " (%zu alone, not drawn)", t.alone);
    snprintf(pl->details, sizeof pl->details,
             "samples:      %zu\n"
             "roots:        %zu%s\n"
             "somas:        %s\n"
             "branches:     %zu\n"
             "types:        %s\n",
             f->count, t.roots, alone, somas, branches, types);
}
