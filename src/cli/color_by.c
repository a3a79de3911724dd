/* --color-by NAME, --colormap MAP, --range LO:HI: each row's colour from
 * one value of it, set on the rows before the tube is built (the tube
 * takes its colours from them), so every command that builds a tube shows
 * it: render, fly, view, explain, and export's PLY colours.
 *
 * NAME is, in this order: radius (the row's; the mean of two radii),
 * distance (along its path from the path's first row), or a point array of
 * the file, by its exact name, else by its name in any case when only one
 * array has it (so `type` finds an array 'Type'). An array of several
 * components gives the length of each tuple, or with NAME:K component K
 * (from 0). A reader that gives each point a value under some name, as a
 * VTK point array does, is all a new NAME needs. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* What NAME names: a value the rows have, or a point array's component
 * (-1: the length of the tuple). */
typedef struct named {
    enum { NAMED_RADIUS, NAMED_DISTANCE, NAMED_ARRAY } kind;
    const tg_poly_array *array;
    int component;
} named;

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static int fail(tg_error *err, const char *who, const char *fmt, ...)
{
    int n = snprintf(err->message, sizeof err->message, "%s: --color-by: ", who);
    va_list ap;
    va_start(ap, fmt);
    if (n > 0 && (size_t)n < sizeof err->message) vsnprintf(err->message + n, sizeof err->message - (size_t)n, fmt, ap);
    va_end(ap);
    return -1;
}

static char lower(char c) { return c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c; }

static int same_in_any_case(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (lower(*a) != lower(*b)) return 0;
    return *a == *b;
}

/* The point array called `name` exactly, else the only one called so in
 * any case; NULL. */
static const tg_poly_array *find_array(const tg_polylines *pl, const char *name)
{
    const tg_poly_array *found = tg_polylines_find(pl, 0, name);
    if (found) return found;
    for (size_t i = 0; i < pl->point_array_count; i++)
        if (same_in_any_case(pl->point_arrays[i].name, name)) {
            if (found) return NULL;
            found = &pl->point_arrays[i];
        }
    return found;
}

/* "'A', 'B' (3 components) or 'C'": the file's point arrays, for a message. */
static void list_arrays(const tg_polylines *pl, char *buf, size_t size)
{
    size_t used = 0, n = pl->point_array_count;
    buf[0] = 0;
    for (size_t i = 0; i < n && used < size; i++) {
        const tg_poly_array *a = &pl->point_arrays[i];
        char many[32] = "";
        if (a->components > 1) snprintf(many, sizeof many, " (%d components)", a->components);
        const char *joint = i == 0 ? "" : i + 1 == n ? " or " : ", ";
        used += (size_t)snprintf(buf + used, size - used, "%s'%s'%s", joint, a->name, many);
    }
}

static int unknown_name(const char *who, const char *shown, const tg_polylines *pl, tg_error *err)
{
    char arrays[400];
    if (!pl) return fail(err, who, "expected radius or distance (a text centreline has no point arrays), found '%s'", shown);
    if (!pl->point_array_count) return fail(err, who, "expected radius, distance or a point array (the file has none), found '%s'", shown);
    list_arrays(pl, arrays, sizeof arrays);
    return fail(err, who, "expected radius, distance or a point array of the file (%s), found '%s'", arrays, shown);
}

/* NAME:K, when no array is called NAME:K itself: the array and K. */
static int find_component(const tg_polylines *pl, const char *name, named *out)
{
    const char *colon = strrchr(name, ':'), *digits = colon ? colon + 1 : NULL;
    if (!digits || !*digits || strlen(digits) > 4 || strspn(digits, "0123456789") != strlen(digits)) return 0;
    char base[TG_POLY_NAME];
    size_t n = (size_t)(colon - name);
    if (n >= sizeof base) return 0;
    memcpy(base, name, n);
    base[n] = 0;
    out->array = find_array(pl, base);
    out->component = atoi(digits);
    return out->array != NULL;
}

