/* Level of detail (thesis 6.2, future work): each chunk of the tube is drawn
 *
 *  - with as many ring sides as its size on screen needs, about one side
 *    per LOD_PIXELS pixels of circumference, from the full count down to a
 *    floor. With the eye inside the tube the wall has no silhouette, and
 *    LOD_PIXELS_INSIDE is coarser. make lod-sweep (the eye at some 120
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
 * No cracks: the side counts form a chain N, N/2, ... in which each divides
 * the one before (360, 180, 90, 45), so a coarse ring's vertices are some
 * of the fine ring's, the mesh's own vertices and normals are used as they
 * are, and a ring shared by two chunks takes the coarser of their counts,
 * the finer chunk stitching its first (or last) strip to it. Rings skipped
 * inside a chunk are seen by no other chunk, and its first and last rings
 * are always drawn, so skipping opens no crack either. At full detail
 * the indices are exactly the mesh's own, in the same order. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/scene.h"
#include "../render/internal.h"
#include "eye.h"

#define LOD_FLOOR 40  /* the chain ends at 45: fewer sides miss the specular highlight (shininess 10 to 24) */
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

/* The chain of side counts for n sides, finest first; returns its length. */
static int chain(int n, int levels[8])
{
    int count = 0;
    levels[count++] = n;
    while (count < 8) {
        int cur = levels[count - 1], next = 0;
        static const int factors[] = {2, 3, 5};
        for (int f = 0; f < 3 && !next; f++)
            if (cur % factors[f] == 0 && cur / factors[f] >= LOD_FLOOR) next = cur / factors[f];
        if (!next) break;
        levels[count++] = next;
    }
    return count;
}

/* How much of a chunk to draw: every side_step-th vertex of its rings, and
 * every ring_step-th ring (its first and last rings always). */
typedef struct { int side_step, ring_step; } detail;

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

static detail chunk_detail(const tg_context *ctx, const tg_tube *t, const tg_chunk *c, const int *levels, int nlevels,
                           double side_pixels)
{
    detail full = {1, 1};
    if (!c->lod_ok) return full;
    int sides = t->sides;
    double across;
    double px = pixels_per_unit(ctx, t, c, &across);
    if (px == 0) return full;
    double need = 2.0 * TG_PI * c->tube_radius * px / side_pixels;
    int level = levels[0];
    for (int i = 0; i < nlevels; i++)
        if (levels[i] >= need) level = levels[i];
    detail d = {sides / level, 1};
    /* Along the path: skip rings while the drawn ones stay close enough. */
    for (int level = 0; 2 * d.ring_step <= c->segments; level++) {
        double apart = 2 * d.ring_step * c->ring_spacing * px * across, stray = c->skip_offset[level] * px;
        int smooth = stray <= RING_STRAY && c->skip_turn[level] <= RING_TURN && c->skip_colour[level] * 255.0 <= RING_LEVELS;
        if (!((apart <= RING_PIXELS && stray <= RING_NEAR) || (smooth && apart <= RING_PIXELS_SMOOTH))) break;
        d.ring_step *= 2;
    }
    return d;
}

/* The frame's own mesh: the vertices each drawn chunk uses, copied side by
 * side (a coarse chunk uses every 8th vertex of every 2nd ring: reaching
 * them in the tube's arrays would cost a cache miss each, in the vertex
 * stage and again in triangle setup), and their triangles. Sized before the
 * first draw and never moved, as a batch keeps pointers into it until
 * tg_end_batch. */
typedef struct frame_mesh {
    const tg_mesh *tube;
    float *positions, *normals, *colors;
    uint32_t *indices;
    size_t vertices, triangles;  /* used so far */
    tg_mesh mesh;                /* the arrays, as a mesh to draw */
} frame_mesh;

/* Where a chunk's used rings begin in the frame mesh, and their steps. */
#define FAR_VERTICES 4096  /* the most a chunk's far-side marks cover (9 rings of 360 here) */
typedef struct strip_writer {
    frame_mesh *f;
    int n;                                  /* vertices of a full ring */
    size_t base[TG_CHUNK_SEGMENTS + 1];     /* first frame vertex of each used local ring */
    int step[TG_CHUNK_SEGMENTS + 1];        /* its side step */
    const unsigned char *far;               /* NULL, or per frame vertex from base[0] on: on the far side (far_side) */
} strip_writer;

