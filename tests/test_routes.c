/* The network of a file's paths and the routes through it (3dgen/tree.h,
 * src/model/tree*.c and route*.c): where paths meet (shared points of a
 * bifurcation as the VTK reader gives it, a branch leaving a trunk's
 * middle, the fraction of the radius that still joins), the names of the
 * ends and junctions, the SWC sample's tree against the file's own
 * parents, the paths of data/network.txt that do not meet, the default
 * route and the one between two names, and a camera on a route: continuous
 * through a junction, looking along it, at full detail and culled as on a
 * single path. */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/polylines.h"
#include "3dgen/scene.h"
#include "3dgen/tree.h"

typedef struct model {
    tg_centreline line;
    tg_tree tree;
} model;

static void build_tree(model *m, const char *name)
{
    tg_error err;
    if (tg_tree_build(&m->line, name, &m->tree, &err) != 0) fail_msg("%s", err.message);
}

/* A text centreline ("x y z radius" rows, blank lines between paths). */
static model from_text(const char *text)
{
    model m;
    tg_error err;
    if (tg_centreline_parse(text, strlen(text), "t.txt", &m.line, &err) != 0) fail_msg("%s", err.message);
    build_tree(&m, "t.txt");
    return m;
}

/* A VTK XML or SWC sample through its reader, as 3dgen reads it. */
static model from_reader(const char *path)
{
    model m;
    m.line = tg_test_load_tree(path);
    build_tree(&m, path);
    return m;
}

static void model_free(model *m)
{
    tg_tree_free(&m->tree);
    tg_centreline_free(&m->line);
}

static const tg_tree_node *named(const model *m, const char *name)
{
    size_t n = tg_tree_find(&m->tree, name);
    if (n == TG_NO_NODE) fail_msg("no node %s", name);
    return &m->tree.nodes[n];
}

/* Node `name` is at row `row` of path `path` (1-based, as info says) with `degree` edges. */
static void assert_node(const model *m, const char *name, size_t path, size_t row, size_t degree)
{
    const tg_tree_node *n = named(m, name);
    if (n->path + 1 != path || n->row + 1 != row || n->degree != degree)
        fail_msg("%s: path %zu row %zu, %zu edges; expected path %zu row %zu, %zu edges", name, n->path + 1, n->row + 1, n->degree, path, row,
                 degree);
}

/* The route's pieces as "path:from-to ..." (1-based, as info says). */
static void assert_pieces(const tg_route *r, const char *expected)
{
    char got[512] = "";
    size_t used = 0;
    for (size_t i = 0; i < r->piece_count && used < sizeof got; i++)
        used += (size_t)snprintf(got + used, sizeof got - used, "%s%zu:%zu-%zu", i ? " " : "", r->pieces[i].path + 1,
                                 r->pieces[i].from + 1, r->pieces[i].to + 1);
    assert_string_equal(got, expected);
}

/* ---- where paths meet ---- */

/* data/bifurcation.vtp: a trunk and two branches, three cells sharing the
 * trunk's last point. One junction of three paths, the root, two tips. */
static void test_a_bifurcation_is_one_junction(void **state)
{
    (void)state;
    model m = from_reader("data/bifurcation.vtp");
    assert_int_equal(m.line.path_count, 3);
    assert_int_equal(m.tree.node_count, 4);
    assert_int_equal(m.tree.edge_count, 3);
    assert_int_equal(m.tree.end_count, 2);
    assert_int_equal(m.tree.junction_count, 1);
    assert_int_equal(m.tree.part_count, 1);
    assert_node(&m, "root", 1, 1, 1);
    assert_node(&m, "J1", 1, 11, 3);
    assert_node(&m, "E1", 2, 13, 1);
    assert_node(&m, "E2", 3, 11, 1);
    assert_int_equal(named(&m, "J1")->paths, 3);
    assert_int_equal(tg_tree_node_at(&m.tree, 1, 0), tg_tree_find(&m.tree, "J1"));  /* each branch's first row */
    assert_int_equal(tg_tree_node_at(&m.tree, 2, 0), tg_tree_find(&m.tree, "J1"));
    assert_int_equal(tg_tree_find(&m.tree, "E3"), TG_NO_NODE);
    model_free(&m);
}

