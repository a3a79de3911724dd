/* SimVascular paths (.pth) and contour groups (.ctgr), src/formats/sv_*.c:
 * path points read exactly, each contour's equal-area radius and the
 * interpolation by arc length between contours, the contour group found
 * beside the path or in the project's Segmentations folder, and bad files
 * (the XML, the layout, contours of another path) refused with exact
 * messages; tests/bad-pth/ through the command. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/polylines.h"

#define OUT "build/test-output/simvascular"
#define PI 3.14159265358979323846

/* A path of the given path points ("x y z;x y z;..."), as SimVascular writes one. */
static char *path_text(const char *id, const char *points)
{
    static char text[8192];
    size_t n = (size_t)snprintf(text, sizeof text,
                                "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<format version=\"1.0\" />\n<path id=\"%s\" method=\"0\">\n"
                                "  <timestep id=\"0\">\n    <path_element method=\"0\">\n      <control_points>\n"
                                "        <point id=\"0\" x=\"0\" y=\"0\" z=\"0\" />\n      </control_points>\n      <path_points>\n",
                                id);
    double x, y, z;
    int used, i = 0;
    for (const char *p = points; sscanf(p, "%lf %lf %lf%n", &x, &y, &z, &used) == 3; p += used + (p[used] == ';'), i++)
        n += (size_t)snprintf(text + n, sizeof text - n,
                              "        <path_point id=\"%d\">\n          <pos x=\"%.17g\" y=\"%.17g\" z=\"%.17g\" />\n"
                              "          <tangent x=\"0\" y=\"0\" z=\"1\" />\n          <rotation x=\"1\" y=\"0\" z=\"0\" />\n        </path_point>\n",
                              i, x, y, z);
    snprintf(text + n, sizeof text - n, "      </path_points>\n    </path_element>\n  </timestep>\n</path>\n");
    return text;
}

/* A contour group: contours as "ID x y z SIDES R;..." (a regular polygon of
 * SIDES corners at distance R around the point, across z). */
static char *contours_text(const char *path_id, const char *contours)
{
    static char text[16384];
    size_t n = (size_t)snprintf(text, sizeof text, "<?xml version=\"1.0\" ?>\n<format version=\"1.0\" />\n<contourgroup path_name=\"p\" path_id=\"%s\">\n"
                                "<timestep id=\"0\">\n", path_id);
    double x, y, z, r;
    int id, sides, used;
    for (const char *p = contours; sscanf(p, "%d %lf %lf %lf %d %lf%n", &id, &x, &y, &z, &sides, &r, &used) == 6; p += used + (p[used] == ';')) {
        n += (size_t)snprintf(text + n, sizeof text - n, "<contour type=\"Polygon\"><path_point id=\"%d\"><pos x=\"%.17g\" y=\"%.17g\" z=\"%.17g\" />"
                              "</path_point><contour_points>\n", id, x, y, z);
        for (int k = 0; k < sides; k++)
            n += (size_t)snprintf(text + n, sizeof text - n, "<point id=\"%d\" x=\"%.17g\" y=\"%.17g\" z=\"%.17g\" />\n", k,
                                  x + r * cos(2 * PI * k / sides), y + r * sin(2 * PI * k / sides), z);
        n += (size_t)snprintf(text + n, sizeof text - n, "</contour_points></contour>\n");
    }
    snprintf(text + n, sizeof text - n, "</timestep>\n</contourgroup>\n");
    return text;
}

static void path_ok(const char *text, tg_polylines *pl)
{
    tg_error err;
    if (tg_sv_path_parse((const unsigned char *)text, strlen(text), "p.pth", pl, &err) != 0) fail_msg("%s", err.message);
}

static void path_fails(const char *text, const char *message)
{
    tg_polylines pl;
    tg_error err;
    assert_int_equal(tg_sv_path_parse((const unsigned char *)text, strlen(text), "p.pth", &pl, &err), -1);
    assert_string_equal(err.message, message);
    assert_int_equal(pl.point_count, 0);
    assert_null(pl.points);
}

