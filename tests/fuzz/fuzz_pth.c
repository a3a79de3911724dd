/* libFuzzer target: the SimVascular path (.pth) reader on arbitrary bytes;
 * the bytes after the first NUL, if any, as the contour group (.ctgr) giving
 * its radius; what they read made into paths (polylines_fuzz.h). */
#include <string.h>

#include "polylines_fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int read_path_and_contours(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    const unsigned char *nul = memchr(data, 0, size);
    size_t path = nul ? (size_t)(nul - data) : size, contours;
    if (tg_sv_path_parse(data, path, name, out, err) != 0) return -1;
    if (nul && tg_sv_contours_radius(nul + 1, size - path - 1, name, out, &contours, err) != 0) {
        tg_polylines_free(out);
        return -1;
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return fuzz_polylines(read_path_and_contours, data, size); }
