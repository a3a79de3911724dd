#define _POSIX_C_SOURCE 200809L /* popen */
/* The readers of other programs' centreline files (src/formats/) and what
 * turns their points and cells into paths (src/model/polylines.c): good
 * files read exactly, and a bad corpus (cut files, wrong lengths, bad
 * base64, corrupt zlib, huge counts, offsets past the end) refused with
 * exact messages. tests/vtk_writers.sh checks the files of VTK's own
 * writers. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <zlib.h>

#include "3dgen/polylines.h"

static const char *bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

/* ---- building files ---- */

typedef struct buf { unsigned char *d; size_t n, cap; } buf;

static void put(buf *b, const void *p, size_t n)
{
    if (b->n + n > b->cap) {
        b->cap = (b->n + n) * 2 + 64;
        b->d = realloc(b->d, b->cap);
        assert_non_null(b->d);
    }
    memcpy(b->d + b->n, p, n);
    b->n += n;
}

static void puts_(buf *b, const char *s) { put(b, s, strlen(s)); }

static void put_u(buf *b, uint64_t v, int bytes, int big)
{
    unsigned char c[8];
    for (int i = 0; i < bytes; i++) c[big ? bytes - 1 - i : i] = (unsigned char)(v >> (8 * i));
    put(b, c, (size_t)bytes);
}

static void put_f32(buf *b, float f, int big)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    put_u(b, u, 4, big);
}

static void put_f64(buf *b, double f, int big)
{
    uint64_t u;
    memcpy(&u, &f, 8);
    put_u(b, u, 8, big);
}

