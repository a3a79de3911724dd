/* The lines of an SWC file: '#' starts a comment, a line with nothing
 * else is skipped, and every other line is one sample of exactly seven
 * values, "n type x y z radius parent": n a whole number from 1 to
 * 2147483647, type one from 0, x y z within 1e7, the radius above 0 and at
 * most 1e7, the parent -1 or a sample number. LF or CRLF line endings, a
 * UTF-8 byte order mark allowed. Messages: FILE:LINE:COLUMN. */
#include "swc.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int swc_fail(const swc_file *f, size_t pos, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = text_fail_at(f->err, f->name, f->d, f->n, pos, fmt, ap);
    va_end(ap);
    return rc;
}

static const char *const COLUMN[7] = {
    "a sample number (a whole number from 1 to 2147483647)",
    "a structure type (a whole number from 0 to 2147483647)",
    "x (a number from -1e7 to 1e7)",
    "y (a number from -1e7 to 1e7)",
    "z (a number from -1e7 to 1e7)",
    "a radius (a number above 0 and at most 1e7)",
    "a parent (-1 for a root, or a sample number from 1 to 2147483647)",
};

/* A whole number of digits with an optional sign; one of 18 digits or more
 * stays above 1e17, out of every range here, without overflowing. */
static int whole(const unsigned char *s, size_t n, long long *v)
{
    size_t i = n && (s[0] == '-' || s[0] == '+');
    long long a = 0;
    if (i == n) return -1;
    for (size_t k = i; k < n; k++) {
        if (s[k] < '0' || s[k] > '9') return -1;
        if (a < 100000000000000000LL) a = a * 10 + (s[k] - '0');
    }
    *v = s[0] == '-' ? -a : a;
    return 0;
}

/* Value c of a sample line, the token [s, s + n) at byte pos, into out. */
static int read_value(const swc_file *f, int c, size_t pos, size_t n, swc_sample *out)
{
    const unsigned char *s = f->d + pos;
    long long w = 0;
    double v = 0;
    int ok;
    if (c == 0 || c == 1 || c == 6) {
        ok = whole(s, n, &w) == 0 && w <= SWC_MAX_ID && (c == 1 ? w >= 0 : c == 6 ? (w >= 1 || w == -1) : w >= 1);
    } else {
        ok = text_number(s, n, &v) == 0 && v >= -TG_MAX_COORD && v <= TG_MAX_COORD && (c != 5 || v > 0);
    }
    if (!ok) {
        char q[40];
        return swc_fail(f, pos, "expected %s, found %s", COLUMN[c], excerpt(s, n, q, sizeof q));
    }
    switch (c) {
    case 0: out->id = w, out->id_pos = pos; break;
    case 1: out->type = (long)w; break;
    case 2: out->x = v; break;
    case 3: out->y = v; break;
    case 4: out->z = v; break;
    case 5: out->r = v; break;
    default: out->parent = w, out->parent_pos = pos; break;
    }
    return 0;
}

static int is_gap(unsigned char c) { return c == ' ' || c == '\t'; }

/* Bytes a text line may not hold: control bytes, and a CR before its end. */
static int check_text(const swc_file *f, size_t start, size_t end)
{
    for (size_t i = start; i < end; i++) {
        unsigned char ch = f->d[i];
        if (ch == '\r' && i + 1 < end) return swc_fail(f, i, "expected LF or CRLF line endings, found CR alone");
        if (ch < 32 && ch != '\t' && ch != '\r') return swc_fail(f, i, "expected text, found binary data (byte 0x%02x)", ch);
    }
    return 0;
}

/* The line [start, end): 1 if it holds no sample (blank or a comment), 0
 * with the sample in *out, -1 with a message. */
static int read_line(const swc_file *f, size_t start, size_t end, swc_sample *out)
{
    if (end - start > TG_MAX_LINE)
        return swc_fail(f, start, "expected a line of at most %d bytes, found one of %zu bytes", TG_MAX_LINE, end - start);
    if (check_text(f, start, end) != 0) return -1;
    if (end > start && f->d[end - 1] == '\r') end--;
    size_t p = start, count = 0;
    for (;;) {
        while (p < end && is_gap(f->d[p])) p++;
        if (p >= end || f->d[p] == '#') break;
        size_t s = p;
        while (p < end && !is_gap(f->d[p]) && f->d[p] != '#') p++;
        if (count == 7) {
            char q[40];
            return swc_fail(f, s, "expected 7 values (n type x y z radius parent), found more: %s", excerpt(f->d + s, p - s, q, sizeof q));
        }
        if (read_value(f, (int)count++, s, p - s, out) != 0) return -1;
    }
    if (count == 0) return 1;
    if (count < 7) return swc_fail(f, p, "expected 7 values (n type x y z radius parent), found %zu", count);
    return 0;
}

/* Every line checked and the samples counted (out NULL), or stored. */
int swc_read_samples(swc_file *f, swc_sample *out, size_t *count)
{
    size_t pos = f->n >= 3 && memcmp(f->d, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;  /* a UTF-8 byte order mark */
    int line = 0;
    *count = 0;
    while (pos < f->n) {
        const unsigned char *nl = memchr(f->d + pos, '\n', f->n - pos);
        size_t end = nl ? (size_t)(nl - f->d) : f->n;
        swc_sample s;
        line++;
        int rc = read_line(f, pos, end, out ? &out[*count] : &s);
        if (rc < 0) return -1;
        if (rc == 0 && !out && *count == TG_FORMAT_MAX_POINTS)
            return swc_fail(f, pos, "expected at most %u samples, found more", TG_FORMAT_MAX_POINTS);
        if (rc == 0 && out) out[*count].line = line;
        if (rc == 0) (*count)++;
        pos = end + 1;
    }
    if (*count == 0) return swc_fail(f, f->n, "expected a sample line (n type x y z radius parent), found none");
    return 0;
}

