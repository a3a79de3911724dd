/* Command-line options shared by the subcommands. Every bad option gets one
 * line on stderr saying what was wrong and what is allowed, and exit 2. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"
#include "cli.h"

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

/* Every number an option takes is read as centreline files read theirs
 * (tg_parse_decimal): decimal only, so 0x10, inf, nan and " 5" are refused
 * everywhere, not accepted by one option and refused by a file. */
static int parse_double(const char *s, double lo, double hi, double *out)
{
    double v;
    if (tg_parse_decimal(s, strlen(s), &v) != 0 || !(v >= lo && v <= hi)) return -1;
    *out = v;
    return 0;
}

/* A whole number: the same reading, and no fraction. */
static int parse_long(const char *s, long lo, long hi, long *out)
{
    double v;
    if (parse_double(s, (double)lo, (double)hi, &v) != 0 || v != floor(v)) return -1;
    *out = (long)v;
    return 0;
}

/* "A,B" or "A,B,C" (count values) with each in [lo, hi]. */
static int parse_list(const char *s, int count, double lo, double hi, double *out)
{
    char buf[256];
    if (strlen(s) >= sizeof buf) return -1;
    strcpy(buf, s);
    char *p = buf;
    for (int i = 0; i < count; i++) {
        char *comma = strchr(p, ',');
        if ((i < count - 1) != (comma != NULL)) return -1;  /* exactly count - 1 commas */
        if (comma) *comma = 0;
        if (parse_double(p, lo, hi, &out[i]) != 0) return -1;
        p = comma ? comma + 1 : p;
    }
    return 0;
}

static int parse_triple(const char *s, double lo, double hi, double out[3]) { return parse_list(s, 3, lo, hi, out); }

static int parse_size(const char *s, int *w, int *h)
{
    const char *x = strchr(s, 'x');
    if (!x) return -1;
    char a[32];
    if ((size_t)(x - s) >= sizeof a) return -1;
    memcpy(a, s, (size_t)(x - s));
    a[x - s] = 0;
    long lw, lh;
    if (parse_long(a, 1, TG_MAX_SIZE, &lw) != 0 || parse_long(x + 1, 1, TG_MAX_SIZE, &lh) != 0) return -1;
    *w = (int)lw, *h = (int)lh;
    return 0;
}

static int parse_word(const char *s, const char *const *words, int count)
{
    for (int i = 0; i < count; i++)
        if (strcmp(s, words[i]) == 0) return i;
    return -1;
}

static tg_vec3 vec(const double v[3]) { return tg_v3((float)v[0], (float)v[1], (float)v[2]); }

static void defaults(cli_options *o, const char *command)
{
    memset(o, 0, sizeof *o);
    o->command = command;
    o->width = 500, o->height = 500;
    o->zoom = 1.0;
    o->fovy = 90.0;
    o->preset = TG_PRESET_DEFAULT;
    o->sides = o->geometry = o->two_sided = o->marks = o->normals = -1;
    o->stage = TG_STAGE_FINAL;
    o->per_row = 8;
    o->fill_rule = 1;
    o->lod = 1;
    o->inner_cull = 1;
    o->pipeline = TG_PIPELINE_FAST;
    o->every = 1;
    o->path = 1;
    o->threads = 0;
}

static int allowed_option(const char *allowed, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = strstr(allowed, name); p; p = strstr(p + 1, name))
        if ((p == allowed || p[-1] == ' ') && (p[n] == ' ' || p[n] == 0)) return 1;
    return 0;
}

static const char *const ON_OFF[] = {"off", "on"};
static const char *const STAGE_NAMES[] = {"final", "wireframe", "depth", "normals", "flat", "unlit", "overdraw"};

