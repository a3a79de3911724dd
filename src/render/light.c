/* Stage 2b: per-vertex lighting, the OpenGL 1.x lighting equation
 * (GL 1.5 specification, section 2.14.1):
 *
 *   c = e_cm + a_cm * a_cs
 *       + sum over enabled lights i of
 *         att_i * spot_i * ( a_cm * a_cli
 *                          + max(n . VP_i, 0) * d_cm * d_cli
 *                          + f_i * max(n . h_i, 0)^s_rm * s_cm * s_cli )
 *
 * computed in eye space, then clamped to [0, 1]; alpha is the material
 * diffuse alpha. With colour material on, a_cm and d_cm are the vertex colour.
 */
#include "pipeline.h"


static tg_color color_scale_add(tg_color acc, tg_color a, tg_color b, float k)
{
    acc.r += a.r * b.r * k;
    acc.g += a.g * b.g * k;
    acc.b += a.b * b.b * k;
    return acc;
}

static float clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

/* Unit vector from the vertex towards the light, and the distance to it. */
static tg_vec3 direction_to_light(const tg_light *light, tg_vec3 vertex, float *distance)
{
    tg_vec4 p = light->position;
    if (p.w == 0.0f) {
        *distance = 0.0f;
        return tg_v3_normalize(tg_v3(p.x, p.y, p.z));
    }
    tg_vec3 at = p.w == 1.0f ? tg_v3(p.x, p.y, p.z) : tg_v3(p.x / p.w, p.y / p.w, p.z / p.w);  /* x / 1 is x */
    tg_vec3 to = tg_v3_sub(at, vertex);
    *distance = tg_v3_length(to);
    return *distance > 0.0f ? tg_v3_scale(to, 1.0f / *distance) : to;  /* tg_v3_normalize, its length known */
}

static float attenuation(const tg_light *light, float distance)
{
    if (light->position.w == 0.0f) return 1.0f;
    float k = light->constant_attenuation + light->linear_attenuation * distance +
              light->quadratic_attenuation * distance * distance;
    return k == 1.0f ? 1.0f : 1.0f / k;  /* GL's default, no attenuation: no division */
}

static float spot_factor(const tg_light *light, tg_vec3 to_light)
{
    if (light->spot_cutoff == 180.0f) return 1.0f;
    tg_vec3 s = tg_v3_normalize(light->spot_direction);
    float cos_angle = -tg_v3_dot(to_light, s);
    if (cos_angle < (float)tg_cos_deg(light->spot_cutoff)) return 0.0f;
    return (float)tg_pow(cos_angle > 0.0f ? cos_angle : 0.0f, light->spot_exponent);
}

/* Half-way vector h_i: to the light plus to the eye, the eye being at the
 * origin (local viewer) or at infinity along +z. */
static tg_vec3 half_vector(int local_viewer, tg_vec3 vertex, tg_vec3 to_light)
{
    tg_vec3 to_eye = local_viewer ? tg_v3_normalize(tg_v3_scale(vertex, -1.0f)) : tg_v3(0, 0, 1);
    return tg_v3_normalize(tg_v3_add(to_light, to_eye));
}

tg_color tg_light_vertex(const tg_lighting *L, int back_face, tg_vec3 vertex, tg_vec3 normal,
                         tg_color vertex_color)
{
    return tg_light_vertex_terms(L, back_face, vertex, normal, vertex_color, NULL);
}

static tg_color term(tg_color a, tg_color b, float k)
{
    tg_color z = {0, 0, 0, 0};
    return color_scale_add(z, a, b, k);
}

