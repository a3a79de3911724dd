/* The version of the library itself, as compiled (3dgen/version.h). */
#include "3dgen/version.h"

const char *tg_version(void) { return TG_VERSION_STRING; }
