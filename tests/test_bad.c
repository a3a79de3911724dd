#define _POSIX_C_SOURCE 200809L
/* The bad-input corpus: every file in tests/bad/expected.tsv gives its exit
 * status and exact first line of stderr, and a failed render leaves the
 * output file as it was (no output created, none changed, no temporary file
 * left). Files too big to commit (a 10 MB line, a 1 GB sparse file) are made
 * here; bad command lines follow. */
#include "support.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#define OUT "build/test-output/bad"

static const char *KEEP = "an older image that a failed render must not touch\n";

static const char *bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

static int run(const char *args, char *line, size_t size)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s 2>" OUT "/stderr.txt >/dev/null", bin(), args);
    int status = system(cmd);
    tg_first_line(OUT "/stderr.txt", line, size);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void write_keep(void)
{
    FILE *f = fopen(OUT "/out.png", "wb");
    assert_non_null(f);
    fputs(KEEP, f);
    fclose(f);
}

static int temporaries_left(void)
{
    DIR *d = opendir(OUT);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) n += strstr(e->d_name, ".tmp") != NULL;
    if (d) closedir(d);
    return n;
}

static void expect_render(const char *input, int status, const char *message)
{
    char args[1024], line[2048];
    write_keep();
    snprintf(args, sizeof args, "render %s -o " OUT "/out.png", input);
    int got = run(args, line, sizeof line);
    if (got != status || strcmp(line, message) != 0)
        fail_msg("%s: exit %d (expected %d)\n  stderr   '%s'\n  expected '%s'", input, got, status, line, message);
    char *now = tg_read_text(OUT "/out.png", NULL);
    assert_non_null(now);
    if (status != 0) assert_string_equal(now, KEEP);
    else assert_true(memcmp(now, "\x89PNG", 4) == 0);
    free(now);
    assert_int_equal(temporaries_left(), 0);
}

static int setup(void **state)
{
    (void)state;
    return system("rm -rf " OUT " && mkdir -p " OUT) == 0 ? 0 : -1;
}

static void test_corpus(void **state)
{
    (void)state;
    size_t size;
    char *table = tg_read_text("tests/bad/expected.tsv", &size);
    assert_non_null(table);
    int cases = 0;
    for (char *line = strtok(table, "\n"); line; line = strtok(NULL, "\n")) {
        if (line[0] == '#') continue;
        char *tab1 = strchr(line, '\t'), *tab2 = tab1 ? strchr(tab1 + 1, '\t') : NULL;
        assert_non_null(tab2);
        *tab1 = 0, *tab2 = 0;
        char input[512];
        snprintf(input, sizeof input, "tests/bad/%s", line);
        expect_render(input, atoi(tab1 + 1), tab2 + 1);
        cases++;
    }
    free(table);
    assert_true(cases >= 40);
}

static void test_made_here_long_line_sparse_file_directory(void **state)
{
    (void)state;
    FILE *f = fopen(OUT "/long-line.txt", "wb");
    assert_non_null(f);
    fputs("0 0 0 0.5\n", f);
    for (int i = 0; i < 10 << 20; i++) fputc(i % 2 ? ' ' : '1', f);
    fputc('\n', f);
    fclose(f);
    expect_render(OUT "/long-line.txt", 1, OUT "/long-line.txt:2:1: expected a line of at most 8192 bytes, found one of 10485760 bytes");
    f = fopen(OUT "/sparse.txt", "wb");
    assert_non_null(f);
    assert_int_equal(fseek(f, (1L << 30) - 1, SEEK_SET), 0);
    fputc('\n', f);
    fclose(f);
    expect_render(OUT "/sparse.txt", 1, OUT "/sparse.txt:1:1: expected a file of at most 512 MiB, found one of 1024 MiB");
    remove(OUT "/sparse.txt");
    expect_render("tests/bad", 1, "tests/bad: cannot read: Is a directory");
    expect_render("tests/bad/no-such-file.txt", 1, "tests/bad/no-such-file.txt: cannot open: No such file or directory");
}