/* One option with its value; returns -1 after printing an error. */
static int apply(cli_options *o, const char *name, const char *value)
{
    char buf[CLI_SHOWN];
    const char *shown = cli_shown(value, buf);  /* the value as messages quote it */
    static const char *const LOOKS[] = {"front", "back"};
    static const char *const VIEWS[] = {"front", "back", "left", "right"};
    static const char *const PRESETS[] = {"default", "seed"};
    static const char *const GEOMETRIES[] = {"seed", "auto"};
    static const char *const NORMALS[] = {"seed", "smooth"};
    double t[3];
    long n;
    int k;
    if (!strcmp(name, "-o") || !strcmp(name, "--output")) { o->output = value; return 0; }
    if (!strcmp(name, "--size")) {
        if (parse_size(value, &o->width, &o->height) != 0)
            return cli_usage_error(o, "--size: expected WIDTHxHEIGHT from 1x1 to %dx%d, found '%s'", TG_MAX_SIZE, TG_MAX_SIZE, shown);
        o->size_given = 1;
        return 0;
    }
    if (!strcmp(name, "--at")) {
        /* Which rows exist depends on the file: cli_view says (exit 1, as for any row the file lacks). */
        if (parse_double(value, -1e300, 1e300, &o->at) != 0)
            return cli_usage_error(o, "--at: expected a row number such as 4 or 4.5, found '%s'", shown);
        o->at_given = 1;
        return 0;
    }
    if (!strcmp(name, "--turn")) {
        double t2[2];
        if (parse_list(value, 2, -360, 360, t2) != 0 || t2[1] < -89 || t2[1] > 89)
            return cli_usage_error(o, "--turn: expected YAW,PITCH in degrees (pitch from -89 to 89), found '%s'", shown);
        o->turn[0] = t2[0], o->turn[1] = t2[1];
        return 0;
    }
    if (!strcmp(name, "--look")) {
        if ((k = parse_word(value, LOOKS, 2)) < 0) return cli_usage_error(o, "--look: expected front or back, found '%s'", shown);
        o->look_back = k;
        return 0;
    }
    if (!strcmp(name, "--view")) {
        if ((k = parse_word(value, VIEWS, 4)) < 0) return cli_usage_error(o, "--view: expected front, back, left or right, found '%s'", shown);
        o->view_kind = (tg_view_kind)(TG_VIEW_FRONT + k);
        o->view_given = 1;
        return 0;
    }
    if (!strcmp(name, "--zoom")) {
        if (parse_double(value, 0.001, 1000, &o->zoom) != 0) return cli_usage_error(o, "--zoom: expected a factor from 0.001 to 1000, found '%s'", shown);
        return 0;
    }
    if (!strcmp(name, "--fov")) {
        if (parse_double(value, 1, 179, &o->fovy) != 0) return cli_usage_error(o, "--fov: expected degrees from 1 to 179, found '%s'", shown);
        return 0;
    }
    if (!strcmp(name, "--rotate")) {
        if (parse_triple(value, -1e6, 1e6, o->rotate) != 0) return cli_usage_error(o, "--rotate: expected AX,AY,AZ in degrees, found '%s'", shown);
        return 0;
    }
    if (!strcmp(name, "--eye") || !strcmp(name, "--aim") || !strcmp(name, "--up")) {
        /* The limit of a file's coordinates (TG_MAX_COORD), said as the parser says it. */
        if (parse_triple(value, -TG_MAX_COORD, TG_MAX_COORD, t) != 0)
            return cli_usage_error(o, "%s: expected X,Y,Z each from -1e7 to 1e7, found '%s'", name, shown);
        if (name[2] == 'e') o->eye = vec(t), o->eye_given = 1, o->eye_text = value;
        else if (name[2] == 'a') o->aim = vec(t), o->aim_given = 1, o->aim_text = value;
        else o->up = vec(t), o->up_given = 1, o->up_text = value;
        return 0;
    }
    if (!strcmp(name, "--preset")) {
        if ((k = parse_word(value, PRESETS, 2)) < 0) return cli_usage_error(o, "--preset: expected default or seed, found '%s'", shown);
        o->preset = (tg_preset)k;
        return 0;
    }
    if (!strcmp(name, "--sides")) {
        if (parse_long(value, TG_MIN_SIDES, TG_MAX_SIDES, &n) != 0)
            return cli_usage_error(o, "--sides: expected a whole number from %d to %d, found '%s'", TG_MIN_SIDES, TG_MAX_SIDES, shown);
        o->sides = (int)n;
        return 0;
    }
    if (!strcmp(name, "--geometry")) {
        if ((o->geometry = parse_word(value, GEOMETRIES, 2)) < 0) return cli_usage_error(o, "--geometry: expected seed or auto, found '%s'", shown);
        return 0;
    }
    if (!strcmp(name, "--normals")) {
        if ((o->normals = parse_word(value, NORMALS, 2)) < 0) return cli_usage_error(o, "--normals: expected seed or smooth, found '%s'", shown);
        return 0;
    }
    if (!strcmp(name, "--lod") || !strcmp(name, "--inner-cull")) {
        if ((k = parse_word(value, ON_OFF, 2)) < 0) return cli_usage_error(o, "%s: expected on or off, found '%s'", name, shown);
        if (name[2] == 'l') o->lod = k;
        else o->inner_cull = k;
        return 0;
    }
    if (!strcmp(name, "--two-sided") || !strcmp(name, "--marks")) {
        if ((k = parse_word(value, ON_OFF, 2)) < 0) return cli_usage_error(o, "%s: expected on or off, found '%s'", name, shown);
        if (name[2] == 't') o->two_sided = k;
        else o->marks = k;
        return 0;
    }
    if (!strcmp(name, "--background")) {
        if (parse_triple(value, 0, 1, t) != 0) return cli_usage_error(o, "--background: expected R,G,B from 0 to 1, found '%s'", shown);
        o->background = (tg_color){(float)t[0], (float)t[1], (float)t[2], 1};
        o->background_given = 1;
        return 0;
    }
    if (!strcmp(name, "--stage")) {
        if ((k = parse_word(value, STAGE_NAMES, 7)) < 0)
            return cli_usage_error(o, "--stage: expected wireframe, depth, normals, flat, unlit or overdraw, found '%s'", shown);
        o->stage = (tg_stage)k;
        return 0;
    }
    if (!strcmp(name, "--every")) {
        if (parse_long(value, 1, 1000000, &n) != 0) return cli_usage_error(o, "--every: expected a whole number from 1 to 1000000, found '%s'", shown);
        o->every = (int)n;
        return 0;
    }
    if (!strcmp(name, "--per-row")) {
        if (parse_long(value, 1, 1000, &n) != 0) return cli_usage_error(o, "--per-row: expected frames per row from 1 to 1000, found '%s'", shown);
        o->per_row = (int)n;
        return 0;
    }
    if (!strcmp(name, "--path")) {
        if (parse_long(value, -2000000000L, 2000000000L, &n) != 0)  /* the range is the file's: cmd_fly checks it */
            return cli_usage_error(o, "--path: expected a whole path number, found '%s'", shown);
        o->path = (int)n;
        return 0;
    }
    if (!strcmp(name, "--frames")) {
        const char *colon = strchr(value, ':');
        long a, b;
        char first[32];
        if (!colon || (size_t)(colon - value) >= sizeof first) return cli_usage_error(o, "--frames: expected A:B, found '%s'", shown);
        memcpy(first, value, (size_t)(colon - value));
        first[colon - value] = 0;
        /* Which frames exist depends on the file and --per-row: cmd_fly checks A and B against them. */
        if (parse_long(first, -2000000000L, 2000000000L, &a) != 0 || parse_long(colon + 1, -2000000000L, 2000000000L, &b) != 0 || b < a)
            return cli_usage_error(o, "--frames: expected A:B, whole frame numbers with A <= B, found '%s'", shown);
        o->frame_first = (int)a, o->frame_last = (int)b, o->frames_given = 1;
        return 0;
    }
    if (!strcmp(name, "--fill-rule")) {
        static const char *const RULES[] = {"none", "top-left"};
        if ((k = parse_word(value, RULES, 2)) < 0) return cli_usage_error(o, "--fill-rule: expected top-left or none, found '%s'", shown);
        o->fill_rule = k;
        return 0;
    }
    if (!strcmp(name, "--pixel")) {
        double t2[2];
        if (parse_list(value, 2, 0, TG_MAX_SIZE - 1, t2) != 0 || t2[0] != (int)t2[0] || t2[1] != (int)t2[1])
            return cli_usage_error(o, "--pixel: expected X,Y in whole pixels from the top-left corner, found '%s'", shown);
        if (o->pixel_count == CLI_MAX_PIXELS)
            return cli_usage_error(o, "--pixel: expected at most %d pixels in one run, found more", CLI_MAX_PIXELS);
        o->pixel[o->pixel_count].x = (int)t2[0], o->pixel[o->pixel_count].row = (int)t2[1];
        o->pixel_count++;
        return 0;
    }
    if (!strcmp(name, "--pipeline")) {
        static const char *const PIPELINES[] = {"fast", "reference"};
        if ((k = parse_word(value, PIPELINES, 2)) < 0) return cli_usage_error(o, "--pipeline: expected reference or fast, found '%s'", value);
        o->pipeline = k ? TG_PIPELINE_REFERENCE : TG_PIPELINE_FAST;
        return 0;
    }
    if (!strcmp(name, "--radius-array")) {
        if (!value[0] || strlen(value) >= TG_POLY_NAME)
            return cli_usage_error(o, "--radius-array: expected the name of a point array (up to %d bytes), found '%s'", TG_POLY_NAME - 1, shown);
        o->radius_array = value;
        return 0;
    }
    if (!strcmp(name, "--contours")) {
        if (!value[0]) return cli_usage_error(o, "--contours: expected a SimVascular contour group file (.ctgr), found ''");
        o->contours = value;
        return 0;
    }
    if (!strcmp(name, "--radius")) {
        if (parse_double(value, 1e-9, TG_MAX_COORD, &o->radius) != 0)
            return cli_usage_error(o, "--radius: expected a radius above 0 and at most 1e7, found '%s'", shown);
        return 0;
    }
    if (!strcmp(name, "--threads")) {
        if (parse_long(value, 1, TG_MAX_THREADS, &n) != 0)
            return cli_usage_error(o, "--threads: expected a count from 1 to %d, found '%s'", TG_MAX_THREADS, shown);
        o->threads = (int)n;
        return 0;
    }
    return cli_usage_error(o, "unknown option '%s'", name);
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

static int takes_value(const char *name)
{
    return strcmp(name, "--layout") != 0 && strcmp(name, "--json") != 0 && strcmp(name, "--help") != 0 && strcmp(name, "-h") != 0;
}

int cli_parse(cli_options *o, const char *command, int argc, char **argv, int first, const char *allowed)
{
    defaults(o, command);
    char shown[CLI_SHOWN];
    int options_ended = 0;  /* after "--" every argument is a file name, "-x.txt" too */
    for (int i = first; i < argc; i++) {
        const char *a = argv[i];
        if (!options_ended && !strcmp(a, "--")) {
            options_ended = 1;
            continue;
        }
        if (options_ended || a[0] != '-' || a[1] == 0) {  /* "-" alone: standard input */
            if (o->file) return cli_usage_error(o, "expected one model file, found a second: '%s'", cli_shown(a, shown));
            o->file = a;
            continue;
        }
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { o->help = 1; continue; }
        if (!strcmp(a, "--max-memory")) {  /* every command's */
            if (i + 1 >= argc) return cli_usage_error(o, "%s: expected a value, found the end of the command", a);
            if (cli_apply_max_memory(o, argv[++i]) != 0) return -1;
            continue;
        }
        if (!allowed_option(allowed, a)) return cli_usage_error(o, "unknown option '%s'", cli_shown(a, shown));
        if (!strcmp(a, "--layout")) { o->layout = 1; continue; }
        if (!strcmp(a, "--json")) { o->json = 1; continue; }
        if (takes_value(a)) {
            if (i + 1 >= argc) return cli_usage_error(o, "%s: expected a value, found the end of the command", a);
            if (apply(o, a, argv[++i]) != 0) return -1;
        }
    }
    if (o->help) return 0;
    if (!o->file && !allowed_option(allowed, "FILE?")) return cli_usage_error(o, "expected a model file, found none");
    if (o->view_given && o->at_given) return cli_usage_error(o, "--view and --at: expected one of them, found both");
    if ((o->eye_given || o->aim_given) && (o->view_given || o->at_given))
        return cli_usage_error(o, "--eye/--aim: expected them without --view or --at, found both");
    if (o->eye_given != o->aim_given) return cli_usage_error(o, "--eye and --aim: expected both, found one");
    if (o->up_given && !o->eye_given) return cli_usage_error(o, "--up: expected it with --eye and --aim, found no --eye");
    if (o->background_given && (o->stage == TG_STAGE_WIREFRAME || o->stage == TG_STAGE_DEPTH || o->stage == TG_STAGE_OVERDRAW))
        return cli_usage_error(o, "--background and --stage %s: expected one of them (the %s stage has a fixed background), found both",
                               STAGE_NAMES[o->stage], STAGE_NAMES[o->stage]);
    if (check_camera(o) != 0) return -1;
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
            "no extent in y (the default preset shows it)\n",
            o->command, SIDE_NAMES[v->kind - TG_VIEW_FRONT]);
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
