/* The text reader's lexical level (parse.h): messages, the bytes of a line,
 * its tokens and the numbers in them. */
#include "parse.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "3dgen/text.h"

/* "NAME:LINE:COLUMN: " into buf, the name escaped as quoted text is
 * (tg_escape_text); the length written, or size when it did not fit. */
static size_t location(char *buf, size_t size, const char *name, int line, int column)
{
    char shown[400];
    tg_escape_text(name, strlen(name), sizeof shown, shown, sizeof shown);
    int n = snprintf(buf, size, "%s:%d:%d: ", shown, line, column);
    return n >= 0 && (size_t)n < size ? (size_t)n : size;
}

int tg_parse_fail(parser *p, int column, const char *fmt, ...)
{
    char *m = p->err->message;
    size_t n = location(m, sizeof p->err->message, p->name, p->line, column);
    va_list ap;
    va_start(ap, fmt);
    if (n < sizeof p->err->message) vsnprintf(m + n, sizeof p->err->message - n, fmt, ap);
    va_end(ap);
    return -1;
}

/* The library prints nothing: a warning goes to the caller's function, in
 * the errors' form with "warning: " after the place. */
void tg_parse_warning(parser *p, int line, int column, const char *fmt, ...)
{
    if (!p->opt->warn) return;
    char m[sizeof p->err->message];
    size_t n = location(m, sizeof m, p->name, line, column);
    int w = n < sizeof m ? snprintf(m + n, sizeof m - n, "warning: ") : 0;
    n += w > 0 ? (size_t)w : 0;
    va_list ap;
    va_start(ap, fmt);
    if (n < sizeof m) vsnprintf(m + n, sizeof m - n, fmt, ap);
    va_end(ap);
    p->opt->warn(p->opt->warn_self, m);
}

/* A token quoted for a message, shortened if long, with any byte that would
 * not show as itself escaped (tg_escape_text). */
const char *tg_token_quoted(const token *t, char *buf, size_t size)
{
    buf[0] = '\'';
    tg_escape_text(t->text, t->length, 24, buf + 1, size - 2);
    strcat(buf, "'");
    return buf;
}

int tg_is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/* ---- the bytes of a line ---- */

/* The bytes of a line of n bytes (a long one's first TG_MAX_LINE + 1, so
 * that a file with old Mac line endings, one long line, is named as such). */
int tg_check_text(parser *p, const char *s, size_t n)
{
    size_t scan = n > TG_MAX_LINE ? TG_MAX_LINE + 1 : n;
    for (size_t i = 0; i < scan; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == '\r' && i + 1 < n)  /* a CR is white space only at the end of a line */
            return tg_parse_fail(p, (int)i + 1, "expected LF or CRLF line endings, found CR alone");
        if (ch < 32 && !tg_is_space((char)ch))
            return tg_parse_fail(p, (int)i + 1, "expected text, found binary data (byte 0x%02x)", ch);
    }
    return 0;
}

/* Non-breaking spaces between values (pasted from a word processor or a web
 * page) look like spaces but are not separators: named, not quoted. */
int tg_check_spaces(parser *p, const char *s, size_t n)
{
    for (size_t i = 0; i < n;) {
        unsigned long code = 0;
        size_t len = (unsigned char)s[i] >= 0x80 ? tg_utf8_sequence(s + i, n - i, &code) : 0;
        if (len && code == 0xA0)
            return tg_parse_fail(p, (int)i + 1, "expected white space or a comma, found a non-breaking space (UTF-8 C2 A0)");
        if (!len && (unsigned char)s[i] == 0xA0)
            return tg_parse_fail(p, (int)i + 1, "expected white space or a comma, found a non-breaking space (Latin-1 byte A0)");
        i += len ? len : 1;
    }
    return 0;
}

/* ---- tokens ---- */

/* A field quoted as CSV quotes it (RFC 4180 section 2, rules 5 to 7:
 * "Points:0", "Radius (mm)", "a ""b"""): its length from the opening quote
 * at s[i] to just past the closing one, or 0 if the line ends first. */
static size_t quoted_length(const char *s, size_t n, size_t i)
{
    for (size_t k = i + 1; k < n; k++) {
        if (s[k] != '"') continue;
        if (k + 1 < n && s[k + 1] == '"') {
            k++;  /* a doubled quote stands for one */
            continue;
        }
        return k + 1 - i;
    }
    return 0;
}

