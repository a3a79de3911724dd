/* The default side count (tg_tube_auto_sides): as many sides as a wall of
 * at most TG_AUTO_SIDES_VERTICES vertices allows, from a short list.
 *
 * Why: where the build chooses the rings (the auto geometry, resampled), a
 * tree of thin branches keeps a ring every few radii and so has thousands
 * of them; at 360 sides each the neuron of bench/readers.c is 1.1 million
 * vertices for dendrites a few pixels wide, and its build is most of its
 * time. Where the rings are the rows as given (the seed geometry, or
 * resampling off: the thesis's way), the thesis's 360 sides stay, so that
 * its models and images are unchanged.
 *
 * Each count in the list keeps the level of detail's chain (lod_detail.c:
 * 360, 180, 90, 45; 240, 120, 60; 96, 48) and is a multiple of 4, so that
 * the tube's coarse copies (tube.c allocate_coarse) serve at least step 4. */
#include "tube_builder.h"

static const int AUTO_SIDES[] = {360, 240, 180, 120, 96, 72, 48, 32};
#define AUTO_SIDES_COUNT (sizeof AUTO_SIDES / sizeof AUTO_SIDES[0])

int tg_tube_auto_sides(const tg_centreline *c, const tg_tube_options *o)
{
    if (o->geometry != TG_GEOMETRY_AUTO || !o->resample) return AUTO_SIDES[0];
    size_t rings = 0;
    /* Out of memory counting: the build that follows says so itself. */
    if (tg_rings_auto_count(c, o->sharp_bend, o->resample, NULL, &rings) != 0) return AUTO_SIDES[0];
    for (size_t i = 0; i < AUTO_SIDES_COUNT; i++)
        if (rings <= TG_AUTO_SIDES_VERTICES / (size_t)AUTO_SIDES[i]) return AUTO_SIDES[i];
    return AUTO_SIDES[AUTO_SIDES_COUNT - 1];  /* the fewest; the size check refuses what is still too large */
}