/* Is a quad wholly on the far side, so that with the inner face culled
 * none of its triangles could be drawn? */
static int far_quad(const strip_writer *w, uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    const unsigned char *f = w->far;
    size_t o = w->base[0];
    return f && f[a - o] && f[b - o] && f[c - o] && f[d - o];
}

/* Side k (0 <= k <= n) of local ring `ring`, as a frame vertex. */
static uint32_t at(const strip_writer *w, int ring, int k) { return (uint32_t)(w->base[ring] + (size_t)((k == w->n ? 0 : k) / w->step[ring])); }

static void tri(strip_writer *w, uint32_t a, uint32_t b, uint32_t c)
{
    uint32_t *o = w->f->indices + 3 * w->f->triangles++;
    o[0] = a, o[1] = b, o[2] = c;
}

/* The strip between local rings r and q (q > r: the rings between are
 * skipped), with side steps sa and sb. Winding as the mesh's quads
 * (a, b, c), (a, c, d). */
static void strip(strip_writer *w, int r, int q, int sa, int sb)
{
    int n = w->n;
    if (sa == sb) {  /* the same as at() gives, counted instead of divided: the usual case */
        uint32_t count = (uint32_t)(n / sa), ra = (uint32_t)w->base[r], qa = (uint32_t)w->base[q];
        for (uint32_t j = 0; j < count; j++) {
            uint32_t j1 = j + 1 == count ? 0 : j + 1;
            uint32_t a = ra + j, b = ra + j1, c = qa + j1, d = qa + j;
            if (far_quad(w, a, b, c, d)) continue;
            tri(w, a, b, c);
            tri(w, a, c, d);
        }
    } else if (sa > sb) {  /* ring r coarse: fans from its vertices */
        for (int k = 0; k < n; k += sa) {
            uint32_t c0 = at(w, r, k), c1 = at(w, r, k + sa);
            tri(w, c0, c1, at(w, q, k + sa));
            for (int j = k; j < k + sa; j += sb) tri(w, c0, at(w, q, j + sb), at(w, q, j));
        }
    } else {               /* ring r+1 coarse */
        for (int k = 0; k < n; k += sb) {
            uint32_t d0 = at(w, q, k), d1 = at(w, q, k + sb);
            for (int j = k; j < k + sb; j += sa) tri(w, at(w, r, j), at(w, r, j + sa), d0);
            tri(w, at(w, r, k + sb), d1, d0);
        }
    }
}

static int max_int(int a, int b) { return a > b ? a : b; }

/* Drawing order: nearest chunk first, so that occlusion culling has walls
 * in the depth buffer to test the farther chunks against. The marks stay
 * last, as the thesis draws them after the wall. Ties go by index, so the
 * order is a function of the view alone. */
typedef struct { double distance; size_t index; } chunk_order;

/* The side steps of a chunk's first ring, its inner rings and its last
 * ring: the ends take the coarser of their own and the neighbour's. */
typedef struct { int first, inner, last, segments; } ring_steps;

static ring_steps steps_of(const tg_tube *t, size_t i, const detail *details)
{
    const tg_chunk *c = &t->chunks[i];
    int inner = details[i].side_step;
    ring_steps s = {c->first_of_path || i == 0 ? inner : max_int(inner, details[i - 1].side_step), inner,
                    c->last_of_path || i + 1 == t->chunk_count ? inner : max_int(inner, details[i + 1].side_step), c->segments};
    return s;
}

/* The side step of local ring r. */
static int step_at(const ring_steps *s, int r) { return r == 0 ? s->first : (r == s->segments ? s->last : s->inner); }

/* The local rings drawn (0, ring_step, 2 ring_step, ..., segments). */
static int next_ring(const tg_chunk *c, detail d, int r) { return r + d.ring_step < c->segments ? r + d.ring_step : c->segments; }

/* Vertices and triangles chunk i adds to the frame mesh. */
static void chunk_size(const tg_tube *t, size_t i, const detail *details, size_t *vertices, size_t *triangles)
{
    const tg_chunk *c = &t->chunks[i];
    int n = t->sides;
    ring_steps s = steps_of(t, i, details);
    *vertices = (size_t)(n / s.first), *triangles = 0;
    for (int r = 0; r < c->segments; r = next_ring(c, details[i], r)) {
        int q = next_ring(c, details[i], r);
        *vertices += (size_t)(n / step_at(&s, q));
        *triangles += (size_t)(n / step_at(&s, r) + n / step_at(&s, q));
    }
}

