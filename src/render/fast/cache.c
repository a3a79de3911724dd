/* The fast twin of stage 2 for meshes: the vertex cache. Each vertex of a
 * draw goes through the vertex stage once (positions eagerly in parallel
 * blocks, or when first used), and its colours are lit only for the faces
 * that show. */
#include <stdlib.h>
#include <string.h>

#include "mesh_draw.h"

/* One block of scratch for the three arrays, n entries each. */
static size_t entry_bytes(void)
{
    return sizeof(screen_vertex) + sizeof(window_depth) + sizeof(lit_vertex) + 2 * sizeof(_Atomic unsigned char);
}

int tg_cache_must_grow(const tg_context *ctx, size_t vertices)
{
    const tg_context_internal *in = ctx->internal;  /* none yet: no arrays, and no batch */
    return in && vertices <= (size_t)-1 / entry_bytes() && vertices * entry_bytes() > in->scratch.capacity;
}

static int reserve_scratch(tg_context *ctx, tg_context_internal *in, size_t vertices)
{
    if (vertices > (size_t)-1 / entry_bytes()) return -1;
    size_t need = vertices * entry_bytes();
    if (need <= in->scratch.capacity) return 0;
    /* Zero bytes, generation 0: no entry belongs to a draw yet. At full
     * detail the wall is drawn as grids and only the marks' entries are
     * used: from calloc the rest of this block (tens of megabytes for
     * a large model) is never touched. */
    return tg_scratch_reserve_zeroed(&in->scratch, &ctx->allocator, need);
}

/* The arrays, laid out for the scratch's capacity. */
static void point_at_scratch(mesh_draw *d, const tg_scratch *s)
{
    size_t n = s->capacity / entry_bytes();
    d->screen = s->data;
    d->depth = (window_depth *)(d->screen + n);  /* 16 bytes each, as screen entries: aligned alike */
    d->lit = (lit_vertex *)(d->depth + n);
    d->wanted = (_Atomic unsigned char *)(d->lit + n);
}

static tg_vec3 read3(const float *a, size_t i, tg_vec3 fallback)
{
    return a ? tg_v3(a[3 * i], a[3 * i + 1], a[3 * i + 2]) : fallback;
}

static tg_color read_color(const float *a, size_t i)
{
    tg_color white = {1, 1, 1, 1};
    if (!a) return white;
    tg_color c = {a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]};
    return c;
}

void tg_cache_transform(mesh_draw *d, size_t i)
{
    screen_vertex *s = &d->screen[i];
    tg_clip_vertex clip;
    tg_cache_position(d, i, &clip);
    s->generation = d->generation;
    s->code = tg_outcode(&d->planes, &clip);
    if (s->code) return;
    tg_window_vertex w = tg_to_window(d->ctx, &clip);
    s->sx = (int32_t)tg_snap(w.x);
    s->sy = (int32_t)tg_snap(w.y);
    d->depth[i] = (window_depth){w.z, w.inv_w};
}

/* The vertex stage for vertices [first, end), a run at a time through each
 * stage's loop: the numbers of tg_cache_transform, without a call per
 * vertex (at full detail a frame transforms a million). A vertex already
 * done in this draw is done again, to the same bits. */
#define RUN TG_VERTEX_RUN
void tg_cache_transform_run(const mesh_draw *d, size_t first, size_t n, int inside, screen_run *out)
{
    tg_clip_run clip;
    const float *positions = d->mesh->positions + 3 * first;
    if (inside) {  /* it pads a short run itself */
        memset(out->code, 0, sizeof out->code);
        tg_vertex_window_inside(d->ctx, &d->xf, positions, n, out->sx, out->sy, out->z, out->inv_w);
        return;
    }
    float last[3 * RUN];
    if (n < RUN) {  /* a short run, padded with the origin */
        memset(last, 0, sizeof last);
        positions = memcpy(last, positions, 3 * n * sizeof(float));
    }
    tg_vertex_positions(&d->xf, positions, &clip);
    tg_outcodes(&d->planes, &clip, out->code);
    tg_window_snapped(d->ctx, &clip, out->sx, out->sy, out->z, out->inv_w);
}

