#define _POSIX_C_SOURCE 200809L /* fork, kill, symlink, link, nanosleep, umask */
/* What the commands do to their outputs, end to end: fly makes its folder
 * and notes the older frames it leaves; no command overwrites its input
 * under any name; SIGTERM and SIGINT leave no temporary file; a replaced
 * output keeps its permission bits; a name that does not fit or names a
 * directory is reported as the user gave it. Each test checks the exact
 * message, the exit status and what is left on disk. */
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

static char *stderr_text(void)
{
    char *text = tg_read_text(OUT "/stderr.txt", NULL);
    assert_non_null(text);
    return text;
}

/* The run exits with `status` and its stderr is exactly `message` and a
 * newline (nothing for ""). */
static void expect(const char *args, int status, const char *message)
{
    int got = run(args);
    char *text = stderr_text();
    size_t n = strlen(message);
    int same = strncmp(text, message, n) == 0 && strcmp(text + n, n ? "\n" : "") == 0;
    if (got != status || !same)
        fail_msg("3dgen %s\n  exit %d, expected %d\n  stderr   '%s'\n  expected '%s'", args, got, status, text, message);
    free(text);
}

/* The first line of stderr is `line`. */
static void expect_first_line(const char *line)
{
    char *text = stderr_text();
    char *nl = strchr(text, '\n');
    if (nl) *nl = 0;
    if (strcmp(text, line) != 0) fail_msg("stderr   '%s'\nexpected '%s'", text, line);
    free(text);
}


static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