/* A chunk's copy, made when its batch is drawn (tg_draw_mesh_part_filled):
 * the chunks of a batch are copied side by side on the executor's threads,
 * each into the room draw_chunk set aside for it. */
typedef struct chunk_copy {
    size_t chunk, v0, t0;
    int inner_culled;    /* drawn with the inner face culled (inner_wall.c) */
} chunk_copy;

typedef struct copy_list {
    const tg_tube *t;
    const detail *details;
    frame_mesh *f;
    chunk_copy *copies;  /* one per chunk drawn, in order */
    size_t count;
    double eye[3];       /* in the tube's coordinates */
    int reference;       /* the reference path: the far side's quads kept (far_side) */
} copy_list;

/* A wall vertex surely on the far side of the tube from the eye: its
 * outward normal turned from the eye by over FAR_MARGIN (the cosine; some
 * 14 degrees past the silhouette). A quad of four such vertices faces away
 * by more than the few degrees its sides turn, in window space too (the
 * eye on the inner side of its plane), so where the inner face is culled
 * none of its triangles is drawn: leaving them out of the frame mesh
 * spares their set-up, and no pixel changes. */
#define FAR_MARGIN 0.25
static int far_side(const double eye[3], const float *p, const float *n)
{
    double d[3] = {eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]};
    double facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2], d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double n2 = (double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2];
    return facing < 0.0 && facing * facing > FAR_MARGIN * FAR_MARGIN * d2 * n2;
}

/* The used vertices of local ring r, from the tube's copy of every
 * step-th vertex if it has one (read in order), to frame vertex `to`. */
static void copy_ring(const frame_mesh *f, const tg_tube *t, const tg_chunk *c, int r, int step, size_t to)
{
    size_t n = (size_t)t->sides, first = c->first_vertex + (size_t)r * n;  /* a multiple of n, so of step */
    const float *positions = f->tube->positions, *normals = f->tube->normals;
    size_t from = first, stride = (size_t)step;
    for (int j = 0; j < 2; j++)
        if (t->coarse_positions[j] && step == t->coarse_step[j])
            positions = t->coarse_positions[j], normals = t->coarse_normals[j], from = first / (size_t)step, stride = 1;
    /* A ring has one colour (lod_ok: ring colours): read once, not once a vertex. */
    const float *ring_color = f->colors ? f->tube->colors + 4 * first : NULL;
    for (size_t k = 0; k < n; k += (size_t)step, from += stride, to++) {
        memcpy(f->positions + 3 * to, positions + 3 * from, 3 * sizeof(float));
        if (f->normals) memcpy(f->normals + 3 * to, normals + 3 * from, 3 * sizeof(float));
        if (ring_color) memcpy(f->colors + 4 * to, ring_color, 4 * sizeof(float));
    }
}

/* Copies the used vertices of a chunk into its room in the frame mesh and
 * writes its triangles there (a tg_fill: any thread, any order); returns
 * how many (those wholly on the far side left out where the inner face is
 * culled). */
static size_t copy_chunk(void *data, size_t job)
{
    const copy_list *l = data;
    const chunk_copy *cc = &l->copies[job];
    const tg_tube *t = l->t;
    const tg_chunk *c = &t->chunks[cc->chunk];
    int n = t->sides;
    ring_steps s = steps_of(t, cc->chunk, l->details);
    frame_mesh room = *l->f;  /* its counters at the chunk's room: this task's alone */
    room.vertices = cc->v0, room.triangles = cc->t0;
    strip_writer w = {&room, n, {0}, {0}, NULL};
    const detail d = l->details[cc->chunk];
    for (int r = 0;; r = next_ring(c, d, r)) {
        int step = step_at(&s, r);
        w.base[r] = room.vertices, w.step[r] = step;
        copy_ring(&room, t, c, r, step, room.vertices);
        room.vertices += (size_t)(n / step);
        if (r == c->segments) break;
    }
    unsigned char far[FAR_VERTICES];
    size_t used = room.vertices - cc->v0;
    if (cc->inner_culled && used <= FAR_VERTICES && room.normals && !l->reference) {
        for (size_t v = 0; v < used; v++)
            far[v] = (unsigned char)far_side(l->eye, room.positions + 3 * (cc->v0 + v), room.normals + 3 * (cc->v0 + v));
        w.far = far;
    }
    for (int r = 0; r < c->segments; r = next_ring(c, d, r)) {
        int q = next_ring(c, d, r);
        strip(&w, r, q, step_at(&s, r), step_at(&s, q));
    }
    return room.triangles - cc->t0;
}

