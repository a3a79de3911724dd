#define _POSIX_C_SOURCE 200809L
/* The pictures in the docs are what the program makes today: every line of
 * docs/images.list is rendered again and compared, as decoded pixels, with
 * the file in docs/images/. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/image.h"

static void test_docs_images_are_current(void **state)
{
    (void)state;
    const char *bin = getenv("BIN") ? getenv("BIN") : "build/3dgen";
    assert_int_equal(system("mkdir -p build/test-output/docs"), 0);
    char *list = tg_read_text("docs/images.list", NULL);
    assert_non_null(list);
    int checked = 0;
    for (char *line = strtok(list, "\n"); line; line = strtok(NULL, "\n")) {
        if (line[0] == '#' || !line[0]) continue;
        char *space = strchr(line, ' ');
        assert_non_null(space);
        *space = 0;
        char cmd[1024], fresh[256], stored[256], err[600];
        snprintf(fresh, sizeof fresh, "build/test-output/docs/%s", line);
        snprintf(stored, sizeof stored, "docs/images/%s", line);
        snprintf(cmd, sizeof cmd, "%s %s -o %s >/dev/null", bin, space + 1, fresh);
        assert_int_equal(system(cmd), 0);
        tg_image a, b;
        assert_int_equal(tg_png_read(fresh, &a, err, sizeof err), 0);
        if (tg_png_read(stored, &b, err, sizeof err) != 0) fail_msg("%s (run make docs-images)", err);
        assert_int_equal(a.width, b.width);
        assert_int_equal(a.height, b.height);
        if (memcmp(a.rgba, b.rgba, (size_t)a.width * a.height * 4) != 0)
            fail_msg("%s is out of date: run make docs-images", stored);
        tg_image_free(&a);
        tg_image_free(&b);
        checked++;
    }
    free(list);
    assert_true(checked >= 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_docs_images_are_current)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
