/* Timing helpers shared by the benchmark programs. */
#ifndef TG_BENCH_TIMING_H
#define TG_BENCH_TIMING_H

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

#endif