/* Sets room aside in the frame mesh for chunk i and draws it, the copy
 * being made when the batch is (copy_chunk). */
static int draw_chunk(tg_context *ctx, size_t i, int inner_culled, copy_list *l)
{
    size_t vertices, triangles;
    chunk_size(l->t, i, l->details, &vertices, &triangles);
    frame_mesh *f = l->f;
    size_t job = l->count++;
    l->copies[job] = (chunk_copy){i, f->vertices, f->triangles, inner_culled};
    f->vertices += vertices, f->triangles += triangles;
    tg_fill fill = {copy_chunk, l, job};
    return tg_draw_mesh_part_filled(ctx, &f->mesh, l->copies[job].v0, vertices, l->copies[job].t0, triangles, fill);
}

/* The marks' chunk (after the wall): a few thousand small quads with
 * their own vertices, copied into the frame mesh as they are. Drawing them
 * from the tube's arrays instead would size the vertex cache for the whole
 * tube, their vertices being its last. */
static int copied_whole(const tg_tube *t, const tg_chunk *c) { return c->first_triangle >= t->wall_triangles; }

static int draw_copied(tg_context *ctx, const tg_tube *t, const tg_chunk *c, frame_mesh *f)
{
    size_t v0 = f->vertices, t0 = f->triangles, n = c->vertex_count;
    memcpy(f->positions + 3 * v0, t->mesh.positions + 3 * c->first_vertex, 3 * n * sizeof(float));
    if (f->normals) memcpy(f->normals + 3 * v0, t->mesh.normals + 3 * c->first_vertex, 3 * n * sizeof(float));
    if (f->colors) memcpy(f->colors + 4 * v0, t->mesh.colors + 4 * c->first_vertex, 4 * n * sizeof(float));
    const uint32_t *from = t->mesh.indices + 3 * c->first_triangle;
    for (size_t i = 0; i < 3 * c->triangle_count; i++)
        f->indices[3 * t0 + i] = (uint32_t)(from[i] - c->first_vertex + v0);
    f->vertices += n, f->triangles += c->triangle_count;
    return tg_draw_mesh_part(ctx, &f->mesh, v0, n, t0, c->triangle_count);
}

/* ---- full detail: the far side left out ----
 *
 * Where the inner face is culled, a quad whose four corners are all turned
 * away from the eye (turned_away) cannot show, as with the level of
 * detail's far_side; at full detail the renderer is told to leave such
 * quads out of a grid chunk (tg_draw_grid_part_bounded), one arc of sides
 * for all its rings, and transforms only the ring vertices other quads
 * use: from outside 27-42% of the wall in the bench's views. The margin is
 * FULL_FAR_MARGIN, some 6 degrees past the silhouette, not the level of
 * detail's 14: at full detail a quad's sides turn by about a degree, and
 * its faces lie that close to its vertices' normals. Even a tiny far-side
 * triangle that snapping to the subpixel grid turned front-facing could
 * not show: the eye is on the inner side of its plane, by some 5 degrees
 * and more, so every line of sight to it crossed the wall's outer face
 * nearer the eye first (inner_wall.c's conditions: not through an open
 * end), well in front of it, and that face is drawn. Over 192 outside
 * views (500x500, 300x300 and 1000x1000, spun and zoomed) no pixel
 * changed.
 *
 * The arc is found from every FAR_STEP-th vertex of each ring (the tube's
 * copy of them, read in order), not from all of them: between two
 * neighbouring vertices of a ring the cosine turned_away tests changes by at
 * most L = |n' - n| + 2 |p' - p| / |eye - p| (unit normals n, n'; the unit
 * vector towards the eye turns by at most twice the step over the
 * distance), which the chunk bounds (side_turn, side_step and its bounding
 * sphere). Every vertex lies within FAR_STEP / 2 sides of a sample, so two
 * neighbouring samples whose cosines are below -(FULL_FAR_MARGIN + FAR_STEP / 2
 * * L) vouch for every vertex between them. */
#define FAR_STEP 8
#define FAR_MAX_SAMPLES 128
#define FULL_FAR_MARGIN 0.1

