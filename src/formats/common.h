/* What the readers of src/formats/ share: numbers in binary, messages, limits. */
#ifndef TG_FORMATS_COMMON_H
#define TG_FORMATS_COMMON_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include "3dgen/polylines.h"

/* Counts above these are refused before anything is allocated. */
#define TG_FORMAT_MAX_POINTS TG_MAX_ROWS
#define TG_FORMAT_MAX_CELLS TG_MAX_ROWS
#define TG_FORMAT_MAX_IDS (4u * TG_MAX_ROWS)
#define TG_FORMAT_MAX_COMPONENTS 64

typedef enum { K_U8, K_I8, K_U16, K_I16, K_U32, K_I32, K_U64, K_I64, K_F32, K_F64 } value_kind;

int kind_size(value_kind k);
/* One value of kind k at p, in big- or little-endian byte order. */
double decode_value(const unsigned char *p, value_kind k, int big_endian);
/* "FILE: " then the message, into err; returns -1. */
int format_fail(tg_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* "NAME:LINE:COLUMN: " of byte pos of the text d of n bytes, then the
 * message, into err; returns -1. Each text reader's *_fail is this. */
int text_fail_at(tg_error *err, const char *name, const unsigned char *d, size_t n, size_t pos, const char *fmt, va_list ap);
/* The line and column (both from 1) of byte pos of text s of n bytes. */
void text_position(const unsigned char *s, size_t n, size_t pos, size_t *line, size_t *column);
/* A short quoted excerpt of bytes for a message: 'abc' or 'abcdef...'. */
const char *excerpt(const unsigned char *s, size_t n, char *buf, size_t size);
/* Decimal text to double (strtod on a bounded copy); 0 when it is a whole number token. */
int text_number(const unsigned char *s, size_t n, double *v);
/* A whole number a 64-bit integer can hold (no conversion out of range). */
int is_whole(double v);
/* Keeps only the line cells' tuples [first, first + count) of every cell array. */
int slice_cell_arrays(tg_polylines *pl, size_t first, size_t count);

#endif
