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

static int is_gap(unsigned char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* A word of an SWC sample line: all digits but for a leading minus sign
 * (whole), or only the characters of a decimal number. */
static int is_word(const unsigned char *s, size_t n, int whole)
{
    for (size_t i = 0; i < n; i++)
        if (!((s[i] >= '0' && s[i] <= '9') || (s[i] == '-' && i == 0) || (!whole && strchr("+-.eE", s[i]))))
            return 0;
    return n > 0;
}

/* The first line that is not blank or a '#' comment is an SWC root sample:
 * seven values, "n type x y z radius -1" with n and type whole numbers.
 * The first sample of NeuroMorpho's and the Allen Institute's files is
 * their root; no text centreline has a blue of -1. */
static int starts_swc(const unsigned char *s, size_t n)
{
    size_t p = 0;
    for (;;) {
        while (p < n && (is_gap(s[p]) || s[p] == '\n')) p++;
        if (p >= n) return 0;
        if (s[p] != '#') break;
        while (p < n && s[p] != '\n') p++;
    }
    size_t words = 0, at[8], len[8];
    while (p < n && s[p] != '\n' && s[p] != '#' && words < 8) {
        at[words] = p;
        while (p < n && !is_gap(s[p]) && s[p] != '\n' && s[p] != '#') p++;
        len[words] = p - at[words];
        words++;
        while (p < n && is_gap(s[p])) p++;
    }
    if (words != 7 || (p < n && s[p] != '\n' && s[p] != '#')) return 0;
    for (size_t w = 0; w < 7; w++)
        if (!is_word(s + at[w], len[w], w < 2 || w == 6)) return 0;
    return len[6] == 2 && memcmp(s + at[6], "-1", 2) == 0;
}

/* The content decides (a .txt holding VTK is read as VTK); the name only
 * when the first bytes say nothing (an empty, cut or damaged file, or an
 * SWC file whose first sample is not a root). */
tg_format tg_format_detect(const char *name, const unsigned char *head, size_t size)
{
    static const char LEGACY[] = "# vtk DataFile Version";
    size_t i = 0;
    if (size >= 3 && head[0] == 0xEF && head[1] == 0xBB && head[2] == 0xBF) i = 3;  /* a UTF-8 byte order mark */
    if (size - i >= sizeof LEGACY - 1 && memcmp(head + i, LEGACY, sizeof LEGACY - 1) == 0) return TG_FORMAT_VTK_LEGACY;
    while (i < size && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')) i++;
    if (size - i > 0 && head[i] == '<') return xml_format(name, head, size, i);
    if (size - i > 0 && head[i] == '{') return TG_FORMAT_SLICER_MARKUPS;  /* the one JSON format read */
    if (starts_swc(head + i, size - i)) return TG_FORMAT_SWC;
    if (name && ends_with(name, ".vtk")) return TG_FORMAT_VTK_LEGACY;
    if (name && ends_with(name, ".vtp")) return TG_FORMAT_VTK_XML;
    if (name && (ends_with(name, ".pth") || ends_with(name, ".ctgr"))) return TG_FORMAT_SV_PATH;
    if (name && ends_with(name, ".json")) return TG_FORMAT_SLICER_MARKUPS;
    if (name && ends_with(name, ".swc")) return TG_FORMAT_SWC;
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
