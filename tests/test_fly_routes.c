/* Routes on the command line, end to end: 3dgen info naming a network's
 * end points and junctions, fly following the default route and --route
 * A:B through a junction (frames numbered across the route, each the
 * image render --route gives at its row), a file of one path flown as
 * before, and the exact messages for names a file lacks, ends that no
 * route joins and --route given wrong. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"

#define OUT "build/test-output/fly-routes"

static int run(const char *args) { return tg_run_3dgen(OUT, args, NULL, 0); }
static void expect(const char *args, int status, const char *message) { tg_expect_3dgen(OUT, args, status, message); }

static int setup(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT " && mkdir -p " OUT), 0);
    return 0;
}

static void assert_output_has(const char *file, const char *text)
{
    char *out = tg_read_text(file, NULL);
    assert_non_null(out);
    if (!strstr(out, text)) fail_msg("%s: expected\n%s\nin\n%s", file, text, out);
    free(out);
}

/* Frames f of fly folders a and b, from first to last, the same images. */
static void assert_same_frames(const char *a, const char *b, int first, int last)
{
    for (int f = first; f <= last; f++) {
        char x[256], y[256];
        snprintf(x, sizeof x, "%s/frame-%05d.png", a, f);
        snprintf(y, sizeof y, "%s/frame-%05d.png", b, f);
        tg_assert_same_image(x, y);
    }
}

static void test_info_names_the_ends_and_junctions(void **state)
{
    (void)state;
    assert_int_equal(run("info data/bifurcation.vtp"), 0);
    assert_output_has(OUT "/stdout.txt",
                      "end points:   3\n"
                      "  root        path 1 row 1 at (0, 0, 0)\n"
                      "  E1          path 2 row 13 at (-6.823, 0, 33.106)\n"
                      "  E2          path 3 row 11 at (6.823, 0, 33.106)\n"
                      "junctions:    1\n"
                      "  J1          path 1 row 11 at (0, 0, 20): 3 branches, paths 1, 2 and 3\n"
                      "parts:        1 (sets of paths that meet one another)\n"
                      "route:        root to E1, 23 rows, length 35.7081, 2 pieces (what fly and the viewer follow; --route A:B for another)\n");
    assert_int_equal(run("info data/neuron.swc"), 0);
    assert_output_has(OUT "/stdout.txt", "  root        path 1 row 1 at (0, 0, 0): 7 branches, paths 1, 45, 52, 59, 66, 73 and 80\n");
    assert_output_has(OUT "/stdout.txt", "parts:        2 (sets of paths that meet one another)\n");
    assert_int_equal(run("info data/network.txt"), 0);
    assert_output_has(OUT "/stdout.txt", "  E2          path 2 row 1 at (4, 0.5, 0)\n");
    assert_output_has(OUT "/stdout.txt", "junctions:    0\nparts:        4 (sets of paths that meet one another)\n"
                                         "route:        root to E1, 6 rows, length 15.4721, 1 piece");
    /* One path: nothing to name. */
    assert_int_equal(run("info data/model2.txt"), 0);
    char *out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(out);
    assert_null(strstr(out, "end points:"));
    free(out);
}

/* 23 rows, 2 per row: 43 frames; the junction (route row 11) is frame 21,
 * and every frame is render --route's at its place. */
static void test_fly_follows_the_route_through_a_junction(void **state)
{
    (void)state;
    assert_int_equal(run("fly data/bifurcation.vtp -o " OUT "/bif --per-row 2 --size 48x36"), 0);
    assert_int_equal(tg_count_entries(OUT "/bif", ".png"), 43);
    char line[1024];
    tg_first_line(OUT "/stderr.txt", line, sizeof line);
    assert_string_equal(line, "3dgen fly: following root to E1 (23 rows, 2 pieces; 3dgen info lists the end points for --route A:B)");
    assert_int_equal(run("render data/bifurcation.vtp --route root:E1 --at 11 --size 48x36 -o " OUT "/junction.png"), 0);
    tg_assert_same_image(OUT "/bif/frame-00021.png", OUT "/junction.png");
    assert_int_equal(run("render data/bifurcation.vtp --route root:E1 --at 11.5 --size 48x36 -o " OUT "/past.png"), 0);
    tg_assert_same_image(OUT "/bif/frame-00022.png", OUT "/past.png");
    /* The other branch, from tip to tip, frames numbered across it. */
    assert_int_equal(run("fly data/bifurcation.vtp --route E1:E2 -o " OUT "/tips --per-row 1 --size 48x36"), 0);
    assert_int_equal(tg_count_entries(OUT "/tips", ".png"), 22);
    assert_int_equal(run("render data/bifurcation.vtp --route E1:E2 --at 13 --size 48x36 -o " OUT "/tips13.png"), 0);
    tg_assert_same_image(OUT "/tips/frame-00013.png", OUT "/tips13.png");
    assert_int_equal(run("fly data/bifurcation.vtp --route E1:E2 -o " OUT "/part --per-row 1 --size 48x36 --frames 11:15 --every 2"), 0);
    assert_int_equal(tg_count_entries(OUT "/part", ".png"), 3);
    tg_assert_same_image(OUT "/part/frame-00015.png", OUT "/tips/frame-00015.png");
    /* --path flies one path alone, as before routes. */
    assert_int_equal(run("fly data/bifurcation.vtp --path 3 -o " OUT "/path3 --per-row 1 --size 48x36"), 0);
    assert_int_equal(tg_count_entries(OUT "/path3", ".png"), 10);
}

