/* The two paths give the same bits (docs/pipeline.md, "Two paths"): every
 * golden view of tests/test_views.c rendered through the library on the
 * fast path and on the reference path, each with the wide lanes on and
 * off, must leave the same colour bytes, the same depth buffer (and, in
 * the overdraw stage, the same fragment counts); the reference path's
 * colours must also hash to the one list of goldens, tests/golden/views.sha256.
 * A few views at full detail (--lod off, no goldens) too: there the fast
 * path draws the wall as grids without reading their indices and leaves
 * the far side's quads out. (The reference path is drawn there once, with
 * the wide lanes off: at full detail it takes seconds a frame.) */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"

#define HASHES "tests/golden/views.sha256"

/* How a case places the camera: --at K [--look back], --view KIND, --eye/--aim. */
typedef enum { AT, AT_BACK, EXTERNAL, CUSTOM } placement;

typedef struct view_case {
    char name[64];
    const char *file;
    tg_preset preset;
    placement place;
    double at;               /* AT, AT_BACK: the 1-based row */
    tg_view_kind kind;       /* EXTERNAL */
    tg_vec3 eye, aim;        /* CUSTOM */
    int layout;
    tg_stage stage;
    int sides;               /* 0: the preset's */
    int full_detail;         /* --lod off: not a golden view */
} view_case;

static view_case cases[128];
static int case_count;

static view_case *add(const char *name, const char *file, tg_preset preset)
{
    view_case *c = &cases[case_count++];
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%s", name);
    c->file = file;
    c->preset = preset;
    c->stage = TG_STAGE_FINAL;
    c->place = AT, c->at = 1;
    return c;
}

/* The cases of tests/test_views.c, by the same names. */
static void make_cases(void)
{
    static const char *models[] = {"model2", "model3"}, *files[] = {"data/model2.txt", "data/model3.txt"};
    static const char *presets[] = {"default", "seed"};
    static const struct { const char *name; placement place; double at; tg_view_kind kind; int layout; } views[] = {
        {"at1", AT, 1, 0, 0},  {"at4", AT, 4, 0, 0},  {"at9", AT, 9, 0, 0}, {"back", AT_BACK, 1, 0, 0},
        {"front", EXTERNAL, 0, TG_VIEW_FRONT, 0}, {"rear", EXTERNAL, 0, TG_VIEW_BACK, 0},
        {"left", EXTERNAL, 0, TG_VIEW_LEFT, 0},   {"right", EXTERNAL, 0, TG_VIEW_RIGHT, 0},
        {"layout", AT, 4, 0, 1},
    };
    char name[64];
    for (int m = 0; m < 2; m++)
        for (int p = 0; p < 2; p++)
            for (int v = 0; v < 9; v++) {
                snprintf(name, sizeof name, "%s-%s-%s", models[m], presets[p], views[v].name);
                view_case *c = add(name, files[m], (tg_preset)p);
                c->place = views[v].place, c->at = views[v].at, c->kind = views[v].kind, c->layout = views[v].layout;
            }
    static const char *stages[] = {"wireframe", "depth", "normals", "flat", "unlit", "overdraw", "facing"};
    for (int s = 0; s < 7; s++) {
        snprintf(name, sizeof name, "model2-stage-%s", stages[s]);
        view_case *c = add(name, files[0], TG_PRESET_DEFAULT);
        c->at = 4, c->stage = (tg_stage)(TG_STAGE_WIREFRAME + s);
        snprintf(name, sizeof name, "model3-stage-%s-right", stages[s]);
        c = add(name, files[1], TG_PRESET_DEFAULT);
        c->place = EXTERNAL, c->kind = TG_VIEW_RIGHT, c->sides = 24, c->stage = (tg_stage)(TG_STAGE_WIREFRAME + s);
    }
    add("digestive-at1200", "data/digestive.txt", TG_PRESET_DEFAULT)->at = 1200;
    view_case *c = add("digestive-right", "data/digestive.txt", TG_PRESET_DEFAULT);
    c->place = EXTERNAL, c->kind = TG_VIEW_RIGHT;
    c = add("digestive3d-custom", "data/digestive-3d.txt", TG_PRESET_DEFAULT);
    c->place = CUSTOM, c->eye = tg_v3(60, 30, 40), c->aim = tg_v3(0, 20, 5);
    static const struct { const char *name, *file; placement place; double at; tg_view_kind kind; } full[] = {
        {"model2-full-at4", "data/model2.txt", AT, 4, 0},
        {"model3-full-right", "data/model3.txt", EXTERNAL, 0, TG_VIEW_RIGHT},
        {"digestive-full-at1200", "data/digestive.txt", AT, 1200, 0},
        {"digestive-full-right", "data/digestive.txt", EXTERNAL, 0, TG_VIEW_RIGHT},
    };
    for (int i = 0; i < 4; i++) {
        c = add(full[i].name, full[i].file, TG_PRESET_DEFAULT);
        c->place = full[i].place, c->at = full[i].at, c->kind = full[i].kind, c->full_detail = 1;
    }
}

