/* Helpers shared by the test programs (cmocka). */
#ifndef TG_TEST_SUPPORT_H
#define TG_TEST_SUPPORT_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "3dgen/model.h"
#include "3dgen/render.h"
#include "3dgen/scene.h"

/* Compares decoded pixels with tests/golden/NAME.png. With TG_UPDATE_GOLDEN=1
 * in the environment the golden is (re)written instead. On a mismatch writes
 * build/test-output/NAME.actual.png and NAME.diff.png and fails the test. */
void tg_assert_golden(const char *name, const uint8_t *rgba, int width, int height);
/* SHA-256 hex of width*height*4 bytes. */
void tg_hash_pixels(const uint8_t *rgba, int width, int height, char out[65]);
/* Reads a whole file into a malloc'd NUL-terminated buffer (NULL if missing). */
char *tg_read_text(const char *path, size_t *size);
/* A tg_executor run() calling the tasks on this thread, last first: for
 * checking that results do not depend on the order tasks run in. */
void tg_run_backwards(void *pool, size_t n, tg_task_fn fn, void *data);

/* A tg_allocator over malloc that counts the blocks it has out, and refuses
 * every block after the first `grant` (-1: none refused). */
typedef struct tg_counted_memory { long live, given, grant; } tg_counted_memory;
tg_allocator tg_counting_allocator(tg_counted_memory *m, long grant);

/* Built with AddressSanitizer (which cannot run under an address-space
 * limit, and takes more memory): 1, else 0. */
#if defined(__SANITIZE_ADDRESS__)
#define TG_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TG_SANITIZED 1
#endif
#endif
#ifndef TG_SANITIZED
#define TG_SANITIZED 0
#endif

/* The 3dgen under test: $BIN, or build/3dgen. */
const char *tg_test_bin(void);
/* The first line of the text file PATH in line ("" if it is missing). */
void tg_first_line(const char *path, char *line, size_t size);
/* In a list of "NAME HEX" lines (tests/golden/views.sha256), NAME's
 * SHA-256 into out: 1, or 0 if the list has no such name. */
int tg_stored_hash(const char *list, const char *name, char out[65]);
/* Runs `3dgen ARGS` with its standard output and error in OUT_DIR/stdout.txt
 * and stderr.txt; the exit status (-1 if it did not exit), and the first
 * line of stderr in first_line (if not NULL). */
int tg_run_3dgen(const char *out_dir, const char *args, char *first_line, size_t size);
/* The same, failing the test unless the status and first line are these. */
void tg_expect_3dgen(const char *out_dir, const char *args, int status, const char *message);
/* Entries of DIR whose names end in SUFFIX. */
int tg_count_entries(const char *dir, const char *suffix);
/* Writes TEXT to PATH (fails the test if it cannot). */
void tg_write_text(const char *path, const char *text);
/* A bad-input corpus: DIR/expected.tsv lists FILE, exit status and the first
 * line of stderr of `3dgen render DIR/FILE -o OUT.png`, which must leave an
 * existing OUT.png as it was. Fails unless every row holds and there are
 * `cases` of them. */
void tg_expect_bad_corpus(const char *dir, int cases);
/* Triangles [0, triangles) of a mesh, its positions (vertex_count of
 * them) welded exactly: 1 if every edge is shared by exactly two triangles
 * walking it opposite ways (closed, manifold, one winding) and no triangle
 * has two corners at one place; else 0, with what is wrong in why. */
int tg_closed_manifold(const float *positions, size_t vertex_count, const uint32_t *indices, size_t triangles, char *why,
                       size_t why_size);
/* Triangles [first, first + count) of a mesh of `triangles` against every
 * other triangle of it that shares no edge with them (corners compared by
 * position): the pairs where an edge of one passes through the inside of
 * the other (for two sharing a corner, the edge away from it), counted
 * once each; the first such pair found in *a, *b
 * (when there is one). Culled by a grid over the tested triangles' box. */
/* Whether segment pq passes through the inside of triangle abc. */
int tg_segment_crosses(const double p[3], const double q[3], const double a[3], const double b[3], const double c[3]);
size_t tg_mesh_crossings(const float *positions, const uint32_t *indices, size_t triangles, size_t first, size_t count,
                         size_t *a, size_t *b);

/* A centreline read from a file, or parsed from text named "t.txt", and a
 * tube built from it; each fails the test with the library's message. */
tg_centreline tg_test_load(const char *path);
tg_centreline tg_test_parse(const char *text);
tg_tube tg_test_build(const tg_centreline *c, tg_tube_options o);

/* A VTK XML (.vtp) or SWC (.swc, by its name) file through its reader and
 * made into paths, as 3dgen reads it; fails the test with the message. */
tg_centreline tg_test_load_tree(const char *path);
/* How many of the RGBA8 pixels of a and b differ by more than 2 levels in
 * a colour channel (the level of detail's measure, as the bench's). */
size_t tg_pixels_off(const uint8_t *a, const uint8_t *b, size_t pixels);
/* Fails the test unless the PNG files a and b decode to the same pixels. */
void tg_assert_same_image(const char *a, const char *b);

/* Text built up line by line (a centreline file made by a test): printf
 * into it; text is malloc'd, NUL-terminated. */
typedef struct tg_text { char *text; size_t size, room; } tg_text;
void tg_text_put(tg_text *b, const char *format, ...);

/* The facing stage (--stage facing) of a scene from a view, size x size,
 * as counts of white (the wall's outer side), red (its inner side) and
 * other non-black pixels. */
typedef struct tg_facing_count { long outer, inner, other; } tg_facing_count;
tg_facing_count tg_render_facing(const tg_scene *scene, const tg_view *view, int inner_cull, int size);

#endif
