/* VTK legacy files (.vtk), POLYDATA only: ASCII and BINARY (big-endian, as
 * the format says), versions up to 4.2 (cells as counts and ids) and 5.x
 * (cells as OFFSETS and CONNECTIVITY arrays).
 *
 * Kept: POINTS, LINES, and the POINT_DATA and CELL_DATA arrays (SCALARS,
 * VECTORS, NORMALS, TEXTURE_COORDINATES, TENSORS, COLOR_SCALARS, FIELD).
 * VERTICES, POLYGONS and TRIANGLE_STRIPS are read past (and counted);
 * METADATA blocks are skipped to their blank line. Every count is checked
 * against the bytes left before anything is allocated, and nothing is read
 * past the end. Messages: FILE:LINE:COLUMN in an ASCII file, FILE:byte N in
 * a BINARY one after its header (its lines are not text).
 */
#include "vtk_legacy.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct cells { size_t count, pos; size_t *start, *ids; } cells;  /* a section's cells, as read, and where */

/* Version 5: OFFSETS (a values, from 0 rising to b) then CONNECTIVITY (b
 * point ids), read into v and made into out's cells. */
static int cells_from_offsets(lexer *lx, cells *out, const char *section, size_t a, size_t b, double *v)
{
    size_t here = lx->pos, cells_n = a ? a - 1 : 0;
    value_kind k;
    int rc = 0;
    token t = legacy_next_word(lx);
    if (!legacy_is(&t, "OFFSETS")) rc = legacy_expected(lx, &t, "OFFSETS");
    if (!rc) rc = legacy_read_type(lx, &k);
    if (!rc) rc = legacy_read_values(lx, k, a, v, "the offsets");
    t = legacy_next_word(lx);
    if (!rc && !legacy_is(&t, "CONNECTIVITY")) rc = legacy_expected(lx, &t, "CONNECTIVITY");
    if (!rc) rc = legacy_read_type(lx, &k);
    if (!rc) rc = legacy_read_values(lx, k, b, v + a, "the connectivity");
    for (size_t c = 0; !rc && c < a; c++) {
        double lo = c ? v[c - 1] : 0, hi = (double)b;
        if (c == 0 && v[0] != 0) rc = legacy_fail_at(lx, here, "expected %s offsets starting at 0, found %g", section, v[0]);
        else if (!(v[c] >= lo && v[c] <= hi))
            rc = legacy_fail_at(lx, here, "expected %s offset %zu from %g to %g, found %g", section, c + 1, lo, hi, v[c]);
    }
    if (!rc && a && v[a - 1] != (double)b)
        rc = legacy_fail_at(lx, here, "expected the last %s offset to be %zu (the connectivity's size), found %g", section, b, v[a - 1]);
    for (size_t c = 0; !rc && c <= cells_n; c++) out->start[c] = a ? (size_t)v[c] : 0;
    for (size_t i = 0; !rc && i < b; i++) {
        if (!(v[a + i] >= 0 && v[a + i] <= (double)TG_FORMAT_MAX_POINTS))
            rc = legacy_fail_at(lx, here, "expected point ids from 0 to %u in %s, found %g", TG_FORMAT_MAX_POINTS, section, v[a + i]);
        else out->ids[i] = (size_t)v[a + i];
    }
    return rc;
}

/* Up to version 4.2: a list of b values, each of the a cells its count
 * then its point ids, read into v and made into out's cells. */
static int cells_from_counts(lexer *lx, cells *out, const char *section, size_t a, size_t b, double *v)
{
    size_t here = lx->pos;
    int rc = legacy_read_values(lx, lx->binary ? K_I32 : K_I64, b, v, section);
    size_t i = 0, o = 0;
    for (size_t c = 0; !rc && c < a; c++) {
        out->start[c] = o;
        /* Its ids, leaving a count for each cell after it. */
        size_t room = i < b ? b - i - 1 : 0, later = a - c - 1;
        if (i >= b || room < later || !(v[i] >= 0 && v[i] <= (double)(room - later))) {
            rc = legacy_fail_at(lx, here, "expected cell %zu of %s to fit in the list's %zu values, found a count of %g", c + 1, section, b,
                                i < b ? v[i] : 0.0);
            break;
        }
        size_t k = (size_t)v[i++];
        for (size_t j = 0; j < k; j++, i++) {
            if (!(v[i] >= 0 && v[i] <= (double)TG_FORMAT_MAX_POINTS)) {
                rc = legacy_fail_at(lx, here, "expected point ids from 0 to %u in %s, found %g", TG_FORMAT_MAX_POINTS, section, v[i]);
                break;
            }
            out->ids[o++] = (size_t)v[i];
        }
    }
    out->start[a] = o;
    if (!rc && i != b) rc = legacy_fail_at(lx, here, "expected %s's %zu cells to use all %zu values of the list, found %zu used", section, a, b, i);
    return rc;
}

