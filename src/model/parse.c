/* Reading centreline files, strictly.
 *
 * Formats (thesis Tables 4.1 and 5.1, and two for general 3D paths):
 *   8 columns  x y z angle radius r g b
 *   9 columns  x y z angle major minor r g b
 *   4 columns  x y z radius
 *   7 columns  x y z radius r g b
 * or any columns named by a header line (Appendix B starts with
 * "X Y Z Angle Radius Red Green Blue"; VMTK centrelines name their radius
 * "MaximumInscribedSphereRadius"). Separators are white space or commas, '#'
 * starts a comment, and a blank line ends one path and starts the next.
 *
 * Every problem is reported as "FILE:LINE:COLUMN: expected ..., found ..."
 * and nothing half-built is returned. One pass, O(n) time and memory.
 */
#include "3dgen/model.h"
#include "3dgen/text.h"
#include "precision.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum field { F_X, F_Y, F_Z, F_ANGLE, F_RADIUS, F_MAJOR, F_MINOR, F_RED, F_GREEN, F_BLUE, F_COUNT };

#define MAX_COLUMNS 64

/* The default colour when a file has none: Model 2's tissue pink (Appendix B). */
static const float DEFAULT_RGB[3] = {0.977f, 0.507f, 0.608f};

typedef struct token { const char *text; size_t length; int column; } token;

typedef struct parser {
    const char *name;
    tg_error *err;
    int line;
    int columns;            /* per data row, fixed by the header or the first row */
    int columns_line;       /* the line that fixed it */
    int field_column[F_COUNT];  /* token index of each field, or -1 */
    tg_centreline *out;
    size_t row_capacity, path_capacity;
    size_t path_start;      /* first row of the path being read */
} parser;

static int fail(parser *p, int column, const char *fmt, ...)
{
    char name[400];
    tg_escape_text(p->name, strlen(p->name), sizeof name, name, sizeof name);
    int n = snprintf(p->err->message, sizeof p->err->message, "%s:%d:%d: ", name, p->line, column);
    va_list ap;
    va_start(ap, fmt);
    if (n >= 0 && (size_t)n < sizeof p->err->message)
        vsnprintf(p->err->message + n, sizeof p->err->message - (size_t)n, fmt, ap);
    va_end(ap);
    return -1;
}

/* A token quoted for a message, shortened if long, with any byte that would
 * not show as itself escaped (tg_escape_text). */
static const char *quoted(const token *t, char *buf, size_t size)
{
    buf[0] = '\'';
    tg_escape_text(t->text, t->length, 24, buf + 1, size - 2);
    strcat(buf, "'");
    return buf;
}

/* ---- numbers ---- */

/* Decimal to double. Up to 15 significant digits with a power of ten up to
 * 22 this is exact and correctly rounded (Clinger's fast path), the same on
 * every platform; longer numbers go to strtod, which glibc, musl and
 * mingw-w64 round correctly in the C locale (we never call setlocale). */
