/* Text centrelines as other programs write them (docs/formats.md): quoted
 * column names, ParaView's CSV, files joined end to end, VMTK's .dat with
 * its repeated centres and its centrelines one after the other, and a path
 * id column; each with its exact counts, warnings and errors. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"

#define OUT "build/test-output/text-formats"

/* The warnings a parse told, in order. */
typedef struct heard { int count; char message[4][600]; } heard;

static void hear(void *self, const char *message)
{
    heard *h = self;
    if (h->count < 4) snprintf(h->message[h->count], sizeof h->message[0], "%s", message);
    h->count++;
}

static tg_centreline parse_opt(const char *text, const char *path_column, heard *h)
{
    tg_parse_options opt = {.path_column = path_column, .warn = hear, .warn_self = h};
    tg_centreline c;
    tg_error err;
    memset(h, 0, sizeof *h);
    if (tg_centreline_parse_with(text, strlen(text), "t.txt", &opt, &c, &err) != 0) fail_msg("unexpected error: %s", err.message);
    return c;
}

static void expect_error(const char *text, const char *path_column, const char *message)
{
    tg_parse_options opt = {.path_column = path_column};
    tg_centreline c;
    tg_error err;
    memset(&c, 0x5a, sizeof c);
    assert_int_equal(tg_centreline_parse_with(text, strlen(text), "t.txt", &opt, &c, &err), -1);
    assert_string_equal(err.message, message);
    assert_null(c.rows);  /* nothing half-built */
    assert_int_equal(c.path_count, 0);
}

static void expect_path(const tg_centreline *c, size_t p, size_t first, size_t count)
{
    assert_true(p < c->path_count);
    assert_int_equal(c->paths[p].first, first);
    assert_int_equal(c->paths[p].count, count);
}

static void test_quoted_names_as_spreadsheets_write_them(void **state)
{
    (void)state;
    heard h;
    tg_centreline c = parse_opt("\"X\",\"Y\",\"Z\",\"Radius\"\n0,0,0,0.5\n0,1,0,0.25\n", NULL, &h);
    assert_int_equal(c.row_count, 2);
    assert_true(c.rows[1].y == 1 && c.rows[1].major == 0.25);
    tg_centreline_free(&c);
    /* A quoted name may hold spaces, commas, '#' and doubled quotes. */
    c = parse_opt("\"Point #, \"\"id\"\"\" \"radius\" x y z # a comment\n7 0.5 1 2 3\n8 0.5 1 2 4\n", NULL, &h);
    assert_int_equal(c.row_count, 2);
    assert_true(c.rows[0].x == 1 && c.rows[0].z == 3 && c.rows[1].z == 4 && c.rows[0].major == 0.5);
    assert_int_equal(h.count, 0);
    tg_centreline_free(&c);
    expect_error("\"X,\"Y\",\"Z\",\"Radius\"\n0,0,0,1\n", NULL,
                 "t.txt:1:5: expected a comma or white space after the closing quote, found 'Y\"'");
    expect_error("\"X\",\"Y\",\"Z\",\"Radius\n0,0,0,1\n", NULL,
                 "t.txt:1:20: expected a closing quote for the one at column 13, found the end of the line");
    expect_error("\"X\" \"Y\" \"Z\" \"Radius\"\n\"0\" 0 0 1\n", NULL, "t.txt:2:1: expected a number, found '\"0\"'");
    expect_error("\"X\" \"Y\" \"Z\" \"Radius\" \"x\"\n", NULL, "t.txt:1:22: expected each column name once, found '\"x\"' again");
}

static void test_paraview_csv_points_columns(void **state)
{
    (void)state;
    heard h;
    tg_centreline c = parse_opt("\"Radius\",\"EdgeArray:0\",\"EdgeArray:1\",\"Points:0\",\"Points:1\",\"Points:2\"\n"
                                "0.5,0,1,10,20,30\n0.75,1,2,10,20,31\n0.75,2,3,10,20,32\n",
                                NULL, &h);
    assert_int_equal(c.row_count, 3);
    assert_int_equal(c.path_count, 1);
    assert_true(c.rows[0].x == 10 && c.rows[0].y == 20 && c.rows[0].z == 30 && c.rows[0].major == 0.5);
    assert_true(c.rows[2].z == 32 && c.rows[2].major == 0.75 && !c.has_color && !c.has_angle);
    tg_centreline_free(&c);
    /* Points_0 as some exports spell it; VMTK's radius name. */
    c = parse_opt("Points_0 Points_1 Points_2 MaximumInscribedSphereRadius\n1 2 3 0.5\n1 2 4 0.5\n", NULL, &h);
    assert_true(c.rows[1].x == 1 && c.rows[1].z == 4 && c.rows[1].major == 0.5);
    tg_centreline_free(&c);
    expect_error("\"Points:0\",\"Points:1\",\"Points:2\"\n0,0,0\n", NULL,
                 "t.txt:1:1: expected a Radius column (or Major and Minor), found neither");
    expect_error("\"Points:0\",\"Points:1\",\"Points:2\",\"Radius\",\"X\"\n", NULL,
                 "t.txt:1:43: expected each column name once, found '\"X\"' again");
}

