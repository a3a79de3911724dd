/* 3D Slicer markups (.mrk.json, markups-schema-v1.0.x.json): the Curve and
 * ClosedCurve markups as line cells.
 *
 * A curve is its control points in order ("position", three numbers in
 * the markup's "coordinateSystem", LPS unless it says RAS, as Slicer reads
 * it); a point whose "positionStatus" is "undefined" has not been placed
 * and is left out. The positions are kept as the file gives them: no turn
 * from LPS to RAS, no change of units ("coordinateUnits", mm unless said),
 * so every curve of a file must use the same system and units. Slicer's
 * own interpolation between control points is not redone: the path runs
 * straight from one to the next, as a centreline from Slicer's vessel tools
 * (a point every voxel or so) wants. A measurement with "controlPointValues"
 * (Radius, from Extract Centerline) is one value per control point: it
 * becomes a point array of that name. Other markups (Fiducial, Line...) are
 * left out. */
#include "json.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct reader {
    json_doc *j;
    tg_polylines *pl;
    size_t curves[2], others, unplaced;
    size_t first_curve;                /* its number from 1, 0 before it */
    char system[8], units[32];         /* the first curve's */
    char other[16];                    /* the first other markup's type */
    int system_given;
} reader;

/* Member `key` of object k, of the kind wanted ('0' a number); JSON_NONE if
 * absent and not required. `where` names k for the messages. */
static int member(reader *r, size_t k, const char *key, char kind, int required, const char *where, size_t *out)
{
    if (json_member(r->j, k, key, out) != 0) return -1;
    if (*out == JSON_NONE) return required ? json_fail(r->j, json_pos(r->j, k), "expected '%s' in %s, found none", key, where) : 0;
    char found = json_kind(r->j, *out);
    if (found != kind)
        return json_fail(r->j, json_pos(r->j, *out), "expected '%s' in %s to be %s, found %s", key, where, json_kind_name(kind), json_kind_name(found));
    return 0;
}

/* String value k into buf, which it must fit. */
static int string_value(reader *r, size_t k, char *buf, size_t size, const char *what)
{
    if (json_string(r->j, k, buf, size) == 0) return 0;
    return json_fail(r->j, json_pos(r->j, k), "expected %s of at most %zu bytes, found a longer one", what, size - 1);
}

/* coordinateUnits: "mm", or a code ["mm", "UCUM", "millimeter"] (UCUM only, as Slicer reads it). */
static int read_units(reader *r, size_t m, const char *where, char *units, size_t size)
{
    size_t k, scheme;
    units[0] = 0;
    if (json_member(r->j, m, "coordinateUnits", &k) != 0 || k == JSON_NONE) return 0;
    if (json_kind(r->j, k) == '"') return string_value(r, k, units, size, "coordinateUnits");
    size_t code = json_kind(r->j, k) == '[' ? json_first(r->j, k) : JSON_NONE;
    scheme = code == JSON_NONE ? JSON_NONE : json_next(r->j, code);
    char text[16] = "", shown[40];
    if (json_kind(r->j, k) != '[' || json_length(r->j, k) != 3 || json_kind(r->j, code) != '"' || json_kind(r->j, scheme) != '"' ||
        json_string(r->j, scheme, text, sizeof text) != 0 || strcmp(text, "UCUM") != 0)
        return json_fail(r->j, json_pos(r->j, k), "expected 'coordinateUnits' in %s to be a unit (\"mm\") or a UCUM code ([\"mm\", \"UCUM\", \"millimeter\"]), found %s",
                         where, json_excerpt(r->j, k, shown, sizeof shown));
    return string_value(r, code, units, size, "coordinateUnits");
}

