/* The trees of an SWC file: each sample's parent found by its number
 * (samples may come before their parents, as the format allows but
 * NeuroMorpho's standard does not), the children of each sample, and the
 * somas.
 *
 * Refused, in this order, each at the first place in the file it shows:
 * a sample number given twice (at the second), a parent that is no sample
 * of the file, and parent links that go round a cycle instead of reaching
 * a root (at the cycle's sample nearest the top of the file). Nothing
 * here is indexed by a sample number, so huge numbers cost nothing. */
#include "swc.h"

#include <stdio.h>
#include <stdlib.h>

typedef struct id_key { long long id; size_t index; } id_key;

static int by_id(const void *a, const void *b)
{
    const id_key *x = a, *y = b;
    if (x->id != y->id) return x->id < y->id ? -1 : 1;
    return x->index < y->index ? -1 : x->index > y->index;
}

/* The sample numbered id in keys (sorted, no repeats); SWC_NONE if none. */
static size_t find_id(const id_key *keys, size_t n, long long id)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (keys[mid].id < id) lo = mid + 1;
        else hi = mid;
    }
    return lo < n && keys[lo].id == id ? keys[lo].index : SWC_NONE;
}

/* The earliest sample that repeats an earlier one's number, if any. */
static int check_repeats(const swc_file *f, const id_key *keys)
{
    size_t worst = SWC_NONE, first = 0;
    for (size_t i = 1; i < f->count; i++)
        if (keys[i].id == keys[i - 1].id && (worst == SWC_NONE || keys[i].index < worst)) worst = keys[i].index, first = keys[i - 1].index;
    if (worst == SWC_NONE) return 0;
    return swc_fail(f, f->s[worst].id_pos, "expected each sample number once, found %lld again (first on line %d)", f->s[worst].id,
                    f->s[first].line);
}

static int find_parents(swc_file *f, const id_key *keys)
{
    for (size_t i = 0; i < f->count; i++) {
        const swc_sample *s = &f->s[i];
        f->up[i] = s->parent == -1 ? SWC_NONE : find_id(keys, f->count, s->parent);
        if (s->parent != -1 && f->up[i] == SWC_NONE)
            return swc_fail(f, s->parent_pos, "expected the parent %lld to be a sample of the file, found no sample %lld", s->parent, s->parent);
    }
    return 0;
}

/* "2 -> 3 -> 2": the cycle from sample i along the parents (shortened). */
static void cycle_text(const swc_file *f, size_t i, char *buf, size_t size)
{
    size_t used = (size_t)snprintf(buf, size, "%lld", f->s[i].id);
    size_t j = f->up[i];
    for (int shown = 0; j != i && used < size; j = f->up[j], shown++) {
        if (shown == 8) {
            used += (size_t)snprintf(buf + used, size - used, " -> ...");
            break;
        }
        used += (size_t)snprintf(buf + used, size - used, " -> %lld", f->s[j].id);
    }
    if (used < size) snprintf(buf + used, size - used, " -> %lld", f->s[i].id);
}

/* Every sample's parents followed up once (state: 0 not yet, 1 on this
 * walk, 2 done); a walk that meets itself has found a cycle. */
static int check_cycles(const swc_file *f)
{
    unsigned char *state = calloc(f->count, 1);
    if (!state) return format_fail(f->err, "%s: expected to find memory for %zu samples, found none", f->name, f->count);
    size_t first = SWC_NONE;  /* the cycle's sample nearest the top of the file */
    for (size_t i = 0; i < f->count; i++) {
        size_t j = i;
        while (j != SWC_NONE && state[j] == 0) state[j] = 1, j = f->up[j];
        if (j != SWC_NONE && state[j] == 1) {
            size_t low = j;
            for (size_t k = f->up[j]; k != j; k = f->up[k]) low = k < low ? k : low;
            if (low < first) first = low;
        }
        for (j = i; j != SWC_NONE && state[j] == 1; j = f->up[j]) state[j] = 2;
    }
    free(state);
    if (first == SWC_NONE) return 0;
    char text[200];
    cycle_text(f, first, text, sizeof text);
    return swc_fail(f, f->s[first].parent_pos, "expected the parents to lead to a root (parent -1), found a cycle: %s", text);
}

