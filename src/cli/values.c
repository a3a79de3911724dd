/* The values options take. Every number is read as centreline files read
 * theirs (tg_parse_decimal): decimal only, so 0x10, inf, nan and " 5" are
 * refused everywhere, not accepted by one option and refused by a file. */
#include <math.h>
#include <string.h>

#include "3dgen/text.h"
#include "option_table.h"

int cli_read_decimal(const char *s, double lo, double hi, double *out)
{
    double v;
    if (tg_parse_decimal(s, strlen(s), &v) != 0 || !(v >= lo && v <= hi)) return -1;
    *out = v;
    return 0;
}

/* A whole number: the same reading, and no fraction. */
int cli_read_whole(const char *s, long lo, long hi, long *out)
{
    double v;
    if (cli_read_decimal(s, (double)lo, (double)hi, &v) != 0 || v != floor(v)) return -1;
    *out = (long)v;
    return 0;
}

/* "A,B" or "A,B,C" (count values) with each in [lo, hi]. */
int cli_read_list(const char *s, int count, double lo, double hi, double *out)
{
    char buf[256];
    if (strlen(s) >= sizeof buf) return -1;
    strcpy(buf, s);
    char *p = buf;
    for (int i = 0; i < count; i++) {
        char *comma = strchr(p, ',');
        if ((i < count - 1) != (comma != NULL)) return -1;  /* exactly count - 1 commas */
        if (comma) *comma = 0;
        if (cli_read_decimal(p, lo, hi, &out[i]) != 0) return -1;
        p = comma ? comma + 1 : p;
    }
    return 0;
}

int cli_read_size(const char *s, int *w, int *h)
{
    const char *x = strchr(s, 'x');
    if (!x) return -1;
    char a[32];
    if ((size_t)(x - s) >= sizeof a) return -1;
    memcpy(a, s, (size_t)(x - s));
    a[x - s] = 0;
    long lw, lh;
    if (cli_read_whole(a, 1, TG_MAX_SIZE, &lw) != 0 || cli_read_whole(x + 1, 1, TG_MAX_SIZE, &lh) != 0) return -1;
    *w = (int)lw, *h = (int)lh;
    return 0;
}

int cli_read_word(const char *s, const char *words, const char *also)
{
    size_t n = strlen(s);
    int place = 0;
    for (const char *w = words; w; w = strchr(w, '|'), w = w ? w + 1 : NULL, place++) {
        size_t len = strcspn(w, "|");
        if (len == n && !strncmp(w, s, n)) return place;
    }
    return also && !strcmp(s, also) ? place : -1;
}

const char *cli_words_text(const char *words, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = 0;
    for (const char *w = words; *w;) {
        size_t len = strcspn(w, "|");
        const char *next = w[len] ? w + len + 1 : w + len;
        const char *joint = w == words ? "" : *next ? ", " : " or ";
        int n = snprintf(buf + used, size - used, "%s%.*s", joint, (int)len, w);
        if (n < 0 || (size_t)n >= size - used) break;
        used += (size_t)n;
        w = next;
    }
    return buf;
}