static void base64(buf *out, const unsigned char *d, size_t n)
{
    static const char A[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (size_t i = 0; i < n; i += 3) {
        uint32_t w = (uint32_t)d[i] << 16 | (i + 1 < n ? (uint32_t)d[i + 1] << 8 : 0) | (i + 2 < n ? d[i + 2] : 0);
        char q[4] = {A[w >> 18 & 63], A[w >> 12 & 63], i + 1 < n ? A[w >> 6 & 63] : '=', i + 2 < n ? A[w & 63] : '='};
        put(out, q, 4);
    }
}

static tg_polylines legacy_ok(const unsigned char *d, size_t n)
{
    tg_polylines pl;
    tg_error err;
    int rc = tg_vtk_legacy_parse(d, n, "t.vtk", &pl, &err);
    if (rc != 0) fail_msg("%s", err.message);
    return pl;
}

static tg_polylines xml_ok(const unsigned char *d, size_t n)
{
    tg_polylines pl;
    tg_error err;
    int rc = tg_vtk_xml_parse(d, n, "t.vtp", &pl, &err);
    if (rc != 0) fail_msg("%s", err.message);
    return pl;
}

static void legacy_fails(const unsigned char *d, size_t n, const char *message)
{
    tg_polylines pl;
    tg_error err;
    assert_int_equal(tg_vtk_legacy_parse(d, n, "t.vtk", &pl, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(pl.points);
    assert_int_equal(pl.point_array_count, 0);
}

static void xml_fails(const unsigned char *d, size_t n, const char *message)
{
    tg_polylines pl;
    tg_error err;
    assert_int_equal(tg_vtk_xml_parse(d, n, "t.vtp", &pl, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(pl.points);
    assert_int_equal(pl.cell_count, 0);
}

static void legacy_text_fails(const char *text, const char *message) { legacy_fails((const unsigned char *)text, strlen(text), message); }
static void xml_text_fails(const char *text, const char *message) { xml_fails((const unsigned char *)text, strlen(text), message); }

/* Three points on one line cell, with a radius; a vertex cell first. */
static const char LEGACY42[] =
    "# vtk DataFile Version 4.2\n"
    "a test\n"
    "ASCII\n"
    "DATASET POLYDATA\n"
    "FIELD FieldData 1\n"
    "Title 1 1 int\n"
    "7\n"
    "POINTS 3 float\n"
    "0 0 0 1 0 0 2 1 0\n"
    "VERTICES 1 2\n"
    "1 0\n"
    "LINES 1 4\n"
    "3 0 1 2\n"
    "POLYGONS 1 4\n"
    "3 0 1 2\n"
    "CELL_DATA 3\n"
    "SCALARS GroupIds int 1\n"
    "LOOKUP_TABLE default\n"
    "9 4 8\n"
    "POINT_DATA 3\n"
    "SCALARS Radius double\n"
    "LOOKUP_TABLE default\n"
    "0.5 0.25 0.125\n"
    "VECTORS Tangent float\n"
    "1 0 0 1 0 0 1 0 0\n"
    "FIELD FieldData 2\n"
    "Mass%20Flow 1 3 float\n"
    "1 2 3\n"
    "Other 2 5 float\n"
    "1 2 3 4 5 6 7 8 9 10\n";

static void test_legacy_ascii_42(void **state)
{
    (void)state;
    tg_polylines pl = legacy_ok((const unsigned char *)LEGACY42, strlen(LEGACY42));
    assert_string_equal(pl.format, "VTK legacy 4.2 ASCII");
    assert_int_equal(pl.point_count, 3);
    assert_true(pl.points[3] == 1.0 && pl.points[7] == 1.0);
    assert_int_equal(pl.cell_count, 1);
    assert_int_equal(pl.cell_start[1], 3);
    assert_int_equal(pl.cell_points[2], 2);
    assert_int_equal(pl.vertex_cells, 1);
    assert_int_equal(pl.polygon_cells, 1);
    /* The cell data's second value is the line's (vertices come first). */
    const tg_poly_array *g = tg_polylines_find(&pl, 1, "GroupIds");
    assert_non_null(g);
    assert_int_equal(g->tuples, 1);
    assert_true(g->values[0] == 4.0);
    const tg_poly_array *r = tg_polylines_find(&pl, 0, "Radius");
    assert_non_null(r);
    assert_true(r->values[2] == 0.125);
    assert_int_equal(tg_polylines_find(&pl, 0, "Tangent")->components, 3);
    assert_non_null(tg_polylines_find(&pl, 0, "Mass Flow"));
    assert_null(tg_polylines_find(&pl, 0, "Other"));  /* 5 tuples: not per point */
    assert_int_equal(pl.point_array_count, 3);
    tg_polylines_free(&pl);
}

static void test_legacy_ascii_51(void **state)
{
    (void)state;
    static const char T[] =
        "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\n"
        "POINTS 4 double\n0 0 0 1 0 0 2 0 0 3 1 0\n\n"
        "LINES 3 5\nOFFSETS vtktypeint64\n0 3 5\nCONNECTIVITY vtktypeint64\n0 1 2 2 3\n"
        "POINT_DATA 4\nFIELD FieldData 1\nMaximumInscribedSphereRadius 1 4 double\n1 1 1 1\n"
        "METADATA\nINFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 1\n\n";
    tg_polylines pl = legacy_ok((const unsigned char *)T, strlen(T));
    assert_string_equal(pl.format, "VTK legacy 5.1 ASCII");
    assert_int_equal(pl.cell_count, 2);
    assert_int_equal(pl.cell_start[1], 3);
    assert_int_equal(pl.cell_start[2], 5);
    assert_int_equal(pl.cell_points[4], 3);
    assert_non_null(tg_polylines_find(&pl, 0, "MaximumInscribedSphereRadius"));
    tg_polylines_free(&pl);
}

/* A BINARY 4.2 or 5.1 file of two points on one line; big-endian. */
static buf legacy_binary(int version5)
{
    buf b = {0};
    puts_(&b, version5 ? "# vtk DataFile Version 5.1\nx\nBINARY\nDATASET POLYDATA\nPOINTS 2 float\n"
                       : "# vtk DataFile Version 4.2\nx\nBINARY\nDATASET POLYDATA\nPOINTS 2 float\n");
    float p[6] = {1, 2, 3, 4, 5, 6};
    for (int i = 0; i < 6; i++) put_f32(&b, p[i], 1);
    if (version5) {
        puts_(&b, "\nLINES 2 2\nOFFSETS vtktypeint64\n");
        put_u(&b, 0, 8, 1), put_u(&b, 2, 8, 1);
        puts_(&b, "\nCONNECTIVITY vtktypeint64\n");
        put_u(&b, 0, 8, 1), put_u(&b, 1, 8, 1);
    } else {
        puts_(&b, "\nLINES 1 3\n");
        put_u(&b, 2, 4, 1), put_u(&b, 0, 4, 1), put_u(&b, 1, 4, 1);
    }
    puts_(&b, "\nPOINT_DATA 2\nSCALARS Radius double 1\nLOOKUP_TABLE default\n");
    put_f64(&b, 0.75, 1), put_f64(&b, 0.5, 1);
    puts_(&b, "\n");
    return b;
}

static void test_legacy_binary(void **state)
{
    (void)state;
    for (int v5 = 0; v5 < 2; v5++) {
        buf b = legacy_binary(v5);
        tg_polylines pl = legacy_ok(b.d, b.n);
        assert_string_equal(pl.format, v5 ? "VTK legacy 5.1 BINARY" : "VTK legacy 4.2 BINARY");
        assert_int_equal(pl.point_count, 2);
        assert_true(pl.points[0] == 1 && pl.points[5] == 6);
        assert_int_equal(pl.cell_count, 1);
        assert_int_equal(pl.cell_points[1], 1);
        assert_true(tg_polylines_find(&pl, 0, "Radius")->values[0] == 0.75);
        tg_polylines_free(&pl);
        free(b.d);
    }
}

static void test_legacy_bad(void **state)
{
    (void)state;
    legacy_text_fails("", "t.vtk:1:1: expected '# vtk DataFile Version', found the end of the file");
    legacy_text_fails("X Y Z\n", "t.vtk:1:1: expected '# vtk DataFile Version', found 'X Y Z?'");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n",
                      "t.vtk:4:9: expected POLYDATA (a centreline's dataset type), found 'UNSTRUCTURED_GRID'");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nTEXT\n", "t.vtk:3:1: expected ASCII or BINARY, found 'TEXT'");
    /* Cut in the middle of the points. */
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 0\n",
                      "t.vtk:7:1: expected number 6 of 6 of POINTS, found the end of the file");
    /* A huge count in a small file: refused before allocating. */
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 19999999 float\n0 0 0\n",
                      "t.vtk:5:22: expected 59999997 numbers of POINTS, found only 7 bytes left in the file");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 99999999999 float\n",
                      "t.vtk:5:8: expected the number of points of at most 20000000, found 99999999999");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 x\n",
                      "t.vtk:6:5: expected number 3 of 3 of POINTS, found 'x'");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\nLINES 1 3\n2 0 1\n",
                      "t.vtk:7:10: expected point ids below 1 (the points) in LINES, found 1");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nLINES 1 3\n5 0 1\n",
                      "t.vtk:7:10: expected cell 1 of LINES to fit in the list's 3 values, found a count of 5");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nLINES 1 4\n2 0 1 1\n",
                      "t.vtk:7:10: expected LINES's 1 cells to use all 4 values of the list, found 3 used");
    /* A count that leaves no room for the next cell's (a fuzzer's find). */
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nLINES 2 5\n4 0 1 0 1\n",
                      "t.vtk:7:10: expected cell 1 of LINES to fit in the list's 5 values, found a count of 4");
    legacy_text_fails("# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\n"
                      "LINES 2 2\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1\n",
                      "t.vtk:7:10: expected LINES offset 2 from 0 to 2, found 3");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nPOINT_DATA 3\n"
                      "SCALARS r float\nLOOKUP_TABLE default\n1 2 3\n",
                      "t.vtk:7:1: expected POINT_DATA 2 (the points), found 3");
    /* A second POINT_DATA of another size. */
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nPOINT_DATA 2\n"
                      "SCALARS r float\nLOOKUP_TABLE default\n1 2\nPOINT_DATA 1\nSCALARS Radius float\nLOOKUP_TABLE default\n1\n",
                      "t.vtk:11:1: expected POINT_DATA 2 (the points), found 1");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nPOINT_DATA 2\n"
                      "SCALARS r float\n1 2\n",
                      "t.vtk:9:3: expected LOOKUP_TABLE after SCALARS, found '2'");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 1 1\nCELLS 1 3\n",
                      "t.vtk:7:1: expected POINTS, VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, POINT_DATA or CELL_DATA, found 'CELLS'");
    legacy_text_fails("# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 bit\n",
                      "t.vtk:5:10: expected a data type (unsigned_char, char, short, int, long, vtktypeint64, float, double...), found 'bit'");
    /* Binary: every cut of a good file is refused (never read past the end), with byte offsets. */
    buf b = legacy_binary(0);
    legacy_fails(b.d, 81, "t.vtk:byte 68: expected 24 bytes of POINTS, found 13 before the end of the file");
    for (size_t n = 0; n < b.n; n++) {
        /* Exactly n bytes, so that a read past them is a sanitizer's error. */
        unsigned char *cut = malloc(n ? n : 1);
        memcpy(cut, b.d, n);
        tg_polylines pl;
        tg_error err;
        int rc = tg_vtk_legacy_parse(cut, n, "t.vtk", &pl, &err);
        if (rc == 0) tg_polylines_free(&pl);
        /* A cut file reads only where the cut leaves whole sections (from the end of the points on). */
        if (n < 92 && rc == 0) fail_msg("a cut after %zu bytes was read", n);
        free(cut);
    }
    free(b.d);
    b = legacy_binary(1);
    size_t lines = 0;
    for (size_t i = 0; i + 5 < b.n; i++)
        if (!memcmp(b.d + i, "LINES", 5)) lines = i;
    b.d[lines + 6] = '9';  /* LINES 9 2: nine offsets */
    legacy_fails(b.d, b.n, "t.vtk:byte 197: expected CONNECTIVITY, found 'SCALARS'");
    free(b.d);
}