static void test_bad_command_lines(void **state)
{
    (void)state;
    char line[2048];
    write_keep();
    struct { const char *args; int status; const char *message; } cases[] = {
        {"render data/model2.txt --size 0x0 -o " OUT "/out.png", 2,
         "3dgen render: --size: expected WIDTHxHEIGHT from 1x1 to 16384x16384, found '0x0' (see 3dgen render --help)"},
        {"render data/model2.txt --size -5x5 -o " OUT "/out.png", 2,
         "3dgen render: --size: expected WIDTHxHEIGHT from 1x1 to 16384x16384, found '-5x5' (see 3dgen render --help)"},
        {"render data/model2.txt --size 500 -o " OUT "/out.png", 2,
         "3dgen render: --size: expected WIDTHxHEIGHT from 1x1 to 16384x16384, found '500' (see 3dgen render --help)"},
        {"render data/model2.txt --size 99999x2 -o " OUT "/out.png", 2,
         "3dgen render: --size: expected WIDTHxHEIGHT from 1x1 to 16384x16384, found '99999x2' (see 3dgen render --help)"},
        {"render data/model2.txt --sides 2 -o " OUT "/out.png", 2,
         "3dgen render: --sides: expected a whole number from 3 to 3600, found '2' (see 3dgen render --help)"},
        {"render data/model2.txt --zoom 0 -o " OUT "/out.png", 2,
         "3dgen render: --zoom: expected a factor from 0.001 to 1000, found '0' (see 3dgen render --help)"},
        {"render data/model2.txt --background 1,2,3 -o " OUT "/out.png", 2,
         "3dgen render: --background: expected R,G,B from 0 to 1, found '1,2,3' (see 3dgen render --help)"},
        {"render data/missing.txt -o " OUT "/out.png", 1, "data/missing.txt: cannot open: No such file or directory"},
        {"render data/model2.txt --at 999 -o " OUT "/out.png", 1,
         "3dgen render: --at: expected a row from 1 to 27 (the camera aims at the next row), found 999"},
        {"render data/model2.txt -o " OUT "/a-directory.png", 1, NULL},
        {"render data/model2.txt -o /nonexistent-dir/out.png", 1,
         "3dgen render: expected an existing directory, found no directory '/nonexistent-dir'"},
        {"export data/model2.txt -o " OUT "/out.png", 2,
         "3dgen export: -o: expected a file name ending in .obj, .ply or .stl, found 'build/test-output/bad/out.png' (see 3dgen export --help)"},
    };
    assert_int_equal(system("mkdir -p " OUT "/a-directory.png"), 0);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int got = run(cases[i].args, line, sizeof line);
        if (got != cases[i].status || (cases[i].message && strcmp(line, cases[i].message) != 0))
            fail_msg("3dgen %s: exit %d (expected %d)\n  stderr   '%s'\n  expected '%s'", cases[i].args, got,
                     cases[i].status, line, cases[i].message ? cases[i].message : "(any)");
        char *now = tg_read_text(OUT "/out.png", NULL);
        assert_string_equal(now, KEEP);
        free(now);
        assert_int_equal(temporaries_left(), 0);
    }
    /* The target that is a directory is still a directory, with nothing in it. */
    struct stat st;
    assert_int_equal(stat(OUT "/a-directory.png", &st), 0);
    assert_true(S_ISDIR(st.st_mode));
}

/* The digestive model at full detail (a million mesh vertices) renders in
 * under 120 MiB: the vertex cache's 77 MB of scratch comes from calloc, and
 * as the wall is drawn as grids only the marks' part of it is touched (it
 * was 158 MiB when the scratch was cleared by hand). Before the million
 * rows below: the peak is the largest of all children so far. */
static void test_full_detail_leaves_the_vertex_cache_untouched(void **state)
{
    (void)state;
    char line[2048];
    assert_int_equal(run("render data/digestive.txt --lod off --view right -o " OUT "/digestive.png", line, sizeof line), 0);
    struct rusage ru;
    assert_int_equal(getrusage(RUSAGE_CHILDREN, &ru), 0);
    double mib = ru.ru_maxrss / 1024.0;
    print_message("digestive at full detail: peak %.0f MiB\n", mib);
    assert_true(mib < 120.0 * (TG_SANITIZED ? 3 : 1));
}

/* A million rows load and render within the memory docs/usage.md states
 * (about 230 bytes per mesh vertex all told): at 4 sides, 4 million vertices. */
static void test_million_rows_within_stated_memory(void **state)
{
    (void)state;
    FILE *f = fopen(OUT "/million.txt", "wb");
    assert_non_null(f);
    for (long i = 0; i < 1000000; i++)  /* a long, gently winding pipe */
        fprintf(f, "%.4f %.4f %.4f 0.3\n", 0.5 * (double)i, 40.0 * ((i / 1000) % 2 ? 1 : -1) * ((double)(i % 1000) / 1000.0),
                (double)(i % 7) * 0.01);
    fclose(f);
    char line[2048];
    int status = run("render " OUT "/million.txt --sides 4 --view right --size 200x200 -o " OUT "/million.png", line, sizeof line);
    assert_int_equal(status, 0);
    struct rusage ru;
    assert_int_equal(getrusage(RUSAGE_CHILDREN, &ru), 0);
    double mb = ru.ru_maxrss / 1024.0;
    print_message("1,000,000 rows at 4 sides: peak %.0f MB\n", mb);
    /* 230 bytes a vertex, with a tenth to spare; AddressSanitizer's shadow
     * memory and quarantine (make asan) take up to twice as much again. */
    assert_true(mb < 4e6 * 230 / 1e6 * 1.1 * (TG_SANITIZED ? 3 : 1));
    /* At the default 360 sides the mesh would be too large: a clear refusal. */
    status = run("render " OUT "/million.txt -o " OUT "/million.png", line, sizeof line);
    assert_int_equal(status, 1);
    assert_string_equal(line, OUT "/million.txt: expected a mesh of at most 32000000 vertices, found at least 360000000 (1000000 rows "
                              "at --sides 360): use --sides 32 or fewer");
    /* Past the rows' lower bound, the exact mesh with its marks and corners. */
    status = run("render " OUT "/million.txt --sides 32 -o " OUT "/million.png", line, sizeof line);
    assert_int_equal(status, 1);
    assert_string_equal(line, OUT "/million.txt: expected a mesh of at most 32000000 vertices, found 33999996: use --sides 30 or fewer");
    remove(OUT "/million.txt");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corpus),
        cmocka_unit_test(test_made_here_long_line_sparse_file_directory),
        cmocka_unit_test(test_bad_command_lines),
        cmocka_unit_test(test_full_detail_leaves_the_vertex_cache_untouched),
        cmocka_unit_test(test_million_rows_within_stated_memory),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
