/* Rows into paths (parse.h): each row's values checked, and where a path
 * ends: a blank line, a repeated header, a new value in the path column
 * (--path-column), or in a point-per-row export (VMTK's .dat, ParaView's
 * CSV), a jump of more than JUMP_RADII radii. Such exports also repeat a
 * centre on consecutive rows: dropped there, and refused elsewhere. */
#include "parse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"
#include "precision.h"

/* The default colour when a file has none: Model 2's tissue pink (Appendix B). */
static const float DEFAULT_RGB[3] = {0.977f, 0.507f, 0.608f};

int tg_grow(void **array, size_t *capacity, size_t needed, size_t item)
{
    if (needed <= *capacity) return 0;
    size_t cap = *capacity ? *capacity : 64;
    while (cap < needed) cap *= 2;
    if (cap > (size_t)-1 / item) return -1;
    void *bigger = realloc(*array, cap * item);
    if (!bigger) return -1;
    *array = bigger;
    *capacity = cap;
    return 0;
}

/* "(a blank line ends a path)" and its kin: what ended a path of one row,
 * or else what started it. */
static int one_row_path(parser *p, path_began why)
{
    char shown[200];
    switch (why) {
    case BEGAN_JUMP:
        return tg_parse_fail(p, 1, "expected at least 2 rows in a path (a jump of more than %d radii starts a new one), found 1", JUMP_RADII);
    case BEGAN_PATH_ID:
        tg_escape_text(p->opt->path_column, strlen(p->opt->path_column), 64, shown, sizeof shown);
        return tg_parse_fail(p, 1, "expected at least 2 rows in a path (a new value in column '%s' starts a new one), found 1", shown);
    case BEGAN_HEADER:
        return tg_parse_fail(p, 1, "expected at least 2 rows in a path (a repeated header starts a new one), found 1");
    default:
        return tg_parse_fail(p, 1, "expected at least 2 rows in a path (a blank line ends a path), found 1");
    }
}

/* Ends the path being read (if it has rows); `next` is what starts the
 * next one. */
int tg_close_path(parser *p, path_began next)
{
    tg_centreline *c = p->out;
    size_t count = c->row_count - p->path_start;
    path_began began = p->began;
    p->began = next;
    if (count == 0) return 0;
    if (count < 2) {
        p->line = c->rows[p->path_start].line;
        return one_row_path(p, next != BEGAN_BLANK ? next : began);
    }
    if (tg_grow((void **)&c->paths, &p->path_capacity, c->path_count + 1, sizeof *c->paths) != 0)
        return tg_parse_fail(p, 1, "expected to find memory for another path, found none");
    c->paths[c->path_count].first = p->path_start;
    c->paths[c->path_count].count = count;
    c->path_count++;
    p->path_start = c->row_count;
    return 0;
}

static int field_value(parser *p, const token *tok, int f, double *v)
{
    int i = p->field_column[f];
    if (i < 0) return 0;
    if (tg_number_token(p, &tok[i], v) != 0) return -1;
    const token *t = &tok[i];
    char q[40];
    switch (f) {
    case F_RED: case F_GREEN: case F_BLUE:
        if (*v < 0.0 || *v > 1.0) return tg_parse_fail(p, t->column, "expected a colour component from 0 to 1, found %s", tg_token_quoted(t, q, sizeof q));
        break;
    case F_RADIUS: case F_MAJOR: case F_MINOR:
        if (!(*v > 0.0)) return tg_parse_fail(p, t->column, "expected a radius greater than 0, found %s", tg_token_quoted(t, q, sizeof q));
        if (*v > TG_MAX_COORD) return tg_parse_fail(p, t->column, "expected a radius of at most 1e7, found %s", tg_token_quoted(t, q, sizeof q));
        break;
    case F_ANGLE:
        if (*v < -1e6 || *v > 1e6)
            return tg_parse_fail(p, t->column, "expected an angle from -1e6 to 1e6 degrees, found %s", tg_token_quoted(t, q, sizeof q));
        break;
    default:
        if (*v < -TG_MAX_COORD || *v > TG_MAX_COORD)
            return tg_parse_fail(p, t->column, "expected a coordinate from -1e7 to 1e7, found %s", tg_token_quoted(t, q, sizeof q));
    }
    return 0;
}

/* Radii and centres that float, in which the mesh is made, cannot hold. */
static int check_precision(parser *p, const token *tok, const tg_row *r)
{
    static const int radius_fields[] = {F_RADIUS, F_MAJOR, F_MINOR};
    char least[200], q[40];
    for (int k = 0; k < 3; k++) {
        int i = p->field_column[radius_fields[k]];
        double radius = radius_fields[k] == F_MINOR ? r->minor : r->major;
        if (i < 0 || radius >= tg_least_radius(r->x, r->y, r->z)) continue;
        tg_least_radius_text(r->x, r->y, r->z, least, sizeof least);
        return tg_parse_fail(p, tok[i].column, "expected %s, found %s", least, tg_token_quoted(&tok[i], q, sizeof q));
    }
    if (p->out->row_count > p->path_start && tg_centres_merge_in_float(r - 1, r))
        return tg_parse_fail(p, tok[p->field_column[F_X]].column,
                             "expected a centre apart from the previous row's (line %d) in single precision, found one that rounds "
                             "to the same point", r[-1].line);
    return 0;
}

