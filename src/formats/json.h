/* A small JSON reader (RFC 8259) for the readers of other programs' JSON
 * files (3D Slicer's .mrk.json): the whole text into a tree of values kept
 * as byte ranges of it. Strict: no comments, no trailing commas, no NaN or
 * Infinity, strings in UTF-8 with their escapes checked (section 7), numbers
 * in the grammar of section 6 and within double's range. Offsets are 32-bit,
 * so a text is at most TG_MAX_FILE bytes. */
#ifndef TG_FORMATS_JSON_H
#define TG_FORMATS_JSON_H

#include <stddef.h>
#include <stdint.h>

#include "common.h"

#define JSON_NONE ((size_t)-1)
#define JSON_MAX_DEPTH 64
#define JSON_MAX_VALUES TG_FORMAT_MAX_IDS

/* A value: its kind is its first byte ('{', '[', '"', 't', 'f', 'n', or a
 * number's). An object's children are its names and values in turn. */
typedef struct json_value { uint32_t pos, end, first_child, next; } json_value;

typedef struct json_doc {
    const unsigned char *d;
    size_t n;
    const char *name;          /* the file, for messages */
    tg_error *err;
    json_value *v;             /* v[0] is the top value */
    size_t count, cap;
} json_doc;

/* Reads data[0..size) into j; 0, or -1 with err naming FILE:LINE:COLUMN.
 * json_free(j) in either case. */
int json_parse(json_doc *j, const unsigned char *data, size_t size, const char *name, tg_error *err);
void json_free(json_doc *j);

/* "FILE:LINE:COLUMN: " and the message for byte pos; returns -1. */
int json_fail(const json_doc *j, size_t pos, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* The kind of value k: '{', '[', '"', 't', 'f', 'n' or '0' (a number). */
char json_kind(const json_doc *j, size_t k);
/* "an object", "an array", "a string", "a number", "true", "false", "null". */
const char *json_kind_name(char kind);
/* Where value k starts in the text. */
size_t json_pos(const json_doc *j, size_t k);
/* The member `key` of object k: *out is its value (JSON_NONE if there is
 * none); -1 with a message if the object names it twice. */
int json_member(const json_doc *j, size_t k, const char *key, size_t *out);
/* The elements of array k: the first (JSON_NONE: none), then the next. */
size_t json_first(const json_doc *j, size_t k);
size_t json_next(const json_doc *j, size_t k);
size_t json_length(const json_doc *j, size_t k);
/* String k with its escapes decoded (UTF-8) into buf; 0, or 1 if it was cut
 * short to fit in buf. */
int json_string(const json_doc *j, size_t k, char *buf, size_t size);
/* Number k (its grammar was checked when read). */
double json_number(const json_doc *j, size_t k);
/* A quoted excerpt of value k's text, for messages. */
const char *json_excerpt(const json_doc *j, size_t k, char *buf, size_t size);

#endif
