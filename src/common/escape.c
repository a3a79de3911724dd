/* Input text quoted in messages, escaped where it would not show as itself. */
#include "3dgen/text.h"

#include <stdio.h>
#include <string.h>

size_t tg_utf8_sequence(const char *text, size_t n, unsigned long *code)
{
    const unsigned char *s = (const unsigned char *)text;
    size_t len = s[0] >= 0xF0 ? 4 : s[0] >= 0xE0 ? 3 : s[0] >= 0xC0 ? 2 : 0;
    if (len == 0 || s[0] > 0xF4 || len > n) return 0;
    unsigned long c = s[0] & (0x7F >> len);
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80) return 0;
        c = c << 6 | (s[i] & 0x3F);
    }
    static const unsigned long least[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (c < least[len] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return 0;
    *code = c;
    return len;
}

/* Characters that print as nothing or as a plain space, and C1 controls:
 * shown escaped, since they are what a reader could not tell apart. */
static int invisible(unsigned long c)
{
    return c < 0xA0 || c == 0xA0 || c == 0xAD || (c >= 0x2000 && c <= 0x200F) || (c >= 0x2028 && c <= 0x202F) ||
           (c >= 0x205F && c <= 0x206F) || c == 0x3000 || c == 0xFEFF;
}

const char *tg_escape_text(const char *text, size_t length, size_t max_chars, char *buf, size_t size)
{
    static const char more[] = "...";
    const unsigned char *s = (const unsigned char *)text;
    size_t in = 0, out = 0, chars = 0;
    if (size == 0) return buf;
    if (size <= sizeof more) {
        buf[0] = 0;
        return buf;
    }
    size_t room = size - sizeof more;  /* always space for "..." and the NUL */
    while (in < length && chars < max_chars) {
        unsigned long code = 0;
        size_t len = s[in] >= 0x80 ? tg_utf8_sequence(text + in, length - in, &code) : 0;
        int plain = len ? !invisible(code) : s[in] >= 0x20 && s[in] < 0x7F;
        size_t take = plain ? (len ? len : 1) : 1, need = plain ? take : 4;
        if (!plain && len) take = len, need = 4 * len;  /* an invisible character: each of its bytes */
        if (out + need > room) break;
        if (plain)
            memcpy(buf + out, s + in, take);
        else
            for (size_t i = 0; i < take; i++) snprintf(buf + out + 4 * i, 5, "\\x%02x", s[in + i]);
        out += need, in += take, chars++;
    }
    if (in < length) memcpy(buf + out, more, sizeof more - 1), out += sizeof more - 1;
    buf[out] = 0;
    return buf;
}
