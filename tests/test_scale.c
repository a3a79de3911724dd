/* Radii that single precision cannot hold are refused for centrelines made
 * by code too, at tg_tube_build (files are checked as they are read, with
 * FILE:LINE:COLUMN: tests/bad/expected.tsv). */
#include "support.h"

#include <string.h>

#include "3dgen/model.h"

/* A centreline made by code gets the parser's rules at tg_tube_build,
 * naming the row's line. */
static void test_tube_build_refuses_radii_float_cannot_hold(void **state)
{
    (void)state;
    tg_row rows[2] = {{0, 0, 0, 0, 1e-300, 1e-300, 1, 1, 1, 7}, {1, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 8}};
    tg_path path = {0, 2};
    tg_centreline line = {rows, 2, &path, 1, 0, 0, 0};
    tg_tube_options o = tg_tube_defaults(&line);
    tg_tube tube;
    tg_error err;
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), -1);
    assert_string_equal(err.message,
                        "line 7: expected a radius of at least 1e-18 (smaller rings collapse onto their centre in single "
                        "precision), found 1e-300");
    rows[0] = (tg_row){1e7, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 7};
    rows[1] = (tg_row){1e7, 10, 0, 0, 0.5, 0.5, 1, 1, 1, 8};
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), -1);
    assert_string_equal(err.message,
                        "line 7: expected a radius of at least 4 for a centre at 1e+07 (4 float steps there; smaller rings "
                        "collapse onto their centre in single precision), found 0.5");
    rows[0].major = rows[0].minor = rows[1].major = rows[1].minor = 4;
    assert_int_equal(tg_tube_build(&line, &o, &tube, &err), 0);
    tg_tube_free(&tube);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tube_build_refuses_radii_float_cannot_hold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
