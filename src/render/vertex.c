/* Stage 2: the vertex stage (GL 1.5 specification, sections 2.10 to 2.14).
 *
 *   eye  = modelview * object            (section 2.11)
 *   n    = normal matrix * normal        (inverse transpose, section 2.11.3)
 *   clip = projection * eye
 *   colour = lighting(eye, n, vertex colour) for the front face,
 *            and with -n for the back face when two-sided (section 2.14.1)
 */
#include "pipeline.h"

tg_transform tg_transform_for(const tg_context *ctx)
{
    tg_transform xf;
    xf.modelview = ctx->modelview;
    xf.mvp = tg_mat4_mul(ctx->projection, ctx->modelview);
    xf.normal = tg_normal_matrix(&ctx->modelview);
    return xf;
}

static void store_color(float *dst, tg_color c)
{
    dst[0] = c.r;
    dst[1] = c.g;
    dst[2] = c.b;
    dst[3] = c.a;
}

/* The normals stage view: the eye-space normal mapped from [-1,1] to [0,1]. */
static tg_color normal_as_color(tg_vec3 n)
{
    tg_color c = {n.x * 0.5f + 0.5f, n.y * 0.5f + 0.5f, n.z * 0.5f + 0.5f, 1.0f};
    return c;
}

/* clip = MVP * (p, 1), each row summed in the order tg_mat4_apply uses. */
static inline void clip_of(const float *e, float x, float y, float z, float out[4])
{
    for (int r = 0; r < 4; r++) out[r] = e[r] * x + e[4 + r] * y + e[8 + r] * z + e[12 + r] * 1.0f;
}

void tg_vertex_position(const tg_transform *xf, tg_vec3 p, tg_clip_vertex *out)
{
    clip_of(xf->mvp.m, p.x, p.y, p.z, out->v);
}

void tg_vertex_positions(const tg_transform *xf, const float positions[3 * TG_VERTEX_RUN], tg_clip_run *out)
{
    const float *e = xf->mvp.m;
    for (int i = 0; i < TG_VERTEX_RUN; i++) {
        float c[4];
        clip_of(e, positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], c);
        out->x[i] = c[0], out->y[i] = c[1], out->z[i] = c[2], out->w[i] = c[3];
    }
}

void tg_vertex_stage(const tg_context *ctx, const tg_transform *xf, tg_vec3 position,
                     tg_vec3 normal, tg_color color, tg_clip_vertex *out)
{
    tg_vertex_position(xf, position, out);
    tg_vertex_colors(ctx, xf, position, normal, color, TG_FACE_FRONT | TG_FACE_BACK, out);
}

void tg_vertex_colors(const tg_context *ctx, const tg_transform *xf, tg_vec3 position, tg_vec3 normal,
                      tg_color color, int faces, tg_clip_vertex *out)
{
    const tg_lighting *L = &ctx->lighting;
    int needs_normal = L->enabled || ctx->vertex_output == TG_VERTEX_NORMAL;
    if (!needs_normal) {
        store_color(out->v + TG_FRONT_R, color);
        store_color(out->v + TG_BACK_R, color);
        return;
    }
    tg_vec3 n = tg_mat4_apply_normal(&xf->normal, normal);
    if (ctx->normalize) n = tg_v3_normalize(n);
    if (ctx->vertex_output == TG_VERTEX_NORMAL) {
        store_color(out->v + TG_FRONT_R, normal_as_color(n));
        store_color(out->v + TG_BACK_R, normal_as_color(tg_v3_scale(n, -1.0f)));
        return;
    }
    tg_vec3 eye = tg_mat4_apply_point(&xf->modelview, position);
    /* One-sided lighting lights both faces with the front material and n. */
    if (!L->two_sided) {
        tg_color front = tg_light_vertex(L, 0, eye, n, color);
        store_color(out->v + TG_FRONT_R, front);
        store_color(out->v + TG_BACK_R, front);
        return;
    }
    if (faces & TG_FACE_FRONT) store_color(out->v + TG_FRONT_R, tg_light_vertex(L, 0, eye, n, color));
    if (faces & TG_FACE_BACK) store_color(out->v + TG_BACK_R, tg_light_vertex(L, 1, eye, n, color));
}
