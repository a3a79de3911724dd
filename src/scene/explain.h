/* What the parts of 3dgen explain share (explain.c gathers each pixel's
 * story, explain_text.c and explain_json.c print it, explain_numbers.c
 * prints its numbers in either format). Internal to src/scene/. */
#ifndef TG_SCENE_EXPLAIN_H
#define TG_SCENE_EXPLAIN_H

#include <stdint.h>
#include <stdio.h>

#include "../render/pipeline.h"
#include "3dgen/scene.h"
#include "3dgen/tree.h"

typedef struct vertex_story {
    size_t index;
    tg_vec3 object, normal, eye, eye_normal;
    tg_clip_vertex clip;
    tg_window_vertex window;
    double ndc[3];
    const char *undefined;   /* why ndc, window and snapped are undefined (w = 0), or NULL */
    int64_t snapped[2];
    tg_light_terms front, back;
    int lit;
} vertex_story;

/* What the report of one pixel says, gathered from its probe. */
typedef struct pixel_story {
    const tg_probe *probe;
    const uint8_t *written;             /* the RGBA in the framebuffer */
    int winner;                         /* the record that wrote it, or -1 */
    const tg_fragment_record *r;        /* that record, or NULL (the background) */
    vertex_story v[3];
    size_t path, segment, side;
    size_t rows[2];                     /* the rows its segment's rings came from, 1-based in the path */
    int mark;
    int cap;                            /* a cap's triangle: 1 on its path's first row, 2 its last (tg_chunk.cap) */
    size_t junction;                    /* a junction piece's triangle: 1 + its tree node (tg_chunk.junction), else 0 */
    char junction_name[TG_NODE_NAME];   /* that node's name ("J1"; "root") */
    /* Drawn at the level of detail (tg_fragment_record.coarse): the tube
     * triangle at its first segment and side stands for it, and it spans
     * segments [segment, segment + segment_span) and sides [side, side +
     * side_span] (mod sides) of its path's wall. */
    int coarse;
    size_t segment_span, side_span;
    size_t triangle;                    /* the tube's triangle (the record's, or the one standing for it) */
    unsigned planes;                    /* the clip planes the triangle crosses, one bit each */
} pixel_story;

/* The name of clip plane k (bit k of pixel_story.planes). */
static inline const char *tg_clip_plane_name(int k)
{
    static const char *const names[TG_CLIP_PLANES] = {"near", "far", "left", "right", "bottom", "top"};
    return names[k];
}

static inline void vec3_values(tg_vec3 a, double out[3]) { out[0] = a.x, out[1] = a.y, out[2] = a.z; }

static inline void clip_values(const tg_clip_vertex *c, double out[4])
{
    for (int i = 0; i < 4; i++) out[i] = c->v[i];
}

/* explain_numbers.c. How the text prints a group of numbers: "(a, b, c)"
 * and the like. */
typedef struct number_style {
    const char *open, *separator, *close;
    int fixed;          /* %.*f, else %.*g */
    int precision;
} number_style;

/* The n values in the style, or "undefined (REASON)"; 1 if they were. */
int tg_text_numbers(FILE *f, const number_style *style, const double *v, int n, const char *cause);
int tg_text_number(FILE *f, double v, int fixed, int precision);
/* The same in JSON: "name":[...] or "name":null,"name_undefined":"REASON". */
void tg_json_string(FILE *f, const char *s);
void tg_json_numbers(FILE *f, const char *name, const double *v, int n, int digits, const char *cause);
void tg_json_number(FILE *f, const char *name, double v, int digits);
void tg_json_integers(FILE *f, const char *name, const int64_t *v, int n, const char *cause);
void tg_json_color(FILE *f, const char *name, tg_color c);

/* explain_text.c and explain_json.c: the report of one pixel. */
void tg_explain_text(FILE *out, const tg_context *ctx, const tg_scene *s, const pixel_story *p);
void tg_explain_json(FILE *out, const tg_context *ctx, const tg_scene *s, const pixel_story *p);

#endif