static int parse_number(const token *t, double *value)
{
    static const double pow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char *s = t->text, *end = t->text + t->length;
    int negative = 0, digits = 0, significant = 0, exp10 = 0;
    unsigned long long mantissa = 0;
    if (s < end && (*s == '+' || *s == '-')) negative = *s++ == '-';
    for (; s < end && isdigit((unsigned char)*s); s++, digits++) {
        if (mantissa == 0 && *s == '0') continue;
        if (significant < 19) mantissa = mantissa * 10 + (unsigned)(*s - '0'), significant++;
        else exp10++;
    }
    if (s < end && *s == '.') {
        for (s++; s < end && isdigit((unsigned char)*s); s++, digits++) {
            if (mantissa == 0 && *s == '0') { exp10--; continue; }
            if (significant < 19) mantissa = mantissa * 10 + (unsigned)(*s - '0'), significant++, exp10--;
        }
    }
    if (digits == 0) return -1;
    if (s < end && (*s == 'e' || *s == 'E')) {
        s++;
        int eneg = 0, edigits = 0, e = 0;
        if (s < end && (*s == '+' || *s == '-')) eneg = *s++ == '-';
        for (; s < end && isdigit((unsigned char)*s); s++, edigits++)
            if (e < 100000) e = e * 10 + (*s - '0');
        if (edigits == 0) return -1;
        exp10 += eneg ? -e : e;
    }
    if (s != end) return -1;
    if (t->length > TG_MAX_NUMBER) return -2;  /* said as such: the limit is not a typo */
    if (mantissa == 0) {
        *value = negative ? -0.0 : 0.0;
        return 0;
    }
    if (significant <= 15 && exp10 >= -22 && exp10 <= 22) {
        double m = (double)mantissa;
        *value = exp10 >= 0 ? m * pow10[exp10] : m / pow10[-exp10];
    } else {
        char buf[TG_MAX_NUMBER + 1];
        memcpy(buf, t->text, t->length);
        buf[t->length] = 0;
        errno = 0;
        *value = strtod(buf, NULL);  /* +-HUGE_VAL (infinite) on overflow */
        return 0;
    }
    if (negative) *value = -*value;
    return 0;
}

int tg_parse_decimal(const char *text, size_t length, double *value)
{
    token t = {text, length, 0};
    return parse_number(&t, value);
}

static int is_word(const token *t, const char *word)
{
    size_t n = strlen(word), i = 0;
    const char *s = t->text;
    size_t len = t->length;
    if (len && (*s == '+' || *s == '-')) s++, len--;
    if (len != n) return 0;
    for (; i < n; i++)
        if (tolower((unsigned char)s[i]) != word[i]) return 0;
    return 1;
}

/* Where a number runs into a separator that is not one ("0;0;0;0.5"): the
 * offset of that character, or 0. */
static size_t foreign_separator(const token *t)
{
    size_t i = 0;
    while (i < t->length && t->text[i] && strchr("0123456789.+-eE", t->text[i])) i++;  /* (no NUL: check_text) */
    return i > 0 && i < t->length && t->text[i] && strchr(";:|", t->text[i]) ? i : 0;
}

static int separator_error(parser *p, const token *t, size_t k)
{
    return fail(p, t->column + (int)k, "expected white space or a comma between numbers, found '%c'", t->text[k]);
}

/* Before a row's column count is judged: "0;0;0;0.5" is one bad number,
 * not a row of one column. */
static int check_separators(parser *p, const token *tok, int count)
{
    for (int i = 0; i < count; i++) {
        size_t k = foreign_separator(&tok[i]);
        if (k) return separator_error(p, &tok[i], k);
    }
    return 0;
}

static int number_token(parser *p, const token *t, double *v)
{
    char q[40];
    int rc = parse_number(t, v);
    if (rc == 0 && *v - *v == 0.0) return 0;
    if (rc == -2)
        return fail(p, t->column, "expected a number of at most %d characters, found one of %zu", TG_MAX_NUMBER, t->length);
    if (is_word(t, "nan") || is_word(t, "inf") || is_word(t, "infinity") || rc == 0)
        return fail(p, t->column, "expected a finite number, found %s", quoted(t, q, sizeof q));
    if (t->length == 0) return fail(p, t->column, "expected a number, found an empty field");
    size_t k = foreign_separator(t);
    if (k) return separator_error(p, t, k);
    return fail(p, t->column, "expected a number, found %s", quoted(t, q, sizeof q));
}

