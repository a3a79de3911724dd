/* Reading centreline files, strictly.
 *
 * Formats (thesis Tables 4.1 and 5.1, and two for general 3D paths):
 *   8 columns  x y z angle radius r g b
 *   9 columns  x y z angle major minor r g b
 *   4 columns  x y z radius
 *   7 columns  x y z radius r g b
 * or any columns named by a header line (Appendix B starts with
 * "X Y Z Angle Radius Red Green Blue"), names quoted or not: VMTK's .dat
 * centrelines ("X Y Z MaximumInscribedSphereRadius ...") and ParaView's
 * CSV ("Points:0","Points:1","Points:2"). Separators are white space or
 * commas, '#' starts a comment, and a blank line, a repeated header or a
 * new value in the path column ends one path and starts the next
 * (docs/formats.md).
 *
 * Every problem is reported as "FILE:LINE:COLUMN: expected ..., found ..."
 * and nothing half-built is returned. One pass, O(n) time and memory. The
 * parts are in parse.h.
 */
#include "parse.h"

#include <stdio.h>
#include <string.h>

#include "3dgen/text.h"

static int content_line(parser *p, const token *tok, int count, size_t length)
{
    if (p->columns == 0) {  /* the first line with content fixes the layout */
        int header = !tg_token_starts_number(&tok[0]);
        if (tg_layout_first_line(p, tok, count) != 0) return -1;
        if (header) return 0;
    } else if (tg_is_header_again(p, tok, count)) {
        return tg_close_path(p, BEGAN_HEADER);  /* files joined end to end */
    }
    return tg_add_row(p, tok, count, length);
}

/* A UTF-16 file is named as such; a UTF-8 byte order mark is skipped.
 * Where the text starts (-1 after an error). */
static long text_start(parser *p, const char *text, size_t size)
{
    p->line = 1;  /* for the checks of the first bytes */
    if (size >= 2 && ((unsigned char)text[0] == 0xFF && (unsigned char)text[1] == 0xFE))
        return tg_parse_fail(p, 1, "expected ASCII or UTF-8 text, found UTF-16 (byte order mark FF FE)");
    if (size >= 2 && ((unsigned char)text[0] == 0xFE && (unsigned char)text[1] == 0xFF))
        return tg_parse_fail(p, 1, "expected ASCII or UTF-8 text, found UTF-16 (byte order mark FE FF)");
    p->line = 0;
    return size >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
}

static int one_line(parser *p, const char *start, size_t length, token *tok)
{
    if (tg_check_text(p, start, length) != 0) return -1;
    if (length > TG_MAX_LINE)
        return tg_parse_fail(p, 1, "expected a line of at most %d bytes, found one of %zu bytes", TG_MAX_LINE, length);
    size_t content = tg_comment_start(start, length);
    if (tg_check_spaces(p, start, content) != 0) return -1;
    int count = 0;
    if (tg_tokenise(p, start, content, tok, &count) != 0) return -1;
    if (count == 0) {
        int comment = content < length;  /* a blank line (not a comment) ends a path */
        return comment ? 0 : tg_close_path(p, BEGAN_BLANK);
    }
    return content_line(p, tok, count, content);
}

/* After the last line: the last path, and the rows dropped, said once. */
static int finish(parser *p)
{
    if (tg_close_path(p, BEGAN_BLANK) != 0) return -1;
    if (p->out->path_count == 0) {
        p->line = p->line ? p->line : 1;
        return tg_parse_fail(p, 1, "expected centreline rows, found %s", p->columns ? "a header and no rows" : "none");
    }
    if (p->repeats)
        tg_parse_warning(p, p->repeat_line, p->repeat_column,
                         "dropped %zu row%s repeating the previous row's centre, the first on line %d", p->repeats,
                         p->repeats == 1 ? "" : "s", p->repeat_line);
    return 0;
}

static int parse_lines(parser *p, const char *text, size_t size)
{
    long first = text_start(p, text, size);
    if (first < 0) return -1;
    token tok[MAX_COLUMNS];
    for (size_t pos = (size_t)first; pos < size;) {
        p->line++;
        const char *start = text + pos;
        const char *nl = memchr(start, '\n', size - pos);
        size_t length = nl ? (size_t)(nl - start) : size - pos;
        pos += length + (nl ? 1 : 0);
        if (one_line(p, start, length, tok) != 0) return -1;
    }
    return finish(p);
}

