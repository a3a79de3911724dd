#define _POSIX_C_SOURCE 200809L
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "3dgen/image.h"
#include "3dgen/polylines.h"
#include "3dgen/sha256.h"

void tg_hash_pixels(const uint8_t *rgba, int w, int h, char out[65])
{
    tg_sha256_hex(rgba, (size_t)w * (size_t)h * 4u, out);
}

char *tg_read_text(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            char *bigger = realloc(buf, cap * 2 + 1);
            if (!bigger) { free(buf); buf = NULL; break; }
            buf = bigger;
            cap *= 2;
        }
    }
    fclose(f);
    if (!buf) return NULL;
    buf[n] = 0;
    if (size) *size = n;
    return buf;
}

static void write_diff(const char *name, const uint8_t *actual, const tg_image *golden)
{
    char err[512], path[512];
    mkdir("build", 0777);
    mkdir("build/test-output", 0777);
    snprintf(path, sizeof path, "build/test-output/%s.actual.png", name);
    if (tg_png_write(path, actual, golden->width, golden->height, 6, err, sizeof err) != 0)
        print_error("%s\n", err);
    size_t n = (size_t)golden->width * golden->height;
    uint8_t *diff = malloc(n * 4);
    if (!diff) return;
    for (size_t i = 0; i < n; i++) {
        int differs = memcmp(actual + 4 * i, golden->rgba + 4 * i, 4) != 0;
        diff[4 * i] = differs ? 255 : golden->rgba[4 * i] / 4;
        diff[4 * i + 1] = differs ? 0 : golden->rgba[4 * i + 1] / 4;
        diff[4 * i + 2] = differs ? 255 : golden->rgba[4 * i + 2] / 4;
        diff[4 * i + 3] = 255;
    }
    snprintf(path, sizeof path, "build/test-output/%s.diff.png", name);
    if (tg_png_write(path, diff, golden->width, golden->height, 6, err, sizeof err) != 0)
        print_error("%s\n", err);
    free(diff);
}

void tg_assert_golden(const char *name, const uint8_t *rgba, int w, int h)
{
    char path[512], err[512];
    snprintf(path, sizeof path, "tests/golden/%s.png", name);
    const char *update = getenv("TG_UPDATE_GOLDEN");
    if (update && strcmp(update, "1") == 0) {
        if (tg_png_write(path, rgba, w, h, 9, err, sizeof err) != 0) fail_msg("%s", err);
        return;
    }
    tg_image golden;
    if (tg_png_read(path, &golden, err, sizeof err) != 0)
        fail_msg("golden %s: %s (run with TG_UPDATE_GOLDEN=1 to create it)", name, err);
    if (golden.width != w || golden.height != h) {
        tg_image_free(&golden);
        fail_msg("golden %s is %dx%d, the render %dx%d", name, golden.width, golden.height, w, h);
    }
    size_t n = (size_t)w * h, differing = 0;
    for (size_t i = 0; i < n; i++) differing += memcmp(rgba + 4 * i, golden.rgba + 4 * i, 4) != 0;
    if (differing) {
        write_diff(name, rgba, &golden);
        tg_image_free(&golden);
        fail_msg("golden %s: %zu of %zu pixels differ; see build/test-output/%s.diff.png", name,
                 differing, n, name);
    }
    tg_image_free(&golden);
}

void tg_run_backwards(void *pool, size_t n, tg_task_fn fn, void *data)
{
    (void)pool;
    for (size_t i = n; i-- > 0;) fn(data, i);
}

static void *counted_alloc(void *self, size_t size)
{
    tg_counted_memory *m = self;
    if (m->grant >= 0 && m->given >= m->grant) return NULL;
    void *p = malloc(size);
    if (p) m->given++, m->live++;
    return p;
}

static void counted_release(void *self, void *p)
{
    tg_counted_memory *m = self;
    if (p) m->live--;
    free(p);
}

tg_allocator tg_counting_allocator(tg_counted_memory *m, long grant)
{
    *m = (tg_counted_memory){0, 0, grant};
    return (tg_allocator){counted_alloc, counted_release, m};
}

const char *tg_test_bin(void) { return getenv("BIN") ? getenv("BIN") : "build/3dgen"; }

