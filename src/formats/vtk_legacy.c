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
#include "common.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct lexer {
    const unsigned char *d;
    size_t n, pos;
    const char *name;
    tg_error *err;
    int binary, version5;
    size_t header_end;      /* where the binary part of a BINARY file starts */
} lexer;

typedef struct token { const unsigned char *s; size_t n, pos; } token;

typedef struct cells { size_t count, pos; size_t *start, *ids; } cells;  /* a section's cells, as read, and where */

static int fail_at(lexer *lx, size_t pos, const char *fmt, ...)
{
    char what[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (lx->binary && pos >= lx->header_end) return format_fail(lx->err, "%s:byte %zu: %s", lx->name, pos, what);
    size_t line, column;
    text_position(lx->d, lx->n, pos, &line, &column);
    return format_fail(lx->err, "%s:%zu:%zu: %s", lx->name, line, column, what);
}

static int is_blank(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/* The next word; n == 0 at the end of the file. */
static token next_word(lexer *lx)
{
    while (lx->pos < lx->n && is_blank(lx->d[lx->pos])) lx->pos++;
    token t = {lx->d + lx->pos, 0, lx->pos};
    while (lx->pos < lx->n && !is_blank(lx->d[lx->pos])) lx->pos++;
    t.n = lx->pos - t.pos;
    return t;
}

static int is(const token *t, const char *w) { return t->n == strlen(w) && memcmp(t->s, w, t->n) == 0; }

static const char *shown(const token *t, char *buf, size_t size)
{
    if (t->n == 0) return "the end of the file";
    return excerpt(t->s, t->n, buf, size);
}

static int expected(lexer *lx, const token *t, const char *what)
{
    char q[40];
    return fail_at(lx, t->pos, "expected %s, found %s", what, shown(t, q, sizeof q));
}

/* A whole number from 0 to max. */
static int read_count(lexer *lx, const char *what, size_t max, size_t *out)
{
    token t = next_word(lx);
    size_t v = 0;
    int ok = t.n > 0 && t.n <= 12;
    for (size_t i = 0; ok && i < t.n; i++) {
        if (t.s[i] < '0' || t.s[i] > '9') ok = 0;
        else v = v * 10 + (size_t)(t.s[i] - '0');
    }
    if (!ok) return expected(lx, &t, what);
    if (v > max) return fail_at(lx, t.pos, "expected %s of at most %zu, found %zu", what, max, v);
    *out = v;
    return 0;
}

/* The end of a keyword line: the binary data starts after its newline. */
static int end_line(lexer *lx)
{
    while (lx->pos < lx->n && (lx->d[lx->pos] == ' ' || lx->d[lx->pos] == '\t' || lx->d[lx->pos] == '\r')) lx->pos++;
    if (lx->pos < lx->n && lx->d[lx->pos] == '\n') {
        lx->pos++;
        return 0;
    }
    token t = next_word(lx);
    return expected(lx, &t, "the end of the line");
}

static int type_kind(const token *t, value_kind *k)
{
    static const struct { const char *name; value_kind kind; } TYPES[] = {
        {"unsigned_char", K_U8}, {"char", K_I8}, {"signed_char", K_I8}, {"unsigned_short", K_U16}, {"short", K_I16},
        {"unsigned_int", K_U32}, {"int", K_I32}, {"unsigned_long", K_U64}, {"long", K_I64}, {"vtktypeint64", K_I64},
        {"vtktypeuint64", K_U64}, {"vtkIdType", K_I32}, {"float", K_F32}, {"double", K_F64}};
    for (size_t i = 0; i < sizeof TYPES / sizeof TYPES[0]; i++)
        if (is(t, TYPES[i].name)) return *k = TYPES[i].kind, 0;
    return -1;
}

static int read_type(lexer *lx, value_kind *k)
{
    token t = next_word(lx);
    if (type_kind(&t, k) != 0)
        return expected(lx, &t, "a data type (unsigned_char, char, short, int, long, vtktypeint64, float, double...)");
    return 0;
}

/* count values of kind k (ASCII numbers or big-endian binary) into out
 * (NULL: read past them). `what` names them in messages. */
static int read_values(lexer *lx, value_kind k, size_t count, double *out, const char *what)
{
    if (lx->binary) {
        if (end_line(lx) != 0) return -1;
        size_t size = (size_t)kind_size(k);
        if (count > (lx->n - lx->pos) / size)
            return fail_at(lx, lx->pos, "expected %zu bytes of %s, found %zu before the end of the file", count * size, what, lx->n - lx->pos);
        if (out)
            for (size_t i = 0; i < count; i++) out[i] = decode_value(lx->d + lx->pos + i * size, k, 1);
        lx->pos += count * size;
        return 0;
    }
    /* Each number takes at least two bytes with its separator: a count
     * beyond that is refused before the array is made. */
    if (count > (lx->n - lx->pos + 1) / 2)
        return fail_at(lx, lx->pos, "expected %zu numbers of %s, found only %zu bytes left in the file", count, what, lx->n - lx->pos);
    for (size_t i = 0; i < count; i++) {
        token t = next_word(lx);
        double v;
        if (text_number(t.s, t.n, &v) != 0) {
            char e[120];
            snprintf(e, sizeof e, "number %zu of %zu of %s", i + 1, count, what);
            return expected(lx, &t, e);
        }
        if (k < K_F32 && !is_whole(v)) {
            char e[120];
            snprintf(e, sizeof e, "a whole number (number %zu of %s)", i + 1, what);
            return expected(lx, &t, e);
        }
        if (out) out[i] = v;
    }
    return 0;
}

static int no_memory(lexer *lx) { return fail_at(lx, lx->pos, "expected to find memory for the data, found none"); }

/* An array's name: VTK writes spaces in names as %20. */
static void array_name(const token *t, char *buf, size_t size)
{
    size_t o = 0;
    for (size_t i = 0; i < t->n && o + 1 < size; i++) {
        if (t->s[i] == '%' && i + 2 < t->n && t->s[i + 1] == '2' && t->s[i + 2] == '0') buf[o++] = ' ', i += 2;
        else buf[o++] = (char)t->s[i];
    }
    buf[o] = 0;
}

/* Reads tuples x components values into a new point (cell 0) or cell array. */
static int read_array(lexer *lx, tg_polylines *pl, int cell, const token *name, value_kind k, int components, size_t tuples)
{
    char nm[TG_POLY_NAME];
    array_name(name, nm, sizeof nm);
    if (tuples > TG_FORMAT_MAX_IDS / (size_t)components)
        return fail_at(lx, name->pos, "expected at most %u values in array '%s', found %zu", TG_FORMAT_MAX_IDS, nm, tuples * (size_t)components);
    /* Check the length before allocating. */
    size_t save = lx->pos;
    size_t count = tuples * (size_t)components;
    if (lx->binary ? count > (lx->n - lx->pos) / (size_t)kind_size(k) : count > (lx->n - lx->pos + 1) / 2)
        return read_values(lx, k, count, NULL, nm);
    lx->pos = save;
    tg_poly_array *a = tg_polylines_add_array(pl, cell, nm, strlen(nm), components, tuples);
    if (!a) return no_memory(lx);
    return read_values(lx, k, count, a->values, nm);
}

/* A FIELD block's arrays: "NAME COMPONENTS TUPLES TYPE" and the values
 * (or NULL_ARRAY). `tuples` is the data's size (0 for the dataset's own
 * field data, which is read past). */
static int read_field(lexer *lx, tg_polylines *pl, int cell, size_t tuples, int keep)
{
    size_t arrays;
    token fname = next_word(lx);
    if (fname.n == 0) return expected(lx, &fname, "the field's name");
    if (read_count(lx, "the number of arrays", 100000, &arrays) != 0) return -1;
    for (size_t i = 0; i < arrays; i++) {
        token name = next_word(lx);
        if (name.n == 0) return expected(lx, &name, "an array's name");
        if (is(&name, "NULL_ARRAY")) continue;
        size_t comps, n;
        value_kind k;
        if (read_count(lx, "the number of components", TG_FORMAT_MAX_COMPONENTS, &comps) != 0) return -1;
        if (comps == 0) return fail_at(lx, lx->pos - 1, "expected at least 1 component, found 0");
        if (read_count(lx, "the number of tuples", TG_FORMAT_MAX_IDS, &n) != 0) return -1;
        if (read_type(lx, &k) != 0) return -1;
        if (keep && n == tuples) {
            if (read_array(lx, pl, cell, &name, k, (int)comps, n) != 0) return -1;
        } else if (read_values(lx, k, comps * n, NULL, "a field array") != 0)
            return -1;
        /* VTK writes METADATA after an array that has information keys. */
        size_t save = lx->pos;
        token t = next_word(lx);
        lx->pos = save;
        if (is(&t, "METADATA")) {
            next_word(lx);
            while (lx->pos < lx->n && !(lx->d[lx->pos] == '\n' && lx->pos + 1 < lx->n && lx->d[lx->pos + 1] == '\n')) lx->pos++;
        }
    }
    return 0;
}

/* The attributes of POINT_DATA or CELL_DATA until the next section. */
static int read_attribute(lexer *lx, tg_polylines *pl, int cell, size_t tuples, const token *t)
{
    token name;
    value_kind k;
    size_t comps = 1;
    if (is(t, "FIELD")) return read_field(lx, pl, cell, tuples, 1);
    if (is(t, "METADATA")) {
        while (lx->pos < lx->n && !(lx->d[lx->pos] == '\n' && lx->pos + 1 < lx->n && lx->d[lx->pos + 1] == '\n')) lx->pos++;
        return 0;
    }
    if (is(t, "LOOKUP_TABLE")) {  /* a colour table of its own: SIZE RGBA values */
        size_t size;
        if (next_word(lx).n == 0 || read_count(lx, "the table's size", TG_FORMAT_MAX_IDS / 4, &size) != 0) return -1;
        return read_values(lx, lx->binary ? K_U8 : K_F32, 4 * size, NULL, "the lookup table");
    }
    name = next_word(lx);
    if (name.n == 0) return expected(lx, &name, "the array's name");
    if (is(t, "COLOR_SCALARS")) {
        if (read_count(lx, "the number of values", TG_FORMAT_MAX_COMPONENTS, &comps) != 0) return -1;
        if (comps == 0) return fail_at(lx, lx->pos - 1, "expected at least 1 value per colour, found 0");
        return read_array(lx, pl, cell, &name, lx->binary ? K_U8 : K_F32, (int)comps, tuples);
    }
    if (is(t, "TEXTURE_COORDINATES")) {
        if (read_count(lx, "the dimension", 3, &comps) != 0) return -1;
        if (comps == 0) return fail_at(lx, lx->pos - 1, "expected a dimension from 1 to 3, found 0");
    }
    if (read_type(lx, &k) != 0) return -1;
    if (is(t, "SCALARS")) {
        /* An optional component count, then a LOOKUP_TABLE line (required). */
        size_t save = lx->pos;
        token c = next_word(lx);
        if (c.n && c.s[0] >= '0' && c.s[0] <= '9') {
            lx->pos = save;
            if (read_count(lx, "the number of components", 4, &comps) != 0) return -1;
            if (comps == 0) return fail_at(lx, lx->pos - 1, "expected 1 to 4 components, found 0");
            save = lx->pos;
            c = next_word(lx);
        }
        if (!is(&c, "LOOKUP_TABLE")) return expected(lx, &c, "LOOKUP_TABLE after SCALARS");
        if (next_word(lx).n == 0) return fail_at(lx, lx->pos, "expected the lookup table's name, found the end of the file");
        (void)save;
    } else if (is(t, "VECTORS") || is(t, "NORMALS")) {
        comps = 3;
    } else if (is(t, "TENSORS") || is(t, "TENSORS6")) {
        comps = is(t, "TENSORS") ? 9 : 6;
    } else if (!is(t, "TEXTURE_COORDINATES") && !is(t, "GLOBAL_IDS") && !is(t, "PEDIGREE_IDS")) {
        return expected(lx, t, "SCALARS, VECTORS, NORMALS, TEXTURE_COORDINATES, TENSORS, COLOR_SCALARS, FIELD or a section");
    }
    return read_array(lx, pl, cell, &name, k, (int)comps, tuples);
}

/* One cell section (VERTICES, LINES, POLYGONS or TRIANGLE_STRIPS). */
static int read_cells(lexer *lx, cells *out, const char *section)
{
    size_t a, b;
    if (read_count(lx, lx->version5 ? "the number of offsets" : "the number of cells", TG_FORMAT_MAX_CELLS, &a) != 0) return -1;
    if (read_count(lx, lx->version5 ? "the number of connectivity ids" : "the size of the cell list", TG_FORMAT_MAX_IDS, &b) != 0) return -1;
    if (out->start) return fail_at(lx, lx->pos, "expected one %s section, found a second", section);
    out->pos = lx->pos;
    size_t cells_n = lx->version5 ? (a ? a - 1 : 0) : a;
    size_t ids_n = lx->version5 ? b : (b >= a ? b - a : 0);
    if (!lx->version5 && b < a) return fail_at(lx, lx->pos, "expected a cell list of at least %zu values for %zu cells, found %zu", a, a, b);
    size_t need = lx->version5 ? a + b : b;  /* values, checked before allocating */
    if (lx->binary ? need > (lx->n - lx->pos) / 4 : need > (lx->n - lx->pos + 1) / 2)
        return fail_at(lx, lx->pos, "expected %zu values of %s, found only %zu bytes left in the file", need, section, lx->n - lx->pos);
    double *v = malloc((need ? need : 1) * sizeof *v);
    out->start = malloc((cells_n + 1) * sizeof *out->start);
    out->ids = malloc((ids_n ? ids_n : 1) * sizeof *out->ids);
    if (!v || !out->start || !out->ids) {
        free(v);
        return no_memory(lx);
    }
    size_t here = lx->pos;
    int rc = 0;
    if (lx->version5) {
        value_kind k;
        token t = next_word(lx);
        if (!is(&t, "OFFSETS")) rc = expected(lx, &t, "OFFSETS");
        if (!rc) rc = read_type(lx, &k);
        if (!rc) rc = read_values(lx, k, a, v, "the offsets");
        t = next_word(lx);
        if (!rc && !is(&t, "CONNECTIVITY")) rc = expected(lx, &t, "CONNECTIVITY");
        if (!rc) rc = read_type(lx, &k);
        if (!rc) rc = read_values(lx, k, b, v + a, "the connectivity");
        for (size_t c = 0; !rc && c < a; c++) {
            double lo = c ? v[c - 1] : 0, hi = c + 1 == a ? (double)b : (double)b;
            if (c == 0 && v[0] != 0) rc = fail_at(lx, here, "expected %s offsets starting at 0, found %g", section, v[0]);
            else if (!(v[c] >= lo && v[c] <= hi))
                rc = fail_at(lx, here, "expected %s offset %zu from %g to %g, found %g", section, c + 1, lo, hi, v[c]);
        }
        if (!rc && a && v[a - 1] != (double)b)
            rc = fail_at(lx, here, "expected the last %s offset to be %zu (the connectivity's size), found %g", section, b, v[a - 1]);
        for (size_t c = 0; !rc && c <= cells_n; c++) out->start[c] = a ? (size_t)v[c] : 0;
        for (size_t i = 0; !rc && i < b; i++) {
            if (!(v[a + i] >= 0 && v[a + i] <= (double)TG_FORMAT_MAX_POINTS))
                rc = fail_at(lx, here, "expected point ids from 0 to %u in %s, found %g", TG_FORMAT_MAX_POINTS, section, v[a + i]);
            else out->ids[i] = (size_t)v[a + i];
        }
    } else {
        rc = read_values(lx, lx->binary ? K_I32 : K_I64, b, v, section);
        size_t i = 0, o = 0;
        for (size_t c = 0; !rc && c < a; c++) {
            out->start[c] = o;
            /* Its ids, leaving a count for each cell after it. */
            size_t room = i < b ? b - i - 1 : 0, later = a - c - 1;
            if (i >= b || room < later || !(v[i] >= 0 && v[i] <= (double)(room - later))) {
                rc = fail_at(lx, here, "expected cell %zu of %s to fit in the list's %zu values, found a count of %g", c + 1, section, b,
                             i < b ? v[i] : 0.0);
                break;
            }
            size_t k = (size_t)v[i++];
            for (size_t j = 0; j < k; j++, i++) {
                if (!(v[i] >= 0 && v[i] <= (double)TG_FORMAT_MAX_POINTS)) {
                    rc = fail_at(lx, here, "expected point ids from 0 to %u in %s, found %g", TG_FORMAT_MAX_POINTS, section, v[i]);
                    break;
                }
                out->ids[o++] = (size_t)v[i];
            }
        }
        out->start[a] = o;
        if (!rc && i != b) rc = fail_at(lx, here, "expected %s's %zu cells to use all %zu values of the list, found %zu used", section, a, b, i);
    }
    free(v);
    out->count = cells_n;
    if (!out->start) out->count = 0;
    return rc;
}

static void free_cells(cells *c) { free(c->start), free(c->ids), memset(c, 0, sizeof *c); }

static int read_header(lexer *lx)
{
    static const char MAGIC[] = "# vtk DataFile Version ";
    size_t m = sizeof MAGIC - 1;
    if (lx->n < m || memcmp(lx->d, MAGIC, m) != 0) {
        token t = {lx->d, lx->n < 23 ? lx->n : 23, 0};
        return expected(lx, &t, "'# vtk DataFile Version'");
    }
    lx->pos = m;
    token v = next_word(lx);
    if (v.n < 3 || v.s[0] < '1' || v.s[0] > '9' || v.s[1] != '.') return expected(lx, &v, "a version such as 4.2 or 5.1");
    lx->version5 = v.s[0] >= '5';
    if (end_line(lx) != 0) return -1;
    while (lx->pos < lx->n && lx->d[lx->pos] != '\n') lx->pos++;  /* the title */
    token f = next_word(lx);
    if (is(&f, "BINARY")) lx->binary = 1;
    else if (!is(&f, "ASCII")) return expected(lx, &f, "ASCII or BINARY");
    token d = next_word(lx);
    if (!is(&d, "DATASET")) return expected(lx, &d, "DATASET");
    token p = next_word(lx);
    if (!is(&p, "POLYDATA")) return expected(lx, &p, "POLYDATA (a centreline's dataset type)");
    lx->header_end = lx->pos;
    return 0;
}

static int check_ids(lexer *lx, const cells *c, size_t points, const char *section)
{
    for (size_t i = 0; c->count && i < c->start[c->count]; i++)
        if (c->ids[i] >= points)
            return fail_at(lx, c->pos, "expected point ids below %zu (the points) in %s, found %zu", points, section, c->ids[i]);
    return 0;
}

static int read_body(lexer *lx, tg_polylines *pl, cells *sec)
{
    static const char *const SECTIONS[] = {"VERTICES", "LINES", "POLYGONS", "TRIANGLE_STRIPS"};
    int have_points = 0, data = -1;  /* data: 0 in POINT_DATA, 1 in CELL_DATA */
    size_t data_tuples = 0, cell_total = 0, point_data_pos = 0, cell_data_pos = 0;
    for (;;) {
        token t = next_word(lx);
        if (t.n == 0) break;
        int s = -1;
        for (int i = 0; i < 4; i++)
            if (is(&t, SECTIONS[i])) s = i;
        if (s >= 0) {
            if (read_cells(lx, &sec[s], SECTIONS[s]) != 0) return -1;
            data = -1;
        } else if (is(&t, "POINTS")) {
            value_kind k;
            if (have_points) return fail_at(lx, t.pos, "expected one POINTS section, found a second");
            if (read_count(lx, "the number of points", TG_FORMAT_MAX_POINTS, &pl->point_count) != 0 || read_type(lx, &k) != 0) return -1;
            size_t n = 3 * pl->point_count;
            if (lx->binary ? n > (lx->n - lx->pos) / (size_t)kind_size(k) : n > (lx->n - lx->pos + 1) / 2)
                return read_values(lx, k, n, NULL, "POINTS");
            pl->points = malloc((n ? n : 1) * sizeof *pl->points);
            if (!pl->points) return no_memory(lx);
            if (read_values(lx, k, n, pl->points, "POINTS") != 0) return -1;
            have_points = 1;
            data = -1;
        } else if (is(&t, "POINT_DATA") || is(&t, "CELL_DATA")) {
            data = is(&t, "CELL_DATA");
            if (read_count(lx, "the number of tuples", data ? TG_FORMAT_MAX_CELLS : TG_FORMAT_MAX_POINTS, &data_tuples) != 0) return -1;
            if (data) cell_data_pos = t.pos;
            else point_data_pos = t.pos;
        } else if (is(&t, "FIELD") && data < 0) {
            if (read_field(lx, pl, 0, 0, 0) != 0) return -1;  /* the dataset's own field data */
        } else if (data >= 0) {
            if (read_attribute(lx, pl, data, data_tuples, &t) != 0) return -1;
        } else {
            return expected(lx, &t, "POINTS, VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, POINT_DATA or CELL_DATA");
        }
    }
    if (!have_points) return fail_at(lx, lx->n, "expected a POINTS section, found the end of the file");
    for (int i = 0; i < 4; i++)
        if (check_ids(lx, &sec[i], pl->point_count, SECTIONS[i]) != 0) return -1;
    for (int i = 0; i < 4; i++) cell_total += sec[i].count;
    for (size_t i = 0; i < pl->point_array_count; i++)
        if (pl->point_arrays[i].tuples != pl->point_count)
            return fail_at(lx, point_data_pos, "expected POINT_DATA %zu (the points), found %zu", pl->point_count, pl->point_arrays[i].tuples);
    for (size_t i = 0; i < pl->cell_array_count; i++)
        if (pl->cell_arrays[i].tuples != cell_total)
            return fail_at(lx, cell_data_pos, "expected CELL_DATA %zu (the cells), found %zu", cell_total, pl->cell_arrays[i].tuples);
    return 0;
}

int tg_vtk_legacy_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    lexer lx = {data, size, 0, name, err, 0, 0, 0};
    cells sec[4] = {{0}};
    int rc = read_header(&lx);
    if (rc == 0) rc = read_body(&lx, out, sec);
    if (rc == 0) {
        /* Keep the lines; cell data runs over vertices, lines, polygons, strips in that order. */
        out->vertex_cells = sec[0].count, out->polygon_cells = sec[2].count, out->strip_cells = sec[3].count;
        out->cell_count = sec[1].count;
        out->cell_start = sec[1].start, out->cell_points = sec[1].ids;
        sec[1].start = sec[1].ids = NULL;
        if (out->cell_array_count && slice_cell_arrays(out, sec[0].count, sec[1].count) != 0) rc = no_memory(&lx);
        snprintf(out->format, sizeof out->format, "VTK legacy %.*s %s", 3, (const char *)data + 23, lx.binary ? "BINARY" : "ASCII");
    }
    for (int i = 0; i < 4; i++) free_cells(&sec[i]);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
