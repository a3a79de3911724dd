/* 3dgen/polylines.h - centrelines as sets of points and line cells, the
 * format-neutral result of the readers of other programs' files (VTK
 * legacy .vtk, VTK XML .vtp; src/formats/), and what turns one into a
 * tg_centreline (src/model/polylines.c, C standard library only).
 *
 *   tg_polylines pl;  tg_error err;
 *   if (tg_polylines_read_file("tree.vtp", &pl, &err) != 0) puts(err.message);
 *   tg_polylines_options o = {0};   // radius array found by name
 *   tg_polylines_result r;
 *   tg_polylines_to_centreline(&pl, "tree.vtp", &o, &line, &r, &err);
 *   tg_polylines_free(&pl);
 */
#ifndef TG_POLYLINES_H
#define TG_POLYLINES_H

#include <stddef.h>

#include "3dgen/model.h"

#define TG_POLY_NAME 128  /* bytes in an array's name, with the NUL */

/* A named array of values per point or per cell: tuples x components doubles. */
typedef struct tg_poly_array {
    char name[TG_POLY_NAME];
    int components;
    size_t tuples;
    double *values;
} tg_poly_array;

typedef struct tg_polylines {
    char format[96];          /* what was read, e.g. "VTK legacy 4.2 ASCII" */
    size_t point_count;
    double *points;           /* x, y, z of each point */
    /* Line cells: cell c is the points cell_points[cell_start[c] .. cell_start[c + 1]). */
    size_t cell_count;
    size_t *cell_start;       /* cell_count + 1 entries (NULL when there are no cells) */
    size_t *cell_points;
    tg_poly_array *point_arrays;   /* each with point_count tuples */
    size_t point_array_count;
    tg_poly_array *cell_arrays;    /* each with cell_count tuples (the line cells') */
    size_t cell_array_count;
    size_t vertex_cells, polygon_cells, strip_cells;  /* cells skipped */
} tg_polylines;

/* Adds an empty array (values zeroed) of `tuples` x `components`; NULL when
 * out of memory. `cell` 0 for a point array, 1 for a cell array. */
tg_poly_array *tg_polylines_add_array(tg_polylines *pl, int cell, const char *name, size_t name_length, int components, size_t tuples);
const tg_poly_array *tg_polylines_find(const tg_polylines *pl, int cell, const char *name);
void tg_polylines_free(tg_polylines *pl);

typedef struct tg_polylines_options {
    const char *radius_array; /* the point array giving the radius; NULL: MaximumInscribedSphereRadius or Radius */
    double radius;            /* > 0: this radius everywhere instead of an array */
    /* Not NULL: on success *point_of_row is a malloc'd array (free() it) of
     * the point each row was made from, row_count entries, so that a point
     * array can be carried onto the rows (3dgen --color-by); NULL on failure. */
    size_t **point_of_row;
} tg_polylines_options;

typedef struct tg_polylines_result {
    char radius_from[TG_POLY_NAME + 32];  /* "array 'Radius'" or "--radius 0.5" */
    size_t cells_used;        /* line cells that became (parts of) paths */
    size_t duplicate_groups;  /* VMTK cells left out as another copy of a group's segment */
    int stitched;             /* two-point cells joined through their shared points */
} tg_polylines_result;

/* One path per line cell; two-point cells (a line soup) stitched into paths
 * through their shared points; the VMTK branch arrays (GroupIds) used to keep
 * one copy of a segment shared by several centrelines. The colour is the
 * default tube colour. `name` is used in messages. 0 on success; -1 with err
 * filled and *out empty otherwise. */
int tg_polylines_to_centreline(const tg_polylines *pl, const char *name, const tg_polylines_options *opt,
                               tg_centreline *out, tg_polylines_result *result, tg_error *err);

/* ---- readers (src/formats/, outside the core: zlib) ---- */

/* Which reader a file's first bytes (or failing that its name) call for. */
typedef enum { TG_FORMAT_TEXT, TG_FORMAT_VTK_LEGACY, TG_FORMAT_VTK_XML } tg_format;
tg_format tg_format_detect(const char *name, const unsigned char *head, size_t size);

/* Each: 0 on success; -1 with err ("FILE:LINE:COLUMN: ..." in text parts,
 * "FILE:byte N: ..." in binary parts) and *out empty otherwise. */
int tg_vtk_legacy_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
int tg_vtk_xml_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
/* Reads a whole file (at most TG_MAX_FILE bytes) into malloc'd memory. */
int tg_read_whole_file(const char *path, unsigned char **data, size_t *size, tg_error *err);

#endif
