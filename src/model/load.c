/* Centreline files read whole, then parsed (parse.c): a binary file is
 * named as such after its first block, and a file over the size limit
 * before it is read. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"
#include "parse.h"

/* The first block of a file, where a text format shows itself: a NUL byte,
 * or more than an eighth of control bytes other than white space, is
 * binary data, said before the rest is read (/dev/zero is endless). */
#define TEXT_PROBE 4096
static int looks_binary(const char *name, const char *s, size_t n, tg_error *err)
{
    size_t controls = 0, first = n;
    if (n >= 2 && ((unsigned char)s[0] == 0xFF || (unsigned char)s[0] == 0xFE) && ((unsigned char)s[1] ^ (unsigned char)s[0]) == 0x01)
        return 0;  /* UTF-16's byte order mark: the parser names it */
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)s[i];
        int control = (ch < 32 && !tg_is_space((char)ch) && ch != '\n') || ch == 127;
        if (ch == 0) { first = i; controls = n; break; }
        if (control && first == n) first = i;
        controls += (size_t)control;
    }
    if (controls == 0 || controls * 8 <= n) return 0;
    int line = 1, column = 1;
    for (size_t i = 0; i < first; i++) {
        if (s[i] == '\n') line++, column = 1;
        else column++;
    }
    snprintf(err->message, sizeof err->message, "%s:%d:%d: expected a text centreline file, found binary data (byte 0x%02x)",
             name, line, column, (unsigned char)s[first]);
    return 1;
}

/* Opens path, with its size where that can be told (else 0): NULL with err
 * filled when it cannot be opened or read, or is over the limit, which is
 * said at once (a 1 GB file of zeros is not read first). */
static FILE *open_sized(const char *path, const char *shown, long *end, tg_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err->message, sizeof err->message, "%s: cannot open: %s", shown, strerror(errno));
        return NULL;
    }
    /* A directory or unreadable device fails its first read. */
    if (getc(f) == EOF && ferror(f)) {
        snprintf(err->message, sizeof err->message, "%s: cannot read: %s", shown, strerror(errno));
        goto fail;
    }
    *end = 0;
    if (fseek(f, 0, SEEK_END) == 0) {
        *end = ftell(f);
        if (*end > (long)TG_MAX_FILE) {
            snprintf(err->message, sizeof err->message, "%s:1:1: expected a file of at most %u MiB, found one of %ld MiB", shown,
                     TG_MAX_FILE >> 20, *end >> 20);
            goto fail;
        }
    }
    rewind(f);
    return f;
fail:
    fclose(f);
    return NULL;
}

/* Doubles a full buffer, up to one byte over the file limit (where the
 * size could not be told, the read finds the end that way). */
static int grow_buffer(char **buf, size_t *cap, const char *shown, tg_error *err)
{
    if (*cap > TG_MAX_FILE) {
        snprintf(err->message, sizeof err->message, "%s:1:1: expected a file of at most %u MiB, found a larger one", shown,
                 TG_MAX_FILE >> 20);
        return -1;
    }
    size_t bigger_cap = *cap * 2 > (size_t)TG_MAX_FILE + 1 ? (size_t)TG_MAX_FILE + 1 : *cap * 2;
    char *bigger = realloc(*buf, bigger_cap);
    if (!bigger) {
        snprintf(err->message, sizeof err->message, "%s: cannot read: out of memory", shown);
        return -1;
    }
    *buf = bigger;
    *cap = bigger_cap;
    return 0;
}

/* Reads a whole file of at most TG_MAX_FILE bytes into *text: where its size
 * can be told, into one block of that size; else in doubling blocks. */
static int read_file(const char *path, char **text, size_t *size, tg_error *err)
{
    char shown[400];  /* the name in messages, escaped as the parser's are */
    tg_escape_text(path, strlen(path), sizeof shown, shown, sizeof shown);
    long end;
    FILE *f = open_sized(path, shown, &end, err);
    if (!f) return -1;
    /* + 1: the end of the file shows as a short read */
    size_t cap = end > 0 ? (size_t)end + 1 : (size_t)1 << 16, n = 0, got;
    char *buf = malloc(cap);
    int probed = 0, rc = -1;
    while (buf && (got = fread(buf + n, 1, (probed || cap < TEXT_PROBE ? cap : TEXT_PROBE) - n, f)) > 0) {
        n += got;
        if (!probed && (n == TEXT_PROBE || n == cap)) {
            probed = 1;
            if (looks_binary(shown, buf, n, err)) goto done;
        }
        if (n == cap && grow_buffer(&buf, &cap, shown, err) != 0) goto done;
    }
    if (!buf || ferror(f)) {
        snprintf(err->message, sizeof err->message, "%s: cannot read: %s", shown, buf ? strerror(errno) : "out of memory");
        goto done;
    }
    if (!probed && looks_binary(shown, buf, n, err)) goto done;
    *text = buf;
    *size = n;
    buf = NULL;
    rc = 0;
done:
    free(buf);
    fclose(f);
    return rc;
}

int tg_centreline_load_with(const char *path, const tg_parse_options *opt, tg_centreline *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    char *text;
    size_t size;
    if (read_file(path, &text, &size, err) != 0) return -1;
    int rc = tg_centreline_parse_with(text, size, path, opt, out, err);
    free(text);
    return rc;
}

int tg_centreline_load_checked(const char *path, tg_rows_check check, void *self, tg_centreline *out, tg_error *err)
{
    tg_parse_options opt = {.check = check, .check_self = self};
    return tg_centreline_load_with(path, &opt, out, err);
}

int tg_centreline_load(const char *path, tg_centreline *out, tg_error *err)
{
    return tg_centreline_load_with(path, NULL, out, err);
}