static double larger_radius(const tg_row *r) { return r->major > r->minor ? r->major : r->minor; }

/* 1 if b is more than JUMP_RADII times the larger radius of a and b away
 * from a, with that distance and radius. */
static int jumps(const tg_row *a, const tg_row *b, double *distance, double *radius)
{
    double dx = b->x - a->x, dy = b->y - a->y, dz = b->z - a->z, d2 = dx * dx + dy * dy + dz * dz;
    double r = larger_radius(a) > larger_radius(b) ? larger_radius(a) : larger_radius(b), limit = JUMP_RADII * r;
    if (!(d2 > limit * limit)) return 0;
    *distance = sqrt(d2);
    *radius = r;
    return 1;
}

static int same_text(const token *a, const token *b)
{
    return a->length == b->length && memcmp(a->text, b->text, a->length) == 0;
}

/* Whether row r (not yet counted) starts a new path: the path column's
 * text changes, or (in a point-per-row export without one) its centre
 * jumps away from the previous row's, which is said. */
static int path_boundary(parser *p, const token *tok, const tg_row *r)
{
    tg_centreline *c = p->out;
    int first = c->row_count == p->path_start;
    if (p->path_column >= 0) {
        int changed = !first && !same_text(&tok[p->path_column], &p->path_id);
        p->path_id = tok[p->path_column];
        return changed ? tg_close_path(p, BEGAN_PATH_ID) : 0;
    }
    double distance, radius;
    if (!p->point_dump || first || !jumps(r - 1, r, &distance, &radius)) return 0;
    int previous = r[-1].line, line = p->line;
    if (tg_close_path(p, BEGAN_JUMP) != 0) return -1;
    tg_parse_warning(p, line, tok[p->field_column[F_X]].column,
                     "a new path starts at line %d: its centre is %g from the previous row's (line %d), more than %d times "
                     "the larger radius (%g)", line, distance, previous, JUMP_RADII, radius);
    return 0;
}

/* A centre the same as the previous row's: dropped (and counted) in a
 * point-per-row export, refused elsewhere. 1 when dropped. */
static int repeated_centre(parser *p, const token *tok, const tg_row *r)
{
    if (p->out->row_count == p->path_start) return 0;
    const tg_row *prev = r - 1;
    if (prev->x != r->x || prev->y != r->y || prev->z != r->z) return 0;
    int column = tok[p->field_column[F_X]].column;
    if (!p->point_dump)
        return tg_parse_fail(p, column, "expected a centre different from the previous row's (line %d), found the same point", prev->line);
    if (p->repeats++ == 0) p->repeat_line = p->line, p->repeat_column = column;
    return 1;
}

static void store_row(const parser *p, const double *v, tg_row *r)
{
    r->x = v[F_X], r->y = v[F_Y], r->z = v[F_Z];
    r->angle = v[F_ANGLE];
    if (p->field_column[F_RADIUS] >= 0) r->major = r->minor = v[F_RADIUS];
    else r->major = v[F_MAJOR], r->minor = v[F_MINOR];
    int has_color = p->field_column[F_RED] >= 0;
    r->r = has_color ? (float)v[F_RED] : DEFAULT_RGB[0];
    r->g = has_color ? (float)v[F_GREEN] : DEFAULT_RGB[1];
    r->b = has_color ? (float)v[F_BLUE] : DEFAULT_RGB[2];
    r->line = p->line;
}

int tg_add_row(parser *p, const token *tok, int count, size_t line_length)
{
    tg_centreline *c = p->out;
    if (count != p->columns) {
        if (tg_check_separators(p, tok, count) != 0) return -1;
        int column = count > p->columns ? tok[p->columns].column : (int)line_length + 1;
        return tg_parse_fail(p, column, "expected %d columns as on line %d, found %d", p->columns, p->columns_line, count);
    }
    double v[F_COUNT] = {0};
    for (int f = 0; f < F_COUNT; f++)
        if (field_value(p, tok, f, &v[f]) != 0) return -1;
    if (c->row_count >= TG_MAX_ROWS) return tg_parse_fail(p, 1, "expected at most %u rows, found more", TG_MAX_ROWS);
    if (tg_grow((void **)&c->rows, &p->row_capacity, c->row_count + 1, sizeof *c->rows) != 0)
        return tg_parse_fail(p, 1, "expected to find memory for another row, found none");
    tg_row *r = &c->rows[c->row_count];
    store_row(p, v, r);
    if (path_boundary(p, tok, r) != 0) return -1;
    int repeated = repeated_centre(p, tok, r);
    if (repeated != 0) return repeated < 0 ? -1 : 0;
    if (check_precision(p, tok, r) != 0) return -1;
    c->row_count++;
    return 0;
}
