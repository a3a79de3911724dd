/* What the scene's culling and level of detail share: the tube's vertices
 * as the eye sees them. */
#ifndef TG_SCENE_EYE_H
#define TG_SCENE_EYE_H

#include "3dgen/scene.h"

/* Vertex i of the tube in eye space (the eye at the origin). */
static inline void tg_eye_point(const tg_context *ctx, const tg_tube *t, size_t i, double out[3])
{
    const float *q = t->positions + 3 * i;
    tg_vec3 e = tg_mat4_apply_point(&ctx->modelview, tg_v3(q[0], q[1], q[2]));
    out[0] = e.x, out[1] = e.y, out[2] = e.z;
}

#endif
