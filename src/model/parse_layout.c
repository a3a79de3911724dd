/* Which column of a row holds what (parse.h): the thesis's column counts
 * (Tables 4.1 and 5.1), or a header line naming them. */
#include "parse.h"

#include <ctype.h>
#include <string.h>

#include "3dgen/text.h"

void tg_layout_clear(parser *p)
{
    for (int f = 0; f < F_COUNT; f++) p->field_column[f] = -1;
}

static int layout_by_count(parser *p, int count, int column)
{
    static const int four[] = {F_X, F_Y, F_Z, F_RADIUS};
    static const int seven[] = {F_X, F_Y, F_Z, F_RADIUS, F_RED, F_GREEN, F_BLUE};
    static const int eight[] = {F_X, F_Y, F_Z, F_ANGLE, F_RADIUS, F_RED, F_GREEN, F_BLUE};
    static const int nine[] = {F_X, F_Y, F_Z, F_ANGLE, F_MAJOR, F_MINOR, F_RED, F_GREEN, F_BLUE};
    const int *order = count == 4 ? four : count == 7 ? seven : count == 8 ? eight : count == 9 ? nine : NULL;
    if (!order)
        return tg_parse_fail(p, column,
                             "expected 4, 7, 8 or 9 columns (x y z radius [r g b], or the thesis's "
                             "x y z angle radius r g b, or x y z angle major minor r g b), found %d",
                             count);
    tg_layout_clear(p);
    for (int i = 0; i < count; i++) p->field_column[order[i]] = i;
    return 0;
}

/* Header names, quoted or not, compared without case, '_', '-' or ':'.
 * VMTK's centrelines name their radius MaximumInscribedSphereRadius, and
 * ParaView's CSV export calls the coordinates "Points:0", "Points:1" and
 * "Points:2" (an array's components are NAME:0, NAME:1, ...); *dump is set
 * for those names, which only such point-per-row exports write. */
static int field_for_name(const token *t, int *dump)
{
    static const struct { const char *name; int field, dump; } names[] = {
        {"x", F_X, 0}, {"y", F_Y, 0}, {"z", F_Z, 0}, {"points0", F_X, 1}, {"points1", F_Y, 1}, {"points2", F_Z, 1},
        {"angle", F_ANGLE, 0}, {"theta", F_ANGLE, 0}, {"radius", F_RADIUS, 0}, {"maximuminscribedsphereradius", F_RADIUS, 1},
        {"major", F_MAJOR, 0}, {"majorradius", F_MAJOR, 0}, {"minor", F_MINOR, 0}, {"minorradius", F_MINOR, 0},
        {"red", F_RED, 0}, {"r", F_RED, 0}, {"green", F_GREEN, 0}, {"g", F_GREEN, 0}, {"blue", F_BLUE, 0}, {"b", F_BLUE, 0},
    };
    token name = tg_token_name(t);
    char key[64];
    size_t n = 0;
    for (size_t i = 0; i < name.length && n + 1 < sizeof key; i++)
        if (!strchr("_-:", name.text[i])) key[n++] = (char)tolower((unsigned char)name.text[i]);
    key[n] = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(key, names[i].name) == 0) {
            *dump |= names[i].dump;
            return names[i].field;
        }
    return -1;  /* unknown columns are ignored */
}

/* The header names X, Y, Z and a radius (or both radii), and all colours
 * or none. */
static int check_header_fields(parser *p)
{
    static const char *label[F_COUNT] = {"X", "Y", "Z", "Angle", "Radius", "Major", "Minor", "Red", "Green", "Blue"};
    for (int f = F_X; f <= F_Z; f++)
        if (p->field_column[f] < 0) return tg_parse_fail(p, 1, "expected a header naming columns X, Y and Z, found no %s", label[f]);
    int radius = p->field_column[F_RADIUS] >= 0, major = p->field_column[F_MAJOR] >= 0, minor = p->field_column[F_MINOR] >= 0;
    if (!radius && !(major && minor))
        return tg_parse_fail(p, 1, "expected a Radius column (or Major and Minor), found neither");
    if (radius && (major || minor))
        return tg_parse_fail(p, 1, "expected either a Radius column or Major and Minor, found both");
    int colours = (p->field_column[F_RED] >= 0) + (p->field_column[F_GREEN] >= 0) + (p->field_column[F_BLUE] >= 0);
    if (colours != 0 && colours != 3)
        return tg_parse_fail(p, 1, "expected Red, Green and Blue columns together, found %d of them", colours);
    return 0;
}

/* The option's name, escaped for a message. */
static const char *path_column_shown(const parser *p, char *buf, size_t size)
{
    return tg_escape_text(p->opt->path_column, strlen(p->opt->path_column), 64, buf, size);
}

static int same_name(const token *t, const char *name)
{
    token n = tg_token_name(t);
    if (n.length != strlen(name)) return 0;
    for (size_t i = 0; i < n.length; i++)
        if (tolower((unsigned char)n.text[i]) != tolower((unsigned char)name[i])) return 0;
    return 1;
}

/* The column --path-column names (compared without case, quotes removed). */
static int find_path_column(parser *p, const token *tok, int count)
{
    char shown[200];
    for (int i = 0; i < count; i++)
        if (same_name(&tok[i], p->opt->path_column)) {
            p->path_column = i;
            return 0;
        }
    return tg_parse_fail(p, 1, "expected a column named '%s' for the path ids, found none", path_column_shown(p, shown, sizeof shown));
}

static int layout_by_header(parser *p, const token *tok, int count)
{
    char q[40];
    int dump = 0;
    tg_layout_clear(p);
    for (int i = 0; i < count; i++) {
        int f = field_for_name(&tok[i], &dump);
        if (f < 0) continue;
        if (p->field_column[f] >= 0)
            return tg_parse_fail(p, tok[i].column, "expected each column name once, found %s again", tg_token_quoted(&tok[i], q, sizeof q));
        p->field_column[f] = i;
    }
    if (check_header_fields(p) != 0) return -1;
    if (p->opt->path_column && find_path_column(p, tok, count) != 0) return -1;
    p->point_dump = dump;
    memcpy(p->header, tok, (size_t)count * sizeof *tok);
    p->header_count = count;
    return 0;
}

int tg_layout_first_line(parser *p, const token *tok, int count)
{
    char shown[200];
    p->columns = count;
    p->columns_line = p->line;
    if (!tg_token_starts_number(&tok[0])) return layout_by_header(p, tok, count);
    if (tg_check_separators(p, tok, count) != 0) return -1;
    if (layout_by_count(p, count, tok[0].column) != 0) return -1;
    if (p->opt->path_column)
        return tg_parse_fail(p, tok[0].column, "expected a header line naming the path column '%s', found a row",
                             path_column_shown(p, shown, sizeof shown));
    return 0;
}

/* Files joined one after the other each bring their header: the same
 * names in the same order (as written, quotes and all). */
int tg_is_header_again(const parser *p, const token *tok, int count)
{
    if (p->header_count == 0 || count != p->header_count) return 0;
    for (int i = 0; i < count; i++)
        if (tok[i].length != p->header[i].length || memcmp(tok[i].text, p->header[i].text, tok[i].length) != 0) return 0;
    return 1;
}