/* ---- VTK XML ---- */

enum { ASCII, BINARY, RAW, B64 };

typedef struct xml_opts { int mode, zlib, header64, big; } xml_opts;

/* The bytes of one array as VTK stores them: a byte count, or the zlib
 * block header and blocks (blocks of 16 bytes: several, the last shorter). */
static buf payload(const xml_opts *o, const buf *data, buf *header_only)
{
    buf h = {0}, body = {0};
    int w = o->header64 ? 8 : 4;
    if (!o->zlib) {
        put_u(&h, data->n, w, o->big);
        put(&body, data->d, data->n);
    } else {
        size_t bs = 16, nb = (data->n + bs - 1) / bs, last = data->n % bs;
        put_u(&h, nb, w, o->big), put_u(&h, bs, w, o->big), put_u(&h, last, w, o->big);
        for (size_t i = 0; i < nb; i++) {
            size_t len = i + 1 == nb && last ? last : bs;
            unsigned char z[128];
            uLongf zn = sizeof z;
            assert_int_equal(compress2(z, &zn, data->d + i * bs, len, 9), Z_OK);
            put_u(&h, zn, w, o->big);
            put(&body, z, zn);
        }
    }
    buf all = {0};
    put(&all, h.d, h.n);
    put(&all, body.d, body.n);
    if (header_only) *header_only = h;
    else free(h.d);
    free(body.d);
    return all;
}