/* The radius the contours give pl (fails the test if they do not). */
static const tg_poly_array *radius_ok(tg_polylines *pl, const char *contours, size_t expected_contours)
{
    tg_error err;
    size_t n;
    if (tg_sv_contours_radius((const unsigned char *)contours, strlen(contours), "p.ctgr", pl, &n, &err) != 0) fail_msg("%s", err.message);
    assert_int_equal(n, expected_contours);
    const tg_poly_array *r = tg_polylines_find(pl, 0, "Radius");
    assert_non_null(r);
    assert_int_equal(r->tuples, pl->point_count);
    return r;
}

static void radius_fails(const char *path, const char *contours, const char *message)
{
    tg_polylines pl;
    tg_error err;
    size_t n;
    path_ok(path, &pl);
    assert_int_equal(tg_sv_contours_radius((const unsigned char *)contours, strlen(contours), "p.ctgr", &pl, &n, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(tg_polylines_find(&pl, 0, "Radius"));
    tg_polylines_free(&pl);
}

/* The equal-area radius of a regular polygon of n corners at distance r. */
static double polygon_radius(int n, double r) { return sqrt(0.5 * n * r * r * sin(2 * PI / n) / PI); }

static void test_path_points(void **state)
{
    (void)state;
    tg_polylines pl;
    path_ok(path_text("7", "0 0 0;1 2 3;-1.5 0.25 1e-3"), &pl);
    assert_int_equal(pl.point_count, 3);
    assert_int_equal(pl.cell_count, 1);
    assert_int_equal(pl.cell_start[1], 3);
    static const double want[] = {0, 0, 0, 1, 2, 3, -1.5, 0.25, 1e-3};
    for (int i = 0; i < 9; i++) assert_true(pl.points[i] == want[i]);
    for (size_t i = 0; i < 3; i++) assert_int_equal(pl.cell_points[i], i);
    const tg_poly_array *id = tg_polylines_find(&pl, 1, "PathId");
    assert_non_null(id);
    assert_true(id->values[0] == 7);
    assert_string_equal(pl.format, "SimVascular path (3 path points, 1 control points)");
    tg_polylines_free(&pl);
}

/* Contours at points 0 and 3 of a path whose steps are 1, 2 and 1 long:
 * the radius runs with the arc length (a quarter, then three quarters of
 * the way), not with the point count. */
static void test_radius_by_arc_length(void **state)
{
    (void)state;
    tg_polylines pl;
    path_ok(path_text("1", "0 0 0;0 0 1;0 0 3;0 0 4;0 0 6"), &pl);
    const tg_poly_array *r = radius_ok(&pl, contours_text("1", "3 0 0 4 36 2;0 0 0 0 4 1"), 2);
    double a = sqrt(2.0 / PI), b = polygon_radius(36, 2);  /* the square's area is 2 */
    assert_true(fabs(r->values[0] - a) < 1e-12);
    assert_true(fabs(r->values[1] - (a + 0.25 * (b - a))) < 1e-12);
    assert_true(fabs(r->values[2] - (a + 0.75 * (b - a))) < 1e-12);
    assert_true(fabs(r->values[3] - b) < 1e-12);
    assert_true(fabs(r->values[4] - b) < 1e-12);  /* after the last contour: its radius */
    tg_polylines_free(&pl);
}

/* A path edited after its contours were drawn: the contours' path point
 * ids no longer fit, so each is placed where the path passes through it. */
static void test_contours_of_an_edited_path(void **state)
{
    (void)state;
    tg_polylines pl;
    path_ok(path_text("1", "0 0 0;0 0 2;0 0 4;0 0 8"), &pl);
    const tg_poly_array *r = radius_ok(&pl, contours_text("1", "17 0.1 0 1 8 1;40 0 0.2 6 8 3"), 2);
    double a = polygon_radius(8, 1), b = polygon_radius(8, 3);
    assert_true(fabs(r->values[0] - a) < 1e-12);
    assert_true(fabs(r->values[1] - (a + 0.2 * (b - a))) < 1e-12);  /* arc length 2 between 1 and 6 */
    assert_true(fabs(r->values[2] - (a + 0.6 * (b - a))) < 1e-12);
    assert_true(fabs(r->values[3] - b) < 1e-12);
    tg_polylines_free(&pl);
}

static void test_contours_refused(void **state)
{
    (void)state;
    const char *path = path_text("1", "0 0 0;0 0 2;0 0 4");
    radius_fails(path, contours_text("2", "1 0 0 2 8 1"), "p.ctgr:3:38: expected path_id=\"1\" (the path's id), found \"2\" (path 'p'): the contours of another path");
    radius_fails(path, contours_text("1", "1 0 0 2 8 1;2 3 0 4 8 1"),
                 "p.ctgr:15:44: expected contour 2 around the path (within its radius 0.94885 of it), found it 3 away: the contours were made on another path");
    radius_fails(path, contours_text("1", "1 0 0 2 8 1;1 0 0 2 8 2"),
                 "p.ctgr:15:25: expected one contour at each place along the path, found contours 1 and 2 both at arc length 2");
    radius_fails(path, contours_text("1", "1 0 0 2 2 1"), "p.ctgr:5:82: expected at least 3 points in <contour_points>, found 2");
    radius_fails(path, contours_text("1", "1 0 0 2 3 0"),
                 "p.ctgr:5:82: expected contour 1 to enclose an area (a radius above 0 and at most 1e7), found a radius of 0");
    radius_fails(path, contours_text("1", ""), "p.ctgr:4:1: expected a <contour> in <timestep>, found none");
    radius_fails(path, path, "p.ctgr:3:1: expected <contourgroup> (SimVascular contours), found <path>: a path, not the contours made on it");
}

static void test_path_refused(void **state)
{
    (void)state;
    path_fails("", "p.pth:1:1: expected an element, found the end of the file");
    path_fails("<format version=\"1.0\" />\n", "p.pth:2:1: expected <path> (a SimVascular path), found the end of the file");
    path_fails("<path id=\"1\"></path>", "p.pth:1:1: expected <timestep> in <path>, found none");
    path_fails("<path><timestep><path_element><path_points/></path_element></timestep></path>",
               "p.pth:1:31: expected at least 2 <path_point>s in <path_points>, found 0");
    path_fails("<path><timestep></path>", "p.pth:1:17: expected </timestep>, found '</path>'");
    path_fails("<path a=\"1\" a=\"2\"/>", "p.pth:1:13: expected each attribute once in an element, found a second 'a=\"2\"/>'");
    path_fails("<path a=1/>", "p.pth:1:9: expected a quoted attribute value, found '1/>'");
    path_fails("<path a=\"&nbsp;\"/>", "p.pth:1:10: expected an entity (&lt; &gt; &amp; &quot; &apos;), found '&nbsp;\"/>'");
    path_fails("<path><![CDATA[x]]></path>", "p.pth:1:7: expected an element, found '<![CDATA[x]]></path>' (no DTDs or CDATA sections in these files)");
    path_fails("x<path/>", "p.pth:1:1: expected an element, found text 'x<path/>'");
    path_fails("<path/></path>", "p.pth:1:8: expected no end tag outside the elements, found '</path>'");
    path_fails("<!-- a comment never closed", "p.pth:1:1: expected '-->' closing the comment, found the end of the file");
    char deep[400] = "";
    for (int i = 0; i < 65; i++) strcat(deep, "<a>");
    path_fails(deep, "p.pth:1:193: expected elements nested at most 64 deep, found deeper");
    char *text = path_text("1", "0 0 0;0 0 1");
    char *id = strstr(text, "<path_point id=\"1\"");
    memcpy(id, "<path_point id=\"2\"", 18);
    path_fails(text, "p.pth:15:25: expected path point id 1 (the ids count from 0 in order), found \"2\"");
    text = path_text("1.5", "0 0 0;0 0 1");
    path_fails(text, "p.pth:3:11: expected a whole number as the path's id, found 1.5");
    text = path_text("1", "0 0 0;0 0 1");
    memcpy(strstr(text, "<pos x=\"0\" y=\"0\" z=\"1\"") + 20, "x", 1);
    path_fails(text, "p.pth:16:31: expected a number in attribute z of <pos>, found \"x\"");
}

/* The contour group beside the path, else in Segmentations beside Paths;
 * --contours names another; the message says where it looked. */
static void test_contours_found(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT " && mkdir -p " OUT "/project/Paths " OUT "/project/Segmentations"), 0);
    const char *path = path_text("1", "0 0 0;0 0 2;0 0 4");
    tg_write_text(OUT "/vessel.pth", path);
    tg_write_text(OUT "/vessel.ctgr", contours_text("1", "1 0 0 2 4 1"));
    tg_write_text(OUT "/project/Paths/vessel.pth", path);
    tg_write_text(OUT "/project/Segmentations/vessel.ctgr", contours_text("1", "1 0 0 2 4 2"));
    tg_polylines pl;
    tg_error err;
    char from[160];
    assert_int_equal(tg_sv_path_read(OUT "/vessel.pth", NULL, 0, &pl, from, sizeof from, &err), 0);
    assert_string_equal(from, "contours " OUT "/vessel.ctgr (1, equal-area radius by arc length)");
    assert_true(tg_polylines_find(&pl, 0, "Radius")->values[2] == sqrt(2 / PI));
    tg_polylines_free(&pl);
    assert_int_equal(tg_sv_path_read(OUT "/project/Paths/vessel.pth", NULL, 0, &pl, from, sizeof from, &err), 0);
    assert_string_equal(from, "contours " OUT "/project/Segmentations/vessel.ctgr (1, equal-area radius by arc length)");
    assert_true(tg_polylines_find(&pl, 0, "Radius")->values[0] == sqrt(8 / PI));
    tg_polylines_free(&pl);
    assert_int_equal(tg_sv_path_read(OUT "/project/Paths/vessel.pth", OUT "/vessel.ctgr", 0, &pl, from, sizeof from, &err), 0);
    assert_true(tg_polylines_find(&pl, 0, "Radius")->values[0] == sqrt(2 / PI));
    tg_polylines_free(&pl);
    assert_int_equal(tg_sv_path_read(OUT "/project/Paths/vessel.pth", NULL, 1, &pl, from, sizeof from, &err), 0);
    assert_string_equal(from, "");
    assert_null(tg_polylines_find(&pl, 0, "Radius"));
    tg_polylines_free(&pl);
    assert_int_equal(system("rm " OUT "/project/Segmentations/vessel.ctgr"), 0);
    assert_int_equal(tg_sv_path_read(OUT "/project/Paths/vessel.pth", NULL, 0, &pl, from, sizeof from, &err), -1);
    assert_string_equal(err.message, OUT "/project/Paths/vessel.pth: expected the contours that give the path's radius in " OUT
                                         "/project/Paths/vessel.ctgr or " OUT "/project/Segmentations/vessel.ctgr, found none (or give --contours FILE or --radius R)");
    assert_int_equal(tg_sv_path_read(OUT "/vessel.pth", OUT "/vessel.ctgr", 1, &pl, from, sizeof from, &err), -1);
    assert_string_equal(err.message, OUT "/vessel.pth: expected --contours FILE or --radius R, found both");
}

