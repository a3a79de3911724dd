/* Command-line options shared by the subcommands, read with the option
 * table (option_table.c). Every bad option gets one line on stderr saying
 * what was wrong and what is allowed, and exit 2. */
#include <assert.h>
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "3dgen/text.h"
#include "option_table.h"

int cli_usage_error(const cli_options *o, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "3dgen %s: ", o->command);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, " (see 3dgen %s --help)\n", o->command);
    return -1;
}

const char *cli_shown(const char *text, char buf[CLI_SHOWN])
{
    return tg_escape_text(text, strlen(text), CLI_SHOWN, buf, CLI_SHOWN);
}

static void defaults(cli_options *o, const char *command)
{
    memset(o, 0, sizeof *o);
    o->command = command;
    o->width = 500, o->height = 500;
    o->zoom = 1.0;
    o->fovy = 90.0;
    o->preset = TG_PRESET_DEFAULT;
    o->sides = o->geometry = o->two_sided = o->marks = o->normals = o->resample = o->junctions = -1;
    o->stage = TG_STAGE_FINAL;
    o->per_row = 8;
    o->fill_rule = 1;
    o->lod = 1;
    o->inner_cull = 1;
    o->pipeline = TG_PIPELINE_FAST;
    o->every = 1;
    o->path = 1;
    o->threads = 0;
    o->colormap = -1;
}

static const char *const STAGE_NAMES[] = {"final", "wireframe", "depth", "normals", "flat", "unlit", "overdraw", "facing"};

/* The value as the table says to read it: CLI_STORED, or CLI_REFUSED. */
static int read_value(const cli_option *opt, cli_value *v)
{
    long n;
    switch (opt->reading) {
    case CLI_WORD:
    case CLI_SWITCH:
        v->word = cli_read_word(v->text, opt->metavar, opt->also);
        return v->word < 0 ? CLI_REFUSED : CLI_STORED;
    case CLI_DECIMAL: return cli_read_decimal(v->text, opt->lo, opt->hi, &v->number) != 0 ? CLI_REFUSED : CLI_STORED;
    case CLI_WHOLE:
        if (cli_read_whole(v->text, (long)opt->lo, (long)opt->hi, &n) != 0) return CLI_REFUSED;
        v->number = (double)n;
        return CLI_STORED;
    case CLI_FLAG:
    case CLI_TEXT: break;
    }
    return CLI_STORED;
}

/* An option with no store: its field, of the type its reading names. */
static void store_at_offset(cli_options *o, const cli_option *opt, const cli_value *v)
{
    char *field = (char *)o + opt->offset;
    switch (opt->reading) {
    case CLI_FLAG: *(int *)field = 1; break;
    case CLI_TEXT: *(const char **)field = v->text; break;
    case CLI_WORD: *(int *)field = v->word; break;
    case CLI_SWITCH: *(int *)field = v->word == 0; break;  /* "on|off" */
    case CLI_DECIMAL: *(double *)field = v->number; break;
    case CLI_WHOLE: *(int *)field = (int)v->number; break;
    }
}

/* The option `name` with its value (NULL for a flag); -1 after a message. */
static int apply(cli_options *o, const cli_option *opt, const char *name, const char *text)
{
    cli_value v = {.name = name, .text = text};
    int rc = read_value(opt, &v);
    if (rc == CLI_STORED && opt->store) rc = opt->store(o, &v);
    else if (rc == CLI_STORED) store_at_offset(o, opt, &v);
    if (rc == CLI_STORED) return 0;
    if (rc == CLI_REPORTED) return -1;
    char shown[CLI_SHOWN], words[256];
    const char *expected = opt->expected;
    if (opt->reading == CLI_WORD || opt->reading == CLI_SWITCH) expected = cli_words_text(opt->metavar, words, sizeof words);
    return cli_usage_error(o, "%s: expected %s, found '%s'", name, expected, cli_shown(text, shown));
}

/* A camera gluLookAt can orient: a view direction, and an up across it. */
static int check_camera(const cli_options *o)
{
    if (!o->eye_given) return 0;
    tg_camera c = {o->eye, o->aim, o->up_given ? o->up : tg_v3(0, 1, 0)};
    if (tg_camera_eye_at_aim(c))
        return cli_usage_error(o, "--eye and --aim: expected two different points, found %s and %s", o->eye_text, o->aim_text);
    if (!o->up_given) return 0;  /* the default up gives way to another when parallel */
    if (tg_v3_dot(o->up, o->up) == 0) return cli_usage_error(o, "--up: expected a direction, found %s", o->up_text);
    if (tg_camera_up_along_view(c))
        return cli_usage_error(o, "--up: expected a direction not parallel to the view from --eye to --aim, found %s", o->up_text);
    return 0;
}

/* The option at argv[*i], and its value after it; -1 after a message. An
 * option the command does not take is unknown to it. */
