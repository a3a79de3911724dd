/* Junctions one ring apart made one (tube_joins.c). An SWC sample with two
 * children whose child has two children too, or two branches leaving a
 * trunk a row apart, are two nodes of the tree with an edge of one
 * segment between them: no port fits on it, so neither junction could be
 * joined alone. Such sites are merged, transitively, into the first of
 * them (by node): its centre, all their arms but the short edges, and each
 * short edge once, as an arm with no port whose rings the piece wraps.
 */
#include <stdlib.h>
#include <string.h>

#include "tube_builder.h"

static size_t leader(size_t *up, size_t i)
{
    while (up[i] != i) i = up[i] = up[up[i]];
    return i;
}

/* The site arm a of site s reaches over a one-segment edge, or JOIN_NONE. */
static size_t short_neighbour(const join_arm *a, const size_t *node_site, size_t s)
{
    if (a->is_ball || a->far_is_tip || a->far_node == JOIN_NONE || join_arm_length(a) > 2) return JOIN_NONE;
    size_t t = node_site[a->far_node];
    return t == s ? JOIN_NONE : t;
}

/* The merged sites and arms, leader by leader, into sites and arms. */
static void lay_merged(const join_plan *plan, size_t *up, const size_t *node_site, join_site *sites, size_t *site_count,
                       join_arm *arms, size_t *arm_count)
{
    for (size_t l = 0; l < plan->site_count; l++) {
        if (leader(up, l) != l) continue;
        join_site *out = &sites[(*site_count)++];
        *out = (join_site){.node = plan->sites[l].node, .centre = plan->sites[l].centre, .first_arm = *arm_count};
        for (size_t t = l; t < plan->site_count; t++) {
            if (leader(up, t) != l) continue;
            const join_site *s = &plan->sites[t];
            for (size_t i = 0; i < s->arm_count; i++) {
                join_arm a = plan->arms[s->first_arm + i];
                size_t u = short_neighbour(&a, node_site, t);
                if (u != JOIN_NONE && u < t) continue;  /* the edge between them: taken once, from the earlier site */
                if (u != JOIN_NONE) a.far_is_tip = 1;   /* inside the merged junction: wrapped, no port */
                arms[(*arm_count)++] = a;
            }
        }
        out->arm_count = *arm_count - out->first_arm;
    }
}

int tg_join_sites_merge(join_plan *plan, size_t node_count)
{
    size_t *node_site = malloc((node_count ? node_count : 1) * sizeof *node_site);
    size_t *up = malloc((plan->site_count ? plan->site_count : 1) * sizeof *up);
    if (!node_site || !up) return free(node_site), free(up), -1;
    for (size_t n = 0; n < node_count; n++) node_site[n] = JOIN_NONE;
    for (size_t s = 0; s < plan->site_count; s++) node_site[plan->sites[s].node] = s, up[s] = s;
    size_t merges = 0;
    for (size_t s = 0; s < plan->site_count; s++)
        for (size_t i = 0; i < plan->sites[s].arm_count; i++) {
            size_t t = short_neighbour(&plan->arms[plan->sites[s].first_arm + i], node_site, s);
            if (t == JOIN_NONE) continue;
            size_t a = leader(up, s), b = leader(up, t);
            if (a != b) up[a > b ? a : b] = a < b ? a : b, merges++;
        }
    int rc = 0;
    if (merges) {
        join_site *sites = calloc(plan->site_count, sizeof *sites);
        join_arm *arms = malloc((plan->arm_count ? plan->arm_count : 1) * sizeof *arms);
        size_t site_count = 0, arm_count = 0;
        if (sites && arms) {
            lay_merged(plan, up, node_site, sites, &site_count, arms, &arm_count);
            free(plan->sites), free(plan->arms);
            plan->sites = sites, plan->arms = arms;
            plan->site_count = site_count, plan->arm_count = plan->arm_room = arm_count;
        } else {
            free(sites), free(arms), rc = -1;
        }
    }
    free(node_site), free(up);
    return rc;
}
