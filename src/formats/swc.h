/* What the parts of the SWC reader share: swc_lines.c reads the lines into
 * samples, swc_tree.c links them into trees and finds the somas,
 * swc_paths.c makes the branches and balls into points and line cells,
 * swc_info.c says what was found; swc.c calls them in turn. */
#ifndef TG_SWC_H
#define TG_SWC_H

#include "common.h"

#define SWC_NONE ((size_t)-1)
#define SWC_MAX_ID 2147483647LL  /* ids and types as most SWC tools store them: 32-bit ints */
#define SWC_BALL_ROWS 18         /* the rows of a soma drawn as a ball, 10 degrees apart */

/* One line "n type x y z radius parent" of the file. */
typedef struct swc_sample {
    long long id, parent;       /* parent -1: a root */
    long type;
    double x, y, z, r;
    size_t id_pos, parent_pos;  /* where those columns start in the file, for messages */
    int line;
} swc_sample;

/* How a sample is drawn. */
enum {
    SWC_PLAIN,       /* a row of the branches it is on */
    SWC_BALL_ONE,    /* a one-point soma: a ball, and the branches from it */
    SWC_BALL_THREE,  /* the centre of NeuroMorpho's three-point soma: the same */
    SWC_IN_BALL      /* the two outer samples of a three-point soma: in its ball, no rows */
};

typedef struct swc_file {
    const unsigned char *d;
    size_t n;
    const char *name;
    tg_error *err;
    swc_sample *s;          /* the samples in the file's order */
    size_t count;
    size_t *up;             /* each sample's parent's index; SWC_NONE for a root */
    size_t *first_child;    /* count + 1: sample i's children are child[first_child[i] .. first_child[i + 1]), in file order */
    size_t *child;
    unsigned char *role;    /* SWC_PLAIN ... SWC_IN_BALL */
} swc_file;

/* ---- swc_lines.c ---- */

/* "FILE:LINE:COLUMN: " (of byte pos) and the message into f->err; -1. */
int swc_fail(const swc_file *f, size_t pos, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Every line checked and the samples counted (out NULL), or stored in out. */
int swc_read_samples(swc_file *f, swc_sample *out, size_t *count);

/* ---- swc_tree.c, swc_paths.c, swc_info.c ---- */

/* Parents found by id, refusing duplicate ids, missing parents and
 * cycles; then the children of each sample (swc_tree.c). */
int swc_link(swc_file *f);
/* The roles: one-point and three-point somas (swc_tree.c). */
void swc_find_somas(swc_file *f);
/* The children of sample i that make rows (all but a three-point soma's outer two). */
size_t swc_drawn_children(const swc_file *f, size_t i);
/* Each root's branches, then the balls, into pl (swc_paths.c). */
int swc_make_paths(swc_file *f, tg_polylines *pl);
/* What 3dgen info says of the file, into pl->details (swc_info.c). */
void swc_describe(const swc_file *f, size_t branches, tg_polylines *pl);

#endif
