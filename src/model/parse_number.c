/* Decimal numbers as centreline files write them, read exactly (parse.h). */
#include "parse.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"

/* Decimal to double. Up to 15 significant digits with a power of ten up to
 * 22 this is exact and correctly rounded (Clinger's fast path), the same on
 * every platform; longer numbers go to strtod, which glibc, musl and
 * mingw-w64 round correctly in the C locale (we never call setlocale). */
int tg_number_parse(const token *t, double *value)
{
    static const double pow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char *s = t->text, *end = t->text + t->length;
    int negative = 0, digits = 0, significant = 0, exp10 = 0;
    unsigned long long mantissa = 0;
    if (s < end && (*s == '+' || *s == '-')) negative = *s++ == '-';
    for (; s < end && isdigit((unsigned char)*s); s++, digits++) {
        if (mantissa == 0 && *s == '0') continue;
        if (significant < 19) mantissa = mantissa * 10 + (unsigned)(*s - '0'), significant++;
        else exp10++;
    }
    if (s < end && *s == '.') {
        for (s++; s < end && isdigit((unsigned char)*s); s++, digits++) {
            if (mantissa == 0 && *s == '0') { exp10--; continue; }
            if (significant < 19) mantissa = mantissa * 10 + (unsigned)(*s - '0'), significant++, exp10--;
        }
    }
    if (digits == 0) return -1;
    if (s < end && (*s == 'e' || *s == 'E')) {
        s++;
        int eneg = 0, edigits = 0, e = 0;
        if (s < end && (*s == '+' || *s == '-')) eneg = *s++ == '-';
        for (; s < end && isdigit((unsigned char)*s); s++, edigits++)
            if (e < 100000) e = e * 10 + (*s - '0');
        if (edigits == 0) return -1;
        exp10 += eneg ? -e : e;
    }
    if (s != end) return -1;
    if (t->length > TG_MAX_NUMBER) return -2;  /* said as such: the limit is not a typo */
    if (mantissa == 0) {
        *value = negative ? -0.0 : 0.0;
        return 0;
    }
    if (significant <= 15 && exp10 >= -22 && exp10 <= 22) {
        double m = (double)mantissa;
        *value = exp10 >= 0 ? m * pow10[exp10] : m / pow10[-exp10];
    } else {
        char buf[TG_MAX_NUMBER + 1];
        memcpy(buf, t->text, t->length);
        buf[t->length] = 0;
        errno = 0;
        *value = strtod(buf, NULL);  /* +-HUGE_VAL (infinite) on overflow */
        return 0;
    }
    if (negative) *value = -*value;
    return 0;
}

int tg_parse_decimal(const char *text, size_t length, double *value)
{
    token t = {text, length, 0};
    return tg_number_parse(&t, value);
}

int tg_token_is_word(const token *t, const char *word)
{
    size_t n = strlen(word), i = 0;
    const char *s = t->text;
    size_t len = t->length;
    if (len && (*s == '+' || *s == '-')) s++, len--;
    if (len != n) return 0;
    for (; i < n; i++)
        if (tolower((unsigned char)s[i]) != word[i]) return 0;
    return 1;
}

/* A first line is data, not a header, when its first token begins as a
 * number does, so that "0;0;0;0.5" or a too-long number is reported as the
 * bad number it is rather than as a header without an X column. */
int tg_token_starts_number(const token *t)
{
    size_t i = 0;
    if (i < t->length && (t->text[i] == '+' || t->text[i] == '-')) i++;
    if (i < t->length && t->text[i] == '.') i++;
    return (i < t->length && isdigit((unsigned char)t->text[i])) || tg_token_is_word(t, "nan") || tg_token_is_word(t, "inf") ||
           tg_token_is_word(t, "infinity");
}
