/* 3dgen/polylines.h - centrelines as sets of points and line cells, the
 * format-neutral result of the readers of other programs' files (VTK
 * legacy .vtk, VTK XML .vtp, SWC neurons .swc; src/formats/), and what
 * turns one into a tg_centreline (src/model/polylines.c, C standard
 * library only).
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
    /* What a reader may add (NULL, 0 and "" from the VTK readers): */
    float *point_rgb;         /* r, g, b (0 to 1) of each point; NULL: the default tube colour */
    int *point_line;          /* the file's line of each point, for messages; NULL: the point's number from 1 */
    int whole_paths;          /* 1: each line cell is a path as it is, never joined as a line soup */
    char details[512];        /* more for 3dgen info: lines of "name:" padded to 14 columns, then the value */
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
    size_t shared_lines;      /* cells sharing a trunk with another (VMTK's raw centrelines), the shared rows kept once */
} tg_polylines_result;

/* One path per line cell; two-point cells (a line soup, unless
 * whole_paths) stitched into paths through their shared points; the VMTK
 * branch arrays (GroupIds) used to keep one copy of a segment shared by
 * several centrelines; without them, a cell's leading stretch along an
 * earlier cell from the same first point dropped, the cell starting at
 * the earlier cell's point where they part. The colour is point_rgb's,
 * else the default tube colour. `name` is used in messages. 0 on success;
 * -1 with err filled and *out empty otherwise. */
int tg_polylines_to_centreline(const tg_polylines *pl, const char *name, const tg_polylines_options *opt,
                               tg_centreline *out, tg_polylines_result *result, tg_error *err);

/* ---- readers (src/formats/, outside the core: zlib) ---- */

/* Which reader a file's first bytes (or failing that its name) call for. */
typedef enum { TG_FORMAT_TEXT, TG_FORMAT_VTK_LEGACY, TG_FORMAT_VTK_XML, TG_FORMAT_SV_PATH, TG_FORMAT_SLICER_MARKUPS, TG_FORMAT_SWC } tg_format;
tg_format tg_format_detect(const char *name, const unsigned char *head, size_t size);

/* Each: 0 on success; -1 with err ("FILE:LINE:COLUMN: ..." in text parts,
 * "FILE:byte N: ..." in binary parts) and *out empty otherwise. */
int tg_vtk_legacy_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
int tg_vtk_xml_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
/* SimVascular paths (.pth): the path points of the first timestep as one
 * line cell, and the path's id attribute as the one-tuple cell array
 * 'PathId' when it has one. */
int tg_sv_path_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
/* A SimVascular contour group (.ctgr) made on the path pl holds: each
 * contour's equal-area radius (sqrt(area / pi) of its contour points'
 * polygon), interpolated by arc length between the contours along the path,
 * as point array 'Radius' of pl; *contours their count. pl is unchanged on
 * failure, as when the contours are not on pl's path points. */
int tg_sv_contours_radius(const unsigned char *data, size_t size, const char *name, tg_polylines *pl, size_t *contours, tg_error *err);
/* The path in file `path` with its radius: unless fixed_radius, from the
 * contour group file `contours`, or when that is NULL from the one of the
 * same name beside the path (NAME.ctgr), or in the Segmentations folder
 * beside its Paths folder as SimVascular projects keep them. radius_from
 * then says which file gave it. */
int tg_sv_path_read(const char *path, const char *contours, int fixed_radius, tg_polylines *out, char *radius_from, size_t size, tg_error *err);
/* 3D Slicer markups (.mrk.json): each Curve and ClosedCurve markup one line
 * cell (a closed one back to its first point) of its placed control points,
 * in the coordinates the file gives (pl->format names the system, LPS or
 * RAS, and the units); every measurement with controlPointValues (such as
 * Radius) a point array. */
int tg_slicer_markups_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
/* SWC neuron morphologies (NeuroMorpho.Org, the Allen Institute): one
 * sample a line, "n type x y z radius parent", '#' comments, parent -1 for
 * a root; ids in any order, several roots. Each branch (from a root or a
 * branch point to the next branch point or a tip) is one line cell; a
 * one-point soma, or NeuroMorpho's three-point soma (two type-1 children one
 * radius away along y), is drawn as a ball of its radius along y; a soma of
 * several chained samples (a contour, cylinders) as branches. The radius is
 * the SWC radius (a neurite leaving the soma starts at its own); the
 * colour is the type's (tg_swc_type_colour). Point arrays 'Radius' and
 * 'Type'; whole_paths, point_rgb, point_line and details are filled. */
int tg_swc_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err);
/* The colour of SWC structure type `type` (a segment has its child
 * sample's type):
 *   1 soma             light grey (0.85, 0.85, 0.80)
 *   2 axon             blue       (0.25, 0.50, 1.00)
 *   3 basal dendrite   red        (0.95, 0.30, 0.25)
 *   4 apical dendrite  magenta    (0.85, 0.35, 0.90)
 *   any other          yellow     (0.95, 0.80, 0.20)  (0 undefined, 5 and up custom) */
void tg_swc_type_colour(long type, float rgb[3]);
/* Reads a whole file (at most TG_MAX_FILE bytes) into malloc'd memory. */
int tg_read_whole_file(const char *path, unsigned char **data, size_t *size, tg_error *err);

#endif
