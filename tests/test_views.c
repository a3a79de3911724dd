#define _POSIX_C_SOURCE 200809L
/* Golden images of every thesis view, through the 3dgen command, compared as
 * decoded pixels with tests/golden/views/NAME.png and with the SHA-256 of the
 * decoded pixels listed in tests/golden/views.sha256 (one list for every
 * platform). TG_UPDATE_GOLDEN=1 rewrites both. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "3dgen/image.h"

#define OUT "build/test-output/views"
#define HASHES "tests/golden/views.sha256"

typedef struct { char name[64]; char args[256]; } view_case;

static view_case cases[128];
static int case_count;

static void copy(char *dst, size_t size, const char *src)
{
    assert_true(strlen(src) < size);
    memcpy(dst, src, strlen(src) + 1);
}

static void add(const char *name, const char *args)
{
    copy(cases[case_count].name, sizeof cases[0].name, name);
    copy(cases[case_count].args, sizeof cases[0].args, args);
    case_count++;
}

static void make_cases(void)
{
    static const char *models[] = {"model2", "model3"};
    static const char *presets[] = {"default", "seed"};
    static const char *views[][2] = {
        {"at1", "--at 1"}, {"at4", "--at 4"}, {"at9", "--at 9"}, {"back", "--at 1 --look back"},
        {"front", "--view front"}, {"rear", "--view back"}, {"left", "--view left"}, {"right", "--view right"},
        {"layout", "--at 4 --layout"},
    };
    char name[64], args[256];
    for (int m = 0; m < 2; m++)
        for (int p = 0; p < 2; p++)
            for (int v = 0; v < 9; v++) {
                snprintf(name, sizeof name, "%s-%s-%s", models[m], presets[p], views[v][0]);
                snprintf(args, sizeof args, "data/%s.txt --preset %s %s", models[m], presets[p], views[v][1]);
                add(name, args);
            }
    static const char *stages[] = {"wireframe", "depth", "normals", "flat", "unlit", "overdraw", "facing"};
    for (int s = 0; s < 7; s++) {
        snprintf(name, sizeof name, "model2-stage-%s", stages[s]);
        snprintf(args, sizeof args, "data/model2.txt --at 4 --stage %s", stages[s]);
        add(name, args);
        snprintf(name, sizeof name, "model3-stage-%s-right", stages[s]);
        snprintf(args, sizeof args, "data/model3.txt --view right --sides 24 --stage %s", stages[s]);
        add(name, args);
    }
    add("digestive-at1200", "data/digestive.txt --at 1200");
    add("digestive-right", "data/digestive.txt --view right");
    add("digestive3d-custom", "data/digestive-3d.txt --eye 60,30,40 --aim 0,20,5");
    /* A centreline as dense and noisy as VMTK's, resampled (the default) and as given: its folds in the facing stage. */
    add("vmtk-like-front", "data/vmtk-like.vtp --up z --view front");
    add("vmtk-like-facing-front", "data/vmtk-like.vtp --up z --view front --stage facing");
    add("vmtk-like-facing-front-as-given", "data/vmtk-like.vtp --up z --view front --stage facing --resample off");
    /* Colour by a value, and its legend (unit 2 in the large image). */
    add("bifurcation-radius-legend", "data/bifurcation.vtp --up z --view front --color-by radius --legend");
    add("model3-distance-cividis", "data/model3.txt --view right --sides 24 --color-by distance --colormap cividis --range 0:20 --legend");
    add("model3-seed-distance-magma", "data/model3.txt --preset seed --view right --sides 24 --color-by distance --colormap magma");
    add("model2-stage-unlit-plasma", "data/model2.txt --at 4 --stage unlit --color-by distance --colormap plasma");
    add("digestive-distance-legend", "data/digestive.txt --view right --sides 36 --color-by distance --colormap inferno --legend "
                                     "--size 1000x1000");
    /* Another axis up: external views (fitted and the thesis's), the layout, inside. */
    add("model3-up-x-front", "data/model3.txt --up x --view front --sides 24");
    add("model3-seed-up-z-left", "data/model3.txt --preset seed --up z --view left --sides 24");
    add("model2-layout-up-x", "data/model2.txt --at 4 --layout --up x");
    add("model2-at4-up-x", "data/model2.txt --at 4 --up x");
    /* Caps, from outside: the network's riser end and branch, each shape; the thesis model, both presets. */
    add("network-caps-round", "data/network.txt --caps round --eye 10.8,-5.6,2.2 --aim 9,-2.6,0.3 --fov 60");
    add("network-caps-flat", "data/network.txt --caps flat --eye 10.8,-5.6,2.2 --aim 9,-2.6,0.3 --fov 60");
    add("model3-caps-round-right", "data/model3.txt --caps round --view right --sides 24");
    add("model3-seed-caps-flat-front", "data/model3.txt --preset seed --caps flat --view front --sides 24");
}

static char *stored_hashes;

static const char *stored_hash(const char *name, char out[65]) { return tg_stored_hash(stored_hashes, name, out) ? out : NULL; }

static int updating(void)
{
    const char *u = getenv("TG_UPDATE_GOLDEN");
    return u && !strcmp(u, "1");
}

