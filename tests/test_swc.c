/* The SWC reader (src/formats/swc*.c): each kind of neuron file read into
 * exact paths (the three-point and one-point somas as balls, a soma
 * contour as branches, ids in any order, several roots, branches that a
 * line soup would join), the types' colours and the file's lines on the
 * rows, detection by content and by name, `3dgen info` on the sample, a
 * bad corpus (tests/bad-swc/) refused with exact messages, and the sample
 * data/neuron.swc being what data/neuron.py writes. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "3dgen/maths.h"
#include "3dgen/polylines.h"

/* ---- reading ---- */

typedef struct neuron {
    tg_polylines pl;
    tg_centreline line;
    tg_polylines_result res;
} neuron;

static neuron read_ok(const char *text)
{
    neuron n;
    tg_error err;
    if (tg_swc_parse((const unsigned char *)text, strlen(text), "t.swc", &n.pl, &err) != 0) fail_msg("%s", err.message);
    tg_polylines_options opt = {.radius_array = NULL};
    if (tg_polylines_to_centreline(&n.pl, "t.swc", &opt, &n.line, &n.res, &err) != 0) fail_msg("%s", err.message);
    return n;
}

static void neuron_free(neuron *n)
{
    tg_centreline_free(&n->line);
    tg_polylines_free(&n->pl);
}

