/* SimVascular contour groups (.ctgr): the radius of the path they were
 * made on (simvascular.h).
 *
 * Each contour is a closed polygon in the plane across the path at one path
 * point. Its radius is that of the circle of the same area, sqrt(A / pi),
 * A from Newell's formula (half the length of the sum of the cross products
 * of consecutive vertices, which holds for a planar polygon in 3D, taken
 * about the first vertex to keep the products small). Between two contours
 * the radius runs linearly with the arc length along the path; before the
 * first and after the last it stays that contour's.
 *
 * A contour's place along the path is that of the path point it names when
 * it sits at that point's position; else (the path was edited after the
 * contours were drawn, and its points moved) the point of the path nearest
 * the place it was drawn at. The path must pass through the contour (its
 * nearest point closer than the contour's radius), and the group's path_id
 * must be the path's id: contours made on another path are refused, not
 * stretched onto this one. */
#include "simvascular.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct contour {
    double s;       /* its arc length along the path */
    size_t pos;     /* its <path_point> in the file, for messages */
    size_t number;  /* from 1, in the file's order */
    double radius;
} contour;

/* Newell's area of the n-vertex polygon p (x, y, z each). */
static double polygon_area(const double *p, size_t n)
{
    double sx = 0, sy = 0, sz = 0;
    for (size_t i = 1; i + 1 < n; i++) {
        const double *a = p + 3 * i, *b = p + 3 * (i + 1);
        double ax = a[0] - p[0], ay = a[1] - p[1], az = a[2] - p[2];
        double bx = b[0] - p[0], by = b[1] - p[1], bz = b[2] - p[2];
        sx += ay * bz - az * by;
        sy += az * bx - ax * bz;
        sz += ax * by - ay * bx;
    }
    return 0.5 * sqrt(sx * sx + sy * sy + sz * sz);
}

/* The equal-area radius of the contour's <contour_points>. */
static int contour_radius(const xml_doc *x, size_t k, contour *c)
{
    size_t list, n = 0;
    if (sv_child(x, k, "contour_points", "<contour>", &list) != 0) return -1;
    for (size_t p = xml_child(x, list, "point", XML_NONE); p != XML_NONE; p = xml_child(x, list, "point", p)) n++;
    if (n < 3) return xml_fail(x, x->el[list].pos, "expected at least 3 points in <contour_points>, found %zu", n);
    double *v = malloc(3 * n * sizeof *v);
    if (!v) return xml_fail(x, x->el[list].pos, "expected to find memory for %zu contour points, found none", n);
    size_t i = 0;
    int rc = 0;
    for (size_t p = xml_child(x, list, "point", XML_NONE); p != XML_NONE && rc == 0; p = xml_child(x, list, "point", p)) rc = sv_xyz(x, p, v + 3 * i++);
    double area = rc == 0 ? polygon_area(v, n) : 0;
    free(v);
    if (rc != 0) return -1;
    c->radius = sqrt(area / PI);
    if (!(c->radius > 0) || !(c->radius <= TG_MAX_COORD))
        return xml_fail(x, x->el[list].pos, "expected contour %zu to enclose an area (a radius above 0 and at most 1e7), found a radius of %g",
                        c->number, c->radius);
    return 0;
}

/* The arc length along pl (s: each point's) of the point nearest p, and
 * that distance, over every segment (the first of equals). */
static double nearest_on_path(const tg_polylines *pl, const double *s, const double *p, double *distance)
{
    double best = -1, at = 0;
    for (size_t i = 0; i + 1 < pl->point_count; i++) {
        const double *a = &pl->points[3 * i], *b = a + 3;
        double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
        double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], t = dd > 0 ? (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / dd : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        double e[3] = {w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]}, ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
        if (best < 0 || ee < best) best = ee, at = s[i] + t * (s[i + 1] - s[i]);
    }
    *distance = sqrt(best);
    return at;
}

static int same_place(const double *a, const double *b)
{
    for (int i = 0; i < 3; i++)
        if (!(fabs(a[i] - b[i]) <= 1e-9 * (1 + fabs(b[i])))) return 0;
    return 1;
}

/* Where along pl contour k lies (its radius known), which must be on the path. */
static int contour_place(const xml_doc *x, size_t k, const tg_polylines *pl, const double *s, contour *c)
{
    size_t pp, pos, id;
    double at[3], distance = 0;
    if (sv_child(x, k, "path_point", "<contour>", &pp) != 0 || xml_attr_count(x, pp, "id", TG_FORMAT_MAX_IDS, &id) != 0 ||
        sv_child(x, pp, "pos", "<path_point>", &pos) != 0 || sv_xyz(x, pos, at) != 0)
        return -1;
    c->pos = x->el[pp].pos;
    if (id < pl->point_count && same_place(at, &pl->points[3 * id])) {
        c->s = s[id];
        return 0;
    }
    c->s = nearest_on_path(pl, s, at, &distance);
    if (!(distance < c->radius))
        return xml_fail(x, x->el[pos].pos, "expected contour %zu around the path (within its radius %g of it), found it %g away: the contours were made on another path",
                        c->number, c->radius, distance);
    return 0;
}

