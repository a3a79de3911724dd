/* 3dgen explain's numbers and strings, as its two formats print them.
 *
 * Every real number of the report goes through these, so that neither
 * format ever shows inf or nan (which no JSON parser takes, RFC 8259 having
 * no such numbers). A value the pipeline leaves undefined (the divide by w
 * of a vertex on the eye's plane, w = 0, which the clipper replaces before
 * anything uses it) or one that is not finite is printed as
 * "undefined (REASON)" in the text and in JSON as null beside a member
 * NAME_undefined holding the reason. */
#include <math.h>
#include <stdio.h>

#include "explain.h"

/* Why the n values cannot be printed: the caller's cause when it knows
 * they are undefined, else what is wrong with the first one that is not
 * finite; NULL when they are all numbers. */
static const char *undefined_reason(const double *v, int n, const char *cause)
{
    if (cause) return cause;
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return isnan(v[i]) ? "not a number" : "infinite";
    return NULL;
}

/* The n values in the style, or "undefined (REASON)"; 1 if they were
 * undefined. */
int tg_text_numbers(FILE *f, const number_style *style, const double *v, int n, const char *cause)
{
    const char *why = undefined_reason(v, n, cause);
    if (why) {
        fprintf(f, "undefined (%s)", why);
        return 1;
    }
    fputs(style->open, f);
    for (int i = 0; i < n; i++)
        fprintf(f, style->fixed ? "%s%.*f" : "%s%.*g", i ? style->separator : "", style->precision, v[i]);
    fputs(style->close, f);
    return 0;
}

int tg_text_number(FILE *f, double v, int fixed, int precision)
{
    const number_style style = {.open = "", .separator = "", .close = "", .fixed = fixed, .precision = precision};
    return tg_text_numbers(f, &style, &v, 1, NULL);
}

/* A JSON string: quotes, backslashes and control bytes escaped. */
void tg_json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\') fprintf(f, "\\%c", *p);
        else if (*p < 0x20 || *p == 0x7f) fprintf(f, "\\u%04x", *p);
        else fputc(*p, f);
    }
    fputc('"', f);
}

/* "name":null,"name_undefined":"REASON" and 1 when the n values cannot be
 * printed; else "name": and 0. */
static int json_member(FILE *f, const char *name, const double *v, int n, const char *cause)
{
    const char *why = undefined_reason(v, n, cause);
    if (!why) {
        fprintf(f, "\"%s\":", name);
        return 0;
    }
    fprintf(f, "\"%s\":null,\"%s_undefined\":", name, name);
    tg_json_string(f, why);
    return 1;
}

/* "name":[a,b,...] with significant digits, or null with its reason. */
void tg_json_numbers(FILE *f, const char *name, const double *v, int n, int digits, const char *cause)
{
    if (json_member(f, name, v, n, cause)) return;
    fputc('[', f);
    for (int i = 0; i < n; i++) fprintf(f, "%s%.*g", i ? "," : "", digits, v[i]);
    fputc(']', f);
}

void tg_json_number(FILE *f, const char *name, double v, int digits)
{
    if (!json_member(f, name, &v, 1, NULL)) fprintf(f, "%.*g", digits, v);
}

/* Whole numbers cannot be undefined by themselves, but are when what they
 * come from is (the snapped values of an undefined window position). */
void tg_json_integers(FILE *f, const char *name, const int64_t *v, int n, const char *cause)
{
    if (cause) {
        fprintf(f, "\"%s\":null,\"%s_undefined\":", name, name);
        tg_json_string(f, cause);
        return;
    }
    fprintf(f, "\"%s\":[", name);
    for (int i = 0; i < n; i++) fprintf(f, "%s%lld", i ? "," : "", (long long)v[i]);
    fputc(']', f);
}

void tg_json_color(FILE *f, const char *name, tg_color c)
{
    const double rgba[4] = {c.r, c.g, c.b, c.a};
    tg_json_numbers(f, name, rgba, 4, 6, NULL);
}

