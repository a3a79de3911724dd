/* VTK XML PolyData files (.vtp): the <VTKFile> element's byte order,
 * header type and compressor, then its <Piece>s with their Points,
 * PointData, CellData and Lines (connectivity and offsets), several pieces
 * joined into one set of points and cells. The XML itself is read by
 * vtk_xml_tree.c, the DataArrays' values (ascii, base64, appended, zlib) by
 * vtk_xml_data.c. Messages: FILE:LINE:COLUMN in the XML, FILE:byte N in
 * binary data.
 */
#include "vtk_xml.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int count_attr(xml *x, size_t k, const char *name, size_t max, size_t *out)
{
    char v[40], *end;
    if (vtkx_attr(x, k, name, v, sizeof v) != 0) {
        *out = 0;  /* VTK leaves out the counts of sections that are empty */
        return 0;
    }
    unsigned long long n = strtoull(v, &end, 10);
    if (!v[0] || v[0] == '-' || *end || n > max)
        return vtkx_fail_text(x, vtkx_attr_pos(x, k, name), "expected %s from 0 to %zu, found \"%s\"", name, max, v);
    *out = (size_t)n;
    return 0;
}

/* The arrays of a piece's PointData or CellData, appended to the file's. */
/* Array a (DataArray c) of `tuples` tuples: its tuples [first, first +
 * keep) appended to the file's array of that name (made by the first
 * piece; a later piece must have the same arrays). */
static int append_array(xml *x, size_t c, const array_info *a, int cell, size_t tuples, size_t first, size_t keep, int piece_index,
                        tg_polylines *pl, size_t total_before)
{
    size_t n_before = cell ? pl->cell_array_count : pl->point_array_count;
    double *v = malloc((tuples * (size_t)a->components + 1) * sizeof *v);
    if (!v) return vtkx_no_memory(x, x->nodes[c].pos);
    int rc = vtkx_read_data(x, a, tuples, v);
    tg_poly_array *dst = NULL;
    if (rc == 0 && piece_index == 0) {
        dst = tg_polylines_add_array(pl, cell, a->name, strlen(a->name), a->components, 0);
    } else if (rc == 0) {
        tg_poly_array *list = cell ? pl->cell_arrays : pl->point_arrays;
        for (size_t i = 0; i < n_before && !dst; i++)
            if (!strcmp(list[i].name, a->name) && list[i].components == a->components && list[i].tuples == total_before) dst = &list[i];
        if (!dst)
            rc = vtkx_fail_text(x, x->nodes[c].pos, "expected the arrays of the first piece in piece %d, found '%s' with %d component%s",
                               piece_index + 1, a->name, a->components, a->components == 1 ? "" : "s");
    }
    if (rc != 0) goto done;
    size_t comps = (size_t)a->components;
    double *bigger = dst ? realloc(dst->values, ((dst->tuples + keep) * comps + 1) * sizeof *bigger) : NULL;
    if (!bigger) {
        rc = vtkx_no_memory(x, x->nodes[c].pos);
        goto done;
    }
    memcpy(bigger + dst->tuples * comps, v + first * comps, keep * comps * sizeof *v);
    dst->values = bigger;
    dst->tuples += keep;
done:
    free(v);
    return rc;
}

/* The arrays of a piece's PointData or CellData, appended to the file's. */
static int read_attribute_arrays(xml *x, size_t piece, size_t data, int cell, size_t tuples, size_t first, size_t keep, int piece_index,
                                 tg_polylines *pl, size_t total_before)
{
    size_t n_before = cell ? pl->cell_array_count : pl->point_array_count;
    size_t seen = 0;
    for (size_t c = data == NONE ? NONE : vtkx_child(x, data, "DataArray", NONE); c != NONE; c = vtkx_child(x, data, "DataArray", c)) {
        array_info a;
        if (vtkx_array_header(x, c, &a, 0) != 0 || vtkx_check_room(x, &a, tuples) != 0) return -1;
        if (append_array(x, c, &a, cell, tuples, first, keep, piece_index, pl, total_before) != 0) return -1;
        seen++;
    }
    if (piece_index > 0 && seen != n_before)
        return vtkx_fail_text(x, x->nodes[piece].pos, "expected the %zu %s arrays of the first piece in piece %d, found %zu", n_before,
                             cell ? "cell" : "point", piece_index + 1, seen);
    return 0;
}

/* The offsets of a <Lines>' `cells` cells into o (cells + 1 values), each
 * from the one before to the largest id count; *ids the last. */
