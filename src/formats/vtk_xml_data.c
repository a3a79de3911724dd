/* The values of VTK XML DataArrays: format="ascii", "binary" (base64 with a
 * UInt32 or UInt64 byte count, header_type) or "appended" (an offset into
 * <AppendedData>, encoding "raw" or "base64"), compressed or not
 * (vtkZLibDataCompressor: [blocks, block size, last block size, compressed
 * sizes...] then the zlib blocks), in either byte_order. Every count and
 * size is checked against the bytes that hold it before anything is
 * allocated; a compressed array may not claim more than zlib's largest
 * ratio allows. */
#include "vtk_xml.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define ZLIB_MAX_RATIO 1032u  /* deflate's best case: 258 bytes from about 2 bits */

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
        while (s->pos < s->end && vtkx_is_space(s->x->d[s->pos])) s->pos++;
        if (s->pos >= s->end) {
            if (got == 0) return vtkx_fail_byte(s->x, s->pos, "expected more base64 data, found the end of the data");
            return vtkx_fail_byte(s->x, first, "expected base64 in groups of four characters, found a group of %d", got);
        }
        unsigned char c = s->x->d[s->pos];
        if (c == '=' && got >= 2) {
            v[got++] = 0, pad++;
        } else {
            int b = b64_value(c);
            if (b < 0 || pad) {
                char q[8] = {'\'', (char)(c >= 32 && c < 127 ? c : '?'), '\'', 0};
                return vtkx_fail_byte(s->x, s->pos, "expected a base64 character, found %s", q);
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
            return vtkx_fail_byte(s->x, s->pos, "expected %zu bytes of %s, found %zu before the end of the data", n, what, s->end - s->pos);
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

/* A block header's word, UInt32 or UInt64 as header_type says, exactly
 * (a UInt64 never goes through a double: above 2^53 it would round, and
 * near 2^64 not fit back). */
static int read_word(source *s, uint64_t *v, const char *what)
{
    unsigned char b[8];
    int n = s->x->header64 ? 8 : 4;
    if (source_read(s, b, (size_t)n, what) != 0) return -1;
    uint64_t w = 0;
    for (int i = 0; i < n; i++) w |= (uint64_t)b[s->x->big_endian ? n - 1 - i : i] << (8 * i);
    *v = w;
    return 0;
}

/* ---- DataArrays ---- */

int vtkx_array_header(xml *x, size_t k, array_info *a, int components_wanted)
{
    static const struct { const char *name; value_kind kind; } TYPES[] = {
        {"Int8", K_I8}, {"UInt8", K_U8}, {"Int16", K_I16}, {"UInt16", K_U16}, {"Int32", K_I32}, {"UInt32", K_U32},
        {"Int64", K_I64}, {"UInt64", K_U64}, {"Float32", K_F32}, {"Float64", K_F64}, {"Char", K_I8}};
    char type[32], comps[32];
    a->node = k;
    vtkx_attr(x, k, "Name", a->name, sizeof a->name);
    if (vtkx_attr(x, k, "type", type, sizeof type) != 0)
        return vtkx_fail_text(x, x->nodes[k].pos, "expected a DataArray type (Float32, Float64, Int32, Int64, UInt8...), found none");
    size_t t = 0;
    while (t < sizeof TYPES / sizeof TYPES[0] && strcmp(type, TYPES[t].name) != 0) t++;
    if (t == sizeof TYPES / sizeof TYPES[0])
        return vtkx_fail_text(x, vtkx_attr_pos(x, k, "type"), "expected a DataArray type (Float32, Float64, Int32, Int64, UInt8...), found \"%s\"", type);
    a->kind = TYPES[t].kind;
    a->components = 1;
    if (vtkx_attr(x, k, "NumberOfComponents", comps, sizeof comps) == 0) {
        char *end;
        long c = strtol(comps, &end, 10);
        if (!comps[0] || *end || c < 1 || c > TG_FORMAT_MAX_COMPONENTS)
            return vtkx_fail_text(x, vtkx_attr_pos(x, k, "NumberOfComponents"), "expected NumberOfComponents from 1 to %d, found \"%s\"",
                                 TG_FORMAT_MAX_COMPONENTS, comps);
        a->components = (int)c;
    }
    if (components_wanted && a->components != components_wanted)
        return vtkx_fail_text(x, vtkx_attr_pos(x, k, "NumberOfComponents"), "expected %d components in '%s', found %d", components_wanted, a->name,
                             a->components);
    return 0;
}

static int read_ascii(xml *x, const array_info *a, size_t count, double *out)
{
    const xnode *nd = &x->nodes[a->node];
    size_t p = nd->text, end = nd->text + nd->text_len;
    for (size_t i = 0; i <= count; i++) {
        while (p < end && vtkx_is_space(x->d[p])) p++;
        size_t s = p;
        while (p < end && !vtkx_is_space(x->d[p])) p++;
        char q[40];
        if (i == count) {
            if (s < end) return vtkx_fail_text(x, s, "expected %zu numbers in '%s', found more: %s", count, a->name, excerpt(x->d + s, p - s, q, sizeof q));
            break;
        }
        double v;
        if (s == end) return vtkx_fail_text(x, s, "expected %zu numbers in '%s', found %zu", count, a->name, i);
        if (text_number(x->d + s, p - s, &v) != 0 || (a->kind < K_F32 && !is_whole(v)))
            return vtkx_fail_text(x, s, "expected %s %zu of %zu in '%s', found %s", a->kind < K_F32 ? "whole number" : "number", i + 1, count,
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
        return vtkx_fail_byte(x, at, "expected at most %zu compressed blocks in '%s' (the bytes left), found %llu", source_left(s) / word, a->name,
                             (unsigned long long)nb);
    uint64_t total = nb == 0 ? 0 : (nb - 1) * bs + (last ? last : bs);
    if (nb && (bs == 0 || last > bs || (nb - 1) > UINT64_MAX / bs || total != bytes))
        return vtkx_fail_byte(x, at, "expected %zu uncompressed bytes in '%s' (its size), found %llu blocks of %llu (last %llu)", bytes, a->name,
                             (unsigned long long)nb, (unsigned long long)bs, (unsigned long long)last);
    if (!nb && bytes) return vtkx_fail_byte(x, at, "expected %zu uncompressed bytes in '%s' (its size), found no blocks", bytes, a->name);
    uint64_t *sizes = malloc((nb ? nb : 1) * sizeof *sizes);
    if (!sizes) return vtkx_no_memory(x, at);
    uint64_t sum = 0;
    int rc = 0;
    for (uint64_t i = 0; i < nb && rc == 0; i++) {
        rc = read_word(s, &sizes[i], "the compressed sizes");
        if (rc == 0 && sizes[i] > source_left(s))
            rc = vtkx_fail_byte(x, s->pos, "expected compressed block %llu of '%s' to fit in the %zu bytes left, found a size of %llu",
                               (unsigned long long)i + 1, a->name, source_left(s), (unsigned long long)sizes[i]);
        sum += rc == 0 ? sizes[i] : 0;
    }
    if (rc == 0 && sum > source_left(s))
        rc = vtkx_fail_byte(x, s->pos, "expected %llu compressed bytes in '%s', found at most %zu before the end of the data", (unsigned long long)sum,
                           a->name, source_left(s));
    if (rc == 0 && bytes / ZLIB_MAX_RATIO > sum)
        rc = vtkx_fail_byte(x, at, "expected at least %zu compressed bytes for the %zu of '%s', found %llu", bytes / ZLIB_MAX_RATIO, bytes, a->name,
                           (unsigned long long)sum);
    unsigned char *packed = NULL;
    size_t done = 0;
    for (uint64_t i = 0; i < nb && rc == 0; i++) {
        size_t here = s->pos;
        uLongf want = (uLongf)(i + 1 == nb && last ? last : bs), got = want;
        unsigned char *bigger = realloc(packed, sizes[i] ? sizes[i] : 1);
        if (!bigger) {
            rc = vtkx_no_memory(x, here);
            break;
        }
        packed = bigger;
        rc = source_read(s, packed, sizes[i], "a compressed block");
        if (rc) break;
        int z = uncompress(out + done, &got, packed, (uLong)sizes[i]);
        if (z != Z_OK || got != want)
            rc = vtkx_fail_byte(x, here, "expected compressed block %llu of %llu in '%s' to inflate to %lu bytes, found %s", (unsigned long long)i + 1,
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
        if (n != bytes) return vtkx_fail_byte(x, at, "expected a byte count of %zu for '%s' (%zu values of %zu bytes), found %llu", bytes, a->name, count, size,
                                             (unsigned long long)n);
        if (bytes > source_left(s))
            return vtkx_fail_byte(x, s->pos, "expected %zu bytes of '%s', found at most %zu before the end of the data", bytes, a->name, source_left(s));
    }
    unsigned char *raw = malloc(bytes ? bytes : 1);
    if (!raw) return vtkx_no_memory(x, at);
    int rc = x->zlib ? read_compressed(s, a, bytes, raw) : source_read(s, raw, bytes, a->name);
    for (size_t i = 0; rc == 0 && i < count; i++) out[i] = decode_value(raw + i * size, a->kind, x->big_endian);
    free(raw);
    return rc;
}

/* Refuses a count that the array's data cannot hold, before anything is
 * allocated for it: two characters a number in ascii, three bytes per four
 * characters of base64, zlib's best ratio when compressed. */
int vtkx_check_room(xml *x, const array_info *a, size_t tuples)
{
    const xnode *nd = &x->nodes[a->node];
    char format[32];
    vtkx_attr(x, a->node, "format", format, sizeof format);
    if (tuples > TG_FORMAT_MAX_IDS / (size_t)a->components)
        return vtkx_fail_text(x, nd->pos, "expected at most %u values in '%s', found %zu", TG_FORMAT_MAX_IDS, a->name, tuples * (size_t)a->components);
    size_t count = tuples * (size_t)a->components;
    if (!strcmp(format, "ascii")) {
        if (count > (nd->text_len + 1) / 2)
            return vtkx_fail_text(x, nd->text_len ? nd->text : nd->pos, "expected %zu numbers in '%s', found only %zu characters", count, a->name,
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
        return vtkx_fail_text(x, nd->pos, "expected %zu values in '%s', found room for at most %zu in its %s data", count, a->name, room / size, format);
    return 0;
}

/* The values of a DataArray (tuples x its components) into out. */
int vtkx_read_data(xml *x, const array_info *a, size_t tuples, double *out)
{
    char format[32], off[40];
    size_t k = a->node, count = tuples * (size_t)a->components;
    vtkx_attr(x, k, "format", format, sizeof format);
    if (!strcmp(format, "ascii")) {
        x->seen[0] = 1;
        return read_ascii(x, a, count, out);
    }
    if (x->zlib) x->seen[4] = 1;
    source s = {.x = x, .base64 = 1};
    if (!strcmp(format, "binary")) {
        const xnode *nd = &x->nodes[k];
        s.pos = nd->text_len ? nd->text : nd->pos;
        s.end = nd->text_len ? nd->text + nd->text_len : nd->pos;
        x->seen[1] = 1;
        return read_binary(x, a, count, out, &s);
    }
    if (strcmp(format, "appended") != 0)
        return vtkx_fail_text(x, vtkx_attr_pos(x, k, "format"), "expected format=\"ascii\", \"binary\" or \"appended\" in '%s', found \"%s\"", a->name, format);
    if (!x->have_appended) return vtkx_fail_text(x, x->nodes[k].pos, "expected an <AppendedData> section for '%s' (format=\"appended\"), found none", a->name);
    char *end = off;
    unsigned long long o = 0;
    if (vtkx_attr(x, k, "offset", off, sizeof off) != 0)
        return vtkx_fail_text(x, x->nodes[k].pos, "expected an offset attribute in '%s' (format=\"appended\"), found none", a->name);
    if (off[0] >= '0' && off[0] <= '9') o = strtoull(off, &end, 10);
    if (end == off || *end || o > x->appended_end - x->appended)
        return vtkx_fail_text(x, vtkx_attr_pos(x, k, "offset"), "expected an offset from 0 to %zu (the appended data's size) in '%s', found \"%s\"",
                             x->appended_end - x->appended, a->name, off);
    s.pos = x->appended + (size_t)o;
    s.end = x->appended_end;
    s.base64 = x->appended_base64;
    x->seen[x->appended_base64 ? 3 : 2] = 1;
    return read_binary(x, a, count, out, &s);
}