static int resolve(const char *who, const char *name, const tg_polylines *pl, named *out, tg_error *err)
{
    char shown[CLI_SHOWN];
    out->kind = NAMED_ARRAY, out->array = NULL, out->component = -1;
    if (!strcmp(name, "radius")) out->kind = NAMED_RADIUS;
    else if (!strcmp(name, "distance")) out->kind = NAMED_DISTANCE;
    else if (pl && (out->array = find_array(pl, name)) != NULL) out->component = out->array->components > 1 ? -1 : 0;
    else if (!pl || !find_component(pl, name, out)) return unknown_name(who, cli_shown(name, shown), pl, err);
    if (out->array && out->component >= out->array->components)
        return fail(err, who, "expected a component from 0 to %d of the point array '%s', found %d", out->array->components - 1,
                    out->array->name, out->component);
    if (out->array && out->array->tuples != pl->point_count)
        return fail(err, who, "expected the point array '%s' to have %zu values (the points), found %zu", out->array->name, pl->point_count,
                    out->array->tuples);
    return 0;
}

/* A tuple's component k, or (k < 0) its length, scaled by its largest
 * component so that no square overflows; not finite if any component is not. */
static double tuple_value(const tg_poly_array *a, size_t point, int k)
{
    const double *t = a->values + point * (size_t)a->components;
    if (k >= 0) return t[k];
    double big = 0, sum = 0;
    for (int i = 0; i < a->components; i++) {
        if (!isfinite(t[i])) return t[i];
        if (fabs(t[i]) > big) big = fabs(t[i]);
    }
    if (big == 0) return 0;
    for (int i = 0; i < a->components; i++) sum += (t[i] / big) * (t[i] / big);
    return big * sqrt(sum);
}

static int array_values(const char *who, const named *n, const tg_centreline *line, const size_t *point_of_row, double *out,
                        tg_error *err)
{
    for (size_t i = 0; i < line->row_count; i++) {
        size_t p = point_of_row[i];
        out[i] = tuple_value(n->array, p, n->component);
        if (!isfinite(out[i]))
            return fail(err, who, "point %zu: expected a finite value in the point array '%s', found %g", p, n->array->name, out[i]);
    }
    return 0;
}

/* What the legend calls the values: the name, "NAME:K", or "|NAME|" for a length. */
static void legend_name(const named *n, char *buf, size_t size)
{
    if (n->kind == NAMED_RADIUS) snprintf(buf, size, "radius");
    else if (n->kind == NAMED_DISTANCE) snprintf(buf, size, "distance");
    else if (n->component < 0) snprintf(buf, size, "|%s|", n->array->name);
    else if (n->array->components > 1) snprintf(buf, size, "%s:%d", n->array->name, n->component);
    else snprintf(buf, size, "%s", n->array->name);
}

int cli_color_rows(const cli_options *o, const char *who, tg_centreline *line, const tg_polylines *pl, const size_t *point_of_row,
                   tg_legend *legend, tg_error *err)
{
    if (!o->color_by) return 0;
    named n;
    if (resolve(who, o->color_by, pl, &n, err) != 0) return -1;
    double *values = malloc(line->row_count * sizeof *values);
    if (!values) return fail(err, who, "expected to find memory for %zu values, found none", line->row_count);
    int rc = 0;
    if (n.kind == NAMED_RADIUS) tg_row_radii(line, values);
    else if (n.kind == NAMED_DISTANCE) tg_row_distances(line, values);
    else rc = array_values(who, &n, line, point_of_row, values, err);
    if (rc == 0) {
        tg_color_scale s = {o->colormap < 0 ? TG_COLORMAP_VIRIDIS : (tg_colormap)o->colormap, o->range[0], o->range[1]};
        if (!o->range_given) tg_values_range(values, line->row_count, &s.lo, &s.hi);
        tg_color_rows(line, values, &s);
        legend->scale = s;
        legend_name(&n, legend->name, sizeof legend->name);
    }
    free(values);
    return rc;
}