static void fails(const char *text, const char *message)
{
    tg_polylines pl;
    tg_error err;
    assert_int_equal(tg_swc_parse((const unsigned char *)text, strlen(text), "t.swc", &pl, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(pl.points);
    assert_null(pl.point_rgb);
    assert_int_equal(pl.cell_count, 0);
}

/* The path counts of the centreline, as "3 2 2 3 18". */
static void assert_paths(const tg_centreline *c, const char *counts)
{
    char got[256] = "";
    size_t used = 0;
    for (size_t p = 0; p < c->path_count && used < sizeof got; p++)
        used += (size_t)snprintf(got + used, sizeof got - used, "%s%zu", p ? " " : "", c->paths[p].count);
    assert_string_equal(got, counts);
}

static void assert_row(const tg_row *r, double x, double y, double z, double radius, int line)
{
    if (r->x != x || r->y != y || r->z != z || r->major != radius || r->minor != radius || r->line != line)
        fail_msg("row (%g, %g, %g) radius %g line %d, expected (%g, %g, %g) radius %g line %d", r->x, r->y, r->z, r->major, r->line, x, y, z,
                 radius, line);
}

static void assert_colour(const tg_row *r, long type)
{
    float rgb[3];
    tg_swc_type_colour(type, rgb);
    assert_true(r->r == rgb[0] && r->g == rgb[1] && r->b == rgb[2]);
}

/* A ball of radius r at (x, y, z): 18 rows along y, 10 degrees apart from 5. */
static void assert_ball(const tg_centreline *c, const tg_path *p, double x, double y, double z, double r, int line)
{
    assert_int_equal(p->count, 18);
    for (int k = 0; k < 18; k++) {
        double a = 5 + 10 * k;
        assert_row(&c->rows[p->first + (size_t)k], x, y - r * tg_cos_deg(a), z, r * tg_sin_deg(a), line);
        assert_colour(&c->rows[p->first + (size_t)k], 1);
    }
}

/* ---- good files ---- */

/* NeuroMorpho's standard form: the soma's centre, then its two outer
 * samples one radius away along y, then the neurites from the centre. */
static const char THREE_POINT[] =
    "# NeuroMorpho.Org three-point soma\n"
    "1 1 0 0 0 2 -1\n"
    "2 1 0 -2 0 2 1\n"
    "3 1 0 2 0 2 1\n"
    "4 3 2 0 0 0.5 1\n"
    "5 3 6 0 0 0.4 4\n"
    "6 3 9 3 0 0.3 5\n"
    "7 3 9 -3 0 0.3 5\n"
    "8 2 -2 0 0 0.25 1\n"
    "9 2 -10 0 0 0.25 8\n";

static void test_three_point_soma(void **state)
{
    (void)state;
    neuron n = read_ok(THREE_POINT);
    const tg_centreline *c = &n.line;
    assert_string_equal(n.pl.format, "SWC (n type x y z radius parent)");
    /* The dendrite to its branch point, its two tips, the axon, the ball. */
    assert_paths(c, "3 2 2 3 18");
    const tg_row *r = c->rows;
    assert_row(&r[0], 0, 0, 0, 0.5, 2);  /* from the soma's centre at the dendrite's own radius */
    assert_row(&r[1], 2, 0, 0, 0.5, 5);
    assert_row(&r[2], 6, 0, 0, 0.4, 6);
    assert_row(&r[3], 6, 0, 0, 0.4, 6);  /* the branch point starts both tips */
    assert_row(&r[4], 9, 3, 0, 0.3, 7);
    assert_row(&r[6], 9, -3, 0, 0.3, 8);
    assert_row(&r[7], 0, 0, 0, 0.25, 2);
    assert_row(&r[9], -10, 0, 0, 0.25, 10);
    for (int i = 0; i < 7; i++) assert_colour(&r[i], 3);
    for (int i = 7; i < 10; i++) assert_colour(&r[i], 2);
    assert_ball(c, &c->paths[4], 0, 0, 0, 2, 2);
    assert_true(c->has_color);
    assert_string_equal(n.pl.details,
                        "samples:      9\n"
                        "roots:        1\n"
                        "somas:        three-point (balls) 1\n"
                        "branches:     4\n"
                        "types:        soma 3, axon 2, basal dendrite 4\n");
    assert_non_null(tg_polylines_find(&n.pl, 0, "Type"));
    assert_true(tg_polylines_find(&n.pl, 0, "Type")->values[8] == 2);
    neuron_free(&n);
}

/* The outer samples 10% of the radius too far out: not NeuroMorpho's
 * soma, so a soma of three samples, drawn as branches. */
static void test_three_point_near_miss(void **state)
{
    (void)state;
    neuron n = read_ok("1 1 0 0 0 2 -1\n2 1 0 -2.2 0 2 1\n3 1 0 2.2 0 2 1\n4 3 2 0 0 0.5 1\n");
    assert_paths(&n.line, "2 2 2");
    assert_row(&n.line.rows[0], 0, 0, 0, 2, 1);
    assert_row(&n.line.rows[1], 0, -2.2, 0, 2, 2);
    assert_non_null(strstr(n.pl.details, "somas:        of several samples (branches) 1\n"));
    neuron_free(&n);
}

/* The Allen Institute's form: a one-point soma and neurites from it. */
static void test_one_point_soma(void **state)
{
    (void)state;
    neuron n = read_ok("# id,type,x,y,z,r,pid\n"
                       "1 1 10 10 10 4 -1\n"
                       "2 4 10 14 10 1 1\n"
                       "3 4 10 20 10 0.8 2\n"
                       "4 4 10 26 10 0.6 3\n"
                       "5 3 14 10 10 0.7 1\n"
                       "6 3 20 10 10 0.6 5\n");
    const tg_centreline *c = &n.line;
    assert_paths(c, "4 3 18");
    assert_row(&c->rows[0], 10, 10, 10, 1, 2);
    assert_row(&c->rows[3], 10, 26, 10, 0.6, 5);
    assert_colour(&c->rows[0], 4);
    assert_row(&c->rows[4], 10, 10, 10, 0.7, 2);
    assert_colour(&c->rows[4], 3);
    assert_ball(c, &c->paths[2], 10, 10, 10, 4, 2);
    assert_non_null(strstr(n.pl.details, "somas:        one-point (balls) 1\n"));
    neuron_free(&n);
}

/* A soma traced as a contour: type-1 samples chained, a dendrite leaving
 * from one of them. The chain is branches in the soma's colour. */
static void test_soma_contour(void **state)
{
    (void)state;
    neuron n = read_ok("1 1 0 0 0 1 -1\n"
                       "2 1 3 1 0 1 1\n"
                       "3 1 4 4 0 1 2\n"
                       "4 1 1 5 0 1 3\n"
                       "5 3 8 6 0 0.5 3\n"
                       "6 3 12 8 0 0.4 5\n");
    const tg_centreline *c = &n.line;
    assert_paths(c, "3 2 3");
    assert_row(&c->rows[0], 0, 0, 0, 1, 1);
    assert_row(&c->rows[2], 4, 4, 0, 1, 3);
    assert_row(&c->rows[3], 4, 4, 0, 1, 3);
    assert_row(&c->rows[4], 1, 5, 0, 1, 4);
    assert_row(&c->rows[5], 4, 4, 0, 0.5, 3);  /* the dendrite leaves the contour at its own radius */
    for (int i = 0; i < 5; i++) assert_colour(&c->rows[i], 1);
    assert_colour(&c->rows[5], 3);
    assert_non_null(strstr(n.pl.details, "somas:        of several samples (branches) 1\nbranches:     3\ntypes:        soma 4, basal dendrite 2\n"));
    neuron_free(&n);
}

/* Children before their parents, numbers far apart and up to the largest,
 * two trees and a sample alone (not drawn). */
static void test_any_order_several_roots(void **state)
{
    (void)state;
    neuron n = read_ok("# children before parents\n"
                       "30 3 5 0 0 0.5 20\n"
                       "20 3 2 0 0 0.5 1000\n"
                       "1000 1 0 0 0 2 -1\n"
                       "7 2 0 -4 0 0.3 1000\n"
                       "2147483647 3 50 50 0 1 -1\n"
                       "9 3 50 55 0 1 2147483647\n"
                       "11 3 51 60 0 1 9\n"
                       "500 0 80 80 80 1 -1\n");
    const tg_centreline *c = &n.line;
    assert_paths(c, "3 2 3 18");
    assert_row(&c->rows[0], 0, 0, 0, 0.5, 4);
    assert_row(&c->rows[1], 2, 0, 0, 0.5, 3);
    assert_row(&c->rows[2], 5, 0, 0, 0.5, 2);
    assert_row(&c->rows[4], 0, -4, 0, 0.3, 5);
    assert_row(&c->rows[5], 50, 50, 0, 1, 6);
    assert_row(&c->rows[7], 51, 60, 0, 1, 8);
    assert_ball(c, &c->paths[3], 0, 0, 0, 2, 4);
    assert_string_equal(n.pl.details,
                        "samples:      8\n"
                        "roots:        3 (1 alone, not drawn)\n"
                        "somas:        one-point (balls) 1\n"
                        "branches:     3\n"
                        "types:        soma 1, axon 1, basal dendrite 5, other 1 (type 0)\n");
    neuron_free(&n);
}

/* Two one-segment branches from a root: each is a path, where a VTK line
 * soup would be joined through the shared point into one. */
static void test_branches_never_joined(void **state)
{
    (void)state;
    neuron n = read_ok("1 3 0 0 0 1 -1\n2 3 1 0 0 1 1\n3 3 -1 0 0 1 1\n");
    assert_paths(&n.line, "2 2");
    assert_int_equal(n.res.stitched, 0);
    assert_true(n.pl.whole_paths);
    neuron_free(&n);
}

/* Comments after a sample, CRLF, tabs, a byte order mark, numbers with exponents. */
static void test_lenient_text(void **state)
{
    (void)state;
    neuron n = read_ok("\xEF\xBB\xBF# header\r\n1\t3 0 0 0 1 -1 # the root\r\n\r\n2 3 1.5e1 +0 -0 0.5 1\r\n");
    assert_paths(&n.line, "2");
    assert_row(&n.line.rows[1], 15, 0, 0, 0.5, 4);
    assert_non_null(strstr(n.pl.details, "somas:        none\nbranches:     1\ntypes:        basal dendrite 2\n"));
    neuron_free(&n);
}

static void test_other_types_named(void **state)
{
    (void)state;
    neuron n = read_ok("1 9 0 0 0 1 -1\n2 5 1 0 0 1 1\n3 7 2 0 0 1 2\n4 0 3 0 0 1 3\n5 6 4 0 0 1 4\n6 8 5 0 0 1 5\n7 12 6 0 0 1 6\n"
                       "8 10 7 0 0 1 7\n");
    assert_string_equal(strstr(n.pl.details, "types:"), "types:        other 8 (types 0, 5, 6, 7, 8, 9 and more)\n");
    assert_colour(&n.line.rows[0], 5);
    /* The palette of 3dgen/polylines.h and the README. */
    static const float PALETTE[6][3] = {{0.95f, 0.80f, 0.20f}, {0.85f, 0.85f, 0.80f}, {0.25f, 0.50f, 1.00f},
                                        {0.95f, 0.30f, 0.25f}, {0.85f, 0.35f, 0.90f}, {0.95f, 0.80f, 0.20f}};
    for (long type = 0; type < 6; type++) {
        float rgb[3];
        tg_swc_type_colour(type, rgb);
        assert_memory_equal(rgb, PALETTE[type], sizeof rgb);
    }
    neuron_free(&n);
}

/* ---- bad files ---- */

static void test_bad_lines(void **state)
{
    (void)state;
    fails("", "t.swc:1:1: expected a sample line (n type x y z radius parent), found none");
    fails("# a\n# b\n", "t.swc:3:1: expected a sample line (n type x y z radius parent), found none");
    fails("1 1 0 0 0 1 -1\n2 3 1 0\n", "t.swc:2:8: expected 7 values (n type x y z radius parent), found 4");
    fails("1 1 0 0 0 1 -1 5\n", "t.swc:1:16: expected 7 values (n type x y z radius parent), found more: '5'");
    fails("1 1 abc 0 0 1 -1\n", "t.swc:1:5: expected x (a number from -1e7 to 1e7), found 'abc'");
    fails("1 1 0 0 nan 1 -1\n", "t.swc:1:9: expected z (a number from -1e7 to 1e7), found 'nan'");
    fails("1.5 1 0 0 0 1 -1\n", "t.swc:1:1: expected a sample number (a whole number from 1 to 2147483647), found '1.5'");
    fails("0 1 0 0 0 1 -1\n", "t.swc:1:1: expected a sample number (a whole number from 1 to 2147483647), found '0'");
    fails("2147483648 1 0 0 0 1 -1\n", "t.swc:1:1: expected a sample number (a whole number from 1 to 2147483647), found '2147483648'");
    fails("1 -1 0 0 0 1 -1\n", "t.swc:1:3: expected a structure type (a whole number from 0 to 2147483647), found '-1'");
    fails("1 1 0 0 0 0 -1\n", "t.swc:1:11: expected a radius (a number above 0 and at most 1e7), found '0'");
    fails("1 1 0 0 0 2e7 -1\n", "t.swc:1:11: expected a radius (a number above 0 and at most 1e7), found '2e7'");
    fails("1 1 0 0 0 1 0\n", "t.swc:1:13: expected a parent (-1 for a root, or a sample number from 1 to 2147483647), found '0'");
    fails("1 1 0 0 0 1 -1\r2 3 1 0 0 1 1\n", "t.swc:1:15: expected LF or CRLF line endings, found CR alone");
    fails("1 1 0\x01 0 0 1 -1\n", "t.swc:1:6: expected text, found binary data (byte 0x01)");
    static char long_line[9001];
    memset(long_line, ' ', 9000);
    fails(long_line, "t.swc:1:1: expected a line of at most 8192 bytes, found one of 9000 bytes");
}

static void test_bad_trees(void **state)
{
    (void)state;
    fails("1 1 0 0 0 1 -1\n2 3 1 0 0 1 5\n", "t.swc:2:13: expected the parent 5 to be a sample of the file, found no sample 5");
    fails("1 1 0 0 0 1 -1\n2 3 1 0 0 1 1\n2 3 2 0 0 1 1\n2 3 3 0 0 1 1\n",
          "t.swc:3:1: expected each sample number once, found 2 again (first on line 2)");
    fails("1 1 0 0 0 1 -1\n2 3 1 0 0 1 3\n3 3 2 0 0 1 4\n4 3 3 0 0 1 2\n",
          "t.swc:2:13: expected the parents to lead to a root (parent -1), found a cycle: 2 -> 3 -> 4 -> 2");
    fails("1 1 0 0 0 1 1\n", "t.swc:1:13: expected the parents to lead to a root (parent -1), found a cycle: 1 -> 1");
    /* The cycle named is the one nearest the top, not the first reached. */
    fails("9 3 0 0 0 1 50\n1 3 0 0 0 1 2\n2 3 0 0 0 1 1\n50 3 0 0 0 1 51\n51 3 0 0 0 1 50\n",
          "t.swc:2:13: expected the parents to lead to a root (parent -1), found a cycle: 1 -> 2 -> 1");
    fails("1 3 0 0 0 1 2\n2 3 0 0 0 1 3\n3 3 0 0 0 1 4\n4 3 0 0 0 1 5\n5 3 0 0 0 1 6\n6 3 0 0 0 1 7\n7 3 0 0 0 1 8\n8 3 0 0 0 1 9\n"
          "9 3 0 0 0 1 10\n10 3 0 0 0 1 1\n",
          "t.swc:1:13: expected the parents to lead to a root (parent -1), found a cycle: 1 -> 2 -> 3 -> 4 -> 5 -> 6 -> 7 -> 8 -> 9 -> ... -> 1");
    fails("5 3 0 0 0 1 -1\n", "t.swc: expected a soma or a sample with a parent, found 1 sample of other types, each alone");
}

/* tests/bad-swc/expected.tsv: each file's exit status and first line of
 * stderr from 3dgen render, which leaves the output as it was. */
static void test_bad_swc_files(void **state)
{
    (void)state;
    static const char KEEP[] = "an older image\n";
    char *table = tg_read_text("tests/bad-swc/expected.tsv", NULL);
    assert_non_null(table);
    int cases = 0;
    assert_int_equal(system("mkdir -p build/test-output/bad-swc"), 0);
    for (char *line = strtok(table, "\n"); line; line = strtok(NULL, "\n")) {
        if (line[0] == '#') continue;
        char *tab1 = strchr(line, '\t'), *tab2 = tab1 ? strchr(tab1 + 1, '\t') : NULL;
        assert_non_null(tab2);
        *tab1 = 0, *tab2 = 0;
        tg_write_text("build/test-output/bad-swc/out.png", KEEP);
        char args[600];
        snprintf(args, sizeof args, "render tests/bad-swc/%s -o build/test-output/bad-swc/out.png", line);
        tg_expect_3dgen("build/test-output/bad-swc", args, atoi(tab1 + 1), tab2 + 1);
        char *kept = tg_read_text("build/test-output/bad-swc/out.png", NULL);
        assert_non_null(kept);
        assert_string_equal(kept, KEEP);
        free(kept);
        cases++;
    }
    free(table);
    assert_int_equal(cases, 13);
}

/* ---- detection, the command, the sample ---- */

static void test_detect(void **state)
{
    (void)state;
    static const char *const SWC[] = {"# NeuroMorpho\n#\n1 1 0.5 -2 3e1 8.1 -1\n", "1 1 0 0 0 1 -1", "\n  1\t3 0 0 0 1 -1 # root\n"};
    for (int i = 0; i < 3; i++) assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)SWC[i], strlen(SWC[i])), TG_FORMAT_SWC);
    static const char *const TEXT[] = {"0 0 0 1 0.5 0.5 0.5\n", "1 1 0 0 0 1 -1 7\n", "3 3 0 0 0 1 2\n", "1 1 0 0 0 1\n", "# only\n",
                                       "1 1 0 0 0 1 -1.0\n", "1.0 1 0 0 0 1 -1\n"};
    for (int i = 0; i < 7; i++) assert_int_equal(tg_format_detect("a.txt", (const unsigned char *)TEXT[i], strlen(TEXT[i])), TG_FORMAT_TEXT);
    assert_int_equal(tg_format_detect("a.swc", (const unsigned char *)"3 3 0 0 0 1 2\n", 14), TG_FORMAT_SWC);
    assert_int_equal(tg_format_detect("a.swc", (const unsigned char *)"", 0), TG_FORMAT_SWC);
    assert_int_equal(tg_format_detect("a.swc", (const unsigned char *)"# vtk DataFile Version 4.2\n", 27), TG_FORMAT_VTK_LEGACY);
}

