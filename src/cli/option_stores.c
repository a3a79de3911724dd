/* The stores of the options of option_table.c: each checks what the
 * table's reading cannot (a name's length, a list's order, options that
 * go together) and puts the value where the command reads it. */
#include <float.h>
#include <stddef.h>
#include <string.h>

#include "option_stores.h"

/* The stores: where each value goes once read (CLI_REFUSED: the table's
 * message follows). */
static tg_vec3 vec(const double v[3]) { return tg_v3((float)v[0], (float)v[1], (float)v[2]); }

int cli_store_at(cli_options *o, const cli_value *v)
{
    o->at = v->number;
    o->at_given = 1;
    return CLI_STORED;
}

int cli_store_preset(cli_options *o, const cli_value *v)
{
    o->preset = v->word ? TG_PRESET_SEED : TG_PRESET_DEFAULT;
    return CLI_STORED;
}

/* "top-left|none": the top-left rule is on. */
int cli_store_fill_rule(cli_options *o, const cli_value *v)
{
    o->fill_rule = v->word == 0;
    return CLI_STORED;
}

int cli_store_pipeline(cli_options *o, const cli_value *v)
{
    o->pipeline = v->word == 0 ? TG_PIPELINE_REFERENCE : TG_PIPELINE_FAST;
    return CLI_STORED;
}

int cli_store_view(cli_options *o, const cli_value *v)
{
    o->view_kind = (tg_view_kind)(TG_VIEW_FRONT + v->word);  /* front, back, left, right: the enum's order */
    o->view_given = 1;
    return CLI_STORED;
}

/* The words in help's order, then final (the default, not shown). */
int cli_store_stage(cli_options *o, const cli_value *v)
{
    static const tg_stage STAGES[] = {TG_STAGE_WIREFRAME, TG_STAGE_DEPTH,    TG_STAGE_NORMALS, TG_STAGE_FLAT,
                                      TG_STAGE_UNLIT,     TG_STAGE_OVERDRAW, TG_STAGE_FACING,  TG_STAGE_FINAL};
    o->stage = STAGES[v->word];
    return CLI_STORED;
}

int cli_store_size(cli_options *o, const cli_value *v)
{
    if (cli_read_size(v->text, &o->width, &o->height) != 0) return CLI_REFUSED;
    o->size_given = 1;
    return CLI_STORED;
}

int cli_store_turn(cli_options *o, const cli_value *v)
{
    double t[2];
    if (cli_read_list(v->text, 2, -360, 360, t) != 0 || t[1] < -89 || t[1] > 89) return CLI_REFUSED;
    o->turn[0] = t[0], o->turn[1] = t[1];
    return CLI_STORED;
}

int cli_store_rotate(cli_options *o, const cli_value *v)
{
    return cli_read_list(v->text, 3, -1e6, 1e6, o->rotate) != 0 ? CLI_REFUSED : CLI_STORED;
}

/* The camera's points have the limit of a file's coordinates (TG_MAX_COORD). */
static int read_point(const cli_value *v, tg_vec3 *point)
{
    double t[3];
    if (cli_read_list(v->text, 3, -TG_MAX_COORD, TG_MAX_COORD, t) != 0) return CLI_REFUSED;
    *point = vec(t);
    return CLI_STORED;
}

int cli_store_eye(cli_options *o, const cli_value *v)
{
    if (read_point(v, &o->eye) != CLI_STORED) return CLI_REFUSED;
    o->eye_given = 1, o->eye_text = v->text;
    return CLI_STORED;
}

int cli_store_aim(cli_options *o, const cli_value *v)
{
    if (read_point(v, &o->aim) != CLI_STORED) return CLI_REFUSED;
    o->aim_given = 1, o->aim_text = v->text;
    return CLI_STORED;
}

/* x, y or z: that axis is up for every view (and the up of --eye and
 * --aim); X,Y,Z: the up of --eye and --aim, which fly and view have not. */
int cli_store_up(cli_options *o, const cli_value *v)
{
    static const tg_up AXES[] = {TG_UP_X, TG_UP_Y, TG_UP_Z};
    int axis = cli_read_word(v->text, "x|y|z", NULL);
    if (axis >= 0) {
        o->up_axis = AXES[axis], o->up_is_axis = 1;
        o->up = tg_v3(axis == 0, axis == 1, axis == 2);
    } else {
        char buf[CLI_SHOWN];
        int takes_eye = !strcmp(o->command, "render") || !strcmp(o->command, "explain");
        if (!takes_eye) {
            cli_usage_error(o, "%s: expected x, y or z, found '%s'", v->name, cli_shown(v->text, buf));
            return CLI_REPORTED;
        }
        if (read_point(v, &o->up) != CLI_STORED) return CLI_REFUSED;
        o->up_is_axis = 0;
    }
    o->up_given = 1, o->up_text = v->text;
    return CLI_STORED;
}

int cli_store_background(cli_options *o, const cli_value *v)
{
    double t[3];
    if (cli_read_list(v->text, 3, 0, 1, t) != 0) return CLI_REFUSED;
    o->background = (tg_color){(float)t[0], (float)t[1], (float)t[2], 1};
    o->background_given = 1;
    return CLI_STORED;
}

