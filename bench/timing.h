/* Timing helpers shared by the benchmark programs, and their measure of
 * how far two images differ. */
#ifndef TG_BENCH_TIMING_H
#define TG_BENCH_TIMING_H

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <time.h>

static inline double bench_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static inline int bench_compare(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The p-quantile (0.5: the median) of n samples; sorts them. */
static inline double bench_percentile(double *v, int n, double p)
{
    qsort(v, (size_t)n, sizeof *v, bench_compare);
    return v[(int)(p * (n - 1) + 0.5)];
}

/* The % of pixels whose colour differs by more than 2 levels in any of
 * r, g, b between two RGBA images of the same size. */
static inline double bench_percent_off(const uint8_t *a, const uint8_t *b, size_t pixels)
{
    size_t off = 0;
    for (size_t i = 0; i < 4 * pixels; i += 4) {
        int d = 0;
        for (int c = 0; c < 3; c++) d |= abs(a[i + c] - b[i + c]) > 2;
        off += (size_t)d;
    }
    return 100.0 * (double)off / (double)pixels;
}

#endif