/* A file of one path, and one whose paths do not meet: the route is the
 * first path, and the frames are --path 1's and render --at's. */
static void test_one_path_flies_as_before(void **state)
{
    (void)state;
    assert_int_equal(run("fly data/model2.txt -o " OUT "/m2 --per-row 2 --size 48x36"), 0);
    assert_int_equal(run("fly data/model2.txt -o " OUT "/m2p --path 1 --per-row 2 --size 48x36"), 0);
    assert_int_equal(tg_count_entries(OUT "/m2", ".png"), 26 * 2 + 1);
    assert_same_frames(OUT "/m2", OUT "/m2p", 1, 26 * 2 + 1);
    assert_int_equal(run("render data/model2.txt --at 7.5 --size 48x36 -o " OUT "/m2at.png"), 0);
    tg_assert_same_image(OUT "/m2/frame-00014.png", OUT "/m2at.png");
    assert_int_equal(run("fly data/network.txt -o " OUT "/net --per-row 2 --size 48x36"), 0);
    assert_int_equal(run("fly data/network.txt -o " OUT "/netp --path 1 --per-row 2 --size 48x36"), 0);
    assert_int_equal(tg_count_entries(OUT "/net", ".png"), 9);
    assert_same_frames(OUT "/net", OUT "/netp", 1, 9);
}

static void test_route_messages(void **state)
{
    (void)state;
    expect("fly data/bifurcation.vtp --route E1:E7 -o " OUT "/x", 1,
           "3dgen fly: --route: expected names of end points or junctions of data/bifurcation.vtp (root, E1, E2 and J1), found 'E7'");
    expect("fly data/neuron.swc --route J0:E3 -o " OUT "/x", 1,
           "3dgen fly: --route: expected names of end points or junctions of data/neuron.swc (root, E1 to E51 and J1 to J39), found 'J0'");
    expect("fly data/network.txt --route root:E3 -o " OUT "/x", 1,
           "3dgen fly: --route root:E3: expected two end points joined through the network, found no route from root to E3 "
           "(the paths of data/network.txt make 4 parts that do not meet)");
    expect("view data/network.txt --route E4:E1", 1,
           "3dgen view: --route E4:E1: expected two end points joined through the network, found no route from E4 to E1 "
           "(the paths of data/network.txt make 4 parts that do not meet)");
    expect("fly data/bifurcation.vtp --route E1 -o " OUT "/x", 2,
           "3dgen fly: --route: expected A:B, the names of two end points or junctions (3dgen info lists them), found 'E1' "
           "(see 3dgen fly --help)");
    expect("fly data/bifurcation.vtp --route E1:E1 -o " OUT "/x", 2,
           "3dgen fly: --route: expected A:B, the names of two end points or junctions (3dgen info lists them), found 'E1:E1' "
           "(see 3dgen fly --help)");
    expect("fly data/bifurcation.vtp --route root:E1 --path 2 -o " OUT "/x", 2,
           "3dgen fly: --route and --path: expected one of them, found both (see 3dgen fly --help)");
    expect("render data/bifurcation.vtp --route root:E1 --view left -o " OUT "/x.png", 2,
           "3dgen render: --route and --view: expected one of them, found both (see 3dgen render --help)");
    expect("render data/bifurcation.vtp --route root:E1 --at 23 -o " OUT "/x.png", 1,
           "3dgen render: --at: expected a row of the route from 1 to 22 (the camera aims at the next row), found 23");
    expect("fly data/bifurcation.vtp --path 4 -o " OUT "/x", 1, "3dgen fly: --path: expected a path from 1 to 3, found 4");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_info_names_the_ends_and_junctions),
        cmocka_unit_test(test_fly_follows_the_route_through_a_junction),
        cmocka_unit_test(test_one_path_flies_as_before),
        cmocka_unit_test(test_route_messages),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
