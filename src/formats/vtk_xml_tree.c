/* vtk_xml_tree.c: the XML of VTK XML files: a small reader for VTK's restricted form
 * (elements, attributes, text, comments and the <?xml?> declaration; no
 * DTD, and no entities beyond &lt; &gt; &amp; &quot; &apos;) into a tree of
 * byte ranges of the file. The appended section is not XML: its raw bytes
 * run from the '_' to the last </AppendedData>. */
#include "vtk_xml.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DEPTH 64

int vtkx_fail_text(xml *x, size_t pos, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = text_fail_at(x->err, x->name, x->d, x->n, pos, fmt, ap);
    va_end(ap);
    return rc;
}

int vtkx_fail_byte(xml *x, size_t pos, const char *fmt, ...)
{
    char what[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return format_fail(x->err, "%s:byte %zu: %s", x->name, pos, what);
}

int vtkx_no_memory(xml *x, size_t pos) { return vtkx_fail_text(x, pos, "expected to find memory for the data, found none"); }

static int grow(void **a, size_t *cap, size_t need, size_t item)
{
    if (need <= *cap) return 0;
    size_t n = *cap ? *cap * 2 : 64;
    while (n < need) n *= 2;
    void *p = realloc(*a, n * item);
    if (!p) return -1;
    *a = p;
    *cap = n;
    return 0;
}

/* ---- the XML ---- */

int vtkx_is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
static int is_name(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' || c == '-' || c == '.'; }

static const char *found_at(xml *x, size_t pos, char *buf, size_t size)
{
    if (pos >= x->n) return "the end of the file";
    size_t k = 0;
    while (pos + k < x->n && k < 24 && !vtkx_is_space(x->d[pos + k])) k++;
    return excerpt(x->d + pos, k ? k : 1, buf, size);
}

static size_t find(xml *x, size_t from, const char *s)
{
    size_t m = strlen(s);
    for (size_t i = from; i + m <= x->n; i++)
        if (x->d[i] == (unsigned char)s[0] && memcmp(x->d + i, s, m) == 0) return i;
    return NONE;
}

int vtkx_name_is(xml *x, size_t at, size_t len, const char *s) { return len == strlen(s) && memcmp(x->d + at, s, len) == 0; }

/* The attributes of a start tag up to its '>' or '/>'. */
static int read_attributes(xml *x, size_t *pos, xnode *node, int *empty)
{
    size_t p = *pos;
    node->attr_first = x->attr_count;
    for (;;) {
        size_t before = p;
        while (p < x->n && vtkx_is_space(x->d[p])) p++;
        if (p < x->n && x->d[p] == '>') break;
        if (p + 1 < x->n && x->d[p] == '/' && x->d[p + 1] == '>') {
            *empty = 1;
            p++;
            break;
        }
        char q[40];
        if (p >= x->n || !is_name(x->d[p]) || p == before)
            return vtkx_fail_text(x, p, "expected an attribute, '>' or '/>', found %s", found_at(x, p, q, sizeof q));
        xattr a = {p, 0, 0, 0};
        while (p < x->n && is_name(x->d[p])) p++;
        a.name_len = p - a.name;
        while (p < x->n && vtkx_is_space(x->d[p])) p++;
        if (p >= x->n || x->d[p] != '=') return vtkx_fail_text(x, p, "expected '=' after the attribute name, found %s", found_at(x, p, q, sizeof q));
        p++;
        while (p < x->n && vtkx_is_space(x->d[p])) p++;
        if (p >= x->n || (x->d[p] != '"' && x->d[p] != '\''))
            return vtkx_fail_text(x, p, "expected a quoted attribute value, found %s", found_at(x, p, q, sizeof q));
        unsigned char quote = x->d[p++];
        a.value = p;
        while (p < x->n && x->d[p] != quote && x->d[p] != '<') p++;
        if (p >= x->n || x->d[p] != quote) return vtkx_fail_text(x, a.value - 1, "expected the attribute value's closing quote, found none");
        a.value_len = p - a.value;
        p++;
        if (grow((void **)&x->attrs, &x->attr_cap, x->attr_count + 1, sizeof *x->attrs) != 0) return vtkx_no_memory(x, p);
        x->attrs[x->attr_count++] = a;
        node->attr_count++;
    }
    *pos = p + 1;
    return 0;
}

/* The value of attribute `name` of node k, entities decoded; 0 if present. */
int vtkx_attr(xml *x, size_t k, const char *name, char *buf, size_t size)
{
    const xnode *nd = &x->nodes[k];
    for (size_t i = nd->attr_first; i < nd->attr_first + nd->attr_count; i++) {
        const xattr *a = &x->attrs[i];
        if (!vtkx_name_is(x, a->name, a->name_len, name)) continue;
        static const struct { const char *ent; char c; } ENT[] = {{"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
        size_t o = 0;
        for (size_t j = 0; j < a->value_len && o + 1 < size;) {
            const unsigned char *s = x->d + a->value + j;
            size_t e = 0;
            if (*s == '&')
                for (size_t t = 0; t < 5 && !e; t++)
                    if (j + strlen(ENT[t].ent) <= a->value_len && memcmp(s, ENT[t].ent, strlen(ENT[t].ent)) == 0) e = t + 1;
            if (e) buf[o++] = ENT[e - 1].c, j += strlen(ENT[e - 1].ent);
            else buf[o++] = (char)*s, j++;
        }
        buf[o] = 0;
        return 0;
    }
    buf[0] = 0;
    return -1;
}

size_t vtkx_attr_pos(xml *x, size_t k, const char *name)
{
    const xnode *nd = &x->nodes[k];
    for (size_t i = nd->attr_first; i < nd->attr_first + nd->attr_count; i++)
        if (vtkx_name_is(x, x->attrs[i].name, x->attrs[i].name_len, name)) return x->attrs[i].value;
    return nd->pos;
}

/* <AppendedData encoding="...">, then '_' and raw bytes to the last end tag. */
static int read_appended(xml *x, size_t k, size_t *pos)
{
    char enc[32];
    if (vtkx_attr(x, k, "encoding", enc, sizeof enc) != 0 || (strcmp(enc, "raw") != 0 && strcmp(enc, "base64") != 0))
        return vtkx_fail_text(x, vtkx_attr_pos(x, k, "encoding"), "expected AppendedData encoding=\"raw\" or \"base64\", found \"%s\"", enc);
    size_t p = *pos;
    while (p < x->n && vtkx_is_space(x->d[p])) p++;
    char q[40];
    if (p >= x->n || x->d[p] != '_') return vtkx_fail_text(x, p, "expected '_' starting the appended data, found %s", found_at(x, p, q, sizeof q));
    size_t end = NONE;
    for (size_t i = find(x, p, "</AppendedData"); i != NONE; i = find(x, i + 1, "</AppendedData")) end = i;
    if (end == NONE) return vtkx_fail_text(x, p, "expected </AppendedData> after the appended data, found the end of the file");
    x->appended = p + 1;
    x->appended_end = end;
    x->appended_base64 = enc[0] == 'b';
    x->have_appended = 1;
    p = end + 14;
    while (p < x->n && vtkx_is_space(x->d[p])) p++;
    if (p >= x->n || x->d[p] != '>') return vtkx_fail_text(x, p, "expected '>' closing </AppendedData, found %s", found_at(x, p, q, sizeof q));
    *pos = p + 1;
    return 0;
}

/* The end tag at *p, which must close `open`; *p moves past its '>'. */
static int end_tag(xml *x, size_t *pos, const xnode *open)
{
    char q[40];
    size_t p = *pos, s = p + 2, e = s;
    while (e < x->n && is_name(x->d[e])) e++;
    if (e - s != open->name_len || memcmp(x->d + s, x->d + open->name, e - s) != 0)
        return vtkx_fail_text(x, p, "expected </%.*s>, found %s", (int)(open->name_len < 40 ? open->name_len : 40),
                             (const char *)x->d + open->name, found_at(x, p, q, sizeof q));
    while (e < x->n && vtkx_is_space(x->d[e])) e++;
    if (e >= x->n || x->d[e] != '>') return vtkx_fail_text(x, e, "expected '>', found %s", found_at(x, e, q, sizeof q));
    *pos = e + 1;
    return 0;
}

int vtkx_parse(xml *x)
{
    size_t stack[MAX_DEPTH], depth = 0, p = 0, root = NONE;
    char q[40];
    if (x->n >= 3 && x->d[0] == 0xEF && x->d[1] == 0xBB && x->d[2] == 0xBF) p = 3;
    while (p < x->n) {
        if (x->d[p] != '<') {
            size_t start = p;
            while (p < x->n && x->d[p] != '<') p++;
            size_t a = start;
            while (a < p && vtkx_is_space(x->d[a])) a++;
            if (a == p) continue;
            if (depth == 0) return vtkx_fail_text(x, a, "expected an element, found text %s", found_at(x, a, q, sizeof q));
            xnode *nd = &x->nodes[stack[depth - 1]];
            if (!nd->text_len) nd->text = a, nd->text_len = p - a;
            continue;
        }
        if (p + 1 < x->n && x->d[p + 1] == '?') {
            size_t e = find(x, p + 2, "?>");
            if (e == NONE) return vtkx_fail_text(x, p, "expected '?>' closing the declaration, found the end of the file");
            p = e + 2;
            continue;
        }
        if (p + 3 < x->n && memcmp(x->d + p, "<!--", 4) == 0) {
            size_t e = find(x, p + 4, "-->");
            if (e == NONE) return vtkx_fail_text(x, p, "expected '-->' closing the comment, found the end of the file");
            p = e + 3;
            continue;
        }
        if (p + 1 < x->n && x->d[p + 1] == '!') return vtkx_fail_text(x, p, "expected an element, found %s (no DTDs or CDATA in VTK files)", found_at(x, p, q, sizeof q));
        if (p + 1 < x->n && x->d[p + 1] == '/') {
            if (depth == 0) return vtkx_fail_text(x, p, "expected no end tag here, found %s", found_at(x, p, q, sizeof q));
            if (end_tag(x, &p, &x->nodes[stack[depth - 1]]) != 0) return -1;
            depth--;
            continue;
        }
        size_t s = p + 1, e = s;
        while (e < x->n && is_name(x->d[e])) e++;
        if (e == s) return vtkx_fail_text(x, p, "expected an element name after '<', found %s", found_at(x, s, q, sizeof q));
        if (depth == 0 && root != NONE) return vtkx_fail_text(x, p, "expected one top element, found a second %s", found_at(x, p, q, sizeof q));
        if (depth == MAX_DEPTH) return vtkx_fail_text(x, p, "expected elements nested at most %d deep, found deeper", MAX_DEPTH);
        if (grow((void **)&x->nodes, &x->node_cap, x->node_count + 1, sizeof *x->nodes) != 0) return vtkx_no_memory(x, p);
        size_t k = x->node_count++;
        xnode nd = {.name = s, .name_len = e - s, .pos = p, .first_child = NONE, .last_child = NONE, .next = NONE};
        int empty = 0;
        p = e;
        if (read_attributes(x, &p, &nd, &empty) != 0) return -1;
        x->nodes[k] = nd;
        if (depth) {
            xnode *parent = &x->nodes[stack[depth - 1]];
            if (parent->last_child == NONE) parent->first_child = k;
            else x->nodes[parent->last_child].next = k;
            parent->last_child = k;
        } else {
            root = k;
        }
        if (!empty && vtkx_name_is(x, nd.name, nd.name_len, "AppendedData")) {
            if (read_appended(x, k, &p) != 0) return -1;
        } else if (!empty) {
            stack[depth++] = k;
        }
    }
    if (depth) {
        const xnode *open = &x->nodes[stack[depth - 1]];
        return vtkx_fail_text(x, x->n, "expected </%.*s>, found the end of the file", (int)(open->name_len < 40 ? open->name_len : 40),
                             (const char *)x->d + open->name);
    }
    if (root == NONE) return vtkx_fail_text(x, x->n, "expected a <VTKFile> element, found the end of the file");
    return 0;
}

/* The first child of k named `name` after `after` (NONE: from the start). */
size_t vtkx_child(xml *x, size_t k, const char *name, size_t after)
{
    for (size_t c = after == NONE ? x->nodes[k].first_child : x->nodes[after].next; c != NONE; c = x->nodes[c].next)
        if (vtkx_name_is(x, x->nodes[c].name, x->nodes[c].name_len, name)) return c;
    return NONE;
}
