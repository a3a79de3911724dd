/* The centreline a command works on: FILE (or "-" for standard input) read
 * in the format its first bytes name (tg_format_detect), made into a tube.
 * Messages name the file; every failure is one line on stderr. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "3dgen/text.h"
#include "cli.h"

const char *cli_file_name(const cli_options *o) { return strcmp(o->file, "-") ? o->file : "<stdin>"; }

/* FILE "-": the centreline from standard input, read whole (up to the
 * parser's file limit) and parsed as "<stdin>". */
static int load_stdin(tg_centreline *line, const tg_parse_options *opt, tg_error *err)
{
    size_t cap = 1 << 16, n = 0, got;
    char *buf = malloc(cap);
    while (buf && (got = fread(buf + n, 1, cap - n, stdin)) > 0) {
        n += got;
        if (n < cap) continue;
        if (cap >= TG_MAX_FILE) {
            snprintf(err->message, sizeof err->message, "<stdin>:1:1: expected a file of at most %u MiB, found a larger one",
                     TG_MAX_FILE >> 20);
            free(buf);
            return -1;
        }
        char *bigger = realloc(buf, cap * 2);
        if (!bigger) free(buf);
        buf = bigger;
        cap *= 2;
    }
    if (!buf || ferror(stdin)) {
        snprintf(err->message, sizeof err->message, "<stdin>: cannot read: %s", buf ? strerror(errno) : "out of memory");
        free(buf);
        return -1;
    }
    int rc = tg_centreline_parse_with(buf, n, "<stdin>", opt, line, err);
    free(buf);
    return rc;
}

/* The reader's warnings, each a line on stderr as its errors are. */
static void print_warning(void *self, const char *message)
{
    (void)self;
    fprintf(stderr, "%s\n", message);
}

/* The format the first bytes (or the name) call for; text when unreadable,
 * so that the text reader says why. */
static tg_format cli_detect(const char *path)
{
    unsigned char head[4096];  /* an SWC file's first sample may follow a long header */
    size_t n = 0;
    FILE *f = fopen(path, "rb");
    if (f) {
        n = fread(head, 1, sizeof head, f);
        int bad = ferror(f);
        fclose(f);
        if (bad) return TG_FORMAT_TEXT;
    } else {
        return TG_FORMAT_TEXT;
    }
    return tg_format_detect(path, head, n);
}

/* "'A' (1), 'B' (3)" of one kind of array, or "none". */
static void list_arrays(const tg_poly_array *a, size_t n, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = 0;
    if (!n) snprintf(buf, size, "none");
    for (size_t i = 0; i < n && used < size; i++)
        used += (size_t)snprintf(buf + used, size - used, "%s'%s' (%d component%s)", i ? ", " : "", a[i].name, a[i].components,
                                 a[i].components == 1 ? "" : "s");
}

/* A file of points and line cells in the format detected; a SimVascular
 * path with the contour group giving its radius (named in radius_from). */
static int read_polylines(const cli_options *o, tg_format format, tg_polylines *pl, char *radius_from, size_t size, tg_error *err)
{
    if (format == TG_FORMAT_SV_PATH) return tg_sv_path_read(o->file, o->contours, o->radius > 0, pl, radius_from, size, err);
    unsigned char *data;
    size_t n;
    radius_from[0] = 0;
    if (tg_read_whole_file(o->file, &data, &n, err) != 0) return -1;
    int rc;
    switch (format) {
    case TG_FORMAT_VTK_LEGACY: rc = tg_vtk_legacy_parse(data, n, o->file, pl, err); break;
    case TG_FORMAT_SWC: rc = tg_swc_parse(data, n, o->file, pl, err); break;
    case TG_FORMAT_SLICER_MARKUPS: rc = tg_slicer_markups_parse(data, n, o->file, pl, err); break;
    default: rc = tg_vtk_xml_parse(data, n, o->file, pl, err); break;
    }
    free(data);
    return rc;
}