tg_color tg_light_vertex_terms(const tg_lighting *L, int back_face, tg_vec3 vertex, tg_vec3 normal,
                               tg_color vertex_color, tg_light_terms *terms)
{
    const tg_material *m = &L->material[back_face ? 1 : 0];
    tg_color ambient = L->color_material ? vertex_color : m->ambient;
    tg_color diffuse = L->color_material ? vertex_color : m->diffuse;
    tg_vec3 n = back_face ? tg_v3_scale(normal, -1.0f) : normal;

    tg_color c = m->emission;
    c = color_scale_add(c, ambient, L->model_ambient, 1.0f);
    if (terms) terms->base = c, terms->lights = 0;
    for (int i = 0; i < TG_MAX_LIGHTS; i++) {
        const tg_light *light = &L->light[i];
        if (!light->enabled) continue;
        float distance;
        tg_vec3 to_light = direction_to_light(light, vertex, &distance);
        float att = attenuation(light, distance), spot = spot_factor(light, to_light);
        float k = att * spot;
        float n_dot_l = tg_v3_dot(n, to_light), n_dot_h = 0.0f, s = 0.0f;
        if (k == 0.0f) n_dot_l = 0.0f;
        if (k != 0.0f) {
            c = color_scale_add(c, ambient, light->ambient, k);
            if (n_dot_l > 0.0f) c = color_scale_add(c, diffuse, light->diffuse, k * n_dot_l);
            if (n_dot_l != 0.0f) {  /* f_i */
                n_dot_h = tg_v3_dot(n, half_vector(L->local_viewer, vertex, to_light));
                if (n_dot_h > 0.0f) {
                    s = (float)tg_pow(n_dot_h, m->shininess);
                    c = color_scale_add(c, m->specular, light->specular, k * s);
                }
            }
        }
        if (terms) {
            int j = terms->lights++;
            terms->light[j].index = i;
            terms->light[j].attenuation = att, terms->light[j].spot = spot;
            terms->light[j].n_dot_l = n_dot_l, terms->light[j].n_dot_h = n_dot_h;
            terms->light[j].ambient = term(ambient, light->ambient, k);
            terms->light[j].diffuse = term(diffuse, light->diffuse, n_dot_l > 0.0f ? k * n_dot_l : 0.0f);
            terms->light[j].specular = term(m->specular, light->specular, k * s);
        }
    }
    c.r = clamp01(c.r);
    c.g = clamp01(c.g);
    c.b = clamp01(c.b);
    c.a = clamp01(diffuse.a);
    if (terms) terms->result = c;
    return c;
}

/* ---- the same, a run of vertices at a time ----
 *
 * From outside, a frame lights some 30 000 vertices, one face each. For the
 * lighting the viewer sets up (every enabled light without a spot, the
 * viewer at infinity, colour material, integral shininess) tg_light_run
 * computes, lane by lane, the operations of tg_light_vertex_terms in the
 * same order and the same precision, each branch of its turned into a
 * choice between the two values it would leave; so every colour has the
 * same bits as one lit alone, and the loops are free of calls and jumps. */

int tg_light_runs_apply(const tg_lighting *L, int face)
{
    const tg_material *m = &L->material[face];
    if (!L->enabled || !L->color_material || L->local_viewer) return 0;
    if (!(m->shininess > 0.0f && m->shininess <= 128.0f && m->shininess == (float)(int)m->shininess)) return 0;
    for (int i = 0; i < TG_MAX_LIGHTS; i++)
        if (L->light[i].enabled && L->light[i].spot_cutoff != 180.0f) return 0;
    return 1;
}

/* c += a * b * k per channel (color_scale_add), where take holds. */
static void add_term(tg_light_lanes *o, const int *take, const float *ar, const float *ag, const float *ab, tg_color b,
                     const float *k)
{
    for (int l = 0; l < TG_LIGHT_RUN; l++) {
        float r = o->r[l] + ar[l] * b.r * k[l], g = o->g[l] + ag[l] * b.g * k[l], bl = o->b[l] + ab[l] * b.b * k[l];
        o->r[l] = take[l] ? r : o->r[l];
        o->g[l] = take[l] ? g : o->g[l];
        o->b[l] = take[l] ? bl : o->b[l];
    }
}

/* (float)tg_pow(x, n) for x > 0 and whole n: the same squarings and products. */
static void power_run(const float *x, int n, const int *take, float *out)
{
    double result[TG_LIGHT_RUN], base[TG_LIGHT_RUN];
    for (int l = 0; l < TG_LIGHT_RUN; l++) result[l] = 1.0, base[l] = take[l] ? (double)x[l] : 1.0;
    for (unsigned bits = (unsigned)n; bits; bits >>= 1) {
        for (int l = 0; l < TG_LIGHT_RUN; l++) {
            if (bits & 1u) result[l] *= base[l];
            base[l] *= base[l];
        }
    }
    for (int l = 0; l < TG_LIGHT_RUN; l++) out[l] = (float)result[l];
}

