#define _POSIX_C_SOURCE 200809L /* popen */
/* The sample data: the digestive models are exactly what the generator
 * writes, lie where the seed geometry can draw them, and the thesis models
 * are as printed. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"

static char *run(const char *command, size_t *size)
{
    FILE *p = popen(command, "r");
    assert_non_null(p);
    size_t cap = 1 << 20, n = 0, got;
    char *buf = malloc(cap);
    while ((got = fread(buf + n, 1, cap - n, p)) > 0) {
        n += got;
        if (n == cap) buf = realloc(buf, cap *= 2);
    }
    assert_int_equal(pclose(p), 0);
    *size = n;
    return buf;
}

static void check_generated(const char *mode, const char *path)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "./build/gen-digestive %s", mode);
    const char *gen = getenv("GEN");
    if (gen) snprintf(cmd, sizeof cmd, "%s %s", gen, mode);
    size_t n, m;
    char *made = run(cmd, &n);
    char *stored = tg_read_text(path, &m);
    assert_non_null(stored);
    assert_int_equal(n, m);
    assert_memory_equal(made, stored, n);
    free(made);
    free(stored);
}

static void test_digestive_files_are_the_generator_output(void **state)
{
    (void)state;
    check_generated("plane", "data/digestive.txt");
    check_generated("3d", "data/digestive-3d.txt");
}

static void test_digestive_model_shape(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/digestive.txt", &c, &err), 0);
    assert_true(c.row_count > 2600 && c.row_count < 2800);
    assert_true(c.has_angle && c.has_color);
    int colours_differ = 0;
    for (size_t i = 0; i < c.row_count; i++) {
        assert_true(c.rows[i].x == 0.0);  /* the YZ plane: seed geometry draws it right */
        colours_differ |= c.rows[i].r != c.rows[0].r;
    }
    assert_true(colours_differ);
    tg_centreline_free(&c);
    assert_int_equal(tg_centreline_load("data/digestive-3d.txt", &c, &err), 0);
    assert_true(!c.has_angle && c.row_count > 2600);
    int off_plane = 0;
    for (size_t i = 0; i < c.row_count; i++) off_plane += c.rows[i].x > 1.0 || c.rows[i].x < -1.0;
    assert_true(off_plane > 500);
    tg_centreline_free(&c);
}

static void test_thesis_models_as_printed(void **state)
{
    (void)state;
    tg_centreline c;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/model2.txt", &c, &err), 0);
    assert_int_equal(c.row_count, 28);
    assert_true(c.rows[7].y == 6.5 && c.rows[7].angle == -45 && c.rows[7].major == 0.706);
    assert_true(c.rows[27].y == -4 && c.rows[27].z == 6 && c.rows[0].r == 0.977f);
    tg_centreline_free(&c);
    assert_int_equal(tg_centreline_load("data/model3.txt", &c, &err), 0);
    assert_int_equal(c.row_count, 14);
    assert_true(c.rows[3].z == 2.5 && c.rows[3].angle == -45 && c.rows[13].z == 5 && c.rows[0].g == 1.0f);
    tg_centreline_free(&c);
    assert_int_equal(tg_centreline_load("data/network.txt", &c, &err), 0);
    assert_true(c.path_count >= 3);
    tg_centreline_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_digestive_files_are_the_generator_output),
        cmocka_unit_test(test_digestive_model_shape),
        cmocka_unit_test(test_thesis_models_as_printed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
