/* Stage 4: clipping in homogeneous coordinates (GL 1.5 specification, 2.12).
 *
 * A point is kept where every plane distance d = a*x + b*y + c*z + e*w >= 0.
 * The near and far planes are clipped exactly (the camera sits inside the
 * tube, so triangles cross the near plane all the time). For x and y we clip
 * to a guard band a few thousand pixels outside the viewport instead of the
 * viewport edge itself: the rasteriser's bounding box does the fine clipping,
 * and the band keeps every snapped coordinate inside the fixed-point range.
 *
 * A new vertex on an edge is always interpolated from the vertex inside the
 * plane towards the one outside, so an edge shared by two triangles (walked
 * a->b in one and b->a in the other) is cut at bit-identical points.
 */
#include "pipeline.h"

#include <math.h>

typedef tg_plane plane;

void tg_clip_planes_for(const tg_context *ctx, tg_clip_planes *out)
{
    plane *p = out->p;
    /* |x_ndc| <= gx puts x_window within guard_band pixels of the viewport. */
    float gx = (float)(1.0 + 2.0 * ctx->guard_band / ctx->viewport.width);
    float gy = (float)(1.0 + 2.0 * ctx->guard_band / ctx->viewport.height);
    plane planes[TG_CLIP_PLANES] = {
        {0, 0, 1, 1},   /* near:  z >= -w */
        {0, 0, -1, 1},  /* far:   z <=  w */
        {1, 0, 0, gx},  /* left guard band */
        {-1, 0, 0, gx}, /* right */
        {0, 1, 0, gy},  /* bottom */
        {0, -1, 0, gy}, /* top */
    };
    for (int i = 0; i < TG_CLIP_PLANES; i++) p[i] = planes[i];
}

static inline float distance_of(const plane *p, float x, float y, float z, float w)
{
    return p->a * x + p->b * y + p->c * z + p->e * w;
}

static float distance(const plane *p, const tg_clip_vertex *v)
{
    return distance_of(p, v->v[TG_CLIP_X], v->v[TG_CLIP_Y], v->v[TG_CLIP_Z], v->v[TG_CLIP_W]);
}

static tg_clip_vertex intersect(const tg_clip_vertex *in, float d_in, const tg_clip_vertex *out,
                                float d_out)
{
    float t = d_in / (d_in - d_out);
    tg_clip_vertex r;
    for (int k = 0; k < TG_VARYINGS; k++) r.v[k] = in->v[k] + t * (out->v[k] - in->v[k]);
    return r;
}

/* Sutherland-Hodgman against one plane. */
static int clip_against(const plane *p, const tg_clip_vertex *in, int n, tg_clip_vertex *out)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const tg_clip_vertex *a = &in[i], *b = &in[(i + 1) % n];
        float da = distance(p, a), db = distance(p, b);
        if (da >= 0) out[m++] = *a;
        if ((da >= 0) != (db >= 0))
            out[m++] = da >= 0 ? intersect(a, da, b, db) : intersect(b, db, a, da);
    }
    return m;
}

unsigned tg_outcode(const tg_clip_planes *planes, const tg_clip_vertex *v)
{
    unsigned code = 0;
    for (int i = 0; i < TG_CLIP_PLANES; i++)
        if (!(distance(&planes->p[i], v) >= 0)) code |= 1u << i;  /* NaN is outside every plane */
    return code;
}

void tg_outcodes(const tg_clip_planes *planes, const tg_clip_run *run, unsigned codes[TG_VERTEX_RUN])
{
    for (int k = 0; k < TG_VERTEX_RUN; k++) codes[k] = 0;
    for (int i = 0; i < TG_CLIP_PLANES; i++) {  /* plane by plane, a run at a time */
        const plane p = planes->p[i];
        for (int k = 0; k < TG_VERTEX_RUN; k++)
            codes[k] |= (unsigned)!(distance_of(&p, run->x[k], run->y[k], run->z[k], run->w[k]) >= 0) << i;
    }
}

