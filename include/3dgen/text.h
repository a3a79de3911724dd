/* 3dgen/text.h - quoting input text in messages, and reading decimal numbers
 * as centreline files write them. C standard library only; no globals. */
#ifndef TG_TEXT_H
#define TG_TEXT_H

#include <stddef.h>

/* Writes text[0..length) into buf for a message: printable ASCII and
 * printable UTF-8 as they are; control bytes, bytes that are not UTF-8 and
 * invisible characters (such as the non-breaking space) as \xHH per byte, so
 * a message never carries raw bytes to the terminal. At most max_chars
 * characters (an escaped byte counts as one), and what fits in size bytes;
 * "..." when shortened. Returns buf. */
const char *tg_escape_text(const char *text, size_t length, size_t max_chars, char *buf, size_t size);

/* The length of the UTF-8 sequence of two to four bytes at text (at most n
 * bytes) with its code point, or 0 if the bytes there are not one (overlong
 * forms, surrogates and code points past U+10FFFF are not). */
size_t tg_utf8_sequence(const char *text, size_t n, unsigned long *code);

/* The longest number a centreline file (or an option) may hold. */
#define TG_MAX_NUMBER 128

/* Reads text[0..length) as a decimal number: [+-]digits[.digits][e[+-]digits]
 * (digits on at least one side of the point; no hexadecimal, no inf or nan,
 * no spaces). 0 with *value set (infinite when beyond double's range), -1
 * if the text is not such a number, -2 if it is one longer than
 * TG_MAX_NUMBER characters. The same on every platform. */
int tg_parse_decimal(const char *text, size_t length, double *value);

#endif
