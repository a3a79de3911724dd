/* Deterministic elementary functions.
 *
 * libm's sin, cos, exp and pow differ between C libraries in the last bit,
 * which would change pixels from one platform to the next. These versions use
 * only + - * / and the exactly specified rint, frexp and ldexp, evaluated in a
 * fixed order in double precision. They are accurate to a few double ulp on
 * the ranges the renderer uses, which is far below one float ulp once the
 * result is rounded to float.
 */
#include "3dgen/maths.h"

#include <float.h>
#include <math.h>

/* float and double expressions must be evaluated in their own type, or
 * intermediate results would differ between x87 and SSE (C11 5.2.4.2.2). */
_Static_assert(FLT_EVAL_METHOD == 0, "3Dgen needs FLT_EVAL_METHOD == 0 (use SSE2 maths)");

/* pi/2 split so that k * PIO2_HI is exact for |k| < 2^20 (Cody and Waite). */
static const double PIO2_HI = 1.57079632673412561417e+00;
static const double PIO2_LO = 6.07710050650619224932e-11;
static const double TWO_OVER_PI = 6.36619772367581382433e-01;

/* Taylor series on |r| <= pi/4; the truncation error is below 1e-19. */
static double sin_kernel(double r)
{
    double r2 = r * r;
    double p = 1.0 / 355687428096000.0;          /* 1/17! */
    p = p * r2 - 1.0 / 1307674368000.0;          /* 1/15! */
    p = p * r2 + 1.0 / 6227020800.0;             /* 1/13! */
    p = p * r2 - 1.0 / 39916800.0;               /* 1/11! */
    p = p * r2 + 1.0 / 362880.0;                 /* 1/9!  */
    p = p * r2 - 1.0 / 5040.0;                   /* 1/7!  */
    p = p * r2 + 1.0 / 120.0;                    /* 1/5!  */
    p = p * r2 - 1.0 / 6.0;                      /* 1/3!  */
    return r + r * r2 * p;
}

static double cos_kernel(double r)
{
    double r2 = r * r;
    double p = 1.0 / 6402373705728000.0;         /* 1/18! */
    p = p * r2 - 1.0 / 20922789888000.0;         /* 1/16! */
    p = p * r2 + 1.0 / 87178291200.0;            /* 1/14! */
    p = p * r2 - 1.0 / 479001600.0;              /* 1/12! */
    p = p * r2 + 1.0 / 3628800.0;                /* 1/10! */
    p = p * r2 - 1.0 / 40320.0;                  /* 1/8!  */
    p = p * r2 + 1.0 / 720.0;                    /* 1/6!  */
    p = p * r2 - 1.0 / 24.0;                     /* 1/4!  */
    p = p * r2 + 0.5;
    return 1.0 - r2 * p;
}

/* sin or cos of (r + quadrant * pi/2), |r| <= pi/4. */
static double sin_quadrant(double r, long quadrant)
{
    switch (quadrant & 3) {
    case 0: return sin_kernel(r);
    case 1: return cos_kernel(r);
    case 2: return -sin_kernel(r);
    default: return -cos_kernel(r);
    }
}

double tg_sin(double x)
{
    if (!(x == x) || x - x != 0.0) return x - x;  /* NaN for NaN and +-inf */
    double k = rint(x * TWO_OVER_PI);
    double r = (x - k * PIO2_HI) - k * PIO2_LO;
    return sin_quadrant(r, (long)fmod(k, 4.0));
}

double tg_cos(double x)
{
    if (!(x == x) || x - x != 0.0) return x - x;
    double k = rint(x * TWO_OVER_PI);
    double r = (x - k * PIO2_HI) - k * PIO2_LO;
    return sin_quadrant(r, (long)fmod(k, 4.0) + 1);
}

/* In degrees the reduction by 90 is exact, so right angles give exact 0 and 1
 * (the thesis rings are built at whole degrees, thesis section 4.7.1). */
double tg_sin_deg(double d)
{
    if (!(d == d) || d - d != 0.0) return d - d;
    double k = rint(d / 90.0);
    double r = d - k * 90.0;
    return sin_quadrant(r * (TG_PI / 180.0), (long)fmod(k, 4.0));
}

double tg_cos_deg(double d)
{
    if (!(d == d) || d - d != 0.0) return d - d;
    double k = rint(d / 90.0);
    double r = d - k * 90.0;
    return sin_quadrant(r * (TG_PI / 180.0), (long)fmod(k, 4.0) + 1);
}

static const double LN2_HI = 6.93147180369123816490e-01;
static const double LN2_LO = 1.90821492927058770002e-10;

double tg_exp(double x)
{
    if (!(x == x)) return x;
    if (x > 709.0) return HUGE_VAL;
    if (x < -745.0) return 0.0;
    double k = rint(x / (LN2_HI + LN2_LO));
    double r = (x - k * LN2_HI) - k * LN2_LO;     /* |r| <= ln2 / 2 */
    double p = 1.0 / 6227020800.0;                /* Taylor to r^13 */
    static const double inv_fact[] = {
        1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0,
        1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0,
        1.0 / 6.0, 0.5, 1.0, 1.0};
    for (unsigned i = 0; i < sizeof inv_fact / sizeof inv_fact[0]; i++)
        p = p * r + inv_fact[i];
    return ldexp(p, (int)k);
}

double tg_log(double x)
{
    if (!(x > 0.0)) return x == 0.0 ? -HUGE_VAL : (x - x) / (x - x);
    if (x - x != 0.0) return x;                    /* +inf */
    int e;
    double m = frexp(x, &e);                       /* x = m * 2^e, m in [0.5, 1) */
    if (m < 0.70710678118654752440) { m *= 2.0; e -= 1; }
    double s = (m - 1.0) / (m + 1.0);              /* |s| <= 0.1716 */
    double s2 = s * s;
    double p = 1.0 / 23.0;                         /* atanh series to s^23 */
    for (int n = 21; n >= 1; n -= 2)
        p = p * s2 + 1.0 / n;
    return e * LN2_HI + (e * LN2_LO + 2.0 * s * p);
}

double tg_pow(double x, double y)
{
    if (y == 0.0) return 1.0;
    if (x == 0.0) return y > 0.0 ? 0.0 : HUGE_VAL;
    /* Small whole exponents (GL's default shininess values) multiply exactly
     * in a fixed order: square-and-multiply over the bits of y. */
    if (y > 0.0 && y <= 1024.0 && y == rint(y)) {
        double result = 1.0, base = x;
        for (unsigned n = (unsigned)y; n; n >>= 1) {
            if (n & 1u) result *= base;
            base *= base;
        }
        return result;
    }
    return tg_exp(y * tg_log(x));
}
