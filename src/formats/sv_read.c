/* A SimVascular path file and the contour group that gives its radius.
 *
 * SimVascular keeps a project's paths in Paths/NAME.pth and the contour
 * groups made on them in Segmentations/NAME.ctgr (a group is named after
 * its path unless renamed), so without a file named for it the contours are
 * looked for beside the path, then there. */
#include "common.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PATH_NAME 4096

static int is_separator(char c) { return c == '/' || c == '\\'; }

/* Where the file name starts in path. */
static size_t base_start(const char *path)
{
    size_t n = strlen(path);
    while (n > 0 && !is_separator(path[n - 1])) n--;
    return n;
}

/* The places the contours of `path` may be, into a and b ("" for none):
 * DIR/NAME.ctgr, and DIR/../Segmentations/NAME.ctgr when DIR is Paths. */
static void contour_places(const char *path, char *a, char *b, size_t size)
{
    size_t base = base_start(path), n = strlen(path), dot = n;
    for (size_t i = n; i > base; i--)
        if (path[i - 1] == '.') {
            dot = i - 1;
            break;
        }
    a[0] = b[0] = 0;
    if (dot == base) dot = n;  /* a name that starts with its only dot */
    snprintf(a, size, "%.*s.ctgr", (int)dot, path);
    size_t dir = base ? base - 1 : 0, up = dir;
    while (up > 0 && !is_separator(path[up - 1])) up--;
    if (base && dir - up == 5 && memcmp(path + up, "Paths", 5) == 0)
        snprintf(b, size, "%.*sSegmentations%c%.*s.ctgr", (int)up, path, path[dir], (int)(dot - base), path + base);
}

static int exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

/* The contours in `file` made into the radius of pl. */
static int read_contours(const char *file, tg_polylines *pl, char *radius_from, size_t size, tg_error *err)
{
    unsigned char *data;
    size_t n, count;
    if (tg_read_whole_file(file, &data, &n, err) != 0) return -1;
    int rc = tg_sv_contours_radius(data, n, file, pl, &count, err);
    free(data);
    if (rc == 0) snprintf(radius_from, size, "contours %s (%zu, equal-area radius by arc length)", file, count);
    return rc;
}

int tg_sv_path_read(const char *path, const char *contours, int fixed_radius, tg_polylines *out, char *radius_from, size_t size, tg_error *err)
{
    unsigned char *data;
    size_t n;
    radius_from[0] = 0;
    memset(out, 0, sizeof *out);
    if (contours && fixed_radius) return format_fail(err, "%s: expected --contours FILE or --radius R, found both", path);
    if (strlen(path) >= MAX_PATH_NAME) return format_fail(err, "%s: expected a file name of at most %d bytes, found a longer one", path, MAX_PATH_NAME - 1);
    if (tg_read_whole_file(path, &data, &n, err) != 0) return -1;
    int rc = tg_sv_path_parse(data, n, path, out, err);
    free(data);
    if (rc != 0 || fixed_radius) return rc;
    char beside[MAX_PATH_NAME + 24], project[MAX_PATH_NAME + 24];
    contour_places(path, beside, project, sizeof beside);
    const char *file = contours ? contours : exists(beside) ? beside : project[0] && exists(project) ? project : NULL;
    if (!file) {
        format_fail(err, "%s: expected the contours that give the path's radius in %s%s%s, found none (or give --contours FILE or --radius R)", path,
                    beside, project[0] ? " or " : "", project);
        rc = -1;
    } else {
        rc = read_contours(file, out, radius_from, size, err);
    }
    if (rc != 0) tg_polylines_free(out);
    return rc;
}