/* One cell section (VERTICES, LINES, POLYGONS or TRIANGLE_STRIPS). */
static int read_cells(lexer *lx, cells *out, const char *section)
{
    size_t a, b;
    if (legacy_read_count(lx, lx->version5 ? "the number of offsets" : "the number of cells", TG_FORMAT_MAX_CELLS, &a) != 0) return -1;
    if (legacy_read_count(lx, lx->version5 ? "the number of connectivity ids" : "the size of the cell list", TG_FORMAT_MAX_IDS, &b) != 0) return -1;
    if (out->start) return legacy_fail_at(lx, lx->pos, "expected one %s section, found a second", section);
    out->pos = lx->pos;
    size_t cells_n = lx->version5 ? (a ? a - 1 : 0) : a;
    size_t ids_n = lx->version5 ? b : (b >= a ? b - a : 0);
    if (!lx->version5 && b < a) return legacy_fail_at(lx, lx->pos, "expected a cell list of at least %zu values for %zu cells, found %zu", a, a, b);
    size_t need = lx->version5 ? a + b : b;  /* values, checked before allocating */
    if (lx->binary ? need > (lx->n - lx->pos) / 4 : need > (lx->n - lx->pos + 1) / 2)
        return legacy_fail_at(lx, lx->pos, "expected %zu values of %s, found only %zu bytes left in the file", need, section, lx->n - lx->pos);
    double *v = malloc((need ? need : 1) * sizeof *v);
    out->start = malloc((cells_n + 1) * sizeof *out->start);
    out->ids = malloc((ids_n ? ids_n : 1) * sizeof *out->ids);
    int rc;
    if (!v || !out->start || !out->ids) rc = legacy_no_memory(lx);
    else if (lx->version5) rc = cells_from_offsets(lx, out, section, a, b, v);
    else rc = cells_from_counts(lx, out, section, a, b, v);
    free(v);
    out->count = out->start ? cells_n : 0;
    return rc;
}

static void free_cells(cells *c) { free(c->start), free(c->ids), memset(c, 0, sizeof *c); }

static int read_header(lexer *lx)
{
    static const char MAGIC[] = "# vtk DataFile Version ";
    size_t m = sizeof MAGIC - 1;
    if (lx->n < m || memcmp(lx->d, MAGIC, m) != 0) {
        token t = {lx->d, lx->n < 23 ? lx->n : 23, 0};
        return legacy_expected(lx, &t, "'# vtk DataFile Version'");
    }
    lx->pos = m;
    token v = legacy_next_word(lx);
    if (v.n < 3 || v.s[0] < '1' || v.s[0] > '9' || v.s[1] != '.') return legacy_expected(lx, &v, "a version such as 4.2 or 5.1");
    lx->version5 = v.s[0] >= '5';
    if (legacy_end_line(lx) != 0) return -1;
    while (lx->pos < lx->n && lx->d[lx->pos] != '\n') lx->pos++;  /* the title */
    token f = legacy_next_word(lx);
    if (legacy_is(&f, "BINARY")) lx->binary = 1;
    else if (!legacy_is(&f, "ASCII")) return legacy_expected(lx, &f, "ASCII or BINARY");
    token d = legacy_next_word(lx);
    if (!legacy_is(&d, "DATASET")) return legacy_expected(lx, &d, "DATASET");
    token p = legacy_next_word(lx);
    if (!legacy_is(&p, "POLYDATA")) return legacy_expected(lx, &p, "POLYDATA (a centreline's dataset type)");
    lx->header_end = lx->pos;
    return 0;
}

static int check_ids(lexer *lx, const cells *c, size_t points, const char *section)
{
    for (size_t i = 0; c->count && i < c->start[c->count]; i++)
        if (c->ids[i] >= points)
            return legacy_fail_at(lx, c->pos, "expected point ids below %zu (the points) in %s, found %zu", points, section, c->ids[i]);
    return 0;
}

