/* What the VTK and SWC fuzz targets do with bytes their reader accepts: make them
 * into paths, with the radius found by name, then with --radius 1. */
#ifndef TG_POLYLINES_FUZZ_H
#define TG_POLYLINES_FUZZ_H

#include <stddef.h>
#include <stdint.h>

#include "3dgen/polylines.h"

typedef int (*polylines_reader)(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);

static int fuzz_polylines(polylines_reader read, const uint8_t *data, size_t size)
{
    tg_polylines pl;
    tg_error err;
    if (read(data, size, "fuzz", &pl, &err) != 0) return 0;
    for (int fixed = 0; fixed < 2; fixed++) {
        tg_polylines_options opt = {.radius = fixed ? 1.0 : 0.0};
        tg_polylines_result res;
        tg_centreline c;
        if (tg_polylines_to_centreline(&pl, "fuzz", &opt, &c, &res, &err) == 0) {
            for (size_t p = 0; p < c.path_count; p++) (void)tg_path_length(&c, &c.paths[p]);
            tg_centreline_free(&c);
        }
    }
    tg_polylines_free(&pl);
    return 0;
}

#endif
