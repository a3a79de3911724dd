/* The sample digestive-system models, generated (tg_digestive_model).
 *
 *   plane: data/digestive.txt     thesis 8-column format, YZ plane
 *   3d:    data/digestive-3d.txt  x y z radius r g b, coils out of the plane
 *
 * The viewer opens the plane model when given no file, so the binary alone
 * is enough to see something; src/tools/gen_digestive.c writes the files.
 *
 * Like the thesis's Model 1 (section 5.3.1): gullet and oesophagus, a stomach
 * in sections of different radii and orientations, a small intestine of many
 * tight bends (the most detailed part), and a large intestine framing it in
 * another colour. Sizes are plausible adult ones in centimetres (oesophagus
 * 2 cm across, stomach up to 9 cm, small intestine 2 cm, colon 5 to 6 cm);
 * lengths are shortened so the small intestine fits its frame in a plane.
 *
 * The path is a "turtle" walk in the YZ plane: straight runs and circular
 * arcs, the heading h giving the direction (0, cos h, sin h). The thesis's
 * ring angle is then h - 90 degrees (the ring plane holds X and is normal to
 * the direction), and at a row where the heading turns by d the ring takes
 * the bisecting angle and the mitre radius r / cos(d/2), as in Appendix B.
 *
 * Deterministic: the project's own sin and cos, fixed steps, five decimals.
 * tests/test_data.c checks that data/ holds exactly this output.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"

typedef struct { double y, z, h; } turtle;

typedef struct {
    double y, z, heading;   /* heading of the step that arrives here */
    double radius;
    double r, g, b;
    double s;               /* arc length from the start */
    int organ;
} sample;

enum { OESOPHAGUS, STOMACH, DUODENUM, SMALL, LARGE };

#define MAX_SAMPLES 4000

typedef struct {
    turtle t;
    sample out[MAX_SAMPLES];
    int n;
    double s;
    double colour[3];
    int organ;
} walk;

static void emit(walk *w, double radius)
{
    if (w->n >= MAX_SAMPLES) return;  /* cannot happen with the layout below */
    sample *p = &w->out[w->n++];
    p->y = w->t.y, p->z = w->t.z, p->heading = w->t.h, p->radius = radius;
    p->r = w->colour[0], p->g = w->colour[1], p->b = w->colour[2];
    p->s = w->s;
    p->organ = w->organ;
}

/* A straight run of `length` in `steps` rows, the radius going from r0 to r1. */
static void line(walk *w, double length, int steps, double r0, double r1)
{
    double c = tg_cos_deg(w->t.h), sn = tg_sin_deg(w->t.h);
    double y0 = w->t.y, z0 = w->t.z;
    for (int i = 1; i <= steps; i++) {
        double f = (double)i / steps;
        w->t.y = y0 + length * f * c;
        w->t.z = z0 + length * f * sn;
        w->s += length / steps;
        emit(w, r0 + (r1 - r0) * f);
    }
}

/* A circular arc of centreline radius `bend` turning by `degrees` (positive:
 * the heading grows), as `steps` chords. */
static void arc(walk *w, double bend, double degrees, int steps, double r0, double r1)
{
    double step = degrees / steps;
    double chord = 2 * bend * tg_sin_deg((step < 0 ? -step : step) / 2);
    for (int i = 1; i <= steps; i++) {
        double h = w->t.h + step / 2;  /* the chord's direction */
        w->t.y += chord * tg_cos_deg(h);
        w->t.z += chord * tg_sin_deg(h);
        w->t.h += step;
        w->s += chord;
        emit(w, r0 + (r1 - r0) * i / steps);
        w->out[w->n - 1].heading = h;
    }
}

static void colour(walk *w, int organ, double r, double g, double b)
{
    w->organ = organ;
    w->colour[0] = r, w->colour[1] = g, w->colour[2] = b;
}

/* Haustra: the colon's pouches, as runs whose radius swells and narrows,
 * `length` split into whole pouches of about 5 cm. */
static void haustra(walk *w, double length, double r_narrow, double r_wide)
{
    int pouches = (int)(length / 5.0 + 0.5);
    for (int i = 0; i < pouches; i++) {
        line(w, length / pouches / 2, 10, r_narrow, r_wide);
        line(w, length / pouches / 2, 10, r_wide, r_narrow);
    }
}

/* Layout (centimetres, y up, z to the patient's left): the oesophagus comes
 * down at z = 0 into the stomach; the transverse colon runs under the
 * stomach; the small intestine fills the frame of the colon as eight lanes
 * of tight bends; the duodenum, which in the body passes behind the colon,
 * goes round it on the right here so that the plane path never crosses
 * itself. Lengths below are derived from that layout with clearances of
 * 0.8 cm between neighbouring walls. */
