/* 3dgen explain's text report of a pixel: where it sits, the triangle's
 * vertices in each coordinate system with their lighting, clipping, the
 * rasterised triangle, edge functions, weights, the depth test and the
 * colour written.
 */
#include <stdio.h>

#include "explain.h"

/* object, eye, clip, ndc */
static const number_style POINT = {.open = "(", .separator = ", ", .close = ")", .fixed = 0, .precision = 6};
/* normals */
static const number_style UNIT = {.open = "(", .separator = ", ", .close = ")", .fixed = 1, .precision = 4};
/* colours */
static const number_style RGB = {.open = "(", .separator = " ", .close = ")", .fixed = 1, .precision = 4};
static const number_style RGBA6 = {.open = "(", .separator = " ", .close = ")", .fixed = 1, .precision = 6};

static void text_color(FILE *f, const char *label, tg_color c)
{
    const double rgb[3] = {c.r, c.g, c.b};
    fputs(label, f);
    tg_text_numbers(f, &RGB, rgb, 3, NULL);
}

static void text_lighting(FILE *f, const vertex_story *v)
{
    for (int side = 0; side < 2; side++) {
        const tg_light_terms *t = side ? &v->back : &v->front;
        fprintf(f, "    lighting (%s face): ", side ? "back" : "front");
        text_color(f, "emission + ambient ", t->base);
        for (int l = 0; l < t->lights; l++) {
            fprintf(f, "\n      light %d: attenuation ", t->light[l].index);
            tg_text_number(f, t->light[l].attenuation, 1, 4);
            fputs(" spot ", f);
            tg_text_number(f, t->light[l].spot, 1, 4);
            fputs(" N.L ", f);
            tg_text_number(f, t->light[l].n_dot_l, 1, 4);
            fputs(" N.H ", f);
            tg_text_number(f, t->light[l].n_dot_h, 1, 4);
            text_color(f, "  ambient ", t->light[l].ambient);
            text_color(f, " diffuse ", t->light[l].diffuse);
            text_color(f, " specular ", t->light[l].specular);
        }
        text_color(f, "\n      = ", t->result);
        fprintf(f, " clamped to [0,1]\n");
    }
}

static void text_vertex(FILE *f, int i, const vertex_story *v, const tg_context *ctx)
{
    double object[3], normal[3], eye[3], eye_normal[3], clip[4];
    vec3_values(v->object, object), vec3_values(v->normal, normal);
    vec3_values(v->eye, eye), vec3_values(v->eye_normal, eye_normal);
    clip_values(&v->clip, clip);
    fprintf(f, "  vertex %d (mesh vertex %zu)\n", i, v->index);
    fputs("    object   ", f);
    tg_text_numbers(f, &POINT, object, 3, NULL);
    fputs("   normal ", f);
    tg_text_numbers(f, &UNIT, normal, 3, NULL);
    fputs("\n    eye      ", f);
    tg_text_numbers(f, &POINT, eye, 3, NULL);
    fputs("   eye normal ", f);
    tg_text_numbers(f, &UNIT, eye_normal, 3, NULL);
    fputs("\n    clip     ", f);
    tg_text_numbers(f, &POINT, clip, 4, NULL);
    fputs("\n    ndc      ", f);
    tg_text_numbers(f, &POINT, v->ndc, 3, v->undefined);
    /* window x, y up, depth, then the image row the pipeline works in */
    const double window[4] = {v->window.x, (double)ctx->fb->height - v->window.y, v->window.z, v->window.y};
    const number_style XY = {.open = "(", .separator = ", ", .close = "", .fixed = 1, .precision = 4};
    const number_style DEPTH = {.open = ", depth ", .separator = "", .close = ")", .fixed = 1, .precision = 8};
    const number_style ROW = {.open = ", image row y ", .separator = "", .close = "", .fixed = 1, .precision = 4};
    fputs("\n    window   ", f);
    if (!tg_text_numbers(f, &XY, window, 2, v->undefined)) {
        tg_text_numbers(f, &DEPTH, window + 2, 1, NULL);
        tg_text_numbers(f, &ROW, window + 3, 1, NULL);
    }
    fputs("\n    snapped  ", f);
    if (v->undefined) fprintf(f, "undefined (%s)\n", v->undefined);
    else fprintf(f, "(%lld, %lld) in 1/%d pixel\n", (long long)v->snapped[0], (long long)v->snapped[1], TG_SUBPIXEL_ONE);
    if (v->lit) text_lighting(f, v);
}