static void test_detect(void **state)
{
    (void)state;
    static const char PTH[] = "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<format version=\"1.0\" />\n<path id=\"1\">";
    assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)PTH, sizeof PTH - 1), TG_FORMAT_SV_PATH);
    assert_int_equal(tg_format_detect("a", (const unsigned char *)"<!-- x -->\n<contourgroup path_id", 32), TG_FORMAT_SV_PATH);
    assert_int_equal(tg_format_detect("a.pth", (const unsigned char *)"<?xml version=", 14), TG_FORMAT_SV_PATH);
    assert_int_equal(tg_format_detect("a.vtp", (const unsigned char *)"<?xml version=", 14), TG_FORMAT_VTK_XML);
    assert_int_equal(tg_format_detect("a.pth", (const unsigned char *)"<?xml?><VTKFile type", 20), TG_FORMAT_VTK_XML);
    assert_int_equal(tg_format_detect("a.pth", (const unsigned char *)"", 0), TG_FORMAT_SV_PATH);
    assert_int_equal(tg_format_detect("a.ctgr", (const unsigned char *)"junk", 4), TG_FORMAT_SV_PATH);
}

/* data/stenosis.pth: 81 path points, 7 elliptic contours of 24 points
 * (ellipse radii a, b) beside it: at each contour's path point the radius
 * is that polygon's equal-area radius. */
