/* libFuzzer target: the SWC neuron reader on arbitrary bytes, and what it
 * reads made into paths (polylines_fuzz.h). */
#include "polylines_fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return fuzz_polylines(tg_swc_parse, data, size); }
