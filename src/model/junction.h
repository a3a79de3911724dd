/* Junctions: where paths of a tree meet, one piece of wall joins the ends
 * of their walls (issue: trees with merged junctions).
 *
 * The tube builder (junctions.c) stops each wall that reaches a junction a
 * little short of it, at its "port" ring, far enough out that the arms no
 * longer overlap, and asks tg_junction_build for the piece between the
 * ports: a surface around the junction's centre whose boundary is exactly
 * the port rings (the same float vertices, in the same order), so that the
 * walls and the pieces together are one closed surface, and whose shape is
 * the arms' tubes blended smoothly into one another (a saddle in each
 * crotch, so that from inside one sees the carina). Arms that end inside
 * the junction (a soma's ball, a stub shorter than the junction) have no
 * port: the piece wraps them.
 *
 * Internal to src/model/. C standard library only; no globals. */
#ifndef TG_JUNCTION_H
#define TG_JUNCTION_H

#include <stddef.h>
#include <stdint.h>

#include "rings.h"

/* A point of an arm's axis and the tube's radius there. */
typedef struct tg_arm_sample { dvec3 centre; double radius; } tg_arm_sample;

typedef struct tg_junction_arm {
    /* The arm's shape near the junction: its axis from the junction's
     * centre outward (axis[0] is at or next to the centre), through the
     * port and at least one sample beyond it when it has a port. */
    const tg_arm_sample *axis;
    size_t axis_count;
    /* The port: `sides` ring vertices (xyz, as the wall stores them, in
     * the wall's order) and their normals, or NULL when the arm ends
     * inside the junction. port_centre and port_normal give the ring's
     * plane, the normal pointing out along the arm, away from the centre. */
    const float *ring, *ring_normals;
    dvec3 port_centre, port_normal;
} tg_junction_arm;

typedef struct tg_junction_mesh {
    /* The ports' vertices first, arm by arm (ports only) and in their
     * order, copied exactly with their normals; then the piece's own. */
    float *positions, *normals;   /* vertex_count * 3 */
    uint16_t *arm;                /* vertex_count: the arm each vertex is nearest (for its colour) */
    uint32_t *indices;            /* triangle_count * 3, counter-clockwise seen from outside */
    size_t vertex_count, triangle_count;
} tg_junction_mesh;

#define TG_JUNCTION_OK 0
#define TG_JUNCTION_NO_MEMORY (-1)
/* The ports cannot be joined as given: some port's plane has another
 * arm's port (or its shape) in front of it. The caller moves the ports
 * farther out, or leaves the junction unjoined. */
#define TG_JUNCTION_PORTS_OVERLAP 1
/* The arguments are malformed: no arm, fewer than 3 sides, an arm without
 * axis samples, a radius or coordinate that is not a positive finite
 * number, a port whose normal points back to the centre. */
#define TG_JUNCTION_BAD_INPUT (-2)

/* The piece joining the arms around `centre`, itself a ball of radius
 * centre_radius (0: none beyond the arms), each port ring of `sides`
 * vertices. On success *out holds the mesh (free it with
 * tg_junction_mesh_free); otherwise *out is empty. */
int tg_junction_build(dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides,
                      tg_junction_mesh *out);
void tg_junction_mesh_free(tg_junction_mesh *m);

#endif
