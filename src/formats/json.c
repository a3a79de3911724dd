/* The small JSON reader of json.h: recursive descent over RFC 8259's
 * grammar (sections 2 to 7), the values kept as offsets into the text. */
#include "json.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"

#define NO_VALUE UINT32_MAX

int json_fail(const json_doc *j, size_t pos, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = text_fail_at(j->err, j->name, j->d, j->n, pos, fmt, ap);
    va_end(ap);
    return rc;
}

static int is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
static int is_digit(unsigned char c) { return c >= '0' && c <= '9'; }
static int is_word(unsigned char c) { return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' || c == '_'; }

static const char *found_at(const json_doc *j, size_t pos, char *buf, size_t size)
{
    if (pos >= j->n) return "the end of the file";
    size_t k = 0;
    while (pos + k < j->n && k < 24 && !is_space(j->d[pos + k])) k++;
    return excerpt(j->d + pos, k ? k : 1, buf, size);
}

static size_t skip_space(const json_doc *j, size_t p)
{
    while (p < j->n && is_space(j->d[p])) p++;
    return p;
}

static int hex4(const unsigned char *s, size_t n, unsigned long *v)
{
    *v = 0;
    if (n < 4) return -1;
    for (int i = 0; i < 4; i++) {
        unsigned char c = s[i];
        int h = is_digit(c) ? c - '0' : (c | 32) >= 'a' && (c | 32) <= 'f' ? (c | 32) - 'a' + 10 : -1;
        if (h < 0) return -1;
        *v = *v << 4 | (unsigned long)h;
    }
    return 0;
}

/* The escape at p (after the backslash): its length, its code point in *code. */
static size_t escape_at(const json_doc *j, size_t p, unsigned long *code)
{
    static const char SIMPLE[] = "\"\\/bfnrt", VALUE[] = "\"\\/\b\f\n\r\t";
    if (p >= j->n) return 0;
    const char *s = j->d[p] ? strchr(SIMPLE, j->d[p]) : NULL;
    if (s) {
        *code = (unsigned char)VALUE[s - SIMPLE];
        return 1;
    }
    unsigned long hi, lo;
    if (j->d[p] != 'u' || hex4(j->d + p + 1, j->n - p - 1, &hi) != 0 || (hi >= 0xDC00 && hi <= 0xDFFF)) return 0;
    *code = hi;
    if (hi < 0xD800 || hi > 0xDBFF) return 5;
    /* A high surrogate and its low half, one code point (section 7). */
    if (p + 7 > j->n || j->d[p + 5] != '\\' || j->d[p + 6] != 'u' || hex4(j->d + p + 7, j->n - p - 7, &lo) != 0 || lo < 0xDC00 || lo > 0xDFFF) return 0;
    *code = 0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00);
    return 11;
}

static int read_string(const json_doc *j, size_t *pos)
{
    size_t p = *pos + 1;
    char q[40];
    while (p < j->n && j->d[p] != '"') {
        unsigned char c = j->d[p];
        unsigned long code;
        size_t len = 1;
        if (c < 0x20) return json_fail(j, p, "expected a control character in a string to be escaped, found byte \\x%02x", c);
        if (c == '\\' && (len = escape_at(j, p + 1, &code) + 1) == 1)
            return json_fail(j, p, "expected an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\u and a code point), found %s", found_at(j, p, q, sizeof q));
        if (c >= 0x80 && (len = tg_utf8_sequence((const char *)j->d + p, j->n - p, &code)) == 0)
            return json_fail(j, p, "expected UTF-8 text in a string, found byte \\x%02x", c);
        p += len;
    }
    if (p >= j->n) return json_fail(j, *pos, "expected the string's closing quote, found the end of the file");
    *pos = p + 1;
    return 0;
}