/* ---- lines and tokens ---- */

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/* Splits a line (comment removed) at white space and commas. */
static int tokenise(parser *p, const char *s, size_t n, token *tok, int *count)
{
    size_t i = 0;
    int k = 0, after_comma = 0;
    for (;;) {
        while (i < n && is_space(s[i])) i++;
        if (i == n) break;
        if (s[i] == ',') {
            if (k == 0 || after_comma) return fail(p, (int)i + 1, "expected a number, found an empty field");
            after_comma = 1;
            i++;
            continue;
        }
        if (k == MAX_COLUMNS) return fail(p, (int)i + 1, "expected at most %d columns, found more", MAX_COLUMNS);
        tok[k].text = s + i;
        tok[k].column = (int)i + 1;
        while (i < n && !is_space(s[i]) && s[i] != ',') i++;
        tok[k].length = (size_t)(s + i - tok[k].text);
        k++;
        after_comma = 0;
    }
    if (after_comma) return fail(p, (int)n + 1, "expected a number after the comma, found the end of the line");
    *count = k;
    return 0;
}

/* ---- the column layout ---- */

static void layout_clear(parser *p)
{
    for (int f = 0; f < F_COUNT; f++) p->field_column[f] = -1;
}

static int layout_by_count(parser *p, int count, int column)
{
    static const int four[] = {F_X, F_Y, F_Z, F_RADIUS};
    static const int seven[] = {F_X, F_Y, F_Z, F_RADIUS, F_RED, F_GREEN, F_BLUE};
    static const int eight[] = {F_X, F_Y, F_Z, F_ANGLE, F_RADIUS, F_RED, F_GREEN, F_BLUE};
    static const int nine[] = {F_X, F_Y, F_Z, F_ANGLE, F_MAJOR, F_MINOR, F_RED, F_GREEN, F_BLUE};
    const int *order = count == 4 ? four : count == 7 ? seven : count == 8 ? eight : count == 9 ? nine : NULL;
    if (!order)
        return fail(p, column,
                    "expected 4, 7, 8 or 9 columns (x y z radius [r g b], or the thesis's "
                    "x y z angle radius r g b, or x y z angle major minor r g b), found %d",
                    count);
    layout_clear(p);
    for (int i = 0; i < count; i++) p->field_column[order[i]] = i;
    return 0;
}

/* Header names, compared without case, '_' or '-'. */
static int field_for_name(const token *t)
{
    static const struct { const char *name; int field; } names[] = {
        {"x", F_X}, {"y", F_Y}, {"z", F_Z}, {"angle", F_ANGLE}, {"theta", F_ANGLE},
        {"radius", F_RADIUS}, {"maximuminscribedsphereradius", F_RADIUS},
        {"major", F_MAJOR}, {"majorradius", F_MAJOR}, {"minor", F_MINOR}, {"minorradius", F_MINOR},
        {"red", F_RED}, {"r", F_RED}, {"green", F_GREEN}, {"g", F_GREEN}, {"blue", F_BLUE}, {"b", F_BLUE},
    };
    char key[64];
    size_t n = 0;
    for (size_t i = 0; i < t->length && n + 1 < sizeof key; i++)
        if (t->text[i] != '_' && t->text[i] != '-') key[n++] = (char)tolower((unsigned char)t->text[i]);
    key[n] = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(key, names[i].name) == 0) return names[i].field;
    return -1;  /* unknown columns are ignored */
}

static int layout_by_header(parser *p, const token *tok, int count)
{
    static const char *label[F_COUNT] = {"X", "Y", "Z", "Angle", "Radius", "Major", "Minor", "Red", "Green", "Blue"};
    char q[40];
    layout_clear(p);
    for (int i = 0; i < count; i++) {
        int f = field_for_name(&tok[i]);
        if (f < 0) continue;
        if (p->field_column[f] >= 0)
            return fail(p, tok[i].column, "expected each column name once, found %s again", quoted(&tok[i], q, sizeof q));
        p->field_column[f] = i;
    }
    for (int f = F_X; f <= F_Z; f++)
        if (p->field_column[f] < 0) return fail(p, 1, "expected a header naming columns X, Y and Z, found no %s", label[f]);
    int radius = p->field_column[F_RADIUS] >= 0, major = p->field_column[F_MAJOR] >= 0, minor = p->field_column[F_MINOR] >= 0;
    if (!radius && !(major && minor))
        return fail(p, 1, "expected a Radius column (or Major and Minor), found neither");
    if (radius && (major || minor))
        return fail(p, 1, "expected either a Radius column or Major and Minor, found both");
    int colours = (p->field_column[F_RED] >= 0) + (p->field_column[F_GREEN] >= 0) + (p->field_column[F_BLUE] >= 0);
    if (colours != 0 && colours != 3) return fail(p, 1, "expected Red, Green and Blue columns together, found %d of them", colours);
    return 0;
}