/* A trunk along x with branches leaving its rows 6 and 8 (1-based): one
 * at the row's centre, one 0.5% of the radius off it (joined), and one
 * 2% off (not: it starts beside the trunk, an end of its own). */
static const char TRUNK[] = "0 0 0 1\n1 0 0 1\n2 0 0 1\n3 0 0 1\n4 0 0 1\n5 0 0 1\n6 0 0 1\n7 0 0 1\n8 0 0 1\n9 0 0 1\n10 0 0 1\n"
                            "\n5 0 0 0.5\n5 1 0 0.5\n5 2 0 0.5\n5 3 0 0.5\n"
                            "\n7 0.005 0 1\n7 0 1 1\n7 0 2 1\n"
                            "\n8 0 -0.02 1\n8 0 -1 1\n8 0 -2 1\n";

static void test_branches_leave_a_trunks_middle(void **state)
{
    (void)state;
    model m = from_text(TRUNK);
    assert_int_equal(m.tree.junction_count, 2);
    assert_node(&m, "J1", 1, 6, 3);
    assert_node(&m, "J2", 1, 8, 3);
    assert_int_equal(tg_tree_node_at(&m.tree, 1, 0), tg_tree_find(&m.tree, "J1"));
    assert_int_equal(tg_tree_node_at(&m.tree, 2, 0), tg_tree_find(&m.tree, "J2"));
    assert_int_equal(tg_tree_node_at(&m.tree, 3, 0), tg_tree_find(&m.tree, "E4"));  /* 2% off: no join */
    assert_int_equal(tg_tree_node_at(&m.tree, 0, 8), TG_NO_NODE);
    assert_int_equal(m.tree.end_count, 5);
    assert_int_equal(m.tree.part_count, 2);
    assert_int_equal(m.tree.edge_count, 3 + 1 + 1 + 1);  /* the trunk in three runs */
    /* From the first branch's tip to the second's: back to the trunk, along it, out again. */
    tg_route r;
    assert_int_equal(tg_route_between(&m.tree, &m.line, tg_tree_find(&m.tree, "E2"), tg_tree_find(&m.tree, "E3"), &r), 0);
    assert_pieces(&r, "2:4-1 1:6-8 3:1-3");
    assert_int_equal(r.row_count, 4 + 2 + 2);
    assert_true(fabs(r.length - (3 + 2 + sqrt(0.005 * 0.005 + 1) + 1)) < 1e-12);
    tg_route_free(&r);
    model_free(&m);
}

/* data/network.txt: its branches start 0.5 beside the main line (radius
 * 0.3), outside its wall, and its loop 3 away: four paths that do not meet. */
static void test_paths_apart_do_not_meet(void **state)
{
    (void)state;
    model m;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/network.txt", &m.line, &err), 0);
    build_tree(&m, "data/network.txt");
    assert_int_equal(m.tree.end_count, 7);
    assert_int_equal(m.tree.junction_count, 0);
    assert_int_equal(m.tree.part_count, 4);
    assert_node(&m, "E1", 1, 6, 1);
    assert_node(&m, "E2", 2, 1, 1);
    assert_node(&m, "E7", 4, 5, 1);
    tg_route r;
    assert_int_equal(tg_route_farthest(&m.tree, &m.line, m.tree.root, &r), 0);
    assert_pieces(&r, "1:1-6");  /* path 1, as fly flew it before routes */
    tg_route_free(&r);
    assert_int_equal(tg_route_between(&m.tree, &m.line, tg_tree_find(&m.tree, "E3"), tg_tree_find(&m.tree, "E2"), &r), 0);
    assert_pieces(&r, "2:5-1");  /* a path backwards */
    assert_int_equal(tg_route_row(&r, &m.line, 0), m.line.paths[1].first + 4);
    assert_int_equal(tg_route_row(&r, &m.line, 4), m.line.paths[1].first);
    tg_route_free(&r);
    assert_int_equal(tg_route_between(&m.tree, &m.line, m.tree.root, tg_tree_find(&m.tree, "E3"), &r), 1);
    assert_null(r.pieces);
    model_free(&m);
}

