/* Output files are written whole or not at all: into a temporary file beside
 * the target, renamed over it only when every write, the flush and the close
 * have succeeded. A failed or interrupted write leaves the old file as it was.
 * Messages name the output as the caller gave it, never the temporary name. */
#define _POSIX_C_SOURCE 200809L /* open, fdopen, fileno, fchmod */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#ifndef _WIN32
#include <fcntl.h>
#include <unistd.h>
#endif

#include "3dgen/image.h"
#include "io.h"

void tg_io_error(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

/* ".999.tmp": the longest suffix of a temporary name. */
#define SUFFIX_MAX 8

/* How much of `name` (the last part of the path) the temporary names keep:
 * all of it unless name and suffix would pass TG_ATOMIC_NAME_MAX, else the
 * most that fits without splitting a UTF-8 character. */
static size_t kept_length(const char *name)
{
    size_t len = strlen(name), keep = TG_ATOMIC_NAME_MAX - SUFFIX_MAX;
    if (len <= keep) return len;
    while (keep > 0 && ((unsigned char)name[keep] & 0xC0) == 0x80) keep--;
    return keep;
}

static void temporary_name(tg_atomic_file *a, int attempt)
{
    const char *slash = strrchr(a->path, '/');
#ifdef _WIN32
    const char *back = strrchr(a->path, '\\');
    if (back && (!slash || back > slash)) slash = back;
#endif
    const char *name = slash ? slash + 1 : a->path;
    int keep = (int)((size_t)(name - a->path) + kept_length(name));
    snprintf(a->tmp, sizeof a->tmp, "%.*s.%d.tmp", keep, a->path, attempt);
}

/* The ticket the hook gave for the temporary file, returned now that it is gone. */
static void forget_temporary(tg_atomic_file *a)
{
    if (a->hook && a->ticket >= 0) a->hook->gone(a->hook->self, a->ticket);
    a->ticket = -1;
}

/* Makes the file a->tmp, failing if the name exists (so two writers never
 * share one): 0, or the errno. POSIX open with O_EXCL rather than C11 fopen
 * "wbx", so that between the hook's creating and created the making is one
 * system call, which takes no lock that the thread of a signal handler could
 * hold (the hook's handler waits for makings under way to end). */
static int make_exclusive(tg_atomic_file *a, int *fd)
{
    errno = 0;
#ifdef _WIN32
    *fd = -1;
    a->f = fopen(a->tmp, "wbx");
    return a->f ? 0 : errno ? errno : EIO;
#else
    *fd = open(a->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    return *fd >= 0 ? 0 : errno ? errno : EIO;
#endif
}

/* Creates a->tmp and opens it as a->f, telling the hook first. 0, EEXIST
 * (try another name), or another errno; EINTR when the hook refuses. */
static int create_temporary(tg_atomic_file *a)
{
    const tg_temp_hook *hook = a->hook;
    a->ticket = -1;
    if (hook && (a->ticket = hook->creating(hook->self, a->tmp)) < 0) return EINTR;
    int fd;
    int failure = make_exclusive(a, &fd);
    if (hook) hook->created(hook->self, a->ticket, !failure);
    if (failure) {
        a->ticket = -1;
        return failure;
    }
#ifndef _WIN32
    a->f = fdopen(fd, "wb");
    if (!a->f) {
        failure = errno ? errno : ENOMEM;
        close(fd);
        remove(a->tmp);
        forget_temporary(a);
        return failure == EEXIST ? EIO : failure;
    }
#endif
    return 0;
}

int tg_atomic_open(tg_atomic_file *a, const char *path, const tg_temp_hook *hook, char *err, size_t n)
{
    a->f = NULL;
    a->path = path;
    a->hook = hook;
    a->ticket = -1;
    a->tmp[0] = 0;
    if (strlen(path) > TG_ATOMIC_PATH_MAX) {
        tg_io_error(err, n, "cannot write %s: path too long (at most %d bytes)", path, TG_ATOMIC_PATH_MAX);
        return -1;
    }
    struct stat old;
    int replacing = stat(path, &old) == 0;
    if (replacing && S_ISDIR(old.st_mode)) {
        tg_io_error(err, n, "cannot write %s: is a directory", path);
        return -1;
    }
    int failure = EEXIST;
    for (int attempt = 0; attempt < 1000 && failure == EEXIST; attempt++) {
        temporary_name(a, attempt);
        failure = create_temporary(a);
    }
    if (failure) {
        tg_io_error(err, n, "cannot write %s: %s", path, failure == EINTR ? "interrupted" : strerror(failure));
        return -1;
    }
#ifndef _WIN32
    /* The replacement keeps the permission bits of the file it replaces (a
     * private 0600 file stays private, from the first byte written); a new
     * file has fopen's 0666 less the umask. A file system without modes may
     * refuse, and then has none to keep. */
    if (replacing && S_ISREG(old.st_mode)) (void)fchmod(fileno(a->f), old.st_mode & 0777);
#endif
    return 0;
}

void tg_atomic_abort(tg_atomic_file *a)
{
    if (a->f) fclose(a->f);
    a->f = NULL;
    remove(a->tmp);
    forget_temporary(a);
}

int tg_atomic_commit(tg_atomic_file *a, char *err, size_t n)
{
    int failed = ferror(a->f) != 0;
    failed |= fflush(a->f) != 0;
    int saved = errno;
    failed |= fclose(a->f) != 0;
    a->f = NULL;
    if (failed) {
        tg_io_error(err, n, "cannot write %s: %s", a->path, strerror(saved ? saved : errno));
        tg_atomic_abort(a);
        return -1;
    }
#ifdef _WIN32
    remove(a->path); /* Windows rename() does not replace an existing file */
#endif
    if (rename(a->tmp, a->path) != 0) {
        int e = errno;
        tg_io_error(err, n, "cannot write %s: %s", a->path, e == EISDIR ? "is a directory" : strerror(e));
        tg_atomic_abort(a);
        return -1;
    }
    forget_temporary(a);
    return 0;
}

int tg_write_file_atomic(const char *path, const void *data, size_t size, char *err, size_t n)
{
    tg_atomic_file a;
    if (tg_atomic_open(&a, path, NULL, err, n) != 0) return -1;
    if (fwrite(data, 1, size, a.f) != size) {
        tg_io_error(err, n, "cannot write %s: %s", path, strerror(errno));
        tg_atomic_abort(&a);
        return -1;
    }
    return tg_atomic_commit(&a, err, n);
}