/* Three points on one line cell, with a radius and a cell array, in the given form. */
static buf xml_doc(const xml_opts *o)
{
    static const char *const NAMES[] = {"MaximumInscribedSphereRadius", "GroupIds", "Points", "connectivity", "offsets"};
    static const char *const TYPES[] = {"Float64", "UInt8", "Float32", "Int64", "Int32"};
    static const char *const ASCII_VALUES[] = {"0.5 0.25 0.125", "6", "0 0 0 1 0 0 2 1 0", "0 1 2", "3"};
    buf data[5] = {{0}};
    put_f64(&data[0], 0.5, o->big), put_f64(&data[0], 0.25, o->big), put_f64(&data[0], 0.125, o->big);
    put_u(&data[1], 6, 1, o->big);
    float p[9] = {0, 0, 0, 1, 0, 0, 2, 1, 0};
    for (int i = 0; i < 9; i++) put_f32(&data[2], p[i], o->big);
    for (int i = 0; i < 3; i++) put_u(&data[3], (uint64_t)i, 8, o->big);
    put_u(&data[4], 3, 4, o->big);
    buf doc = {0}, appended = {0};
    char line[512];
    snprintf(line, sizeof line, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"%s\" header_type=\"%s\"%s>\n",
             o->big ? "BigEndian" : "LittleEndian", o->header64 ? "UInt64" : "UInt32", o->zlib ? " compressor=\"vtkZLibDataCompressor\"" : "");
    puts_(&doc, line);
    puts_(&doc, "<PolyData>\n<Piece NumberOfPoints=\"3\" NumberOfLines=\"1\">\n");
    static const char *const OPEN[] = {"<PointData>\n", "<CellData>\n", "<Points>\n", "<Lines>\n", ""};
    static const char *const CLOSE[] = {"</PointData>\n", "</CellData>\n", "</Points>\n", "", "</Lines>\n"};
    for (int a = 0; a < 5; a++) {
        puts_(&doc, OPEN[a]);
        const char *format = o->mode == ASCII ? "ascii" : o->mode == BINARY ? "binary" : "appended";
        snprintf(line, sizeof line, "<DataArray type=\"%s\" Name=\"%s\"%s format=\"%s\"", TYPES[a], NAMES[a],
                 a == 2 ? " NumberOfComponents=\"3\"" : "", format);
        puts_(&doc, line);
        if (o->mode == RAW || o->mode == B64) {
            snprintf(line, sizeof line, " offset=\"%zu\"/>\n", appended.n);
            puts_(&doc, line);
            buf h;
            buf pay = payload(o, &data[a], &h);
            if (o->mode == RAW) put(&appended, pay.d, pay.n);
            else base64(&appended, h.d, h.n), base64(&appended, pay.d + h.n, pay.n - h.n);  /* separately, as VTK does */
            free(pay.d), free(h.d);
        } else {
            puts_(&doc, ">\n");
            if (o->mode == ASCII) puts_(&doc, ASCII_VALUES[a]);
            else {
                buf h;
                buf pay = payload(o, &data[a], &h);
                if (o->zlib) base64(&doc, h.d, h.n), base64(&doc, pay.d + h.n, pay.n - h.n);
                else base64(&doc, pay.d, pay.n);  /* header and data in one run */
                free(pay.d), free(h.d);
            }
            puts_(&doc, "\n<InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\" length=\"2\"><Value index=\"0\">0</Value></InformationKey>\n");
            puts_(&doc, "</DataArray>\n");
        }
        puts_(&doc, CLOSE[a]);
        free(data[a].d);
    }
    puts_(&doc, "<Polys/>\n</Piece>\n</PolyData>\n");
    if (o->mode == RAW || o->mode == B64) {
        puts_(&doc, o->mode == RAW ? "<AppendedData encoding=\"raw\">\n   _" : "<AppendedData encoding=\"base64\">\n   _");
        put(&doc, appended.d, appended.n);
        puts_(&doc, "\n</AppendedData>\n");
    }
    puts_(&doc, "</VTKFile>\n");
    free(appended.d);
    return doc;
}

static void check_three_points(const tg_polylines *pl)
{
    assert_int_equal(pl->point_count, 3);
    assert_true(pl->points[3] == 1 && pl->points[6] == 2 && pl->points[7] == 1);
    assert_int_equal(pl->cell_count, 1);
    assert_int_equal(pl->cell_start[1], 3);
    assert_int_equal(pl->cell_points[2], 2);
    const tg_poly_array *r = tg_polylines_find(pl, 0, "MaximumInscribedSphereRadius");
    assert_non_null(r);
    assert_true(r->values[0] == 0.5 && r->values[2] == 0.125);
    assert_true(tg_polylines_find(pl, 1, "GroupIds")->values[0] == 6);
}

static void test_xml_every_form(void **state)
{
    (void)state;
    int forms = 0;
    for (int mode = ASCII; mode <= B64; mode++)
        for (int z = 0; z < 2; z++)
            for (int h = 0; h < 2; h++)
                for (int big = 0; big < 2; big++) {
                    if (mode == ASCII && (z || h)) continue;
                    xml_opts o = {mode, z, h, big};
                    buf doc = xml_doc(&o);
                    tg_polylines pl = xml_ok(doc.d, doc.n);
                    check_three_points(&pl);
                    tg_polylines_free(&pl);
                    free(doc.d);
                    forms++;
                }
    assert_int_equal(forms, 26);
}

static void test_xml_format_named(void **state)
{
    (void)state;
    xml_opts o = {RAW, 1, 1, 1};
    buf doc = xml_doc(&o);
    tg_polylines pl = xml_ok(doc.d, doc.n);
    assert_string_equal(pl.format, "VTK XML PolyData (appended raw, zlib, UInt64 headers, big-endian)");
    tg_polylines_free(&pl);
    free(doc.d);
}