/* The view `3dgen render` makes of the case's camera options (cli_view). */
static tg_view view_of(const view_case *c, const tg_centreline *line)
{
    tg_view v = tg_view_start();
    if (c->place == EXTERNAL) v.kind = c->kind;
    if (c->place == CUSTOM) v.kind = TG_VIEW_CUSTOM, v.eye = c->eye, v.aim = c->aim, v.up = tg_v3(0, 1, 0);
    if (c->place == AT || c->place == AT_BACK) {
        size_t row = (size_t)(c->at - 1);
        size_t p = 0;
        while (p + 1 < line->path_count && row >= line->paths[p].first + line->paths[p].count) p++;
        assert_true(row >= line->paths[p].first && row + 1 < line->paths[p].first + line->paths[p].count);
        v.path = p;
        v.at = (double)(row - line->paths[p].first);
        v.look_back = c->place == AT_BACK;
    }
    return v;
}

/* One rendering of a case: its framebuffer, kept for comparing. */
typedef struct rendering {
    tg_framebuffer fb;
} rendering;

static void render_case(const view_case *c, const tg_scene *scene, const tg_view *view, tg_pipeline pipeline, int wide,
                        tg_pool *pool, rendering *out)
{
    int size = c->layout ? 300 : 500;
    assert_int_equal(tg_framebuffer_init(&out->fb, size, size), 0);
    tg_style style = tg_style_for(c->preset);
    style.stage = c->stage;
    style.pipeline = pipeline;
    style.lod = !c->full_detail;
    tg_context ctx;
    tg_context_init(&ctx, &out->fb);
    ctx.executor = tg_pool_executor(pool);
    ctx.wide_vertex = wide;
    if (c->layout) tg_render_layout(&ctx, scene, view, &style, (tg_color){0, 0, 0, 1});
    else assert_int_equal(tg_render_main(&ctx, scene, view, &style), 0);
    tg_context_free(&ctx);
}

/* The first pixel where two renderings differ in colour, depth or
 * fragment count, as "x,row: what" in *where; 0 when there is none. */
static int first_difference(const rendering *a, const rendering *b, char *where, size_t size)
{
    int w = a->fb.width, h = a->fb.height;
    assert_int_equal(w, b->fb.width);
    assert_int_equal(h, b->fb.height);
    assert_int_equal(a->fb.overdraw != NULL, b->fb.overdraw != NULL);
    for (int i = 0; i < w * h; i++) {
        const char *what = memcmp(a->fb.color + 4 * (size_t)i, b->fb.color + 4 * (size_t)i, 4) ? "colour"
                           : a->fb.depth[i] != b->fb.depth[i]                                  ? "depth"
                           : a->fb.overdraw && a->fb.overdraw[i] != b->fb.overdraw[i]          ? "fragment count"
                                                                                               : NULL;
        if (what) {
            snprintf(where, size, "pixel %d,%d: %s", i % w, i / w, what);
            return 1;
        }
    }
    return 0;
}

static char *stored_hashes;

static int stored_hash(const char *name, char out[65]) { return tg_stored_hash(stored_hashes, name, out); }

/* A loaded model: the case's file, preset and sides (built once for the cases that share them). */
typedef struct model {
    const char *file;
    tg_preset preset;
    int sides;
    tg_centreline line;
    tg_tube tube;
} model;

