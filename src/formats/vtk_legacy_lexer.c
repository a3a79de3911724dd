/* The words of a VTK legacy file: keywords, counts, data types and the
 * values of arrays (ASCII numbers, or BINARY big-endian bytes after the
 * keyword line). */
#include "vtk_legacy.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int legacy_fail_at(lexer *lx, size_t pos, const char *fmt, ...)
{
    char what[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (lx->binary && pos >= lx->header_end) return format_fail(lx->err, "%s:byte %zu: %s", lx->name, pos, what);
    size_t line, column;
    text_position(lx->d, lx->n, pos, &line, &column);
    return format_fail(lx->err, "%s:%zu:%zu: %s", lx->name, line, column, what);
}

static int is_blank(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/* The next word; n == 0 at the end of the file. */
token legacy_next_word(lexer *lx)
{
    while (lx->pos < lx->n && is_blank(lx->d[lx->pos])) lx->pos++;
    token t = {lx->d + lx->pos, 0, lx->pos};
    while (lx->pos < lx->n && !is_blank(lx->d[lx->pos])) lx->pos++;
    t.n = lx->pos - t.pos;
    return t;
}

int legacy_is(const token *t, const char *w) { return t->n == strlen(w) && memcmp(t->s, w, t->n) == 0; }

static const char *shown(const token *t, char *buf, size_t size)
{
    if (t->n == 0) return "the end of the file";
    return excerpt(t->s, t->n, buf, size);
}

int legacy_expected(lexer *lx, const token *t, const char *what)
{
    char q[40];
    return legacy_fail_at(lx, t->pos, "expected %s, found %s", what, shown(t, q, sizeof q));
}

/* A whole number from 0 to max. */
int legacy_read_count(lexer *lx, const char *what, size_t max, size_t *out)
{
    token t = legacy_next_word(lx);
    size_t v = 0;
    int ok = t.n > 0 && t.n <= 12;
    for (size_t i = 0; ok && i < t.n; i++) {
        if (t.s[i] < '0' || t.s[i] > '9') ok = 0;
        else v = v * 10 + (size_t)(t.s[i] - '0');
    }
    if (!ok) return legacy_expected(lx, &t, what);
    if (v > max) return legacy_fail_at(lx, t.pos, "expected %s of at most %zu, found %zu", what, max, v);
    *out = v;
    return 0;
}

/* The end of a keyword line: the binary data starts after its newline. */
int legacy_end_line(lexer *lx)
{
    while (lx->pos < lx->n && (lx->d[lx->pos] == ' ' || lx->d[lx->pos] == '\t' || lx->d[lx->pos] == '\r')) lx->pos++;
    if (lx->pos < lx->n && lx->d[lx->pos] == '\n') {
        lx->pos++;
        return 0;
    }
    token t = legacy_next_word(lx);
    return legacy_expected(lx, &t, "the end of the line");
}

static int type_kind(const token *t, value_kind *k)
{
    static const struct { const char *name; value_kind kind; } TYPES[] = {
        {"unsigned_char", K_U8}, {"char", K_I8}, {"signed_char", K_I8}, {"unsigned_short", K_U16}, {"short", K_I16},
        {"unsigned_int", K_U32}, {"int", K_I32}, {"unsigned_long", K_U64}, {"long", K_I64}, {"vtktypeint64", K_I64},
        {"vtktypeuint64", K_U64}, {"vtkIdType", K_I32}, {"float", K_F32}, {"double", K_F64}};
    for (size_t i = 0; i < sizeof TYPES / sizeof TYPES[0]; i++)
        if (legacy_is(t, TYPES[i].name)) return *k = TYPES[i].kind, 0;
    return -1;
}

int legacy_read_type(lexer *lx, value_kind *k)
{
    token t = legacy_next_word(lx);
    if (type_kind(&t, k) != 0)
        return legacy_expected(lx, &t, "a data type (unsigned_char, char, short, int, long, vtktypeint64, float, double...)");
    return 0;
}

/* count values of kind k (ASCII numbers or big-endian binary) into out
 * (NULL: read past them). `what` names them in messages. */
int legacy_read_values(lexer *lx, value_kind k, size_t count, double *out, const char *what)
{
    if (lx->binary) {
        if (legacy_end_line(lx) != 0) return -1;
        size_t size = (size_t)kind_size(k);
        if (count > (lx->n - lx->pos) / size)
            return legacy_fail_at(lx, lx->pos, "expected %zu bytes of %s, found %zu before the end of the file", count * size, what, lx->n - lx->pos);
        if (out)
            for (size_t i = 0; i < count; i++) out[i] = decode_value(lx->d + lx->pos + i * size, k, 1);
        lx->pos += count * size;
        return 0;
    }
    /* Each number takes at least two bytes with its separator: a count
     * beyond that is refused before the array is made. */
    if (count > (lx->n - lx->pos + 1) / 2)
        return legacy_fail_at(lx, lx->pos, "expected %zu numbers of %s, found only %zu bytes left in the file", count, what, lx->n - lx->pos);
    for (size_t i = 0; i < count; i++) {
        token t = legacy_next_word(lx);
        double v;
        if (text_number(t.s, t.n, &v) != 0) {
            char e[120];
            snprintf(e, sizeof e, "number %zu of %zu of %s", i + 1, count, what);
            return legacy_expected(lx, &t, e);
        }
        if (k < K_F32 && !is_whole(v)) {
            char e[120];
            snprintf(e, sizeof e, "a whole number (number %zu of %s)", i + 1, what);
            return legacy_expected(lx, &t, e);
        }
        if (out) out[i] = v;
    }
    return 0;
}

int legacy_no_memory(lexer *lx) { return legacy_fail_at(lx, lx->pos, "expected to find memory for the data, found none"); }