static void test_xml_pieces(void **state)
{
    (void)state;
    /* Two pieces, each with its own point numbers from 0. */
    static const char T[] =
        "<VTKFile type=\"PolyData\" version=\"1.0\"><PolyData>\n"
        "<Piece NumberOfPoints=\"2\" NumberOfLines=\"1\"><PointData><DataArray type=\"Float32\" Name=\"Radius\" format=\"ascii\">1 2</DataArray></PointData>\n"
        "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0</DataArray></Points>\n"
        "<Lines><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1</DataArray>"
        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines></Piece>\n"
        "<Piece NumberOfPoints=\"3\" NumberOfLines=\"1\"><PointData><DataArray type=\"Float32\" Name=\"Radius\" format=\"ascii\">3 4 5</DataArray></PointData>\n"
        "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">5 0 0 6 0 0 7 0 0</DataArray></Points>\n"
        "<Lines><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">2 1 0</DataArray>"
        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Lines></Piece>\n"
        "</PolyData></VTKFile>\n";
    tg_polylines pl = xml_ok((const unsigned char *)T, strlen(T));
    assert_int_equal(pl.point_count, 5);
    assert_int_equal(pl.cell_count, 2);
    assert_int_equal(pl.cell_start[2], 5);
    assert_int_equal(pl.cell_points[2], 4);  /* the second piece's point 2 */
    assert_int_equal(pl.cell_points[4], 2);
    const tg_poly_array *r = tg_polylines_find(&pl, 0, "Radius");
    assert_int_equal(r->tuples, 5);
    assert_true(r->values[4] == 5);
    tg_polylines_free(&pl);
    /* A second piece without the first's arrays. */
    char *bad = strdup(T);
    char *second = strstr(strstr(bad, "Name=\"Radius\"") + 1, "Name=\"Radius\"");
    memcpy(second, "Name=\"Radios\"", 13);
    xml_fails((const unsigned char *)bad, strlen(bad),
              "t.vtp:5:56: expected the arrays of the first piece in piece 2, found 'Radios' with 1 component");
    free(bad);
}

/* Replaces the first `from` in a document by `to`. */
static buf edited(const xml_opts *o, const char *from, const char *to)
{
    buf doc = xml_doc(o);
    size_t m = strlen(from), k = strlen(to);
    for (size_t i = 0; i + m <= doc.n; i++)
        if (!memcmp(doc.d + i, from, m)) {
            buf out = {0};
            put(&out, doc.d, i);
            put(&out, to, k);
            put(&out, doc.d + i + m, doc.n - i - m);
            free(doc.d);
            return out;
        }
    fail_msg("no '%s' in the document", from);
    return doc;
}

static void xml_edit_fails(const xml_opts *o, const char *from, const char *to, const char *message)
{
    buf b = edited(o, from, to);
    xml_fails(b.d, b.n, message);
    free(b.d);
}

static size_t find_in(const buf *b, const char *s)
{
    for (size_t i = 0; i + strlen(s) <= b->n; i++)
        if (!memcmp(b->d + i, s, strlen(s))) return i;
    fail_msg("no '%s'", s);
    return 0;
}

static void test_xml_bad(void **state)
{
    (void)state;
    xml_opts ascii = {ASCII, 0, 0, 0}, binary = {BINARY, 0, 0, 0}, raw = {RAW, 0, 1, 0}, zraw = {RAW, 1, 0, 0};
    xml_text_fails("", "t.vtp:1:1: expected a <VTKFile> element, found the end of the file");
    xml_text_fails("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n</VTKFile>\n",
                   "t.vtp:2:16: expected type=\"PolyData\" (a .vtp centreline), found \"UnstructuredGrid\"");
    xml_text_fails("<VTKFile type=\"PolyData\">\n<PolyData>\n<Piece>\n</PolyData>\n",
                   "t.vtp:4:1: expected </Piece>, found '</PolyData>'");
    xml_text_fails("<VTKFile type=\"PolyData\"><PolyData>", "t.vtp:1:36: expected </PolyData>, found the end of the file");
    xml_text_fails("<!DOCTYPE x [<!ENTITY a \"b\">]>", "t.vtp:1:1: expected an element, found '<!DOCTYPE' (no DTDs or CDATA in VTK files)");
    xml_text_fails("<VTKFile type=PolyData>", "t.vtp:1:15: expected a quoted attribute value, found 'PolyData>'");
    xml_edit_fails(&ascii, "0 0 0 1 0 0 2 1 0", "0 0 0 1 0 0 2 1", "t.vtp:19:1: expected 9 numbers in 'Points', found only 16 characters");
    xml_edit_fails(&ascii, "0 0 0 1 0 0 2 1 0", "0 0 0 1 0 0 2 1 0 7", "t.vtp:19:19: expected 9 numbers in 'Points', found more: '7'");
    xml_edit_fails(&ascii, "0 1 2", "0 1 3", "t.vtp:24:1: expected point ids from 0 to 2 (the piece's points) in the line connectivity, found 3");
    xml_edit_fails(&ascii, "NumberOfPoints=\"3\"", "NumberOfPoints=\"19999999\"",
                   "t.vtp:19:1: expected 59999997 numbers in 'Points', found only 18 characters");
    xml_edit_fails(&ascii, "NumberOfPoints=\"3\"", "NumberOfPoints=\"-3\"", "t.vtp:4:24: expected NumberOfPoints from 0 to 20000000, found \"-3\"");
    xml_edit_fails(&ascii, "Float32", "Float16",
                   "t.vtp:18:18: expected a DataArray type (Float32, Float64, Int32, Int64, UInt8...), found \"Float16\"");
    xml_edit_fails(&binary, "format=\"binary\"", "format=\"base64\"",
                   "t.vtp:6:71: expected format=\"ascii\", \"binary\" or \"appended\" in 'MaximumInscribedSphereRadius', found \"base64\"");
    /* Base64: a character outside it; a byte count that is not the array's. */
    xml_edit_fails(&binary, "\nGAAAAA", "\nGAA!AA", "t.vtp:byte 259: expected a base64 character, found '!'");
    xml_edit_fails(&binary, "\nGAAAAA", "\nGQAAAA", "t.vtp:byte 256: expected a byte count of 24 for 'MaximumInscribedSphereRadius' (3 values of 8 bytes), found 25");
    /* zlib: corrupt data, and a header claiming more than zlib can give. */
    /* Appended raw: an offset past the end; a cut section. */
    xml_edit_fails(&raw, "offset=\"0\"", "offset=\"9999\"",
                   "t.vtp:6:89: expected an offset from 0 to 130 (the appended data's size) in 'MaximumInscribedSphereRadius', found \"9999\"");
    buf b = xml_doc(&raw);
    size_t us = find_in(&b, "\n   _") + 5;
    xml_fails(b.d, us + 30, "t.vtp:22:4: expected </AppendedData> after the appended data, found the end of the file");
    free(b.d);
    b = xml_doc(&zraw);
    us = find_in(&b, "\n   _") + 5;
    /* Every cut of the appended data is refused, never read past. */
    for (size_t n = us; n < b.n - 28; n++) {
        buf cut = {0};
        put(&cut, b.d, n);
        puts_(&cut, "</AppendedData></VTKFile>");
        tg_polylines pl;
        tg_error err;
        int rc = tg_vtk_xml_parse(cut.d, cut.n, "t.vtp", &pl, &err);
        if (rc == 0) tg_polylines_free(&pl);
        assert_int_equal(rc, -1);
        free(cut.d);
    }
    /* Corrupt zlib data (its header), then a huge declared block count. */
    b.d[us + 20] ^= 0x55;
    xml_fails(b.d, b.n, "t.vtp:byte 777: expected compressed block 1 of 2 in 'MaximumInscribedSphereRadius' to inflate to 16 bytes, found corrupt zlib data");
    b.d[us + 20] ^= 0x55;
    b.d[us] = 0xff, b.d[us + 1] = 0xff, b.d[us + 2] = 0xff, b.d[us + 3] = 0x7f;
    xml_fails(b.d, b.n, "t.vtp:byte 757: expected at most 50 compressed blocks in 'MaximumInscribedSphereRadius' (the bytes left), found 2147483647");
    free(b.d);
}

