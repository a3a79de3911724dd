/* Checks on the outputs a command is given, made before any work, so that a
 * command that cannot write its result says so at once and leaves the disk
 * as it was: the folder must exist (fly makes its own), the name must fit,
 * the output must not be a directory, and never the input file itself. */
#define _POSIX_C_SOURCE 200809L /* pathconf */
#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifdef _WIN32
#include <direct.h>
#define make_directory(path) _mkdir(path)
#else
#include <unistd.h>
#define make_directory(path) mkdir(path, 0777)
#endif

#include "3dgen/image.h"
#include "cli.h"

static int is_separator(char c)
{
#ifdef _WIN32
    if (c == '\\') return 1;
#endif
    return c == '/';
}

/* The last part of a path (after its last separator). */
static const char *base_name(const char *path)
{
    const char *name = path;
    for (const char *p = path; *p; p++)
        if (is_separator(*p)) name = p + 1;
    return name;
}

/* Are a and b one file (a hard link, a symlink, the same name)? */
static int same_file(const char *a, const char *b)
{
    struct stat x, y;
    if (stat(a, &x) != 0 || stat(b, &y) != 0) return 0;
#ifdef _WIN32
    if (x.st_ino == 0) return strcmp(a, b) == 0;  /* the C runtime gives no file numbers there */
#endif
    return x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

/* The longest name the directory dir takes, or -1 for no known limit. */
static long name_limit(const char *dir)
{
#ifdef _WIN32
    (void)dir;
    return TG_ATOMIC_NAME_MAX;
#else
    errno = 0;
    return pathconf(dir[0] ? dir : ".", _PC_NAME_MAX);
#endif
}

int cli_check_directory(const cli_options *o, const char *dir)
{
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "3dgen %s: expected an existing directory, found no directory '%s'\n", o->command, dir);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

int cli_check_output_file(const cli_options *o, const char *path)
{
    if (strlen(path) > TG_ATOMIC_PATH_MAX) {
        fprintf(stderr, "3dgen %s: cannot write %s: path too long (at most %d bytes)\n", o->command, path, TG_ATOMIC_PATH_MAX);
        return EXIT_INPUT;
    }
    const char *name = base_name(path);
    char dir[TG_ATOMIC_TMP_SIZE];
    size_t dir_length = (size_t)(name - path);
    memcpy(dir, path, dir_length);
    dir[dir_length] = 0;
    if (dir_length > 1) dir[dir_length - 1] = 0;  /* "a/b/" -> "a/b"; "/" stays */
    if (dir[0] && cli_check_directory(o, dir) != EXIT_OK) return EXIT_INPUT;
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        fprintf(stderr, "3dgen %s: cannot write %s: is a directory\n", o->command, path);
        return EXIT_INPUT;
    }
    long limit = name_limit(dir);
    if (limit > 0 && strlen(name) > (size_t)limit) {
        fprintf(stderr, "3dgen %s: cannot write %s: file name too long (at most %ld bytes)\n", o->command, path, limit);
        return EXIT_INPUT;
    }
    if (o->file && same_file(path, o->file)) {
        fprintf(stderr, "3dgen %s: -o %s is the input file %s; refusing to overwrite it\n", o->command, path, o->file);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

int cli_check_png_output(const cli_options *o, const char *path)
{
    size_t n = strlen(path);
    if (n < 5 || strcmp(path + n - 4, ".png") != 0) {
        cli_usage_error(o, "-o: expected a file name ending in .png, found '%s'", path);
        return EXIT_USAGE;
    }
    return cli_check_output_file(o, path);
}

/* "frame-" and the widest number, ".png": the longest frame name. */
#define FRAME_NAME_MAX 20

int cli_check_frame_directory(const cli_options *o, const char *dir)
{
    if (strlen(dir) + 1 + FRAME_NAME_MAX > TG_ATOMIC_PATH_MAX) {
        fprintf(stderr, "3dgen %s: cannot write frames in %s: path too long (at most %d bytes)\n", o->command, dir,
                TG_ATOMIC_PATH_MAX - 1 - FRAME_NAME_MAX);
        return EXIT_INPUT;
    }
    struct stat st;
    if (stat(dir, &st) == 0 && !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "3dgen %s: -o %s: expected a directory, found a file\n", o->command, dir);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

/* mkdir -p: each missing folder along path, then path. 0, or -1 with errno. */
static int make_directories(const char *path)
{
    char part[TG_ATOMIC_TMP_SIZE];
    size_t n = strlen(path);
    if (n >= sizeof part) return errno = ENAMETOOLONG, -1;
    memcpy(part, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (i < n && !(is_separator(part[i]) && !is_separator(part[i - 1]))) continue;
        char kept = part[i];
        part[i] = 0;
        struct stat st;
        int made = stat(part, &st) == 0 ? (S_ISDIR(st.st_mode) ? 0 : (errno = ENOTDIR, -1)) : make_directory(part);
        if (made != 0 && errno == EEXIST && stat(part, &st) == 0 && S_ISDIR(st.st_mode)) made = 0;  /* made meanwhile */
        part[i] = kept;
        if (made != 0) return -1;
    }
    return 0;
}

int cli_make_frame_directory(const cli_options *o, const char *dir)
{
    if (make_directories(dir) != 0) {
        fprintf(stderr, "3dgen %s: cannot create directory %s: %s\n", o->command, dir, strerror(errno));
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

/* The number of a frame's file name, frame-NNNNN.png (five digits or more);
 * 0 for any other name. */
static long frame_number(const char *name)
{
    if (strncmp(name, "frame-", 6) != 0) return 0;
    const char *p = name + 6;
    long number = 0;
    size_t digits = 0;
    for (; *p >= '0' && *p <= '9'; p++, digits++) {
        if (number > 100000000L) return 0;  /* more than any run writes */
        number = number * 10 + (*p - '0');
    }
    return digits >= 5 && strcmp(p, ".png") == 0 ? number : 0;
}

static int written(const cli_frames *run, long f)
{
    return f >= run->first && f <= run->last && (f - run->first) % run->every == 0;
}

static void note_older_frames(const cli_options *o, const char *dir, const cli_frames *run, long older)
{
    fprintf(stderr, "3dgen %s: note: %s holds %ld older frame%s ", o->command, dir, older, older == 1 ? "" : "s");
    if (run->first == run->last)
        fprintf(stderr, "besides frame-%05ld", run->first);
    else if (run->every == 1)
        fprintf(stderr, "outside frame-%05ld..frame-%05ld", run->first, run->last);
    else
        fprintf(stderr, "not among frame-%05ld, frame-%05ld, ..., frame-%05ld", run->first, run->first + run->every, run->last);
    fputs(" (left as they were)\n", stderr);
}

int cli_check_frames(const cli_options *o, const char *dir, const cli_frames *run)
{
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "3dgen %s: cannot read directory %s: %s\n", o->command, dir, strerror(errno));
        return EXIT_INPUT;
    }
    long older = 0;
    int rc = EXIT_OK;
    for (struct dirent *e; rc == EXIT_OK && (e = readdir(d)) != NULL;) {
        long f = frame_number(e->d_name);
        if (!f) continue;
        if (!written(run, f)) {
            older++;
            continue;
        }
        char path[TG_ATOMIC_TMP_SIZE];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (o->file && same_file(path, o->file)) {
            fprintf(stderr, "3dgen %s: frame %s is the input file %s; refusing to overwrite it\n", o->command, path, o->file);
            rc = EXIT_INPUT;
        }
    }
    closedir(d);
    if (rc == EXIT_OK && older) note_older_frames(o, dir, run, older);
    return rc;
}