/* The markup's coordinate system and units: the same for every curve. */
static int read_frame(reader *r, size_t m, const char *where)
{
    size_t k;
    char system[8] = "LPS", units[32], shown[40];
    if (member(r, m, "coordinateSystem", '"', 0, where, &k) != 0) return -1;
    if (k != JSON_NONE && (json_string(r->j, k, system, sizeof system) != 0 || (strcmp(system, "LPS") && strcmp(system, "RAS"))))
        return json_fail(r->j, json_pos(r->j, k), "expected 'coordinateSystem' in %s to be \"LPS\" or \"RAS\", found %s", where,
                         json_excerpt(r->j, k, shown, sizeof shown));
    if (read_units(r, m, where, units, sizeof units) != 0) return -1;
    if (!r->first_curve) {
        memcpy(r->system, system, sizeof system);
        memcpy(r->units, units, sizeof units);
        r->system_given = k != JSON_NONE;
        return 0;
    }
    if (strcmp(system, r->system) || strcmp(units, r->units))
        return json_fail(r->j, json_pos(r->j, m), "expected the coordinates of markup %zu (%s, %s) in %s, found %s, %s: a file's curves must agree",
                         r->first_curve, r->system, r->units[0] ? r->units : "no units", where, system, units[0] ? units : "no units");
    return 0;
}

static int grow_geometry(reader *r, size_t m, size_t points)
{
    tg_polylines *pl = r->pl;
    size_t ids = pl->cell_count ? pl->cell_start[pl->cell_count] : 0;
    if (points > TG_FORMAT_MAX_POINTS - pl->point_count)
        return json_fail(r->j, json_pos(r->j, m), "expected at most %u control points in the file, found more", TG_FORMAT_MAX_POINTS);
    double *p = realloc(pl->points, 3 * (pl->point_count + points + 1) * sizeof *p);
    if (p) pl->points = p;
    size_t *start = p ? realloc(pl->cell_start, (pl->cell_count + 2) * sizeof *start) : NULL;
    if (start) pl->cell_start = start;
    size_t *ids_grown = start ? realloc(pl->cell_points, (ids + points + 2) * sizeof *ids_grown) : NULL;
    if (ids_grown) pl->cell_points = ids_grown;
    if (!ids_grown) return json_fail(r->j, json_pos(r->j, m), "expected to find memory for %zu control points, found none", points);
    return 0;
}

/* Control point c: 1 if placed (its position appended), 0 if not, -1 on error. */
static int read_point(reader *r, size_t c, const char *where)
{
    size_t k, status;
    char text[16], shown[40];
    if (json_kind(r->j, c) != '{') return json_fail(r->j, json_pos(r->j, c), "expected %s to be an object, found %s", where, json_kind_name(json_kind(r->j, c)));
    if (member(r, c, "positionStatus", '"', 0, where, &status) != 0) return -1;
    if (status != JSON_NONE) {
        if (json_string(r->j, status, text, sizeof text) != 0 || (strcmp(text, "undefined") && strcmp(text, "preview") && strcmp(text, "defined")))
            return json_fail(r->j, json_pos(r->j, status), "expected 'positionStatus' in %s to be \"defined\", \"preview\" or \"undefined\", found %s", where,
                             json_excerpt(r->j, status, shown, sizeof shown));
        if (!strcmp(text, "undefined")) return 0;
    }
    if (member(r, c, "position", '[', 1, where, &k) != 0) return -1;
    double *p = &r->pl->points[3 * r->pl->point_count];
    size_t n = 0;
    for (size_t v = json_first(r->j, k); v != JSON_NONE; v = json_next(r->j, v), n++) {
        if (json_kind(r->j, v) != '0' || n == 3) {
            const char *found = n == 3 ? "more" : json_kind_name(json_kind(r->j, v));
            return json_fail(r->j, json_pos(r->j, v), "expected 3 numbers in the position of %s, found %s", where, found);
        }
        p[n] = json_number(r->j, v);
    }
    if (n != 3) return json_fail(r->j, json_pos(r->j, k), "expected 3 numbers in the position of %s, found %zu", where, n);
    return 1;
}