void tg_cache_transform_block(mesh_draw *d, size_t first, size_t end)
{
    if (!d->mesh->positions) {  /* every vertex at the origin: rare enough for the slow way */
        for (size_t i = first; i < end; i++) tg_cache_transform(d, i);
        return;
    }
    screen_run run;
    for (size_t begin = first; begin < end; begin += RUN) {
        size_t n = end - begin < RUN ? end - begin : RUN;
        tg_cache_transform_run(d, begin, n, 0, &run);
        for (size_t k = 0; k < n; k++) {
            screen_vertex *s = &d->screen[begin + k];
            s->generation = d->generation;
            s->code = run.code[k];
            if (!run.code[k]) s->sx = run.sx[k], s->sy = run.sy[k], d->depth[begin + k] = (window_depth){run.z[k], run.inv_w[k]};
        }
    }
}

static int finite4(const float *v)
{
    for (int k = 0; k < 4; k++)
        if (v[k] - v[k] != 0.0f) return 0;
    return 1;
}

void tg_cache_position(const mesh_draw *d, size_t i, tg_clip_vertex *out)
{
    tg_vertex_position(&d->xf, read3(d->mesh->positions, i, tg_v3(0, 0, 0)), out);
}

lit_vertex *tg_cache_lit(mesh_draw *d, uint32_t i)
{
    lit_vertex *l = &d->lit[i];
    if (l->generation != d->generation) {
        l->generation = d->generation;
        l->lit = l->bad = 0;
    }
    return l;
}

/* The colours of vertex i for `faces`, lit alone (tg_vertex_colors). */
static void colors_of(const mesh_draw *d, uint32_t i, int faces, tg_clip_vertex *out)
{
    tg_vertex_colors(d->ctx, &d->xf, read3(d->mesh->positions, i, tg_v3(0, 0, 0)),
                     read3(d->mesh->normals, i, tg_v3(0, 0, 1)), read_color(d->mesh->colors, i), faces, out);
}

/* Lights the faces of a vertex not yet lit; 0 if any asked for is not finite. */
int tg_cache_light(mesh_draw *d, uint32_t i, int faces)
{
    lit_vertex *l = tg_cache_lit(d, i);
    int missing = faces & ~l->lit;
    if (missing) {
        tg_clip_vertex out;
        colors_of(d, i, missing, &out);
        for (int f = 0; f < 2; f++) {
            if (!(missing & (f ? TG_FACE_BACK : TG_FACE_FRONT))) continue;
            const float *c = out.v + (f ? TG_BACK_R : TG_FRONT_R);
            for (int k = 0; k < 4; k++) l->color[f][k] = c[k];
            if (!finite4(c)) l->bad |= f ? TG_FACE_BACK : TG_FACE_FRONT;
        }
        l->lit |= missing;
    }
    return !(l->bad & faces);
}

/* The lanes' inputs for vertex i, lit for one face: tg_vertex_colors'
 * eye position and normal, and the normal turned for the back face as
 * tg_light_vertex_terms turns it. */
static void load_lane(const mesh_draw *d, uint32_t i, int back_face, tg_light_lanes *in, int l)
{
    tg_vec3 n = tg_mat4_apply_normal(&d->xf.normal, read3(d->mesh->normals, i, tg_v3(0, 0, 1)));
    if (d->ctx->normalize) n = tg_v3_normalize(n);
    if (back_face) n = tg_v3_scale(n, -1.0f);
    tg_vec3 eye = tg_mat4_apply_point(&d->xf.modelview, read3(d->mesh->positions, i, tg_v3(0, 0, 0)));
    tg_color c = read_color(d->mesh->colors, i);
    in->px[l] = eye.x, in->py[l] = eye.y, in->pz[l] = eye.z;
    in->nx[l] = n.x, in->ny[l] = n.y, in->nz[l] = n.z;
    in->r[l] = c.r, in->g[l] = c.g, in->b[l] = c.b, in->a[l] = c.a;
}

/* One run of lanes: vertices[0, count), count <= TG_LIGHT_RUN, lit for
 * the face `lit_as` into out. */
static void light_one_run(const mesh_draw *d, const uint32_t *vertices, size_t count, int lit_as, tg_light_lanes *out)
{
    tg_light_lanes in;
    for (size_t l = 0; l < TG_LIGHT_RUN; l++)  /* a short run: the last vertex again, its colour unused */
        load_lane(d, vertices[l < count ? l : count - 1], lit_as, &in, (int)l);
    tg_light_run(&d->ctx->lighting, lit_as, &in, out);
}

/* Lights vertices[0, n) for the face `lit_as` (one-sided lighting lights
 * both faces as the front) and stores the colours as faces[k] (bits). */