static void test_a_repeated_header_starts_a_new_path(void **state)
{
    (void)state;
    heard h;
    tg_centreline c = parse_opt("X Y Z Radius\n0 0 0 1\n0 0 1 1\nX Y Z Radius\n5 0 0 1\n5 0 1 1\n5 0 2 1\n", NULL, &h);
    assert_int_equal(c.row_count, 5);
    assert_int_equal(c.path_count, 2);
    expect_path(&c, 0, 0, 2);
    expect_path(&c, 1, 2, 3);
    assert_int_equal(c.rows[2].line, 5);
    assert_int_equal(h.count, 0);
    tg_centreline_free(&c);
    /* With a blank line before it too, and quoted (ParaView files joined). */
    c = parse_opt("\"Points:0\",\"Points:1\",\"Points:2\",\"Radius\"\n0,0,0,1\n0,0,1,1\n\n"
                  "\"Points:0\",\"Points:1\",\"Points:2\",\"Radius\"\n3,0,0,1\n3,0,1,1\n",
                  NULL, &h);
    assert_int_equal(c.path_count, 2);
    expect_path(&c, 1, 2, 2);
    tg_centreline_free(&c);
    const char *text = "X Y Z Radius\n0 0 0 1\n0 0 1 1\nX Y Z Radius\n5 0 0 1\n5 0 1 1\n";
    assert_int_equal(tg_centreline_rows_in(text, strlen(text)), 4);
    /* A byte order mark before a first row of numbers: skipped by the
     * count as by the parse (fuzz_parse found the count one short). */
    const char *marked = "\xEF\xBB\xBF" "5,5,0 1\n0,0,4,1\n5,0,0,1\n";
    assert_int_equal(tg_centreline_rows_in(marked, strlen(marked)), 3);
    c = parse_opt(marked, NULL, &h);
    assert_int_equal(c.row_count, 3);
    tg_centreline_free(&c);
    /* Another header is not the same one: it is a row in error. */
    expect_error("X Y Z Radius\n0 0 0 1\n0 0 1 1\nx y z radius\n5 0 0 1\n5 0 1 1\n", NULL,
                 "t.txt:4:1: expected a number, found 'x'");
    expect_error("X Y Z Radius\n0 0 0 1\n0 0 1 1\nX Y Z Radius\n5 0 0 1\n", NULL,
                 "t.txt:5:1: expected at least 2 rows in a path (a repeated header starts a new one), found 1");
}

/* VMTK's point-data writer: one row per point, its centrelines one after
 * the other (each from its outlet back to the inlet), centres repeated. */
