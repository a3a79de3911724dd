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
