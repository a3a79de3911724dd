/* Which column of a row holds what (parse.h): the thesis's column counts
 * (Tables 4.1 and 5.1), or a header line naming them. */
#include "parse.h"

#include <ctype.h>
#include <string.h>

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

/* Header names, compared without case, '_' or '-'. VMTK's centrelines
 * name their radius MaximumInscribedSphereRadius. */
static int field_for_name(const token *t)
{
    static const struct { const char *name; int field; } names[] = {
        {"x", F_X}, {"y", F_Y}, {"z", F_Z}, {"angle", F_ANGLE}, {"theta", F_ANGLE},
        {"radius", F_RADIUS}, {"maximuminscribedsphereradius", F_RADIUS},
        {"major", F_MAJOR}, {"majorradius", F_MAJOR}, {"minor", F_MINOR}, {"minorradius", F_MINOR},
        {"red", F_RED}, {"r", F_RED}, {"green", F_GREEN}, {"g", F_GREEN}, {"blue", F_BLUE}, {"b", F_BLUE},
    };
    char key[64];
    size_t n = 0;
    for (size_t i = 0; i < t->length && n + 1 < sizeof key; i++)
        if (t->text[i] != '_' && t->text[i] != '-') key[n++] = (char)tolower((unsigned char)t->text[i]);
    key[n] = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(key, names[i].name) == 0) return names[i].field;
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

static int layout_by_header(parser *p, const token *tok, int count)
{
    char q[40];
    tg_layout_clear(p);
    for (int i = 0; i < count; i++) {
        int f = field_for_name(&tok[i]);
        if (f < 0) continue;
        if (p->field_column[f] >= 0)
            return tg_parse_fail(p, tok[i].column, "expected each column name once, found %s again", tg_token_quoted(&tok[i], q, sizeof q));
        p->field_column[f] = i;
    }
    return check_header_fields(p);
}

int tg_layout_first_line(parser *p, const token *tok, int count)
{
    p->columns = count;
    p->columns_line = p->line;
    if (!tg_token_starts_number(&tok[0])) return layout_by_header(p, tok, count);
    if (tg_check_separators(p, tok, count) != 0) return -1;
    return layout_by_count(p, count, tok[0].column);
}
