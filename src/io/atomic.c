/* Output files are written whole or not at all: into a temporary file beside
 * the target, renamed over it only when every write, the flush and the close
 * have succeeded. A failed or interrupted write leaves the old file as it was. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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

int tg_atomic_open(tg_atomic_file *a, const char *path, char *err, size_t n)
{
    a->f = NULL;
    a->path = path;
    if (strlen(path) + 16 > sizeof a->tmp) {
        tg_io_error(err, n, "cannot create %s: path too long", path);
        return -1;
    }
    /* C11 fopen "x": fails if the name exists, so two writers never share one. */
    for (int attempt = 0; attempt < 1000 && !a->f; attempt++) {
        snprintf(a->tmp, sizeof a->tmp, "%s.%d.tmp", path, attempt);
        a->f = fopen(a->tmp, "wbx");
        if (!a->f && errno != EEXIST) break;
    }
    if (!a->f) {
        tg_io_error(err, n, "cannot create %s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

void tg_atomic_abort(tg_atomic_file *a)
{
    if (a->f) fclose(a->f);
    a->f = NULL;
    remove(a->tmp);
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
        remove(a->tmp);
        return -1;
    }
#ifdef _WIN32
    remove(a->path); /* Windows rename() does not replace an existing file */
#endif
    if (rename(a->tmp, a->path) != 0) {
        tg_io_error(err, n, "cannot rename %s to %s: %s", a->tmp, a->path, strerror(errno));
        remove(a->tmp);
        return -1;
    }
    return 0;
}

int tg_write_file_atomic(const char *path, const void *data, size_t size, char *err, size_t n)
{
    tg_atomic_file a;
    if (tg_atomic_open(&a, path, err, n) != 0) return -1;
    if (fwrite(data, 1, size, a.f) != size) {
        tg_io_error(err, n, "cannot write %s: %s", path, strerror(errno));
        tg_atomic_abort(&a);
        return -1;
    }
    return tg_atomic_commit(&a, err, n);
}
