/* Culling, part 3: the inner face of the wall, from outside the tube.
 *
 * The wall with its two end rings closes a solid. Seen from an eye outside
 * it, the first surface a line of sight meets is where it enters the solid,
 * so the face it meets there is the outer one, nearer than any inner face
 * behind it; the only way in that is not through the outer face is through
 * an open end. So when
 *
 *   1. the eye is outside every chunk's bounding sphere, farther than the
 *      near plane reaches, so that the near plane cuts no wall open, and
 *   2. the eye lies on the inner side of every open end ring's plane (a
 *      line of sight crosses a plane once: from there it can only leave the
 *      tube through that end, never enter); an end closed by a cap
 *      (tg_chunk.capped, src/model/tube_caps.c) is no way in, the caps
 *      being drawn whole and their edges the end rings' own, so long as
 *      the near plane cuts no cap either (1, for the caps' spheres too),
 *
 * the faces turned away from the eye (GL's back-face culling, spec 2.14.1)
 * in chunks that wind one way seen from outside and do not fold
 * (tg_chunk.outward, found when the tube is built) can only lose the depth
 * test: culling them leaves every pixel as it was but, in the views
 * measured, a pixel or two where a line of sight grazes the silhouette
 * exactly (tests/test_culling.c). A chunk that folds, at a bend
 * tighter than the tube is wide, is drawn whole. From outside this halves
 * what set-up, lighting and the rasteriser are given, at full detail too
 * (28% of its frame time in the bench's right view, the same image there).
 * --inner-cull off draws every face, as the thesis and OpenGL would. */
#include <math.h>

#include "3dgen/scene.h"
#include "eye.h"
#include "lod.h"

/* How far from the eye the near plane's rectangle reaches (ctx's
 * perspective projection, column-major as glFrustum makes it); 0 if the
 * projection is not one. */
static double near_reach(const tg_context *ctx)
{
    const float *p = ctx->projection.m;
    if (p[11] != -1.0f || p[15] != 0.0f || p[0] == 0.0f || p[5] == 0.0f || !(p[10] - 1.0f != 0.0f)) return 0.0;
    double n = (double)p[14] / ((double)p[10] - 1.0);  /* p[14] = -2fn/(f-n), p[10] = -(f+n)/(f-n) */
    double x = (fabs((double)p[8]) + 1.0) / (double)p[0], y = (fabs((double)p[9]) + 1.0) / (double)p[5];
    return n > 0.0 ? n * sqrt(1.0 + x * x + y * y) : 0.0;
}

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* Is the eye on the inner side of the plane of the end ring whose first
 * vertex is `ring`, the next ring in starting at `next`? */
static int eye_behind_end(const tg_context *ctx, const tg_tube *t, size_t ring, size_t next, double radius)
{
    size_t n = (size_t)t->sides;
    double p0[3], p1[3], p2[3], q[3], a[3], b[3], normal[3];
    tg_eye_point(ctx, t, ring, p0);
    tg_eye_point(ctx, t, ring + n / 3, p1);
    tg_eye_point(ctx, t, ring + 2 * n / 3, p2);
    tg_eye_point(ctx, t, next, q);
    for (int k = 0; k < 3; k++) a[k] = p1[k] - p0[k], b[k] = p2[k] - p0[k];
    normal[0] = a[1] * b[2] - a[2] * b[1];
    normal[1] = a[2] * b[0] - a[0] * b[2];
    normal[2] = a[0] * b[1] - a[1] * b[0];
    double length = sqrt(dot3(normal, normal)), eye_side = -dot3(normal, p0), in_side = dot3(normal, q) - dot3(normal, p0);
    if (!(length > 0.0)) return 0;
    /* the eye at least a thousandth of the radius off the plane, on the side the tube goes on */
    return (eye_side > 0.0) == (in_side > 0.0) && in_side != 0.0 && fabs(eye_side) / length > 1e-3 * radius;
}

tg_cull_mode tg_inner_wall_cull(const tg_context *ctx, const tg_tube *t, int *way)
{
    *way = 0;
    /* Not in the wireframe stage, which shows every edge; with explain, slow
     * motion and the overdraw count as in the image they explain. */
    if (ctx->cull != TG_CULL_NONE || ctx->polygon_mode != TG_FILL || !ctx->depth_test || t->sides < 3) return TG_CULL_NONE;
    double reach = near_reach(ctx);
    if (!(reach > 0.0)) return TG_CULL_NONE;
    size_t n = (size_t)t->sides;
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (tg_chunk_is_marks(t, c)) continue;
        int wall = !tg_chunk_copied_whole(t, c);
        if (wall && (!c->lod_ok || (c->outward && *way && c->outward != *way))) return TG_CULL_NONE;
        if (c->outward) *way = c->outward;
        tg_vec3 e = tg_mat4_apply_point(&ctx->modelview, c->centre);
        double distance = sqrt((double)e.x * e.x + (double)e.y * e.y + (double)e.z * e.z);
        if (!(distance - c->radius > reach)) return TG_CULL_NONE;
        if (!wall) continue;  /* a cap or a junction's piece: the near plane cuts it no hole */
        size_t last = c->first_vertex + (size_t)c->segments * n;
        int closed = c->capped | c->joined;  /* a cap or a junction's piece closes the end */
        if (c->first_of_path && !(closed & 1) && !eye_behind_end(ctx, t, c->first_vertex, c->first_vertex + n, c->tube_radius))
            return TG_CULL_NONE;
        if (c->last_of_path && !(closed & 2) && !eye_behind_end(ctx, t, last, last - n, c->tube_radius)) return TG_CULL_NONE;
    }
    if (!*way) return TG_CULL_NONE;
    int outside_is_front = (*way > 0) == (ctx->front_ccw != 0);  /* way > 0: counter-clockwise from outside */
    return outside_is_front ? TG_CULL_BACK : TG_CULL_FRONT;
}
