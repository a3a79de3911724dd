/* What the parts of the VTK legacy reader share (vtk_legacy.c: the header,
 * points and cells; vtk_legacy_lexer.c: words, counts and values;
 * vtk_legacy_arrays.c: POINT_DATA and CELL_DATA). */
#ifndef TG_VTK_LEGACY_H
#define TG_VTK_LEGACY_H

#include "common.h"

typedef struct lexer {
    const unsigned char *d;
    size_t n, pos;
    const char *name;
    tg_error *err;
    int binary, version5;
    size_t header_end;      /* where the binary part of a BINARY file starts */
} lexer;

typedef struct token { const unsigned char *s; size_t n, pos; } token;

/* "FILE:LINE:COLUMN: ..." (or "FILE:byte N: ..." in a BINARY file's data) into lx->err; -1. */
int legacy_fail_at(lexer *lx, size_t pos, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* The next word; n == 0 at the end of the file. */
token legacy_next_word(lexer *lx);
int legacy_is(const token *t, const char *w);
/* "expected WHAT, found 'word'" at the word; -1. */
int legacy_expected(lexer *lx, const token *t, const char *what);
/* A whole number from 0 to max. */
int legacy_read_count(lexer *lx, const char *what, size_t max, size_t *out);
/* The end of a keyword line: the binary data starts after its newline. */
int legacy_end_line(lexer *lx);
int legacy_read_type(lexer *lx, value_kind *k);
/* count values of kind k (ASCII numbers or big-endian binary) into out
 * (NULL: read past them). `what` names them in messages. */
int legacy_read_values(lexer *lx, value_kind k, size_t count, double *out, const char *what);
int legacy_no_memory(lexer *lx);
/* A FIELD block's arrays: "NAME COMPONENTS TUPLES TYPE" and the values
 * (or NULL_ARRAY). `tuples` is the data's size (0 for the dataset's own
 * field data, which is read past). */
int legacy_read_field(lexer *lx, tg_polylines *pl, int cell, size_t tuples, int keep);
/* The attribute t of POINT_DATA (cell 0) or CELL_DATA (cell 1), of `tuples` tuples. */
int legacy_read_attribute(lexer *lx, tg_polylines *pl, int cell, size_t tuples, const token *t);

#endif
