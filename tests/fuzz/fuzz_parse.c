/* libFuzzer target: the centreline parser on arbitrary bytes. The first
 * byte, when it is '0' to '3', picks the options (a path column named "id"
 * or not, warnings heard or not) and is not part of the text; any other
 * first byte is the text's own, read with no options. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "3dgen/model.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A warning is one line of text in the errors' form. */
static void hear(void *self, const char *message)
{
    size_t *count = self;
    if (!message[0] || strchr(message, '\n') || strlen(message) >= sizeof(((tg_error *)0)->message)) __builtin_trap();
    ++*count;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t warnings = 0;
    tg_parse_options opt = {0};
    if (size && data[0] >= '0' && data[0] <= '3') {
        if (data[0] & 1) opt.path_column = "id";
        if (data[0] & 2) opt.warn = hear, opt.warn_self = &warnings;
        data++, size--;
    }
    tg_centreline c;
    tg_error err;
    if (tg_centreline_parse_with((const char *)data, size, "fuzz", &opt, &c, &err) == 0) {
        tg_bounds b = tg_centreline_bounds(&c);
        (void)b;
        for (size_t p = 0; p < c.path_count; p++) {
            if (c.paths[p].count < 2) __builtin_trap();
            (void)tg_path_length(&c, &c.paths[p]);
        }
        if (c.row_count > tg_centreline_rows_in((const char *)data, size)) __builtin_trap();
        tg_centreline_free(&c);
    }
    return 0;
}
