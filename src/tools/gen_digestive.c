/* gen-digestive: writes the sample digestive-system models to stdout.
 *   gen-digestive plane > data/digestive.txt
 *   gen-digestive 3d    > data/digestive-3d.txt
 * The generator itself is src/model/digestive.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/model.h"

int main(int argc, char **argv)
{
    if (argc != 2 || (strcmp(argv[1], "plane") && strcmp(argv[1], "3d"))) {
        fputs("usage: gen-digestive plane|3d\n", stderr);
        return 2;
    }
    size_t size;
    char *text = tg_digestive_model(!strcmp(argv[1], "3d"), &size);
    int rc = 0;
    if (!text || fwrite(text, 1, size, stdout) != size || fflush(stdout) != 0) {
        fputs("gen-digestive: cannot write the model\n", stderr);
        rc = 1;
    }
    free(text);
    return rc;
}