static int parse_option(cli_options *o, const cli_command *command, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    const cli_option *opt = cli_find_option(a);
    char shown[CLI_SHOWN];
    if (!opt || !(opt->commands & command->bit)) return cli_usage_error(o, "unknown option '%s'", cli_shown(a, shown));
    if (opt->reading == CLI_FLAG) return apply(o, opt, a, NULL);
    if (*i + 1 >= argc) return cli_usage_error(o, "%s: expected a value, found the end of the command", a);
    *i += 1;
    return apply(o, opt, a, argv[*i]);
}

/* The options given together that cannot be. */
static int check_together(const cli_options *o, const cli_command *command)
{
    if (!o->file && !command->file_optional) return cli_usage_error(o, "expected a model file, found none");
    if (o->view_given && o->at_given) return cli_usage_error(o, "--view and --at: expected one of them, found both");
    if ((o->eye_given || o->aim_given) && (o->view_given || o->at_given))
        return cli_usage_error(o, "--eye/--aim: expected them without --view or --at, found both");
    if (o->eye_given != o->aim_given) return cli_usage_error(o, "--eye and --aim: expected both, found one");
    if (o->route && (o->path_given || o->view_given || o->eye_given))
        return cli_usage_error(o, "--route and %s: expected one of them, found both", o->path_given ? "--path" : o->view_given ? "--view" : "--eye");
    if (o->up_given && !o->up_is_axis && !o->eye_given)
        return cli_usage_error(o, "--up X,Y,Z: expected it with --eye and --aim (x, y or z name the up axis of any view), found no --eye");
    if (!o->color_by && (o->colormap >= 0 || o->range_given || o->legend))
        return cli_usage_error(o, "%s: expected it with --color-by, found no --color-by",
                               o->legend ? "--legend" : o->range_given ? "--range" : "--colormap");
    if (o->resample == 1 && (o->preset == TG_PRESET_SEED || o->geometry == 0))
        return cli_usage_error(o, "--resample on and %s: expected one of them (the seed geometry's rings are the rows as given), found both",
                               o->geometry == 0 ? "--geometry seed" : "--preset seed");
    if (o->legend && o->layout)
        return cli_usage_error(o, "--legend and --layout: expected one of them (the layout window shows no colours), found both");
    if (o->background_given && (o->stage == TG_STAGE_WIREFRAME || o->stage == TG_STAGE_DEPTH || o->stage == TG_STAGE_OVERDRAW ||
                                o->stage == TG_STAGE_FACING))
        return cli_usage_error(o, "--background and --stage %s: expected one of them (the %s stage has a fixed background), found both",
                               STAGE_NAMES[o->stage], STAGE_NAMES[o->stage]);
    return check_camera(o);
}

int cli_parse(cli_options *o, const char *command, int argc, char **argv, int first)
{
    const cli_command *c = cli_find_command(command);
    assert(c != NULL);  /* the commands call it with their own names */
    defaults(o, command);
    char shown[CLI_SHOWN];
    int options_ended = 0;  /* after "--" every argument is a file name, "-x.txt" too */
    for (int i = first; i < argc; i++) {
        const char *a = argv[i];
        if (!options_ended && !strcmp(a, "--")) {
            options_ended = 1;
        } else if (options_ended || a[0] != '-' || a[1] == 0) {  /* "-" alone: standard input */
            if (o->file) return cli_usage_error(o, "expected one model file, found a second: '%s'", cli_shown(a, shown));
            o->file = a;
        } else if (parse_option(o, c, argc, argv, &i) != 0) {
            return -1;
        }
    }
    if (o->help) return 0;
    if (check_together(o, c) != 0) return -1;
    if (o->layout && !o->size_given) o->width = o->height = 300;
    return 0;
}

tg_style cli_style(const cli_options *o)
{
    tg_style s = tg_style_for(o->preset);
    if (o->two_sided >= 0) s.two_sided = o->two_sided;
    if (o->background_given) s.background = o->background;
    s.stage = o->stage;
    s.top_left_rule = o->fill_rule;
    s.lod = o->lod;
    s.inner_cull = o->inner_cull;
    s.pipeline = o->pipeline;
    return s;
}

tg_color cli_layout_background(const cli_options *o)
{
    return o->background_given ? o->background : (tg_color){0, 0, 0, 1};
}

/* A number as the user would write it: 28, 4.5. */
static const char *cli_number(double x, char buf[32])
{
    snprintf(buf, 32, "%.15g", x);
    return buf;
}

/* The thesis's left and right eyes stand 1.5 half-heights from the model's
 * middle: with no height they stand on it, and see nothing. */
static int check_thesis_side(const cli_options *o, const tg_centreline *line, const tg_view *v)
{
    static const char *const SIDE_NAMES[] = {"front", "back", "left", "right"};
    if (o->preset != TG_PRESET_SEED) return 0;
    tg_scene scene = tg_scene_make(line, NULL);
    if (!tg_camera_eye_at_aim(tg_view_camera(&scene, v))) return 0;
    fprintf(stderr,
            "3dgen %s: --view %s: expected a model with a height for the thesis camera of --preset seed, found one with "
            "no extent in %s (the default preset shows it)\n",
            o->command, SIDE_NAMES[v->kind - TG_VIEW_FRONT], v->up_axis == TG_UP_X ? "x" : v->up_axis == TG_UP_Z ? "z" : "y");
    return -1;
}

