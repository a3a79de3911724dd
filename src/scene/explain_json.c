/* 3dgen explain's JSON report of a pixel: one object with the members
 * the text report tells (tests/explain_json.py reads them).
 */
#include <stdio.h>

#include "explain.h"

static void json_lighting(FILE *f, const vertex_story *v)
{
    for (int side = 0; side < 2; side++) {
        const tg_light_terms *t = side ? &v->back : &v->front;
        fprintf(f, ",\"lighting_%s\":{", side ? "back" : "front");
        tg_json_color(f, "emission_plus_ambient", t->base);
        fprintf(f, ",\"lights\":[");
        for (int l = 0; l < t->lights; l++) {
            fprintf(f, "%s{\"light\":%d,", l ? "," : "", t->light[l].index);
            tg_json_number(f, "attenuation", t->light[l].attenuation, 6);
            fputc(',', f);
            tg_json_number(f, "spot", t->light[l].spot, 6);
            fputc(',', f);
            tg_json_number(f, "n_dot_l", t->light[l].n_dot_l, 6);
            fputc(',', f);
            tg_json_number(f, "n_dot_h", t->light[l].n_dot_h, 6);
            fputc(',', f);
            tg_json_color(f, "ambient", t->light[l].ambient);
            fputc(',', f);
            tg_json_color(f, "diffuse", t->light[l].diffuse);
            fputc(',', f);
            tg_json_color(f, "specular", t->light[l].specular);
            fputc('}', f);
        }
        fprintf(f, "],");
        tg_json_color(f, "result", t->result);
        fputc('}', f);
    }
}

static void json_vertex(FILE *f, const vertex_story *v)
{
    double object[3], normal[3], eye[3], clip[4];
    vec3_values(v->object, object), vec3_values(v->normal, normal), vec3_values(v->eye, eye);
    clip_values(&v->clip, clip);
    const double window[3] = {v->window.x, v->window.y, v->window.z};
    fprintf(f, "{\"mesh_vertex\":%zu,", v->index);
    tg_json_numbers(f, "object", object, 3, 9, NULL);
    fputc(',', f);
    tg_json_numbers(f, "normal", normal, 3, 9, NULL);
    fputc(',', f);
    tg_json_numbers(f, "eye", eye, 3, 9, NULL);
    fputc(',', f);
    tg_json_numbers(f, "clip", clip, 4, 9, NULL);
    fputc(',', f);
    tg_json_numbers(f, "ndc", v->ndc, 3, 9, v->undefined);
    fputc(',', f);
    tg_json_numbers(f, "window", window, 3, 9, v->undefined);
    fputc(',', f);
    tg_json_integers(f, "snapped", v->snapped, 2, v->undefined);
    if (v->lit) json_lighting(f, v);
    fputc('}', f);
}

static void json_fragment(FILE *out, const pixel_story *p)
{
    const tg_fragment_record *r = p->r;
    fprintf(out, ",\"clipped\":%s,\"clip_planes\":[", p->planes ? "true" : "false");
    int first = 1;
    for (int k = 0; k < TG_CLIP_PLANES; k++)
        if (p->planes & (1u << k)) {
            if (!first) fputc(',', out);
            tg_json_string(out, tg_clip_plane_name(k));
            first = 0;
        }
    fprintf(out, "],\"rasterised\":{\"snapped\":[[%lld,%lld],[%lld,%lld],[%lld,%lld]],\"area2\":%lld,\"front\":%s},",
            (long long)r->x[0], (long long)r->y[0], (long long)r->x[1], (long long)r->y[1], (long long)r->x[2], (long long)r->y[2],
            (long long)r->area2, r->front ? "true" : "false");
    tg_json_integers(out, "edges", r->edge, 3, NULL);
    fputc(',', out);
    tg_json_integers(out, "bias", r->bias, 3, NULL);
    fputc(',', out);
    tg_json_numbers(out, "weights", r->weight, 3, 17, NULL);
    fputs(",\"depth\":{", out);
    tg_json_number(out, "z", r->z, 17);
    fprintf(out, ",\"fixed\":%u,\"stored_before\":%u,\"passed\":%s},\"others\":[", r->depth, r->depth_before,
            r->passed ? "true" : "false");
    first = 1;
    for (int i = 0; i < p->probe->count; i++)
        if (i != p->winner) {
            const tg_fragment_record *o = &p->probe->record[i];
            fprintf(out, "%s{\"triangle\":%zu,\"depth\":%u,\"passed\":%s}", first ? "" : ",", o->primitive, o->depth,
                    o->passed ? "true" : "false");
            first = 0;
        }
    const double rgba[4] = {r->color[0], r->color[1], r->color[2], r->color[3]};
    fputs("],", out);
    tg_json_numbers(out, "color", rgba, 4, 9, NULL);
}

void tg_explain_json(FILE *out, const tg_context *ctx, const tg_scene *s, const pixel_story *p)
{
    const tg_fragment_record *r = p->r;
    fprintf(out, "{\"pixel\":[%d,%d],\"size\":[%d,%d],\"fragments\":%d", p->probe->x, p->probe->row, ctx->fb->width, ctx->fb->height,
            p->probe->total);
    if (r) {
        if (p->junction) fprintf(out, ",\"junction\":\"%s\"", p->junction_name);
        fprintf(out, ",\"triangle\":%zu,\"mark\":%s%s,\"path\":%zu,\"segment\":%zu,\"side\":%zu,\"sides\":%d,\"vertices\":[",
                p->triangle, p->mark ? "true" : "false", p->cap ? (p->cap == 1 ? ",\"cap\":\"first\"" : ",\"cap\":\"last\"") : "",
                p->path + 1, p->segment + 1, p->side + 1, s->tube->sides);
        for (int i = 0; i < 3; i++) {
            if (i) fputc(',', out);
            json_vertex(out, &p->v[i]);
        }
        fputc(']', out);
        if (p->coarse)  /* drawn at the level of detail: what of the tube it covers (explain.h pixel_story) */
            fprintf(out, ",\"lod\":{\"drawn\":%zu,\"segments\":[%zu,%zu],\"sides\":[%zu,%zu]}", r->drawn, p->segment + 1,
                    p->segment + (p->segment_span ? p->segment_span : 1), p->side + 1,
                    (p->side + p->side_span) % (size_t)s->tube->sides + 1);
        json_fragment(out, p);
    }
    const uint8_t *px = p->written;
    fprintf(out, ",\"final\":[%u,%u,%u,%u]}", px[0], px[1], px[2], px[3]);
}