/* ---- the SWC sample against its own samples ---- */

typedef struct sample { long id, parent; int type; double x, y, z, far; int children; } sample;

/* data/neuron.swc's samples, each with its distance from the root along
 * its parents and its count of children. */
static size_t read_samples(sample *s, size_t cap)
{
    size_t size, n = 0;
    char *text = tg_read_text("data/neuron.swc", &size);
    assert_non_null(text);
    for (char *line = strtok(text, "\n"); line && n < cap; line = strtok(NULL, "\n")) {
        sample *t = &s[n];
        double r;
        if (line[0] == '#' || sscanf(line, "%ld %d %lf %lf %lf %lf %ld", &t->id, &t->type, &t->x, &t->y, &t->z, &r, &t->parent) != 7) continue;
        assert_int_equal(t->id, (long)n + 1);  /* the sample numbers its samples in order, parents first */
        t->children = 0, t->far = 0;
        if (t->parent > 0) {
            sample *p = &s[t->parent - 1];
            p->children++;
            t->far = p->far + sqrt((t->x - p->x) * (t->x - p->x) + (t->y - p->y) * (t->y - p->y) + (t->z - p->z) * (t->z - p->z));
        }
        n++;
    }
    free(text);
    return n;
}

/* Its tips and branch points are the tree's ends and junctions, the soma
 * the root; the ball drawn for the soma is a part of its own; the default
 * route ends at the tip farthest from the soma along the neurites. */
static void test_an_swc_neuron_is_one_tree(void **state)
{
    (void)state;
    static sample s[600];
    size_t n = read_samples(s, 600);
    size_t tips = 0, forks = 0, far = 0;
    for (size_t i = 1; i < n; i++) {
        if (s[i].type == 1 && s[i].parent == 1) continue;  /* the three-point soma's outer samples: in its ball */
        tips += s[i].children == 0;
        forks += s[i].children >= 2;
        if (s[i].children == 0 && s[i].far > s[far].far) far = i;
    }
    model m = from_reader("data/neuron.swc");
    assert_int_equal(m.tree.part_count, 2);
    assert_int_equal(m.tree.end_count, tips + 2);  /* and the ball's two poles */
    assert_int_equal(m.tree.junction_count, forks);
    const tg_tree_node *root = named(&m, "root");
    assert_int_equal(root->degree, s[0].children - 2);
    assert_int_equal(m.tree.edge_count, m.tree.node_count - 2);  /* two trees: no loop */
    tg_route r;
    assert_int_equal(tg_route_farthest(&m.tree, &m.line, m.tree.root, &r), 0);
    const tg_row *end = &m.line.rows[tg_route_row(&r, &m.line, r.row_count - 1)];
    assert_true(end->x == s[far].x && end->y == s[far].y && end->z == s[far].z);
    assert_true(fabs(r.length - s[far].far) < 1e-9 * s[far].far);
    tg_route_free(&r);
    model_free(&m);
}

/* ---- routes ---- */

/* The default route and the one between the branches' tips: pieces, rows
 * (each junction once) and the edges it runs along. */