static const char *edge_verdict(const tg_fragment_record *r, int i)
{
    if (r->edge[i] > 0) return "inside";
    if (r->edge[i] < 0) return "outside";
    return r->bias[i] == 0 ? "on the edge, taken: a top or left edge" : "on the edge, left to the neighbour: not top or left";
}

static const char *colour_rule(const tg_fragment_record *r)
{
    if (r->flat) return "flat, the provoking vertex's";
    if (r->linear)
        return "Gouraud interpolation linear in screen space (1/w varies too little over this triangle for perspective to move a level)";
    return "perspective-correct Gouraud interpolation (exact at the ends of 8-pixel runs, linear between)";
}

static void text_rasterised(FILE *out, const tg_fragment_record *r)
{
    fprintf(out, "rasterised triangle (snapped, counter-clockwise on the image), twice its area %lld:\n", (long long)r->area2);
    for (int i = 0; i < 3; i++) {
        const double px[2] = {(double)r->x[i] / TG_SUBPIXEL_ONE, (double)r->y[i] / TG_SUBPIXEL_ONE};
        fprintf(out, "  (%lld, %lld) = ", (long long)r->x[i], (long long)r->y[i]);
        tg_text_numbers(out, &UNIT, px, 2, NULL);
        fputs(" px, depth ", out);
        tg_text_number(out, r->vertex_z[i], 1, 8);
        fputs(", 1/w ", out);
        tg_text_number(out, r->vertex_inv_w[i], 0, 6);
        fprintf(out, "%s\n", r->front ? "" : " (back face)");
    }
}

static void text_fragment(FILE *out, const pixel_story *p, int x, int row)
{
    const tg_fragment_record *r = p->r;
    const tg_probe *probe = p->probe;
    fprintf(out, "edge functions at the pixel centre (%lld, %lld):\n", (long long)(x * TG_SUBPIXEL_ONE + TG_SUBPIXEL_ONE / 2),
            (long long)(row * TG_SUBPIXEL_ONE + TG_SUBPIXEL_ONE / 2));
    for (int i = 0; i < 3; i++)
        fprintf(out, "  E%d = %lld (bias %lld): %s\n", i, (long long)r->edge[i], (long long)r->bias[i], edge_verdict(r, i));
    const number_style WEIGHTS = {.open = "", .separator = " ", .close = "", .fixed = 1, .precision = 9};
    const number_style SUM = {.open = " (sum ", .separator = "", .close = ")", .fixed = 1, .precision = 12};
    const double sum = r->weight[0] + r->weight[1] + r->weight[2];
    fputs("barycentric weights E_i / area: ", out);
    if (!tg_text_numbers(out, &WEIGHTS, r->weight, 3, NULL)) tg_text_numbers(out, &SUM, &sum, 1, NULL);
    fputs("\ndepth: z = ", out);
    tg_text_number(out, r->z, 1, 9);
    fprintf(out, " -> %u of %u; the buffer held %u: %s (GL_LESS)\n", r->depth, TG_DEPTH_MAX, r->depth_before,
            r->passed ? "passed" : "failed");
    for (int i = 0; i < probe->count; i++)
        if (i != p->winner)
            fprintf(out, "  fragment %d of triangle %zu: depth %u, %s\n", i + 1, probe->record[i].primitive, probe->record[i].depth,
                    probe->record[i].passed ? "passed, later overwritten" : "lost the depth test");
    fprintf(out, "colour: %s of the %s-face vertex colours", colour_rule(r), r->front ? "front" : "back");
    for (int i = 0; i < 3; i++) {
        const double rgb[3] = {r->vertex_color[i][0], r->vertex_color[i][1], r->vertex_color[i][2]};
        fputc(' ', out);
        tg_text_numbers(out, &RGB, rgb, 3, NULL);
    }
    const double rgba[4] = {r->color[0], r->color[1], r->color[2], r->color[3]};
    fputs("\n  = ", out);
    tg_text_numbers(out, &RGBA6, rgba, 4, NULL);
    fputc('\n', out);
}

