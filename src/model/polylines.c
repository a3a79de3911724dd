/* Point-and-cell centrelines (3dgen/polylines.h) turned into paths.
 *
 * Every line cell is one path, except:
 *  - a line soup (every line cell has two points, as SimVascular writes):
 *    the segments are joined through the points they share, a path running
 *    between points where the line ends or branches (a point not shared by
 *    exactly two segments);
 *  - VMTK branch data (a GroupIds cell array, as vmtkbranchextractor
 *    writes): the cells of one group are copies of the same stretch of
 *    vessel on different centrelines (CenterlineIds), so only the first cell
 *    of each group id is kept; Blanking (the bifurcations) is kept like any
 *    other group, as it is still vessel wall;
 *  - VMTK's raw centrelines (no GroupIds): a cell that runs along an
 *    earlier cell from the same first point, as each of vmtkcenterlines'
 *    lines repeats the trunk from the inlet, drops that shared stretch and
 *    starts at the earlier cell's point where they part
 *    (polylines_shared.c), so the trunk is built once and the branch
 *    leaves its middle.
 * Consecutive repeated points of a cell are dropped (a tube needs distinct
 * centres); a cell left with fewer than two points makes no path. A reader
 * may give each point its colour and its line in the file (SWC).
 */
#include "3dgen/polylines.h"

#include "polylines_shared.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The default tube colour (as for text files without colours): Model 2's
 * tissue pink (Appendix B). */
static const float DEFAULT_RGB[3] = {0.977f, 0.507f, 0.608f};

tg_poly_array *tg_polylines_add_array(tg_polylines *pl, int cell, const char *name, size_t name_length, int components, size_t tuples)
{
    tg_poly_array **list = cell ? &pl->cell_arrays : &pl->point_arrays;
    size_t *count = cell ? &pl->cell_array_count : &pl->point_array_count;
    if (components < 1 || (tuples && (size_t)components > ((size_t)-1 / sizeof(double)) / tuples)) return NULL;
    tg_poly_array *bigger = realloc(*list, (*count + 1) * sizeof **list);
    if (!bigger) return NULL;
    *list = bigger;
    tg_poly_array *a = &bigger[*count];
    memset(a, 0, sizeof *a);
    a->values = calloc(tuples ? tuples * (size_t)components : 1, sizeof(double));
    if (!a->values) return NULL;
    if (name_length >= sizeof a->name) name_length = sizeof a->name - 1;
    memcpy(a->name, name, name_length);
    a->components = components;
    a->tuples = tuples;
    (*count)++;
    return a;
}

const tg_poly_array *tg_polylines_find(const tg_polylines *pl, int cell, const char *name)
{
    const tg_poly_array *list = cell ? pl->cell_arrays : pl->point_arrays;
    size_t count = cell ? pl->cell_array_count : pl->point_array_count;
    for (size_t i = 0; i < count; i++)
        if (strcmp(list[i].name, name) == 0) return &list[i];
    return NULL;
}

void tg_polylines_free(tg_polylines *pl)
{
    for (size_t i = 0; i < pl->point_array_count; i++) free(pl->point_arrays[i].values);
    for (size_t i = 0; i < pl->cell_array_count; i++) free(pl->cell_arrays[i].values);
    free(pl->point_arrays);
    free(pl->cell_arrays);
    free(pl->points);
    free(pl->cell_start);
    free(pl->cell_points);
    free(pl->point_rgb);
    free(pl->point_line);
    memset(pl, 0, sizeof *pl);
}

static int fail(tg_error *err, const char *name, const char *fmt, ...)
{
    int n = snprintf(err->message, sizeof err->message, "%s: ", name);
    va_list ap;
    va_start(ap, fmt);
    if (n >= 0 && (size_t)n < sizeof err->message) vsnprintf(err->message + n, sizeof err->message - (size_t)n, fmt, ap);
    va_end(ap);
    return -1;
}

/* "'A', 'B' and 'C'" or "none", for saying which arrays a file has. */
static void array_names(const tg_polylines *pl, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = 0;
    if (pl->point_array_count == 0) {
        snprintf(buf, size, "no point arrays");
        return;
    }
    used += (size_t)snprintf(buf, size, "point arrays ");
    for (size_t i = 0; i < pl->point_array_count && used < size; i++) {
        const char *sep = i == 0 ? "" : i + 1 == pl->point_array_count ? " and " : ", ";
        used += (size_t)snprintf(buf + used, size - used, "%s'%s'", sep, pl->point_arrays[i].name);
    }
}

