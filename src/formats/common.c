/* Shared pieces of the file readers. */
#include "common.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int kind_size(value_kind k)
{
    static const int size[] = {1, 1, 2, 2, 4, 4, 8, 8, 4, 8};
    return size[k];
}

static uint64_t load(const unsigned char *p, int n, int big_endian)
{
    uint64_t v = 0;
    for (int i = 0; i < n; i++) v |= (uint64_t)p[big_endian ? n - 1 - i : i] << (8 * i);
    return v;
}

double decode_value(const unsigned char *p, value_kind k, int big_endian)
{
    uint64_t v = load(p, kind_size(k), big_endian);
    switch (k) {
    case K_U8: return (double)(uint8_t)v;
    case K_I8: return (double)(int8_t)(uint8_t)v;
    case K_U16: return (double)(uint16_t)v;
    case K_I16: return (double)(int16_t)(uint16_t)v;
    case K_U32: return (double)(uint32_t)v;
    case K_I32: return (double)(int32_t)(uint32_t)v;
    case K_U64: return (double)v;
    case K_I64: return (double)(int64_t)v;
    case K_F32: {
        uint32_t u = (uint32_t)v;
        float f;
        memcpy(&f, &u, sizeof f);
        return (double)f;
    }
    case K_F64: {
        double d;
        memcpy(&d, &v, sizeof d);
        return d;
    }
    }
    return 0;
}

int format_fail(tg_error *err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return -1;
}

int text_fail_at(tg_error *err, const char *name, const unsigned char *d, size_t n, size_t pos, const char *fmt, va_list ap)
{
    char what[480];
    vsnprintf(what, sizeof what, fmt, ap);
    size_t line, column;
    text_position(d, n, pos, &line, &column);
    return format_fail(err, "%s:%zu:%zu: %s", name, line, column, what);
}

const char *excerpt(const unsigned char *s, size_t n, char *buf, size_t size)
{
    size_t k = n < 24 ? n : 24, o = 0;
    buf[o++] = '\'';
    for (size_t i = 0; i < k && o + 5 < size; i++) buf[o++] = s[i] >= 32 && s[i] < 127 ? (char)s[i] : '?';
    if (k < n && o + 5 < size) buf[o++] = '.', buf[o++] = '.', buf[o++] = '.';
    buf[o++] = '\'';
    buf[o] = 0;
    return buf;
}

int text_number(const unsigned char *s, size_t n, double *v)
{
    char buf[80];
    if (n == 0 || n >= sizeof buf) return -1;
    /* strtod would also take hex, inf and nan; VTK writes none of them as data. */
    for (size_t i = 0; i < n; i++)
        if (!strchr("0123456789+-.eE", s[i])) return -1;
    memcpy(buf, s, n);
    buf[n] = 0;
    char *end;
    errno = 0;
    *v = strtod(buf, &end);
    if (end != buf + n || errno == ERANGE) return -1;
    return 0;
}

int slice_cell_arrays(tg_polylines *pl, size_t first, size_t count)
{
    for (size_t i = 0; i < pl->cell_array_count; i++) {
        tg_poly_array *a = &pl->cell_arrays[i];
        size_t c = (size_t)a->components;
        if (first + count > a->tuples) return -1;
        memmove(a->values, a->values + first * c, count * c * sizeof(double));
        a->tuples = count;
    }
    return 0;
}

int is_whole(double v) { return v >= -9.2e18 && v <= 9.2e18 && v == (double)(long long)v; }

void text_position(const unsigned char *s, size_t n, size_t pos, size_t *line, size_t *column)
{
    size_t l = 1, start = 0;
    for (size_t i = 0; i < pos && i < n; i++)
        if (s[i] == '\n') l++, start = i + 1;
    *line = l, *column = pos - start + 1;
}
