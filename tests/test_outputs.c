#define _POSIX_C_SOURCE 200809L /* fork, kill, nanosleep, umask */
/* What the commands do to their outputs, end to end: SIGTERM and SIGINT
 * leave no temporary file; a replaced output keeps its permission bits.
 * Each test checks the exit status and what is left on disk. */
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

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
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

static void sleep_ms(long ms)
{
    struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
    nanosleep(&t, NULL);
}

/* Starts `3dgen fly` on the digestive model at a size whose frames take a
 * while to write, waits until a temporary file exists, sends sig, and checks
 * that the process died of it and left no temporary file. */
static void check_interrupted_fly(int sig, const char *dir)
{
    char clear[256];
    snprintf(clear, sizeof clear, "rm -rf %s && mkdir -p %s", dir, dir);
    assert_int_equal(system(clear), 0);
    pid_t child = fork();
    assert_true(child >= 0);
    if (child == 0) {
        /* The signals as a terminal would deliver them, whatever this test inherited. */
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, NULL);
        int fd = open(OUT "/stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fd >= 0) dup2(fd, 2);
        execl(bin(), bin(), "fly", "data/digestive.txt", "-o", dir, "--size", "3000x3000", "--threads", "2", (char *)NULL);
        _exit(127);
    }
    int seen = 0;
    for (int i = 0; i < 30000 && !seen; i++) {  /* up to 30 s on a slow machine */
        seen = count_entries(dir, ".tmp") > 0;
        if (!seen) sleep_ms(1);
    }
    int status;
    if (!seen) {
        kill(child, SIGKILL);
        waitpid(child, &status, 0);
        fail_msg("no temporary file appeared in %s", dir);
    }
    assert_int_equal(kill(child, sig), 0);
    assert_int_equal(waitpid(child, &status, 0), child);
    if (!WIFSIGNALED(status) || WTERMSIG(status) != sig)
        fail_msg("3dgen fly: expected death by signal %d, found status %d", sig, status);
    assert_int_equal(count_entries(dir, ".tmp"), 0);
    /* What was written is whole. */
    char frame[512];
    for (int f = 1; f <= 3; f++) {
        snprintf(frame, sizeof frame, "%s/frame-%05d.png", dir, f);
        if (!exists(frame)) continue;
        tg_image img;
        char err[600];
        assert_int_equal(tg_png_read(frame, &img, err, sizeof err), 0);
        tg_image_free(&img);
    }
}

static void test_signals_leave_no_temporary_file(void **state)
{
    (void)state;
    check_interrupted_fly(SIGTERM, OUT "/term");
    check_interrupted_fly(SIGINT, OUT "/int");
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
        cmocka_unit_test(test_signals_leave_no_temporary_file),
        cmocka_unit_test(test_replacing_keeps_permissions),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
