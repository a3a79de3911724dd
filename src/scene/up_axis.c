/* The world's up axis (3dgen --up; 3dgen/scene.h). The thesis's cameras
 * take y as up: its external eyes stand along z (front, back) and x (left,
 * right), and its internal camera's up is (0, 1, 1). For a model whose up
 * is z or x, each camera is worked out in the thesis's frame and turned
 * into the world by a rotation that takes y to that axis:
 *   z up: world (x, y, z) = (-x', z', y'), a half turn about (0, 1, 1);
 *   x up: world (x, y, z) = (y', -x', z'), a quarter turn about z.
 * Both only swap and negate coordinates, so a turned camera is exact, and
 * with y up nothing changes: the thesis's images keep every bit. */
#include "3dgen/scene.h"

tg_vec3 tg_up_to_world(tg_up up, tg_vec3 v)
{
    switch (up) {
    case TG_UP_Z: return tg_v3(-v.x, v.z, v.y);
    case TG_UP_X: return tg_v3(v.y, -v.x, v.z);
    default: return v;
    }
}

tg_vec3 tg_up_from_world(tg_up up, tg_vec3 v)
{
    switch (up) {
    case TG_UP_Z: return tg_v3(-v.x, v.z, v.y);  /* its own inverse */
    case TG_UP_X: return tg_v3(-v.y, v.x, v.z);
    default: return v;
    }
}

/* A box's corners turned: each axis of the box is one of the world's, its
 * ends swapped where that axis is negated. */
tg_bounds tg_up_bounds_from_world(tg_up up, tg_bounds world)
{
    tg_vec3 a = tg_up_from_world(up, world.min), b = tg_up_from_world(up, world.max);
    tg_bounds t = {a, b};
    if (a.x > b.x) t.min.x = b.x, t.max.x = a.x;
    if (a.y > b.y) t.min.y = b.y, t.max.y = a.y;
    if (a.z > b.z) t.min.z = b.z, t.max.z = a.z;
    return t;
}