int tg_run_3dgen(const char *out_dir, const char *args, char *first_line, size_t size)
{
    char cmd[4096], path[512];
    snprintf(cmd, sizeof cmd, "%s %s 2>%s/stderr.txt >%s/stdout.txt", tg_test_bin(), args, out_dir, out_dir);
    int status = system(cmd);
    snprintf(path, sizeof path, "%s/stderr.txt", out_dir);
    if (first_line) tg_first_line(path, first_line, size);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void tg_first_line(const char *path, char *line, size_t size)
{
    char *text = tg_read_text(path, NULL);
    line[0] = 0;
    if (text) {
        char *nl = strchr(text, '\n');
        if (nl) *nl = 0;
        snprintf(line, size, "%s", text);
    }
    free(text);
}

int tg_stored_hash(const char *list, const char *name, char out[65])
{
    size_t k = strlen(name);
    for (const char *p = list; p && *p;) {
        if (!strncmp(p, name, k) && p[k] == ' ') {
            memcpy(out, p + k + 1, 64);
            out[64] = 0;
            return 1;
        }
        const char *nl = strchr(p, '\n');
        p = nl ? nl + 1 : NULL;
    }
    return 0;
}

void tg_expect_3dgen(const char *out_dir, const char *args, int status, const char *message)
{
    char line[1024];
    int got = tg_run_3dgen(out_dir, args, line, sizeof line);
    if (got != status || strcmp(line, message) != 0)
        fail_msg("3dgen %s\n  exit %d, expected %d\n  stderr '%s'\n  expected '%s'", args, got, status, line, message);
}

int tg_count_entries(const char *dir, const char *suffix)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name), k = strlen(suffix);
        n += len >= k && strcmp(e->d_name + len - k, suffix) == 0;
    }
    if (d) closedir(d);
    return n;
}

void tg_write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

void tg_expect_bad_corpus(const char *dir, int cases)
{
    static const char KEEP[] = "an older image\n";
    char table[512], out[512], args[1024];
    snprintf(table, sizeof table, "%s/expected.tsv", dir);
    snprintf(out, sizeof out, "build/test-output/%s", dir);
    snprintf(args, sizeof args, "mkdir -p %s", out);
    assert_int_equal(system(args), 0);
    char *text = tg_read_text(table, NULL);
    assert_non_null(text);
    int rows = 0;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        char *tab1 = strchr(line, '\t'), *tab2 = tab1 ? strchr(tab1 + 1, '\t') : NULL;
        if (line[0] == '#') continue;
        assert_non_null(tab2);
        *tab1 = 0, *tab2 = 0;
        char png[600];
        snprintf(png, sizeof png, "%s/out.png", out);
        tg_write_text(png, KEEP);
        snprintf(args, sizeof args, "render %s/%s -o %s", dir, line, png);
        tg_expect_3dgen(out, args, atoi(tab1 + 1), tab2 + 1);
        char *kept = tg_read_text(png, NULL);
        assert_non_null(kept);
        assert_string_equal(kept, KEEP);
        free(kept);
        rows++;
    }
    free(text);
    assert_int_equal(rows, cases);
}

/* ---- closed meshes: positions welded exactly, then every edge's triangles ---- */

static const float *weld_positions;  /* qsort's comparison has no context of its own */

static int by_position(const void *pa, const void *pb)
{
    const float *a = weld_positions + 3 * *(const uint32_t *)pa, *b = weld_positions + 3 * *(const uint32_t *)pb;
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k]) return a[k] < b[k] ? -1 : 1;  /* compared as numbers: -0 is 0 */
    return 0;
}

/* Each vertex's welded id: vertices at the same position share one. */
static uint32_t *weld(const float *positions, size_t count)
{
    uint32_t *order = malloc((count ? count : 1) * sizeof *order), *id = malloc((count ? count : 1) * sizeof *id);
    assert_non_null(order);
    assert_non_null(id);
    for (size_t i = 0; i < count; i++) order[i] = (uint32_t)i;
    weld_positions = positions;
    qsort(order, count, sizeof *order, by_position);
    uint32_t next = 0;
    for (size_t i = 0; i < count; i++) {
        if (i > 0 && by_position(&order[i - 1], &order[i]) != 0) next++;
        id[order[i]] = next;
    }
    free(order);
    return id;
}

typedef struct { uint32_t lo, hi; int forward; } welded_edge;

static int by_edge(const void *pa, const void *pb)
{
    const welded_edge *a = pa, *b = pb;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
    return a->forward - b->forward;
}

