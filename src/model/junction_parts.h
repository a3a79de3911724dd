/* The stages of the junction piece (junction.c runs them in order):
 * junction_shape.c, the blended implicit surface and the projection of a
 * point onto it along the ray from the centre; junction_hull.c, the convex
 * hull that gives the piece its first connectivity; junction_refine.c, the
 * splitting of long edges. Internal to src/model/. */
#ifndef TG_JUNCTION_PARTS_H
#define TG_JUNCTION_PARTS_H

#include <stddef.h>
#include <stdint.h>

#include "junction.h"

/* The ports and the sizes they set (junction_ports.c). */
typedef struct jports {
    const tg_junction_arm *arms;
    size_t arm_count;
    int sides;
    size_t count;      /* arms with a port */
    size_t *arm_of;    /* per port: its arm */
    double *radius;    /* per port: its ring's largest distance from its centre */
    double max_edge;   /* the piece's longest edge away from the ports */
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
} jshape;

/* The blended signed distance at a point, its gradient (unit, outward),
 * and the arm whose own tube is nearest. */
typedef struct jsample { double distance; dvec3 gradient; size_t arm; } jsample;

jsample tg_jshape_eval(const jshape *s, dvec3 p);
/* Moves p along the ray from the centre onto the surface: 0, or -1 when
 * the ray does not cross it once, outward (the surface is not star-shaped
 * about the centre there). */
int tg_jshape_project(const jshape *s, dvec3 p, dvec3 *on, jsample *at);
/* Moves p, near the surface, along the gradient onto it: 0, or -1. */
int tg_jshape_settle(const jshape *s, dvec3 p, dvec3 *on, jsample *at);

/* The convex hull of n points (n >= 4), as triangles counter-clockwise
 * seen from outside, in *tri (count * 3 indices, malloc'd). 0; -1 out of
 * memory; 1 when the points are flat or the hull could not be made
 * consistent. `scale` is the points' extent. */
int tg_jhull(const dvec3 *points, size_t n, double scale, uint32_t **tri, size_t *count);

/* A mesh being refined: positions, and triangles (indices into them). */
typedef struct jmesh {
    dvec3 *p;
    size_t vertex_count, vertex_cap;
    uint32_t *tri;
    size_t triangle_count, triangle_cap;
    uint16_t *ring;  /* per vertex: the port it belongs to, or NO_RING */
} jmesh;

#define TG_JUNCTION_NO_RING 0xffffu

int tg_jmesh_add_vertex(jmesh *m, dvec3 p, uint16_t ring);
int tg_jmesh_add_triangle(jmesh *m, uint32_t a, uint32_t b, uint32_t c);

/* Splits every edge longer than max_edge but those between two vertices
 * of one port (the ports' chords stay as they are), each new vertex
 * projected, until none is left. 0; -1 out of memory; 1 a projection
 * failed. */
int tg_jmesh_refine(jmesh *m, const jshape *s, double max_edge);

/* junction_flips.c: edges flipped toward a Delaunay mesh on the surface
 * (never a port's chord, never a fold). 0, or -1 out of memory. */
int tg_jmesh_flip(jmesh *m, dvec3 centre);

/* junction_fans.c: every coarse chord of a port (between its coarse
 * vertices: coarse[v] is port vertex v's place among them, -1 if it is not
 * one; port p's vertex k is mesh vertex p * sides + k) replaced by the fan
 * of the port's edges it spans, from the chord's triangle's third corner.
 * TG_JUNCTION_OK, TG_JUNCTION_NO_MEMORY, or TG_JUNCTION_PORTS_OVERLAP when
 * the chords are not each used once (the ports are not faces of the hull). */
int tg_jmesh_graft_ports(jmesh *m, int sides, size_t ports, const int32_t *coarse, const int32_t *coarse_count);

#endif