/* ---- rows and paths ---- */

static int grow(void **array, size_t *capacity, size_t needed, size_t item)
{
    if (needed <= *capacity) return 0;
    size_t cap = *capacity ? *capacity : 64;
    while (cap < needed) cap *= 2;
    if (cap > (size_t)-1 / item) return -1;
    void *bigger = realloc(*array, cap * item);
    if (!bigger) return -1;
    *array = bigger;
    *capacity = cap;
    return 0;
}

static int close_path(parser *p)
{
    tg_centreline *c = p->out;
    size_t count = c->row_count - p->path_start;
    if (count == 0) return 0;
    if (count < 2) {
        p->line = c->rows[p->path_start].line;
        return fail(p, 1, "expected at least 2 rows in a path (a blank line ends a path), found 1");
    }
    if (grow((void **)&c->paths, &p->path_capacity, c->path_count + 1, sizeof *c->paths) != 0)
        return fail(p, 1, "expected to find memory for another path, found none");
    c->paths[c->path_count].first = p->path_start;
    c->paths[c->path_count].count = count;
    c->path_count++;
    p->path_start = c->row_count;
    return 0;
}

static int field_value(parser *p, const token *tok, int f, double *v)
{
    int i = p->field_column[f];
    if (i < 0) return 0;
    if (number_token(p, &tok[i], v) != 0) return -1;
    const token *t = &tok[i];
    char q[40];
    switch (f) {
    case F_RED: case F_GREEN: case F_BLUE:
        if (*v < 0.0 || *v > 1.0) return fail(p, t->column, "expected a colour component from 0 to 1, found %s", quoted(t, q, sizeof q));
        break;
    case F_RADIUS: case F_MAJOR: case F_MINOR:
        if (!(*v > 0.0)) return fail(p, t->column, "expected a radius greater than 0, found %s", quoted(t, q, sizeof q));
        if (*v > TG_MAX_COORD) return fail(p, t->column, "expected a radius of at most 1e7, found %s", quoted(t, q, sizeof q));
        break;
    case F_ANGLE:
        if (*v < -1e6 || *v > 1e6) return fail(p, t->column, "expected an angle from -1e6 to 1e6 degrees, found %s", quoted(t, q, sizeof q));
        break;
    default:
        if (*v < -TG_MAX_COORD || *v > TG_MAX_COORD) return fail(p, t->column, "expected a coordinate from -1e7 to 1e7, found %s", quoted(t, q, sizeof q));
    }
    return 0;
}

/* Radii and centres that float, in which the mesh is made, cannot hold. */
static int check_precision(parser *p, const token *tok, const tg_row *r)
{
    static const int radius_fields[] = {F_RADIUS, F_MAJOR, F_MINOR};
    char least[200], q[40];
    for (int k = 0; k < 3; k++) {
        int i = p->field_column[radius_fields[k]];
        double radius = radius_fields[k] == F_MINOR ? r->minor : r->major;
        if (i < 0 || radius >= tg_least_radius(r->x, r->y, r->z)) continue;
        tg_least_radius_text(r->x, r->y, r->z, least, sizeof least);
        return fail(p, tok[i].column, "expected %s, found %s", least, quoted(&tok[i], q, sizeof q));
    }
    if (p->out->row_count > p->path_start && tg_centres_merge_in_float(r - 1, r))
        return fail(p, tok[p->field_column[F_X]].column,
                    "expected a centre apart from the previous row's (line %d) in single precision, found one that rounds "
                    "to the same point", r[-1].line);
    return 0;
}