static void test_vmtk_rows_repeats_dropped_and_jumps_split(void **state)
{
    (void)state;
    heard h;
    tg_centreline c = parse_opt("X Y Z MaximumInscribedSphereRadius EdgeArray0 EdgeArray1\n"
                                "0 0 9 1 0 1\n0 0 8 1 1 2\n0 0 8 1 2 3\n0 0 8 1 3 4\n0 0 7 1 4 5\n"
                                "20 0 9 1 5 6\n20 0 8 1 6 7\n20 0 8 1 7 8\n",
                                NULL, &h);
    assert_int_equal(c.row_count, 5);
    assert_int_equal(c.path_count, 2);
    expect_path(&c, 0, 0, 3);
    expect_path(&c, 1, 3, 2);
    assert_true(c.rows[2].z == 7 && c.rows[2].line == 6 && c.rows[3].x == 20);
    assert_int_equal(h.count, 2);
    assert_string_equal(h.message[0], "t.txt:7:1: warning: a new path starts at line 7: its centre is 20.0998 from the previous "
                                      "row's (line 6), more than 4 times the larger radius (1)");
    assert_string_equal(h.message[1], "t.txt:4:1: warning: dropped 3 rows repeating the previous row's centre, the first on line 4");
    tg_centreline_free(&c);
    /* Four radii apart is no jump; just over is. ParaView's CSV too. */
    c = parse_opt("\"Points:0\",\"Points:1\",\"Points:2\",\"Radius\"\n0,0,0,0.5\n0,0,2,0.5\n0,0,4.0001,0.5\n0,0,5,0.5\n", NULL, &h);
    assert_int_equal(c.path_count, 2);
    expect_path(&c, 0, 0, 2);
    assert_int_equal(h.count, 1);
    assert_string_equal(h.message[0], "t.txt:4:1: warning: a new path starts at line 4: its centre is 2.0001 from the previous "
                                      "row's (line 3), more than 4 times the larger radius (0.5)");
    tg_centreline_free(&c);
    c = parse_opt("X Y Z MaximumInscribedSphereRadius\n0 0 0 1\n0 0 1 1\n0 0 1 1\n", NULL, &h);
    assert_int_equal(h.count, 1);
    assert_string_equal(h.message[0], "t.txt:4:1: warning: dropped 1 row repeating the previous row's centre, the first on line 4");
    tg_centreline_free(&c);
    expect_error("X Y Z MaximumInscribedSphereRadius\n0 0 0 1\n0 0 1 1\n30 0 0 1\n", NULL,
                 "t.txt:4:1: expected at least 2 rows in a path (a jump of more than 4 radii starts a new one), found 1");
    expect_error("X Y Z MaximumInscribedSphereRadius\n0 0 0 1\n30 0 0 1\n30 0 1 1\n", NULL,
                 "t.txt:2:1: expected at least 2 rows in a path (a jump of more than 4 radii starts a new one), found 1");
    expect_error("X Y Z MaximumInscribedSphereRadius\n0 0 0 1\n0 0 0 1\n", NULL,
                 "t.txt:2:1: expected at least 2 rows in a path (a blank line ends a path), found 1");
}

/* The thesis's format and any other header keep the refusal: there a
 * repeated row is a mistake, and a long step is the model's own. */
static void test_other_files_keep_the_refusal_and_their_long_steps(void **state)
{
    (void)state;
    expect_error("0 0 0 0.5\n0 1 0 0.5\n0 1 0 0.5\n", NULL,
                 "t.txt:3:1: expected a centre different from the previous row's (line 2), found the same point");
    expect_error("X Y Z Radius\n0 0 0 0.5\n0 1 0 0.5\n0 1 0 0.5\n", NULL,
                 "t.txt:4:1: expected a centre different from the previous row's (line 3), found the same point");
    heard h;
    tg_centreline c = parse_opt("X Y Z Radius\n0 0 0 0.5\n0 0 100 0.5\n", NULL, &h);
    assert_int_equal(c.path_count, 1);
    assert_int_equal(h.count, 0);
    tg_centreline_free(&c);
}

static void test_a_path_id_column(void **state)
{
    (void)state;
    heard h;
    tg_centreline c = parse_opt("X Y Z Radius \"CenterlineIds\"\n0 0 0 1 0\n0 0 1 1 0\n0 0 2 1 0\n"
                                "4 0 0 1 1\n4 0 1 1 1\n\n9 0 0 1 1\n9 0 1 1 1\n0 0 2 1 0\n0 0 3 1 0\n",
                                "centerlineids", &h);
    assert_int_equal(c.row_count, 9);
    assert_int_equal(c.path_count, 4);  /* the blank line still ends one; an id seen before starts another */
    expect_path(&c, 0, 0, 3);
    expect_path(&c, 1, 3, 2);
    expect_path(&c, 2, 5, 2);
    expect_path(&c, 3, 7, 2);
    tg_centreline_free(&c);
    /* In a VMTK export the ids split the paths: no jump is looked for. */
    c = parse_opt("X Y Z MaximumInscribedSphereRadius Path\n0 0 0 1 a\n0 0 50 1 a\n0 0 50 1 a\n9 0 0 1 b\n9 0 1 1 b\n", "Path", &h);
    assert_int_equal(c.path_count, 2);
    expect_path(&c, 0, 0, 2);
    assert_int_equal(h.count, 1);
    assert_string_equal(h.message[0], "t.txt:4:1: warning: dropped 1 row repeating the previous row's centre, the first on line 4");
    tg_centreline_free(&c);
    expect_error("X Y Z Radius\n0 0 0 1\n0 0 1 1\n", "Path", "t.txt:1:1: expected a column named 'Path' for the path ids, found none");
    expect_error("0 0 0 1\n0 0 1 1\n", "Path", "t.txt:1:1: expected a header line naming the path column 'Path', found a row");
    expect_error("X Y Z Radius Path\n0 0 0 1 a\n0 0 1 1 a\n0 0 2 1 b\n0 0 3 1 c\n0 0 4 1 c\n", "Path",
                 "t.txt:4:1: expected at least 2 rows in a path (a new value in column 'Path' starts a new one), found 1");
    expect_error("X Y Z Radius Path\n0 0 0 1 a\n0 0 1 1 b\n0 0 2 1 b\n", "Path",
                 "t.txt:2:1: expected at least 2 rows in a path (a new value in column 'Path' starts a new one), found 1");
}