static void test_the_sample(void **state)
{
    (void)state;
    static const struct { size_t at; double a, b; } C[] = {{2, 3.0, 3.0}, {16, 3.0, 2.8}, {30, 2.6, 2.4}, {38, 1.5, 1.1}, {46, 2.4, 2.2}, {60, 2.8, 2.8}, {78, 2.6, 2.6}};
    tg_polylines pl;
    tg_error err;
    char from[160];
    assert_int_equal(tg_sv_path_read("data/stenosis.pth", NULL, 0, &pl, from, sizeof from, &err), 0);
    assert_int_equal(pl.point_count, 81);
    assert_string_equal(from, "contours data/stenosis.ctgr (7, equal-area radius by arc length)");
    const tg_poly_array *r = tg_polylines_find(&pl, 0, "Radius");
    for (size_t i = 0; i < 7; i++) {
        double area = 0.5 * 24 * C[i].a * C[i].b * sin(2 * PI / 24);
        assert_true(fabs(r->values[C[i].at] - sqrt(area / PI)) < 1e-9);
    }
    tg_polylines_free(&pl);
    char line[1024];
    assert_int_equal(tg_run_3dgen(OUT, "info data/stenosis.pth", line, sizeof line), 0);
    char *info = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(info);
    assert_non_null(strstr(info, "format:       SimVascular path (81 path points, 6 control points)\n"));
    assert_non_null(strstr(info, "radius from:  contours data/stenosis.ctgr (7, equal-area radius by arc length)\n"));
    assert_non_null(strstr(info, "cell arrays:  'PathId' (1 component)\n"));
    assert_non_null(strstr(info, "rows:         81\npaths:        1\n"));
    assert_non_null(strstr(info, "radius:       1.27719 to 2.98288\n"));
    free(info);
    tg_expect_3dgen(OUT, "info data/model2.txt --contours data/stenosis.ctgr", 1,
                    "data/model2.txt: --contours: expected a SimVascular path (.pth), found another kind of file");
    tg_expect_3dgen(OUT, "info data/stenosis.ctgr", 1,
                    "data/stenosis.ctgr:4:1: expected <path> (a SimVascular path), found <contourgroup>: a contour group gives a path's radius; read the "
                    "path (.pth), which finds it");
}

static void test_bad_files(void **state)
{
    (void)state;
    tg_expect_bad_corpus("tests/bad-pth", 15);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_path_points),
        cmocka_unit_test(test_radius_by_arc_length),
        cmocka_unit_test(test_contours_of_an_edited_path),
        cmocka_unit_test(test_contours_refused),
        cmocka_unit_test(test_path_refused),
        cmocka_unit_test(test_contours_found),
        cmocka_unit_test(test_detect),
        cmocka_unit_test(test_the_sample),
        cmocka_unit_test(test_bad_files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