static void test_routes_through_the_bifurcation(void **state)
{
    (void)state;
    model m = from_reader("data/bifurcation.vtp");
    tg_route r;
    assert_int_equal(tg_route_farthest(&m.tree, &m.line, m.tree.root, &r), 0);
    assert_pieces(&r, "1:1-11 2:1-13");  /* the longer branch: 15.7081 against 15.7056 */
    assert_int_equal(r.to, tg_tree_find(&m.tree, "E1"));
    assert_int_equal(r.row_count, 11 + 13 - 1);
    assert_true(fabs(r.length - (20 + 15.7081)) < 1e-4);
    assert_int_equal(tg_route_row(&r, &m.line, 10), 10);   /* the junction, as the trunk's last row */
    assert_int_equal(tg_route_row(&r, &m.line, 11), 12);   /* then the branch's second */
    assert_int_equal(tg_route_edge_at(&m.tree, &r, 10, 0), 0);
    assert_int_equal(tg_route_edge_at(&m.tree, &r, 10, 1), 1);
    assert_int_equal(tg_route_edge_at(&m.tree, &r, 22, 1), TG_NO_NODE);
    size_t node;
    assert_int_equal(tg_route_next_node(&m.tree, &r, 1, &node), 10);
    assert_int_equal(node, tg_tree_find(&m.tree, "J1"));
    assert_int_equal(tg_route_next_node(&m.tree, &r, 11, &node), 22);
    assert_int_equal(node, r.to);
    /* The other branch at the junction: kept to it, then on to E2. */
    assert_int_equal(tg_route_branch(&m.tree, &m.line, &r, 10, 2), 0);
    assert_pieces(&r, "1:1-11 3:1-11");
    assert_int_equal(r.to, tg_tree_find(&m.tree, "E2"));
    assert_int_equal(tg_route_branch(&m.tree, &m.line, &r, 3, 2), 1);  /* row 3 is no node */
    tg_route_free(&r);
    assert_int_equal(tg_route_between(&m.tree, &m.line, tg_tree_find(&m.tree, "E1"), tg_tree_find(&m.tree, "E2"), &r), 0);
    assert_pieces(&r, "2:13-1 3:1-11");
    assert_int_equal(r.row_count, 13 + 11 - 1);
    tg_route_free(&r);
    model_free(&m);
}

/* One path's route is the path: its rows, in order. */
static void test_a_path_alone_is_its_route(void **state)
{
    (void)state;
    model m;
    tg_error err;
    assert_int_equal(tg_centreline_load("data/model2.txt", &m.line, &err), 0);
    build_tree(&m, "data/model2.txt");
    tg_route r, whole;
    assert_int_equal(tg_route_farthest(&m.tree, &m.line, m.tree.root, &r), 0);
    assert_int_equal(tg_route_of_path(&m.line, 0, &whole), 0);
    assert_pieces(&r, "1:1-28");
    assert_pieces(&whole, "1:1-28");
    for (size_t k = 0; k < r.row_count; k++) assert_int_equal(tg_route_row(&r, &m.line, k), k);
    tg_route_free(&r);
    tg_route_free(&whole);
    model_free(&m);
}

/* ---- the camera on a route ---- */

static double apart(tg_vec3 a, tg_vec3 b) { return tg_v3_length(tg_v3_sub(a, b)); }

/* Through the junction the eye moves on by a fraction of a row's spacing
 * per frame, as along a path, and looks along the route: at the junction,
 * at the branch's second row. */