int tg_clip_polygon(const tg_clip_planes *planes, const tg_clip_vertex *in, int n, tg_clip_vertex *out)
{
    const plane *p = planes->p;
    unsigned any = 0, all = ~0u;
    for (int i = 0; i < n; i++) {
        unsigned code = tg_outcode(planes, &in[i]);
        any |= code;
        all &= code;
    }
    if (all) return 0;  /* every vertex outside one plane */
    for (int i = 0; i < n; i++) out[i] = in[i];
    if (!any) return n; /* the common case: nothing to clip */

    tg_clip_vertex tmp[TG_MAX_POLY];
    for (int i = 0; i < TG_CLIP_PLANES && n > 0; i++) {
        if (!(any & (1u << i))) continue;
        n = clip_against(&p[i], out, n, tmp);
        for (int k = 0; k < n; k++) out[k] = tmp[k];
    }
    return n < 3 ? 0 : n;
}

int tg_clip_line(const tg_clip_planes *planes, tg_clip_vertex *a, tg_clip_vertex *b)
{
    const plane *p = planes->p;
    for (int i = 0; i < TG_CLIP_PLANES; i++) {
        float da = distance(&p[i], a), db = distance(&p[i], b);
        if (!(da >= 0) && !(db >= 0)) return 0;
        if (da >= 0 && db >= 0) continue;
        if (da >= 0) *b = intersect(a, da, b, db);
        else *a = intersect(b, db, a, da);
    }
    return 1;
}

/* Each clip plane as a function of the object point p: the plane's
 * coefficients (a, b, c, e) times the rows of mvp give q . (p, 1). Over the
 * sphere its least value is q . (centre, 1) - radius |q_xyz|. The vertex
 * stage computes it in float, a row of mvp in four roundings and the
 * plane's sum in four more, so that it is off by at most 8.1 u (u = 2^-24)
 * times the sum of |coefficient| |term| over the terms: the sphere must
 * clear every plane by twice that (MARGIN), in exact arithmetic, for each
 * vertex's float distance to be >= 0 (tg_outcode's test). The doubles here
 * add errors a billion times smaller. NaN anywhere fails the test. */
#define MARGIN 1e-6
int tg_sphere_inside(const tg_context *ctx, tg_vec3 c, float radius)
{
    const tg_mat4 mvp = tg_mat4_mul(ctx->projection, ctx->modelview);  /* as tg_transform_for makes it, without the normal matrix */
    tg_clip_planes planes;
    tg_clip_planes_for(ctx, &planes);
    const float *e = mvp.m;  /* row r, column j at e[4 j + r] */
    const double centre[3] = {c.x, c.y, c.z}, r = radius;
    if (!(r >= 0)) return 0;
    for (int i = 0; i < TG_CLIP_PLANES; i++) {
        const float coef[4] = {planes.p[i].a, planes.p[i].b, planes.p[i].c, planes.p[i].e};
        double q[4] = {0, 0, 0, 0}, size = 0;
        for (int row = 0; row < 4; row++) {
            double terms = fabs((double)e[12 + row]);
            for (int j = 0; j < 4; j++) q[j] += (double)coef[row] * e[4 * j + row];
            for (int j = 0; j < 3; j++) terms += fabs((double)e[4 * j + row]) * (fabs(centre[j]) + r);
            size += fabs((double)coef[row]) * terms;
        }
        double least = q[0] * centre[0] + q[1] * centre[1] + q[2] * centre[2] + q[3] -
                       r * sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        if (!(least > MARGIN * size)) return 0;
    }
    return 1;
}

/* Culling (an optimisation that may never change a pixel): a plane of the
 * view volume is a row combination of M = projection * modelview, e.g. the
 * left plane w + x >= 0 is (row 3 + row 0) . (p, 1) >= 0. A sphere wholly on
 * the outer side of one plane gives no fragment. The test is loose by 0.1%
 * and a little more so float rounding can only keep a sphere, never drop it. */
int tg_sphere_visible(const tg_context *ctx, tg_vec3 c, float radius)
{
    tg_mat4 m = tg_mat4_mul(ctx->projection, ctx->modelview);
    const float *e = m.m;
    for (int row = 0; row < 3; row++)
        for (int sign = -1; sign <= 1; sign += 2) {
            double a = e[3] + sign * e[row], b = e[7] + sign * e[4 + row], cc = e[11] + sign * e[8 + row],
                   d = e[15] + sign * e[12 + row];
            double len = sqrt(a * a + b * b + cc * cc);
            if (len == 0) continue;
            double dist = (a * c.x + b * c.y + cc * c.z + d) / len;
            if (dist < -(double)radius * 1.001 - 1e-4 * (1 + fabs(d) / len)) return 0;
        }
    return 1;
}