static void assert_file_is(const char *path, const char *text)
{
    char *now = tg_read_text(path, NULL);
    if (!now) fail_msg("%s is gone", path);
    if (strcmp(now, text) != 0) fail_msg("%s was changed", path);
    free(now);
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

static void test_fly_makes_its_directory(void **state)
{
    (void)state;
    /* Missing folders are made, parents too, as mkdir -p. */
    assert_false(exists(OUT "/made"));
    assert_int_equal(run("fly data/model3.txt -o " OUT "/made/a/b --per-row 1 --size 32x24"), 0);
    assert_int_equal(tg_count_entries(OUT "/made/a/b", ".png"), 13);
    char *text = stderr_text();
    assert_null(strstr(text, "note:"));
    free(text);
    /* A file where the folder should be is refused, and left alone. */
    tg_write_text(OUT "/afile", "not a folder\n");
    expect("fly data/model3.txt -o " OUT "/afile --per-row 1 --size 32x24", 1,
           "3dgen fly: -o " OUT "/afile: expected a directory, found a file");
    expect("fly data/model3.txt -o " OUT "/afile/sub --per-row 1 --size 32x24", 1,
           "3dgen fly: cannot create directory " OUT "/afile/sub: Not a directory");
    assert_file_is(OUT "/afile", "not a folder\n");
    /* A bad model makes no folder. */
    expect("fly no-such-model.txt -o " OUT "/never", 1, "no-such-model.txt: cannot open: No such file or directory");
    assert_false(exists(OUT "/never"));
}

static void test_fly_notes_older_frames(void **state)
{
    (void)state;
    assert_int_equal(system("rm -rf " OUT "/old && mkdir -p " OUT "/old"), 0);
    assert_int_equal(run("fly data/model3.txt -o " OUT "/old --per-row 1 --size 32x24"), 0);
    tg_write_text(OUT "/old/frame-00013.png", "an older frame\n");
    tg_write_text(OUT "/old/frame-00001.png.0.tmp", "not a frame\n");
    tg_write_text(OUT "/old/frame-1.png", "not a frame either\n");
    assert_int_equal(run("fly data/model3.txt -o " OUT "/old --per-row 1 --size 32x24 --frames 3:5"), 0);
    expect_first_line("3dgen fly: note: " OUT "/old holds 10 older frames outside frame-00003..frame-00005 (left as they were)");
    assert_file_is(OUT "/old/frame-00013.png", "an older frame\n");
    /* With --every, the frames skipped inside the range are older too. */
    assert_int_equal(run("fly data/model3.txt -o " OUT "/old --per-row 1 --size 32x24 --frames 3:8 --every 2"), 0);
    expect_first_line("3dgen fly: note: " OUT "/old holds 10 older frames not among frame-00003, frame-00005, ..., frame-00007 (left as they were)");
    assert_int_equal(run("fly data/model3.txt -o " OUT "/old --per-row 1 --size 32x24 --frames 13:13"), 0);
    expect_first_line("3dgen fly: note: " OUT "/old holds 12 older frames besides frame-00013 (left as they were)");
    assert_true(is_png(OUT "/old/frame-00013.png"));
    assert_int_equal(system("rm -rf " OUT "/one && mkdir -p " OUT "/one"), 0);
    tg_write_text(OUT "/one/frame-00099.png", "an older frame\n");
    assert_int_equal(run("fly data/model3.txt -o " OUT "/one --per-row 1 --size 32x24"), 0);
    expect_first_line("3dgen fly: note: " OUT "/one holds 1 older frame outside frame-00001..frame-00013 (left as they were)");
}

static void test_never_overwrites_input(void **state)
{
    (void)state;
    char *model = tg_read_text("data/model3.txt", NULL);
    assert_non_null(model);
    assert_int_equal(system("rm -rf " OUT "/in && mkdir -p " OUT "/in/frames"), 0);
    tg_write_text(OUT "/in/model.txt", model);
    tg_write_text(OUT "/in/model.png", model);
    tg_write_text(OUT "/in/model.obj", model);
    assert_int_equal(symlink("model.txt", OUT "/in/link.png"), 0);
    assert_int_equal(link(OUT "/in/model.txt", OUT "/in/hard.png"), 0);
    assert_int_equal(link(OUT "/in/model.txt", OUT "/in/frames/frame-00002.png"), 0);
    expect("render " OUT "/in/model.png -o " OUT "/in/model.png", 1,
           "3dgen render: -o " OUT "/in/model.png is the input file " OUT "/in/model.png; refusing to overwrite it");
    expect("render " OUT "/in/model.txt -o " OUT "/in/link.png", 1,
           "3dgen render: -o " OUT "/in/link.png is the input file " OUT "/in/model.txt; refusing to overwrite it");
    expect("render " OUT "/in/model.txt -o " OUT "/in/hard.png", 1,
           "3dgen render: -o " OUT "/in/hard.png is the input file " OUT "/in/model.txt; refusing to overwrite it");
    expect("render " OUT "/in/link.png -o " OUT "/in/./model.txt.png", 0, "");  /* another file is fine */
    expect("export " OUT "/in/model.obj -o " OUT "/in/model.obj", 1,
           "3dgen export: -o " OUT "/in/model.obj is the input file " OUT "/in/model.obj; refusing to overwrite it");
    expect("fly " OUT "/in/model.txt -o " OUT "/in/frames --per-row 1 --size 32x24", 1,
           "3dgen fly: frame " OUT "/in/frames/frame-00002.png is the input file " OUT "/in/model.txt; refusing to overwrite it");
    /* Nothing changed: the inputs, the link, and no frame or temporary file. */
    assert_file_is(OUT "/in/model.txt", model);
    assert_file_is(OUT "/in/model.png", model);
    assert_file_is(OUT "/in/model.obj", model);
    struct stat st;
    assert_int_equal(lstat(OUT "/in/link.png", &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    assert_int_equal(stat(OUT "/in/model.txt", &st), 0);
    assert_int_equal(st.st_nlink, 3);
    assert_int_equal(tg_count_entries(OUT "/in/frames", ".png"), 1);
    assert_int_equal(tg_count_entries(OUT "/in", ".tmp") + tg_count_entries(OUT "/in/frames", ".tmp"), 0);
    /* Frames the run does not write may be the input. */
    assert_int_equal(run("fly " OUT "/in/model.txt -o " OUT "/in/frames --per-row 1 --size 32x24 --frames 3:4"), 0);
    expect_first_line("3dgen fly: note: " OUT "/in/frames holds 1 older frame outside frame-00003..frame-00004 (left as they were)");
    assert_file_is(OUT "/in/model.txt", model);
    assert_int_equal(tg_count_entries(OUT "/in/frames", ".png"), 3);
    free(model);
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
        seen = tg_count_entries(dir, ".tmp") > 0;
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
    assert_int_equal(tg_count_entries(dir, ".tmp"), 0);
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
    tg_write_text(OUT "/private.png", "an older image\n");
    assert_int_equal(chmod(OUT "/private.png", 0600), 0);
    tg_write_text(OUT "/shared.png", "an older image\n");
    assert_int_equal(chmod(OUT "/shared.png", 0644), 0);
    tg_write_text(OUT "/shared.stl", "an older mesh\n");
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
    assert_int_equal(tg_count_entries(OUT, ".tmp"), 0);
}

static void test_output_name_messages(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT "/dir.png " OUT "/dir.obj"), 0);
    expect("render data/model2.txt -o " OUT "/dir.png", 1, "3dgen render: cannot write " OUT "/dir.png: is a directory");
    expect("export data/model2.txt -o " OUT "/dir.obj", 1, "3dgen export: cannot write " OUT "/dir.obj: is a directory");
    /* The library's own message, for writers that check nothing first. */
    char err[600];
    uint8_t pixel[4] = {1, 2, 3, 255};
    assert_int_equal(tg_png_write(OUT "/dir.png", pixel, 1, 1, 1, err, sizeof err), -1);
    assert_string_equal(err, "cannot write " OUT "/dir.png: is a directory");

    /* A file name longer than the file system takes (255 bytes here). */
    char name[300], args[16384], message[16384];
    memset(name, 'n', sizeof name);
    strcpy(name + 300 - 5, ".png");
    snprintf(args, sizeof args, "render data/model2.txt -o " OUT "/%s", name);
    snprintf(message, sizeof message, "3dgen render: cannot write " OUT "/%s: file name too long (at most 255 bytes)", name);
    expect(args, 1, message);
    /* One that just fits: its temporary name is shortened to fit too. */
    strcpy(name + 255 - 4, ".png");
    snprintf(args, sizeof args, "render data/model2.txt --size 20x20 -o " OUT "/%s", name);
    expect(args, 0, "");
    snprintf(args, sizeof args, OUT "/%s", name);
    assert_true(is_png(args));
    assert_int_equal(tg_count_entries(OUT, ".tmp"), 0);

    /* A path longer than the temporary name's room. */
    char path[TG_ATOMIC_PATH_MAX + 32];
    int n = snprintf(path, sizeof path, OUT "/");
    for (; n < TG_ATOMIC_PATH_MAX - 3; n++) path[n] = n % 100 ? 'p' : '/';
    strcpy(path + n, ".png");
    snprintf(args, sizeof args, "render data/model2.txt -o %s", path);
    snprintf(message, sizeof message, "3dgen render: cannot write %s: path too long (at most 4080 bytes)", path);
    expect(args, 1, message);
    char whole[16384];
    assert_int_equal(tg_png_write(path, pixel, 1, 1, 1, whole, sizeof whole), -1);
    assert_string_equal(whole, message + strlen("3dgen render: "));
    path[n] = 0;
    snprintf(args, sizeof args, "fly data/model2.txt -o %s", path);
    snprintf(message, sizeof message, "3dgen fly: cannot write frames in %s: path too long (at most 4059 bytes)", path);
    expect(args, 1, message);
    assert_false(exists(OUT "/pppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppp"));
}

/* docs/batch.md: a long flythrough split with --frames across processes
 * (or machines) into one folder gives, frame by frame, the same decoded
 * pixels as one run (PNG bytes depend on the zlib version; pixels do not). */
static void test_frame_ranges_in_three_processes_match_one_run(void **state)
{
    (void)state;
    const char *fly = "fly data/model3.txt --per-row 2 --size 64x64 --threads 1";
    char cmd[4096], a[256], b[256], err[600];
    assert_int_equal(system("rm -rf " OUT "/batch-one " OUT "/batch-three"), 0);
    snprintf(cmd, sizeof cmd, "%s %s -o " OUT "/batch-one 2>/dev/null", tg_test_bin(), fly);
    assert_int_equal(system(cmd), 0);
    int frames = tg_count_entries(OUT "/batch-one", ".png");
    assert_int_equal(frames, 25);
    snprintf(cmd, sizeof cmd,
             "sh -c '%s %s -o " OUT "/batch-three/x --frames 1:9 2>/dev/null & "
             "%s %s -o " OUT "/batch-three/x --frames 10:18 2>/dev/null & "
             "%s %s -o " OUT "/batch-three/x --frames 19:25 2>/dev/null & wait'",
             tg_test_bin(), fly, tg_test_bin(), fly, tg_test_bin(), fly);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(tg_count_entries(OUT "/batch-three/x", ".png"), frames);
    assert_int_equal(tg_count_entries(OUT "/batch-three/x", ".tmp"), 0);
    for (int f = 1; f <= frames; f++) {
        snprintf(a, sizeof a, OUT "/batch-one/frame-%05d.png", f);
        snprintf(b, sizeof b, OUT "/batch-three/x/frame-%05d.png", f);
        tg_image one, three;
        assert_int_equal(tg_png_read(a, &one, err, sizeof err), 0);
        assert_int_equal(tg_png_read(b, &three, err, sizeof err), 0);
        assert_int_equal(one.width, three.width);
        assert_int_equal(one.height, three.height);
        if (memcmp(one.rgba, three.rgba, (size_t)one.width * (size_t)one.height * 4) != 0) fail_msg("frame %d differs", f);
        tg_image_free(&one);
        tg_image_free(&three);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fly_makes_its_directory),
        cmocka_unit_test(test_fly_notes_older_frames),
        cmocka_unit_test(test_never_overwrites_input),
        cmocka_unit_test(test_signals_leave_no_temporary_file),
        cmocka_unit_test(test_replacing_keeps_permissions),
        cmocka_unit_test(test_output_name_messages),
        cmocka_unit_test(test_frame_ranges_in_three_processes_match_one_run),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
