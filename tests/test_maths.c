/* Maths: matrices against hand-computed values; own sin/cos/exp/log/pow
 * against the C library (used here only as a reference, never for pixels). */
#include "support.h"

#include <math.h>

#include "3dgen/maths.h"

#define AT(mat, r, c) ((mat).m[(c) * 4 + (r)])

static void assert_mat(const tg_mat4 *m, const double expect[4][4], double tol)
{
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            if (fabs(AT(*m, r, c) - expect[r][c]) > tol)
                fail_msg("element (%d,%d) is %.9g, expected %.9g", r, c, AT(*m, r, c), expect[r][c]);
}

static void test_perspective_matches_glu(void **state)
{
    (void)state;
    tg_mat4 m = tg_perspective(90.0, 2.0, 0.1, 200.0);
    double e[4][4] = {{0.5, 0, 0, 0},
                      {0, 1, 0, 0},
                      {0, 0, -200.1 / 199.9, -40.0 / 199.9},
                      {0, 0, -1, 0}};
    assert_mat(&m, e, 1e-7);
    assert_true(AT(m, 1, 1) == 1.0f); /* cot(45 degrees) is exactly 1 with our cos/sin */
}

static void test_frustum_and_ortho(void **state)
{
    (void)state;
    tg_mat4 f = tg_frustum(-1, 3, -2, 2, 1, 5);
    double ef[4][4] = {{0.5, 0, 0.5, 0}, {0, 0.5, 0, 0}, {0, 0, -1.5, -2.5}, {0, 0, -1, 0}};
    assert_mat(&f, ef, 1e-7);
    tg_mat4 o = tg_ortho(0, 4, 0, 2, -1, 1);
    double eo[4][4] = {{0.5, 0, 0, -1}, {0, 1, 0, -1}, {0, 0, -1, 0}, {0, 0, 0, 1}};
    assert_mat(&o, eo, 1e-7);
}

static void test_look_at_is_a_translation_on_axis(void **state)
{
    (void)state;
    tg_mat4 m = tg_look_at(tg_v3(0, 0, 5), tg_v3(0, 0, 0), tg_v3(0, 1, 0));
    double e[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, -5}, {0, 0, 0, 1}};
    assert_mat(&m, e, 0);
    /* Looking down +x from the origin with y up: +x goes to -z in eye space. */
    tg_mat4 side = tg_look_at(tg_v3(0, 0, 0), tg_v3(1, 0, 0), tg_v3(0, 1, 0));
    tg_vec3 p = tg_mat4_apply_point(&side, tg_v3(2, 0, 0));
    assert_true(fabsf(p.x) < 1e-7f && fabsf(p.y) < 1e-7f && fabsf(p.z + 2) < 1e-7f);
}

static void test_rotate_translate_scale(void **state)
{
    (void)state;
    tg_mat4 r = tg_rotate(90, 0, 0, 2);
    tg_vec3 p = tg_mat4_apply_point(&r, tg_v3(1, 0, 0));
    assert_true(p.x == 0.0f && p.y == 1.0f && p.z == 0.0f);
    tg_mat4 r30 = tg_rotate(30, 1, 0, 0);
    double e[4][4] = {{1, 0, 0, 0}, {0, sqrt(3) / 2, -0.5, 0}, {0, 0.5, sqrt(3) / 2, 0}, {0, 0, 0, 1}};
    assert_mat(&r30, e, 1e-7);
    tg_mat4 ts = tg_mat4_mul(tg_translate(1, 2, 3), tg_scale(2, 3, 4));
    tg_vec3 q = tg_mat4_apply_point(&ts, tg_v3(1, 1, 1));
    assert_true(q.x == 3.0f && q.y == 5.0f && q.z == 7.0f);
}

static void test_normal_matrix_is_inverse_transpose(void **state)
{
    (void)state;
    tg_mat4 s = tg_scale(2, 4, 8);
    tg_mat4 n = tg_normal_matrix(&s);
    double e[4][4] = {{0.5, 0, 0, 0}, {0, 0.25, 0, 0}, {0, 0, 0.125, 0}, {0, 0, 0, 1}};
    assert_mat(&n, e, 0);
    /* A shear: normals stay perpendicular to transformed tangents. */
    tg_mat4 sh = tg_mat4_identity();
    AT(sh, 0, 1) = 1.0f;
    tg_mat4 nsh = tg_normal_matrix(&sh);
    tg_vec3 tangent = tg_mat4_apply_point(&sh, tg_v3(1, 1, 0));
    tg_vec3 normal = tg_mat4_apply_normal(&nsh, tg_v3(1, -1, 0));
    assert_true(fabsf(tg_v3_dot(tangent, normal)) < 1e-6f);
}

static void test_sin_cos_match_reference(void **state)
{
    (void)state;
    double worst = 0;
    for (int i = -200000; i <= 200000; i++) {
        double x = i * 0.000731;  /* about -146 .. 146 radians */
        double ds = fabs(tg_sin(x) - sin(x)), dc = fabs(tg_cos(x) - cos(x));
        if (ds > worst) worst = ds;
        if (dc > worst) worst = dc;
    }
    /* A few double ulp: far below a float ulp (6e-8 near 1). */
    if (worst > 4e-15) fail_msg("largest error %g", worst);
    for (int d = -720; d <= 720; d++) {
        double s = tg_sin_deg(d), c = tg_cos_deg(d);
        /* Reference on the reduced angle: d * pi / 180 itself carries a
         * rounding error of up to 2e-15 at 720 degrees. libm is also off by
         * ~1e-16 at multiples of 180, where ours is exact. */
        double reduced = fmod(d, 360.0) * TG_PI / 180;
        assert_true(fabs(s - sin(reduced)) < 1e-15);
        assert_true(fabs(c - cos(reduced)) < 1e-15);
        if (d % 90 == 0) assert_true(fabs(s) == 0.0 || fabs(s) == 1.0);
        if (d % 90 == 0) assert_true(fabs(c) == 0.0 || fabs(c) == 1.0);
    }
    assert_true(tg_sin_deg(30) > 0.5 - 1e-16 && tg_sin_deg(30) < 0.5 + 1e-16);
}

static void test_exp_log_pow_match_reference(void **state)
{
    (void)state;
    for (int i = 1; i < 20000; i++) {
        double x = i / 10000.0;  /* (0, 2) */
        assert_true(fabs(tg_log(x) - log(x)) <= 4e-16 * (1 + fabs(log(x))));
        double y = (i - 10000) / 500.0;  /* -20 .. 20 */
        assert_true(fabs(tg_exp(y) - exp(y)) <= 4e-16 * exp(y) * 4);
        double p = tg_pow(x, 10.0), q = tg_pow(x, 2.5);
        assert_true(fabs(p - pow(x, 10.0)) <= 1e-15 * pow(x, 10.0) * 4);
        assert_true(fabs(q - pow(x, 2.5)) <= 1e-14 * pow(x, 2.5));
    }
    assert_true(tg_pow(0.0, 0.0) == 1.0 && tg_pow(0.0, 3.0) == 0.0 && tg_pow(0.5, 3.0) == 0.125);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_perspective_matches_glu),
        cmocka_unit_test(test_frustum_and_ortho),
        cmocka_unit_test(test_look_at_is_a_translation_on_axis),
        cmocka_unit_test(test_rotate_translate_scale),
        cmocka_unit_test(test_normal_matrix_is_inverse_transpose),
        cmocka_unit_test(test_sin_cos_match_reference),
        cmocka_unit_test(test_exp_log_pow_match_reference),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