static model *model_for(model *models, int *count, const view_case *c)
{
    for (int i = 0; i < *count; i++)
        if (!strcmp(models[i].file, c->file) && models[i].preset == c->preset && models[i].sides == c->sides) return &models[i];
    model *m = &models[(*count)++];
    m->file = c->file, m->preset = c->preset, m->sides = c->sides;
    tg_error err;
    if (tg_centreline_load(c->file, &m->line, &err) != 0) fail_msg("%s", err.message);
    tg_tube_options o = tg_preset_tube_options(c->preset, &m->line);
    if (c->sides) o.sides = c->sides;
    if (tg_tube_build(&m->line, &o, &m->tube, &err) != 0) fail_msg("%s", err.message);
    return m;
}

/* The four ways a case is drawn: the fast path first, the one the goldens were made by. */
static const struct { tg_pipeline pipeline; int wide; const char *name; } WAYS[] = {
    {TG_PIPELINE_FAST, 1, "fast with wide lanes"},
    {TG_PIPELINE_FAST, 0, "fast without wide lanes"},
    {TG_PIPELINE_REFERENCE, 1, "reference with wide lanes on"},
    {TG_PIPELINE_REFERENCE, 0, "reference with wide lanes off"},
};

/* Is way w drawn for case c? Not with wide lanes on a processor without
 * them (the first way is then drawn without), nor the reference path a
 * second time at full detail. */
static int way_drawn(const view_case *c, int w, int wide_available)
{
    if (w == 0) return 1;
    if (WAYS[w].wide && !wide_available) return 0;
    return !(c->full_detail && WAYS[w].pipeline == TG_PIPELINE_REFERENCE && WAYS[w].wide);
}

static void test_both_paths_give_the_same_bits(void **state)
{
    (void)state;
    tg_framebuffer probe_fb;
    assert_int_equal(tg_framebuffer_init(&probe_fb, 1, 1), 0);
    tg_context probe;
    tg_context_init(&probe, &probe_fb);
    int wide_available = probe.wide_vertex;  /* the context's default: whether the processor has them */
    tg_context_free(&probe);
    tg_framebuffer_free(&probe_fb);
    if (!wide_available) print_message("with wide lanes: not run (this processor has none)\n");

    stored_hashes = tg_read_text(HASHES, NULL);
    assert_non_null(stored_hashes);
    tg_pool *pool = tg_pool_create(2);
    model models[16];
    int model_count = 0, failures = 0;
    for (int i = 0; i < case_count; i++) {
        const view_case *c = &cases[i];
        model *m = model_for(models, &model_count, c);
        tg_scene scene = tg_scene_make(&m->line, &m->tube);
        tg_view view = view_of(c, &m->line);
        rendering r[4];
        for (int w = 0; w < 4; w++) {
            r[w].fb = (tg_framebuffer){0};
            if (way_drawn(c, w, wide_available)) render_case(c, &scene, &view, WAYS[w].pipeline, WAYS[w].wide && wide_available, pool, &r[w]);
        }
        for (int w = 1; w < 4; w++) {
            char where[96];
            if (!r[w].fb.color) continue;
            if (first_difference(&r[0], &r[w], where, sizeof where)) {
                print_error("%s: %s differs from %s at %s\n", c->name, WAYS[w].name, WAYS[0].name, where);
                failures++;
            }
        }
        char hex[65], want[65];
        tg_hash_pixels(r[3].fb.color, r[3].fb.width, r[3].fb.height, hex);
        if (!c->full_detail && (!stored_hash(c->name, want) || strcmp(hex, want) != 0)) {
            print_error("%s: the reference path's pixels hash %s, %s lists %s\n", c->name, hex, HASHES,
                        stored_hash(c->name, want) ? want : "nothing");
            failures++;
        }
        for (int w = 0; w < 4; w++)
            if (r[w].fb.color) tg_framebuffer_free(&r[w].fb);
    }
    for (int i = 0; i < model_count; i++) {
        tg_tube_free(&models[i].tube);
        tg_centreline_free(&models[i].line);
    }
    tg_pool_destroy(pool);
    free(stored_hashes);
    assert_int_equal(case_count, 53 + 4);
    assert_int_equal(failures, 0);
}

int main(void)
{
    make_cases();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_both_paths_give_the_same_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