/* What a triangle drawn at the level of detail covers of the tube. */
static void text_coarse(FILE *out, const tg_scene *s, const pixel_story *p)
{
    size_t n = (size_t)s->tube->sides;
    fprintf(out, "drawn at the level of detail: triangle %zu of the frame's own mesh, corners copied from tube vertices %zu, %zu, %zu",
            p->r->drawn, p->v[0].index, p->v[1].index, p->v[2].index);
    if (!p->mark && !p->cap)
        fprintf(out, ", over segments %zu-%zu (rows %zu-%zu) and sides %zu-%zu of %zu; the triangle above is the tube's at its first "
                     "segment and side", p->segment + 1, p->segment + (p->segment_span ? p->segment_span : 1), p->rows[0], p->rows[1],
                p->side + 1, (p->side + p->side_span) % n + 1, n);
    fputs("\n", out);
}

void tg_explain_text(FILE *out, const tg_context *ctx, const tg_scene *s, const pixel_story *p)
{
    const tg_probe *probe = p->probe;
    const tg_fragment_record *r = p->r;
    int x = probe->x, row = probe->row, width = ctx->fb->width, height = ctx->fb->height;
    const double centre[2] = {x + 0.5, row + 0.5};
    const number_style CENTRE = {.open = "(", .separator = ", ", .close = ")", .fixed = 1, .precision = 1};
    fprintf(out, "pixel (%d, %d) from the top-left of a %dx%d image (window pixel (%d, %d), centre at ", x, row, width, height, x,
            height - 1 - row);
    tg_text_numbers(out, &CENTRE, centre, 2, NULL);
    fprintf(out, ")\n%d fragment%s reached it", probe->total, probe->total == 1 ? "" : "s");
    if (!r) {
        fprintf(out, "; none passed the depth test, so it keeps the background.\n");
    } else {
        fprintf(out, "; the last to pass the depth test, number %d, wrote it.\n\n", p->winner + 1);
        if (p->mark) fprintf(out, "triangle %zu of the mesh: a reference mark (thesis 5.3.3)\n", p->triangle);
        else if (p->junction)
            fprintf(out, "triangle %zu of the mesh: the piece of wall joining the paths at junction %s\n", p->triangle, p->junction_name);
        else if (p->cap == 1)
            fprintf(out, "triangle %zu of the mesh: the cap on path %zu's first row, side %zu of %d\n", p->triangle, p->path + 1,
                    p->side + 1, s->tube->sides);
        else if (p->cap)
            fprintf(out, "triangle %zu of the mesh: the cap on path %zu's last row (row %zu), side %zu of %d\n", p->triangle,
                    p->path + 1, s->line->paths[p->path].count, p->side + 1, s->tube->sides);
        else fprintf(out, "triangle %zu of the mesh: path %zu, segment %zu (rows %zu-%zu), side %zu of %d\n", p->triangle,
                     p->path + 1, p->segment + 1, p->rows[0], p->rows[1], p->side + 1, s->tube->sides);
        if (p->coarse) text_coarse(out, s, p);
        for (int i = 0; i < 3; i++) text_vertex(out, i, &p->v[i], ctx);
        fprintf(out, "clipping: ");
        if (!p->planes) fprintf(out, "none, every vertex inside the near and far planes and the guard band\n");
        else {
            fprintf(out, "the triangle crosses");
            for (int k = 0; k < TG_CLIP_PLANES; k++)
                if (p->planes & (1u << k)) fprintf(out, " %s", tg_clip_plane_name(k));
            fprintf(out, "; this fragment comes from a piece of the clipped polygon, rasterised as:\n");
        }
        text_rasterised(out, r);
        text_fragment(out, p, x, row);
    }
    const uint8_t *px = p->written;
    fprintf(out, "final RGBA written: %u %u %u %u\n", px[0], px[1], px[2], px[3]);
}

