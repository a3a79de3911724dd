/* Level of detail (thesis 6.2, future work): how much of each chunk of the
 * tube is drawn:
 *
 *  - with as many ring sides as its size on screen needs, about one side
 *    per LOD_PIXELS pixels of circumference, from the full count down to a
 *    floor (lower for tubes under THIN_PIXELS across). With the eye
 *    inside the tube the wall has no silhouette, and LOD_PIXELS_INSIDE is
 *    coarser. make lod-sweep (the eye at some 120
 *    places along the path, looking round in steps of 60 degrees, level
 *    and 60 up and down) finds at most 0.45% of pixels more than 2 levels
 *    off in 2250 views of digestive, 0.89% of digestive-3d, 0.81% of
 *    model2 and 0.18% of model3; at 16 pixels 0.32, 0.63, 0.77 and 0.18%,
 *    with the middle of the path 7-11% slower; at 20 one view of model2
 *    is 2.35% off. Sampled more finely, one view of digestive-3d looking
 *    up into a highlight near the eye is 1.04% off (1.02% at 16);
 *  - with as many of its rings as keep them about RING_PIXELS apart on
 *    screen (from outside, the digestive model's 2733 rings are much closer
 *    than a pixel), or farther where the tube between them is smooth.
 *
 * The bench measures what this costs: under 1% of pixels differ from full
 * detail by more than 2 levels.
 *
 * How the chunks are drawn at that detail without cracks: lod_mesh.c. */
#include <math.h>

#include "eye.h"
#include "lod.h"

#define LOD_FLOOR 40  /* the chain ends at 45: fewer sides miss the specular highlight (shininess 10 to 24) */
/* A tube under THIN_PIXELS across on screen shows no highlight to miss,
 * nor any shading across it: its chain goes on down to THIN_FLOOR sides
 * (360: 45, 15, 5; 120: 60, 30, 15, 5), as many as its circumference
 * needs. A neuron seen whole is hundreds of such tubes, which at 60 sides
 * are 120 triangles a ring for a pixel or two across (docs/performance.md).
 * Under 4 pixels, data/neuron.swc's external views were 0.64% of pixels
 * more than 2 levels off full detail (0.05% with the floor alone); under
 * 2 pixels, 0.19%. */
#define THIN_PIXELS 2.0
#define THIN_FLOOR 5
#define LOD_PIXELS 1.0         /* screen pixels per ring side */
#define LOD_PIXELS_INSIDE 18.0 /* the same with the eye inside the tube */
/* Rings skipped (tg_chunk.skip_*): about RING_PIXELS apart on screen where
 * the skipped rings stray from the strips drawn instead by under
 * RING_NEAR pixels, and RING_PIXELS_SMOOTH apart where the tube is smooth
 * there: under RING_STRAY pixels, RING_TURN in normal, RING_LEVELS in
 * colour. From outside, the colon's folds keep their rings and the smooth
 * small intestine loses more: a quarter fewer triangles in the digestive
 * model's side views, and fewer pixels off (0.74% against 0.76%). */
#define RING_PIXELS 2.0
#define RING_NEAR 0.5
#define RING_PIXELS_SMOOTH 4.0
#define RING_STRAY 0.1
#define RING_TURN 0.02
#define RING_LEVELS 1.0

/* The chain of side counts for n sides, finest first, each dividing the
 * one before, down to THIN_FLOOR; returns its length. A factor of 2 is
 * tried first, so the chain down to LOD_FLOOR is a prefix of this one. */
static int chain(int n, int levels[8])
{
    int count = 0;
    levels[count++] = n;
    while (count < 8) {
        int cur = levels[count - 1], next = 0;
        static const int factors[] = {2, 3, 5};
        for (int f = 0; f < 3 && !next; f++)
            if (cur % factors[f] == 0 && cur / factors[f] >= THIN_FLOOR) next = cur / factors[f];
        if (!next) break;
        levels[count++] = next;
    }
    return count;
}

/* With the eye inside a chunk's sphere: how near its wall can come to the
 * eye, at least, from its rings (each ring's smaller radius less the eye's
 * distance from the ring's axis); 0 if the eye is not inside every ring's
 * cylinder. Vertices k and k + n/2 of a ring end a diameter. */