/* Content lines hold a row or the header: any but the blank and the
 * comment lines. */
static int has_content(const char *s, size_t n)
{
    size_t i = 0;
    while (i < n && tg_is_space(s[i])) i++;
    return i < n && s[i] != '#';
}

/* Whether a content line is a header (the first, or one repeated): its
 * first token does not begin as a number (nor does that of a line in
 * error, which the parse reports). */
static int starts_as_header(const char *s, size_t n)
{
    size_t i = 0;
    while (i < n && tg_is_space(s[i])) i++;
    token t = {s + i, 0, 1};
    while (i < n && !tg_is_space(s[i]) && s[i] != ',' && s[i] != '#') i++, t.length++;
    return t.length && !tg_token_starts_number(&t);
}

/* The rows of a valid file, at most (a VMTK file's repeated centres are
 * dropped), and the line of the row after the first `limit` (0 if there is
 * none). A UTF-8 byte order mark is skipped, as the parse skips it
 * (text_start): counted with it, a first line of numbers looked like a
 * header (found by fuzz_parse). */
static size_t count_rows(const char *text, size_t size, size_t limit, int *line_over)
{
    size_t rows = 0, pos = size >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
    int line = 0;
    *line_over = 0;
    while (pos < size) {
        line++;
        const char *start = text + pos;
        const char *nl = memchr(start, '\n', size - pos);
        size_t length = nl ? (size_t)(nl - start) : size - pos;
        pos += length + (nl ? 1 : 0);
        if (!has_content(start, length) || starts_as_header(start, length)) continue;
        if (rows++ == limit) *line_over = line;
    }
    return rows;
}

size_t tg_centreline_rows_in(const char *text, size_t size)
{
    int line;
    return count_rows(text, size, (size_t)-1, &line);
}

static int parse_reserving(const char *text, size_t size, const char *name, const tg_parse_options *opt, size_t reserve,
                           tg_centreline *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    parser p = {.name = name, .err = err, .opt = opt, .path_column = -1, .began = BEGAN_BLANK, .out = out};
    tg_layout_clear(&p);
    err->message[0] = 0;
    if (size == 0) {
        p.line = 1;
        return tg_parse_fail(&p, 1, "expected centreline rows, found an empty file");
    }
    /* The rows take their exact room at once: growing by doubling would
     * hold up to twice as much, and the old and the new block together for
     * a moment. A file over the row limit is stopped at its row. */
    if (reserve > TG_MAX_ROWS) reserve = TG_MAX_ROWS;
    if (reserve && tg_grow((void **)&out->rows, &p.row_capacity, reserve, sizeof *out->rows) != 0) {
        p.line = 1;
        return tg_parse_fail(&p, 1, "expected to find memory for %zu rows, found none", reserve);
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

static const tg_parse_options NO_OPTIONS = {0};

int tg_centreline_parse(const char *text, size_t size, const char *name, tg_centreline *out, tg_error *err)
{
    return parse_reserving(text, size, name, &NO_OPTIONS, tg_centreline_rows_in(text, size), out, err);
}

int tg_centreline_parse_with(const char *text, size_t size, const char *name, const tg_parse_options *opt, tg_centreline *out,
                             tg_error *err)
{
    memset(out, 0, sizeof *out);
    if (!opt) opt = &NO_OPTIONS;
    int line_over;
    size_t rows = count_rows(text, size, TG_MAX_ROWS, &line_over);
    if (line_over) {  /* said before any row is stored */
        char shown[400];  /* the name escaped, as the parser's messages have it */
        tg_escape_text(name, strlen(name), sizeof shown, shown, sizeof shown);
        snprintf(err->message, sizeof err->message, "%s:%d:1: expected at most %u rows, found more", shown, line_over, TG_MAX_ROWS);
        return -1;
    }
    if (opt->check && opt->check(opt->check_self, rows, err) != 0) return -1;
    return parse_reserving(text, size, name, opt, rows, out, err);
}

int tg_centreline_parse_checked(const char *text, size_t size, const char *name, tg_rows_check check, void *self,
                                tg_centreline *out, tg_error *err)
{
    tg_parse_options opt = {.check = check, .check_self = self};
    return tg_centreline_parse_with(text, size, name, &opt, out, err);
}