static void test_the_eye_goes_smoothly_through_a_junction(void **state)
{
    (void)state;
    model m = from_reader("data/bifurcation.vtp");
    tg_route r;
    assert_int_equal(tg_route_farthest(&m.tree, &m.line, m.tree.root, &r), 0);
    tg_scene scene = tg_scene_make(&m.line, NULL);
    tg_view v = tg_view_start();
    v.route = &r;
    double spacing = 0;
    for (size_t k = 1; k < r.row_count; k++) {
        const tg_row *a = &m.line.rows[tg_route_row(&r, &m.line, k - 1)], *b = &m.line.rows[tg_route_row(&r, &m.line, k)];
        double d = sqrt((a->x - b->x) * (a->x - b->x) + (a->y - b->y) * (a->y - b->y) + (a->z - b->z) * (a->z - b->z));
        if (d > spacing) spacing = d;
    }
    const int per_row = 8;
    long frames = (long)(r.row_count - 2) * per_row + 1;
    tg_vec3 before = tg_view_camera(&scene, &v).eye;
    for (long f = 2; f <= frames; f++) {
        v.at = (double)(f - 1) / per_row;
        tg_vec3 eye = tg_view_camera(&scene, &v).eye;
        assert_true(apart(eye, before) > 0);
        assert_true(apart(eye, before) <= spacing / per_row + 1e-5);
        before = eye;
    }
    v.at = 10;
    tg_camera at_junction = tg_view_camera(&scene, &v);
    const tg_row *second = &m.line.rows[m.line.paths[1].first + 1];
    assert_true(apart(at_junction.eye, tg_v3(0, 0, 20)) == 0);
    assert_true(apart(at_junction.aim, tg_v3((float)second->x, (float)second->y, (float)second->z)) == 0);
    assert_int_equal(tg_view_row(&scene, &v), 10);
    tg_route_free(&r);
    model_free(&m);
}

/* Pixels more than 2 levels apart in two images (RGBA). */
static double share_off(const uint8_t *a, const uint8_t *b, size_t n)
{
    size_t off = 0;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            if (abs(a[4 * i + k] - b[4 * i + k]) > 2) {
                off++;
                break;
            }
    return (double)off / (double)n;
}

/* Every row of the route into a branch, at the level of detail and at full
 * detail: under 1% of pixels more than 2 levels apart, the bound make
 * lod-sweep finds on single paths; and the fast path (occlusion culling,
 * far sides left out) the same image as the reference one. */
static void test_detail_and_culling_hold_on_a_route(void **state)
{
    (void)state;
    model m = from_reader("data/bifurcation.vtp");
    tg_route r;
    assert_int_equal(tg_route_farthest(&m.tree, &m.line, m.tree.root, &r), 0);
    tg_tube tube;
    tg_error err;
    tg_tube_options o = tg_tube_defaults(&m.line);
    assert_int_equal(tg_tube_build(&m.line, &o, &tube, &err), 0);
    tg_scene scene = tg_scene_make(&m.line, &tube);
    tg_framebuffer fb[3];
    for (int i = 0; i < 3; i++) assert_int_equal(tg_framebuffer_init(&fb[i], 160, 120), 0);
    tg_view v = tg_view_start();
    v.route = &r;
    double worst = 0;
    for (size_t k = 0; k + 1 < r.row_count; k++) {
        v.at = (double)k + 0.5 * (k % 2);
        for (int i = 0; i < 3; i++) {
            tg_style st = tg_style_for(TG_PRESET_DEFAULT);
            st.lod = i != 1;
            st.pipeline = i == 2 ? TG_PIPELINE_REFERENCE : TG_PIPELINE_FAST;
            tg_context ctx;
            tg_context_init(&ctx, &fb[i]);
            assert_int_equal(tg_render_main(&ctx, &scene, &v, &st), 0);
            tg_context_free(&ctx);
        }
        double off = share_off(fb[0].color, fb[1].color, 160 * 120);
        if (off > worst) worst = off;
        assert_memory_equal(fb[0].color, fb[2].color, 160 * 120 * 4);
    }
    assert_true(worst < 0.01);
    for (int i = 0; i < 3; i++) tg_framebuffer_free(&fb[i]);
    tg_tube_free(&tube);
    tg_route_free(&r);
    model_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_bifurcation_is_one_junction),
        cmocka_unit_test(test_branches_leave_a_trunks_middle),
        cmocka_unit_test(test_paths_apart_do_not_meet),
        cmocka_unit_test(test_an_swc_neuron_is_one_tree),
        cmocka_unit_test(test_routes_through_the_bifurcation),
        cmocka_unit_test(test_a_path_alone_is_its_route),
        cmocka_unit_test(test_the_eye_goes_smoothly_through_a_junction),
        cmocka_unit_test(test_detail_and_culling_hold_on_a_route),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
