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

/* Told of each temporary file as it comes and goes, so that a program can
 * remove the ones still there when a signal ends it (3dgen's command layer
 * keeps such a registry; the library keeps none). `creating` is called just
 * before the temporary file `tmp` is made and returns a ticket for the other
 * two, or -1 to refuse (the write then fails); `created` says whether the
 * making succeeded; `gone` comes once the name is renamed away or removed. */
typedef struct tg_temp_hook {
    int (*creating)(void *self, const char *tmp);
    void (*created)(void *self, int ticket, int made);
    void (*gone)(void *self, int ticket);
    void *self;
} tg_temp_hook;

/* The longest output path, so that the temporary name beside it fits in
 * tg_atomic_file.tmp. */
#define TG_ATOMIC_TMP_SIZE 4096
#define TG_ATOMIC_PATH_MAX (TG_ATOMIC_TMP_SIZE - 16)
/* The longest name within a folder the temporary names are kept to (the
 * limit of the common file systems; the output's own may be as long). */
#define TG_ATOMIC_NAME_MAX 255

/* tg_png_write with a hook (NULL: none) told of its temporary file. */
int tg_png_write_with(const char *path, const uint8_t *rgba, int width, int height, int level,
                      const tg_temp_hook *hook, char *err, size_t err_size);

/* For writers that stream: tg_atomic_open creates a temporary file beside
 * `path` (its name goes to out->tmp), with the permission bits of the file
 * it will replace if there is one; tg_atomic_commit closes it and renames it
 * over `path` if every write succeeded, else removes it; tg_atomic_abort
 * removes it. `hook` (NULL: none) is told of the temporary file. All return
 * 0 or -1 with a message, which names `path`, never the temporary name. */
#include <stdio.h>
typedef struct tg_atomic_file {
    FILE *f;
    char tmp[TG_ATOMIC_TMP_SIZE];
    const char *path;
    const tg_temp_hook *hook;
    int ticket;
} tg_atomic_file;
int tg_atomic_open(tg_atomic_file *out, const char *path, const tg_temp_hook *hook, char *err, size_t err_size);
int tg_atomic_commit(tg_atomic_file *a, char *err, size_t err_size);
void tg_atomic_abort(tg_atomic_file *a);

#endif
