/* Shared by the files of src/io/. */
#ifndef TG_IO_INTERNAL_H
#define TG_IO_INTERNAL_H

#include <stddef.h>

/* A one-line message into err[n] (printf format); nothing if err is NULL. */
void tg_io_error(char *err, size_t n, const char *fmt, ...);

#endif
