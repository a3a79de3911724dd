/* libFuzzer target: the centreline parser on arbitrary bytes. */
#include <stddef.h>
#include <stdint.h>

#include "3dgen/model.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_centreline c;
    tg_error err;
    if (tg_centreline_parse((const char *)data, size, "fuzz", &c, &err) == 0) {
        tg_bounds b = tg_centreline_bounds(&c);
        (void)b;
        for (size_t p = 0; p < c.path_count; p++) (void)tg_path_length(&c, &c.paths[p]);
        tg_centreline_free(&c);
    }
    return 0;
}
