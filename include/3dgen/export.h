/* 3dgen/export.h - the tube mesh as OBJ (with normals), binary PLY (with
 * per-vertex colours) or binary STL, written whole or not at all.
 * Links against: the C standard library and libm (lib3dgen's file part). */
#ifndef TG_EXPORT_H
#define TG_EXPORT_H

#include <stddef.h>

#include "3dgen/image.h"
#include "3dgen/model.h"

typedef enum { TG_EXPORT_OBJ, TG_EXPORT_PLY, TG_EXPORT_STL } tg_export_format;

/* The format named by a path's extension (.obj, .ply, .stl); -1 if none. */
int tg_export_format_for(const char *path);
int tg_export(const char *path, tg_export_format format, const tg_tube *tube, char *err, size_t err_size);
/* tg_export with a hook (NULL: none) told of its temporary file (3dgen/image.h). */
int tg_export_with(const char *path, tg_export_format format, const tg_tube *tube, const tg_temp_hook *hook,
                   char *err, size_t err_size);

#endif