static int add_row(parser *p, const token *tok, int count, size_t line_length)
{
    tg_centreline *c = p->out;
    if (count != p->columns) {
        if (check_separators(p, tok, count) != 0) return -1;
        int column = count > p->columns ? tok[p->columns].column : (int)line_length + 1;
        return fail(p, column, "expected %d columns as on line %d, found %d", p->columns, p->columns_line, count);
    }
    double v[F_COUNT] = {0};
    for (int f = 0; f < F_COUNT; f++)
        if (field_value(p, tok, f, &v[f]) != 0) return -1;
    if (c->row_count >= TG_MAX_ROWS) return fail(p, 1, "expected at most %u rows, found more", TG_MAX_ROWS);
    if (grow((void **)&c->rows, &p->row_capacity, c->row_count + 1, sizeof *c->rows) != 0)
        return fail(p, 1, "expected to find memory for another row, found none");
    tg_row *r = &c->rows[c->row_count];
    r->x = v[F_X], r->y = v[F_Y], r->z = v[F_Z];
    r->angle = v[F_ANGLE];
    if (p->field_column[F_RADIUS] >= 0) r->major = r->minor = v[F_RADIUS];
    else r->major = v[F_MAJOR], r->minor = v[F_MINOR];
    int has_color = p->field_column[F_RED] >= 0;
    r->r = has_color ? (float)v[F_RED] : DEFAULT_RGB[0];
    r->g = has_color ? (float)v[F_GREEN] : DEFAULT_RGB[1];
    r->b = has_color ? (float)v[F_BLUE] : DEFAULT_RGB[2];
    r->line = p->line;
    if (c->row_count > p->path_start) {
        const tg_row *prev = r - 1;
        if (prev->x == r->x && prev->y == r->y && prev->z == r->z)
            return fail(p, tok[p->field_column[F_X]].column,
                        "expected a centre different from the previous row's (line %d), found the same point", prev->line);
    }
    if (check_precision(p, tok, r) != 0) return -1;
    c->row_count++;
    return 0;
}

/* A first line is data, not a header, when its first token begins as a
 * number does, so that "0;0;0;0.5" or a too-long number is reported as the
 * bad number it is rather than as a header without an X column. */
static int starts_with_number(const token *t)
{
    size_t i = 0;
    if (i < t->length && (t->text[i] == '+' || t->text[i] == '-')) i++;
    if (i < t->length && t->text[i] == '.') i++;
    return (i < t->length && isdigit((unsigned char)t->text[i])) || is_word(t, "nan") || is_word(t, "inf") ||
           is_word(t, "infinity");
}

static int content_line(parser *p, const token *tok, int count, size_t length)
{
    if (p->columns == 0) {  /* the first line with content fixes the layout */
        p->columns = count;
        p->columns_line = p->line;
        if (!starts_with_number(&tok[0])) return layout_by_header(p, tok, count);
        if (check_separators(p, tok, count) != 0) return -1;
        if (layout_by_count(p, count, tok[0].column) != 0) return -1;
    }
    return add_row(p, tok, count, length);
}

/* The bytes of a line of n bytes (a long one's first TG_MAX_LINE + 1, so
 * that a file with old Mac line endings, one long line, is named as such). */
static int check_text(parser *p, const char *s, size_t n)
{
    size_t scan = n > TG_MAX_LINE ? TG_MAX_LINE + 1 : n;
    for (size_t i = 0; i < scan; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == '\r' && i + 1 < n)  /* a CR is white space only at the end of a line */
            return fail(p, (int)i + 1, "expected LF or CRLF line endings, found CR alone");
        if (ch < 32 && !is_space((char)ch))
            return fail(p, (int)i + 1, "expected text, found binary data (byte 0x%02x)", ch);
    }
    return 0;
}

