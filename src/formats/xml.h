/* A small XML reader for the readers of other programs' XML files
 * (SimVascular's .pth and .ctgr): the whole document into a tree of
 * elements and their attributes, as byte ranges of the file.
 *
 * What it takes is XML 1.0's plain part (section 2 and 3 of the W3C
 * Recommendation): elements, attributes in single or double quotes, text,
 * comments, processing instructions and the <?xml?> declaration; any number
 * of top-level elements (SimVascular writes <format/> then <path>). It
 * refuses DTDs, CDATA sections and entities beyond the five predefined ones
 * (section 4.6), none of which these files use. Text is read past. Offsets
 * are 32-bit, so a document is at most TG_MAX_FILE bytes. */
#ifndef TG_FORMATS_XML_H
#define TG_FORMATS_XML_H

#include <stddef.h>
#include <stdint.h>

#include "common.h"

#define XML_NONE ((size_t)-1)
#define XML_MAX_DEPTH 64
/* Elements in one document: four per SimVascular path point at the most
 * points a file may hold. */
#define XML_MAX_ELEMENTS TG_FORMAT_MAX_IDS

typedef struct xml_attribute { uint32_t name, value, value_len; uint16_t name_len; } xml_attribute;

typedef struct xml_element {
    uint32_t pos;                  /* the '<' */
    uint32_t attr_first, attr_count;
    uint32_t first_child, next;    /* UINT32_MAX: none */
    uint16_t name_len;             /* the name starts at pos + 1 */
} xml_element;

typedef struct xml_doc {
    const unsigned char *d;
    size_t n;
    const char *name;              /* the file, for messages */
    tg_error *err;
    xml_element *el;
    size_t count, cap;
    xml_attribute *attrs;
    size_t attr_count, attr_cap;
    size_t first_top;              /* the first top-level element (XML_NONE: none) */
} xml_doc;

/* Reads data[0..size) into x; 0, or -1 with err naming FILE:LINE:COLUMN.
 * xml_free(x) in either case. */
int xml_parse(xml_doc *x, const unsigned char *data, size_t size, const char *name, tg_error *err);
void xml_free(xml_doc *x);

/* "FILE:LINE:COLUMN: " and the message for byte pos; returns -1. */
int xml_fail(const xml_doc *x, size_t pos, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Whether element k is named `name`. */
int xml_is(const xml_doc *x, size_t k, const char *name);
/* "<name>" of element k, shortened to fit, for messages. */
const char *xml_tag(const xml_doc *x, size_t k, char *buf, size_t size);
/* The next child of `parent` (XML_NONE: the top level) named `name` (NULL:
 * any), after `after` (XML_NONE: from the first). */
size_t xml_child(const xml_doc *x, size_t parent, const char *name, size_t after);
/* Attribute `name` of element k, the five entities decoded, into buf; 0,
 * -1 if k has no such attribute (buf ""), 1 if the value was cut short to
 * fit in buf. */
int xml_attr(const xml_doc *x, size_t k, const char *name, char *buf, size_t size);
/* Where attribute `name`'s value starts (the element's '<' without it). */
size_t xml_attr_pos(const xml_doc *x, size_t k, const char *name);
/* Attribute `name` of element k as a finite decimal number (3dgen/text.h's
 * reading): 0, or -1 with a message naming the attribute. */
int xml_attr_number(const xml_doc *x, size_t k, const char *name, double *v);
/* The same for a whole number from 0 to max. */
int xml_attr_count(const xml_doc *x, size_t k, const char *name, size_t max, size_t *v);

#endif