/* The radius array the options or the VMTK and Slicer names give. */
static int choose_radius(const tg_polylines *pl, const char *name, const tg_polylines_options *opt,
                         const tg_poly_array **radius, tg_polylines_result *res, tg_error *err)
{
    char names[400];
    *radius = NULL;
    if (opt->radius > 0) {
        snprintf(res->radius_from, sizeof res->radius_from, "--radius %g", opt->radius);
        return 0;
    }
    const tg_poly_array *a = NULL;
    if (opt->radius_array) {
        a = tg_polylines_find(pl, 0, opt->radius_array);
        if (!a) {
            array_names(pl, names, sizeof names);
            return fail(err, name, "--radius-array: expected a point array named '%s', found %s", opt->radius_array, names);
        }
    } else {
        a = tg_polylines_find(pl, 0, "MaximumInscribedSphereRadius");
        if (!a) a = tg_polylines_find(pl, 0, "Radius");
        if (!a) {
            array_names(pl, names, sizeof names);
            return fail(err, name,
                        "expected a radius point array (MaximumInscribedSphereRadius or Radius; or give --radius-array NAME or --radius R), found %s",
                        names);
        }
    }
    if (a->components != 1)
        return fail(err, name, "expected the radius array '%s' to have 1 component, found %d", a->name, a->components);
    if (a->tuples != pl->point_count)
        return fail(err, name, "expected the radius array '%s' to have %zu values (the points), found %zu", a->name, pl->point_count, a->tuples);
    *radius = a;
    snprintf(res->radius_from, sizeof res->radius_from, "array '%s'", a->name);
    return 0;
}

typedef struct builder {
    const tg_polylines *pl;
    const char *name;
    const tg_poly_array *radius;
    double fixed_radius;
    tg_centreline *out;
    size_t row_cap, path_cap, path_first;
    size_t *point_of_row, point_cap;  /* kept when the options ask for it */
    int keep_points;
    tg_error *err;
} builder;

static int grow(void **array, size_t *cap, size_t need, size_t item)
{
    if (need <= *cap) return 0;
    size_t n = *cap ? *cap : 64;
    while (n < need) n *= 2;
    void *p = realloc(*array, n * item);
    if (!p) return -1;
    *array = p;
    *cap = n;
    return 0;
}

static int check_point(builder *b, size_t i, double *r)
{
    const double *p = &b->pl->points[3 * i];
    for (int k = 0; k < 3; k++)
        if (!(p[k] >= -TG_MAX_COORD && p[k] <= TG_MAX_COORD))
            return fail(b->err, b->name, "point %zu: expected a coordinate from -1e7 to 1e7, found %g", i, p[k]);
    *r = b->radius ? b->radius->values[i] : b->fixed_radius;
    if (!(*r > 0))
        return fail(b->err, b->name, "point %zu: expected a radius greater than 0 in array '%s', found %g", i, b->radius ? b->radius->name : "", *r);
    if (*r > TG_MAX_COORD)
        return fail(b->err, b->name, "point %zu: expected a radius of at most 1e7 in array '%s', found %g", i, b->radius ? b->radius->name : "", *r);
    return 0;
}

/* Appends point i to the open path, dropping a repeat of the previous centre. */
static int add_point(builder *b, size_t i)
{
    double r = 0;
    if (check_point(b, i, &r) != 0) return -1;
    tg_centreline *c = b->out;
    const double *p = &b->pl->points[3 * i];
    if (c->row_count > b->path_first) {
        const tg_row *prev = &c->rows[c->row_count - 1];
        if (prev->x == p[0] && prev->y == p[1] && prev->z == p[2]) return 0;
    }
    if (c->row_count >= TG_MAX_ROWS) return fail(b->err, b->name, "expected at most %u points on paths, found more", TG_MAX_ROWS);
    if (grow((void **)&c->rows, &b->row_cap, c->row_count + 1, sizeof *c->rows) != 0 ||
        (b->keep_points && grow((void **)&b->point_of_row, &b->point_cap, c->row_count + 1, sizeof *b->point_of_row) != 0))
        return fail(b->err, b->name, "expected to find memory for another point, found none");
    if (b->keep_points) b->point_of_row[c->row_count] = i;
    tg_row *row = &c->rows[c->row_count++];
    memset(row, 0, sizeof *row);
    row->x = p[0], row->y = p[1], row->z = p[2];
    row->major = row->minor = r;
    const float *rgb = b->pl->point_rgb ? &b->pl->point_rgb[3 * i] : DEFAULT_RGB;
    row->r = rgb[0], row->g = rgb[1], row->b = rgb[2];
    if (b->pl->point_line) row->line = b->pl->point_line[i];
    else row->line = i + 1 < 0x7fffffff ? (int)(i + 1) : 0x7fffffff;  /* the point's number from 1, for messages */
    return 0;
}