/* Non-breaking spaces between values (pasted from a word processor or a web
 * page) look like spaces but are not separators: named, not quoted. */
static int check_spaces(parser *p, const char *s, size_t n)
{
    for (size_t i = 0; i < n;) {
        unsigned long code = 0;
        size_t len = (unsigned char)s[i] >= 0x80 ? tg_utf8_sequence(s + i, n - i, &code) : 0;
        if (len && code == 0xA0)
            return fail(p, (int)i + 1, "expected white space or a comma, found a non-breaking space (UTF-8 C2 A0)");
        if (!len && (unsigned char)s[i] == 0xA0)
            return fail(p, (int)i + 1, "expected white space or a comma, found a non-breaking space (Latin-1 byte A0)");
        i += len ? len : 1;
    }
    return 0;
}

static int parse_lines(parser *p, const char *text, size_t size)
{
    size_t pos = 0;
    p->line = 1;  /* for the checks of the first bytes */
    if (size >= 2 && ((unsigned char)text[0] == 0xFF && (unsigned char)text[1] == 0xFE))
        return fail(p, 1, "expected ASCII or UTF-8 text, found UTF-16 (byte order mark FF FE)");
    if (size >= 2 && ((unsigned char)text[0] == 0xFE && (unsigned char)text[1] == 0xFF))
        return fail(p, 1, "expected ASCII or UTF-8 text, found UTF-16 (byte order mark FE FF)");
    if (size >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) pos = 3;  /* a UTF-8 byte order mark is harmless */
    p->line = 0;
    token tok[MAX_COLUMNS];
    while (pos < size) {
        p->line++;
        const char *start = text + pos;
        const char *nl = memchr(start, '\n', size - pos);
        size_t length = nl ? (size_t)(nl - start) : size - pos;
        pos += length + (nl ? 1 : 0);
        if (check_text(p, start, length) != 0) return -1;
        if (length > TG_MAX_LINE)
            return fail(p, 1, "expected a line of at most %d bytes, found one of %zu bytes", TG_MAX_LINE, length);
        const char *hash = memchr(start, '#', length);
        size_t content = hash ? (size_t)(hash - start) : length;
        if (check_spaces(p, start, content) != 0) return -1;
        int count = 0;
        if (tokenise(p, start, content, tok, &count) != 0) return -1;
        if (count == 0) {
            if (!hash && close_path(p) != 0) return -1;  /* a blank line (not a comment) ends a path */
            continue;
        }
        if (content_line(p, tok, count, content) != 0) return -1;
    }
    if (close_path(p) != 0) return -1;
    if (p->out->path_count == 0) {
        p->line = p->line ? p->line : 1;
        return fail(p, 1, "expected centreline rows, found %s", p->columns ? "a header and no rows" : "none");
    }
    return 0;
}

/* Content lines hold a row or the header: any but the blank and the
 * comment lines. */
static int has_content(const char *s, size_t n)
{
    size_t i = 0;
    while (i < n && is_space(s[i])) i++;
    return i < n && s[i] != '#';
}

/* The rows of a valid file, and the line of the row after the first
 * `limit` (0 if there is none). */
static size_t count_rows(const char *text, size_t size, size_t limit, int *line_over)
{
    size_t rows = 0, pos = 0;
    int first = 1, line = 0;
    *line_over = 0;
    while (pos < size) {
        line++;
        const char *start = text + pos;
        const char *nl = memchr(start, '\n', size - pos);
        size_t length = nl ? (size_t)(nl - start) : size - pos;
        pos += length + (nl ? 1 : 0);
        if (!has_content(start, length)) continue;
        if (first) {  /* a header names the columns and is no row */
            first = 0;
            size_t i = 0;
            while (i < length && is_space(start[i])) i++;
            token t = {start + i, 0, 1};
            while (i < length && !is_space(start[i]) && start[i] != ',' && start[i] != '#') i++, t.length++;
            if (t.length && !starts_with_number(&t)) continue;
        }
        if (rows++ == limit) *line_over = line;
    }
    return rows;
}