/* The children of each sample, in the order of the file: counted at their
 * parents, summed into where each list ends, then placed from the last
 * sample up, each list filling from its end. */
static void list_children(swc_file *f)
{
    size_t n = f->count, sum = 0;
    for (size_t i = 0; i <= n; i++) f->first_child[i] = 0;
    for (size_t i = 0; i < n; i++)
        if (f->up[i] != SWC_NONE) f->first_child[f->up[i]]++;
    for (size_t i = 0; i < n; i++) sum += f->first_child[i], f->first_child[i] = sum;
    f->first_child[n] = sum;
    for (size_t i = n; i-- > 0;)
        if (f->up[i] != SWC_NONE) f->child[--f->first_child[f->up[i]]] = i;
}

int swc_link(swc_file *f)
{
    size_t n = f->count;
    id_key *keys = malloc(n * sizeof *keys);
    f->up = malloc(n * sizeof *f->up);
    f->first_child = malloc((n + 1) * sizeof *f->first_child);
    f->child = malloc((n ? n : 1) * sizeof *f->child);
    f->role = calloc(n, 1);
    int rc = 0;
    if (!keys || !f->up || !f->first_child || !f->child || !f->role)
        rc = format_fail(f->err, "%s: expected to find memory for %zu samples, found none", f->name, n);
    for (size_t i = 0; rc == 0 && i < n; i++) keys[i].id = f->s[i].id, keys[i].index = i;
    if (rc == 0) qsort(keys, n, sizeof *keys, by_id);
    if (rc == 0) rc = check_repeats(f, keys);
    if (rc == 0) rc = find_parents(f, keys);
    free(keys);
    if (rc == 0) rc = check_cycles(f);
    if (rc == 0) list_children(f);
    return rc;
}

size_t swc_drawn_children(const swc_file *f, size_t i)
{
    size_t n = 0;
    for (size_t k = f->first_child[i]; k < f->first_child[i + 1]; k++) n += f->role[f->child[k]] != SWC_IN_BALL;
    return n;
}

static int is_soma(const swc_file *f, size_t i) { return i != SWC_NONE && f->s[i].type == 1; }

/* Within 2% of the soma's radius: NeuroMorpho writes its three-point somas
 * with two decimals, so the outer samples are one radius away up to
 * rounding. */
static int near(double a, double b, double radius) { return a - b <= radius / 50 && b - a <= radius / 50; }

/* NeuroMorpho's three-point soma (NeuroMorpho.Org, "Soma format"): the
 * centre c, and two children of type 1 with no children of their own,
 * with c's x, z and radius and y shifted by minus and plus the radius. */
static int is_three_point(const swc_file *f, size_t c, size_t a, size_t b)
{
    const swc_sample *s = &f->s[c], *p = &f->s[a], *q = &f->s[b];
    double r = s->r;
    if (f->first_child[a] != f->first_child[a + 1] || f->first_child[b] != f->first_child[b + 1]) return 0;
    if (!near(p->x, s->x, r) || !near(p->z, s->z, r) || !near(p->r, r, r)) return 0;
    if (!near(q->x, s->x, r) || !near(q->z, s->z, r) || !near(q->r, r, r)) return 0;
    return (near(p->y, s->y - r, r) && near(q->y, s->y + r, r)) || (near(p->y, s->y + r, r) && near(q->y, s->y - r, r));
}

/* A soma sample with no soma parent is a one-point soma if no child is a
 * soma sample, a three-point soma if its two soma children make one; any
 * other soma (a contour, a stack of cylinders) is drawn as branches. */
void swc_find_somas(swc_file *f)
{
    for (size_t i = 0; i < f->count; i++) {
        if (!is_soma(f, i) || is_soma(f, f->up[i])) continue;
        size_t somas = 0, pair[2] = {0, 0};
        for (size_t k = f->first_child[i]; k < f->first_child[i + 1]; k++)
            if (is_soma(f, f->child[k]) && somas++ < 2) pair[somas - 1] = f->child[k];
        if (somas == 0) {
            f->role[i] = SWC_BALL_ONE;
        } else if (somas == 2 && is_three_point(f, i, pair[0], pair[1])) {
            f->role[i] = SWC_BALL_THREE;
            f->role[pair[0]] = f->role[pair[1]] = SWC_IN_BALL;
        }
    }
}