static void light_lanes_of(mesh_draw *d, const uint32_t *vertices, const unsigned char *faces, size_t n, int lit_as)
{
    for (size_t first = 0; first < n; first += TG_LIGHT_RUN) {
        size_t count = n - first < TG_LIGHT_RUN ? n - first : TG_LIGHT_RUN;
        tg_light_lanes out;
        light_one_run(d, vertices + first, count, lit_as, &out);
        for (size_t l = 0; l < count; l++) {
            lit_vertex *v = &d->lit[vertices[first + l]];
            float c[4] = {out.r[l], out.g[l], out.b[l], out.a[l]};
            for (int f = 0; f < 2; f++) {
                int face = f ? TG_FACE_BACK : TG_FACE_FRONT;
                if (!(faces[first + l] & face)) continue;
                for (int k = 0; k < 4; k++) v->color[f][k] = c[k];
                if (!finite4(c)) v->bad |= face;
                v->lit |= face;
            }
        }
    }
}

/* tg_cache_light for vertices[0, n) with faces[k] wanted, in runs of
 * TG_LIGHT_RUN where the lighting allows (tg_light_runs_apply): the same
 * colours. `scratch` holds 4 n entries. */
void tg_cache_light_many(mesh_draw *d, const uint32_t *vertices, const unsigned char *faces, size_t n, uint32_t *scratch)
{
    const tg_context *ctx = d->ctx;
    const tg_lighting *L = &ctx->lighting;
    int two = L->two_sided;
    if (ctx->vertex_output == TG_VERTEX_NORMAL || !tg_light_runs_apply(L, 0) || (two && !tg_light_runs_apply(L, 1))) {
        for (size_t k = 0; k < n; k++) tg_cache_light(d, vertices[k], faces[k]);
        return;
    }
    /* Each face's list: the vertex numbers, then the faces to store. */
    uint32_t *front = scratch, *back = scratch + n;
    unsigned char *front_faces = (unsigned char *)(scratch + 2 * n), *back_faces = front_faces + n;
    size_t fronts = 0, backs = 0;
    for (size_t k = 0; k < n; k++) {
        uint32_t i = vertices[k];
        lit_vertex *l = tg_cache_lit(d, i);
        int missing = faces[k] & ~l->lit;
        if (!missing) continue;
        if (!two) front[fronts] = i, front_faces[fronts++] = (unsigned char)missing;
        else {
            if (missing & TG_FACE_FRONT) front[fronts] = i, front_faces[fronts++] = TG_FACE_FRONT;
            if (missing & TG_FACE_BACK) back[backs] = i, back_faces[backs++] = TG_FACE_BACK;
        }
    }
    light_lanes_of(d, front, front_faces, fronts, 0);
    light_lanes_of(d, back, back_faces, backs, 1);
}

/* The colours of vertices[0, n) for one face (TG_FACE_FRONT or _BACK) into
 * colors[k], and bad[k] = 1 where one is not finite: the very numbers
 * tg_cache_light and tg_cache_light_many would store, for a caller that
 * keeps them itself (the batch's grid parts, grid.c). */
#define LANES_WORTH 6  /* vertices left over below which one at a time is cheaper than a padded run */
void tg_cache_light_into(const mesh_draw *d, const uint32_t *vertices, size_t n, int face, float (*colors)[4],
                         unsigned char *bad)
{
    const tg_context *ctx = d->ctx;
    const tg_lighting *L = &ctx->lighting;
    int back = face == TG_FACE_BACK, lit_as = L->two_sided ? back : 0;  /* one-sided: both faces lit as the front */
    /* In runs where the lighting allows (tg_light_runs_apply), all of them
     * unless a run would be mostly padding; the rest one at a time. */
    size_t lanes = 0;
    if (ctx->vertex_output != TG_VERTEX_NORMAL && tg_light_runs_apply(L, lit_as)) {
        lanes = n / TG_LIGHT_RUN * TG_LIGHT_RUN;
        if (n - lanes >= LANES_WORTH) lanes = n;
    }
    for (size_t k = lanes; k < n; k++) {
        tg_clip_vertex out;
        colors_of(d, vertices[k], face, &out);
        const float *c = out.v + (back ? TG_BACK_R : TG_FRONT_R);
        for (int j = 0; j < 4; j++) colors[k][j] = c[j];
        bad[k] = !finite4(c);
    }
    for (size_t first = 0; first < lanes; first += TG_LIGHT_RUN) {
        size_t count = lanes - first < TG_LIGHT_RUN ? lanes - first : TG_LIGHT_RUN;
        tg_light_lanes out;
        light_one_run(d, vertices + first, count, lit_as, &out);
        for (size_t l = 0; l < count; l++) {
            float *c = colors[first + l];
            c[0] = out.r[l], c[1] = out.g[l], c[2] = out.b[l], c[3] = out.a[l];
            bad[first + l] = !finite4(c);
        }
    }
}

