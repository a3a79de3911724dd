/* What the SimVascular readers (sv_path.c, sv_contours.c) share: the
 * layout SimVascular 2 writes its paths and contour groups in,
 *
 *   <format version="1.0" />
 *   <path id="1" ...>                     or <contourgroup path_id="1" ...>
 *     <timestep id="0">
 *       <path_element ...>                or <contour id="0" ...> per contour
 *         <control_points><point id="0" x="" y="" z="" />...
 *         <path_points><path_point id="0"><pos x="" y="" z="" /><tangent .../><rotation .../>
 *
 * (the path's spline samples are its path_points; a contour names the path
 * point it was drawn on, with that point's pos, then its contour_points). */
#ifndef TG_FORMATS_SIMVASCULAR_H
#define TG_FORMATS_SIMVASCULAR_H

#include "xml.h"

/* The one top-level element named `want` (a <format> may come first);
 * `what` says what it holds, for the message. */
int sv_top_element(const xml_doc *x, const char *want, const char *what, size_t *out);
/* The first <timestep> of element k, and how many there are. */
int sv_first_timestep(const xml_doc *x, size_t k, size_t *out, size_t *count);
/* The child of k named `name`, which must be there; `what` names k. */
int sv_child(const xml_doc *x, size_t k, const char *name, const char *what, size_t *out);
/* The x, y and z attributes of element k. */
int sv_xyz(const xml_doc *x, size_t k, double out[3]);

#endif