static double wall_distance_inside(const tg_context *ctx, const tg_tube *t, const tg_chunk *c)
{
    size_t n = (size_t)t->sides;
    double nearest = INFINITY;
    for (int r = 0; r <= c->segments; r++) {
        size_t v = c->first_vertex + (size_t)r * n;
        double a[3], b[3], q[3], centre[3], u[3], w[3], axis[3], to_eye[3];
        tg_eye_point(ctx, t, v, a);
        tg_eye_point(ctx, t, v + n / 2, b);
        tg_eye_point(ctx, t, v + n / 4, q);
        for (int k = 0; k < 3; k++) centre[k] = (a[k] + b[k]) / 2, u[k] = a[k] - centre[k], w[k] = q[k] - centre[k], to_eye[k] = -centre[k];
        axis[0] = u[1] * w[2] - u[2] * w[1], axis[1] = u[2] * w[0] - u[0] * w[2], axis[2] = u[0] * w[1] - u[1] * w[0];
        double alen = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        if (!(alen > 0)) return 0;
        double h = (to_eye[0] * axis[0] + to_eye[1] * axis[1] + to_eye[2] * axis[2]) / alen, e2 = 0;
        for (int k = 0; k < 3; k++) e2 += to_eye[k] * to_eye[k];
        double off_axis = sqrt(e2 - h * h > 0 ? e2 - h * h : 0);
        double radius = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), radius2 = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        double room = (radius < radius2 ? radius : radius2) - off_axis;
        if (!(room > 0)) return 0;
        nearest = room < nearest ? room : nearest;
    }
    return nearest;
}

/* Screen pixels per unit of length at the chunk's nearest point; 0 when
 * that is not known (full detail): the eye in or at the chunk's sphere,
 * unless it is inside the tube there, when the wall is at least
 * wall_distance_inside away. *across: how much of a step along the
 * chunk's axis shows on screen at most (the sine of the angle between the
 * axis and a line of sight to the wall): looking down a straight tube from
 * inside, rings far ahead crowd together. */
static double pixels_per_unit(const tg_context *ctx, const tg_tube *t, const tg_chunk *c, double *across)
{
    tg_vec3 e = tg_mat4_apply_point(&ctx->modelview, c->centre);
    double r = sqrt((double)e.x * e.x + (double)e.y * e.y + (double)e.z * e.z), d = r - c->radius;
    *across = 1.0;
    if (d <= 1e-6) d = wall_distance_inside(ctx, t, c);
    if (d <= 1e-6) return 0;
    tg_vec4 a4 = tg_mat4_apply(&ctx->modelview, (tg_vec4){c->axis.x, c->axis.y, c->axis.z, 0.0f});
    double ax = a4.x, ay = a4.y, az = a4.z, alen = sqrt(ax * ax + ay * ay + az * az);
    if (alen > 0) {  /* |ray x axis| / (|ray| |axis|), plus the wall's offset from the axis as seen from d */
        double cx = e.y * az - e.z * ay, cy = e.z * ax - e.x * az, cz = e.x * ay - e.y * ax;
        double s = sqrt(cx * cx + cy * cy + cz * cz) / (r * alen) + (c->tube_radius + c->radius) / d;
        *across = s < 1.0 ? s : 1.0;
    }
    return ctx->viewport.height * 0.5 * fabs(ctx->projection.m[5]) / d;
}

static lod_detail chunk_detail(const tg_context *ctx, const tg_tube *t, const tg_chunk *c, const int *levels, int nlevels,
                               int wide, double side_pixels)
{
    lod_detail full = {1, 1};
    if (!c->lod_ok) return full;
    int sides = t->sides;
    double across;
    double px = pixels_per_unit(ctx, t, c, &across);
    if (px == 0) return full;
    double need = 2.0 * TG_PI * c->tube_radius * px / side_pixels;
    int level = levels[0], usable = 2.0 * c->tube_radius * px < THIN_PIXELS ? nlevels : wide;
    for (int i = 0; i < usable; i++)
        if (levels[i] >= need) level = levels[i];
    lod_detail d = {sides / level, 1};
    /* Along the path: skip rings while the drawn ones stay close enough. */
    for (int level = 0; 2 * d.ring_step <= c->segments; level++) {
        double apart = 2 * d.ring_step * c->ring_spacing * px * across, stray = c->skip_offset[level] * px;
        int smooth = stray <= RING_STRAY && c->skip_turn[level] <= RING_TURN && c->skip_colour[level] * 255.0 <= RING_LEVELS;
        if (!((apart <= RING_PIXELS && stray <= RING_NEAR) || (smooth && apart <= RING_PIXELS_SMOOTH))) break;
        d.ring_step *= 2;
    }
    return d;
}

void tg_lod_details(const tg_context *ctx, const tg_tube *t, int lod, int inside, lod_detail *details)
{
    double side_pixels = inside ? LOD_PIXELS_INSIDE : LOD_PIXELS;
    int levels[8], nlevels = chain(t->sides, levels), wide = 1;  /* wide: the levels down to the floor */
    while (wide < nlevels && levels[wide] >= LOD_FLOOR) wide++;
    for (size_t i = 0; i < t->chunk_count; i++)
        details[i] = lod ? chunk_detail(ctx, t, &t->chunks[i], levels, nlevels, wide, side_pixels) : (lod_detail){1, 1};
}
