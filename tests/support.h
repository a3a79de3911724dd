/* Helpers shared by the test programs (cmocka). */
#ifndef TG_TEST_SUPPORT_H
#define TG_TEST_SUPPORT_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "3dgen/render.h"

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

#endif