/* What 3dgen info says of a file of points and lines. */
static void describe(const tg_polylines *pl, const tg_polylines_result *res, const char *contours, cli_source *src)
{
    snprintf(src->format, sizeof src->format, "%s", pl->format);
    list_arrays(pl->point_arrays, pl->point_array_count, src->point_arrays, sizeof src->point_arrays);
    list_arrays(pl->cell_arrays, pl->cell_array_count, src->cell_arrays, sizeof src->cell_arrays);
    snprintf(src->radius, sizeof src->radius, "%s", contours[0] ? contours : res->radius_from);
    snprintf(src->cells, sizeof src->cells, "%zu line cells%s%s, %zu used", pl->cell_count, res->stitched ? " (two-point segments, joined)" : "",
             res->duplicate_groups ? " (VMTK groups: one copy of each GroupIds segment)" : "", res->cells_used);
    src->shared_lines = res->shared_lines;
    snprintf(src->details, sizeof src->details, "%s", pl->details);
    src->is_polylines = 1;
}

/* A VTK, SWC, SimVascular or 3D Slicer file: read into points and cells,
 * made into paths, and coloured (--color-by) while its point arrays are at
 * hand. */
static int load_polylines(const cli_options *o, tg_format format, tg_centreline *line, cli_source *src, tg_error *err)
{
    char shown[CLI_SHOWN];
    if (o->path_column) {
        snprintf(err->message, sizeof err->message, "%s: --path-column: expected a text centreline file, found a VTK file, whose cells are its paths",
                 cli_shown(cli_file_name(o), shown));
        return -1;
    }
    tg_polylines pl;
    char contours[TG_POLY_NAME + 32];
    if (read_polylines(o, format, &pl, contours, sizeof contours, err) != 0) return -1;
    size_t *point_of_row = NULL;
    tg_polylines_options opt = {.radius_array = o->radius_array, .radius = o->radius, .point_of_row = o->color_by ? &point_of_row : NULL};
    tg_polylines_result res;
    int rc = tg_polylines_to_centreline(&pl, o->file, &opt, line, &res, err);
    if (rc == 0) {
        describe(&pl, &res, contours, src);
        src->colored = o->color_by != NULL;
        rc = cli_color_rows(o, cli_shown(o->file, shown), line, &pl, point_of_row, &src->legend, err);
        if (rc != 0) tg_centreline_free(line);
    }
    free(point_of_row);
    tg_polylines_free(&pl);
    return rc;
}

/* A text centreline (warnings printed as they come): radius and distance
 * are all it has to colour by. */
static int load_text(const cli_options *o, tg_centreline *line, cli_source *src, tg_error *err)
{
    char shown[CLI_SHOWN];
    cli_job job = {o, 0};
    if (o->radius_array || o->radius > 0) {
        snprintf(err->message, sizeof err->message,
                 "%s: %s: expected a file of points and lines (.vtk, .vtp, .swc, .pth, .mrk.json), found a text centreline, which gives its own radius",
                 cli_shown(cli_file_name(o), shown), o->radius_array ? "--radius-array" : "--radius");
        return -1;
    }
    tg_parse_options opt = {.path_column = o->path_column, .warn = print_warning, .check = cli_rows_check, .check_self = &job};
    int rc = !strcmp(o->file, "-") ? load_stdin(line, &opt, err) : tg_centreline_load_with(o->file, &opt, line, err);
    if (rc != 0) return -1;
    src->colored = o->color_by != NULL;
    if (cli_color_rows(o, cli_shown(cli_file_name(o), shown), line, NULL, NULL, &src->legend, err) == 0) return 0;
    tg_centreline_free(line);
    return -1;
}

int cli_load_source(const cli_options *o, tg_centreline *line, tg_tube *tube, cli_source *src)
{
    tg_error err;
    char shown[CLI_SHOWN];
    cli_source unused;
    if (!src) src = &unused;
    memset(src, 0, sizeof *src);
    tg_format format = !strcmp(o->file, "-") ? TG_FORMAT_TEXT : cli_detect(o->file);
    int rc = -1;
    if (o->contours && format != TG_FORMAT_SV_PATH)
        snprintf(err.message, sizeof err.message, "%s: --contours: expected a SimVascular path (.pth), found another kind of file",
                 cli_shown(cli_file_name(o), shown));
    else
        rc = format == TG_FORMAT_TEXT ? load_text(o, line, src, &err) : load_polylines(o, format, line, src, &err);
    if (rc != 0) {
        fprintf(stderr, "%s\n", err.message);
        return -1;
    }
    return cli_build_tube(o, line, tube, cli_shown(cli_file_name(o), shown));
}

int cli_load(const cli_options *o, tg_centreline *line, tg_tube *tube) { return cli_load_source(o, line, tube, NULL); }
