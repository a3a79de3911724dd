/* The text centreline reader's parts, internal to src/model/. Each file
 * calls only those listed before it here, so that the parts stay layers:
 *   centreline.c    a parsed centreline's bounds, lengths and end
 *   parse_number.c  decimal numbers, exactly
 *   parse_lex.c     messages, lines, tokens, checked numbers
 *   parse_layout.c  which column holds what: the row's count or a header
 *   parse_rows.c    rows into paths
 *   parse.c         the line loop and the entry points of 3dgen/model.h
 *   load.c          files read whole, then parsed
 */
#ifndef TG_PARSE_H
#define TG_PARSE_H

#include <stddef.h>

#include "3dgen/model.h"

enum field { F_X, F_Y, F_Z, F_ANGLE, F_RADIUS, F_MAJOR, F_MINOR, F_RED, F_GREEN, F_BLUE, F_COUNT };

#define MAX_COLUMNS 64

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

/* parse_number.c */
int tg_number_parse(const token *t, double *value);  /* as tg_parse_decimal */
int tg_token_is_word(const token *t, const char *word);  /* [+-]word, any case */
/* A token that begins as a number does (a sign, a point, a digit; nan, inf). */
int tg_token_starts_number(const token *t);

/* parse_lex.c */
int tg_parse_fail(parser *p, int column, const char *fmt, ...);  /* fills p->err: -1 */
const char *tg_token_quoted(const token *t, char *buf, size_t size);  /* 'text', for messages */
int tg_is_space(char c);
int tg_check_text(parser *p, const char *s, size_t n);
int tg_check_spaces(parser *p, const char *s, size_t n);
int tg_tokenise(parser *p, const char *s, size_t n, token *tok, int *count);
int tg_check_separators(parser *p, const token *tok, int count);
int tg_number_token(parser *p, const token *t, double *v);

/* parse_layout.c */
void tg_layout_clear(parser *p);
/* The first line with content: a header or the first row's column count. */
int tg_layout_first_line(parser *p, const token *tok, int count);

/* parse_rows.c */
int tg_grow(void **array, size_t *capacity, size_t needed, size_t item);
int tg_close_path(parser *p);
int tg_add_row(parser *p, const token *tok, int count, size_t line_length);

#endif
