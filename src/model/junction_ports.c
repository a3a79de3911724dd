/* The junction's ports: the arguments checked, which arm each port is,
 * the junction's size, and the test that the ports can be joined at all
 * (every port a face of the convex hull of everything else). */
#include "junction_parts.h"

#include <math.h>
#include <stdlib.h>

#include "3dgen/maths.h"

static int finite3(dvec3 p) { return isfinite(p.x) && isfinite(p.y) && isfinite(p.z); }

static dvec3 ring_vertex(const tg_junction_arm *a, int k)
{
    const float *v = a->ring + 3 * (size_t)k;
    return dv(v[0], v[1], v[2]);
}

static int arm_is_sound(const tg_junction_arm *a, dvec3 centre, int sides)
{
    if (!a->axis || a->axis_count == 0) return 0;
    for (size_t i = 0; i < a->axis_count; i++)
        if (!finite3(a->axis[i].centre) || !(a->axis[i].radius > 0) || !isfinite(a->axis[i].radius)) return 0;
    if (!a->ring) return 1;
    if (!a->ring_normals || !finite3(a->port_centre) || !finite3(a->port_normal)) return 0;
    if (!(dv_dot(dv_sub(a->port_centre, centre), a->port_normal) > 0)) return 0;
    for (int k = 0; k < 3 * sides; k++)
        if (!isfinite(a->ring[k]) || !isfinite(a->ring_normals[k])) return 0;
    return 1;
}

/* The farthest any point of an arm (its samples' balls, its ring) is from the centre. */
static double arm_reach(const tg_junction_arm *a, dvec3 centre, int sides)
{
    double far = 0;
    for (size_t i = 0; i < a->axis_count; i++) {
        dvec3 d = dv_sub(a->axis[i].centre, centre);
        double r = sqrt(dv_dot(d, d)) + a->axis[i].radius;
        far = r > far ? r : far;
    }
    for (int k = 0; a->ring && k < sides; k++) {
        dvec3 d = dv_sub(ring_vertex(a, k), centre);
        double r = sqrt(dv_dot(d, d));
        far = r > far ? r : far;
    }
    return far;
}

/* Which arm each port is, in the arms' order. */
static void number_ports(jports *j)
{
    for (size_t p = 0, i = 0; i < j->arm_count; i++)
        if (j->arms[i].ring) j->arm_of[p++] = i;
}

int tg_jports_measure(dvec3 centre, double centre_radius, const tg_junction_arm *arms, size_t arm_count, int sides,
                      jports *out)
{
    *out = (jports){arms, arm_count, sides, 0, NULL, 0};
    if (!arms || arm_count == 0 || arm_count >= 0xffffu || sides < 3 || !finite3(centre) ||
        !(centre_radius >= 0) || !isfinite(centre_radius))
        return TG_JUNCTION_BAD_INPUT;
    for (size_t i = 0; i < arm_count; i++) {
        if (!arm_is_sound(&arms[i], centre, sides)) return TG_JUNCTION_BAD_INPUT;
        out->count += arms[i].ring != NULL;
        double far = arm_reach(&arms[i], centre, sides);
        out->scale = far > out->scale ? far : out->scale;
    }
    out->scale = centre_radius > out->scale ? centre_radius : out->scale;
    out->arm_of = malloc((out->count + 1) * sizeof *out->arm_of);
    if (!out->arm_of) return tg_jports_free(out), TG_JUNCTION_NO_MEMORY;
    number_ports(out);
    return TG_JUNCTION_OK;
}

double tg_jport_height(const jports *j, size_t i, dvec3 p)
{
    const tg_junction_arm *a = &j->arms[j->arm_of[i]];
    return dv_dot(dv_sub(p, a->port_centre), a->port_normal);
}

/* Whether port i's plane has anything of the others on or in front of it:
 * then port i is not a face of the hull, and no piece behind the planes
 * can reach it without crossing another arm's wall. */
static int port_is_crowded(const jports *j, size_t i, dvec3 centre, double centre_radius)
{
    double margin = 1e-7 * j->scale;
    for (size_t q = 0; q < j->count; q++)
        for (int k = 0; q != i && k < j->sides; k++)
            if (tg_jport_height(j, i, ring_vertex(&j->arms[j->arm_of[q]], k)) > -margin) return 1;
    for (size_t a = 0; a < j->arm_count; a++) {
        if (j->arms[a].ring) continue;
        for (size_t s = 0; s < j->arms[a].axis_count; s++)
            if (tg_jport_height(j, i, j->arms[a].axis[s].centre) + j->arms[a].axis[s].radius > -margin) return 1;
    }
    return tg_jport_height(j, i, centre) + centre_radius > -margin;
}

int tg_jports_overlap(const jports *j, dvec3 centre, double centre_radius)
{
    for (size_t i = 0; i < j->count; i++)
        if (port_is_crowded(j, i, centre, centre_radius)) return 1;
    return 0;
}

void tg_jports_free(jports *j)
{
    free(j->arm_of);
    j->arm_of = NULL;
}
