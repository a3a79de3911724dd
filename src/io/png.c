/* PNG reading and writing with libpng (libpng manual, sections III and IV).
 * libpng reports errors by longjmp; we catch them with setjmp and turn them
 * into a message. Writes go to a temporary file that is renamed into place. */
#include "3dgen/image.h"
#include "io.h"

#include <errno.h>
#include <png.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    char message[256];
} png_failure;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_failure *f = png_get_error_ptr(png);
    snprintf(f->message, sizeof f->message, "%s", msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* warnings (e.g. unknown chunks) do not fail a read */
}

/* Is every pixel opaque? Then the file is RGB: a quarter less to compress
 * (3dgen fly: 3.0 ms instead of 3.7 for a 500x500 frame, and 16% smaller),
 * and it decodes to the same RGBA pixels. */
static int opaque(const uint8_t *rgba, int w, int h)
{
    size_t n = (size_t)w * (size_t)h * 4u;
    uint8_t all = 255;
    for (size_t i = 3; i < n; i += 4) all &= rgba[i];
    return all == 255;
}

/* The image through png and info, which libpng left ready: every call may
 * longjmp out (on_png_error). */
static void write_image(png_structp png, png_infop info, FILE *f, const uint8_t *rgba, int w, int h, int level,
                        png_bytep *rows)
{
    png_init_io(png, f);
    png_set_compression_level(png, level);
    /* At the fast levels (3dgen fly), no row filter: libpng's adaptive
     * choice tries all five on every row and costs two thirds of the time,
     * and our smooth images, with their long exact repeats, compress better
     * unfiltered anyway (a 500x500 frame inside the tract: 3.6 ms and
     * 100 kB, against 10 ms and 148 kB with the filters). */
    if (level <= 1) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    int rgb = opaque(rgba, w, h);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    for (int y = 0; y < h; y++) rows[y] = (png_bytep)(rgba + (size_t)y * (size_t)w * 4u);
    png_write_info(png, info);
    if (rgb) png_set_filler(png, 0, PNG_FILLER_AFTER);  /* on writing: drop the 4th byte of each pixel */
    png_write_image(png, rows);
    png_write_end(png, NULL);
}

static int write_png_stream(FILE *f, const uint8_t *rgba, int w, int h, int level, png_failure *fail)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, fail, on_png_error, on_png_warning);
    if (!png) return -1;
    png_infop info = png_create_info_struct(png);
    png_bytep *rows = malloc((size_t)h * sizeof *rows);
    int rc = -1;  /* set only once nothing can longjmp, so it needs no volatile (C11 7.13.2.1) */
    if (!info || !rows) {
        snprintf(fail->message, sizeof fail->message, "out of memory");
    } else if (!setjmp(png_jmpbuf(png))) {
        write_image(png, info, f, rgba, w, h, level, rows);
        rc = 0;
    }
    free(rows);
    png_destroy_write_struct(&png, info ? &info : NULL);
    return rc;
}

int tg_png_write_with(const char *path, const uint8_t *rgba, int w, int h, int level, const tg_temp_hook *hook,
                      char *err, size_t n)
{
    tg_atomic_file out;
    if (tg_atomic_open(&out, path, hook, err, n) != 0) return -1;
    png_failure fail = {""};
    if (write_png_stream(out.f, rgba, w, h, level, &fail) != 0) {
        tg_io_error(err, n, "cannot write %s: %s", path, fail.message);
        tg_atomic_abort(&out);
        return -1;
    }
    return tg_atomic_commit(&out, err, n);
}

int tg_png_write(const char *path, const uint8_t *rgba, int w, int h, int level, char *err, size_t n)
{
    return tg_png_write_with(path, rgba, w, h, level, NULL, err, n);
}

/* The image through png and info into *pixels and *rows, which it
 * allocates: every call may longjmp out (on_png_error), leaving them for
 * the caller to free. */
static void read_image(png_structp png, png_infop info, FILE *f, tg_image *out, uint8_t *volatile *pixels,
                       png_bytep *volatile *rows)
{
    png_init_io(png, f);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (w == 0 || h == 0 || w > 65536 || h > 65536) png_error(png, "image size out of range");
    /* Expand everything to 8-bit RGBA (libpng manual, "Transformations"). */
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    *pixels = malloc((size_t)w * h * 4u);
    *rows = malloc(h * sizeof **rows);
    if (!*pixels || !*rows) png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < h; y++) (*rows)[y] = *pixels + (size_t)y * w * 4u;
    png_read_image(png, *rows);
    png_read_end(png, NULL);
    out->width = (int)w;
    out->height = (int)h;
}

static int read_png_stream(FILE *f, tg_image *out, png_failure *fail)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, fail, on_png_error, on_png_warning);
    if (!png) return -1;
    png_infop info = png_create_info_struct(png);
    /* volatile: both change after setjmp and are freed after a longjmp (C11 7.13.2.1) */
    png_bytep *volatile rows = NULL;
    uint8_t *volatile pixels = NULL;
    int rc = -1;  /* set only once nothing can longjmp, so it needs no volatile */
    /* setjmp as the whole condition of its own if (C11 7.13.1.1) */
    if (info) {
        if (!setjmp(png_jmpbuf(png))) {
            read_image(png, info, f, out, &pixels, &rows);
            out->rgba = pixels;
            rc = 0;
        }
    }
    free(rows);
    if (rc != 0) free(pixels);
    png_destroy_read_struct(&png, info ? &info : NULL, NULL);
    return rc;
}

int tg_png_read(const char *path, tg_image *out, char *err, size_t n)
{
    memset(out, 0, sizeof *out);
    FILE *f = fopen(path, "rb");
    if (!f) {
        tg_io_error(err, n, "cannot open %s: %s", path, strerror(errno));
        return -1;
    }
    png_failure fail = {""};
    int rc = read_png_stream(f, out, &fail);
    fclose(f);
    if (rc != 0) {
        tg_io_error(err, n, "cannot read %s: %s", path, fail.message[0] ? fail.message : "not a PNG file");
        return -1;
    }
    return 0;
}

void tg_image_free(tg_image *image)
{
    free(image->rgba);
    image->rgba = NULL;
    image->width = image->height = 0;
}