int tg_closed_manifold(const float *positions, size_t vertex_count, const uint32_t *indices, size_t triangles, char *why,
                       size_t why_size)
{
    uint32_t *id = weld(positions, vertex_count);
    welded_edge *e = malloc((3 * triangles + 1) * sizeof *e);
    assert_non_null(e);
    int ok = 1;
    for (size_t i = 0; i < triangles && ok; i++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = id[indices[3 * i + (size_t)k]], b = id[indices[3 * i + (size_t)(k + 1) % 3]];
            if (a == b) ok = 0, snprintf(why, why_size, "triangle %zu has two corners at one place", i);
            e[3 * i + (size_t)k] = (welded_edge){a < b ? a : b, a < b ? b : a, a < b};
        }
    if (ok) qsort(e, 3 * triangles, sizeof *e, by_edge);
    for (size_t i = 0; i < 3 * triangles && ok;) {
        size_t j = i;
        while (j < 3 * triangles && e[j].lo == e[i].lo && e[j].hi == e[i].hi) j++;
        if (j - i != 2 || e[i].forward == e[i + 1].forward)
            ok = 0, snprintf(why, why_size, "an edge is walked by %zu triangles%s", j - i, j - i == 2 ? " the same way" : "");
        i = j;
    }
    free(e);
    free(id);
    return ok;
}

tg_centreline tg_test_load(const char *path)
{
    tg_centreline c;
    tg_error err;
    if (tg_centreline_load(path, &c, &err) != 0) fail_msg("%s", err.message);
    return c;
}

tg_centreline tg_test_parse(const char *text)
{
    tg_centreline c;
    tg_error err;
    if (tg_centreline_parse(text, strlen(text), "t.txt", &c, &err) != 0) fail_msg("%s", err.message);
    return c;
}

tg_tube tg_test_build(const tg_centreline *c, tg_tube_options o)
{
    tg_tube t;
    tg_error err;
    if (tg_tube_build(c, &o, &t, &err) != 0) fail_msg("%s", err.message);
    return t;
}

/* ---- triangles that cross: an edge of one through the inside of another ---- */

typedef struct { double x, y, z; } tvec;