static int read_body(lexer *lx, tg_polylines *pl, cells *sec)
{
    static const char *const SECTIONS[] = {"VERTICES", "LINES", "POLYGONS", "TRIANGLE_STRIPS"};
    int have_points = 0, data = -1;  /* data: 0 in POINT_DATA, 1 in CELL_DATA */
    size_t data_tuples = 0, cell_total = 0, point_data_pos = 0, cell_data_pos = 0;
    for (;;) {
        token t = legacy_next_word(lx);
        if (t.n == 0) break;
        int s = -1;
        for (int i = 0; i < 4; i++)
            if (legacy_is(&t, SECTIONS[i])) s = i;
        if (s >= 0) {
            if (read_cells(lx, &sec[s], SECTIONS[s]) != 0) return -1;
            data = -1;
        } else if (legacy_is(&t, "POINTS")) {
            value_kind k;
            if (have_points) return legacy_fail_at(lx, t.pos, "expected one POINTS section, found a second");
            if (legacy_read_count(lx, "the number of points", TG_FORMAT_MAX_POINTS, &pl->point_count) != 0 || legacy_read_type(lx, &k) != 0) return -1;
            size_t n = 3 * pl->point_count;
            if (lx->binary ? n > (lx->n - lx->pos) / (size_t)kind_size(k) : n > (lx->n - lx->pos + 1) / 2)
                return legacy_read_values(lx, k, n, NULL, "POINTS");
            pl->points = malloc((n ? n : 1) * sizeof *pl->points);
            if (!pl->points) return legacy_no_memory(lx);
            if (legacy_read_values(lx, k, n, pl->points, "POINTS") != 0) return -1;
            have_points = 1;
            data = -1;
        } else if (legacy_is(&t, "POINT_DATA") || legacy_is(&t, "CELL_DATA")) {
            data = legacy_is(&t, "CELL_DATA");
            if (legacy_read_count(lx, "the number of tuples", data ? TG_FORMAT_MAX_CELLS : TG_FORMAT_MAX_POINTS, &data_tuples) != 0) return -1;
            if (data) cell_data_pos = t.pos;
            else point_data_pos = t.pos;
        } else if (legacy_is(&t, "FIELD") && data < 0) {
            if (legacy_read_field(lx, pl, 0, 0, 0) != 0) return -1;  /* the dataset's own field data */
        } else if (data >= 0) {
            if (legacy_read_attribute(lx, pl, data, data_tuples, &t) != 0) return -1;
        } else {
            return legacy_expected(lx, &t, "POINTS, VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, POINT_DATA or CELL_DATA");
        }
    }
    if (!have_points) return legacy_fail_at(lx, lx->n, "expected a POINTS section, found the end of the file");
    for (int i = 0; i < 4; i++)
        if (check_ids(lx, &sec[i], pl->point_count, SECTIONS[i]) != 0) return -1;
    for (int i = 0; i < 4; i++) cell_total += sec[i].count;
    for (size_t i = 0; i < pl->point_array_count; i++)
        if (pl->point_arrays[i].tuples != pl->point_count)
            return legacy_fail_at(lx, point_data_pos, "expected POINT_DATA %zu (the points), found %zu", pl->point_count, pl->point_arrays[i].tuples);
    for (size_t i = 0; i < pl->cell_array_count; i++)
        if (pl->cell_arrays[i].tuples != cell_total)
            return legacy_fail_at(lx, cell_data_pos, "expected CELL_DATA %zu (the cells), found %zu", cell_total, pl->cell_arrays[i].tuples);
    return 0;
}

int tg_vtk_legacy_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    lexer lx = {.d = data, .n = size, .name = name, .err = err};
    cells sec[4] = {{0}};
    int rc = read_header(&lx);
    if (rc == 0) rc = read_body(&lx, out, sec);
    if (rc == 0) {
        /* Keep the lines; cell data runs over vertices, lines, polygons, strips in that order. */
        out->vertex_cells = sec[0].count, out->polygon_cells = sec[2].count, out->strip_cells = sec[3].count;
        out->cell_count = sec[1].count;
        out->cell_start = sec[1].start, out->cell_points = sec[1].ids;
        sec[1].start = sec[1].ids = NULL;
        if (out->cell_array_count && slice_cell_arrays(out, sec[0].count, sec[1].count) != 0) rc = legacy_no_memory(&lx);
        snprintf(out->format, sizeof out->format, "VTK legacy %.*s %s", 3, (const char *)data + 23, lx.binary ? "BINARY" : "ASCII");
    }
    for (int i = 0; i < 4; i++) free_cells(&sec[i]);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
