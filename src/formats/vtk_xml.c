/* VTK XML PolyData files (.vtp).
 *
 * A small XML reader for VTK's restricted form (elements, attributes, text,
 * comments and the <?xml?> declaration; no DTD, and no entities beyond
 * &lt; &gt; &amp; &quot; &apos;), then the PolyData on top: <Piece>s with
 * their Points, PointData, CellData and Lines (connectivity and offsets),
 * each DataArray in format="ascii", "binary" (base64 with a UInt32 or UInt64
 * byte count, header_type) or "appended" (an offset into <AppendedData>,
 * encoding "raw" or "base64"), compressed or not (vtkZLibDataCompressor:
 * [blocks, block size, last block size, compressed sizes...] then the zlib
 * blocks), in either byte_order. The appended section is not XML: its raw
 * bytes run from the '_' to the last </AppendedData>.
 *
 * Every count and size is checked against the bytes that hold it before
 * anything is allocated; a compressed array may not claim more than zlib's
 * largest ratio allows. Messages: FILE:LINE:COLUMN in the XML, FILE:byte N
 * in binary data.
 */
#include "common.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define NONE ((size_t)-1)
#define MAX_DEPTH 64
#define ZLIB_MAX_RATIO 1032u  /* deflate's best case: 258 bytes from about 2 bits */

typedef struct xattr { size_t name, name_len, value, value_len; } xattr;  /* byte ranges of the file */

typedef struct xnode {
    size_t name, name_len, pos;
    size_t attr_first, attr_count;
    size_t first_child, last_child, next;
    size_t text, text_len;     /* the first non-blank text inside it */
} xnode;

typedef struct xml {
    const unsigned char *d;
    size_t n;
    const char *name;
    tg_error *err;
    xnode *nodes;
    size_t node_count, node_cap;
    xattr *attrs;
    size_t attr_count, attr_cap;
    size_t appended, appended_end;  /* the appended bytes, after the '_' */
    int appended_base64, have_appended;
    /* From the VTKFile element. */
    int big_endian, header64, zlib;
    int seen[5];   /* DataArrays read as ascii, binary, appended raw, appended base64; zlib blocks */
} xml;

