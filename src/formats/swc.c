/* SWC neuron morphologies (.swc), as NeuroMorpho.Org and the Allen
 * Institute publish them: '#' starts a comment, and every other line that
 * is not blank is one sample of seven values, "n type x y z radius parent"
 * (Cannon et al. 1998; the INCF SWC specification): the sample's number,
 * its structure type (1 soma, 2 axon, 3 basal dendrite, 4 apical dendrite,
 * others custom), its centre and radius in micrometres, and its parent's
 * number, -1 for a root.
 *
 * The lines are read twice (swc_lines.c): first every one is checked and
 * the samples counted, then the samples are stored, so that a file gets
 * memory for at most one sample per line it holds, and none when a line
 * is bad. The trees follow (swc_tree.c: duplicate numbers, missing parents,
 * cycles; the somas), then the paths (swc_paths.c). */
#include "swc.h"

#include <stdlib.h>
#include <string.h>

static void free_file(swc_file *f)
{
    free(f->s);
    free(f->up);
    free(f->first_child);
    free(f->child);
    free(f->role);
}

int tg_swc_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    swc_file f = {.d = data, .n = size, .name = name, .err = err};
    size_t count;
    int rc = swc_read_samples(&f, NULL, &count);
    if (rc == 0) {
        f.s = malloc(count * sizeof *f.s);
        if (!f.s) rc = format_fail(err, "%s: expected to find memory for %zu samples, found none", name, count);
    }
    if (rc == 0) rc = swc_read_samples(&f, f.s, &f.count);
    if (rc == 0) rc = swc_link(&f);
    if (rc == 0) swc_find_somas(&f);
    if (rc == 0) rc = swc_make_paths(&f, out);
    free_file(&f);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