static int read_number(const json_doc *j, size_t *pos)
{
    size_t p = *pos, s = p;
    char q[40];
    if (p < j->n && j->d[p] == '-') p++;
    int ok = p < j->n && is_digit(j->d[p]);
    if (ok && j->d[p] == '0') p++;
    else while (p < j->n && is_digit(j->d[p])) p++;
    if (ok && p < j->n && j->d[p] == '.') {
        ok = ++p < j->n && is_digit(j->d[p]);
        while (p < j->n && is_digit(j->d[p])) p++;
    }
    if (ok && p < j->n && (j->d[p] == 'e' || j->d[p] == 'E')) {
        p += p + 1 < j->n && (j->d[p + 1] == '+' || j->d[p + 1] == '-') ? 2 : 1;
        ok = p < j->n && is_digit(j->d[p]);
        while (p < j->n && is_digit(j->d[p])) p++;
    }
    if (!ok || (p < j->n && is_word(j->d[p]))) return json_fail(j, s, "expected a number, found %s", found_at(j, s, q, sizeof q));
    double v;
    int rc = tg_parse_decimal((const char *)j->d + s, p - s, &v);
    if (rc == -2) return json_fail(j, s, "expected a number of at most %d characters, found %zu", TG_MAX_NUMBER, p - s);
    if (rc != 0 || !(v >= -1.7e308 && v <= 1.7e308))
        return json_fail(j, s, "expected a number within double's range, found %s", excerpt(j->d + s, p - s, q, sizeof q));
    *pos = p;
    return 0;
}

static int new_value(json_doc *j, size_t p, size_t *k)
{
    if (j->count == JSON_MAX_VALUES) return json_fail(j, p, "expected at most %u values, found more", JSON_MAX_VALUES);
    if (j->count == j->cap) {
        size_t cap = j->cap ? j->cap * 2 : 256;
        json_value *bigger = realloc(j->v, cap * sizeof *bigger);
        if (!bigger) return json_fail(j, p, "expected to find memory for the values, found none");
        j->v = bigger, j->cap = cap;
    }
    *k = j->count++;
    j->v[*k] = (json_value){(uint32_t)p, (uint32_t)p, NO_VALUE, NO_VALUE};
    return 0;
}

static int read_value(json_doc *j, size_t *pos, int depth, size_t *out);

/* An object's members or an array's elements, from after the bracket. */
static int read_items(json_doc *j, size_t k, size_t *pos, int depth)
{
    int object = j->d[j->v[k].pos] == '{';
    const char *close = object ? "}" : "]";
    size_t p = skip_space(j, *pos), last = JSON_NONE;
    char q[40];
    for (int first = 1;; first = 0) {
        if (first && p < j->n && j->d[p] == close[0]) break;
        for (int part = 0; part <= object; part++) {
            size_t c;
            p = skip_space(j, p);
            if (object && part == 0 && (p >= j->n || j->d[p] != '"'))
                return json_fail(j, p, "expected a name in quotes%s, found %s", first ? " or '}'" : " after ','", found_at(j, p, q, sizeof q));
            if (read_value(j, &p, depth + 1, &c) != 0) return -1;
            if (last == JSON_NONE) j->v[k].first_child = (uint32_t)c;
            else j->v[last].next = (uint32_t)c;
            last = c;
            p = skip_space(j, p);
            if (object && part == 0) {
                if (p >= j->n || j->d[p] != ':') return json_fail(j, p, "expected ':' after the name, found %s", found_at(j, p, q, sizeof q));
                p++;
            }
        }
        if (p < j->n && j->d[p] == close[0]) break;
        if (p >= j->n || j->d[p] != ',')
            return json_fail(j, p, "expected ',' or '%s' after %s, found %s", close, object ? "a member" : "an element", found_at(j, p, q, sizeof q));
        p++;
    }
    *pos = p + 1;
    return 0;
}

static int read_value(json_doc *j, size_t *pos, int depth, size_t *out)
{
    size_t p = skip_space(j, *pos), k = 0;
    char q[40];
    if (p >= j->n) return json_fail(j, p, "expected a value, found the end of the file");
    if (depth > JSON_MAX_DEPTH) return json_fail(j, p, "expected objects and arrays nested at most %d deep, found deeper", JSON_MAX_DEPTH);
    if (new_value(j, p, &k) != 0) return -1;
    unsigned char c = j->d[p];
    int rc = 0;
    if (c == '{' || c == '[') {
        p++;
        rc = read_items(j, k, &p, depth);
    } else if (c == '"') {
        rc = read_string(j, &p);
    } else if (c == '-' || is_digit(c)) {
        rc = read_number(j, &p);
    } else {
        static const char *const WORDS[] = {"true", "false", "null"};
        size_t e = p;
        while (e < j->n && is_word(j->d[e])) e++;
        int known = 0;
        for (int i = 0; i < 3; i++) known |= e - p == strlen(WORDS[i]) && memcmp(j->d + p, WORDS[i], e - p) == 0;
        if (!known)
            return json_fail(j, p, "expected a value (an object, array, string, number, true, false or null), found %s", found_at(j, p, q, sizeof q));
        p = e;
    }
    if (rc != 0) return -1;
    j->v[k].end = (uint32_t)p;
    *pos = p;
    *out = k;
    return 0;
}

