/* The text centreline reader's parts, internal to src/model/. Each file
 * calls only those listed before it here, so that the parts stay layers:
 *   centreline.c    a parsed centreline's bounds, lengths and end
 *   parse_number.c  decimal numbers, exactly
 *   parse_lex.c     messages, lines, tokens (CSV quotes), checked numbers
 *   parse_layout.c  which column holds what: the row's count or a header
 *   parse_rows.c    rows into paths: blank lines, path ids, VMTK's repeats and jumps
 *   parse.c         the line loop and the entry points of 3dgen/model.h
 *   load.c          files read whole, then parsed
 */
#ifndef TG_PARSE_H
#define TG_PARSE_H

#include <stddef.h>

#include "3dgen/model.h"

enum field { F_X, F_Y, F_Z, F_ANGLE, F_RADIUS, F_MAJOR, F_MINOR, F_RED, F_GREEN, F_BLUE, F_COUNT };

#define MAX_COLUMNS 64

/* A jump between consecutive centres of more than this many times the
 * larger of their radii starts a new path in a point-per-row export
 * (parse_rows.c): VMTK writes its centrelines one after the other, and the
 * next one starts at its own outlet, far from where the last one ended. */
#define JUMP_RADII 4

typedef struct token { const char *text; size_t length; int column; } token;

/* What started the path being read, for the message of a path of one row. */
typedef enum { BEGAN_BLANK, BEGAN_JUMP, BEGAN_PATH_ID, BEGAN_HEADER } path_began;

typedef struct parser {
    const char *name;
    tg_error *err;
    const tg_parse_options *opt;  /* never NULL */
    int line;
    int columns;            /* per data row, fixed by the header or the first row */
    int columns_line;       /* the line that fixed it */
    int field_column[F_COUNT];  /* token index of each field, or -1 */
    int path_column;        /* token index of opt->path_column, or -1 */
    /* A header as VMTK's .dat writer or ParaView's CSV export writes it: one
     * row per point of the data set, its centrelines one after the other. */
    int point_dump;
    token header[MAX_COLUMNS];  /* the header's tokens (header_count 0: none) */
    int header_count;
    token path_id;          /* the path column's text in the path being read */
    path_began began;
    size_t repeats;         /* rows dropped as repeating the previous centre */
    int repeat_line, repeat_column;  /* the first of them */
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
void tg_parse_warning(parser *p, int line, int column, const char *fmt, ...);  /* to opt->warn, if any */
const char *tg_token_quoted(const token *t, char *buf, size_t size);  /* 'text', for messages */
int tg_is_space(char c);
int tg_check_text(parser *p, const char *s, size_t n);
int tg_check_spaces(parser *p, const char *s, size_t n);
size_t tg_comment_start(const char *s, size_t n);  /* the '#' outside quotes, or n */
int tg_tokenise(parser *p, const char *s, size_t n, token *tok, int *count);
int tg_check_separators(parser *p, const token *tok, int count);
int tg_number_token(parser *p, const token *t, double *v);
/* A header name's text: a quoted one without its quotes. */
token tg_token_name(const token *t);

/* parse_layout.c */
void tg_layout_clear(parser *p);
/* The first line with content: a header or the first row's column count. */
int tg_layout_first_line(parser *p, const token *tok, int count);
int tg_is_header_again(const parser *p, const token *tok, int count);

/* parse_rows.c */
int tg_grow(void **array, size_t *capacity, size_t needed, size_t item);
int tg_close_path(parser *p, path_began next);
int tg_add_row(parser *p, const token *tok, int count, size_t line_length);

#endif