static void test_views_match_goldens(void **state)
{
    (void)state;
    const char *bin = getenv("BIN") ? getenv("BIN") : "build/3dgen";
    assert_int_equal(system("mkdir -p " OUT " tests/golden/views"), 0);
    stored_hashes = tg_read_text(HASHES, NULL);
    FILE *update = updating() ? fopen(HASHES, "w") : NULL;
    int failures = 0;
    for (int i = 0; i < case_count; i++) {
        char cmd[1024], path[256], err[600], hex[65], want[65], golden[128];
        assert_true(strlen(cases[i].args) + strlen(bin) + 2 * sizeof path < sizeof cmd);
        snprintf(path, sizeof path, OUT "/%s.png", cases[i].name);
        snprintf(cmd, sizeof cmd, "%s render %s -o %s", bin, cases[i].args, path);
        int status = system(cmd);
        assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
        tg_image img;
        assert_int_equal(tg_png_read(path, &img, err, sizeof err), 0);
        tg_hash_pixels(img.rgba, img.width, img.height, hex);
        snprintf(golden, sizeof golden, "views/%s", cases[i].name);
        tg_assert_golden(golden, img.rgba, img.width, img.height);
        if (update) fprintf(update, "%s %s\n", cases[i].name, hex);
        else if (!stored_hash(cases[i].name, want) || strcmp(want, hex) != 0) {
            print_error("%s: pixels hash %s, %s lists %s\n", cases[i].name, hex, HASHES,
                        stored_hash(cases[i].name, want) ? want : "nothing");
            failures++;
        }
        tg_image_free(&img);
    }
    if (update) fclose(update);
    free(stored_hashes);
    assert_int_equal(failures, 0);
}

/* Bit-identical images for every thread count: a few golden views again
 * with 1, 2, 3 and 8 worker threads. */
static void test_thread_count_changes_no_bit(void **state)
{
    (void)state;
    static const char *names[] = {"model2-default-at4", "model3-seed-right", "model2-stage-overdraw", "digestive-right",
                                  "digestive3d-custom"};
    static const int threads[] = {1, 2, 3, 8};
    const char *bin = getenv("BIN") ? getenv("BIN") : "build/3dgen";
    stored_hashes = tg_read_text(HASHES, NULL);
    for (int n = 0; n < 5; n++) {
        const view_case *c = NULL;
        for (int i = 0; i < case_count; i++)
            if (!strcmp(cases[i].name, names[n])) c = &cases[i];
        assert_non_null(c);
        for (int k = 0; k < 4; k++) {
            char cmd[1024], path[256], err[600], hex[65], want[65];
            snprintf(path, sizeof path, OUT "/threads-%d-%s.png", threads[k], c->name);
            snprintf(cmd, sizeof cmd, "%s render %s --threads %d -o %s", bin, c->args, threads[k], path);
            assert_int_equal(system(cmd), 0);
            tg_image img;
            assert_int_equal(tg_png_read(path, &img, err, sizeof err), 0);
            tg_hash_pixels(img.rgba, img.width, img.height, hex);
            assert_non_null(stored_hash(c->name, want));
            assert_string_equal(hex, want);
            tg_image_free(&img);
        }
    }
    free(stored_hashes);
}

/* Pixels of an RGB colour in a rendered PNG. */
static long count_colour(const char *args, const char *name, int r, int g, int b)
{
    const char *bin = getenv("BIN") ? getenv("BIN") : "build/3dgen";
    char cmd[1024], path[256], err[600];
    snprintf(path, sizeof path, OUT "/%s.png", name);
    snprintf(cmd, sizeof cmd, "%s render %s -o %s", bin, args, path);
    assert_int_equal(system(cmd), 0);
    tg_image img;
    assert_int_equal(tg_png_read(path, &img, err, sizeof err), 0);
    long n = 0;
    for (long i = 0; i < (long)img.width * img.height; i++)
        n += img.rgba[4 * i] == r && img.rgba[4 * i + 1] == g && img.rgba[4 * i + 2] == b;
    tg_image_free(&img);
    return n;
}

/* After External > Right the main camera's eye is the thesis Layout
 * window's own eye: the yellow square lies in the plane of that eye and GL
 * clips it away, so the thesis shows no marker there. The default preset's
 * layout camera stands back far enough to show the path and a small marker
 * (once, either preset was one yellow rectangle). */
static void test_layout_marker_after_external_right(void **state)
{
    (void)state;
    assert_int_equal(system("mkdir -p " OUT), 0);
    long yellow = count_colour("data/model2.txt --preset seed --view right --layout", "layout-right-seed", 255, 255, 0);
    long white = count_colour("data/model2.txt --preset seed --view right --layout", "layout-right-seed", 255, 255, 255);
    assert_int_equal(yellow, 0);
    assert_true(white > 300);
    yellow = count_colour("data/model2.txt --view right --layout", "layout-right-default", 255, 255, 0);
    white = count_colour("data/model2.txt --view right --layout", "layout-right-default", 255, 255, 255);
    assert_true(yellow > 0 && yellow < 300 * 300 / 100);
    assert_true(white > 200);
}

int main(void)
{
    make_cases();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_views_match_goldens),
        cmocka_unit_test(test_thread_count_changes_no_bit),
        cmocka_unit_test(test_layout_marker_after_external_right),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