/* Is vertex (p, n), n not 0, turned from the eye by a cosine below -margin? */
static int turned_away(const double eye[3], const float *p, const float *n, double margin)
{
    double d[3] = {eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]};
    double facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2], d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double n2 = (double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2];
    return (facing < 0.0) & (facing * facing > margin * margin * d2 * n2);  /* no branch: samples in a row */
}

/* The longest run of set flags round a circle of m; its first index in *first. */
static size_t longest_run(const unsigned char *flags, size_t m, size_t *first)
{
    size_t best = 0, run = 0;
    *first = 0;
    for (size_t i = 0; i < 2 * m; i++) {  /* twice round, for a run through the end */
        run = flags[i < m ? i : i - m] ? run + 1 : 0;
        if (run > best && run <= m) best = run, *first = i + 1 - run < m ? i + 1 - run : i + 1 - run - m;
    }
    return best;
}

/* The quads of grid chunk c wholly on the far side from `eye` (the tube's
 * coordinates), as one arc; count 0 when none can be vouched for. */
static tg_quad_arc far_arc(const tg_tube *t, const tg_chunk *c, const double eye[3])
{
    tg_quad_arc none = {0, 0};
    size_t n = (size_t)t->sides, m = n / FAR_STEP;
    if (t->coarse_step[1] != FAR_STEP || !t->coarse_positions[1] || m > FAR_MAX_SAMPLES || m < 3) return none;
    double to_centre[3] = {eye[0] - c->centre.x, eye[1] - c->centre.y, eye[2] - c->centre.z};
    double reach = sqrt(to_centre[0] * to_centre[0] + to_centre[1] * to_centre[1] + to_centre[2] * to_centre[2]) - c->radius;
    if (!(reach > 0.0)) return none;
    double L = (double)c->side_turn * 1.0001 + 1e-5 + 2.0 * c->side_step / reach;  /* 1e-5: normals are unit to float rounding */
    double margin = FULL_FAR_MARGIN + FAR_STEP / 2 * L;
    if (!(margin < 0.9)) return none;
    unsigned char far[FAR_MAX_SAMPLES], here[FAR_MAX_SAMPLES + 1];
    memset(far, 1, m);
    size_t left = m;  /* samples intervals still far */
    for (int r = 0; r <= c->segments && left; r++) {
        size_t first = (c->first_vertex + (size_t)r * n) / FAR_STEP;  /* a multiple of n, so of the step */
        const float *p = t->coarse_positions[1] + 3 * first, *nm = t->coarse_normals[1] + 3 * first;
        for (size_t j = 0, before = m - 1; j < m; before = j++)  /* the samples that still bound a far interval */
            here[j] = (unsigned char)(turned_away(eye, p + 3 * j, nm + 3 * j, margin) & (far[j] | far[before]));
        here[m] = here[0];
        left = 0;
        for (size_t j = 0; j < m; j++) far[j] &= here[j] & here[j + 1], left += far[j];  /* samples j and j + 1 */
    }
    size_t from, run = longest_run(far, m, &from);
    if (run == m) run = m - 1;  /* all turned away: any arc will do, but one that leaves a quad */
    return run ? (tg_quad_arc){from * FAR_STEP, run * FAR_STEP} : none;
}

/* A chunk of the wall whose rings share their vertices (lod_ok): its
 * triangles are the strips between its rings in the order
 * tg_draw_grid_part draws them (tube.c), so at full detail the renderer
 * need not read its indices. */
static int is_grid(const tg_tube *t, const tg_chunk *c)
{
    size_t n = (size_t)t->sides, rings = (size_t)c->segments + 1;
    return c->lod_ok && !copied_whole(t, c) && c->vertex_count == rings * n && c->triangle_count == 2 * n * (rings - 1);
}

/* Room in the frame mesh for every chunk that may be drawn, in the
 * context's caller scratch: kept from frame to frame, so that a frame does
 * not pay for fresh pages. */