/* Closes the open path; one of fewer than two centres is dropped. */
static int close_path(builder *b)
{
    tg_centreline *c = b->out;
    size_t n = c->row_count - b->path_first;
    if (n < 2) {
        c->row_count = b->path_first;
        return 0;
    }
    if (grow((void **)&c->paths, &b->path_cap, c->path_count + 1, sizeof *c->paths) != 0)
        return fail(b->err, b->name, "expected to find memory for another path, found none");
    c->paths[c->path_count].first = b->path_first;
    c->paths[c->path_count].count = n;
    c->path_count++;
    b->path_first = c->row_count;
    return 0;
}

static int is_soup(const tg_polylines *pl)
{
    if (pl->cell_count < 2 || pl->whole_paths) return 0;
    for (size_t c = 0; c < pl->cell_count; c++)
        if (pl->cell_start[c + 1] - pl->cell_start[c] != 2) return 0;
    return 1;
}

typedef struct group_key { double id; size_t cell; } group_key;

static int by_group(const void *a, const void *b)
{
    const group_key *x = a, *y = b;
    if (x->id != y->id) return x->id < y->id ? -1 : 1;
    return x->cell < y->cell ? -1 : x->cell > y->cell;
}

/* VMTK: marks each cell that repeats an earlier cell's group id. */
static int duplicate_groups(const tg_polylines *pl, unsigned char *skip, size_t *skipped)
{
    const tg_poly_array *g = tg_polylines_find(pl, 1, "GroupIds");
    *skipped = 0;
    if (!g || g->components != 1 || g->tuples != pl->cell_count) return 0;
    group_key *k = malloc(pl->cell_count * sizeof *k);
    if (!k) return -1;
    for (size_t c = 0; c < pl->cell_count; c++) k[c].id = g->values[c], k[c].cell = c;
    qsort(k, pl->cell_count, sizeof *k, by_group);
    for (size_t i = 1; i < pl->cell_count; i++)
        if (k[i].id == k[i - 1].id) skip[k[i].cell] = 1, (*skipped)++;
    free(k);
    return 0;
}

/* The line soup: segments joined through points shared by exactly two. */
static int stitch(builder *b)
{
    const tg_polylines *pl = b->pl;
    size_t n = pl->point_count, cells = pl->cell_count;
    size_t *degree = calloc(n ? n : 1, sizeof *degree);
    size_t *first = malloc((n + 1) * sizeof *first);      /* CSR of the segments at each point */
    size_t *at = malloc(2 * cells * sizeof *at);
    unsigned char *used = calloc(cells, 1);
    int rc = -1;
    if (!degree || !first || !at || !used) {
        fail(b->err, b->name, "expected to find memory for joining %zu segments, found none", cells);
        goto done;
    }
    for (size_t c = 0; c < cells; c++) degree[pl->cell_points[2 * c]]++, degree[pl->cell_points[2 * c + 1]]++;
    first[0] = 0;
    for (size_t i = 0; i < n; i++) first[i + 1] = first[i] + degree[i];
    for (size_t i = 0; i < n; i++) degree[i] = 0;
    for (size_t c = 0; c < cells; c++)
        for (int e = 0; e < 2; e++) {
            size_t p = pl->cell_points[2 * c + (size_t)e];
            at[first[p] + degree[p]++] = c;
        }
    /* Paths start at ends and branch points, then whatever is left is loops. */
    for (int pass = 0; pass < 2; pass++)
        for (size_t c0 = 0; c0 < cells; c0++) {
            if (used[c0]) continue;
            size_t a = pl->cell_points[2 * c0], z = pl->cell_points[2 * c0 + 1];
            size_t start;
            if (degree[a] != 2) start = a;
            else if (degree[z] != 2) start = z;
            else if (pass == 1) start = a;
            else continue;
            size_t p = start, c = c0;
            if (add_point(b, p) != 0) goto done;
            for (;;) {
                used[c] = 1;
                p = pl->cell_points[2 * c] == p ? pl->cell_points[2 * c + 1] : pl->cell_points[2 * c];
                if (add_point(b, p) != 0) goto done;
                if (degree[p] != 2) break;
                size_t next = at[first[p]] == c ? at[first[p] + 1] : at[first[p]];
                if (used[next]) break;
                c = next;
            }
            if (close_path(b) != 0) goto done;
        }
    rc = 0;
done:
    free(degree);
    free(first);
    free(at);
    free(used);
    return rc;
}