enum { LANES = 8 };
static const double LANE_SPACING = 2.6, LANE_TURN = 1.3, LANE_RUN = 22.0, LANE_SHORTEN = 4.0;
static const double R_SMALL = 1.0, R_COLON = 2.9, GAP = 0.8;

static void build(walk *w)
{
    memset(w, 0, sizeof *w);
    w->t = (turtle){70.0, 0.0, 180.0};  /* the throat, heading down */
    colour(w, OESOPHAGUS, 0.820, 0.480, 0.480);
    emit(w, 0.9);
    line(w, 6, 12, 0.9, 1.0);                 /* gullet */
    arc(w, 30, 8, 8, 1.0, 1.0);              /* oesophagus, a gentle S */
    arc(w, 30, -16, 16, 1.0, 1.0);
    arc(w, 30, 8, 8, 1.0, 1.1);
    line(w, 2, 4, 1.1, 1.3);

    colour(w, STOMACH, 0.900, 0.520, 0.560);
    arc(w, 6, -70, 20, 1.3, 3.5);            /* cardia and fundus, to the left */
    arc(w, 10, 50, 18, 3.5, 4.5);            /* body, widening */
    line(w, 4, 8, 4.5, 4.5);
    arc(w, 7, 110, 30, 4.5, 3.0);            /* greater curvature, turning right */
    arc(w, 6, 40, 12, 3.0, 2.0);             /* antrum */
    line(w, 3, 8, 2.0, 1.3);                 /* pylorus */
    double stomach_bottom = w->t.y;
    for (int i = 0; i < w->n; i++)
        if (w->out[i].organ == STOMACH && w->out[i].y < stomach_bottom) stomach_bottom = w->out[i].y;

    /* The frame, from the stomach down. */
    double y_transverse = stomach_bottom - 4.5 - GAP - R_COLON;
    double y_top_lane = y_transverse - R_COLON - GAP - R_SMALL;
    double y_lane0 = y_top_lane - (LANES - 1) * LANE_SPACING;
    double y_ileum_turn = y_lane0 - 1.0;
    double y_duodenum_low = y_ileum_turn - 6.5;

    colour(w, DUODENUM, 0.880, 0.600, 0.500);
    arc(w, 3, -40, 14, 1.3, 1.2);            /* duodenal bulb, to the right */
    line(w, 3, 8, 1.2, 1.2);
    arc(w, 4, -90, 24, 1.2, 1.2);            /* down, outside the colon */
    double z_duodenum = w->t.z;
    line(w, w->t.y - (y_duodenum_low + 3.5), 70, 1.2, 1.2);
    arc(w, 3.5, -90, 24, 1.2, 1.2);          /* under the caecum */
    double z_lanes_left = z_duodenum + 1.2 + GAP + 2 * R_COLON + 1.6 + 3.0 + R_SMALL + 0.5;
    double z_jejunum = z_lanes_left + LANE_SHORTEN - LANE_TURN;
    line(w, z_jejunum - 3.5 - w->t.z, 24, 1.2, 1.2);
    arc(w, 3.5, -90, 24, 1.2, 1.1);          /* and up into the frame */
    line(w, (y_lane0 - LANE_TURN) - w->t.y, 12, 1.1, R_SMALL);

    colour(w, SMALL, 0.930, 0.640, 0.580);
    arc(w, LANE_TURN, 90, 24, R_SMALL, R_SMALL);
    /* Jejunum and ileum: lanes of tight bends, the most detailed part. */
    for (int lane = 0; lane < LANES; lane++) {
        double run = lane == LANES - 1 ? LANE_RUN + LANE_SHORTEN : LANE_RUN;
        line(w, run, (int)(run / 0.125), R_SMALL, R_SMALL);
        if (lane < LANES - 1) arc(w, LANE_TURN, lane % 2 == 0 ? -180 : 180, 40, R_SMALL, R_SMALL);
    }
    arc(w, 1.5, -90, 30, R_SMALL, R_SMALL);  /* the ileum comes down the right */
    line(w, w->t.y - (y_ileum_turn + 1.5), 100, R_SMALL, R_SMALL);
    arc(w, 1.5, 90, 30, R_SMALL, 1.2);       /* into the caecum */
    line(w, 1.5, 8, 1.2, 2.0);

    colour(w, LARGE, 0.600, 0.420, 0.300);
    double z_descending = z_lanes_left + LANE_RUN + LANE_SHORTEN + LANE_TURN + R_SMALL + GAP + R_COLON;
    arc(w, 2.5, 90, 24, 2.4, 2.6);           /* caecum, turning up */
    haustra(w, (y_transverse - 3.5) - w->t.y, 2.5, R_COLON);   /* ascending colon */
    arc(w, 3.5, 90, 30, 2.6, 2.7);           /* hepatic flexure */
    haustra(w, (z_descending - 3.5) - w->t.z, 2.4, R_COLON);   /* transverse colon */
    arc(w, 3.5, 90, 30, 2.7, 2.6);           /* splenic flexure */
    haustra(w, w->t.y - (y_lane0 - R_SMALL - GAP - 2.6 + 4.0), 2.3, 2.8);  /* descending colon */
    arc(w, 4, 90, 24, 2.6, 2.4);             /* sigmoid colon */
    line(w, 8, 24, 2.4, 2.3);
    arc(w, 4, -90, 24, 2.3, 2.3);
    line(w, 6, 24, 2.3, 2.8);                /* rectum */
    line(w, 4, 16, 2.8, 1.5);                /* anal canal */
}