static tvec tv_sub(tvec a, tvec b) { return (tvec){a.x - b.x, a.y - b.y, a.z - b.z}; }
static double tv_dot(tvec a, tvec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static tvec tv_cross(tvec a, tvec b) { return (tvec){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

static tvec corner_of(const float *positions, const uint32_t *indices, size_t t, int k)
{
    const float *p = positions + 3 * indices[3 * t + (size_t)k];
    return (tvec){p[0], p[1], p[2]};
}

/* Whether segment pq passes through the inside of triangle abc (an end on
 * its plane does not: that is a shared corner or edge, not a crossing). */
static int segment_crosses(tvec p, tvec q, tvec a, tvec b, tvec c)
{
    tvec n = tv_cross(tv_sub(b, a), tv_sub(c, a));
    double dp = tv_dot(n, tv_sub(p, a)), dq = tv_dot(n, tv_sub(q, a));
    if ((dp > 0) == (dq > 0) || dp == 0 || dq == 0) return 0;
    double f = dp / (dp - dq);
    tvec x = {p.x + (q.x - p.x) * f, p.y + (q.y - p.y) * f, p.z + (q.z - p.z) * f};
    double e0 = tv_dot(n, tv_cross(tv_sub(b, a), tv_sub(x, a)));
    double e1 = tv_dot(n, tv_cross(tv_sub(c, b), tv_sub(x, b)));
    double e2 = tv_dot(n, tv_cross(tv_sub(a, c), tv_sub(x, c)));
    return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
}

int tg_segment_crosses(const double p[3], const double q[3], const double a[3], const double b[3], const double c[3])
{
    return segment_crosses((tvec){p[0], p[1], p[2]}, (tvec){q[0], q[1], q[2]}, (tvec){a[0], a[1], a[2]}, (tvec){b[0], b[1], b[2]},
                           (tvec){c[0], c[1], c[2]});
}

static int same_place(const float *positions, uint32_t i, uint32_t j)
{
    const float *p = positions + 3 * i, *q = positions + 3 * j;
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

/* Whether triangles t and u cross. Two that share an edge are folded, not
 * crossed; two that share one corner cross when the edge of one away from
 * that corner passes through the other (an edge from the shared corner
 * meets the other's plane at it: no test of its own). */
static int triangles_cross(const float *positions, const uint32_t *indices, size_t t, size_t u)
{
    const uint32_t *f = indices + 3 * t, *g = indices + 3 * u;
    int shared = 0, ft = -1, gu = -1;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (same_place(positions, f[i], g[j])) shared++, ft = i, gu = j;
    if (shared > 1) return 0;
    tvec a[3], b[3];
    for (int k = 0; k < 3; k++) a[k] = corner_of(positions, indices, t, k), b[k] = corner_of(positions, indices, u, k);
    if (shared == 1)
        return segment_crosses(a[(ft + 1) % 3], a[(ft + 2) % 3], b[0], b[1], b[2]) ||
               segment_crosses(b[(gu + 1) % 3], b[(gu + 2) % 3], a[0], a[1], a[2]);
    for (int k = 0; k < 3; k++)
        if (segment_crosses(a[k], a[(k + 1) % 3], b[0], b[1], b[2]) || segment_crosses(b[k], b[(k + 1) % 3], a[0], a[1], a[2]))
            return 1;
    return 0;
}

typedef struct { float lo[3], hi[3]; } tbox;

static tbox box_of_triangle(const float *positions, const uint32_t *indices, size_t t)
{
    tbox b = {{HUGE_VALF, HUGE_VALF, HUGE_VALF}, {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF}};
    for (int k = 0; k < 3; k++) {
        const float *p = positions + 3 * indices[3 * t + (size_t)k];
        for (int i = 0; i < 3; i++) b.lo[i] = p[i] < b.lo[i] ? p[i] : b.lo[i], b.hi[i] = p[i] > b.hi[i] ? p[i] : b.hi[i];
    }
    return b;
}

static int boxes_meet(const tbox *a, const tbox *b)
{
    for (int i = 0; i < 3; i++)
        if (a->lo[i] > b->hi[i] || b->lo[i] > a->hi[i]) return 0;
    return 1;
}

/* The grid: GRID cells a side over the tested triangles' box; each
 * triangle meeting that box listed in every cell its box meets. */
#define GRID 48
typedef struct { tbox region; double cell[3]; size_t *start, *list; } tgrid;

static void cell_range(const tgrid *g, const tbox *b, int lo[3], int hi[3])
{
    for (int i = 0; i < 3; i++) {
        double a = (b->lo[i] - g->region.lo[i]) / g->cell[i], z = (b->hi[i] - g->region.lo[i]) / g->cell[i];
        lo[i] = a < 0 ? 0 : (a >= GRID ? GRID - 1 : (int)a);
        hi[i] = z < 0 ? 0 : (z >= GRID ? GRID - 1 : (int)z);
    }
}

/* Counts (fill 0) or lists (fill 1) triangle t in its cells. */
static void grid_put(tgrid *g, const tbox *b, size_t t, int fill)
{
    int lo[3], hi[3];
    cell_range(g, b, lo, hi);
    for (int x = lo[0]; x <= hi[0]; x++)
        for (int y = lo[1]; y <= hi[1]; y++)
            for (int z = lo[2]; z <= hi[2]; z++) {
                size_t c = ((size_t)x * GRID + (size_t)y) * GRID + (size_t)z;
                if (fill) g->list[g->start[c]++] = t;
                else g->start[c + 1]++;
            }
}

static void grid_make(tgrid *g, const tbox *boxes, size_t triangles, size_t first, size_t count)
{
    g->region = boxes[first];
    for (size_t t = first; t < first + count; t++)
        for (int i = 0; i < 3; i++)
            g->region.lo[i] = fminf(g->region.lo[i], boxes[t].lo[i]), g->region.hi[i] = fmaxf(g->region.hi[i], boxes[t].hi[i]);
    for (int i = 0; i < 3; i++) g->cell[i] = ((double)g->region.hi[i] - g->region.lo[i]) / GRID + 1e-30;
    g->start = calloc((size_t)GRID * GRID * GRID + 1, sizeof *g->start);
    assert_non_null(g->start);
    for (size_t t = 0; t < triangles; t++)
        if (boxes_meet(&boxes[t], &g->region)) grid_put(g, &boxes[t], t, 0);
    for (size_t c = 0; c < (size_t)GRID * GRID * GRID; c++) g->start[c + 1] += g->start[c];
    g->list = malloc((g->start[(size_t)GRID * GRID * GRID] + 1) * sizeof *g->list);
    assert_non_null(g->list);
    for (size_t t = 0; t < triangles; t++)
        if (boxes_meet(&boxes[t], &g->region)) grid_put(g, &boxes[t], t, 1);
    /* start[c] is now cell c's end: shift back so that it is its start */
    memmove(g->start + 1, g->start, (size_t)GRID * GRID * GRID * sizeof *g->start);
    g->start[0] = 0;
}

size_t tg_mesh_crossings(const float *positions, const uint32_t *indices, size_t triangles, size_t first, size_t count,
                         size_t *a, size_t *b)
{
    if (count == 0) return 0;
    tbox *boxes = malloc(triangles * sizeof *boxes);
    size_t *seen = malloc(triangles * sizeof *seen), crossings = 0;
    assert_non_null(boxes);
    assert_non_null(seen);
    for (size_t t = 0; t < triangles; t++) boxes[t] = box_of_triangle(positions, indices, t), seen[t] = (size_t)-1;
    tgrid g;
    grid_make(&g, boxes, triangles, first, count);
    for (size_t t = first; t < first + count; t++) {
        int lo[3], hi[3];
        cell_range(&g, &boxes[t], lo, hi);
        for (int x = lo[0]; x <= hi[0]; x++)
            for (int y = lo[1]; y <= hi[1]; y++)
                for (int z = lo[2]; z <= hi[2]; z++) {
                    size_t c = ((size_t)x * GRID + (size_t)y) * GRID + (size_t)z;
                    for (size_t i = g.start[c]; i < g.start[c + 1]; i++) {
                        size_t u = g.list[i];
                        /* each pair once: a tested pair from its lower triangle */
                        if (u == t || seen[u] == t || (u >= first && u < first + count && u < t)) continue;
                        seen[u] = t;
                        if (!boxes_meet(&boxes[t], &boxes[u])) continue;
                        if (!triangles_cross(positions, indices, t, u)) continue;
                        if (crossings++ == 0) *a = t, *b = u;
                    }
                }
    }
    free(g.start), free(g.list), free(boxes), free(seen);
    return crossings;
}

void tg_text_put(tg_text *b, const char *format, ...)
{
    char line[256];
    va_list ap;
    va_start(ap, format);
    int n = vsnprintf(line, sizeof line, format, ap);
    va_end(ap);
    assert_true(n >= 0 && (size_t)n < sizeof line);
    if (b->size + (size_t)n + 1 > b->room) {
        b->room = 2 * (b->size + (size_t)n + 1);
        b->text = realloc(b->text, b->room);
        assert_non_null(b->text);
    }
    memcpy(b->text + b->size, line, (size_t)n + 1);
    b->size += (size_t)n;
}

tg_facing_count tg_render_facing(const tg_scene *scene, const tg_view *view, int inner_cull, int size)
{
    tg_framebuffer fb;
    tg_context ctx;
    assert_int_equal(tg_framebuffer_init(&fb, size, size), 0);
    tg_context_init(&ctx, &fb);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    style.stage = TG_STAGE_FACING;
    style.inner_cull = inner_cull;
    assert_int_equal(tg_render_main(&ctx, scene, view, &style), 0);
    tg_facing_count n = {0, 0, 0};
    for (int i = 0; i < size * size; i++) {
        const uint8_t *p = fb.color + 4 * i;
        if (p[0] == 255 && p[1] == 255 && p[2] == 255) n.outer++;
        else if (p[0] == 255 && p[1] == 0 && p[2] == 0) n.inner++;
        else if (p[0] || p[1] || p[2]) n.other++;
    }
    tg_context_free(&ctx);
    tg_framebuffer_free(&fb);
    return n;
}

tg_centreline tg_test_load_tree(const char *path)
{
    unsigned char *data;
    size_t size;
    tg_error err;
    tg_polylines pl;
    tg_centreline c;
    tg_polylines_options opt = {.radius_array = NULL};
    tg_polylines_result res;
    if (tg_read_whole_file(path, &data, &size, &err) != 0) fail_msg("%s", err.message);
    size_t n = strlen(path);
    int swc = n >= 4 && strcmp(path + n - 4, ".swc") == 0;
    int rc = swc ? tg_swc_parse(data, size, path, &pl, &err) : tg_vtk_xml_parse(data, size, path, &pl, &err);
    free(data);
    if (rc != 0) fail_msg("%s", err.message);
    if (tg_polylines_to_centreline(&pl, path, &opt, &c, &res, &err) != 0) fail_msg("%s", err.message);
    tg_polylines_free(&pl);
    return c;
}

void tg_assert_same_image(const char *a, const char *b)
{
    tg_image x, y;
    char err[600];
    if (tg_png_read(a, &x, err, sizeof err) != 0) fail_msg("%s", err);
    if (tg_png_read(b, &y, err, sizeof err) != 0) fail_msg("%s", err);
    assert_int_equal(x.width, y.width);
    assert_int_equal(x.height, y.height);
    if (memcmp(x.rgba, y.rgba, (size_t)x.width * x.height * 4) != 0) fail_msg("%s and %s differ", a, b);
    tg_image_free(&x);
    tg_image_free(&y);
}

size_t tg_pixels_off(const uint8_t *a, const uint8_t *b, size_t pixels)
{
    size_t off = 0;
    for (size_t i = 0; i < pixels; i++) {
        int far = 0;
        for (int c = 0; c < 3; c++) far |= abs(a[4 * i + c] - b[4 * i + c]) > 2;
        off += (size_t)far;
    }
    return off;
}