size_t tg_centreline_rows_in(const char *text, size_t size)
{
    int line;
    return count_rows(text, size, (size_t)-1, &line);
}

static int parse_reserving(const char *text, size_t size, const char *name, size_t reserve, tg_centreline *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    parser p = {0};
    p.name = name;
    p.err = err;
    p.out = out;
    layout_clear(&p);
    err->message[0] = 0;
    if (size == 0) {
        p.line = 1;
        fail(&p, 1, "expected centreline rows, found an empty file");
        return -1;
    }
    /* The rows take their exact room at once: growing by doubling would
     * hold up to twice as much, and the old and the new block together for
     * a moment. A file over the row limit is stopped at its row. */
    if (reserve > TG_MAX_ROWS) reserve = TG_MAX_ROWS;
    if (reserve && grow((void **)&out->rows, &p.row_capacity, reserve, sizeof *out->rows) != 0) {
        p.line = 1;
        fail(&p, 1, "expected to find memory for %zu rows, found none", reserve);
        return -1;
    }
    if (parse_lines(&p, text, size) != 0) {
        tg_centreline_free(out);
        return -1;
    }
    out->has_angle = p.field_column[F_ANGLE] >= 0;
    out->has_minor = p.field_column[F_MINOR] >= 0;
    out->has_color = p.field_column[F_RED] >= 0;
    return 0;
}

int tg_centreline_parse(const char *text, size_t size, const char *name, tg_centreline *out, tg_error *err)
{
    return parse_reserving(text, size, name, tg_centreline_rows_in(text, size), out, err);
}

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
        int control = (ch < 32 && !is_space((char)ch) && ch != '\n') || ch == 127;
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

/* Reads a whole file of at most TG_MAX_FILE bytes into *text: where its size
 * can be told, into one block of that size; else in doubling blocks. */
static int read_file(const char *path, char **text, size_t *size, tg_error *err)
{
    char shown[400];  /* the name in messages, escaped as the parser's are */
    tg_escape_text(path, strlen(path), sizeof shown, shown, sizeof shown);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err->message, sizeof err->message, "%s: cannot open: %s", shown, strerror(errno));
        return -1;
    }
    /* A directory or unreadable device fails its first read. */
    if (getc(f) == EOF && ferror(f)) {
        snprintf(err->message, sizeof err->message, "%s: cannot read: %s", shown, strerror(errno));
        fclose(f);
        return -1;
    }
    /* Say at once when a file is over the limit (a 1 GB file of zeros is not
     * read first); where the size cannot be told, the read below checks. */
    long end = 0;
    if (fseek(f, 0, SEEK_END) == 0) {
        end = ftell(f);
        if (end > (long)TG_MAX_FILE) {
            snprintf(err->message, sizeof err->message, "%s:1:1: expected a file of at most %u MiB, found one of %ld MiB",
                     shown, TG_MAX_FILE >> 20, end >> 20);
            fclose(f);
            return -1;
        }
    }
    rewind(f);
    /* + 1: the end of the file shows as a short read */
    size_t cap = end > 0 ? (size_t)end + 1 : (size_t)1 << 16, n = 0, got;
    char *buf = malloc(cap);
    int probed = 0;
    while (buf && (got = fread(buf + n, 1, (probed || cap < TEXT_PROBE ? cap : TEXT_PROBE) - n, f)) > 0) {
        n += got;
        if (!probed && (n == TEXT_PROBE || n == cap)) {
            probed = 1;
            if (looks_binary(shown, buf, n, err)) {
                free(buf);
                fclose(f);
                return -1;
            }
        }
        if (n == cap) {
            if (cap > TG_MAX_FILE) {
                snprintf(err->message, sizeof err->message, "%s:1:1: expected a file of at most %u MiB, found a larger one",
                         shown, TG_MAX_FILE >> 20);
                free(buf);
                fclose(f);
                return -1;
            }
            size_t bigger_cap = cap * 2 > (size_t)TG_MAX_FILE + 1 ? (size_t)TG_MAX_FILE + 1 : cap * 2;
            char *bigger = realloc(buf, bigger_cap);
            if (!bigger) { free(buf); buf = NULL; break; }
            buf = bigger;
            cap = bigger_cap;
        }
    }
    int read_error = ferror(f);
    fclose(f);
    if (!buf || read_error) {
        snprintf(err->message, sizeof err->message, "%s: cannot read: %s", shown, buf ? strerror(errno) : "out of memory");
        free(buf);
        return -1;
    }
    if (!probed && looks_binary(shown, buf, n, err)) {
        free(buf);
        return -1;
    }
    *text = buf;
    *size = n;
    return 0;
}

