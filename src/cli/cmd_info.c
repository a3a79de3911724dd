/* 3dgen info FILE: what the file holds and what would be built from it. */
#include "cli.h"

/* A box as "x 0 to 10, y -1 to 1, z 0 to 5": each axis's least and
 * greatest centre ("(a) to (b)" read like a path's start and end). */
static const char *bounds_text(tg_bounds b, char *buf, size_t size)
{
    snprintf(buf, size, "x %g to %g, y %g to %g, z %g to %g", b.min.x, b.max.x, b.min.y, b.max.y, b.min.z, b.max.z);
    return buf;
}

int cmd_info(int argc, char **argv)
{
    cli_options o;
    if (cli_parse(&o, "info", argc, argv, 2) != 0) return EXIT_USAGE;
    if (o.help) {
        cli_help(&o);
        return EXIT_OK;
    }
    tg_centreline line;
    tg_tube tube;
    cli_source src;
    if (cli_load_source(&o, &line, &tube, &src) != 0) return EXIT_INPUT;
    tg_bounds b = tg_centreline_bounds(&line);
    double length = 0, rmin = line.rows[0].minor, rmax = line.rows[0].major;
    for (size_t p = 0; p < line.path_count; p++) length += tg_path_length(&line, &line.paths[p]);
    /* Either radius of a 9-column row may be the larger: a "major" smaller
     * than the "minor" is an ellipse turned a quarter, not an error. */
    for (size_t i = 0; i < line.row_count; i++) {
        const tg_row *r = &line.rows[i];
        double small = r->minor < r->major ? r->minor : r->major, large = r->minor < r->major ? r->major : r->minor;
        if (small < rmin) rmin = small;
        if (large > rmax) rmax = large;
    }
    const char *format = line.has_angle ? (line.has_minor ? "thesis revised (x y z angle major minor r g b)" : "thesis (x y z angle radius r g b)")
                                        : (line.has_color ? "x y z radius r g b" : "x y z radius");
    char shown[CLI_SHOWN];
    printf("file:         %s\n", cli_shown(cli_file_name(&o), shown));
    printf("format:       %s\n", src.is_polylines ? src.format : format);
    if (src.is_polylines) {
        printf("point arrays: %s\n", src.point_arrays);
        printf("cell arrays:  %s\n", src.cell_arrays);
        printf("radius from:  %s\n", src.radius);
        printf("cells:        %s\n", src.cells);
        if (src.shared_lines)  /* VMTK's lines, each from the inlet (polylines_shared.c) */
            printf("shared trunk: %zu lines sharing a trunk (their shared rows kept once, each branch from where it parts)\n",
                   src.shared_lines);
        fputs(src.details, stdout);
    }
    printf("rows:         %zu\n", line.row_count);
    printf("paths:        %zu\n", line.path_count);
    char box[200];
    printf("bounds:       %s\n", bounds_text(b, box, sizeof box));
    printf("path length:  %g\n", length);
    for (size_t p = 0; p < line.path_count && line.path_count > 1; p++) {
        tg_bounds pb = tg_path_bounds(&line, &line.paths[p]);
        printf("  path %zu:     %zu rows, length %g, %s\n", p + 1, line.paths[p].count, tg_path_length(&line, &line.paths[p]),
               bounds_text(pb, box, sizeof box));
    }
    if (line.path_count > 1) cli_print_network(&o, &line);
    printf("radius:       %g to %g\n", rmin, rmax);
    tg_tube_options t = cli_tube_options(&o, &line);
    int resampled = t.geometry == TG_GEOMETRY_AUTO && t.resample;
    printf("geometry:     %s\n", t.geometry == TG_GEOMETRY_SEED ? "seed" : "auto");
    printf("rings:        %zu%s\n", tube.ring_count, resampled ? " (the rows resampled)" : "");
    if (o.sides < 0 && tube.sides < 360)  /* the default, fewer for a large resampled tree (tg_tube_auto_sides) */
        printf("sides:        %d (the default: the most of 360, 240, 180, ... with rings x sides at most %u)\n", tube.sides,
               TG_AUTO_SIDES_VERTICES);
    else
        printf("sides:        %d\n", tube.sides);
    if (tube.junctions || tube.unjoined)
        printf("junctions:    %zu joined, %zu left as separate tubes\n", tube.junctions, tube.unjoined);
    size_t marks = tube.triangle_count - tube.wall_triangles - tube.cap_triangles - tube.join_triangles;
    char caps[64] = "", joins[64] = "";
    if (tube.cap_triangles) snprintf(caps, sizeof caps, ", %zu in caps", tube.cap_triangles);
    if (tube.join_triangles) snprintf(joins, sizeof joins, ", %zu in junctions", tube.join_triangles);
    printf("mesh:         %zu vertices, %zu triangles (%zu wall%s%s, %zu in marks)\n", tube.vertex_count, tube.triangle_count,
           tube.wall_triangles, caps, joins, marks);
    tg_tube_free(&tube);
    tg_centreline_free(&line);
    return EXIT_OK;
}