/* The values one measurement gives each control point, kept for the placed ones. */
static int read_values(reader *r, size_t list, const char *name, const unsigned char *placed, size_t count, size_t base, size_t number)
{
    tg_polylines *pl = r->pl;
    tg_poly_array *a = (tg_poly_array *)tg_polylines_find(pl, 0, name);
    size_t n = json_length(r->j, list), kept = pl->point_count - base;
    if (a && a->tuples != base) return json_fail(r->j, json_pos(r->j, list), "expected one measurement named '%s' in markup %zu, found a second", name, number);
    if (!a && r->first_curve)
        return json_fail(r->j, json_pos(r->j, list), "expected the measurements with controlPointValues of markup %zu in markup %zu, found '%s' as well",
                         r->first_curve, number, name);
    if (n != count)
        return json_fail(r->j, json_pos(r->j, list), "expected %zu values in the controlPointValues of '%s' (one per control point), found %zu", count, name, n);
    if (!a) a = tg_polylines_add_array(pl, 0, name, strlen(name), 1, 0);
    double *v = a ? realloc(a->values, (base + kept + 1) * sizeof *v) : NULL;
    if (!v) return json_fail(r->j, json_pos(r->j, list), "expected to find memory for the values of '%s', found none", name);
    a->values = v;
    size_t i = 0, o = base;
    for (size_t e = json_first(r->j, list); e != JSON_NONE; e = json_next(r->j, e), i++) {
        if (json_kind(r->j, e) != '0')
            return json_fail(r->j, json_pos(r->j, e), "expected a number as value %zu of '%s', found %s", i + 1, name, json_kind_name(json_kind(r->j, e)));
        if (placed[i]) v[o++] = json_number(r->j, e);
    }
    a->tuples = base + kept;
    return 0;
}

/* Each measurement with controlPointValues: a point array; every curve must have the same ones. */
static int read_measurements(reader *r, size_t m, const unsigned char *placed, size_t count, size_t base, size_t number, const char *where)
{
    size_t list, i = 0;
    char what[96], name[TG_POLY_NAME];
    if (member(r, m, "measurements", '[', 0, where, &list) != 0) return -1;
    for (size_t e = list == JSON_NONE ? JSON_NONE : json_first(r->j, list); e != JSON_NONE; e = json_next(r->j, e)) {
        size_t values, k;
        snprintf(what, sizeof what, "measurement %zu of %s", ++i, where);
        if (json_kind(r->j, e) != '{') return json_fail(r->j, json_pos(r->j, e), "expected %s to be an object, found %s", what, json_kind_name(json_kind(r->j, e)));
        if (member(r, e, "controlPointValues", '[', 0, what, &values) != 0) return -1;
        if (values == JSON_NONE) continue;
        if (member(r, e, "name", '"', 1, what, &k) != 0 || string_value(r, k, name, sizeof name, "a measurement name") != 0 ||
            read_values(r, values, name, placed, count, base, number) != 0)
            return -1;
    }
    for (size_t a = 0; a < r->pl->point_array_count; a++)
        if (r->pl->point_arrays[a].tuples != r->pl->point_count)
            return json_fail(r->j, json_pos(r->j, m), "expected a measurement '%s' with controlPointValues in %s, as in markup %zu, found none",
                             r->pl->point_arrays[a].name, where, r->first_curve);
    return 0;
}

/* The placed control points of a curve, in order, as one line cell. */
static int read_curve(reader *r, size_t m, size_t number, int closed)
{
    char where[48], what[96];
    size_t list, base = r->pl->point_count;
    snprintf(where, sizeof where, "markup %zu", number);
    if (read_frame(r, m, where) != 0 || member(r, m, "controlPoints", '[', 1, where, &list) != 0) return -1;
    size_t count = json_length(r->j, list), i = 0;
    unsigned char *placed = malloc(count + 1);
    int rc = placed ? grow_geometry(r, m, count) : json_fail(r->j, json_pos(r->j, m), "expected to find memory for %zu control points, found none", count);
    for (size_t c = json_first(r->j, list); c != JSON_NONE && rc == 0; c = json_next(r->j, c), i++) {
        snprintf(what, sizeof what, "control point %zu of %s", i + 1, where);
        int got = read_point(r, c, what);
        rc = got < 0 ? -1 : 0;
        if (got > 0) r->pl->point_count++;
        if (got == 0) r->unplaced++;
        if (got >= 0) placed[i] = (unsigned char)got;
    }
    size_t n = r->pl->point_count - base, least = closed ? 3 : 2;
    if (rc == 0 && n < least)
        rc = json_fail(r->j, json_pos(r->j, list), "expected at least %zu placed control points in %s (a %s), found %zu", least, where, closed ? "ClosedCurve" : "Curve", n);
    if (rc == 0) rc = read_measurements(r, m, placed, count, base, number, where);
    free(placed);
    if (rc != 0) return -1;
    tg_polylines *pl = r->pl;
    size_t at = pl->cell_count ? pl->cell_start[pl->cell_count] : 0;
    pl->cell_start[pl->cell_count] = at;
    for (i = 0; i < n; i++) pl->cell_points[at + i] = base + i;
    if (closed) pl->cell_points[at + n++] = base;  /* back to the first point */
    pl->cell_start[++pl->cell_count] = at + n;
    if (!r->first_curve) r->first_curve = number;
    r->curves[closed]++;
    return 0;
}

