/* Mesh export. OBJ (Wavefront, text: v, vn, f with v//vn), PLY (binary little
 * endian, x y z nx ny nz as float, red green blue as uchar) and STL (binary:
 * 80-byte header, triangle count, per triangle its normal, three vertices
 * and a zero attribute). Numbers are written byte by byte in little-endian
 * order, so the files are the same on every CPU. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "3dgen/export.h"
#include "3dgen/image.h"

int tg_export_format_for(const char *path)
{
    size_t n = strlen(path);
    if (n < 5) return -1;
    const char *ext = path + n - 4;
    if (!strcmp(ext, ".obj")) return TG_EXPORT_OBJ;
    if (!strcmp(ext, ".ply")) return TG_EXPORT_PLY;
    if (!strcmp(ext, ".stl")) return TG_EXPORT_STL;
    return -1;
}

static void put_u32(FILE *f, uint32_t v)
{
    unsigned char b[4] = {(unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16), (unsigned char)(v >> 24)};
    fwrite(b, 1, 4, f);
}

static void put_f32(FILE *f, float x)
{
    uint32_t v;
    memcpy(&v, &x, 4);
    put_u32(f, v);
}

static const float *vertex(const tg_tube *t, uint32_t i) { return t->positions + 3 * (size_t)i; }

static void write_obj(FILE *f, const tg_tube *t)
{
    fprintf(f, "# 3Dgen tube mesh: %zu vertices, %zu triangles\n", t->vertex_count, t->triangle_count);
    for (size_t i = 0; i < t->vertex_count; i++)
        fprintf(f, "v %.6g %.6g %.6g\n", t->positions[3 * i], t->positions[3 * i + 1], t->positions[3 * i + 2]);
    for (size_t i = 0; i < t->vertex_count; i++)
        fprintf(f, "vn %.6g %.6g %.6g\n", t->normals[3 * i], t->normals[3 * i + 1], t->normals[3 * i + 2]);
    for (size_t i = 0; i < t->triangle_count; i++) {
        const uint32_t *x = t->indices + 3 * i;
        fprintf(f, "f %u//%u %u//%u %u//%u\n", x[0] + 1, x[0] + 1, x[1] + 1, x[1] + 1, x[2] + 1, x[2] + 1);
    }
}

static void write_ply(FILE *f, const tg_tube *t)
{
    fprintf(f, "ply\nformat binary_little_endian 1.0\ncomment made by 3Dgen\n"
               "element vertex %zu\n"
               "property float x\nproperty float y\nproperty float z\n"
               "property float nx\nproperty float ny\nproperty float nz\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\n"
               "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
            t->vertex_count, t->triangle_count);
    for (size_t i = 0; i < t->vertex_count; i++) {
        for (int k = 0; k < 3; k++) put_f32(f, t->positions[3 * i + k]);
        for (int k = 0; k < 3; k++) put_f32(f, t->normals[3 * i + k]);
        unsigned char rgb[3];
        for (int k = 0; k < 3; k++) rgb[k] = tg_unit_to_byte(t->colors[4 * i + k]);
        fwrite(rgb, 1, 3, f);
    }
    for (size_t i = 0; i < t->triangle_count; i++) {
        fputc(3, f);
        for (int k = 0; k < 3; k++) put_u32(f, t->indices[3 * i + k]);
    }
}

static void write_stl(FILE *f, const tg_tube *t)
{
    char header[80];
    memset(header, 0, sizeof header);
    snprintf(header, sizeof header, "3Dgen tube mesh, binary STL");
    fwrite(header, 1, sizeof header, f);
    put_u32(f, (uint32_t)t->triangle_count);
    for (size_t i = 0; i < t->triangle_count; i++) {
        const uint32_t *x = t->indices + 3 * i;
        const float *a = vertex(t, x[0]), *b = vertex(t, x[1]), *c = vertex(t, x[2]);
        tg_vec3 n = tg_v3_normalize(tg_v3_cross(tg_v3(b[0] - a[0], b[1] - a[1], b[2] - a[2]),
                                                tg_v3(c[0] - a[0], c[1] - a[1], c[2] - a[2])));
        put_f32(f, n.x), put_f32(f, n.y), put_f32(f, n.z);
        for (int k = 0; k < 3; k++) put_f32(f, a[k]);
        for (int k = 0; k < 3; k++) put_f32(f, b[k]);
        for (int k = 0; k < 3; k++) put_f32(f, c[k]);
        fputc(0, f), fputc(0, f);
    }
}

int tg_export_with(const char *path, tg_export_format format, const tg_tube *t, const tg_temp_hook *hook, char *err, size_t n)
{
    if (format == TG_EXPORT_STL && t->triangle_count > UINT32_MAX) {
        snprintf(err, n, "cannot write %s: STL holds at most %u triangles", path, UINT32_MAX);
        return -1;
    }
    tg_atomic_file out;
    if (tg_atomic_open(&out, path, hook, err, n) != 0) return -1;
    switch (format) {
    case TG_EXPORT_OBJ: write_obj(out.f, t); break;
    case TG_EXPORT_PLY: write_ply(out.f, t); break;
    default: write_stl(out.f, t); break;
    }
    return tg_atomic_commit(&out, err, n);
}

int tg_export(const char *path, tg_export_format format, const tg_tube *t, char *err, size_t n)
{
    return tg_export_with(path, format, t, NULL, err, n);
}