/* Which frames exist depends on the file and --per-row: cmd_fly checks A
 * and B against them. */
int cli_store_frames(cli_options *o, const cli_value *v)
{
    const char *colon = strchr(v->text, ':');
    char first[32], buf[CLI_SHOWN];
    long a, b;
    if (!colon || (size_t)(colon - v->text) >= sizeof first) {
        cli_usage_error(o, "%s: expected A:B, found '%s'", v->name, cli_shown(v->text, buf));
        return CLI_REPORTED;
    }
    memcpy(first, v->text, (size_t)(colon - v->text));
    first[colon - v->text] = 0;
    if (cli_read_whole(first, -2000000000L, 2000000000L, &a) != 0 || cli_read_whole(colon + 1, -2000000000L, 2000000000L, &b) != 0 ||
        b < a)
        return CLI_REFUSED;
    o->frame_first = (int)a, o->frame_last = (int)b, o->frames_given = 1;
    return CLI_STORED;
}

/* The range is the file's: the route's opening checks it (route.c). */
int cli_store_path(cli_options *o, const cli_value *v)
{
    o->path = (int)v->number, o->path_given = 1;
    return CLI_STORED;
}

/* A:B, two different names with no colon in them; which names the file
 * has, the route's opening checks (route.c). */
int cli_store_route(cli_options *o, const cli_value *v)
{
    const char *colon = strchr(v->text, ':');
    if (!colon || colon == v->text || !colon[1] || strchr(colon + 1, ':')) return CLI_REFUSED;
    size_t n = (size_t)(colon - v->text);
    if (strlen(colon + 1) == n && !strncmp(v->text, colon + 1, n)) return CLI_REFUSED;
    o->route = v->text;
    return CLI_STORED;
}

int cli_store_pixel(cli_options *o, const cli_value *v)
{
    double t[2];
    if (cli_read_list(v->text, 2, 0, TG_MAX_SIZE - 1, t) != 0 || t[0] != (int)t[0] || t[1] != (int)t[1]) return CLI_REFUSED;
    if (o->pixel_count == CLI_MAX_PIXELS) {
        cli_usage_error(o, "%s: expected at most %d pixels in one run, found more", v->name, CLI_MAX_PIXELS);
        return CLI_REPORTED;
    }
    o->pixel[o->pixel_count].x = (int)t[0], o->pixel[o->pixel_count].row = (int)t[1];
    o->pixel_count++;
    return CLI_STORED;
}

int cli_store_max_memory(cli_options *o, const cli_value *v)
{
    if (cli_read_memory_size(v->text, &o->max_memory) != 0) return CLI_REFUSED;
    o->max_memory_given = 1;
    return CLI_STORED;
}

int cli_store_path_column(cli_options *o, const cli_value *v)
{
    if (v->text[0] && strlen(v->text) < TG_POLY_NAME) {
        o->path_column = v->text;
        return CLI_STORED;
    }
    char buf[CLI_SHOWN];
    cli_usage_error(o, "%s: expected the name of a column (up to %d bytes), found '%s'", v->name, TG_POLY_NAME - 1,
                    cli_shown(v->text, buf));
    return CLI_REPORTED;
}

int cli_store_contours(cli_options *o, const cli_value *v)
{
    if (v->text[0]) {
        o->contours = v->text;
        return CLI_STORED;
    }
    cli_usage_error(o, "%s: expected a SimVascular contour group file (.ctgr), found ''", v->name);
    return CLI_REPORTED;
}

int cli_store_radius_array(cli_options *o, const cli_value *v)
{
    if (v->text[0] && strlen(v->text) < TG_POLY_NAME) {
        o->radius_array = v->text;
        return CLI_STORED;
    }
    char buf[CLI_SHOWN];
    cli_usage_error(o, "%s: expected the name of a point array (up to %d bytes), found '%s'", v->name, TG_POLY_NAME - 1,
                    cli_shown(v->text, buf));
    return CLI_REPORTED;
}

int cli_store_color_by(cli_options *o, const cli_value *v)
{
    if (v->text[0] && strlen(v->text) < TG_POLY_NAME + 8) {
        o->color_by = v->text;
        return CLI_STORED;
    }
    char buf[CLI_SHOWN];
    cli_usage_error(o, "%s: expected radius, distance or the name of a point array (up to %d bytes), found '%s'", v->name, TG_POLY_NAME - 1,
                    cli_shown(v->text, buf));
    return CLI_REPORTED;
}

/* LO:HI, two numbers with LO below HI (any finite numbers: the scale
 * works in halves, 3dgen/colormap.h). */
int cli_store_range(cli_options *o, const cli_value *v)
{
    const char *colon = strchr(v->text, ':');
    char first[160];
    if (!colon || (size_t)(colon - v->text) >= sizeof first) return CLI_REFUSED;
    memcpy(first, v->text, (size_t)(colon - v->text));
    first[colon - v->text] = 0;
    double lo, hi;
    if (cli_read_decimal(first, -DBL_MAX, DBL_MAX, &lo) != 0 || cli_read_decimal(colon + 1, -DBL_MAX, DBL_MAX, &hi) != 0 || !(lo < hi))
        return CLI_REFUSED;
    o->range[0] = lo, o->range[1] = hi, o->range_given = 1;
    return CLI_STORED;
}
