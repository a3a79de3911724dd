/* The stages of the junction piece (junction.c runs them in order):
 * junction_ports.c, the ports checked and measured; junction_sphere.c,
 * the directions the piece is built on; junction_hull.c, their convex hull,
 * which gives the piece its connectivity; junction_shape.c, the blended
 * surface the directions are carried out onto. Internal to src/model/. */
#ifndef TG_JUNCTION_PARTS_H
#define TG_JUNCTION_PARTS_H

#include <stddef.h>
#include <stdint.h>

#include "junction.h"

/* The ports and the junction's size (junction_ports.c). */
typedef struct jports {
    const tg_junction_arm *arms;
    size_t arm_count;
    int sides;
    size_t count;      /* arms with a port */
    size_t *arm_of;    /* per port: its arm */
    double scale;      /* the largest distance of any point of the arms from the centre */
} jports;

/* Checks the arguments and measures the ports: TG_JUNCTION_OK,
 * TG_JUNCTION_BAD_INPUT or TG_JUNCTION_NO_MEMORY. */
int tg_jports_measure(dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides,
                      jports *out);
/* 1 when some port's plane has another port's vertex, another arm's
 * inner shape or the centre's ball on or in front of it; else 0. */
int tg_jports_overlap(const jports *j, dvec3 centre, double centre_radius);
/* How far in front of port i's plane p is (negative: behind). */
double tg_jport_height(const jports *j, size_t i, dvec3 p);
void tg_jports_free(jports *j);

/* The blend of two shapes is as wide as this fraction of the smaller's
 * radius: wide enough to round the crotch, narrow enough that a port,
 * placed where the arms no longer overlap, sees its own tube alone. */
#define TG_JUNCTION_BLEND 0.25

typedef struct jshape {
    dvec3 centre;
    double centre_radius;
    const tg_junction_arm *arms;
    size_t arm_count;
    double reach;      /* no point of the piece is farther from the centre */
    double tolerance;  /* of the projection, in distance */
    double inner;      /* the ball about the centre every arm starting there holds (0: none) */
} jshape;

/* The blended signed distance at a point, its gradient (unit, outward),
 * and the arm whose own tube is nearest. */
typedef struct jsample { double distance; dvec3 gradient; size_t arm; } jsample;

jsample tg_jshape_eval(const jshape *s, dvec3 p);
/* Moves p along the ray from the centre onto the surface: 0, or -1 when
 * the ray does not cross it once, outward (the surface is not star-shaped
 * about the centre there). */
int tg_jshape_project(const jshape *s, dvec3 p, dvec3 *on, jsample *at);

/* The convex hull of n points (n >= 4), as triangles counter-clockwise
 * seen from outside, in *tri (count * 3 indices, malloc'd). 0; -1 out of
 * memory; 1 when the points are flat or the hull could not be made
 * consistent. `scale` is the points' extent. */
int tg_jhull(const dvec3 *points, size_t n, double scale, uint32_t **tri, size_t *count);

/* junction_sphere.c: the directions the piece is built on. A port's cone:
 * its axis (unit, from the centre), the cosine of its half angle (the
 * ring's farthest direction from the axis), the ring's side step as an
 * angle, and how far out its collars reach (an angle, once laid). */
typedef struct jcone { dvec3 axis; double cos_half, step, collar; } jcone;

void tg_jcones_measure(const jports *j, dvec3 centre, jcone *cones);
/* Room for the extra directions, and the directions themselves (the
 * collars, then the coarse spread): how many, at most room. */
size_t tg_jsphere_room(const jports *j);
size_t tg_jsphere_extra(jcone *cones, const jports *j, dvec3 *out, size_t room);

#endif