/* ---- points and cells to paths ---- */

/* A set of n points on the x axis (x = index) with the given cells. */
static tg_polylines soup(size_t n, const size_t *start, size_t cells, const size_t *ids, const char *radius_name)
{
    tg_polylines pl;
    memset(&pl, 0, sizeof pl);
    pl.point_count = n;
    pl.points = calloc(3 * n, sizeof(double));
    for (size_t i = 0; i < n; i++) pl.points[3 * i] = (double)i, pl.points[3 * i + 1] = (double)(i * i % 7);
    pl.cell_count = cells;
    pl.cell_start = malloc((cells + 1) * sizeof(size_t));
    memcpy(pl.cell_start, start, (cells + 1) * sizeof(size_t));
    pl.cell_points = malloc((start[cells] + 1) * sizeof(size_t));
    memcpy(pl.cell_points, ids, start[cells] * sizeof(size_t));
    if (radius_name) {
        tg_poly_array *r = tg_polylines_add_array(&pl, 0, radius_name, strlen(radius_name), 1, n);
        for (size_t i = 0; i < n; i++) r->values[i] = 0.5;
    }
    return pl;
}

static void test_line_soup_joined(void **state)
{
    (void)state;
    /* A Y of two-point segments, out of order and some reversed: 0-1-2-3
     * the trunk, 3-4-5 and 3-6-7 the branches. */
    size_t start[] = {0, 2, 4, 6, 8, 10, 12, 14};
    size_t ids[] = {4, 3, 1, 0, 5, 4, 1, 2, 3, 2, 3, 6, 7, 6};
    tg_polylines pl = soup(8, start, 7, ids, "Radius");
    tg_polylines_options opt = {0};
    tg_polylines_result res;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_polylines_to_centreline(&pl, "y.vtp", &opt, &c, &res, &err), 0);
    assert_true(res.stitched);
    assert_string_equal(res.radius_from, "array 'Radius'");
    assert_int_equal(c.path_count, 3);
    assert_int_equal(c.row_count, 4 + 3 + 3);
    size_t lengths[3] = {c.paths[0].count, c.paths[1].count, c.paths[2].count};
    int four = 0;
    for (int p = 0; p < 3; p++) four += lengths[p] == 4;
    assert_int_equal(four, 1);
    /* Every path runs between point 0 or 5 or 7 (an end) and 3 (the fork). */
    for (size_t p = 0; p < 3; p++) {
        double a = c.rows[c.paths[p].first].x, b = c.rows[c.paths[p].first + c.paths[p].count - 1].x;
        assert_true(a == 3 || b == 3);
    }
    assert_true(c.rows[0].r == 0.977f && c.rows[0].b == 0.608f);  /* the default tube colour */
    tg_centreline_free(&c);
    tg_polylines_free(&pl);
}

