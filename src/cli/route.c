/* The way the camera inside follows through a file's paths (3dgen/tree.h):
 * --route A:B between two named nodes, --path N alone (as before routes),
 * or by default from the root to the end point farthest from it, which for
 * a file of one path is that path, first row to last. */
#include <string.h>

#include "cli.h"

/* "E1", "E1, E2" or "E1 to E5": count names from prefix 1. */
static void name_run(char *buf, size_t size, char prefix, size_t count)
{
    if (count <= 2) snprintf(buf, size, "%c1%s", prefix, count == 2 ? (prefix == 'E' ? ", E2" : ", J2") : "");
    else snprintf(buf, size, "%c1 to %c%zu", prefix, prefix, count);
}

const char *cli_node_names(const tg_tree *t, char *buf, size_t size)
{
    char ends[64] = "", junctions[64] = "";
    if (t->end_count) name_run(ends, sizeof ends, 'E', t->end_count);
    if (t->junction_count) name_run(junctions, sizeof junctions, 'J', t->junction_count);
    if (ends[0] && junctions[0]) snprintf(buf, size, "root, %s and %s", ends, junctions);
    else snprintf(buf, size, "root%s%s%s", ends[0] || junctions[0] ? " and " : "", ends, junctions);
    return buf;
}

/* The two names of --route A:B (the parser checked there are two). */
static void route_names(const char *text, char a[CLI_SHOWN], char b[CLI_SHOWN])
{
    const char *colon = strchr(text, ':');
    size_t n = (size_t)(colon - text);
    snprintf(a, CLI_SHOWN, "%.*s", (int)(n < CLI_SHOWN - 1 ? n : CLI_SHOWN - 1), text);
    snprintf(b, CLI_SHOWN, "%s", colon + 1);
}

/* The model's name in messages: the viewer's built-in one has no file. */
static const char *model_name(const cli_options *o) { return o->file ? cli_file_name(o) : "the built-in digestive model"; }

static int named_route(const cli_options *o, const tg_centreline *line, cli_way *w)
{
    char a[CLI_SHOWN], b[CLI_SHOWN], names[200], shown[CLI_SHOWN];
    route_names(o->route, a, b);
    size_t from = tg_tree_find(&w->tree, a), to = tg_tree_find(&w->tree, b);
    if (from == TG_NO_NODE || to == TG_NO_NODE) {
        fprintf(stderr, "3dgen %s: --route: expected names of end points or junctions of %s (%s), found '%s'\n", o->command,
                cli_shown(model_name(o), shown), cli_node_names(&w->tree, names, sizeof names), from == TG_NO_NODE ? a : b);
        return EXIT_INPUT;
    }
    int rc = tg_route_between(&w->tree, line, from, to, &w->route);
    if (rc == 1)
        fprintf(stderr,
                "3dgen %s: --route %s: expected two end points joined through the network, found no route from %s to %s "
                "(the paths of %s make %zu parts that do not meet)\n",
                o->command, o->route, a, b, cli_shown(model_name(o), shown), w->tree.part_count);
    return rc == 0 ? EXIT_OK : rc == 1 ? EXIT_INPUT : -1;
}

int cli_way_open(const cli_options *o, const tg_centreline *line, cli_way *w)
{
    memset(w, 0, sizeof *w);
    tg_error err;
    if (tg_tree_build(line, model_name(o), &w->tree, &err) != 0) {
        fprintf(stderr, "%s\n", err.message);
        return EXIT_INPUT;
    }
    int rc = EXIT_OK;
    if (o->path_given && (o->path < 1 || (size_t)o->path > line->path_count)) {
        fprintf(stderr, "3dgen %s: --path: expected a path from 1 to %zu, found %d\n", o->command, line->path_count, o->path);
        rc = EXIT_INPUT;
    } else if (o->path_given) {
        rc = tg_route_of_path(line, (size_t)o->path - 1, &w->route) == 0 ? EXIT_OK : -1;
    } else if (o->route) {
        rc = named_route(o, line, w);
    } else {
        rc = tg_route_farthest(&w->tree, line, w->tree.root, &w->route) == 0 ? EXIT_OK : -1;
    }
    if (rc == -1) fprintf(stderr, "3dgen %s: expected to find memory for the route, found none\n", o->command);
    if (rc != EXIT_OK) cli_way_close(w);
    return rc == -1 ? EXIT_INPUT : rc;
}

void cli_way_close(cli_way *w)
{
    tg_route_free(&w->route);
    tg_tree_free(&w->tree);
}

int cli_view_on_way(const cli_options *o, const tg_centreline *line, cli_way *w, tg_view *v)
{
    memset(w, 0, sizeof *w);
    if (!o->route) return cli_view(o, line, v) == 0 ? EXIT_OK : EXIT_INPUT;
    cli_options whole = *o;
    whole.at_given = 0;  /* the view's other settings; --at is the route's */
    cli_view(&whole, line, v);
    int rc = cli_way_open(o, line, w);
    if (rc != EXIT_OK) return rc;
    double at = o->at_given ? o->at - 1 : 0, last = (double)(w->route.row_count - 2);
    if (!(at >= 0 && at <= last)) {
        fprintf(stderr, "3dgen %s: --at: expected a row of the route from 1 to %zu (the camera aims at the next row), found %.15g\n",
                o->command, w->route.row_count - 1, o->at);
        cli_way_close(w);
        return EXIT_INPUT;
    }
    v->route = &w->route;
    v->at = at;
    return EXIT_OK;
}