int tg_centreline_parse_checked(const char *text, size_t size, const char *name, tg_rows_check check, void *self,
                                tg_centreline *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    int line_over;
    size_t rows = count_rows(text, size, TG_MAX_ROWS, &line_over);
    if (line_over) {  /* said before any row is stored */
        char shown[400];  /* the name escaped, as the parser's messages have it */
        tg_escape_text(name, strlen(name), sizeof shown, shown, sizeof shown);
        snprintf(err->message, sizeof err->message, "%s:%d:1: expected at most %u rows, found more", shown, line_over, TG_MAX_ROWS);
        return -1;
    }
    if (check && check(self, rows, err) != 0) return -1;
    return parse_reserving(text, size, name, rows, out, err);
}

int tg_centreline_load_checked(const char *path, tg_rows_check check, void *self, tg_centreline *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    char *text;
    size_t size;
    if (read_file(path, &text, &size, err) != 0) return -1;
    int rc = tg_centreline_parse_checked(text, size, path, check, self, out, err);
    free(text);
    return rc;
}

int tg_centreline_load(const char *path, tg_centreline *out, tg_error *err)
{
    return tg_centreline_load_checked(path, NULL, NULL, out, err);
}

void tg_centreline_free(tg_centreline *c)
{
    free(c->rows);
    free(c->paths);
    memset(c, 0, sizeof *c);
}

tg_bounds tg_centreline_bounds(const tg_centreline *c)
{
    tg_path all = {0, c->row_count};
    return tg_path_bounds(c, &all);
}

tg_bounds tg_path_bounds(const tg_centreline *c, const tg_path *path)
{
    tg_bounds b = {tg_v3(0, 0, 0), tg_v3(0, 0, 0)};
    for (size_t i = path->first; i < path->first + path->count; i++) {
        tg_vec3 p = tg_v3((float)c->rows[i].x, (float)c->rows[i].y, (float)c->rows[i].z);
        if (i == path->first) b.min = b.max = p;
        if (p.x < b.min.x) b.min.x = p.x;
        if (p.y < b.min.y) b.min.y = p.y;
        if (p.z < b.min.z) b.min.z = p.z;
        if (p.x > b.max.x) b.max.x = p.x;
        if (p.y > b.max.y) b.max.y = p.y;
        if (p.z > b.max.z) b.max.z = p.z;
    }
    return b;
}

double tg_path_length(const tg_centreline *c, const tg_path *p)
{
    double length = 0;
    for (size_t i = p->first + 1; i < p->first + p->count; i++) {
        double dx = c->rows[i].x - c->rows[i - 1].x, dy = c->rows[i].y - c->rows[i - 1].y,
               dz = c->rows[i].z - c->rows[i - 1].z;
        length += sqrt(dx * dx + dy * dy + dz * dz);
    }
    return length;
}
