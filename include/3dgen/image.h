/* 3dgen/image.h - PNG files through libpng, outside the renderer core.
 *
 * Writing is all or nothing: the image goes to a temporary file beside the
 * target, which is renamed over it only once libpng and the C library have
 * reported success. Every failure is returned with a message, never ignored.
 * Links against: libpng (and the zlib it uses); pkg-config's
 * Requires.private brings them in for a static link.
 */
#ifndef TG_IMAGE_H
#define TG_IMAGE_H

#include <stddef.h>
#include <stdint.h>

typedef struct tg_image {
    int width, height;
    uint8_t *rgba;  /* width * height * 4, top row first */
} tg_image;

/* 0 on success; otherwise -1 and a one-line message in err. `level` is the
 * zlib level 0..9. */
int tg_png_write(const char *path, const uint8_t *rgba, int width, int height, int level,
                 char *err, size_t err_size);
/* Decodes any PNG to RGBA8. 0 on success; -1 and a message otherwise. */
int tg_png_read(const char *path, tg_image *out, char *err, size_t err_size);
void tg_image_free(tg_image *image);

/* Writes `size` bytes with the same temporary-file-and-rename discipline. */
int tg_write_file_atomic(const char *path, const void *data, size_t size, char *err, size_t err_size);

/* For writers that stream: tg_atomic_open creates a temporary file beside
 * `path` (its name goes to out->tmp); tg_atomic_commit closes it and renames
 * it over `path` if every write succeeded, else removes it; tg_atomic_abort
 * removes it. All return 0 or -1 with a message. */
#include <stdio.h>
typedef struct tg_atomic_file {
    FILE *f;
    char tmp[4096];
    const char *path;
} tg_atomic_file;
int tg_atomic_open(tg_atomic_file *out, const char *path, char *err, size_t err_size);
int tg_atomic_commit(tg_atomic_file *a, char *err, size_t err_size);
void tg_atomic_abort(tg_atomic_file *a);

#endif
