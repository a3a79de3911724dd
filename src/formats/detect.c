/* Which reader a file calls for, and reading it whole. */
#include "common.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

/* The content decides (a .txt holding VTK is read as VTK); the name only
 * when the first bytes say nothing (an empty, cut or damaged file). */
tg_format tg_format_detect(const char *name, const unsigned char *head, size_t size)
{
    static const char LEGACY[] = "# vtk DataFile Version";
    size_t i = 0;
    if (size >= 3 && head[0] == 0xEF && head[1] == 0xBB && head[2] == 0xBF) i = 3;  /* a UTF-8 byte order mark */
    if (size - i >= sizeof LEGACY - 1 && memcmp(head + i, LEGACY, sizeof LEGACY - 1) == 0) return TG_FORMAT_VTK_LEGACY;
    while (i < size && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')) i++;
    if (size - i >= 5 && (memcmp(head + i, "<?xml", 5) == 0 || (size - i >= 8 && memcmp(head + i, "<VTKFile", 8) == 0)))
        return TG_FORMAT_VTK_XML;
    if (size - i > 0 && head[i] == '<') return TG_FORMAT_VTK_XML;
    if (name && ends_with(name, ".vtk")) return TG_FORMAT_VTK_LEGACY;
    if (name && ends_with(name, ".vtp")) return TG_FORMAT_VTK_XML;
    return TG_FORMAT_TEXT;
}

int tg_read_whole_file(const char *path, unsigned char **data, size_t *size, tg_error *err)
{
    *data = NULL;
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (!f) return format_fail(err, "%s: cannot open: %s", path, strerror(errno));
    size_t cap = 1 << 16, n = 0, got;
    unsigned char *buf = malloc(cap);
    int rc = 0;
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n < cap) continue;
        if (cap >= TG_MAX_FILE) {
            rc = format_fail(err, "%s:1:1: expected a file of at most %u MiB, found a larger one", path, TG_MAX_FILE >> 20);
            break;
        }
        unsigned char *bigger = realloc(buf, cap * 2);
        if (!bigger) free(buf);
        buf = bigger;
        cap *= 2;
    }
    int bad = ferror(f);
    int e = errno;
    fclose(f);
    if (rc == 0 && (!buf || bad)) rc = format_fail(err, "%s: cannot read: %s", path, buf ? strerror(e) : "out of memory");
    if (rc != 0) free(buf);
    else *data = buf, *size = n;
    return rc;
}
