/* 3D Slicer markups curves (.mrk.json), src/formats/slicer.c on the JSON
 * reader src/formats/json.c: control points and per-point measurements
 * read exactly, closed curves, unplaced points, the coordinate system and
 * units named, strict JSON (RFC 8259) and a strict markups layout refused
 * with exact messages; tests/bad-mrk/ through the command. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/polylines.h"

#define OUT "build/test-output/slicer"

static void markups_ok(const char *text, tg_polylines *pl)
{
    tg_error err;
    if (tg_slicer_markups_parse((const unsigned char *)text, strlen(text), "m.json", pl, &err) != 0) fail_msg("%s", err.message);
}

static void markups_fail(const char *text, const char *message)
{
    tg_polylines pl;
    tg_error err;
    assert_int_equal(tg_slicer_markups_parse((const unsigned char *)text, strlen(text), "m.json", &pl, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(pl.points);
    assert_int_equal(pl.point_array_count, 0);
}

static const char CURVE[] =
    "{\"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#\",\n"
    " \"markups\": [{\"type\": \"Curve\", \"coordinateSystem\": \"RAS\", \"coordinateUnits\": \"mm\",\n"
    "  \"controlPoints\": [\n"
    "   {\"id\": \"1\", \"position\": [1.5, -2.0, 3e1], \"positionStatus\": \"defined\"},\n"
    "   {\"id\": \"2\", \"position\": [0, 0, 0], \"positionStatus\": \"undefined\"},\n"
    "   {\"id\": \"3\", \"label\": \"\\u00e9\\ud83d\\ude00\", \"position\": [-0.25, 1E-3, 2]},\n"
    "   {\"id\": \"4\", \"position\": [4, 5, 6], \"positionStatus\": \"preview\"}],\n"
    "  \"measurements\": [{\"name\": \"length\", \"value\": 12.5},\n"
    "                   {\"name\": \"Radius\", \"units\": \"mm\", \"controlPointValues\": [0.5, 99, 0.75, 1]},\n"
    "                   {\"name\": \"Curvature\", \"controlPointValues\": [0, 0, 0.1, 0.2]}]}]}\n";

static void test_curve(void **state)
{
    (void)state;
    tg_polylines pl;
    markups_ok(CURVE, &pl);
    assert_int_equal(pl.point_count, 3);  /* the unplaced point left out */
    static const double want[] = {1.5, -2.0, 30, -0.25, 1e-3, 2, 4, 5, 6};
    for (int i = 0; i < 9; i++) assert_true(pl.points[i] == want[i]);
    assert_int_equal(pl.cell_count, 1);
    assert_int_equal(pl.cell_start[1], 3);
    assert_int_equal(pl.point_array_count, 2);
    const tg_poly_array *r = tg_polylines_find(&pl, 0, "Radius"), *k = tg_polylines_find(&pl, 0, "Curvature");
    assert_non_null(r);
    assert_non_null(k);
    assert_int_equal(r->tuples, 3);
    assert_true(r->values[0] == 0.5 && r->values[1] == 0.75 && r->values[2] == 1);
    assert_true(k->values[0] == 0 && k->values[1] == 0.1 && k->values[2] == 0.2);
    assert_string_equal(pl.format, "3D Slicer markups (1 Curve, RAS, mm; 1 unplaced point left out)");
    tg_polylines_free(&pl);
}

/* A closed curve goes back to its first point; two curves make two cells
 * and their measurements one array; other markups are left out. */
static void test_closed_and_several(void **state)
{
    (void)state;
    static const char TEXT[] =
        "{\"markups\": [\n"
        " {\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [9, 9, 9]}]},\n"
        " {\"type\": \"ClosedCurve\", \"coordinateUnits\": [\"um\", \"UCUM\", \"micrometer\"], \"controlPoints\": [\n"
        "   {\"position\": [0, 0, 0]}, {\"position\": [1, 0, 0]}, {\"position\": [1, 1, 0]}],\n"
        "  \"measurements\": [{\"name\": \"Radius\", \"controlPointValues\": [1, 2, 3]}]},\n"
        " {\"type\": \"Curve\", \"coordinateSystem\": \"LPS\", \"coordinateUnits\": \"um\", \"controlPoints\": [\n"
        "   {\"position\": [5, 0, 0]}, {\"position\": [6, 0, 0]}],\n"
        "  \"measurements\": [{\"name\": \"Radius\", \"controlPointValues\": [4, 5]}]}]}";
    tg_polylines pl;
    markups_ok(TEXT, &pl);
    assert_int_equal(pl.point_count, 5);
    assert_int_equal(pl.cell_count, 2);
    static const size_t ids[] = {0, 1, 2, 0, 3, 4};
    assert_int_equal(pl.cell_start[1], 4);
    assert_int_equal(pl.cell_start[2], 6);
    for (int i = 0; i < 6; i++) assert_int_equal(pl.cell_points[i], ids[i]);
    const tg_poly_array *r = tg_polylines_find(&pl, 0, "Radius");
    for (int i = 0; i < 5; i++) assert_true(r->values[i] == i + 1);
    assert_string_equal(pl.format, "3D Slicer markups (1 Curve and 1 ClosedCurve, LPS by default, um; 1 other markup left out)");
    tg_polylines_options opt = {.radius_array = NULL};
    tg_polylines_result res;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_polylines_to_centreline(&pl, "m.json", &opt, &c, &res, &err), 0);
    assert_int_equal(c.path_count, 2);
    assert_int_equal(c.paths[0].count, 4);
    assert_true(c.rows[3].x == 0 && c.rows[3].y == 0 && c.rows[3].major == 1);
    tg_centreline_free(&c);
    tg_polylines_free(&pl);
}

