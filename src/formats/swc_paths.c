/* An SWC file's trees as points and line cells: for each root (in the
 * file's order) its branches, depth first, then a ball for each one-point
 * or three-point soma (so that the first path, where the internal view
 * starts, is the first neurite). A branch runs from a root or a branch point
 * (a sample with two or more children) through samples with one child to
 * the next branch point or a tip; every row of it is a point of its own,
 * so that the first, the branch point, can have the branch's colour. A
 * segment takes its child sample's type (as simulators read SWC), and a
 * branch of another type than its branch point (a neurite leaving the
 * soma) starts at its own first radius, not the soma's. Rows, cells and
 * their memory are counted before anything is allocated. */
#include "swc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/maths.h"

void tg_swc_type_colour(long type, float rgb[3])
{
    static const float PALETTE[5][3] = {
        {0.95f, 0.80f, 0.20f},  /* any other type: yellow */
        {0.85f, 0.85f, 0.80f},  /* 1 soma: light grey */
        {0.25f, 0.50f, 1.00f},  /* 2 axon: blue */
        {0.95f, 0.30f, 0.25f},  /* 3 basal dendrite: red */
        {0.85f, 0.35f, 0.90f},  /* 4 apical dendrite: magenta */
    };
    const float *c = PALETTE[type >= 1 && type <= 4 ? type : 0];
    rgb[0] = c[0], rgb[1] = c[1], rgb[2] = c[2];
}

typedef struct plan { size_t balls, branches, rows, roots, alone; } plan;

static plan count_rows(const swc_file *f)
{
    plan p = {0};
    for (size_t i = 0; i < f->count; i++) {
        int role = f->role[i], root = f->up[i] == SWC_NONE;
        if (role == SWC_IN_BALL) continue;
        size_t k = swc_drawn_children(f, i);
        p.balls += role == SWC_BALL_ONE || role == SWC_BALL_THREE;
        p.rows += !root;
        if (root ? k >= 1 : k >= 2) p.branches += k;
        p.roots += root;
        p.alone += root && k == 0 && role == SWC_PLAIN;
    }
    p.rows += p.branches + p.balls * SWC_BALL_ROWS;
    return p;
}

typedef struct writer {
    tg_polylines *pl;
    double *radius, *type;  /* the values of the point arrays */
    size_t row, cell;
    size_t *stack, depth;   /* the children that start branches still to draw */
} writer;

static void put_row(writer *w, double x, double y, double z, double r, long type, int line)
{
    size_t i = w->row++;
    double *p = &w->pl->points[3 * i];
    p[0] = x, p[1] = y, p[2] = z;
    w->radius[i] = r;
    w->type[i] = (double)type;
    tg_swc_type_colour(type, &w->pl->point_rgb[3 * i]);
    w->pl->point_line[i] = line;
    w->pl->cell_points[i] = i;
}

static void close_cell(writer *w) { w->pl->cell_start[++w->cell] = w->row; }

/* A soma of radius r as a ball: rows along y from pole to pole, each
 * ring on the sphere, 5 degrees short of the poles (a radius must be
 * above 0). */
static void put_ball(writer *w, const swc_sample *s)
{
    for (int k = 0; k < SWC_BALL_ROWS; k++) {
        double a = 5 + 10 * k;  /* degrees from the -y pole */
        put_row(w, s->x, s->y - s->r * tg_cos_deg(a), s->z, s->r * tg_sin_deg(a), 1, s->line);
    }
    close_cell(w);
}

/* The drawn children of sample i onto the stack, the first on top. */
static void push_children(writer *w, const swc_file *f, size_t i)
{
    for (size_t k = f->first_child[i + 1]; k-- > f->first_child[i];)
        if (f->role[f->child[k]] != SWC_IN_BALL) w->stack[w->depth++] = f->child[k];
}

/* The branch from c's parent through c to a tip or the next branch
 * point, whose children it leaves on the stack. */
static void put_branch(writer *w, const swc_file *f, size_t c)
{
    const swc_sample *a = &f->s[f->up[c]], *b = &f->s[c];
    put_row(w, a->x, a->y, a->z, a->type == b->type ? a->r : b->r, b->type, a->line);
    for (;;) {
        const swc_sample *s = &f->s[c];
        put_row(w, s->x, s->y, s->z, s->r, s->type, s->line);
        if (swc_drawn_children(f, c) != 1) break;
        size_t k = f->first_child[c];
        while (f->role[f->child[k]] == SWC_IN_BALL) k++;
        c = f->child[k];
    }
    if (swc_drawn_children(f, c) >= 2) push_children(w, f, c);
    close_cell(w);
}

static int allocate(const swc_file *f, const plan *p, tg_polylines *pl, writer *w)
{
    size_t rows = p->rows, cells = p->balls + p->branches;
    pl->points = malloc(3 * rows * sizeof *pl->points);
    pl->point_rgb = malloc(3 * rows * sizeof *pl->point_rgb);
    pl->point_line = malloc(rows * sizeof *pl->point_line);
    pl->cell_start = malloc((cells + 1) * sizeof *pl->cell_start);
    pl->cell_points = malloc(rows * sizeof *pl->cell_points);
    w->stack = malloc(f->count * sizeof *w->stack);
    int ok = pl->points && pl->point_rgb && pl->point_line && pl->cell_start && pl->cell_points && w->stack;
    ok = ok && tg_polylines_add_array(pl, 0, "Radius", 6, 1, rows) && tg_polylines_add_array(pl, 0, "Type", 4, 1, rows);
    if (!ok) return format_fail(f->err, "%s: expected to find memory for %zu rows, found none", f->name, rows);
    w->pl = pl;
    w->radius = pl->point_arrays[0].values, w->type = pl->point_arrays[1].values;
    pl->point_count = rows, pl->cell_count = cells;
    pl->cell_start[0] = 0;
    pl->whole_paths = 1;
    return 0;
}

int swc_make_paths(swc_file *f, tg_polylines *pl)
{
    plan p = count_rows(f);
    if (p.rows == 0)
        return format_fail(f->err, "%s: expected a soma or a sample with a parent, found %zu sample%s of other types, each alone", f->name,
                           f->count, f->count == 1 ? "" : "s");
    if (p.rows > TG_FORMAT_MAX_POINTS)
        return format_fail(f->err, "%s: expected at most %u rows on the branches and somas, found %zu", f->name, TG_FORMAT_MAX_POINTS, p.rows);
    writer w = {0};
    int rc = allocate(f, &p, pl, &w);
    for (size_t i = 0; rc == 0 && i < f->count; i++) {
        if (f->up[i] != SWC_NONE) continue;
        push_children(&w, f, i);
        while (w.depth) put_branch(&w, f, w.stack[--w.depth]);
    }
    for (size_t i = 0; rc == 0 && i < f->count; i++)
        if (f->role[i] == SWC_BALL_ONE || f->role[i] == SWC_BALL_THREE) put_ball(&w, &f->s[i]);
    free(w.stack);
    if (rc == 0) {
        snprintf(pl->format, sizeof pl->format, "SWC (n type x y z radius parent)");
        swc_describe(f, p.branches, pl);
    }
    return rc;
}