static int frame_mesh_init(frame_mesh *f, tg_context *ctx, const tg_tube *t, const detail *details, const chunk_order *order,
                           size_t n)
{
    size_t vertices = 0, triangles = 0;
    for (size_t k = 0; k < n; k++) {
        size_t v, tr;
        const tg_chunk *c = &t->chunks[order[k].index];
        if (c->lod_ok) chunk_size(t, order[k].index, details, &v, &tr);
        else if (copied_whole(t, c)) v = c->vertex_count, tr = c->triangle_count;
        else continue;
        vertices += v, triangles += tr;
    }
    memset(f, 0, sizeof *f);
    f->tube = &t->mesh;
    size_t per_vertex = (3 + (t->mesh.normals ? 3 : 0) + (t->mesh.colors ? 4 : 0)) * sizeof(float);
    size_t need = vertices * per_vertex + triangles * 3 * sizeof(uint32_t) + 1;
    tg_scratch *s = tg_caller_scratch(ctx);
    if (!s || tg_scratch_reserve(s, &ctx->allocator, need) != 0) return -1;
    float *next = s->data;
    f->positions = next, next += 3 * vertices;
    if (t->mesh.normals) f->normals = next, next += 3 * vertices;
    if (t->mesh.colors) f->colors = next, next += 4 * vertices;
    f->indices = (uint32_t *)next;  /* floats and uint32_t are both 4 bytes, 4-aligned */
    f->mesh = (tg_mesh){vertices, f->positions, f->normals, f->colors, triangles, f->indices};
    return 0;
}

static int nearer_first(const void *pa, const void *pb)
{
    const chunk_order *a = pa, *b = pb;
    if (a->distance != b->distance) return a->distance < b->distance ? -1 : 1;
    return a->index < b->index ? -1 : (a->index > b->index);
}

static size_t visible_in_order(const tg_context *ctx, const tg_tube *t, chunk_order *order, size_t *wall_chunks)
{
    size_t n = 0, walls;
    for (size_t i = 0; i < t->chunk_count; i++) {
        const tg_chunk *c = &t->chunks[i];
        if (c->first_triangle >= t->wall_triangles || !tg_sphere_visible(ctx, c->centre, c->radius)) continue;
        if (c->repeats && ctx->depth_test && ctx->depth_write) continue;  /* hidden by the chunk it repeats */
        tg_vec3 e = tg_mat4_apply_point(&ctx->modelview, c->centre);
        order[n++] = (chunk_order){sqrt((double)e.x * e.x + (double)e.y * e.y + (double)e.z * e.z) - c->radius, i};
    }
    walls = n;
    *wall_chunks = walls;
    qsort(order, walls, sizeof *order, nearer_first);
    for (size_t i = 0; i < t->chunk_count; i++)
        if (t->chunks[i].first_triangle >= t->wall_triangles && tg_sphere_visible(ctx, t->chunks[i].centre, t->chunks[i].radius))
            order[n++] = (chunk_order){0, i};
    return n;
}

/* The eye in the tube's coordinates: -A^-1 t for the modelview's linear
 * part A and translation t, with A^-1 the transpose of the normal matrix
 * (A^-1 transposed). */
static void eye_in_tube(const tg_context *ctx, double eye[3])
{
    tg_mat4 nm = tg_normal_matrix(&ctx->modelview);
    const float *e = nm.m, *m = ctx->modelview.m;
    for (int i = 0; i < 3; i++) eye[i] = -((double)e[4 * i] * m[12] + (double)e[4 * i + 1] * m[13] + (double)e[4 * i + 2] * m[14]);
}

/* Full detail with the inner face culled: the far arcs of the wall chunks
 * order[0, walls) that are grids with the inner face culled (the others'
 * count 0), FAR_TASK chunks a task on the executor's threads. */
#define FAR_TASK 16
typedef struct far_job {
    const tg_tube *t;
    const chunk_order *order;
    size_t walls;
    int way;
    const double *eye;
    tg_quad_arc *arcs;
} far_job;

static void far_arcs_task(void *data, size_t task)
{
    const far_job *job = data;
    size_t end = (task + 1) * FAR_TASK < job->walls ? (task + 1) * FAR_TASK : job->walls;
    for (size_t k = task * FAR_TASK; k < end; k++) {
        const tg_chunk *c = &job->t->chunks[job->order[k].index];
        job->arcs[k] = c->outward == job->way && is_grid(job->t, c) ? far_arc(job->t, c, job->eye) : (tg_quad_arc){0, 0};
    }
}