/* RFC 8259's grammar, each break of it with its message. */
static void test_strict_json(void **state)
{
    (void)state;
    markups_fail("", "m.json:1:1: expected a value, found the end of the file");
    markups_fail("{\"markups\": [1, 2,]}", "m.json:1:19: expected a value (an object, array, string, number, true, false or null), found ']}'");
    markups_fail("{\"markups\": [], }", "m.json:1:17: expected a name in quotes after ',', found '}'");
    markups_fail("{\"markups\" []}", "m.json:1:12: expected ':' after the name, found '[]}'");
    markups_fail("{\"a\": \"x}", "m.json:1:7: expected the string's closing quote, found the end of the file");
    markups_fail("{\"a\": \"\\q\"}", "m.json:1:8: expected an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\u and a code point), found '\\q\"}'");
    markups_fail("{\"a\": \"\\ud800\"}", "m.json:1:8: expected an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\u and a code point), found '\\ud800\"}'");
    markups_fail("{\"a\": \"\x01\"}", "m.json:1:8: expected a control character in a string to be escaped, found byte \\x01");
    markups_fail("{\"a\": \"\xff\"}", "m.json:1:8: expected UTF-8 text in a string, found byte \\xff");
    markups_fail("{\"a\": 01}", "m.json:1:7: expected a number, found '01}'");
    markups_fail("{\"a\": -}", "m.json:1:7: expected a number, found '-}'");
    markups_fail("{\"a\": 1.}", "m.json:1:7: expected a number, found '1.}'");
    markups_fail("{\"a\": NaN}", "m.json:1:7: expected a value (an object, array, string, number, true, false or null), found 'NaN}'");
    markups_fail("{\"a\": 1e999}", "m.json:1:7: expected a number within double's range, found '1e999'");
    markups_fail("{\"a\": tru}", "m.json:1:7: expected a value (an object, array, string, number, true, false or null), found 'tru}'");
    markups_fail("{} {}", "m.json:1:4: expected the end of the file after the top value, found '{}'");
    markups_fail("// no comments\n{}", "m.json:1:1: expected a value (an object, array, string, number, true, false or null), found '//'");
    markups_fail("{\"markups\": [], \"markups\": []}", "m.json:1:17: expected each name once in an object, found a second '\"markups\":'");
    char deep[200] = "";
    for (int i = 0; i < 66; i++) strcat(deep, "[");
    markups_fail(deep, "m.json:1:66: expected objects and arrays nested at most 64 deep, found deeper");
}