void tg_cache_clip_vertex(mesh_draw *d, uint32_t i, tg_clip_vertex *out)
{
    tg_cache_light(d, i, TG_FACE_FRONT | TG_FACE_BACK);
    tg_cache_position(d, i, out);
    const lit_vertex *l = &d->lit[i];
    for (int k = 0; k < 4; k++) out->v[TG_FRONT_R + k] = l->color[0][k], out->v[TG_BACK_R + k] = l->color[1][k];
}

/* The vertex stage in blocks of vertices, one task each. */
#define VERTEX_BLOCK 4096
typedef struct { mesh_draw *d; size_t first, end; } vertex_job;

static void transform_block(void *data, size_t task)
{
    vertex_job *job = data;
    size_t begin = job->first + task * VERTEX_BLOCK, end = begin + VERTEX_BLOCK < job->end ? begin + VERTEX_BLOCK : job->end;
    tg_cache_transform_block(job->d, begin, end);
}

/* A fresh draw number; when the counter wraps, every old number is forgotten. */
unsigned tg_next_generation(tg_context *ctx)
{
    tg_context_internal *in = ctx->internal;
    if (++in->draw_generation == 0) {
        memset(in->scratch.data, 0, in->scratch.capacity);
        in->draw_generation = 1;
    }
    return in->draw_generation;
}

void tg_cache_release(tg_context *ctx)
{
    if (!ctx->internal) return;
    tg_release(&ctx->allocator, ctx->internal->scratch.data);
    ctx->internal->scratch = (tg_scratch){NULL, 0};
}

void tg_run_tasks(const tg_context *ctx, size_t n, tg_task_fn fn, void *data)
{
    tg_executor_run(&ctx->executor, n, fn, data);
}

/* Scratch for the vertex cache, the matrices and the planes of one draw. */
int tg_begin_draw(mesh_draw *d, tg_context *ctx, const tg_mesh *mesh)
{
    tg_context_internal *in = tg_internal(ctx);
    if (!in || reserve_scratch(ctx, in, mesh->vertex_count) != 0) return -1;
    d->ctx = ctx;
    d->mesh = mesh;
    d->xf = tg_transform_for(ctx);
    point_at_scratch(d, &in->scratch);
    d->generation = 0;
    tg_clip_planes_for(ctx, &d->planes);
    return 0;
}


void tg_cache_transform_range(mesh_draw *d, size_t first, size_t end)
{
    vertex_job job = {d, first, end};
    tg_run_tasks(d->ctx, (end - first + VERTEX_BLOCK - 1) / VERTEX_BLOCK, transform_block, &job);
}

/* A set-up triangle takes its vertices' depth, 1/w and lit colours. */
void tg_set_up_colors(mesh_draw *d, tg_triangle *t, const uint32_t idx[3], const double z[3], const double inv_w[3],
                      const int order[3], int front)
{
    const float *colors[3][2];
    for (int k = 0; k < 3; k++) {
        colors[k][0] = d->lit[idx[k]].color[0];
        colors[k][1] = d->lit[idx[k]].color[1];
    }
    const float *provoking[2] = {colors[2][0], colors[2][1]};  /* GL_TRIANGLES: the last vertex */
    tg_setup_attributes(d->ctx, t, order, front, z, inv_w, colors, provoking);
}

size_t tg_context_bytes(size_t vertices, size_t triangles, int width, int height)
{
    /* The framebuffer (colour and depth), the vertex cache's entries, a frame's copy of the mesh at its
     * level of detail (position, normal, colour and indices, all of it at
     * full detail), and the batch of set-up triangles (some 15 MB). */
    double pixels = (double)width * (double)height;
    double bytes = pixels * 8.0 + (double)vertices * (double)entry_bytes() + (double)vertices * 40.0 +
                   (double)triangles * 12.0 + 16.0 * 1024 * 1024;
    return bytes < (double)((size_t)-1 / 2) ? (size_t)bytes : (size_t)-1 / 2;
}
