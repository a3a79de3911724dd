/* make check-thesis: 3dgen's seed preset against the thesis program itself.
 *
 *     thesis-compare DIR VIEW...
 *
 * For each VIEW, DIR holds VIEW.ppm and VIEW-layout.ppm, the thesis
 * program's 3Dgen and Layout windows (binary PPM, as its capture harness
 * writes them), and VIEW.png and VIEW-layout.png, 3dgen's renders of the
 * same state. Prints the mean absolute difference per channel (0..255) of
 * each pair, and requires every one to be at most 0.1 and each main-window
 * render to be nearer its own reference than any other view's. Exit status
 * 0 when all hold, 1 otherwise, 2 when a file cannot be read. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"

#define LIMIT 0.1

typedef struct { int width, height; unsigned char *rgb; } picture;

static int read_token(FILE *f, long *value)
{
    int c;
    while ((c = fgetc(f)) == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '#')
        if (c == '#')
            while ((c = fgetc(f)) != '\n' && c != EOF) {}
    long v = 0;
    int digits = 0;
    for (; c >= '0' && c <= '9' && v < 1000000; c = fgetc(f), digits++) v = v * 10 + (c - '0');
    *value = v;
    return digits > 0 ? 0 : -1;  /* the one white space byte after it is consumed */
}

static int read_ppm(const char *path, picture *p)
{
    FILE *f = fopen(path, "rb");
    long w = 0, h = 0, max = 0;
    if (!f) return fprintf(stderr, "thesis-compare: cannot open %s\n", path), -1;
    int ok = fgetc(f) == 'P' && fgetc(f) == '6' && read_token(f, &w) == 0 && read_token(f, &h) == 0 &&
             read_token(f, &max) == 0 && max == 255 && w > 0 && h > 0 && w <= 16384 && h <= 16384;
    p->width = (int)w, p->height = (int)h;
    p->rgb = ok ? malloc((size_t)w * (size_t)h * 3) : NULL;
    ok = ok && p->rgb && fread(p->rgb, 3, (size_t)w * (size_t)h, f) == (size_t)w * (size_t)h;
    fclose(f);
    if (!ok) {
        free(p->rgb);
        return fprintf(stderr, "thesis-compare: %s: expected a binary PPM of 8-bit RGB, found something else\n", path), -1;
    }
    return 0;
}

static int read_png(const char *path, picture *p)
{
    tg_image img;
    char err[512];
    if (tg_png_read(path, &img, err, sizeof err) != 0) return fprintf(stderr, "thesis-compare: %s\n", err), -1;
    size_t n = (size_t)img.width * (size_t)img.height;
    p->width = img.width, p->height = img.height;
    p->rgb = malloc(n * 3);
    if (!p->rgb) return tg_image_free(&img), -1;
    for (size_t i = 0; i < n; i++) memcpy(p->rgb + 3 * i, img.rgba + 4 * i, 3);
    tg_image_free(&img);
    return 0;
}

/* Mean absolute difference per channel, or -1 if the sizes differ. */
static double mean_difference(const picture *a, const picture *b)
{
    if (a->width != b->width || a->height != b->height) return -1;
    size_t n = (size_t)a->width * (size_t)a->height * 3;
    unsigned long long sum = 0;
    for (size_t i = 0; i < n; i++) sum += (unsigned)abs(a->rgb[i] - b->rgb[i]);
    return (double)sum / (double)n;
}

static int load(const char *dir, const char *view, const char *suffix, picture *p)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s%s", dir, view, suffix);
    return strstr(suffix, ".png") ? read_png(path, p) : read_ppm(path, p);
}

int main(int argc, char **argv)
{
    if (argc < 3) return fprintf(stderr, "usage: thesis-compare DIR VIEW...\n"), 2;
    int views = argc - 2, failed = 0;
    picture *ref = calloc((size_t)views, sizeof *ref), *ours = calloc((size_t)views, sizeof *ours);
    picture ref_layout, ours_layout;
    double *layout = calloc((size_t)views, sizeof *layout);
    if (!ref || !ours || !layout) return 2;
    for (int v = 0; v < views; v++) {
        if (load(argv[1], argv[v + 2], ".ppm", &ref[v]) || load(argv[1], argv[v + 2], ".png", &ours[v]) ||
            load(argv[1], argv[v + 2], "-layout.ppm", &ref_layout) || load(argv[1], argv[v + 2], "-layout.png", &ours_layout))
            return 2;
        layout[v] = mean_difference(&ref_layout, &ours_layout);
        free(ref_layout.rgb), free(ours_layout.rgb);
    }
    printf("%-18s %10s %10s  %-22s %s\n", "view", "main MAD", "layout MAD", "nearest other (MAD)", "");
    for (int v = 0; v < views; v++) {
        double own = mean_difference(&ref[v], &ours[v]), nearest = -1;
        int other = -1;
        for (int w = 0; w < views; w++) {
            double d = w == v ? -1 : mean_difference(&ref[w], &ours[v]);
            if (d >= 0 && (nearest < 0 || d < nearest)) nearest = d, other = w;
        }
        int ok = own >= 0 && own <= LIMIT && layout[v] >= 0 && layout[v] <= LIMIT && (other < 0 || nearest > own);
        failed += !ok;
        printf("%-18s %10.4f %10.4f  %-14s %7.3f %s\n", argv[v + 2], own, layout[v], other >= 0 ? argv[other + 2] : "-",
               nearest, ok ? "ok" : "FAILED");
    }
    printf("(mean absolute difference per channel, 0-255; each at most %.1f)\n", LIMIT);
    printf("thesis: %d passed, %d failed\n", views - failed, failed);
    for (int v = 0; v < views; v++) free(ref[v].rgb), free(ours[v].rgb);
    free(ref), free(ours), free(layout);
    return failed ? 1 : 0;
}
