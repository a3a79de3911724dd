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

/* XML: the first element's name, past the declaration and comments, tells
 * VTK (<VTKFile>) from SimVascular (<format>, then <path> or
 * <contourgroup>); the name decides when the head ends before it. */
static tg_format xml_format(const char *name, const unsigned char *head, size_t size, size_t i)
{
    while (i + 1 < size && head[i] == '<' && (head[i + 1] == '?' || head[i + 1] == '!')) {
        const char *close = head[i + 1] == '?' ? "?>" : "-->";
        size_t k = i + 2;
        while (k + strlen(close) <= size && memcmp(head + k, close, strlen(close)) != 0) k++;
        if (k + strlen(close) > size) break;
        i = k + strlen(close);
        while (i < size && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')) i++;
    }
    static const char *const ELEMENT[] = {"VTKFile", "format", "path", "contourgroup"};
    for (int e = 0; e < 4; e++) {
        size_t n = strlen(ELEMENT[e]);
        if (i + n + 2 <= size && head[i] == '<' && memcmp(head + i + 1, ELEMENT[e], n) == 0 && head[i + n + 1] &&
            strchr(" \t\r\n/>", head[i + n + 1]))
            return e ? TG_FORMAT_SV_PATH : TG_FORMAT_VTK_XML;
    }
    if (name && (ends_with(name, ".pth") || ends_with(name, ".ctgr"))) return TG_FORMAT_SV_PATH;
    return TG_FORMAT_VTK_XML;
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
    if (size - i > 0 && head[i] == '<') return xml_format(name, head, size, i);
    if (size - i > 0 && head[i] == '{') return TG_FORMAT_SLICER_MARKUPS;  /* the one JSON format read */
    if (name && ends_with(name, ".vtk")) return TG_FORMAT_VTK_LEGACY;
    if (name && ends_with(name, ".vtp")) return TG_FORMAT_VTK_XML;
    if (name && (ends_with(name, ".pth") || ends_with(name, ".ctgr"))) return TG_FORMAT_SV_PATH;
    if (name && ends_with(name, ".json")) return TG_FORMAT_SLICER_MARKUPS;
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
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n < cap) continue;
        if (cap >= TG_MAX_FILE) {
            free(buf);
            fclose(f);
            return format_fail(err, "%s:1:1: expected a file of at most %u MiB, found a larger one", path, TG_MAX_FILE >> 20);
        }
        unsigned char *bigger = realloc(buf, cap * 2);
        if (!bigger) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = bigger;
        cap *= 2;
    }
    int bad = ferror(f);
    int e = errno;
    fclose(f);
    if (!buf || bad) {
        format_fail(err, "%s: cannot read: %s", path, buf ? strerror(e) : "out of memory");
        free(buf);
        return -1;
    }
    *data = buf;
    *size = n;
    return 0;
}