static void test_vmtk_groups_once(void **state)
{
    (void)state;
    /* Two centrelines split into groups: trunk (group 0) twice, then each branch. */
    size_t start[] = {0, 3, 6, 9, 12};
    size_t ids[] = {0, 1, 2, 2, 3, 4, 5, 6, 7, 7, 8, 9};
    tg_polylines pl = soup(10, start, 4, ids, "MaximumInscribedSphereRadius");
    tg_poly_array *g = tg_polylines_add_array(&pl, 1, "GroupIds", 8, 1, 4);
    double groups[] = {0, 1, 0, 2};
    memcpy(g->values, groups, sizeof groups);
    tg_polylines_options opt = {0};
    tg_polylines_result res;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_polylines_to_centreline(&pl, "v.vtp", &opt, &c, &res, &err), 0);
    assert_int_equal(c.path_count, 3);
    assert_int_equal(res.duplicate_groups, 1);
    assert_int_equal(res.cells_used, 3);
    assert_true(c.rows[c.paths[2].first].x == 7);  /* the third cell (trunk again) left out */
    tg_centreline_free(&c);
    /* Without GroupIds: every cell a path. */
    strcpy(pl.cell_arrays[0].name, "Other");
    assert_int_equal(tg_polylines_to_centreline(&pl, "v.vtp", &opt, &c, &res, &err), 0);
    assert_int_equal(c.path_count, 4);
    tg_centreline_free(&c);
    tg_polylines_free(&pl);
}

static void test_radius_choice(void **state)
{
    (void)state;
    size_t start[] = {0, 3};
    size_t ids[] = {0, 1, 2};
    tg_polylines pl = soup(3, start, 1, ids, "Thickness");
    tg_poly_array *t = tg_polylines_add_array(&pl, 0, "Tangent", 7, 3, 3);
    (void)t;
    tg_polylines_options opt = {0};
    tg_polylines_result res;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message,
                        "r.vtk: expected a radius point array (MaximumInscribedSphereRadius or Radius; or give --radius-array NAME or --radius R), "
                        "found point arrays 'Thickness' and 'Tangent'");
    assert_null(c.rows);
    opt.radius_array = "Width";
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message, "r.vtk: --radius-array: expected a point array named 'Width', found point arrays 'Thickness' and 'Tangent'");
    opt.radius_array = "Tangent";
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message, "r.vtk: expected the radius array 'Tangent' to have 1 component, found 3");
    opt.radius_array = "Thickness";
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), 0);
    assert_string_equal(res.radius_from, "array 'Thickness'");
    assert_true(c.rows[1].major == 0.5 && c.rows[1].minor == 0.5);
    tg_centreline_free(&c);
    opt.radius_array = NULL, opt.radius = 2.5;
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), 0);
    assert_string_equal(res.radius_from, "--radius 2.5");
    assert_true(c.rows[2].major == 2.5);
    tg_centreline_free(&c);
    pl.point_arrays[0].values[1] = -1;
    opt.radius_array = "Thickness", opt.radius = 0;
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message, "r.vtk: point 1: expected a radius greater than 0 in array 'Thickness', found -1");
    pl.point_arrays[0].tuples = 2;
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message, "r.vtk: expected the radius array 'Thickness' to have 3 values (the points), found 2");
    pl.point_arrays[0].tuples = 3;
    pl.cell_points[2] = 3;
    assert_int_equal(tg_polylines_to_centreline(&pl, "r.vtk", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message, "r.vtk: expected point ids below 3 (the points) in the line cells, found 3");
    tg_polylines_free(&pl);
}

static void test_repeated_points_dropped(void **state)
{
    (void)state;
    size_t start[] = {0, 4, 6};
    size_t ids[] = {0, 1, 1, 2, 2, 2};  /* the second cell is one point twice: no path */
    tg_polylines pl = soup(3, start, 2, ids, "Radius");
    tg_polylines_options opt = {0};
    tg_polylines_result res;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_polylines_to_centreline(&pl, "d.vtk", &opt, &c, &res, &err), 0);
    assert_int_equal(c.path_count, 1);
    assert_int_equal(c.row_count, 3);
    tg_centreline_free(&c);
    tg_polylines_free(&pl);
}

static void test_surface_refused(void **state)
{
    (void)state;
    static const char T[] = "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
                            "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points>\n"
                            "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray>"
                            "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>\n"
                            "</Piece></PolyData></VTKFile>";
    tg_polylines pl = xml_ok((const unsigned char *)T, strlen(T));
    assert_int_equal(pl.polygon_cells, 1);
    tg_polylines_options opt = {.radius = 1};
    tg_polylines_result res;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_polylines_to_centreline(&pl, "s.vtp", &opt, &c, &res, &err), -1);
    assert_string_equal(err.message, "s.vtp: expected line cells, found 1 polygon and 0 triangle strips: a surface, not a centreline");
    tg_polylines_free(&pl);
}

static void test_detect(void **state)
{
    (void)state;
    const unsigned char *legacy = (const unsigned char *)"# vtk DataFile Version 4.2\n";
    assert_int_equal(tg_format_detect("a.txt", legacy, 27), TG_FORMAT_VTK_LEGACY);
    assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)"\n <?xml v", 9), TG_FORMAT_VTK_XML);
    assert_int_equal(tg_format_detect("a", (const unsigned char *)"<VTKFile ", 9), TG_FORMAT_VTK_XML);
    assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)"X Y Z R\n", 8), TG_FORMAT_TEXT);
    assert_int_equal(tg_format_detect("a.vtk", (const unsigned char *)"", 0), TG_FORMAT_VTK_LEGACY);
    assert_int_equal(tg_format_detect("a.vtp", (const unsigned char *)"garbage", 7), TG_FORMAT_VTK_XML);
}