static int by_place(const void *a, const void *b)
{
    const contour *x = a, *y = b;
    if (x->s != y->s) return x->s < y->s ? -1 : 1;
    return x->number < y->number ? -1 : x->number > y->number;
}

/* The group's path_id must be the path's id (when both are given). */
static int check_path_id(const xml_doc *x, size_t group, const tg_polylines *pl)
{
    const tg_poly_array *id = tg_polylines_find(pl, 1, "PathId");
    char text[8], name[64] = "";
    double v;
    if (!id || id->tuples != 1 || xml_attr(x, group, "path_id", text, sizeof text) < 0) return 0;
    if (xml_attr_number(x, group, "path_id", &v) != 0) return -1;
    if (v == id->values[0]) return 0;
    xml_attr(x, group, "path_name", name, sizeof name);
    return xml_fail(x, xml_attr_pos(x, group, "path_id"), "expected path_id=\"%g\" (the path's id), found \"%g\"%s%s%s: the contours of another path",
                    id->values[0], v, name[0] ? " (path '" : "", name, name[0] ? "')" : "");
}

static int read_contours(const xml_doc *x, const tg_polylines *pl, const double *s, contour **out, size_t *count)
{
    size_t group, step, n = 0, i = 0;
    if (sv_top_element(x, "contourgroup", "SimVascular contours", &group) != 0 || check_path_id(x, group, pl) != 0 ||
        sv_first_timestep(x, group, &step, &n) != 0)
        return -1;
    n = 0;
    for (size_t k = xml_child(x, step, "contour", XML_NONE); k != XML_NONE; k = xml_child(x, step, "contour", k)) n++;
    if (n == 0) return xml_fail(x, x->el[step].pos, "expected a <contour> in <timestep>, found none");
    contour *c = malloc(n * sizeof *c);
    if (!c) return xml_fail(x, x->el[step].pos, "expected to find memory for %zu contours, found none", n);
    for (size_t k = xml_child(x, step, "contour", XML_NONE); k != XML_NONE; k = xml_child(x, step, "contour", k), i++) {
        c[i].number = i + 1;
        if (contour_radius(x, k, &c[i]) != 0 || contour_place(x, k, pl, s, &c[i]) != 0) {
            free(c);
            return -1;
        }
    }
    qsort(c, n, sizeof *c, by_place);
    for (i = 1; i < n; i++)
        if (c[i].s == c[i - 1].s) {
            xml_fail(x, c[i].pos, "expected one contour at each place along the path, found contours %zu and %zu both at arc length %g", c[i - 1].number,
                     c[i].number, c[i].s);
            free(c);
            return -1;
        }
    *out = c;
    *count = n;
    return 0;
}

/* The contours' radii at the path's points, by arc length (s, from 0). */
static void interpolate(const contour *c, size_t n, const double *s, size_t points, double *r)
{
    size_t k = 0;
    for (size_t i = 0; i < points; i++) {
        while (k + 1 < n && c[k + 1].s <= s[i]) k++;
        if (s[i] <= c[0].s || k + 1 == n) {
            r[i] = s[i] <= c[0].s ? c[0].radius : c[n - 1].radius;
            continue;
        }
        double t = (s[i] - c[k].s) / (c[k + 1].s - c[k].s);
        r[i] = c[k].radius + t * (c[k + 1].radius - c[k].radius);
    }
}

/* Each point's arc length along pl, from 0. */
static double *arc_lengths(const tg_polylines *pl)
{
    double *s = malloc(pl->point_count * sizeof *s);
    if (!s) return NULL;
    s[0] = 0;
    for (size_t i = 1; i < pl->point_count; i++) {
        const double *p = &pl->points[3 * i], *q = p - 3;
        double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        s[i] = s[i - 1] + sqrt(dx * dx + dy * dy + dz * dz);
    }
    return s;
}

int tg_sv_contours_radius(const unsigned char *data, size_t size, const char *name, tg_polylines *pl, size_t *contours, tg_error *err)
{
    xml_doc x;
    contour *c = NULL;
    size_t n = 0;
    *contours = 0;
    if (pl->point_count < 2 || pl->cell_count != 1) return format_fail(err, "%s: expected a SimVascular path to give the radius of, found none", name);
    double *s = arc_lengths(pl);
    if (!s) return format_fail(err, "%s: expected to find memory for the path's %zu points, found none", name, pl->point_count);
    int rc = xml_parse(&x, data, size, name, err);
    if (rc == 0) rc = read_contours(&x, pl, s, &c, &n);
    tg_poly_array *a = rc == 0 ? tg_polylines_add_array(pl, 0, "Radius", 6, 1, pl->point_count) : NULL;
    if (rc == 0 && !a) rc = format_fail(err, "%s: expected to find memory for the radius of %zu path points, found none", name, pl->point_count);
    if (rc == 0) interpolate(c, n, s, pl->point_count, a->values), *contours = n;
    free(c);
    free(s);
    xml_free(&x);
    return rc;
}