static void test_no_warning_function_no_trouble(void **state)
{
    (void)state;
    const char *text = "X Y Z MaximumInscribedSphereRadius\n0 0 0 1\n0 0 0 1\n0 0 1 1\n9 9 9 1\n9 9 8 1\n";
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_parse(text, strlen(text), "t.txt", &c, &err), 0);
    assert_int_equal(c.row_count, 4);
    assert_int_equal(c.path_count, 2);
    tg_centreline_free(&c);
}

/* data/vmtk-style.dat: two centrelines of a bifurcation as VMTK's writer
 * puts them, outlet to inlet each, three centres repeated. */
static void test_vmtk_style_sample(void **state)
{
    (void)state;
    heard h = {0};
    tg_parse_options opt = {.warn = hear, .warn_self = &h};
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load_with("data/vmtk-style.dat", &opt, &c, &err), 0);
    assert_int_equal(c.row_count, 74);
    assert_int_equal(c.path_count, 2);
    expect_path(&c, 0, 0, 37);
    expect_path(&c, 1, 37, 37);
    assert_true(c.rows[0].x == -10 && c.rows[0].z == 35 && c.rows[36].z == 0 && c.rows[36].major == 2);  /* outlet to inlet */
    assert_true(c.rows[37].x == 10 && c.rows[73].z == 0);
    assert_int_equal(h.count, 2);
    assert_string_equal(h.message[0], "data/vmtk-style.dat:41:1: warning: a new path starts at line 41: its centre is 36.4005 from "
                                      "the previous row's (line 40), more than 4 times the larger radius (2)");
    assert_string_equal(h.message[1], "data/vmtk-style.dat:8:1: warning: dropped 3 rows repeating the previous row's centre, the "
                                      "first on line 8");
    tg_centreline_free(&c);
}

/* The command prints the warnings on stderr, and --path-column reaches the
 * reader. */
static void test_command_line(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT), 0);
    char line[1024];
    assert_int_equal(tg_run_3dgen(OUT, "info data/vmtk-style.dat", line, sizeof line), 0);
    assert_string_equal(line, "data/vmtk-style.dat:41:1: warning: a new path starts at line 41: its centre is 36.4005 from the "
                              "previous row's (line 40), more than 4 times the larger radius (2)");
    char *err = tg_read_text(OUT "/stderr.txt", NULL), *out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(err, "\ndata/vmtk-style.dat:8:1: warning: dropped 3 rows repeating the previous row's centre, the "
                                "first on line 8\n"));
    assert_non_null(strstr(out, "\nrows:         74\npaths:        2\n"));
    free(err);
    free(out);
    tg_write_text(OUT "/ids.csv", "\"X\",\"Y\",\"Z\",\"Radius\",\"Id\"\n0,0,0,1,7\n0,0,1,1,7\n0,0,2,1,8\n0,0,3,1,8\n");
    assert_int_equal(tg_run_3dgen(OUT, "info " OUT "/ids.csv --path-column Id", line, sizeof line), 0);
    out = tg_read_text(OUT "/stdout.txt", NULL);
    assert_non_null(strstr(out, "\npaths:        2\n"));
    free(out);
    tg_expect_3dgen(OUT, "info " OUT "/ids.csv --path-column Path", 1,
                    OUT "/ids.csv:1:1: expected a column named 'Path' for the path ids, found none");
    tg_expect_3dgen(OUT, "info data/bifurcation.vtp --path-column Id", 1,
                    "data/bifurcation.vtp: --path-column: expected a text centreline file, found a VTK file, whose cells are its paths");
    tg_expect_3dgen(OUT, "render data/model2.txt --path-column '' -o " OUT "/x.png", 2,
                    "3dgen render: --path-column: expected the name of a column (up to 127 bytes), found '' (see 3dgen render --help)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quoted_names_as_spreadsheets_write_them),
        cmocka_unit_test(test_paraview_csv_points_columns),
        cmocka_unit_test(test_a_repeated_header_starts_a_new_path),
        cmocka_unit_test(test_vmtk_rows_repeats_dropped_and_jumps_split),
        cmocka_unit_test(test_other_files_keep_the_refusal_and_their_long_steps),
        cmocka_unit_test(test_a_path_id_column),
        cmocka_unit_test(test_no_warning_function_no_trouble),
        cmocka_unit_test(test_vmtk_style_sample),
        cmocka_unit_test(test_command_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