/* ---- the command ---- */

static char *capture(const char *args, int *status)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s %s 2>&1", bin(), args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t cap = 1 << 16, n = 0, got;
    char *out = malloc(cap);
    while ((got = fread(out + n, 1, cap - 1 - n, p)) > 0) n += got;
    out[n] = 0;
    int st = pclose(p);
    *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return out;
}

static void test_info_on_the_sample(void **state)
{
    (void)state;
    int status;
    char *out = capture("info data/bifurcation.vtp", &status);
    assert_int_equal(status, 0);
    assert_non_null(strstr(out, "format:       VTK XML PolyData (ascii, UInt32 headers, little-endian)\n"));
    assert_non_null(strstr(out, "point arrays: 'MaximumInscribedSphereRadius' (1 component)\n"));
    assert_non_null(strstr(out, "cell arrays:  'BranchIds' (1 component)\n"));
    assert_non_null(strstr(out, "radius from:  array 'MaximumInscribedSphereRadius'\n"));
    assert_non_null(strstr(out, "paths:        3\n"));
    assert_non_null(strstr(out, "bounds:       x -6.823 to 6.823, y 0 to 1.5, z 0 to 33.106\n"));
    assert_non_null(strstr(out, "radius:       1.46 to 3\n"));
    free(out);
    out = capture("info data/bifurcation.vtp --radius 0.75", &status);
    assert_int_equal(status, 0);
    assert_non_null(strstr(out, "radius from:  --radius 0.75\n"));
    assert_non_null(strstr(out, "radius:       0.75 to 0.75\n"));
    free(out);
    out = capture("info data/bifurcation.vtp --radius-array BranchIds", &status);
    assert_int_equal(status, 1);
    assert_string_equal(out, "data/bifurcation.vtp: --radius-array: expected a point array named 'BranchIds', found point arrays "
                             "'MaximumInscribedSphereRadius'\n");
    free(out);
    out = capture("info data/model2.txt --radius 2", &status);
    assert_int_equal(status, 1);
    assert_string_equal(out, "data/model2.txt: --radius: expected a file of points and lines (.vtk, .vtp, .swc, .pth, .mrk.json), found a text centreline, which gives its own radius\n");
    free(out);
    out = capture("info data/bifurcation.vtp --radius 0", &status);
    assert_int_equal(status, 2);
    assert_string_equal(out, "3dgen info: --radius: expected a radius above 0 and at most 1e7, found '0' (see 3dgen info --help)\n");
    free(out);
}

/* tests/bad-vtk/expected.tsv: each file's exit status and first line of
 * stderr from 3dgen render, which leaves the output as it was. */
static void test_bad_vtk_files(void **state)
{
    (void)state;
    static const char KEEP[] = "an older image\n";
    size_t size;
    char *table = tg_read_text("tests/bad-vtk/expected.tsv", &size);
    assert_non_null(table);
    int cases = 0;
    system("mkdir -p build/test-output/bad-vtk");
    for (char *line = strtok(table, "\n"); line; line = strtok(NULL, "\n")) {
        if (line[0] == '#') continue;
        char *tab1 = strchr(line, '\t'), *tab2 = tab1 ? strchr(tab1 + 1, '\t') : NULL;
        assert_non_null(tab2);
        *tab1 = 0, *tab2 = 0;
        FILE *f = fopen("build/test-output/bad-vtk/out.png", "wb");
        assert_non_null(f);
        fputs(KEEP, f);
        fclose(f);
        char args[600];
        int status;
        snprintf(args, sizeof args, "render tests/bad-vtk/%s -o build/test-output/bad-vtk/out.png", line);
        char *out = capture(args, &status);
        char *nl = strchr(out, '\n');
        if (nl) *nl = 0;
        assert_string_equal(out, tab2 + 1);
        assert_int_equal(status, atoi(tab1 + 1));
        free(out);
        char *kept = tg_read_text("build/test-output/bad-vtk/out.png", NULL);
        assert_non_null(kept);
        assert_string_equal(kept, KEEP);
        free(kept);
        cases++;
    }
    free(table);
    assert_int_equal(cases, 11);
}

static void test_vtk_writers(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "BIN=%s sh tests/vtk_writers.sh", bin());
    int st = system(cmd);
    int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    if (rc == 77) skip();
    assert_int_equal(rc, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_legacy_ascii_42),
        cmocka_unit_test(test_legacy_ascii_51),
        cmocka_unit_test(test_legacy_binary),
        cmocka_unit_test(test_legacy_bad),
        cmocka_unit_test(test_xml_every_form),
        cmocka_unit_test(test_xml_format_named),
        cmocka_unit_test(test_xml_bad),
        cmocka_unit_test(test_xml_pieces),
        cmocka_unit_test(test_line_soup_joined),
        cmocka_unit_test(test_vmtk_groups_once),
        cmocka_unit_test(test_radius_choice),
        cmocka_unit_test(test_repeated_points_dropped),
        cmocka_unit_test(test_surface_refused),
        cmocka_unit_test(test_detect),
        cmocka_unit_test(test_info_on_the_sample),
        cmocka_unit_test(test_bad_vtk_files),
        cmocka_unit_test(test_vtk_writers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
