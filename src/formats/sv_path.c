/* SimVascular paths (.pth): the path points (the samples of the spline
 * through the control points, simvascular.h) of the first timestep, in
 * order, as one line cell. Their tangents and rotations are not needed: the
 * tube builds its own frames. */
#include "simvascular.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int sv_top_element(const xml_doc *x, const char *want, const char *what, size_t *out)
{
    char tag[48];
    *out = XML_NONE;
    for (size_t k = xml_child(x, XML_NONE, NULL, XML_NONE); k != XML_NONE; k = xml_child(x, XML_NONE, NULL, k)) {
        if (xml_is(x, k, "format")) continue;
        if (*out != XML_NONE) return xml_fail(x, x->el[k].pos, "expected one <%s> in the file, found %s after it", want, xml_tag(x, k, tag, sizeof tag));
        if (!xml_is(x, k, want)) {
            const char *hint = xml_is(x, k, "contourgroup") ? ": a contour group gives a path's radius; read the path (.pth), which finds it"
                               : xml_is(x, k, "path")       ? ": a path, not the contours made on it"
                                                            : "";
            return xml_fail(x, x->el[k].pos, "expected <%s> (%s), found %s%s", want, what, xml_tag(x, k, tag, sizeof tag), hint);
        }
        *out = k;
    }
    if (*out == XML_NONE) return xml_fail(x, x->n, "expected <%s> (%s), found the end of the file", want, what);
    return 0;
}

int sv_child(const xml_doc *x, size_t k, const char *name, const char *what, size_t *out)
{
    *out = xml_child(x, k, name, XML_NONE);
    if (*out == XML_NONE) return xml_fail(x, x->el[k].pos, "expected <%s> in %s, found none", name, what);
    return 0;
}

int sv_first_timestep(const xml_doc *x, size_t k, size_t *out, size_t *count)
{
    char tag[48];
    *count = 0;
    for (size_t t = xml_child(x, k, "timestep", XML_NONE); t != XML_NONE; t = xml_child(x, k, "timestep", t)) ++*count;
    return sv_child(x, k, "timestep", xml_tag(x, k, tag, sizeof tag), out);
}

int sv_xyz(const xml_doc *x, size_t k, double out[3])
{
    return xml_attr_number(x, k, "x", &out[0]) || xml_attr_number(x, k, "y", &out[1]) || xml_attr_number(x, k, "z", &out[2]) ? -1 : 0;
}

static size_t count_children(const xml_doc *x, size_t k, const char *name)
{
    size_t n = 0;
    for (size_t c = xml_child(x, k, name, XML_NONE); c != XML_NONE; c = xml_child(x, k, name, c)) n++;
    return n;
}

/* The path points in order (id 0, 1, 2...), each at its <pos>. */
static int read_path_points(const xml_doc *x, size_t list, tg_polylines *pl)
{
    size_t n = count_children(x, list, "path_point");
    if (n < 2) return xml_fail(x, x->el[list].pos, "expected at least 2 <path_point>s in <path_points>, found %zu", n);
    if (n > TG_FORMAT_MAX_POINTS) return xml_fail(x, x->el[list].pos, "expected at most %u path points, found %zu", TG_FORMAT_MAX_POINTS, n);
    pl->points = malloc(3 * n * sizeof *pl->points);
    pl->cell_start = malloc(2 * sizeof *pl->cell_start);
    pl->cell_points = malloc(n * sizeof *pl->cell_points);
    if (!pl->points || !pl->cell_start || !pl->cell_points) return xml_fail(x, x->el[list].pos, "expected to find memory for %zu path points, found none", n);
    size_t i = 0;
    for (size_t k = xml_child(x, list, "path_point", XML_NONE); k != XML_NONE; k = xml_child(x, list, "path_point", k), i++) {
        size_t id, pos;
        char text[32];
        if (xml_attr_count(x, k, "id", TG_FORMAT_MAX_POINTS, &id) != 0) return -1;
        if (id != i) {
            xml_attr(x, k, "id", text, sizeof text);
            return xml_fail(x, xml_attr_pos(x, k, "id"), "expected path point id %zu (the ids count from 0 in order), found \"%s\"", i, text);
        }
        snprintf(text, sizeof text, "path point %zu", i);
        if (sv_child(x, k, "pos", text, &pos) != 0 || sv_xyz(x, pos, &pl->points[3 * i]) != 0) return -1;
        pl->cell_points[i] = i;
    }
    pl->point_count = n;
    pl->cell_count = 1;
    pl->cell_start[0] = 0, pl->cell_start[1] = n;
    return 0;
}

/* The path's id, which its contour groups name (path_id), as cell array 'PathId'. */
static int keep_path_id(const xml_doc *x, size_t path, tg_polylines *pl)
{
    double id;
    char text[8];
    if (xml_attr(x, path, "id", text, sizeof text) < 0) return 0;
    if (xml_attr_number(x, path, "id", &id) != 0) return -1;
    if (!is_whole(id)) return xml_fail(x, xml_attr_pos(x, path, "id"), "expected a whole number as the path's id, found %g", id);
    tg_poly_array *a = tg_polylines_add_array(pl, 1, "PathId", 6, 1, 1);
    if (!a) return xml_fail(x, x->el[path].pos, "expected to find memory for the path's id, found none");
    a->values[0] = id;
    return 0;
}

static int read_path(const xml_doc *x, tg_polylines *pl)
{
    size_t path, step, steps, element, points;
    if (sv_top_element(x, "path", "a SimVascular path", &path) != 0 || sv_first_timestep(x, path, &step, &steps) != 0 ||
        sv_child(x, step, "path_element", "<timestep>", &element) != 0 || sv_child(x, element, "path_points", "<path_element>", &points) != 0 ||
        read_path_points(x, points, pl) != 0 || keep_path_id(x, path, pl) != 0)
        return -1;
    size_t controls = xml_child(x, element, "control_points", XML_NONE);
    int n = snprintf(pl->format, sizeof pl->format, "SimVascular path (%zu path points, %zu control points", pl->point_count,
                     controls == XML_NONE ? 0 : count_children(x, controls, "point"));
    if (n < 0 || (size_t)n >= sizeof pl->format) return 0;
    if (steps > 1) snprintf(pl->format + n, sizeof pl->format - (size_t)n, "; the first of %zu timesteps)", steps);
    else snprintf(pl->format + n, sizeof pl->format - (size_t)n, ")");
    return 0;
}

int tg_sv_path_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    xml_doc x;
    int rc = xml_parse(&x, data, size, name, err);
    if (rc == 0) rc = read_path(&x, out);
    xml_free(&x);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
