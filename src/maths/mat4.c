/* 4x4 matrices with the exact semantics of the OpenGL 1.x and GLU calls.
 * Column-major: element (row r, column c) is m[c * 4 + r], as glLoadMatrixf. */
#include "3dgen/maths.h"

#include <math.h>

#define AT(mat, r, c) ((mat).m[(c) * 4 + (r)])


tg_mat4 tg_mat4_identity(void)
{
    tg_mat4 m = {{0}};
    m.m[0] = m.m[5] = m.m[10] = m.m[15] = 1.0f;
    return m;
}

tg_mat4 tg_mat4_mul(tg_mat4 a, tg_mat4 b)
{
    tg_mat4 out;
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            AT(out, r, c) = AT(a, r, 0) * AT(b, 0, c) + AT(a, r, 1) * AT(b, 1, c) +
                            AT(a, r, 2) * AT(b, 2, c) + AT(a, r, 3) * AT(b, 3, c);
    return out;
}


tg_mat4 tg_translate(float x, float y, float z)
{
    tg_mat4 m = tg_mat4_identity();
    AT(m, 0, 3) = x;
    AT(m, 1, 3) = y;
    AT(m, 2, 3) = z;
    return m;
}

tg_mat4 tg_scale(float x, float y, float z)
{
    tg_mat4 m = tg_mat4_identity();
    AT(m, 0, 0) = x;
    AT(m, 1, 1) = y;
    AT(m, 2, 2) = z;
    return m;
}

/* glRotate: rotation by `degrees` counter-clockwise about the unit axis (x,y,z). */
tg_mat4 tg_rotate(float degrees, float x, float y, float z)
{
    tg_vec3 u = tg_v3_normalize(tg_v3(x, y, z));
    float c = (float)tg_cos_deg(degrees), s = (float)tg_sin_deg(degrees);
    float k = 1.0f - c;
    tg_mat4 m = tg_mat4_identity();
    AT(m, 0, 0) = u.x * u.x * k + c;
    AT(m, 0, 1) = u.x * u.y * k - u.z * s;
    AT(m, 0, 2) = u.x * u.z * k + u.y * s;
    AT(m, 1, 0) = u.y * u.x * k + u.z * s;
    AT(m, 1, 1) = u.y * u.y * k + c;
    AT(m, 1, 2) = u.y * u.z * k - u.x * s;
    AT(m, 2, 0) = u.z * u.x * k - u.y * s;
    AT(m, 2, 1) = u.z * u.y * k + u.x * s;
    AT(m, 2, 2) = u.z * u.z * k + c;
    return m;
}

tg_mat4 tg_frustum(double l, double r, double b, double t, double n, double f)
{
    tg_mat4 m = {{0}};
    AT(m, 0, 0) = (float)(2.0 * n / (r - l));
    AT(m, 0, 2) = (float)((r + l) / (r - l));
    AT(m, 1, 1) = (float)(2.0 * n / (t - b));
    AT(m, 1, 2) = (float)((t + b) / (t - b));
    AT(m, 2, 2) = (float)(-(f + n) / (f - n));
    AT(m, 2, 3) = (float)(-2.0 * f * n / (f - n));
    AT(m, 3, 2) = -1.0f;
    return m;
}

tg_mat4 tg_ortho(double l, double r, double b, double t, double n, double f)
{
    tg_mat4 m = tg_mat4_identity();
    AT(m, 0, 0) = (float)(2.0 / (r - l));
    AT(m, 1, 1) = (float)(2.0 / (t - b));
    AT(m, 2, 2) = (float)(-2.0 / (f - n));
    AT(m, 0, 3) = (float)(-(r + l) / (r - l));
    AT(m, 1, 3) = (float)(-(t + b) / (t - b));
    AT(m, 2, 3) = (float)(-(f + n) / (f - n));
    return m;
}

/* gluPerspective: f = cot(fovy / 2). */
tg_mat4 tg_perspective(double fovy_degrees, double aspect, double n, double f)
{
    double half = fovy_degrees / 2.0;
    double cot = tg_cos_deg(half) / tg_sin_deg(half);
    tg_mat4 m = {{0}};
    AT(m, 0, 0) = (float)(cot / aspect);
    AT(m, 1, 1) = (float)cot;
    AT(m, 2, 2) = (float)((f + n) / (n - f));
    AT(m, 2, 3) = (float)(2.0 * f * n / (n - f));
    AT(m, 3, 2) = -1.0f;
    return m;
}

/* gluLookAt: rows s, u, -f, then a translation by -eye (GLU 1.3, section 4.2). */
tg_mat4 tg_look_at(tg_vec3 eye, tg_vec3 centre, tg_vec3 up)
{
    tg_vec3 f = tg_v3_normalize(tg_v3_sub(centre, eye));
    tg_vec3 s = tg_v3_normalize(tg_v3_cross(f, up));
    tg_vec3 u = tg_v3_cross(s, f);
    tg_mat4 m = tg_mat4_identity();
    AT(m, 0, 0) = s.x; AT(m, 0, 1) = s.y; AT(m, 0, 2) = s.z;
    AT(m, 1, 0) = u.x; AT(m, 1, 1) = u.y; AT(m, 1, 2) = u.z;
    AT(m, 2, 0) = -f.x; AT(m, 2, 1) = -f.y; AT(m, 2, 2) = -f.z;
    return tg_mat4_mul(m, tg_translate(-eye.x, -eye.y, -eye.z));
}

tg_mat4 tg_normal_matrix(const tg_mat4 *mv)
{
    /* Cofactors of the 3x3 A: the inverse transpose is cofactor(A) / det(A). */
    double a = AT(*mv, 0, 0), b = AT(*mv, 0, 1), c = AT(*mv, 0, 2);
    double d = AT(*mv, 1, 0), e = AT(*mv, 1, 1), f = AT(*mv, 1, 2);
    double g = AT(*mv, 2, 0), h = AT(*mv, 2, 1), i = AT(*mv, 2, 2);
    double cof[3][3] = {
        {e * i - f * h, f * g - d * i, d * h - e * g},
        {c * h - b * i, a * i - c * g, b * g - a * h},
        {b * f - c * e, c * d - a * f, a * e - b * d},
    };
    double det = a * cof[0][0] + b * cof[0][1] + c * cof[0][2];
    tg_mat4 n = {{0}};
    n.m[15] = 1.0f;
    if (det == 0.0) return n;
    for (int r = 0; r < 3; r++)
        for (int col = 0; col < 3; col++)
            AT(n, r, col) = (float)(cof[r][col] / det);
    return n;
}