static void test_info_on_the_sample(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p build/test-output/swc"), 0);
    assert_int_equal(tg_run_3dgen("build/test-output/swc", "info data/neuron.swc", NULL, 0), 0);
    char *out = tg_read_text("build/test-output/swc/stdout.txt", NULL);
    assert_non_null(out);
    assert_non_null(strstr(out, "format:       SWC (n type x y z radius parent)\n"
                                "point arrays: 'Radius' (1 component), 'Type' (1 component)\n"
                                "cell arrays:  none\n"
                                "radius from:  array 'Radius'\n"
                                "cells:        89 line cells, 89 used\n"
                                "samples:      514\n"
                                "roots:        1\n"
                                "somas:        three-point (balls) 1\n"
                                "branches:     88\n"
                                "types:        soma 3, axon 73, basal dendrite 180, apical dendrite 258\n"
                                "rows:         617\n"
                                "paths:        89\n"));
    free(out);
    /* The content decides: the same file under another name is still SWC. */
    char *swc = tg_read_text("data/neuron.swc", NULL);
    assert_non_null(swc);
    tg_write_text("build/test-output/swc/neuron.txt", swc);
    free(swc);
    assert_int_equal(tg_run_3dgen("build/test-output/swc", "info build/test-output/swc/neuron.txt", NULL, 0), 0);
    out = tg_read_text("build/test-output/swc/stdout.txt", NULL);
    assert_non_null(strstr(out, "format:       SWC (n type x y z radius parent)\n"));
    free(out);
}

/* data/neuron.swc is exactly what data/neuron.py writes (skipped without python3). */
static void test_sample_is_generated(void **state)
{
    (void)state;
    if (system("python3 -c '' 2>/dev/null") != 0) skip();
    int st = system("python3 data/neuron.py | cmp -s - data/neuron.swc");
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_three_point_soma),
        cmocka_unit_test(test_three_point_near_miss),
        cmocka_unit_test(test_one_point_soma),
        cmocka_unit_test(test_soma_contour),
        cmocka_unit_test(test_any_order_several_roots),
        cmocka_unit_test(test_branches_never_joined),
        cmocka_unit_test(test_lenient_text),
        cmocka_unit_test(test_other_types_named),
        cmocka_unit_test(test_bad_lines),
        cmocka_unit_test(test_bad_trees),
        cmocka_unit_test(test_bad_swc_files),
        cmocka_unit_test(test_detect),
        cmocka_unit_test(test_info_on_the_sample),
        cmocka_unit_test(test_sample_is_generated),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