/* One light's terms added to every lane (the loop body of tg_light_vertex_terms). */
static void light_lanes(const tg_light *light, const tg_material *m, const tg_light_lanes *in, tg_light_lanes *o)
{
    float tx[TG_LIGHT_RUN], ty[TG_LIGHT_RUN], tz[TG_LIGHT_RUN], k[TG_LIGHT_RUN], ndl[TG_LIGHT_RUN];
    int any_k[TG_LIGHT_RUN], diffuse[TG_LIGHT_RUN], facing[TG_LIGHT_RUN], shiny[TG_LIGHT_RUN];
    tg_vec4 p = light->position;
    if (p.w == 0.0f) {  /* direction_to_light and attenuation of a directional light */
        tg_vec3 d = tg_v3_normalize(tg_v3(p.x, p.y, p.z));
        for (int l = 0; l < TG_LIGHT_RUN; l++) tx[l] = d.x, ty[l] = d.y, tz[l] = d.z, k[l] = 1.0f * 1.0f;
    } else {
        tg_vec3 at = p.w == 1.0f ? tg_v3(p.x, p.y, p.z) : tg_v3(p.x / p.w, p.y / p.w, p.z / p.w);
        for (int l = 0; l < TG_LIGHT_RUN; l++) {
            float x = at.x - in->px[l], y = at.y - in->py[l], z = at.z - in->pz[l];
            float distance = sqrtf(x * x + y * y + z * z), inv = 1.0f / distance;
            int apart = distance > 0.0f;
            tx[l] = apart ? x * inv : x, ty[l] = apart ? y * inv : y, tz[l] = apart ? z * inv : z;
            float q = light->constant_attenuation + light->linear_attenuation * distance +
                      light->quadratic_attenuation * distance * distance;
            k[l] = (q == 1.0f ? 1.0f : 1.0f / q) * 1.0f;  /* att * spot, no spot */
        }
    }
    for (int l = 0; l < TG_LIGHT_RUN; l++) {
        float d = in->nx[l] * tx[l] + in->ny[l] * ty[l] + in->nz[l] * tz[l];
        any_k[l] = k[l] != 0.0f;
        ndl[l] = any_k[l] ? d : 0.0f;
        diffuse[l] = any_k[l] && ndl[l] > 0.0f;
        facing[l] = any_k[l] && ndl[l] != 0.0f;
    }
    add_term(o, any_k, in->r, in->g, in->b, light->ambient, k);
    float kd[TG_LIGHT_RUN], ndh[TG_LIGHT_RUN], s[TG_LIGHT_RUN], ks[TG_LIGHT_RUN];
    for (int l = 0; l < TG_LIGHT_RUN; l++) kd[l] = k[l] * ndl[l];
    add_term(o, diffuse, in->r, in->g, in->b, light->diffuse, kd);
    for (int l = 0; l < TG_LIGHT_RUN; l++) {  /* half_vector with the viewer at infinity, and n . h */
        float hx = tx[l] + 0.0f, hy = ty[l] + 0.0f, hz = tz[l] + 1.0f;
        float len = sqrtf(hx * hx + hy * hy + hz * hz), inv = 1.0f / len;
        int some = len > 0.0f;
        hx = some ? hx * inv : hx, hy = some ? hy * inv : hy, hz = some ? hz * inv : hz;
        ndh[l] = in->nx[l] * hx + in->ny[l] * hy + in->nz[l] * hz;
        shiny[l] = facing[l] && ndh[l] > 0.0f;
    }
    power_run(ndh, (int)m->shininess, shiny, s);
    float sr[TG_LIGHT_RUN], sg[TG_LIGHT_RUN], sb[TG_LIGHT_RUN];
    for (int l = 0; l < TG_LIGHT_RUN; l++) ks[l] = k[l] * s[l], sr[l] = m->specular.r, sg[l] = m->specular.g, sb[l] = m->specular.b;
    add_term(o, shiny, sr, sg, sb, light->specular, ks);
}

void tg_light_run(const tg_lighting *L, int back_face, const tg_light_lanes *in, tg_light_lanes *out)
{
    const tg_material *m = &L->material[back_face ? 1 : 0];
    for (int l = 0; l < TG_LIGHT_RUN; l++) {  /* emission + a_cm * a_cs */
        out->r[l] = m->emission.r + in->r[l] * L->model_ambient.r * 1.0f;
        out->g[l] = m->emission.g + in->g[l] * L->model_ambient.g * 1.0f;
        out->b[l] = m->emission.b + in->b[l] * L->model_ambient.b * 1.0f;
    }
    for (int i = 0; i < TG_MAX_LIGHTS; i++)
        if (L->light[i].enabled) light_lanes(&L->light[i], m, in, out);
    for (int l = 0; l < TG_LIGHT_RUN; l++) {
        out->r[l] = clamp01(out->r[l]);
        out->g[l] = clamp01(out->g[l]);
        out->b[l] = clamp01(out->b[l]);
        out->a[l] = clamp01(in->a[l]);
    }
}