static int fail_text(xml *x, size_t pos, const char *fmt, ...)
{
    char what[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    size_t line, column;
    text_position(x->d, x->n, pos, &line, &column);
    return format_fail(x->err, "%s:%zu:%zu: %s", x->name, line, column, what);
}

static int fail_byte(xml *x, size_t pos, const char *fmt, ...)
{
    char what[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return format_fail(x->err, "%s:byte %zu: %s", x->name, pos, what);
}

static int no_memory(xml *x, size_t pos) { return fail_text(x, pos, "expected to find memory for the data, found none"); }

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

static int is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
static int is_name(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' || c == '-' || c == '.'; }

static const char *found_at(xml *x, size_t pos, char *buf, size_t size)
{
    if (pos >= x->n) return "the end of the file";
    size_t k = 0;
    while (pos + k < x->n && k < 24 && !is_space(x->d[pos + k])) k++;
    return excerpt(x->d + pos, k ? k : 1, buf, size);
}

static size_t find(xml *x, size_t from, const char *s)
{
    size_t m = strlen(s);
    for (size_t i = from; i + m <= x->n; i++)
        if (x->d[i] == (unsigned char)s[0] && memcmp(x->d + i, s, m) == 0) return i;
    return NONE;
}

static int name_is(xml *x, size_t at, size_t len, const char *s) { return len == strlen(s) && memcmp(x->d + at, s, len) == 0; }

/* The attributes of a start tag up to its '>' or '/>'. */
static int read_attributes(xml *x, size_t *pos, xnode *node, int *empty)
{
    size_t p = *pos;
    node->attr_first = x->attr_count;
    for (;;) {
        size_t before = p;
        while (p < x->n && is_space(x->d[p])) p++;
        if (p < x->n && x->d[p] == '>') break;
        if (p + 1 < x->n && x->d[p] == '/' && x->d[p + 1] == '>') {
            *empty = 1;
            p++;
            break;
        }
        char q[40];
        if (p >= x->n || !is_name(x->d[p]) || p == before)
            return fail_text(x, p, "expected an attribute, '>' or '/>', found %s", found_at(x, p, q, sizeof q));
        xattr a = {p, 0, 0, 0};
        while (p < x->n && is_name(x->d[p])) p++;
        a.name_len = p - a.name;
        while (p < x->n && is_space(x->d[p])) p++;
        if (p >= x->n || x->d[p] != '=') return fail_text(x, p, "expected '=' after the attribute name, found %s", found_at(x, p, q, sizeof q));
        p++;
        while (p < x->n && is_space(x->d[p])) p++;
        if (p >= x->n || (x->d[p] != '"' && x->d[p] != '\''))
            return fail_text(x, p, "expected a quoted attribute value, found %s", found_at(x, p, q, sizeof q));
        unsigned char quote = x->d[p++];
        a.value = p;
        while (p < x->n && x->d[p] != quote && x->d[p] != '<') p++;
        if (p >= x->n || x->d[p] != quote) return fail_text(x, a.value - 1, "expected the attribute value's closing quote, found none");
        a.value_len = p - a.value;
        p++;
        if (grow((void **)&x->attrs, &x->attr_cap, x->attr_count + 1, sizeof *x->attrs) != 0) return no_memory(x, p);
        x->attrs[x->attr_count++] = a;
        node->attr_count++;
    }
    *pos = p + 1;
    return 0;
}

/* The value of attribute `name` of node k, entities decoded; 0 if present. */
static int attr(xml *x, size_t k, const char *name, char *buf, size_t size)
{
    const xnode *nd = &x->nodes[k];
    for (size_t i = nd->attr_first; i < nd->attr_first + nd->attr_count; i++) {
        const xattr *a = &x->attrs[i];
        if (!name_is(x, a->name, a->name_len, name)) continue;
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

static size_t attr_pos(xml *x, size_t k, const char *name)
{
    const xnode *nd = &x->nodes[k];
    for (size_t i = nd->attr_first; i < nd->attr_first + nd->attr_count; i++)
        if (name_is(x, x->attrs[i].name, x->attrs[i].name_len, name)) return x->attrs[i].value;
    return nd->pos;
}

/* <AppendedData encoding="...">, then '_' and raw bytes to the last end tag. */
static int read_appended(xml *x, size_t k, size_t *pos)
{
    char enc[32];
    if (attr(x, k, "encoding", enc, sizeof enc) != 0 || (strcmp(enc, "raw") != 0 && strcmp(enc, "base64") != 0))
        return fail_text(x, attr_pos(x, k, "encoding"), "expected AppendedData encoding=\"raw\" or \"base64\", found \"%s\"", enc);
    size_t p = *pos;
    while (p < x->n && is_space(x->d[p])) p++;
    char q[40];
    if (p >= x->n || x->d[p] != '_') return fail_text(x, p, "expected '_' starting the appended data, found %s", found_at(x, p, q, sizeof q));
    size_t end = NONE;
    for (size_t i = find(x, p, "</AppendedData"); i != NONE; i = find(x, i + 1, "</AppendedData")) end = i;
    if (end == NONE) return fail_text(x, p, "expected </AppendedData> after the appended data, found the end of the file");
    x->appended = p + 1;
    x->appended_end = end;
    x->appended_base64 = enc[0] == 'b';
    x->have_appended = 1;
    p = end + 14;
    while (p < x->n && is_space(x->d[p])) p++;
    if (p >= x->n || x->d[p] != '>') return fail_text(x, p, "expected '>' closing </AppendedData, found %s", found_at(x, p, q, sizeof q));
    *pos = p + 1;
    return 0;
}

static int parse_xml(xml *x)
{
    size_t stack[MAX_DEPTH], depth = 0, p = 0, root = NONE;
    char q[40];
    if (x->n >= 3 && x->d[0] == 0xEF && x->d[1] == 0xBB && x->d[2] == 0xBF) p = 3;
    while (p < x->n) {
        if (x->d[p] != '<') {
            size_t start = p;
            while (p < x->n && x->d[p] != '<') p++;
            size_t a = start;
            while (a < p && is_space(x->d[a])) a++;
            if (a == p) continue;
            if (depth == 0) return fail_text(x, a, "expected an element, found text %s", found_at(x, a, q, sizeof q));
            xnode *nd = &x->nodes[stack[depth - 1]];
            if (!nd->text_len) nd->text = a, nd->text_len = p - a;
            continue;
        }
        if (p + 1 < x->n && x->d[p + 1] == '?') {
            size_t e = find(x, p + 2, "?>");
            if (e == NONE) return fail_text(x, p, "expected '?>' closing the declaration, found the end of the file");
            p = e + 2;
            continue;
        }
        if (p + 3 < x->n && memcmp(x->d + p, "<!--", 4) == 0) {
            size_t e = find(x, p + 4, "-->");
            if (e == NONE) return fail_text(x, p, "expected '-->' closing the comment, found the end of the file");
            p = e + 3;
            continue;
        }
        if (p + 1 < x->n && x->d[p + 1] == '!') return fail_text(x, p, "expected an element, found %s (no DTDs or CDATA in VTK files)", found_at(x, p, q, sizeof q));
        if (p + 1 < x->n && x->d[p + 1] == '/') {
            size_t s = p + 2, e = s;
            while (e < x->n && is_name(x->d[e])) e++;
            if (depth == 0) return fail_text(x, p, "expected no end tag here, found %s", found_at(x, p, q, sizeof q));
            const xnode *open = &x->nodes[stack[depth - 1]];
            if (e - s != open->name_len || memcmp(x->d + s, x->d + open->name, e - s) != 0)
                return fail_text(x, p, "expected </%.*s>, found %s", (int)(open->name_len < 40 ? open->name_len : 40),
                                 (const char *)x->d + open->name, found_at(x, p, q, sizeof q));
            while (e < x->n && is_space(x->d[e])) e++;
            if (e >= x->n || x->d[e] != '>') return fail_text(x, e, "expected '>', found %s", found_at(x, e, q, sizeof q));
            p = e + 1;
            depth--;
            continue;
        }
        size_t s = p + 1, e = s;
        while (e < x->n && is_name(x->d[e])) e++;
        if (e == s) return fail_text(x, p, "expected an element name after '<', found %s", found_at(x, s, q, sizeof q));
        if (depth == 0 && root != NONE) return fail_text(x, p, "expected one top element, found a second %s", found_at(x, p, q, sizeof q));
        if (depth == MAX_DEPTH) return fail_text(x, p, "expected elements nested at most %d deep, found deeper", MAX_DEPTH);
        if (grow((void **)&x->nodes, &x->node_cap, x->node_count + 1, sizeof *x->nodes) != 0) return no_memory(x, p);
        size_t k = x->node_count++;
        xnode nd = {s, e - s, p, 0, 0, NONE, NONE, NONE, 0, 0};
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
        if (!empty && name_is(x, nd.name, nd.name_len, "AppendedData")) {
            if (read_appended(x, k, &p) != 0) return -1;
        } else if (!empty) {
            stack[depth++] = k;
        }
    }
    if (depth) {
        const xnode *open = &x->nodes[stack[depth - 1]];
        return fail_text(x, x->n, "expected </%.*s>, found the end of the file", (int)(open->name_len < 40 ? open->name_len : 40),
                         (const char *)x->d + open->name);
    }
    if (root == NONE) return fail_text(x, x->n, "expected a <VTKFile> element, found the end of the file");
    return 0;
}

/* The first child of k named `name` after `after` (NONE: from the start). */
static size_t child(xml *x, size_t k, const char *name, size_t after)
{
    for (size_t c = after == NONE ? x->nodes[k].first_child : x->nodes[after].next; c != NONE; c = x->nodes[c].next)
        if (name_is(x, x->nodes[c].name, x->nodes[c].name_len, name)) return c;
    return NONE;
}

/* ---- bytes: raw or base64 ---- */

typedef struct source {
    xml *x;
    size_t pos, end;       /* in the file */
    int base64;
    unsigned char carry[3];
    int carry_n, carry_at;
} source;

static int b64_value(unsigned char c)
{
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

/* Decodes the next group of four characters (VTK pads the header and the
 * data separately, so '=' may come before the end). */
static int b64_quad(source *s)
{
    int v[4], got = 0, pad = 0;
    size_t first = s->pos;
    while (got < 4) {
        while (s->pos < s->end && is_space(s->x->d[s->pos])) s->pos++;
        if (s->pos >= s->end) {
            if (got == 0) return fail_byte(s->x, s->pos, "expected more base64 data, found the end of the data");
            return fail_byte(s->x, first, "expected base64 in groups of four characters, found a group of %d", got);
        }
        unsigned char c = s->x->d[s->pos];
        if (c == '=' && got >= 2) {
            v[got++] = 0, pad++;
        } else {
            int b = b64_value(c);
            if (b < 0 || pad) {
                char q[8] = {'\'', (char)(c >= 32 && c < 127 ? c : '?'), '\'', 0};
                return fail_byte(s->x, s->pos, "expected a base64 character, found %s", q);
            }
            v[got++] = b;
        }
        s->pos++;
    }
    uint32_t w = (uint32_t)v[0] << 18 | (uint32_t)v[1] << 12 | (uint32_t)v[2] << 6 | (uint32_t)v[3];
    s->carry[0] = (unsigned char)(w >> 16), s->carry[1] = (unsigned char)(w >> 8), s->carry[2] = (unsigned char)w;
    s->carry_n = 3 - pad;
    s->carry_at = 0;
    return 0;
}

/* The bytes left, at most (base64: three per four characters). */
static size_t source_left(const source *s)
{
    size_t n = s->end - s->pos;
    return s->base64 ? (size_t)(s->carry_n - s->carry_at) + n / 4 * 3 + 3 : n;
}

static int source_read(source *s, unsigned char *out, size_t n, const char *what)
{
    if (!s->base64) {
        if (n > s->end - s->pos)
            return fail_byte(s->x, s->pos, "expected %zu bytes of %s, found %zu before the end of the data", n, what, s->end - s->pos);
        memcpy(out, s->x->d + s->pos, n);
        s->pos += n;
        return 0;
    }
    for (size_t i = 0; i < n; i++) {
        if (s->carry_at == s->carry_n && b64_quad(s) != 0) return -1;
        out[i] = s->carry[s->carry_at++];
    }
    return 0;
}

static int read_word(source *s, uint64_t *v, const char *what)
{
    unsigned char b[8];
    int n = s->x->header64 ? 8 : 4;
    size_t at = s->pos;
    if (source_read(s, b, (size_t)n, what) != 0) return -1;
    *v = (uint64_t)decode_value(b, s->x->header64 ? K_U64 : K_U32, s->x->big_endian);
    if (s->x->header64) {  /* exactly, not through a double */
        uint64_t w = 0;
        for (int i = 0; i < 8; i++) w |= (uint64_t)b[s->x->big_endian ? 7 - i : i] << (8 * i);
        *v = w;
    }
    (void)at;
    return 0;
}

/* ---- DataArrays ---- */

typedef struct array_info {
    value_kind kind;
    int components;
    char name[TG_POLY_NAME];
    size_t node;
} array_info;

static int array_header(xml *x, size_t k, array_info *a, int components_wanted)
{
    static const struct { const char *name; value_kind kind; } TYPES[] = {
        {"Int8", K_I8}, {"UInt8", K_U8}, {"Int16", K_I16}, {"UInt16", K_U16}, {"Int32", K_I32}, {"UInt32", K_U32},
        {"Int64", K_I64}, {"UInt64", K_U64}, {"Float32", K_F32}, {"Float64", K_F64}, {"Char", K_I8}};
    char type[32], comps[32];
    a->node = k;
    attr(x, k, "Name", a->name, sizeof a->name);
    if (attr(x, k, "type", type, sizeof type) != 0)
        return fail_text(x, x->nodes[k].pos, "expected a DataArray type (Float32, Float64, Int32, Int64, UInt8...), found none");
    size_t t = 0;
    while (t < sizeof TYPES / sizeof TYPES[0] && strcmp(type, TYPES[t].name) != 0) t++;
    if (t == sizeof TYPES / sizeof TYPES[0])
        return fail_text(x, attr_pos(x, k, "type"), "expected a DataArray type (Float32, Float64, Int32, Int64, UInt8...), found \"%s\"", type);
    a->kind = TYPES[t].kind;
    a->components = 1;
    if (attr(x, k, "NumberOfComponents", comps, sizeof comps) == 0) {
        char *end;
        long c = strtol(comps, &end, 10);
        if (!comps[0] || *end || c < 1 || c > TG_FORMAT_MAX_COMPONENTS)
            return fail_text(x, attr_pos(x, k, "NumberOfComponents"), "expected NumberOfComponents from 1 to %d, found \"%s\"",
                             TG_FORMAT_MAX_COMPONENTS, comps);
        a->components = (int)c;
    }
    if (components_wanted && a->components != components_wanted)
        return fail_text(x, attr_pos(x, k, "NumberOfComponents"), "expected %d components in '%s', found %d", components_wanted, a->name,
                         a->components);
    return 0;
}

static int read_ascii(xml *x, const array_info *a, size_t count, double *out)
{
    const xnode *nd = &x->nodes[a->node];
    size_t p = nd->text, end = nd->text + nd->text_len;
    for (size_t i = 0; i <= count; i++) {
        while (p < end && is_space(x->d[p])) p++;
        size_t s = p;
        while (p < end && !is_space(x->d[p])) p++;
        char q[40];
        if (i == count) {
            if (s < end) return fail_text(x, s, "expected %zu numbers in '%s', found more: %s", count, a->name, excerpt(x->d + s, p - s, q, sizeof q));
            break;
        }
        double v;
        if (s == end) return fail_text(x, s, "expected %zu numbers in '%s', found %zu", count, a->name, i);
        if (text_number(x->d + s, p - s, &v) != 0 || (a->kind < K_F32 && !is_whole(v)))
            return fail_text(x, s, "expected %s %zu of %zu in '%s', found %s", a->kind < K_F32 ? "whole number" : "number", i + 1, count,
                             a->name, excerpt(x->d + s, p - s, q, sizeof q));
        out[i] = v;
    }
    return 0;
}

/* Compressed: the block header, then each zlib block into its place. */
static int read_compressed(source *s, const array_info *a, size_t bytes, unsigned char *out)
{
    xml *x = s->x;
    size_t at = s->pos;
    uint64_t nb, bs, last;
    if (read_word(s, &nb, "the compression header") || read_word(s, &bs, "the compression header") ||
        read_word(s, &last, "the compression header"))
        return -1;
    size_t word = x->header64 ? 8 : 4;
    if (nb > source_left(s) / word)
        return fail_byte(x, at, "expected at most %zu compressed blocks in '%s' (the bytes left), found %llu", source_left(s) / word, a->name,
                         (unsigned long long)nb);
    uint64_t total = nb == 0 ? 0 : (nb - 1) * bs + (last ? last : bs);
    if (nb && (bs == 0 || last > bs || (nb - 1) > UINT64_MAX / bs || total != bytes))
        return fail_byte(x, at, "expected %zu uncompressed bytes in '%s' (its size), found %llu blocks of %llu (last %llu)", bytes, a->name,
                         (unsigned long long)nb, (unsigned long long)bs, (unsigned long long)last);
    if (!nb && bytes) return fail_byte(x, at, "expected %zu uncompressed bytes in '%s' (its size), found no blocks", bytes, a->name);
    uint64_t *sizes = malloc((nb ? nb : 1) * sizeof *sizes);
    if (!sizes) return no_memory(x, at);
    uint64_t sum = 0;
    int rc = 0;
    for (uint64_t i = 0; i < nb && rc == 0; i++) {
        rc = read_word(s, &sizes[i], "the compressed sizes");
        if (rc == 0 && sizes[i] > source_left(s))
            rc = fail_byte(x, s->pos, "expected compressed block %llu of '%s' to fit in the %zu bytes left, found a size of %llu",
                           (unsigned long long)i + 1, a->name, source_left(s), (unsigned long long)sizes[i]);
        sum += rc == 0 ? sizes[i] : 0;
    }
    if (rc == 0 && sum > source_left(s))
        rc = fail_byte(x, s->pos, "expected %llu compressed bytes in '%s', found at most %zu before the end of the data", (unsigned long long)sum,
                       a->name, source_left(s));
    if (rc == 0 && bytes / ZLIB_MAX_RATIO > sum)
        rc = fail_byte(x, at, "expected at least %zu compressed bytes for the %zu of '%s', found %llu", bytes / ZLIB_MAX_RATIO, bytes, a->name,
                       (unsigned long long)sum);
    unsigned char *packed = NULL;
    size_t done = 0;
    for (uint64_t i = 0; i < nb && rc == 0; i++) {
        size_t here = s->pos;
        uLongf want = (uLongf)(i + 1 == nb && last ? last : bs), got = want;
        unsigned char *bigger = realloc(packed, sizes[i] ? sizes[i] : 1);
        if (!bigger) {
            rc = no_memory(x, here);
            break;
        }
        packed = bigger;
        rc = source_read(s, packed, sizes[i], "a compressed block");
        if (rc) break;
        int z = uncompress(out + done, &got, packed, (uLong)sizes[i]);
        if (z != Z_OK || got != want)
            rc = fail_byte(x, here, "expected compressed block %llu of %llu in '%s' to inflate to %lu bytes, found %s", (unsigned long long)i + 1,
                           (unsigned long long)nb, a->name, (unsigned long)want,
                           z == Z_OK ? "fewer" : z == Z_BUF_ERROR ? "more bytes or a cut block" : "corrupt zlib data");
        done += want;
    }
    free(packed);
    free(sizes);
    return rc;
}

/* Binary (inline base64 or appended): a byte count or the compression
 * header, then the bytes. */
static int read_binary(xml *x, const array_info *a, size_t count, double *out, source *s)
{
    size_t size = (size_t)kind_size(a->kind), bytes = count * size, at = s->pos;
    if (!x->zlib) {
        uint64_t n;
        if (read_word(s, &n, "the byte count")) return -1;
        if (n != bytes) return fail_byte(x, at, "expected a byte count of %zu for '%s' (%zu values of %zu bytes), found %llu", bytes, a->name, count, size,
                                         (unsigned long long)n);
        if (bytes > source_left(s))
            return fail_byte(x, s->pos, "expected %zu bytes of '%s', found at most %zu before the end of the data", bytes, a->name, source_left(s));
    }
    unsigned char *raw = malloc(bytes ? bytes : 1);
    if (!raw) return no_memory(x, at);
    int rc = x->zlib ? read_compressed(s, a, bytes, raw) : source_read(s, raw, bytes, a->name);
    for (size_t i = 0; rc == 0 && i < count; i++) out[i] = decode_value(raw + i * size, a->kind, x->big_endian);
    free(raw);
    return rc;
}

/* Refuses a count that the array's data cannot hold, before anything is
 * allocated for it: two characters a number in ascii, three bytes per four
 * characters of base64, zlib's best ratio when compressed. */
static int check_room(xml *x, const array_info *a, size_t tuples)
{
    const xnode *nd = &x->nodes[a->node];
    char format[32];
    attr(x, a->node, "format", format, sizeof format);
    if (tuples > TG_FORMAT_MAX_IDS / (size_t)a->components)
        return fail_text(x, nd->pos, "expected at most %u values in '%s', found %zu", TG_FORMAT_MAX_IDS, a->name, tuples * (size_t)a->components);
    size_t count = tuples * (size_t)a->components;
    if (!strcmp(format, "ascii")) {
        if (count > (nd->text_len + 1) / 2)
            return fail_text(x, nd->text_len ? nd->text : nd->pos, "expected %zu numbers in '%s', found only %zu characters", count, a->name,
                             nd->text_len);
        return 0;
    }
    size_t room = 0;
    if (!strcmp(format, "binary")) room = nd->text_len / 4 * 3;
    else if (!strcmp(format, "appended") && x->have_appended)
        room = x->appended_base64 ? (x->appended_end - x->appended) / 4 * 3 : x->appended_end - x->appended;
    else return 0;  /* read_data names the problem */
    size_t size = (size_t)kind_size(a->kind);
    if (x->zlib) room = room > (size_t)-1 / ZLIB_MAX_RATIO ? (size_t)-1 : room * ZLIB_MAX_RATIO;
    if (count > room / size)
        return fail_text(x, nd->pos, "expected %zu values in '%s', found room for at most %zu in its %s data", count, a->name, room / size, format);
    return 0;
}

/* The values of a DataArray (tuples x its components) into out. */
static int read_data(xml *x, const array_info *a, size_t tuples, double *out)
{
    char format[32], off[40];
    size_t k = a->node, count = tuples * (size_t)a->components;
    attr(x, k, "format", format, sizeof format);
    if (!strcmp(format, "ascii")) {
        x->seen[0] = 1;
        return read_ascii(x, a, count, out);
    }
    if (x->zlib) x->seen[4] = 1;
    source s = {x, 0, 0, 1, {0}, 0, 0};
    if (!strcmp(format, "binary")) {
        const xnode *nd = &x->nodes[k];
        s.pos = nd->text_len ? nd->text : nd->pos;
        s.end = nd->text_len ? nd->text + nd->text_len : nd->pos;
        x->seen[1] = 1;
        return read_binary(x, a, count, out, &s);
    }
    if (strcmp(format, "appended") != 0)
        return fail_text(x, attr_pos(x, k, "format"), "expected format=\"ascii\", \"binary\" or \"appended\" in '%s', found \"%s\"", a->name, format);
    if (!x->have_appended) return fail_text(x, x->nodes[k].pos, "expected an <AppendedData> section for '%s' (format=\"appended\"), found none", a->name);
    char *end = off;
    unsigned long long o = 0;
    if (attr(x, k, "offset", off, sizeof off) != 0)
        return fail_text(x, x->nodes[k].pos, "expected an offset attribute in '%s' (format=\"appended\"), found none", a->name);
    if (off[0] >= '0' && off[0] <= '9') o = strtoull(off, &end, 10);
    if (end == off || *end || o > x->appended_end - x->appended)
        return fail_text(x, attr_pos(x, k, "offset"), "expected an offset from 0 to %zu (the appended data's size) in '%s', found \"%s\"",
                         x->appended_end - x->appended, a->name, off);
    s.pos = x->appended + (size_t)o;
    s.end = x->appended_end;
    s.base64 = x->appended_base64;
    x->seen[x->appended_base64 ? 3 : 2] = 1;
    return read_binary(x, a, count, out, &s);
}

/* ---- PolyData ---- */

static int count_attr(xml *x, size_t k, const char *name, size_t max, size_t *out)
{
    char v[40], *end;
    if (attr(x, k, name, v, sizeof v) != 0) {
        *out = 0;  /* VTK leaves out the counts of sections that are empty */
        return 0;
    }
    unsigned long long n = strtoull(v, &end, 10);
    if (!v[0] || v[0] == '-' || *end || n > max)
        return fail_text(x, attr_pos(x, k, name), "expected %s from 0 to %zu, found \"%s\"", name, max, v);
    *out = (size_t)n;
    return 0;
}

/* The arrays of a piece's PointData or CellData, appended to the file's. */
static int read_attribute_arrays(xml *x, size_t piece, size_t data, int cell, size_t tuples, size_t first, size_t keep, int piece_index,
                                 tg_polylines *pl, size_t total_before)
{
    size_t n_before = cell ? pl->cell_array_count : pl->point_array_count;
    size_t seen = 0;
    for (size_t c = data == NONE ? NONE : child(x, data, "DataArray", NONE); c != NONE; c = child(x, data, "DataArray", c)) {
        array_info a;
        if (array_header(x, c, &a, 0) != 0 || check_room(x, &a, tuples) != 0) return -1;
        double *v = malloc((tuples * (size_t)a.components + 1) * sizeof *v);
        if (!v) return no_memory(x, x->nodes[c].pos);
        if (read_data(x, &a, tuples, v) != 0) {
            free(v);
            return -1;
        }
        tg_poly_array *dst = NULL;
        if (piece_index == 0) {
            dst = tg_polylines_add_array(pl, cell, a.name, strlen(a.name), a.components, 0);
        } else {
            tg_poly_array *list = cell ? pl->cell_arrays : pl->point_arrays;
            for (size_t i = 0; i < n_before && !dst; i++)
                if (!strcmp(list[i].name, a.name) && list[i].components == a.components && list[i].tuples == total_before) dst = &list[i];
            if (!dst) {
                free(v);
                return fail_text(x, x->nodes[c].pos, "expected the arrays of the first piece in piece %d, found '%s' with %d component%s",
                                 piece_index + 1, a.name, a.components, a.components == 1 ? "" : "s");
            }
        }
        size_t comps = (size_t)a.components;
        double *bigger = dst ? realloc(dst->values, ((dst->tuples + keep) * comps + 1) * sizeof *bigger) : NULL;
        if (!bigger) {
            free(v);
            return no_memory(x, x->nodes[c].pos);
        }
        memcpy(bigger + dst->tuples * comps, v + first * comps, keep * comps * sizeof *v);
        dst->values = bigger;
        dst->tuples += keep;
        free(v);
        seen++;
    }
    if (piece_index > 0 && seen != n_before)
        return fail_text(x, x->nodes[piece].pos, "expected the %zu %s arrays of the first piece in piece %d, found %zu", n_before,
                         cell ? "cell" : "point", piece_index + 1, seen);
    return 0;
}

static int read_lines(xml *x, size_t piece, size_t lines, size_t cells, size_t base, size_t points, tg_polylines *pl)
{
    size_t conn = NONE, offs = NONE;
    for (size_t c = child(x, lines, "DataArray", NONE); c != NONE; c = child(x, lines, "DataArray", c)) {
        char nm[32];
        attr(x, c, "Name", nm, sizeof nm);
        if (!strcmp(nm, "connectivity")) conn = c;
        if (!strcmp(nm, "offsets")) offs = c;
    }
    if (conn == NONE || offs == NONE)
        return fail_text(x, x->nodes[lines].pos, "expected DataArrays named connectivity and offsets in <Lines>, found %s", conn == NONE ? "no connectivity" : "no offsets");
    array_info ca, oa;
    if (array_header(x, offs, &oa, 1) != 0 || array_header(x, conn, &ca, 1) != 0 || check_room(x, &oa, cells) != 0) return -1;
    double *o = malloc((cells + 1) * sizeof *o);
    if (!o) return no_memory(x, x->nodes[offs].pos);
    if (read_data(x, &oa, cells, o) != 0) {
        free(o);
        return -1;
    }
    size_t ids = 0;
    for (size_t i = 0; i < cells; i++) {
        double lo = i ? o[i - 1] : 0;
        if (!(o[i] >= lo && o[i] <= (double)TG_FORMAT_MAX_IDS)) {
            double bad = o[i];
            free(o);
            return fail_text(x, x->nodes[offs].pos, "expected line offset %zu from %g to %u, found %g", i + 1, lo, TG_FORMAT_MAX_IDS, bad);
        }
        ids = (size_t)o[i];
    }
    if (check_room(x, &ca, ids) != 0) {
        free(o);
        return -1;
    }
    double *v = malloc((ids + 1) * sizeof *v);
    size_t *start = realloc(pl->cell_start, (pl->cell_count + cells + 1) * sizeof *start);
    if (start) pl->cell_start = start;
    size_t *pts = start ? realloc(pl->cell_points, ((pl->cell_count ? pl->cell_start[pl->cell_count] : 0) + ids + 1) * sizeof *pts) : NULL;
    if (pts) pl->cell_points = pts;
    if (!v || !start || !pts) {
        free(o);
        free(v);
        return no_memory(x, x->nodes[conn].pos);
    }
    if (read_data(x, &ca, ids, v) != 0) {
        free(o);
        free(v);
        return -1;
    }
    size_t at = pl->cell_count ? pl->cell_start[pl->cell_count] : 0;
    if (pl->cell_count == 0) pl->cell_start[0] = 0;
    for (size_t i = 0; i < ids; i++) {
        if (!(v[i] >= 0 && v[i] < (double)points)) {
            double bad = v[i];
            free(o);
            free(v);
            return fail_text(x, x->nodes[conn].pos, "expected point ids from 0 to %zu (the piece's points) in the line connectivity, found %g",
                             points ? points - 1 : 0, bad);
        }
        pl->cell_points[at + i] = base + (size_t)v[i];
    }
    for (size_t i = 0; i < cells; i++) pl->cell_start[pl->cell_count + i + 1] = at + (size_t)o[i];
    pl->cell_count += cells;
    free(o);
    free(v);
    (void)piece;
    return 0;
}

static int read_piece(xml *x, size_t piece, int index, tg_polylines *pl)
{
    size_t np, nv, nl, ns, npoly;
    if (count_attr(x, piece, "NumberOfPoints", TG_FORMAT_MAX_POINTS - pl->point_count, &np) ||
        count_attr(x, piece, "NumberOfVerts", TG_FORMAT_MAX_CELLS, &nv) || count_attr(x, piece, "NumberOfLines", TG_FORMAT_MAX_CELLS - pl->cell_count, &nl) ||
        count_attr(x, piece, "NumberOfStrips", TG_FORMAT_MAX_CELLS, &ns) || count_attr(x, piece, "NumberOfPolys", TG_FORMAT_MAX_CELLS, &npoly))
        return -1;
    size_t base = pl->point_count, cells_before = pl->cell_count;
    pl->vertex_cells += nv, pl->strip_cells += ns, pl->polygon_cells += npoly;
    if (np) {
        size_t pts = child(x, piece, "Points", NONE);
        size_t da = pts == NONE ? NONE : child(x, pts, "DataArray", NONE);
        if (da == NONE) return fail_text(x, x->nodes[piece].pos, "expected <Points> with a DataArray in piece %d of %zu points, found none", index + 1, np);
        array_info a;
        if (array_header(x, da, &a, 3) != 0 || check_room(x, &a, np) != 0) return -1;
        double *grown = realloc(pl->points, (3 * (base + np) + 1) * sizeof *grown);
        if (!grown) return no_memory(x, x->nodes[da].pos);
        pl->points = grown;
        if (read_data(x, &a, np, pl->points + 3 * base) != 0) return -1;
    }
    pl->point_count += np;
    if (nl) {
        size_t lines = child(x, piece, "Lines", NONE);
        if (lines == NONE) return fail_text(x, x->nodes[piece].pos, "expected <Lines> in piece %d of %zu lines, found none", index + 1, nl);
        if (read_lines(x, piece, lines, nl, base, np, pl) != 0) return -1;
    }
    if (read_attribute_arrays(x, piece, child(x, piece, "PointData", NONE), 0, np, 0, np, index, pl, base) != 0) return -1;
    /* Cell data covers vertices, lines, polygons and strips, in that order: keep the lines'. */
    size_t all = nv + nl + ns + npoly;
    return read_attribute_arrays(x, piece, child(x, piece, "CellData", NONE), 1, all, nv, nl, index, pl, cells_before);
}

static int read_vtkfile(xml *x, tg_polylines *pl)
{
    size_t root = 0;
    char v[64];
    if (!name_is(x, x->nodes[root].name, x->nodes[root].name_len, "VTKFile"))
        return fail_text(x, x->nodes[root].pos, "expected a <VTKFile> element, found <%.*s>", (int)(x->nodes[root].name_len < 40 ? x->nodes[root].name_len : 40),
                         (const char *)x->d + x->nodes[root].name);
    attr(x, root, "type", v, sizeof v);
    if (strcmp(v, "PolyData") != 0)
        return fail_text(x, attr_pos(x, root, "type"), "expected type=\"PolyData\" (a .vtp centreline), found \"%s\"", v);
    if (attr(x, root, "byte_order", v, sizeof v) == 0 && strcmp(v, "LittleEndian") && strcmp(v, "BigEndian"))
        return fail_text(x, attr_pos(x, root, "byte_order"), "expected byte_order=\"LittleEndian\" or \"BigEndian\", found \"%s\"", v);
    x->big_endian = !strcmp(v, "BigEndian");
    if (attr(x, root, "header_type", v, sizeof v) == 0 && strcmp(v, "UInt32") && strcmp(v, "UInt64"))
        return fail_text(x, attr_pos(x, root, "header_type"), "expected header_type=\"UInt32\" or \"UInt64\", found \"%s\"", v);
    x->header64 = !strcmp(v, "UInt64");
    if (attr(x, root, "compressor", v, sizeof v) == 0 && v[0]) {
        if (strcmp(v, "vtkZLibDataCompressor") != 0)
            return fail_text(x, attr_pos(x, root, "compressor"), "expected compressor=\"vtkZLibDataCompressor\" or none, found \"%s\"", v);
        x->zlib = 1;
    }
    size_t poly = child(x, root, "PolyData", NONE);
    if (poly == NONE) return fail_text(x, x->nodes[root].pos, "expected a <PolyData> element in <VTKFile>, found none");
    int index = 0;
    for (size_t p = child(x, poly, "Piece", NONE); p != NONE; p = child(x, poly, "Piece", p), index++)
        if (read_piece(x, p, index, pl) != 0) return -1;
    if (index == 0) return fail_text(x, x->nodes[poly].pos, "expected a <Piece> in <PolyData>, found none");
    static const char *const HOW[] = {"ascii", "binary", "appended raw", "appended base64", "zlib"};
    size_t o = (size_t)snprintf(pl->format, sizeof pl->format, "VTK XML PolyData (");
    for (int i = 0; i < 5; i++)
        if (x->seen[i]) o += (size_t)snprintf(pl->format + o, sizeof pl->format - o, "%s, ", HOW[i]);
    snprintf(pl->format + o, sizeof pl->format - o, "%s, %s)", x->header64 ? "UInt64 headers" : "UInt32 headers",
             x->big_endian ? "big-endian" : "little-endian");
    return 0;
}

int tg_vtk_xml_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    xml x = {0};
    x.d = data, x.n = size, x.name = name, x.err = err;
    int rc = parse_xml(&x);
    if (rc == 0) rc = read_vtkfile(&x, out);
    free(x.nodes);
    free(x.attrs);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