/* Each cell a path of its own, but for the cells that repeat an earlier
 * cell's group id (duplicate_groups) and, in files without group ids, the
 * leading stretch a cell shares with an earlier one (polylines_shared.c):
 * such a path starts at the earlier cell's point where the two part. */
static int join_cells(builder *b, tg_polylines_result *result)
{
    const tg_polylines *pl = b->pl;
    unsigned char *skip = calloc(pl->cell_count, 1);
    tg_shared_lines shared = {0};
    int rc = skip ? duplicate_groups(pl, skip, &result->duplicate_groups) : -1;
    if (rc == 0 && !pl->whole_paths && !tg_polylines_find(pl, 1, "GroupIds"))
        rc = tg_shared_lines_find(pl, b->radius, b->fixed_radius, &shared);
    if (rc != 0) fail(b->err, b->name, "expected to find memory for %zu cells, found none", pl->cell_count);
    result->shared_lines = shared.sharing;
    for (size_t c = 0; c < pl->cell_count && rc == 0; c++) {
        if (skip[c]) continue;
        size_t first = pl->cell_start[c];
        if (shared.from && shared.from[c] > 0) {
            first += shared.from[c] + 1;
            if (first == pl->cell_start[c + 1]) continue;  /* all of it along the earlier cell */
            rc = add_point(b, shared.meet[c]);
        }
        result->cells_used++;
        for (size_t k = first; k < pl->cell_start[c + 1] && rc == 0; k++) rc = add_point(b, pl->cell_points[k]);
        if (rc == 0) rc = close_path(b);
    }
    tg_shared_lines_free(&shared);
    free(skip);
    return rc;
}

int tg_polylines_to_centreline(const tg_polylines *pl, const char *name, const tg_polylines_options *opt,
                               tg_centreline *out, tg_polylines_result *result, tg_error *err)
{
    memset(out, 0, sizeof *out);
    memset(result, 0, sizeof *result);
    if (pl->cell_count == 0) {
        if (pl->polygon_cells || pl->strip_cells)
            return fail(err, name, "expected line cells, found %zu polygon%s and %zu triangle strip%s: a surface, not a centreline",
                        pl->polygon_cells, pl->polygon_cells == 1 ? "" : "s", pl->strip_cells, pl->strip_cells == 1 ? "" : "s");
        return fail(err, name, "expected line cells (a centreline), found none");
    }
    /* Readers check their cells; this is the promise of 3dgen/polylines.h kept for any of them. */
    for (size_t k = 0; k < pl->cell_start[pl->cell_count]; k++)
        if (pl->cell_points[k] >= pl->point_count)
            return fail(err, name, "expected point ids below %zu (the points) in the line cells, found %zu", pl->point_count, pl->cell_points[k]);
    builder b = {.pl = pl, .name = name, .fixed_radius = opt->radius, .out = out, .keep_points = opt->point_of_row != NULL, .err = err};
    if (opt->point_of_row) *opt->point_of_row = NULL;
    if (choose_radius(pl, name, opt, &b.radius, result, err) != 0) return -1;
    int rc = 0;
    if (is_soup(pl)) {
        result->stitched = 1;
        result->cells_used = pl->cell_count;
        rc = stitch(&b);
    } else {
        rc = join_cells(&b, result);
    }
    if (rc == 0 && out->path_count == 0) rc = fail(err, name, "expected a line cell with two distinct points, found none");
    out->has_color = pl->point_rgb != NULL;
    if (rc != 0) {
        tg_centreline_free(out);
        free(b.point_of_row);
    } else if (opt->point_of_row) {
        *opt->point_of_row = b.point_of_row;
    }
    return rc;
}
