/* The small XML reader of xml.h: one pass over the bytes with a stack of
 * open elements, every element and attribute kept as offsets into them. */
#include "xml.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"

#define NO_ELEMENT UINT32_MAX
#define MAX_ATTRIBUTES 64  /* in one start tag; each new one is compared with the others */
#define MAX_NAME 1024      /* bytes in an element's or attribute's name */

int xml_fail(const xml_doc *x, size_t pos, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = text_fail_at(x->err, x->name, x->d, x->n, pos, fmt, ap);
    va_end(ap);
    return rc;
}

static int is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
static int is_name_start(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':'; }
static int is_name(unsigned char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

/* What is at pos, for "found ...": a quoted word, or the end of the file. */
static const char *found_at(const xml_doc *x, size_t pos, char *buf, size_t size)
{
    if (pos >= x->n) return "the end of the file";
    size_t k = 0;
    while (pos + k < x->n && k < 24 && !is_space(x->d[pos + k])) k++;
    return excerpt(x->d + pos, k ? k : 1, buf, size);
}

static size_t find(const xml_doc *x, size_t from, const char *s)
{
    size_t m = strlen(s);
    for (size_t i = from; i + m <= x->n; i++)
        if (x->d[i] == (unsigned char)s[0] && memcmp(x->d + i, s, m) == 0) return i;
    return XML_NONE;
}

static int grow(void **a, size_t *cap, size_t need, size_t item)
{
    if (need <= *cap) return 0;
    size_t n = *cap ? *cap * 2 : 256;
    while (n < need) n *= 2;
    void *p = realloc(*a, n * item);
    if (!p) return -1;
    *a = p;
    *cap = n;
    return 0;
}

/* The end of the name at p (p itself when there is none, or one longer
 * than MAX_NAME, which the callers' messages then refuse). */
static size_t name_end(const xml_doc *x, size_t p)
{
    size_t s = p;
    if (p >= x->n || !is_name_start(x->d[p])) return p;
    while (p < x->n && is_name(x->d[p])) p++;
    return p - s > MAX_NAME ? s : p;
}

/* One of the five predefined entities at p (section 4.6): its length, or 0. */
static size_t entity_length(const unsigned char *s, size_t n)
{
    static const char *const ENT[] = {"&lt;", "&gt;", "&amp;", "&quot;", "&apos;"};
    for (int i = 0; i < 5; i++) {
        size_t m = strlen(ENT[i]);
        if (m <= n && memcmp(s, ENT[i], m) == 0) return m;
    }
    return 0;
}

/* A quoted value from p (at the quote) to its closing quote; *end after it. */
static int read_value(const xml_doc *x, size_t p, xml_attribute *a, size_t *end)
{
    char q[40];
    if (p >= x->n || (x->d[p] != '"' && x->d[p] != '\''))
        return xml_fail(x, p, "expected a quoted attribute value, found %s", found_at(x, p, q, sizeof q));
    unsigned char quote = x->d[p];
    size_t i = p + 1;
    while (i < x->n && x->d[i] != quote) {
        if (x->d[i] == '<') return xml_fail(x, i, "expected the attribute value's closing quote before any '<', found '<'");
        size_t e = x->d[i] == '&' ? entity_length(x->d + i, x->n - i) : 1;
        if (!e) return xml_fail(x, i, "expected an entity (&lt; &gt; &amp; &quot; &apos;), found %s", found_at(x, i, q, sizeof q));
        i += e;
    }
    if (i >= x->n) return xml_fail(x, p, "expected the attribute value's closing quote, found the end of the file");
    a->value = (uint32_t)(p + 1);
    a->value_len = (uint32_t)(i - p - 1);
    *end = i + 1;
    return 0;
}

static int same_name(const xml_doc *x, const xml_attribute *a, const xml_attribute *b)
{
    return a->name_len == b->name_len && memcmp(x->d + a->name, x->d + b->name, a->name_len) == 0;
}

/* The attributes of a start tag, up to its '>' or '/>'. */
static int read_attributes(xml_doc *x, size_t *pos, xml_element *e, int *empty)
{
    size_t p = *pos;
    char q[40];
    e->attr_first = (uint32_t)x->attr_count;
    for (;;) {
        size_t before = p;
        while (p < x->n && is_space(x->d[p])) p++;
        if (p < x->n && x->d[p] == '>') break;
        if (p + 1 < x->n && x->d[p] == '/' && x->d[p + 1] == '>') {
            *empty = 1;
            p++;
            break;
        }
        size_t end = name_end(x, p);
        if (end == p || p == before) return xml_fail(x, p, "expected an attribute, '>' or '/>', found %s", found_at(x, p, q, sizeof q));
        if (e->attr_count == MAX_ATTRIBUTES) return xml_fail(x, p, "expected at most %d attributes in one element, found more", MAX_ATTRIBUTES);
        xml_attribute a = {(uint32_t)p, 0, 0, (uint16_t)(end - p)};
        p = end;
        while (p < x->n && is_space(x->d[p])) p++;
        if (p >= x->n || x->d[p] != '=') return xml_fail(x, p, "expected '=' after the attribute name, found %s", found_at(x, p, q, sizeof q));
        p++;
        while (p < x->n && is_space(x->d[p])) p++;
        if (read_value(x, p, &a, &p) != 0) return -1;
        for (size_t i = e->attr_first; i < x->attr_count; i++)
            if (same_name(x, &x->attrs[i], &a))
                return xml_fail(x, a.name, "expected each attribute once in an element, found a second %s", found_at(x, a.name, q, sizeof q));
        if (grow((void **)&x->attrs, &x->attr_cap, x->attr_count + 1, sizeof *x->attrs) != 0)
            return xml_fail(x, p, "expected to find memory for the attributes, found none");
        x->attrs[x->attr_count++] = a;
        e->attr_count++;
    }
    *pos = p + 1;
    return 0;
}

typedef struct open_list { size_t el[XML_MAX_DEPTH], last[XML_MAX_DEPTH], depth, top_last; } open_list;

/* A start tag at p: a new element, a child of the open one. */
static int start_tag(xml_doc *x, open_list *open, size_t *pos)
{
    size_t p = *pos, end = name_end(x, p + 1);
    char q[40];
    if (end == p + 1) return xml_fail(x, p, "expected an element name after '<', found %s", found_at(x, p + 1, q, sizeof q));
    if (open->depth == XML_MAX_DEPTH) return xml_fail(x, p, "expected elements nested at most %d deep, found deeper", XML_MAX_DEPTH);
    if (x->count == XML_MAX_ELEMENTS) return xml_fail(x, p, "expected at most %u elements, found more", XML_MAX_ELEMENTS);
    if (grow((void **)&x->el, &x->cap, x->count + 1, sizeof *x->el) != 0)
        return xml_fail(x, p, "expected to find memory for the elements, found none");
    xml_element e = {(uint32_t)p, 0, 0, NO_ELEMENT, NO_ELEMENT, (uint16_t)(end - p - 1)};
    int empty = 0;
    p = end;
    if (read_attributes(x, &p, &e, &empty) != 0) return -1;
    size_t k = x->count++;
    x->el[k] = e;
    size_t *last = open->depth ? &open->last[open->depth - 1] : &open->top_last;
    if (*last != XML_NONE) x->el[*last].next = (uint32_t)k;
    else if (open->depth) x->el[open->el[open->depth - 1]].first_child = (uint32_t)k;
    else x->first_top = k;
    *last = k;
    if (!empty) {
        open->el[open->depth] = k;
        open->last[open->depth++] = XML_NONE;
    }
    *pos = p;
    return 0;
}

static int end_tag(xml_doc *x, open_list *open, size_t *pos)
{
    size_t p = *pos, s = p + 2, e = name_end(x, s);
    char q[40], tag[48];
    if (!open->depth) return xml_fail(x, p, "expected no end tag outside the elements, found %s", found_at(x, p, q, sizeof q));
    size_t k = open->el[open->depth - 1];
    if (e - s != x->el[k].name_len || memcmp(x->d + s, x->d + x->el[k].pos + 1, e - s) != 0)
        return xml_fail(x, p, "expected </%s, found %s", xml_tag(x, k, tag, sizeof tag) + 1, found_at(x, p, q, sizeof q));
    while (e < x->n && is_space(x->d[e])) e++;
    if (e >= x->n || x->d[e] != '>') return xml_fail(x, e, "expected '>' closing the end tag, found %s", found_at(x, e, q, sizeof q));
    open->depth--;
    *pos = e + 1;
    return 0;
}

/* Text, a comment, a declaration or processing instruction, or a tag at p. */
static int read_item(xml_doc *x, open_list *open, size_t *pos)
{
    size_t p = *pos;
    char q[40];
    if (x->d[p] != '<') {
        while (p < x->n && x->d[p] != '<') {
            if (!is_space(x->d[p]) && !open->depth) return xml_fail(x, p, "expected an element, found text %s", found_at(x, p, q, sizeof q));
            p++;
        }
    } else if (p + 1 < x->n && x->d[p + 1] == '?') {
        size_t e = find(x, p + 2, "?>");
        if (e == XML_NONE) return xml_fail(x, p, "expected '?>' closing the declaration, found the end of the file");
        p = e + 2;
    } else if (p + 3 < x->n && memcmp(x->d + p, "<!--", 4) == 0) {
        size_t e = find(x, p + 4, "-->");
        if (e == XML_NONE) return xml_fail(x, p, "expected '-->' closing the comment, found the end of the file");
        p = e + 3;
    } else if (p + 1 < x->n && x->d[p + 1] == '!') {
        return xml_fail(x, p, "expected an element, found %s (no DTDs or CDATA sections in these files)", found_at(x, p, q, sizeof q));
    } else if (p + 1 < x->n && x->d[p + 1] == '/') {
        return end_tag(x, open, pos);
    } else {
        return start_tag(x, open, pos);
    }
    *pos = p;
    return 0;
}

int xml_parse(xml_doc *x, const unsigned char *data, size_t size, const char *name, tg_error *err)
{
    memset(x, 0, sizeof *x);
    x->d = data, x->n = size, x->name = name, x->err = err, x->first_top = XML_NONE;
    if (size > TG_MAX_FILE) return xml_fail(x, 0, "expected a file of at most %u MiB, found a larger one", TG_MAX_FILE >> 20);
    open_list open;
    open.depth = 0, open.top_last = XML_NONE;
    size_t p = size >= 3 && data[0] == 0xEF && data[1] == 0xBB && data[2] == 0xBF ? 3 : 0;
    while (p < size)
        if (read_item(x, &open, &p) != 0) return -1;
    char tag[48];
    if (open.depth) return xml_fail(x, size, "expected </%s, found the end of the file", xml_tag(x, open.el[open.depth - 1], tag, sizeof tag) + 1);
    if (x->first_top == XML_NONE) return xml_fail(x, size, "expected an element, found the end of the file");
    return 0;
}

void xml_free(xml_doc *x)
{
    free(x->el);
    free(x->attrs);
    x->el = NULL, x->attrs = NULL;
    x->count = x->attr_count = x->cap = x->attr_cap = 0;
}

int xml_is(const xml_doc *x, size_t k, const char *name)
{
    size_t m = strlen(name);
    return x->el[k].name_len == m && memcmp(x->d + x->el[k].pos + 1, name, m) == 0;
}

const char *xml_tag(const xml_doc *x, size_t k, char *buf, size_t size)
{
    int n = x->el[k].name_len < 40 ? (int)x->el[k].name_len : 40;
    snprintf(buf, size, "<%.*s>", n, (const char *)x->d + x->el[k].pos + 1);
    return buf;
}

size_t xml_child(const xml_doc *x, size_t parent, const char *name, size_t after)
{
    /* XML_NONE as 32 bits is NO_ELEMENT. */
    uint32_t c = after != XML_NONE ? x->el[after].next : parent == XML_NONE ? (uint32_t)x->first_top : x->el[parent].first_child;
    for (; c != NO_ELEMENT; c = x->el[c].next)
        if (!name || xml_is(x, c, name)) return c;
    return XML_NONE;
}

static const xml_attribute *find_attr(const xml_doc *x, size_t k, const char *name)
{
    size_t m = strlen(name);
    for (size_t i = x->el[k].attr_first; i < (size_t)x->el[k].attr_first + x->el[k].attr_count; i++)
        if (x->attrs[i].name_len == m && memcmp(x->d + x->attrs[i].name, name, m) == 0) return &x->attrs[i];
    return NULL;
}

int xml_attr(const xml_doc *x, size_t k, const char *name, char *buf, size_t size)
{
    static const char CHARS[] = "<>&\"'";
    const xml_attribute *a = find_attr(x, k, name);
    buf[0] = 0;
    if (!a) return -1;
    size_t o = 0, j = 0;
    while (j < a->value_len && o + 1 < size) {
        const unsigned char *s = x->d + a->value + j;
        size_t e = *s == '&' ? entity_length(s, a->value_len - j) : 0;
        /* The entities' second letters tell them apart: l, g, a(m), q, a(p). */
        buf[o++] = e ? CHARS[s[1] == 'l' ? 0 : s[1] == 'g' ? 1 : s[1] == 'q' ? 3 : s[2] == 'm' ? 2 : 4] : (char)*s;
        j += e ? e : 1;
    }
    buf[o] = 0;
    return j < a->value_len;
}

size_t xml_attr_pos(const xml_doc *x, size_t k, const char *name)
{
    const xml_attribute *a = find_attr(x, k, name);
    return a ? a->value : x->el[k].pos;
}

int xml_attr_number(const xml_doc *x, size_t k, const char *name, double *v)
{
    char text[TG_MAX_NUMBER + 2], tag[48], shown[64];
    int rc = xml_attr(x, k, name, text, sizeof text);
    if (rc < 0) return xml_fail(x, x->el[k].pos, "expected a number in attribute %s of %s, found no %s", name, xml_tag(x, k, tag, sizeof tag), name);
    if (rc > 0 || tg_parse_decimal(text, strlen(text), v) != 0 || !(*v >= -1.7e308 && *v <= 1.7e308))
        return xml_fail(x, xml_attr_pos(x, k, name), "expected a number in attribute %s of %s, found \"%s\"", name, xml_tag(x, k, tag, sizeof tag),
                        tg_escape_text(text, strlen(text), 40, shown, sizeof shown));
    return 0;
}

int xml_attr_count(const xml_doc *x, size_t k, const char *name, size_t max, size_t *v)
{
    char text[32], tag[48], shown[64];
    int rc = xml_attr(x, k, name, text, sizeof text);
    if (rc < 0) return xml_fail(x, x->el[k].pos, "expected attribute %s in %s, found none", name, xml_tag(x, k, tag, sizeof tag));
    size_t n = 0, i = 0;
    while (text[i] >= '0' && text[i] <= '9' && n <= max) n = n * 10 + (size_t)(text[i++] - '0');
    if (rc > 0 || i == 0 || text[i] || n > max)
        return xml_fail(x, xml_attr_pos(x, k, name), "expected %s from 0 to %zu in %s, found \"%s\"", name, max, xml_tag(x, k, tag, sizeof tag),
                        tg_escape_text(text, strlen(text), 40, shown, sizeof shown));
    *v = n;
    return 0;
}