int json_parse(json_doc *j, const unsigned char *data, size_t size, const char *name, tg_error *err)
{
    memset(j, 0, sizeof *j);
    j->d = data, j->n = size, j->name = name, j->err = err;
    if (size > TG_MAX_FILE) return json_fail(j, 0, "expected a file of at most %u MiB, found a larger one", TG_MAX_FILE >> 20);
    size_t p = size >= 3 && data[0] == 0xEF && data[1] == 0xBB && data[2] == 0xBF ? 3 : 0, top;
    char q[40];
    if (read_value(j, &p, 0, &top) != 0) return -1;
    p = skip_space(j, p);
    if (p < size) return json_fail(j, p, "expected the end of the file after the top value, found %s", found_at(j, p, q, sizeof q));
    return 0;
}

void json_free(json_doc *j)
{
    free(j->v);
    j->v = NULL;
    j->count = j->cap = 0;
}

char json_kind(const json_doc *j, size_t k)
{
    unsigned char c = j->d[j->v[k].pos];
    return c == '-' || is_digit(c) ? '0' : (char)c;
}

const char *json_kind_name(char kind)
{
    switch (kind) {
    case '{': return "an object";
    case '[': return "an array";
    case '"': return "a string";
    case '0': return "a number";
    case 't': return "true";
    case 'f': return "false";
    default: return "null";
    }
}

size_t json_pos(const json_doc *j, size_t k) { return j->v[k].pos; }
size_t json_first(const json_doc *j, size_t k) { return j->v[k].first_child == NO_VALUE ? JSON_NONE : j->v[k].first_child; }
size_t json_next(const json_doc *j, size_t k) { return j->v[k].next == NO_VALUE ? JSON_NONE : j->v[k].next; }

size_t json_length(const json_doc *j, size_t k)
{
    size_t n = 0;
    for (size_t c = json_first(j, k); c != JSON_NONE; c = json_next(j, c)) n++;
    return n;
}

/* The UTF-8 bytes of code point c into out (room for four); their count. */
static size_t utf8(unsigned long c, char *out)
{
    if (c < 0x80) return out[0] = (char)c, 1;
    if (c < 0x800) return out[0] = (char)(0xC0 | c >> 6), out[1] = (char)(0x80 | (c & 63)), 2;
    if (c < 0x10000) return out[0] = (char)(0xE0 | c >> 12), out[1] = (char)(0x80 | (c >> 6 & 63)), out[2] = (char)(0x80 | (c & 63)), 3;
    out[0] = (char)(0xF0 | c >> 18), out[1] = (char)(0x80 | (c >> 12 & 63)), out[2] = (char)(0x80 | (c >> 6 & 63)), out[3] = (char)(0x80 | (c & 63));
    return 4;
}

int json_string(const json_doc *j, size_t k, char *buf, size_t size)
{
    size_t p = j->v[k].pos + 1, end = j->v[k].end - 1, o = 0;
    while (p < end) {
        char bytes[4];
        unsigned long code = j->d[p];
        size_t in = j->d[p] == '\\' ? escape_at(j, p + 1, &code) + 1 : 1;
        size_t n = j->d[p] == '\\' ? utf8(code, bytes) : (bytes[0] = (char)j->d[p], 1);
        if (o + n >= size) break;
        memcpy(buf + o, bytes, n);
        o += n, p += in;
    }
    buf[o] = 0;
    return p < end;
}

int json_member(const json_doc *j, size_t k, const char *key, size_t *out)
{
    char name[256], q[40];
    *out = JSON_NONE;
    for (size_t c = json_first(j, k); c != JSON_NONE; c = json_next(j, json_next(j, c))) {
        if (json_string(j, c, name, sizeof name) != 0 || strcmp(name, key) != 0) continue;
        if (*out != JSON_NONE) return json_fail(j, json_pos(j, c), "expected each name once in an object, found a second %s", found_at(j, json_pos(j, c), q, sizeof q));
        *out = json_next(j, c);
    }
    return 0;
}

double json_number(const json_doc *j, size_t k)
{
    double v = 0;
    tg_parse_decimal((const char *)j->d + j->v[k].pos, j->v[k].end - j->v[k].pos, &v);
    return v;
}

const char *json_excerpt(const json_doc *j, size_t k, char *buf, size_t size)
{
    return excerpt(j->d + j->v[k].pos, j->v[k].end - j->v[k].pos, buf, size);
}