static int read_offsets(xml *x, size_t offs, const array_info *oa, size_t cells, double *o, size_t *ids)
{
    if (vtkx_read_data(x, oa, cells, o) != 0) return -1;
    *ids = 0;
    for (size_t i = 0; i < cells; i++) {
        double lo = i ? o[i - 1] : 0;
        if (!(o[i] >= lo && o[i] <= (double)TG_FORMAT_MAX_IDS))
            return vtkx_fail_text(x, x->nodes[offs].pos, "expected line offset %zu from %g to %u, found %g", i + 1, lo, TG_FORMAT_MAX_IDS, o[i]);
        *ids = (size_t)o[i];
    }
    return 0;
}

/* A piece's <Lines>: `cells` cells of its `points` points, which start at
 * point `base` of the file, appended to the file's cells. */
static int read_lines(xml *x, size_t lines, size_t cells, size_t base, size_t points, tg_polylines *pl)
{
    size_t conn = NONE, offs = NONE;
    for (size_t c = vtkx_child(x, lines, "DataArray", NONE); c != NONE; c = vtkx_child(x, lines, "DataArray", c)) {
        char nm[32];
        vtkx_attr(x, c, "Name", nm, sizeof nm);
        if (!strcmp(nm, "connectivity")) conn = c;
        if (!strcmp(nm, "offsets")) offs = c;
    }
    if (conn == NONE || offs == NONE)
        return vtkx_fail_text(x, x->nodes[lines].pos, "expected DataArrays named connectivity and offsets in <Lines>, found %s",
                             conn == NONE ? "no connectivity" : "no offsets");
    array_info ca, oa;
    if (vtkx_array_header(x, offs, &oa, 1) != 0 || vtkx_array_header(x, conn, &ca, 1) != 0 || vtkx_check_room(x, &oa, cells) != 0) return -1;
    double *o = malloc((cells + 1) * sizeof *o), *v = NULL;
    if (!o) return vtkx_no_memory(x, x->nodes[offs].pos);
    size_t ids = 0;
    int rc = read_offsets(x, offs, &oa, cells, o, &ids);
    if (rc == 0) rc = vtkx_check_room(x, &ca, ids);
    if (rc != 0) goto done;
    v = malloc((ids + 1) * sizeof *v);
    size_t *start = realloc(pl->cell_start, (pl->cell_count + cells + 1) * sizeof *start);
    if (start) pl->cell_start = start;
    size_t *pts = start ? realloc(pl->cell_points, ((pl->cell_count ? pl->cell_start[pl->cell_count] : 0) + ids + 1) * sizeof *pts) : NULL;
    if (pts) pl->cell_points = pts;
    if (!v || !start || !pts) {
        rc = vtkx_no_memory(x, x->nodes[conn].pos);
        goto done;
    }
    if ((rc = vtkx_read_data(x, &ca, ids, v)) != 0) goto done;
    size_t at = pl->cell_count ? pl->cell_start[pl->cell_count] : 0;
    if (pl->cell_count == 0) pl->cell_start[0] = 0;
    for (size_t i = 0; i < ids; i++) {
        if (!(v[i] >= 0 && v[i] < (double)points)) {
            rc = vtkx_fail_text(x, x->nodes[conn].pos, "expected point ids from 0 to %zu (the piece's points) in the line connectivity, found %g",
                               points ? points - 1 : 0, v[i]);
            goto done;
        }
        pl->cell_points[at + i] = base + (size_t)v[i];
    }
    for (size_t i = 0; i < cells; i++) pl->cell_start[pl->cell_count + i + 1] = at + (size_t)o[i];
    pl->cell_count += cells;
done:
    free(o);
    free(v);
    return rc;
}

static int read_piece(xml *x, size_t piece, int index, tg_polylines *pl)
{
    size_t np, nv, nl, ns, npoly;
    if (count_attr(x, piece, "NumberOfPoints", TG_FORMAT_MAX_POINTS - pl->point_count, &np) ||
        count_attr(x, piece, "NumberOfVerts", TG_FORMAT_MAX_CELLS, &nv) || count_attr(x, piece, "NumberOfLines", TG_FORMAT_MAX_CELLS - pl->cell_count, &nl) ||
        count_attr(x, piece, "NumberOfStrips", TG_FORMAT_MAX_CELLS, &ns) || count_attr(x, piece, "NumberOfPolys", TG_FORMAT_MAX_CELLS, &npoly))
        return -1;
    size_t base = pl->point_count, cells_before = pl->cell_count;
    pl->vertex_cells += nv, pl->strip_cells += ns, pl->polygon_cells += npoly;
    if (np) {
        size_t pts = vtkx_child(x, piece, "Points", NONE);
        size_t da = pts == NONE ? NONE : vtkx_child(x, pts, "DataArray", NONE);
        if (da == NONE) return vtkx_fail_text(x, x->nodes[piece].pos, "expected <Points> with a DataArray in piece %d of %zu points, found none", index + 1, np);
        array_info a;
        if (vtkx_array_header(x, da, &a, 3) != 0 || vtkx_check_room(x, &a, np) != 0) return -1;
        double *grown = realloc(pl->points, (3 * (base + np) + 1) * sizeof *grown);
        if (!grown) return vtkx_no_memory(x, x->nodes[da].pos);
        pl->points = grown;
        if (vtkx_read_data(x, &a, np, pl->points + 3 * base) != 0) return -1;
    }
    pl->point_count += np;
    if (nl) {
        size_t lines = vtkx_child(x, piece, "Lines", NONE);
        if (lines == NONE) return vtkx_fail_text(x, x->nodes[piece].pos, "expected <Lines> in piece %d of %zu lines, found none", index + 1, nl);
        if (read_lines(x, lines, nl, base, np, pl) != 0) return -1;
    }
    if (read_attribute_arrays(x, piece, vtkx_child(x, piece, "PointData", NONE), 0, np, 0, np, index, pl, base) != 0) return -1;
    /* Cell data covers vertices, lines, polygons and strips, in that order: keep the lines'. */
    size_t all = nv + nl + ns + npoly;
    return read_attribute_arrays(x, piece, vtkx_child(x, piece, "CellData", NONE), 1, all, nv, nl, index, pl, cells_before);
}