typedef struct { char *text; size_t size, capacity; int failed; } text_buffer;

static void append(text_buffer *b, const char *fmt, ...)
{
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = b->capacity - b->size;
        int n = vsnprintf(b->text ? b->text + b->size : NULL, b->text ? room : 0, fmt, ap);
        va_end(ap);
        if (n < 0) { b->failed = 1; return; }
        if (b->text && (size_t)n < room) { b->size += (size_t)n; return; }
        size_t cap = b->capacity ? b->capacity * 2 : 1 << 18;
        while (cap - b->size <= (size_t)n) cap *= 2;
        char *bigger = realloc(b->text, cap);
        if (!bigger) { b->failed = 1; return; }
        b->text = bigger;
        b->capacity = cap;
    }
}

/* Heading change at row i: the next step's heading minus the arriving one. */
static double turn_at(const walk *w, int i)
{
    if (i == 0 || i + 1 >= w->n) return 0.0;
    return w->out[i + 1].heading - w->out[i].heading;
}

static double direction_at(const walk *w, int i)
{
    if (i == 0) return w->out[1].heading;
    if (i + 1 >= w->n) return w->out[i].heading;
    return (w->out[i].heading + w->out[i + 1].heading) / 2;
}

static void write_plane(const walk *w, text_buffer *out)
{
    append(out, "# Human digestive system (like the thesis's Model 1), YZ plane, centimetres.\n");
    append(out, "# Made by src/model/digestive.c ('make data'); do not edit by hand.\n");
    append(out, "X\tY\tZ\tAngle\tRadius\tRed\tGreen\tBlue\n");
    for (int i = 0; i < w->n; i++) {
        const sample *p = &w->out[i];
        double mitre = p->radius / tg_cos_deg(turn_at(w, i) / 2);
        append(out, "%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\n", 0.0, p->y, p->z, direction_at(w, i) - 90.0, mitre,
               p->r, p->g, p->b);
    }
}

/* The same anatomy in 3D: the small intestine coils in and out of the
 * plane, the transverse colon sags forward, the stomach leans back. */
static double depth_at(const sample *p, double small_start, double colon_start, double colon_end)
{
    switch (p->organ) {
    case STOMACH: return -2.0 * tg_sin_deg((p->y - 40.0) * 6.0);
    case SMALL: return 2.2 * tg_sin_deg((p->s - small_start) * 45.0) * tg_sin_deg((p->s - small_start) * 1.5);
    case LARGE: return 5.0 * tg_sin_deg(180.0 * (p->s - colon_start) / (colon_end - colon_start));
    default: return 0.0;
    }
}

static void write_3d(const walk *w, text_buffer *out)
{
    double small_start = 0, colon_start = 0, colon_end = w->out[w->n - 1].s;
    for (int i = w->n - 1; i >= 0; i--) {
        if (w->out[i].organ == SMALL) small_start = w->out[i].s;
        if (w->out[i].organ == LARGE) colon_start = w->out[i].s;
    }
    append(out, "# Human digestive system as a fully 3D path (auto geometry), centimetres.\n");
    append(out, "# Made by src/model/digestive.c ('make data'); do not edit by hand.\n");
    append(out, "X\tY\tZ\tRadius\tRed\tGreen\tBlue\n");
    for (int i = 0; i < w->n; i++) {
        const sample *p = &w->out[i];
        append(out, "%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\n", depth_at(p, small_start, colon_start, colon_end), p->y,
               p->z, p->radius, p->r, p->g, p->b);
    }
}

char *tg_digestive_model(int three_d, size_t *size)
{
    walk *w = malloc(sizeof *w);
    if (!w) return NULL;
    build(w);
    text_buffer out = {NULL, 0, 0, 0};
    if (three_d) write_3d(w, &out);
    else write_plane(w, &out);
    free(w);
    if (out.failed) {
        free(out.text);
        return NULL;
    }
    *size = out.size;
    return out.text;
}