static int read_markups(reader *r)
{
    size_t top = 0, list, schema, number = 0;
    char schema_text[1024], shown[64], type[16], where[48];
    if (json_kind(r->j, top) != '{') return json_fail(r->j, 0, "expected an object of 3D Slicer markups, found %s", json_kind_name(json_kind(r->j, top)));
    if (member(r, top, "@schema", '"', 0, "the file", &schema) != 0 || member(r, top, "markups", '[', 1, "the file", &list) != 0) return -1;
    if (schema != JSON_NONE) json_string(r->j, schema, schema_text, sizeof schema_text);
    if (schema != JSON_NONE && !strstr(schema_text, "markups-schema-v1."))
        return json_fail(r->j, json_pos(r->j, schema), "expected '@schema' to name markups-schema-v1.x.y.json, found %s", json_excerpt(r->j, schema, shown, sizeof shown));
    for (size_t m = json_first(r->j, list); m != JSON_NONE; m = json_next(r->j, m)) {
        size_t k;
        snprintf(where, sizeof where, "markup %zu", ++number);
        if (json_kind(r->j, m) != '{') return json_fail(r->j, json_pos(r->j, m), "expected %s to be an object, found %s", where, json_kind_name(json_kind(r->j, m)));
        if (member(r, m, "type", '"', 1, where, &k) != 0) return -1;
        json_string(r->j, k, type, sizeof type);
        int curve = !strcmp(type, "Curve"), closed = !strcmp(type, "ClosedCurve");
        if (!curve && !closed) {
            if (!r->others++) memcpy(r->other, type, sizeof type);
        } else if (read_curve(r, m, number, closed) != 0) {
            return -1;
        }
    }
    if (!number) return json_fail(r->j, json_pos(r->j, list), "expected a markup of type Curve or ClosedCurve, found an empty 'markups' array");
    if (!r->first_curve)
        return json_fail(r->j, json_pos(r->j, list), "expected a markup of type Curve or ClosedCurve, found %zu of other types (the first: %s)", number,
                         r->other);
    return 0;
}

/* "3D Slicer markups (1 Curve, LPS, mm)", with what was left out. */
static void name_format(const reader *r, tg_polylines *pl)
{
    char *f = pl->format;
    size_t size = sizeof pl->format, n = (size_t)snprintf(f, size, "3D Slicer markups (");
    if (r->curves[0] && n < size) n += (size_t)snprintf(f + n, size - n, "%zu Curve%s", r->curves[0], r->curves[0] == 1 ? "" : "s");
    if (r->curves[1] && n < size)
        n += (size_t)snprintf(f + n, size - n, "%s%zu ClosedCurve%s", r->curves[0] ? " and " : "", r->curves[1], r->curves[1] == 1 ? "" : "s");
    if (n < size)
        n += (size_t)snprintf(f + n, size - n, ", %s%s, %s", r->system, r->system_given ? "" : " by default", r->units[0] ? r->units : "units not given");
    if (r->others && n < size) n += (size_t)snprintf(f + n, size - n, "; %zu other markup%s left out", r->others, r->others == 1 ? "" : "s");
    if (r->unplaced && n < size) n += (size_t)snprintf(f + n, size - n, "; %zu unplaced point%s left out", r->unplaced, r->unplaced == 1 ? "" : "s");
    if (n < size) snprintf(f + n, size - n, ")");
}

int tg_slicer_markups_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    json_doc j;
    reader r = {.j = &j, .pl = out};
    int rc = json_parse(&j, data, size, name, err);
    if (rc == 0) rc = read_markups(&r);
    if (rc == 0) name_format(&r, out);
    json_free(&j);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