/* The markups' layout, each missing or wrong part with its message. */
static void test_markups_refused(void **state)
{
    (void)state;
    markups_fail("[]", "m.json:1:1: expected an object of 3D Slicer markups, found an array");
    markups_fail("{\"@schema\": \"other-schema.json\", \"markups\": []}", "m.json:1:13: expected '@schema' to name markups-schema-v1.x.y.json, found '\"other-schema.json\"'");
    markups_fail("{\"markups\": {}}", "m.json:1:13: expected 'markups' in the file to be an array, found an object");
    markups_fail("{\"markups\": []}", "m.json:1:13: expected a markup of type Curve or ClosedCurve, found an empty 'markups' array");
    markups_fail("{\"markups\": [{\"type\": \"Line\"}, {\"type\": \"Plane\"}]}",
                 "m.json:1:13: expected a markup of type Curve or ClosedCurve, found 2 of other types (the first: Line)");
    markups_fail("{\"markups\": [{\"name\": \"c\"}]}", "m.json:1:14: expected 'type' in markup 1, found none");
    markups_fail("{\"markups\": [{\"type\": \"Curve\"}]}", "m.json:1:14: expected 'controlPoints' in markup 1, found none");
    markups_fail("{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": [{\"position\": [1, 2]}, {\"position\": [1, 2, 3]}]}]}",
                 "m.json:1:63: expected 3 numbers in the position of control point 1 of markup 1, found 2");
    markups_fail("{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": [{\"position\": [1, 2, 3, 4]}]}]}",
                 "m.json:1:73: expected 3 numbers in the position of control point 1 of markup 1, found more");
    markups_fail("{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": [{\"position\": [1, 2, 3], \"positionStatus\": \"lost\"}]}]}",
                 "m.json:1:92: expected 'positionStatus' in control point 1 of markup 1 to be \"defined\", \"preview\" or \"undefined\", found '\"lost\"'");
    markups_fail("{\"markups\": [{\"type\": \"ClosedCurve\", \"controlPoints\": [{\"position\": [1, 2, 3]}, {\"position\": [1, 2, 4]}]}]}",
                 "m.json:1:55: expected at least 3 placed control points in markup 1 (a ClosedCurve), found 2");
    markups_fail("{\"markups\": [{\"type\": \"Curve\", \"coordinateUnits\": [\"mm\", \"DCM\", \"mm\"], \"controlPoints\": []}]}",
                 "m.json:1:51: expected 'coordinateUnits' in markup 1 to be a unit (\"mm\") or a UCUM code ([\"mm\", \"UCUM\", \"millimeter\"]), found "
                 "'[\"mm\", \"DCM\", \"mm\"]'");
    static const char TWO[] = "{\"position\": [0, 0, 0]}, {\"position\": [0, 0, 1]}";
    char text[600];
    snprintf(text, sizeof text, "{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": [%s], \"measurements\": [{\"name\": \"Radius\", "
             "\"controlPointValues\": [1, null]}]}]}", TWO);
    markups_fail(text, "m.json:1:163: expected a number as value 2 of 'Radius', found null");
    snprintf(text, sizeof text, "{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": [%s], \"measurements\": [{\"name\": \"Radius\", "
             "\"controlPointValues\": [1, 2]}, {\"name\": \"Radius\", \"controlPointValues\": [1, 2]}]}]}", TWO);
    markups_fail(text, "m.json:1:209: expected one measurement named 'Radius' in markup 1, found a second");
    snprintf(text, sizeof text, "{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": [%s], \"measurements\": [{\"name\": \"Radius\", "
             "\"controlPointValues\": [1, 2]}]}, {\"type\": \"Curve\", \"controlPoints\": [%s]}]}", TWO, TWO);
    markups_fail(text, "m.json:1:170: expected a measurement 'Radius' with controlPointValues in markup 2, as in markup 1, found none");
}

/* data/coil.mrk.json, a Slicer curve of 49 control points with a Radius
 * measurement, through the command. */
static void test_the_sample(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT), 0);
    char line[1024];
    assert_int_equal(tg_run_3dgen(OUT, "info data/coil.mrk.json", line, sizeof line), 0);
    char *info = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(info);
    assert_non_null(strstr(info, "format:       3D Slicer markups (1 Curve, LPS, mm)\n"));
    assert_non_null(strstr(info, "point arrays: 'Radius' (1 component)\n"));
    assert_non_null(strstr(info, "radius from:  array 'Radius'\n"));
    assert_non_null(strstr(info, "rows:         49\npaths:        1\n"));
    assert_non_null(strstr(info, "bounds:       x -12 to 12, y -12 to 12, z 0 to 50.2655\n"));
    assert_non_null(strstr(info, "radius:       1.4 to 3\n"));
    free(info);
    assert_int_equal(tg_run_3dgen(OUT, "info data/coil.mrk.json --radius 0.5", line, sizeof line), 0);
    info = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(info, "radius from:  --radius 0.5\n"));
    free(info);
    tg_expect_3dgen(OUT, "info data/coil.mrk.json --radius-array Torsion", 1,
                    "data/coil.mrk.json: --radius-array: expected a point array named 'Torsion', found point arrays 'Radius'");
}

static void test_detect(void **state)
{
    (void)state;
    assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)"\xEF\xBB\xBF {\"markups\"", 14), TG_FORMAT_SLICER_MARKUPS);
    assert_int_equal(tg_format_detect("a.mrk.json", (const unsigned char *)"", 0), TG_FORMAT_SLICER_MARKUPS);
    assert_int_equal(tg_format_detect("a.json", (const unsigned char *)"junk", 4), TG_FORMAT_SLICER_MARKUPS);
    assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)"1 2 3 4\n", 8), TG_FORMAT_TEXT);
}

static void test_bad_files(void **state)
{
    (void)state;
    tg_expect_bad_corpus("tests/bad-mrk", 16);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curve),
        cmocka_unit_test(test_closed_and_several),
        cmocka_unit_test(test_strict_json),
        cmocka_unit_test(test_markups_refused),
        cmocka_unit_test(test_the_sample),
        cmocka_unit_test(test_detect),
        cmocka_unit_test(test_bad_files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