int cli_view(const cli_options *o, const tg_centreline *line, tg_view *v)
{
    *v = tg_view_start();
    v->zoom = o->zoom;
    v->fovy = o->fovy;
    v->look_back = o->look_back;
    v->turn[0] = o->turn[0], v->turn[1] = o->turn[1];
    for (int i = 0; i < 3; i++) v->rotate[i] = o->rotate[i];
    v->up_axis = o->up_axis;
    if (o->view_given) {
        v->kind = o->view_kind;
        return check_thesis_side(o, line, v);
    }
    if (o->eye_given) {
        v->kind = TG_VIEW_CUSTOM;
        v->eye = o->eye, v->aim = o->aim;
        v->up = o->up_given ? o->up : tg_v3(0, 1, 0);
        return 0;
    }
    double at = o->at_given ? o->at - 1 : 0;   /* 0-based, maybe between rows */
    int in_file = at >= 0 && at < (double)line->row_count;  /* else no row: said below, as for the last row */
    size_t row = in_file ? (size_t)floor(at) : 0;
    int between = at != floor(at);
    for (size_t p = 0; p < line->path_count && in_file; p++) {
        const tg_path *path = &line->paths[p];
        if (row < path->first || row >= path->first + path->count) continue;
        /* The eye may go from the first row to the one before the last. */
        if (row + 1 == path->first + path->count || (between && row + 2 == path->first + path->count)) break;
        v->path = p;
        v->at = at - (double)path->first;
        return 0;
    }
    char number[32];
    if (line->path_count == 1)
        fprintf(stderr, "3dgen %s: --at: expected a row from 1 to %zu (the camera aims at the next row), found %s\n",
                o->command, line->row_count - 1, cli_number(o->at, number));
    else
        fprintf(stderr, "3dgen %s: --at: expected a row that is not the last of its path (the camera aims at the next row), found %s\n",
                o->command, cli_number(o->at, number));
    return -1;
}

tg_tube_options cli_tube_options(const cli_options *o, const tg_centreline *line)
{
    tg_tube_options t = tg_preset_tube_options(o->preset, line);
    if (o->sides >= 0) t.sides = o->sides;
    if (o->geometry >= 0) t.geometry = o->geometry == 0 ? TG_GEOMETRY_SEED : TG_GEOMETRY_AUTO;
    if (o->normals >= 0) t.normals = o->normals == 0 ? TG_NORMALS_SEED : TG_NORMALS_SMOOTH;
    if (o->marks >= 0) t.marks = o->marks;
    if (o->resample >= 0) t.resample = o->resample;
    if (o->junctions >= 0) t.junctions = o->junctions;
    static const tg_caps CAPS[] = {TG_CAPS_OFF, TG_CAPS_ROUND, TG_CAPS_FLAT, TG_CAPS_ROUND};  /* on: round, the usual end of a vessel */
    t.caps = CAPS[o->caps];
    /* The default side count depends on the rings, so on the options just
     * set (a preset's or --resample's); --sides always wins. */
    if (o->sides < 0) t.sides = tg_tube_auto_sides(line, &t);
    return t;
}

tg_allocator cli_allocator(const cli_options *o)
{
    int many_frames = !strcmp(o->command, "view") || !strcmp(o->command, "fly");
    return many_frames ? tg_large_page_allocator() : (tg_allocator){0};
}

int cli_build_tube(const cli_options *o, tg_centreline *line, tg_tube *tube, const char *who)
{
    tg_error err;
    tg_tube_options t = cli_tube_options(o, line);
    if (o->resample == 1 && t.geometry == TG_GEOMETRY_SEED) {
        fprintf(stderr, "%s: --resample on: expected a file without an angle column, or --geometry auto, found one with an angle column "
                        "(the seed geometry's rings are the rows as given)\n", who);
        tg_centreline_free(line);
        return -1;
    }
    tg_pool *pool = cli_pool(o);  /* the mesh is the same for any thread count */
    t.executor = tg_pool_executor(pool);
    t.allocator = cli_allocator(o);
    cli_job job = {o, 0};
    t.check = cli_mesh_check, t.check_self = &job;
    int rc = tg_tube_build(line, &t, tube, &err);
    tg_pool_destroy(pool);
    if (rc != 0) {
        if (job.own_message) fprintf(stderr, "%s\n", err.message);
        else fprintf(stderr, "%s: %s\n", who, err.message);
        tg_centreline_free(line);
        return -1;
    }
    return 0;
}

tg_pool *cli_pool(const cli_options *o) { return tg_pool_create(o->threads); }
