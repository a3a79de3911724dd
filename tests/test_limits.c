#define _POSIX_C_SOURCE 200809L
/* Jobs too big for their limits are refused before the memory is taken:
 * a file with more rows than any mesh can hold is refused in about its
 * own size of memory (run under an address-space limit of twice the file
 * and 64 MiB), binary data is told from its first block (/dev/zero is
 * endless), and a job over --max-memory is refused with its figure. The
 * big files are made here, in build/test-output, and removed after. */
#include "support.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#define OUT "build/test-output/limits"


static const char *KEEP = "an older image that a refused render must not touch\n";

static const char *bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

/* Runs 3dgen with args, under an address-space limit of limit_kib unless 0;
 * the first line of stderr in line. The exit status, or -1. */
static int run_limited(long limit_kib, const char *args, char *line, size_t size)
{
    char cmd[4096], ulimit[64] = "";
    if (limit_kib > 0) snprintf(ulimit, sizeof ulimit, "ulimit -v %ld && ", limit_kib);
    snprintf(cmd, sizeof cmd, "%s%s %s 2>" OUT "/stderr.txt >/dev/null", ulimit, bin(), args);
    int status = system(cmd);
    tg_first_line(OUT "/stderr.txt", line, size);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void expect(long limit_kib, const char *args, int status, const char *message)
{
    char line[2048];
    int got = run_limited(limit_kib, args, line, sizeof line);
    if (got != status || strcmp(line, message) != 0)
        fail_msg("3dgen %s: exit %d (expected %d)\n  stderr   '%s'\n  expected '%s'", args, got, status, line, message);
}

static void write_keep(void)
{
    FILE *f = fopen(OUT "/out.png", "wb");
    assert_non_null(f);
    fputs(KEEP, f);
    fclose(f);
}

/* out.png is as it was and no temporary file is left. */
static void assert_output_untouched(void)
{
    char *now = tg_read_text(OUT "/out.png", NULL);
    assert_non_null(now);
    assert_string_equal(now, KEEP);
    free(now);
    DIR *d = opendir(OUT);
    assert_non_null(d);
    for (struct dirent *e; (e = readdir(d));) assert_null(strstr(e->d_name, ".tmp"));
    closedir(d);
}

/* rows rows going back and forth between (0,0,0) and (0,0,1), 8 bytes each. */
static long write_back_and_forth(const char *path, long rows, const char *radius)
{
    char pair[64];
    int n = snprintf(pair, sizeof pair, "0 0 0 %s\n0 0 1 %s\n", radius, radius);
    enum { PAIRS = 4096 };
    char *block = malloc((size_t)n * PAIRS);
    assert_non_null(block);
    for (int i = 0; i < PAIRS; i++) memcpy(block + (size_t)i * n, pair, (size_t)n);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    for (long left = rows / 2; left > 0; left -= PAIRS)
        assert_int_equal(fwrite(block, (size_t)n, (size_t)(left < PAIRS ? left : PAIRS), f), (size_t)(left < PAIRS ? left : PAIRS));
    assert_int_equal(fclose(f), 0);
    free(block);
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    return (long)st.st_size;
}

static int setup(void **state)
{
    (void)state;
    return system("rm -rf " OUT " && mkdir -p " OUT) == 0 ? 0 : -1;
}

/* 20 million rows are within the row limit, but no mesh of them fits even
 * at 3 sides: refused before a row is stored, in twice the file's size. */
static void test_twenty_million_rows_refused_in_twice_the_file(void **state)
{
    (void)state;
    long size = write_back_and_forth(OUT "/twenty-million.txt", 20000000, "1");
    long limit = TG_SANITIZED ? 0 : (2 * size + (64L << 20)) / 1024;
    if (TG_SANITIZED) print_message("AddressSanitizer cannot run under an address-space limit: run without one\n");
    const char *message = OUT "/twenty-million.txt: expected at most 10666666 rows (a mesh of at most 32000000 vertices at "
                              "--sides 3, the fewest), found 20000000";
    expect(limit, "info " OUT "/twenty-million.txt --sides 3", 1, message);
    write_keep();
    expect(limit, "render " OUT "/twenty-million.txt -o " OUT "/out.png", 1, message);
    assert_output_untouched();
    /* One row more is over the row limit, said at that row, also before any is stored. */
    FILE *f = fopen(OUT "/twenty-million.txt", "ab");
    assert_non_null(f);
    fputs("0 0 0 1\n", f);
    fclose(f);
    expect(limit, "info " OUT "/twenty-million.txt", 1,
           OUT "/twenty-million.txt:20000001:1: expected at most 20000000 rows, found more");
    remove(OUT "/twenty-million.txt");
}

/* A few million rows over the mesh limit at the sides asked for: the
 * advice is the sides that would fit. */
static void test_rows_over_the_mesh_at_these_sides(void **state)
{
    (void)state;
    long size = write_back_and_forth(OUT "/four-million.txt", 4000000, "1");
    long limit = TG_SANITIZED ? 0 : (2 * size + (64L << 20)) / 1024;
    write_keep();
    expect(limit, "render " OUT "/four-million.txt --sides 9 -o " OUT "/out.png", 1,
           OUT "/four-million.txt: expected a mesh of at most 32000000 vertices, found at least 36000000 (4000000 rows at "
               "--sides 9): use --sides 8 or fewer");
    assert_output_untouched();
    remove(OUT "/four-million.txt");
}

/* A million rows going back and forth: each reversal a rounded corner of
 * several rings, so that even at 3 sides the mesh is too big; the rings are
 * counted, not made, and the message says so rather than advising sides. */
static void test_zigzag_refused_with_workable_advice(void **state)
{
    (void)state;
    write_back_and_forth(OUT "/zigzag.txt", 1000000, "0.5");
    expect(0, "info " OUT "/zigzag.txt --sides 3", 1,
           OUT "/zigzag.txt: expected a mesh of at most 32000000 vertices, found 44999916 at --sides 3, the fewest: too many "
               "rows (1000000 rows make 8999984 rings with the rounded corners; about 711112 such rows fit)");
    expect(0, "info " OUT "/zigzag.txt --sides 4", 1,
           OUT "/zigzag.txt: expected a mesh of at most 32000000 vertices, found 53999900 at --sides 4 and 44999916 even at "
               "--sides 3, the fewest: too many rows (1000000 rows make 8999984 rings with the rounded corners; about "
               "711112 such rows fit)");
    remove(OUT "/zigzag.txt");
}

/* Binary data is told from the first 4 KiB: /dev/zero under a limit far
 * below the 512 MiB an old reader took before refusing it. */
static void test_binary_told_from_the_first_block(void **state)
{
    (void)state;
    long limit = TG_SANITIZED ? 0 : 64L << 10;
    write_keep();
    expect(limit, "render /dev/zero -o " OUT "/out.png", 1,
           "/dev/zero:1:1: expected a text centreline file, found binary data (byte 0x00)");
    assert_output_untouched();
    /* A text start and then a NUL on line 3: its line and column. */
    FILE *f = fopen(OUT "/nul.txt", "wb");
    assert_non_null(f);
    fputs("0 0 0 1\n0 0 1 1\n0 0 2", f);
    fputc(0, f);
    fputs(" 1\n", f);
    fclose(f);
    expect(0, "render " OUT "/nul.txt -o " OUT "/out.png", 1,
           OUT "/nul.txt:3:6: expected a text centreline file, found binary data (byte 0x00)");
    /* Mostly control bytes, no NUL: binary too. */
    f = fopen(OUT "/controls.txt", "wb");
    assert_non_null(f);
    for (int i = 0; i < 5000; i++) fputc(i % 3 ? 0x01 : '7', f);
    fclose(f);
    expect(0, "info " OUT "/controls.txt", 1, OUT "/controls.txt:1:2: expected a text centreline file, found binary data (byte 0x01)");
    /* One stray control byte in text past the first block: the line's own message. */
    f = fopen(OUT "/late.txt", "wb");
    assert_non_null(f);
    for (int i = 0; i < 1000; i++) fprintf(f, "0 0 %d 1\n", i);
    fputs("0 0 \x02 1\n", f);
    fclose(f);
    expect(0, "info " OUT "/late.txt", 1, OUT "/late.txt:1001:5: expected text, found binary data (byte 0x02)");
    assert_output_untouched();
}

/* --max-memory: the job's figure before anything is allocated, and the
 * output directory left empty. */
static void test_max_memory(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT "/fly"), 0);
    expect(0, "fly data/model3.txt -o " OUT "/fly --size 16384x16384 --threads 4 --max-memory 6G", 1,
           "3dgen fly: this job needs about 8.1 GiB (a mesh of at least 5040 vertices, --size 16384x16384, 4 threads), over "
           "--max-memory 6 GiB");
    DIR *d = opendir(OUT "/fly");
    assert_non_null(d);
    int entries = 0;
    for (struct dirent *e; (e = readdir(d));) entries += e->d_name[0] != '.';
    closedir(d);
    assert_int_equal(entries, 0);
    write_keep();
    expect(0, "render data/digestive.txt --threads 1 --max-memory 100M -o " OUT "/out.png", 1,
           "3dgen render: this job needs about 228.3 MiB (a mesh of at least 983880 vertices, --size 500x500), over --max-memory 100 MiB");
    /* The exact mesh, once its rings are counted: more than the rows alone. */
    expect(0, "info data/digestive.txt --threads 1 --max-memory 77.3M", 1,
           "3dgen info: this job needs about 77.4 MiB (a mesh of 989344 vertices), over --max-memory 77.3 MiB");
    assert_output_untouched();
    expect(0, "render data/model2.txt --max-memory 64X -o " OUT "/out.png", 2,
           "3dgen render: --max-memory: expected a size such as 512M or 8G, of at least 1M, found '64X' (see 3dgen render --help)");
    expect(0, "render data/model2.txt --max-memory 0.5K -o " OUT "/out.png", 2,
           "3dgen render: --max-memory: expected a size such as 512M or 8G, of at least 1M, found '0.5K' (see 3dgen render --help)");
    /* Decimal only, as every option's number: no hex, no inf. */
    expect(0, "render data/model2.txt --max-memory 0x10G -o " OUT "/out.png", 2,
           "3dgen render: --max-memory: expected a size such as 512M or 8G, of at least 1M, found '0x10G' (see 3dgen render --help)");
    expect(0, "render data/model2.txt --max-memory inf -o " OUT "/out.png", 2,
           "3dgen render: --max-memory: expected a size such as 512M or 8G, of at least 1M, found 'inf' (see 3dgen render --help)");
    expect(0, "fly data/model3.txt -o " OUT "/fly --threads 65", 2,
           "3dgen fly: --threads: expected a count from 1 to 64, found '65' (see 3dgen fly --help)");
    assert_output_untouched();
    /* Within the limit, the same job runs. */
    char line[2048];
    assert_int_equal(run_limited(0, "render data/model2.txt --max-memory 512M -o " OUT "/ok.png", line, sizeof line), 0);
    struct stat st;
    assert_int_equal(stat(OUT "/ok.png", &st), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_twenty_million_rows_refused_in_twice_the_file),
        cmocka_unit_test(test_rows_over_the_mesh_at_these_sides),
        cmocka_unit_test(test_zigzag_refused_with_workable_advice),
        cmocka_unit_test(test_binary_told_from_the_first_block),
        cmocka_unit_test(test_max_memory),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
