/* 3dgen/maths.h - vectors, 4x4 matrices and deterministic trigonometry.
 *
 * Every function here is built from + - * / and sqrt in a fixed order, so
 * it gives the same bits with every conforming C11 compiler and CPU
 * (given FLT_EVAL_METHOD == 0 and no FMA contraction; see docs/determinism.md).
 * Matrices are column-major, as in OpenGL: element (row r, column c) is
 * m[c * 4 + r].
 * Links against: the C standard library and libm (sqrt) only.
 */
#ifndef TG_MATHS_H
#define TG_MATHS_H

#include <math.h>  /* sqrtf: exactly rounded, as IEEE 754 requires */

typedef struct { float x, y, z; } tg_vec3;
typedef struct { float x, y, z, w; } tg_vec4;
typedef struct { float m[16]; } tg_mat4;

/* ---- deterministic elementary functions (src/maths/trig.c) ---- */
double tg_sin(double radians);
double tg_cos(double radians);
/* Degrees reduce exactly at multiples of 90: tg_sin_deg(90) == 1, tg_cos_deg(90) == 0. */
double tg_sin_deg(double degrees);
double tg_cos_deg(double degrees);
double tg_exp(double x);
double tg_log(double x);            /* x > 0 */
double tg_pow(double x, double y);  /* x >= 0; GL uses it for the specular and spot exponents */

#define TG_PI 3.14159265358979323846

/* ---- vec3 (inline: they are the vocabulary of every stage) ---- */
static inline tg_vec3 tg_v3(float x, float y, float z) { tg_vec3 v = {x, y, z}; return v; }
static inline tg_vec3 tg_v3_add(tg_vec3 a, tg_vec3 b) { return tg_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline tg_vec3 tg_v3_sub(tg_vec3 a, tg_vec3 b) { return tg_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline tg_vec3 tg_v3_scale(tg_vec3 a, float s) { return tg_v3(a.x * s, a.y * s, a.z * s); }
static inline float tg_v3_dot(tg_vec3 a, tg_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline tg_vec3 tg_v3_cross(tg_vec3 a, tg_vec3 b)
{
    return tg_v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline float tg_v3_length(tg_vec3 a) { return sqrtf(tg_v3_dot(a, a)); }
/* Unit vector along a; the zero vector stays zero (GL leaves it undefined). */
static inline tg_vec3 tg_v3_normalize(tg_vec3 a)
{
    float len = tg_v3_length(a);
    return len > 0.0f ? tg_v3_scale(a, 1.0f / len) : a;
}

/* ---- mat4 (src/maths/mat4.c) ---- */
tg_mat4 tg_mat4_identity(void);
tg_mat4 tg_mat4_mul(tg_mat4 a, tg_mat4 b);                 /* a * b */
/* m * v (inline, as the vertex stage runs it for every vertex) */
static inline tg_vec4 tg_mat4_apply(const tg_mat4 *m, tg_vec4 v)
{
    const float *e = m->m;
    tg_vec4 o;
    o.x = e[0] * v.x + e[4] * v.y + e[8] * v.z + e[12] * v.w;
    o.y = e[1] * v.x + e[5] * v.y + e[9] * v.z + e[13] * v.w;
    o.z = e[2] * v.x + e[6] * v.y + e[10] * v.z + e[14] * v.w;
    o.w = e[3] * v.x + e[7] * v.y + e[11] * v.z + e[15] * v.w;
    return o;
}
/* xyz of m * (p, 1) */
static inline tg_vec3 tg_mat4_apply_point(const tg_mat4 *m, tg_vec3 p)
{
    tg_vec4 o = tg_mat4_apply(m, (tg_vec4){p.x, p.y, p.z, 1.0f});
    return tg_v3(o.x, o.y, o.z);
}
/* The matrices built by the GL/GLU calls of the same name (GL 1.5 spec 2.11.2, GLU 1.3). */
tg_mat4 tg_translate(float x, float y, float z);
tg_mat4 tg_scale(float x, float y, float z);
tg_mat4 tg_rotate(float degrees, float x, float y, float z);
tg_mat4 tg_frustum(double l, double r, double b, double t, double n, double f);
tg_mat4 tg_ortho(double l, double r, double b, double t, double n, double f);
tg_mat4 tg_perspective(double fovy_degrees, double aspect, double n, double f);
tg_mat4 tg_look_at(tg_vec3 eye, tg_vec3 centre, tg_vec3 up);
/* Inverse transpose of the upper-left 3x3 (GL 1.5 spec 2.11.3), in the
 * upper-left of a mat4. A singular matrix gives the zero matrix. */
tg_mat4 tg_normal_matrix(const tg_mat4 *modelview);
static inline tg_vec3 tg_mat4_apply_normal(const tg_mat4 *normal_matrix, tg_vec3 v)
{
    const float *e = normal_matrix->m;
    return tg_v3(e[0] * v.x + e[4] * v.y + e[8] * v.z, e[1] * v.x + e[5] * v.y + e[9] * v.z,
                 e[2] * v.x + e[6] * v.y + e[10] * v.z);
}

#endif