int tg_render_chunks(tg_context *ctx, const tg_tube *t, int lod, int inside, int inner_cull)
{
    double side_pixels = inside ? LOD_PIXELS_INSIDE : LOD_PIXELS;
    int levels[8], nlevels = chain(t->sides, levels);
    size_t slots = t->chunk_count ? t->chunk_count : 1;
    detail *details = malloc(slots * sizeof *details);
    chunk_order *order = malloc(slots * sizeof *order);
    chunk_copy *copies = malloc(slots * sizeof *copies);
    tg_quad_arc *arcs = lod ? NULL : malloc(slots * sizeof *arcs);  /* full detail: the far sides left out */
    frame_mesh f = {0};
    int rc = details && order && copies && (lod || arcs) ? 0 : -1;
    size_t n = 0, walls = 0;
    /* The reference path draws every chunk in view, and all of each: what
     * the fast path leaves out (chunks hidden by the occlusion summary, the
     * far side's quads) it draws, for the depth test and culling to
     * reject. The level of detail (which rings and sides) and the frustum
     * test stay: they choose what is drawn, not how. */
    const int reference = ctx->pipeline == TG_PIPELINE_REFERENCE;
    if (rc == 0) {
        for (size_t i = 0; i < t->chunk_count; i++)
            details[i] = lod ? chunk_detail(ctx, t, &t->chunks[i], levels, nlevels, side_pixels) : (detail){1, 1};
        n = visible_in_order(ctx, t, order, &walls);
        if (lod) rc = frame_mesh_init(&f, ctx, t, details, order, n);
    }
    if (rc == 0) {
        /* Occlusion summaries: after every batch drawn (it costs no extra
         * flush) and, from inside, where the walls of the next bend soon hide
         * the rest, also after 4, 8, 16, ... chunks. From outside those extra
         * flushes cost 8-12% at 500x500 and hid no chunk there (at 1920x1080
         * the front and back views hide as many with the batches' summaries
         * alone). */
        size_t next_refresh = inside ? 4 : SIZE_MAX, seen = tg_batches_drawn(ctx);
        if (!reference) tg_occlusion_begin(ctx);
        /* From outside, with the level of detail, the wall's inner face is
         * not drawn where it could only be hidden (inner_wall.c); the marks
         * keep the caller's culling. */
        const tg_cull_mode own_cull = ctx->cull;
        int way = 0;
        tg_cull_mode wall_cull = inner_cull ? tg_inner_wall_cull(ctx, t, &way) : TG_CULL_NONE;
        copy_list copy = {t, details, &f, copies, 0, {0, 0, 0}, reference};
        eye_in_tube(ctx, copy.eye);
        if (arcs && wall_cull != TG_CULL_NONE && !reference) {
            far_job job = {t, order, walls, way, copy.eye, arcs};
            tg_executor_run(&ctx->executor, (walls + FAR_TASK - 1) / FAR_TASK, far_arcs_task, &job);
        }
        if (!reference) tg_begin_batch(ctx);
        for (size_t k = 0; k < n && rc == 0; k++) {
            const tg_chunk *c = &t->chunks[order[k].index];
            int inner_culled = wall_cull != TG_CULL_NONE && k < walls && c->outward == way;
            ctx->cull = inner_culled ? wall_cull : own_cull;
            if (!reference) {
                if (k == next_refresh) {
                    tg_occlusion_refresh(ctx);
                    next_refresh *= 2;
                } else if (tg_batches_drawn(ctx) != seen) {
                    tg_occlusion_summarise(ctx);
                }
                seen = tg_batches_drawn(ctx);
                if (tg_sphere_occluded(ctx, c->centre, c->radius)) continue;
            }
            if (lod && c->lod_ok) rc = draw_chunk(ctx, order[k].index, inner_culled, &copy);
            else if (lod && copied_whole(t, c)) rc = draw_copied(ctx, t, c, &f);
            else if (is_grid(t, c))
                rc = tg_draw_grid_part_bounded(ctx, &t->mesh, c->first_vertex, t->sides, (size_t)c->segments + 1,
                                               c->first_triangle, c->centre, c->radius,
                                               inner_culled && !reference ? arcs[k] : (tg_quad_arc){0, 0});
            else rc = tg_draw_mesh_part(ctx, &t->mesh, c->first_vertex, c->vertex_count, c->first_triangle, c->triangle_count);
        }
        ctx->cull = own_cull;
        tg_end_batch(ctx);  /* before the frame mesh and the copy list go */
    }
    free(details);
    free(order);
    free(copies);
    free(arcs);
    return rc;
}
