/* What the parts of the VTK XML reader share: the XML tree (vtk_xml_tree.c), the
 * DataArrays' values (vtk_xml_data.c) and the PolyData on top (vtk_xml.c). */
#ifndef TG_VTK_XML_H
#define TG_VTK_XML_H

#include "common.h"

#define NONE ((size_t)-1)

typedef struct xattr { size_t name, name_len, value, value_len; } xattr;  /* byte ranges of the file */

typedef struct xnode {
    size_t name, name_len, pos;
    size_t attr_first, attr_count;
    size_t first_child, last_child, next;
    size_t text, text_len;     /* the first non-blank text inside it */
} xnode;

typedef struct xml {
    const unsigned char *d;
    size_t n;
    const char *name;
    tg_error *err;
    xnode *nodes;
    size_t node_count, node_cap;
    xattr *attrs;
    size_t attr_count, attr_cap;
    size_t appended, appended_end;  /* the appended bytes, after the '_' */
    int appended_base64, have_appended;
    /* From the VTKFile element. */
    int big_endian, header64, zlib;
    int seen[5];   /* DataArrays read as ascii, binary, appended raw, appended base64; zlib blocks */
} xml;

/* ---- the XML (vtk_xml_tree.c) ---- */

/* "FILE:LINE:COLUMN: ..." at byte pos of the XML, or "FILE:byte N: ..." in
 * binary data, into x->err; -1. */
int vtkx_fail_text(xml *x, size_t pos, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
int vtkx_fail_byte(xml *x, size_t pos, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
int vtkx_no_memory(xml *x, size_t pos);
int vtkx_is_space(unsigned char c);
int vtkx_name_is(xml *x, size_t at, size_t len, const char *s);
/* The elements of x->d into x->nodes (node 0 the top one), and where the appended data is. */
int vtkx_parse(xml *x);
/* The value of attribute `name` of node k, entities decoded; 0 if present. */
int vtkx_attr(xml *x, size_t k, const char *name, char *buf, size_t size);
/* Where attribute `name` of node k starts (the node's '<' without one), for messages. */
size_t vtkx_attr_pos(xml *x, size_t k, const char *name);
/* The first child of k named `name` after `after` (NONE: from the start). */
size_t vtkx_child(xml *x, size_t k, const char *name, size_t after);

/* ---- DataArrays (vtk_xml_data.c) ---- */

typedef struct array_info {
    value_kind kind;
    int components;
    char name[TG_POLY_NAME];
    size_t node;
} array_info;

/* The type, name and components of DataArray k (components_wanted 0: any). */
int vtkx_array_header(xml *x, size_t k, array_info *a, int components_wanted);
/* Refuses a count that the array's data cannot hold, before anything is allocated for it. */
int vtkx_check_room(xml *x, const array_info *a, size_t tuples);
/* The values of a DataArray (tuples x its components) into out. */
int vtkx_read_data(xml *x, const array_info *a, size_t tuples, double *out);

#endif
