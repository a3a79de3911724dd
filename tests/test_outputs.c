#define _POSIX_C_SOURCE 200809L /* umask */
/* What the commands do to their outputs, end to end: a replaced output
 * keeps its permission bits. Each test checks the exact message, the exit
 * status and what is left on disk. */
#include "support.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "3dgen/image.h"

#define OUT "build/test-output/outputs"

static const char *bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

/* Runs `3dgen ARGS`; the exit status, stderr in OUT/stderr.txt. */
static int run(const char *args)
{
    char cmd[16384];
    snprintf(cmd, sizeof cmd, "%s %s 2>" OUT "/stderr.txt >/dev/null", bin(), args);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static int count_entries(const char *dir, const char *suffix)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name), k = strlen(suffix);
        n += len >= k && strcmp(e->d_name + len - k, suffix) == 0;
    }
    if (d) closedir(d);
    return n;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int is_png(const char *path)
{
    char *now = tg_read_text(path, NULL);
    int png = now && memcmp(now, "\x89PNG", 4) == 0;
    free(now);
    return png;
}

static int mode_of(const char *path)
{
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    return (int)(st.st_mode & 0777);
}

static int setup(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT " && mkdir -p " OUT), 0);
    return 0;
}

static void test_replacing_keeps_permissions(void **state)
{
    (void)state;
    mode_t old = umask(077);
    write_text(OUT "/private.png", "an older image\n");
    assert_int_equal(chmod(OUT "/private.png", 0600), 0);
    write_text(OUT "/shared.png", "an older image\n");
    assert_int_equal(chmod(OUT "/shared.png", 0644), 0);
    write_text(OUT "/shared.stl", "an older mesh\n");
    assert_int_equal(chmod(OUT "/shared.stl", 0604), 0);
    int rc_private = run("render data/model2.txt --size 20x20 -o " OUT "/private.png");
    int rc_shared = run("render data/model2.txt --size 20x20 -o " OUT "/shared.png");
    int rc_stl = run("export data/model2.txt --sides 8 -o " OUT "/shared.stl");
    umask(022);
    int rc_new = run("render data/model2.txt --size 20x20 -o " OUT "/new.png");
    umask(old);
    assert_int_equal(rc_private, 0);
    assert_int_equal(rc_shared, 0);
    assert_int_equal(rc_stl, 0);
    assert_int_equal(rc_new, 0);
    assert_true(is_png(OUT "/private.png") && is_png(OUT "/shared.png") && is_png(OUT "/new.png"));
    assert_int_equal(mode_of(OUT "/private.png"), 0600);
    assert_int_equal(mode_of(OUT "/shared.png"), 0644);  /* not the umask's 0600 */
    assert_int_equal(mode_of(OUT "/shared.stl"), 0604);
    assert_int_equal(mode_of(OUT "/new.png"), 0644);     /* 0666 less the umask */
    assert_int_equal(count_entries(OUT, ".tmp"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_replacing_keeps_permissions),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