static int read_vtkfile(xml *x, tg_polylines *pl)
{
    size_t root = 0;
    char v[64];
    if (!vtkx_name_is(x, x->nodes[root].name, x->nodes[root].name_len, "VTKFile"))
        return vtkx_fail_text(x, x->nodes[root].pos, "expected a <VTKFile> element, found <%.*s>", (int)(x->nodes[root].name_len < 40 ? x->nodes[root].name_len : 40),
                             (const char *)x->d + x->nodes[root].name);
    vtkx_attr(x, root, "type", v, sizeof v);
    if (strcmp(v, "PolyData") != 0)
        return vtkx_fail_text(x, vtkx_attr_pos(x, root, "type"), "expected type=\"PolyData\" (a .vtp centreline), found \"%s\"", v);
    if (vtkx_attr(x, root, "byte_order", v, sizeof v) == 0 && strcmp(v, "LittleEndian") && strcmp(v, "BigEndian"))
        return vtkx_fail_text(x, vtkx_attr_pos(x, root, "byte_order"), "expected byte_order=\"LittleEndian\" or \"BigEndian\", found \"%s\"", v);
    x->big_endian = !strcmp(v, "BigEndian");
    if (vtkx_attr(x, root, "header_type", v, sizeof v) == 0 && strcmp(v, "UInt32") && strcmp(v, "UInt64"))
        return vtkx_fail_text(x, vtkx_attr_pos(x, root, "header_type"), "expected header_type=\"UInt32\" or \"UInt64\", found \"%s\"", v);
    x->header64 = !strcmp(v, "UInt64");
    if (vtkx_attr(x, root, "compressor", v, sizeof v) == 0 && v[0]) {
        if (strcmp(v, "vtkZLibDataCompressor") != 0)
            return vtkx_fail_text(x, vtkx_attr_pos(x, root, "compressor"), "expected compressor=\"vtkZLibDataCompressor\" or none, found \"%s\"", v);
        x->zlib = 1;
    }
    size_t poly = vtkx_child(x, root, "PolyData", NONE);
    if (poly == NONE) return vtkx_fail_text(x, x->nodes[root].pos, "expected a <PolyData> element in <VTKFile>, found none");
    int index = 0;
    for (size_t p = vtkx_child(x, poly, "Piece", NONE); p != NONE; p = vtkx_child(x, poly, "Piece", p), index++)
        if (read_piece(x, p, index, pl) != 0) return -1;
    if (index == 0) return vtkx_fail_text(x, x->nodes[poly].pos, "expected a <Piece> in <PolyData>, found none");
    static const char *const HOW[] = {"ascii", "binary", "appended raw", "appended base64", "zlib"};
    size_t o = (size_t)snprintf(pl->format, sizeof pl->format, "VTK XML PolyData (");
    for (int i = 0; i < 5; i++)
        if (x->seen[i]) o += (size_t)snprintf(pl->format + o, sizeof pl->format - o, "%s, ", HOW[i]);
    snprintf(pl->format + o, sizeof pl->format - o, "%s, %s)", x->header64 ? "UInt64 headers" : "UInt32 headers",
             x->big_endian ? "big-endian" : "little-endian");
    return 0;
}

int tg_vtk_xml_parse(const unsigned char *data, size_t size, const char *name, tg_polylines *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    xml x = {0};
    x.d = data, x.n = size, x.name = name, x.err = err;
    int rc = vtkx_parse(&x);
    if (rc == 0) rc = read_vtkfile(&x, out);
    free(x.nodes);
    free(x.attrs);
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