/* A quote opens a field only where a field starts, so that a '#' inside
 * "Point #" is no comment. */
size_t tg_comment_start(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '#') return i;
        if (s[i] == '"' && (i == 0 || tg_is_space(s[i - 1]) || s[i - 1] == ',')) {
            size_t len = quoted_length(s, n, i);
            if (len == 0) return n;  /* the tokeniser names the open quote */
            i += len - 1;
        }
    }
    return n;
}

/* Past the quoted field at s[*i], which must end at a separator. */
static int skip_quoted(parser *p, const char *s, size_t n, size_t *i)
{
    size_t len = quoted_length(s, n, *i), end = *i + len;
    char q[40];
    if (len == 0)
        return tg_parse_fail(p, (int)n + 1, "expected a closing quote for the one at column %zu, found the end of the line", *i + 1);
    if (end < n && !tg_is_space(s[end]) && s[end] != ',') {
        token rest = {s + end, 0, (int)end + 1};
        while (end + rest.length < n && !tg_is_space(s[end + rest.length]) && s[end + rest.length] != ',') rest.length++;
        return tg_parse_fail(p, rest.column, "expected a comma or white space after the closing quote, found %s",
                             tg_token_quoted(&rest, q, sizeof q));
    }
    *i = end;
    return 0;
}

/* Splits a line (comment removed) at white space and commas. */
int tg_tokenise(parser *p, const char *s, size_t n, token *tok, int *count)
{
    size_t i = 0;
    int k = 0, after_comma = 0;
    for (;;) {
        while (i < n && tg_is_space(s[i])) i++;
        if (i == n) break;
        if (s[i] == ',') {
            if (k == 0 || after_comma) return tg_parse_fail(p, (int)i + 1, "expected a number, found an empty field");
            after_comma = 1;
            i++;
            continue;
        }
        if (k == MAX_COLUMNS) return tg_parse_fail(p, (int)i + 1, "expected at most %d columns, found more", MAX_COLUMNS);
        tok[k].text = s + i;
        tok[k].column = (int)i + 1;
        if (s[i] == '"') {
            if (skip_quoted(p, s, n, &i) != 0) return -1;
        } else {
            while (i < n && !tg_is_space(s[i]) && s[i] != ',') i++;
        }
        tok[k].length = (size_t)(s + i - tok[k].text);
        k++;
        after_comma = 0;
    }
    if (after_comma) return tg_parse_fail(p, (int)n + 1, "expected a number after the comma, found the end of the line");
    *count = k;
    return 0;
}

token tg_token_name(const token *t)
{
    token name = *t;
    if (t->length >= 2 && t->text[0] == '"' && t->text[t->length - 1] == '"')
        name.text++, name.length -= 2;
    return name;
}

/* ---- numbers ---- */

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
    return tg_parse_fail(p, t->column + (int)k, "expected white space or a comma between numbers, found '%c'", t->text[k]);
}

/* Before a row's column count is judged: "0;0;0;0.5" is one bad number,
 * not a row of one column. */
int tg_check_separators(parser *p, const token *tok, int count)
{
    for (int i = 0; i < count; i++) {
        size_t k = foreign_separator(&tok[i]);
        if (k) return separator_error(p, &tok[i], k);
    }
    return 0;
}

int tg_number_token(parser *p, const token *t, double *v)
{
    char q[40];
    int rc = tg_number_parse(t, v);
    if (rc == 0 && *v - *v == 0.0) return 0;
    if (rc == -2)
        return tg_parse_fail(p, t->column, "expected a number of at most %d characters, found one of %zu", TG_MAX_NUMBER, t->length);
    if (tg_token_is_word(t, "nan") || tg_token_is_word(t, "inf") || tg_token_is_word(t, "infinity") || rc == 0)
        return tg_parse_fail(p, t->column, "expected a finite number, found %s", tg_token_quoted(t, q, sizeof q));
    if (t->length == 0) return tg_parse_fail(p, t->column, "expected a number, found an empty field");
    size_t k = foreign_separator(t);
    if (k) return separator_error(p, t, k);
    return tg_parse_fail(p, t->column, "expected a number, found %s", tg_token_quoted(t, q, sizeof q));
}
