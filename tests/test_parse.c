/* Centreline parser: every format, headers, comments, networks, separators,
 * and every error with its exact message and location. */
#include "support.h"

#include <stdio.h>
#include <string.h>

#include "3dgen/model.h"

static tg_centreline parse_ok(const char *text)
{
    tg_centreline c;
    tg_error err;
    if (tg_centreline_parse(text, strlen(text), "t.txt", &c, &err) != 0) fail_msg("unexpected error: %s", err.message);
    return c;
}

static void expect_error(const char *text, size_t size, const char *message)
{
    tg_centreline c;
    tg_error err;
    memset(&c, 0x5a, sizeof c);
    assert_int_equal(tg_centreline_parse(text, size, "t.txt", &c, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(c.rows);  /* nothing half-built */
    assert_int_equal(c.row_count, 0);
}

#define ERR(text, message) expect_error(text, strlen(text), message)

static void test_thesis_eight_columns_with_header(void **state)
{
    (void)state;
    tg_centreline c = parse_ok("X\tY\tZ\tAngle\tRadius\tRed\tGreen\tBlue\n"
                               "0.00000\t0.00000\t0.00000\t-90.00000\t0.50000\t0.97700\t0.50700\t0.60800\n"
                               "0.00000\t1.00000\t0.00000\t-45.00000\t0.70600\t0.1\t0.2\t0.3\n");
    assert_int_equal(c.row_count, 2);
    assert_int_equal(c.path_count, 1);
    assert_true(c.has_angle && c.has_color && !c.has_minor);
    assert_true(c.rows[1].y == 1.0 && c.rows[1].angle == -45.0 && c.rows[1].major == 0.706 && c.rows[1].minor == 0.706);
    assert_true(c.rows[0].r == 0.977f && c.rows[1].b == 0.3f);
    assert_int_equal(c.rows[1].line, 3);
    tg_centreline_free(&c);
}

static void test_formats_by_column_count(void **state)
{
    (void)state;
    tg_centreline c = parse_ok("0 0 0 10 0.6 0.4 1 0 0\n0 1 0 20 0.6 0.4 1 0 0\n");
    assert_true(c.has_angle && c.has_minor && c.rows[0].major == 0.6 && c.rows[0].minor == 0.4 && c.rows[1].angle == 20);
    tg_centreline_free(&c);
    c = parse_ok("0 0 0 0.5\n1 2 3 0.25\n");
    assert_true(!c.has_angle && !c.has_color && c.rows[1].z == 3 && c.rows[1].major == 0.25);
    assert_true(c.rows[0].r == 0.977f);  /* the default colour */
    tg_centreline_free(&c);
    c = parse_ok("0 0 0 0.5 0 1 0\n1 2 3 0.25 1 0 0\n");
    assert_true(!c.has_angle && c.has_color && c.rows[0].g == 1.0f && c.rows[1].r == 1.0f);
    tg_centreline_free(&c);
}

static void test_header_any_order_unknown_ignored_case_insensitive(void **state)
{
    (void)state;
    tg_centreline c = parse_ok("radius, z, Colour, x, y\n0.5, 3, 9, 1, 2\n0.5, 4, 9, 1, 2\n");
    assert_true(c.rows[0].x == 1 && c.rows[0].y == 2 && c.rows[0].z == 3 && c.rows[0].major == 0.5);
    assert_true(!c.has_angle && !c.has_color);
    tg_centreline_free(&c);
    /* A VMTK centreline: the radius is MaximumInscribedSphereRadius. */
    c = parse_ok("X Y Z MaximumInscribedSphereRadius EdgeArray Abscissas\n"
                 "1.5 2 3 0.75 0 0\n1.5 2 4 0.8 0 1\n");
    assert_true(c.rows[0].major == 0.75 && c.rows[1].major == 0.8);
    tg_centreline_free(&c);
}

static void test_comments_networks_crlf_commas_no_final_newline(void **state)
{
    (void)state;
    tg_centreline c = parse_ok("\xEF\xBB\xBF# a network of two pipes\r\n"
                               "0,0,0,1 # first pipe\r\n"
                               "0,0,5,1\r\n"
                               "# a comment does not end a path\n"
                               "0,0,9,1\n"
                               "\n\n  \t\n"
                               "5 0 0 2\n"
                               "5 5 0 2");
    assert_int_equal(c.path_count, 2);
    assert_int_equal(c.paths[0].first, 0);
    assert_int_equal(c.paths[0].count, 3);
    assert_int_equal(c.paths[1].first, 3);
    assert_int_equal(c.paths[1].count, 2);
    assert_true(c.rows[4].y == 5 && c.rows[4].major == 2);
    assert_true(tg_path_length(&c, &c.paths[0]) == 9.0);
    tg_bounds b = tg_centreline_bounds(&c);
    assert_true(b.max.x == 5 && b.max.z == 9 && b.min.x == 0);
    tg_bounds b1 = tg_path_bounds(&c, &c.paths[1]);
    assert_true(b1.min.x == 5 && b1.max.x == 5 && b1.min.y == 0 && b1.max.y == 5 && b1.max.z == 0);
    tg_centreline_free(&c);
}

static void test_numbers_are_parsed_exactly(void **state)
{
    (void)state;
    tg_centreline c = parse_ok("-1.5e2 .25 +3. 1E-1\n0.1 0.2 0.30000000000000004 0.123456789012345678\n");
    assert_true(c.rows[0].x == -150.0 && c.rows[0].y == 0.25 && c.rows[0].z == 3.0 && c.rows[0].major == 0.1);
    assert_true(c.rows[1].x == 0.1 && c.rows[1].y == 0.2 && c.rows[1].z == 0.30000000000000004);
    assert_true(c.rows[1].major == 0.123456789012345678);
    tg_centreline_free(&c);
}

static void test_errors_in_values(void **state)
{
    (void)state;
    ERR("0 0 0 0.5\n0 1 abc 0.5\n", "t.txt:2:5: expected a number, found 'abc'");
    ERR("0 0 0 0.5\n0 1 nan 0.5\n", "t.txt:2:5: expected a finite number, found 'nan'");
    ERR("0 0 0 0.5\n0 1 -inf 0.5\n", "t.txt:2:5: expected a finite number, found '-inf'");
    ERR("0 0 0 0.5\n0 1 1e400 0.5\n", "t.txt:2:5: expected a finite number, found '1e400'");
    ERR("0 0 0 0.5\n0 1 1e9 0.5\n", "t.txt:2:5: expected a coordinate from -1e7 to 1e7, found '1e9'");
    ERR("0 0 0 0.5\n0 1 0 0\n", "t.txt:2:7: expected a radius greater than 0, found '0'");
    ERR("0 0 0 -0.5\n0 1 0 1\n", "t.txt:1:7: expected a radius greater than 0, found '-0.5'");
    ERR("0 0 0 0.5 1 0 0\n0 1 0 0.5 1 1.5 0\n", "t.txt:2:13: expected a colour component from 0 to 1, found '1.5'");
    ERR("0 0 0 0.5\n0 0 0 0.5\n", "t.txt:2:1: expected a centre different from the previous row's (line 1), found the same point");
    ERR("0 0 0 0.5,\n0 1 0 1\n", "t.txt:1:11: expected a number after the comma, found the end of the line");
    ERR("0,,0,0.5\n0 1 0 1\n", "t.txt:1:3: expected a number, found an empty field");
    ERR("0 0 0 0.5\n0 1 0 0.5 7\n", "t.txt:2:11: expected 4 columns as on line 1, found 5");
    ERR("0 0 0 0.5\n0 1 0\n", "t.txt:2:6: expected 4 columns as on line 1, found 3");
}

static void test_errors_in_structure(void **state)
{
    (void)state;
    ERR("", "t.txt:1:1: expected centreline rows, found an empty file");
    ERR("# only a comment\n\n", "t.txt:2:1: expected centreline rows, found none");
    ERR("X Y Z Radius\n", "t.txt:1:1: expected centreline rows, found a header and no rows");
    ERR("0 0 0 0.5\n0 1 0 0.5\n\n5 5 5 1\n", "t.txt:4:1: expected at least 2 rows in a path (a blank line ends a path), found 1");
    ERR("1 2 3 4 5\n", "t.txt:1:1: expected 4, 7, 8 or 9 columns (x y z radius [r g b], or the thesis's "
                       "x y z angle radius r g b, or x y z angle major minor r g b), found 5");
    ERR("X Y Radius\n0 0 1\n", "t.txt:1:1: expected a header naming columns X, Y and Z, found no Z");
    ERR("X Y Z Red\n0 0 1 1\n", "t.txt:1:1: expected a Radius column (or Major and Minor), found neither");
    ERR("X Y Z Radius Red Green\n0 0 1 1 1 1\n", "t.txt:1:1: expected Red, Green and Blue columns together, found 2 of them");
    ERR("X Y Z Radius X\n", "t.txt:1:14: expected each column name once, found 'X' again");
    expect_error("0 0 0 0.5\n0 1\0 0 0.5\n", 21, "t.txt:2:4: expected text, found binary data (byte 0x00)");
    expect_error("\xFF\xFE" "0\0", 4, "t.txt:1:1: expected ASCII or UTF-8 text, found UTF-16 (byte order mark FF FE)");
    static char long_line[TG_MAX_LINE + 100];
    memset(long_line, '1', sizeof long_line - 1);
    ERR(long_line, "t.txt:1:1: expected a line of at most 8192 bytes, found one of 8291 bytes");
}

/* Issue 21: what an adversarial try found. */
static void test_numbers_separators_line_endings_and_spaces_are_named(void **state)
{
    (void)state;
    char row[400];  /* 128 characters is the longest number; 129 is said to be too long */
    snprintf(row, sizeof row, "0 0 0 0.5\n0 1.%0126d 0 0.5\n", 1);
    tg_centreline c = parse_ok(row);
    assert_true(c.rows[1].y == 1.0);
    tg_centreline_free(&c);
    snprintf(row, sizeof row, "0 0 0 0.5\n0 1.%0127d 0 0.5\n", 1);
    ERR(row, "t.txt:2:3: expected a number of at most 128 characters, found one of 129");
    snprintf(row, sizeof row, "%0200d 0 0 0.5\n0 1 0 0.5\n", 1);  /* the first line: data, not a header */
    ERR(row, "t.txt:1:1: expected a number of at most 128 characters, found one of 200");
    ERR("0;0;0;0.5\n0;1;0;0.5\n", "t.txt:1:2: expected white space or a comma between numbers, found ';'");
    ERR("0 0 0 0.5\n0 1 0|0.5\n", "t.txt:2:6: expected white space or a comma between numbers, found '|'");
    ERR("-.5:0:0:1\n", "t.txt:1:4: expected white space or a comma between numbers, found ':'");
    ERR("0 0 0 0.5\r0 1 0 0.5\r", "t.txt:1:10: expected LF or CRLF line endings, found CR alone");
    ERR("0 0 0 0.5\r\n0 1\r0 0.5\r\n", "t.txt:2:4: expected LF or CRLF line endings, found CR alone");
    /* An old Mac file longer than a line may be is still named for its line endings. */
    static char mac[3 * TG_MAX_LINE];
    for (size_t i = 0; i + 10 < sizeof mac; i += 10) memcpy(mac + i, i % 20 ? "0 1 0 0.5\r" : "0 0 0 0.5\r", 10);
    ERR(mac, "t.txt:1:10: expected LF or CRLF line endings, found CR alone");
    ERR("0 0 0 0.5\n0\xc2\xa0" "1 0 0.5\n", "t.txt:2:2: expected white space or a comma, found a non-breaking space (UTF-8 C2 A0)");
    ERR("0 0 0\xa0" "0.5\n0 1 0 0.5\n", "t.txt:1:6: expected white space or a comma, found a non-breaking space (Latin-1 byte A0)");
    /* A0 inside a UTF-8 character (a-grave is C3 A0) is not a space; in a comment anything goes. */
    ERR("0 0 0 0.5\n0 1 0 0.5\xc3\xa0\n", "t.txt:2:7: expected a number, found '0.5\xc3\xa0'");
    c = parse_ok("# a comment may say caf\xc3\xa9, cr\xe8me or \xa0" "\n0 0 0 0.5\n0 1 0 0.5\n");
    tg_centreline_free(&c);
}

/* Input text in a message never carries raw bytes: bytes that are not UTF-8,
 * control characters and invisible characters are escaped. */
static void test_messages_escape_what_they_quote(void **state)
{
    (void)state;
    ERR("0 0 0 0.5\n0 1 \xff 0.5\n", "t.txt:2:5: expected a number, found '\\xff'");
    ERR("0 0 0 0.5\n0 1 0 0.5\x7f\n", "t.txt:2:7: expected a number, found '0.5\\x7f'");
    ERR("0 0 0 0.5\n0 1 \xe2\x80\x8b" "1 0.5\n", "t.txt:2:5: expected a number, found '\\xe2\\x80\\x8b1'");
    ERR("0 0 0 0.5\n0 1 \xc3\xa9t\xc3\xa9 0.5\n", "t.txt:2:5: expected a number, found '\xc3\xa9t\xc3\xa9'");
    ERR("0 0 0 0.5\n0 1 \xed\xb0\x80 0.5\n", "t.txt:2:5: expected a number, found '\\xed\\xb0\\x80'");  /* a surrogate */
    ERR("X Y Z Radius\n\xc0\xaf 0 0 1\n", "t.txt:2:1: expected a number, found '\\xc0\\xaf'");  /* an overlong '/' */
    /* Long tokens are shortened whole characters at a time, escapes included. */
    ERR("0 0 0 0.5\n0 1 \xff\xff\xff\xff\xff\xff\xff\xff\xff\xff 0.5\n",
        "t.txt:2:5: expected a number, found '\\xff\\xff\\xff\\xff\\xff\\xff\\xff\\xff...'");
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_parse("1 2", 3, "bad\xffname.txt", &c, &err), -1);
    assert_string_equal(err.message, "bad\\xffname.txt:1:1: expected 4, 7, 8 or 9 columns (x y z radius [r g b], or the "
                                     "thesis's x y z angle radius r g b, or x y z angle major minor r g b), found 2");
}

static void test_load_reports_unreadable_file(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load("no/such/file.txt", &c, &err), -1);
    assert_string_equal(err.message, "no/such/file.txt: cannot open: No such file or directory");
    assert_int_equal(tg_centreline_load("data/model2.txt", &c, &err), 0);
    assert_int_equal(c.row_count, 28);
    assert_true(c.has_angle);
    tg_centreline_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thesis_eight_columns_with_header),
        cmocka_unit_test(test_formats_by_column_count),
        cmocka_unit_test(test_header_any_order_unknown_ignored_case_insensitive),
        cmocka_unit_test(test_comments_networks_crlf_commas_no_final_newline),
        cmocka_unit_test(test_numbers_are_parsed_exactly),
        cmocka_unit_test(test_errors_in_values),
        cmocka_unit_test(test_errors_in_structure),
        cmocka_unit_test(test_numbers_separators_line_endings_and_spaces_are_named),
        cmocka_unit_test(test_messages_escape_what_they_quote),
        cmocka_unit_test(test_load_reports_unreadable_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
