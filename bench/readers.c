#define _POSIX_C_SOURCE 200809L /* clock_gettime */
/* make bench, real data: a 3000-point centreline as VMTK writes it (VTK
 * XML, appended raw, zlib, UInt64 headers, MaximumInscribedSphereRadius;
 * two centrelines from one inlet, each repeating the shared trunk, in steps
 * of 0.035 against a radius of 2 to 4.5, with jitter) and a 3000-sample
 * SWC neuron, both made here from a fixed seed: the time to read and build
 * each (median of 7) and its frame times at 500x500 at the default level of
 * detail (median of 50 frames per view, the views taking turns). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "3dgen/model.h"
#include "3dgen/pages.h"
#include "3dgen/polylines.h"
#include "3dgen/pool.h"
#include "3dgen/scene.h"
#include "timing.h"

#define POINTS 3000
#define FRAMES 50

typedef struct { char *data; size_t size, cap; } buffer;

static void put(buffer *b, const void *p, size_t n)
{
    if (b->size + n > b->cap) {
        b->cap = (b->size + n) * 2;
        b->data = realloc(b->data, b->cap);
        if (!b->data) exit(1);
    }
    memcpy(b->data + b->size, p, n);
    b->size += n;
}

static void put_text(buffer *b, const char *s) { put(b, s, strlen(s)); }

static void put_u64_le(buffer *b, uint64_t v)
{
    unsigned char bytes[8];
    for (int i = 0; i < 8; i++) bytes[i] = (unsigned char)(v >> (8 * i));
    put(b, bytes, 8);
}

/* A fixed-seed generator (a 64-bit LCG), so every run reads the same file. */
static double uniform(uint64_t *state)
{
    *state = *state * 6364136223846793005u + 1442695040888963407u;
    return (double)(*state >> 11) / 9007199254740992.0;
}

/* One array as VTK's zlib compressor writes it: a header of UInt64 block
 * count, block size, last block size and compressed size, then the block. */
static void put_compressed(buffer *appended, const void *raw, size_t n)
{
    uLongf packed_size = compressBound((uLong)n);
    unsigned char *packed = malloc(packed_size);
    if (!packed || compress2(packed, &packed_size, raw, (uLong)n, 6) != Z_OK) exit(1);
    put_u64_le(appended, 1);
    put_u64_le(appended, n);
    put_u64_le(appended, n);
    put_u64_le(appended, packed_size);
    put(appended, packed, packed_size);
    free(packed);
}

static void put_le(unsigned char *out, uint64_t v, int bytes)
{
    for (int i = 0; i < bytes; i++) out[i] = (unsigned char)(v >> (8 * i));
}

/* The point of centreline `line` at step i: a trunk along z for the first
 * 1000 steps, then a branch curving away to +x (line 0) or -x (line 1). */
static void vmtk_point(int line, int i, uint64_t *seed, float xyz[3], double *radius)
{
    const double step = 0.035;
    double x = 0, z = step * i;
    if (i > 1000) {
        double t = step * (i - 1000);
        x = (line ? -1 : 1) * t * t / 20;
    }
    *radius = i > 1000 ? 2.0 + 2.5 * (1500 - i) / 500.0 * 0.4 : 4.5 - 0.5 * i / 1000.0;
    xyz[0] = (float)(x + (uniform(seed) - 0.5) * 0.01);
    xyz[1] = (float)((uniform(seed) - 0.5) * 0.01);
    xyz[2] = (float)(z + (uniform(seed) - 0.5) * 0.004);
}

static buffer make_vmtk_vtp(void)
{
    enum { PER_LINE = POINTS / 2 };
    unsigned char *points = malloc(POINTS * 12), *radii = malloc(POINTS * 8), *conn = malloc(POINTS * 8), offs[16];
    if (!points || !radii || !conn) exit(1);
    uint64_t seed = 2003;
    for (int line = 0; line < 2; line++)
        for (int i = 0; i < PER_LINE; i++) {
            int k = line * PER_LINE + i;
            float xyz[3];
            double r;
            vmtk_point(line, i, &seed, xyz, &r);
            for (int c = 0; c < 3; c++) {
                uint32_t bits;
                memcpy(&bits, &xyz[c], 4);
                put_le(points + 12 * k + 4 * c, bits, 4);
            }
            uint64_t rbits;
            memcpy(&rbits, &r, 8);
            put_le(radii + 8 * k, rbits, 8);
            put_le(conn + 8 * k, (uint64_t)k, 8);
        }
    put_le(offs, PER_LINE, 8);
    put_le(offs + 8, POINTS, 8);
    buffer appended = {0}, file = {0};
    size_t at[4];
    at[0] = appended.size, put_compressed(&appended, radii, POINTS * 8);
    at[1] = appended.size, put_compressed(&appended, points, POINTS * 12);
    at[2] = appended.size, put_compressed(&appended, conn, POINTS * 8);
    at[3] = appended.size, put_compressed(&appended, offs, 16);
    char head[2048];
    snprintf(head, sizeof head,
             "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
             "compressor=\"vtkZLibDataCompressor\">\n  <PolyData>\n"
             "    <Piece NumberOfPoints=\"%d\" NumberOfVerts=\"0\" NumberOfLines=\"2\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
             "      <PointData Scalars=\"MaximumInscribedSphereRadius\">\n"
             "        <DataArray type=\"Float64\" Name=\"MaximumInscribedSphereRadius\" format=\"appended\" offset=\"%zu\"/>\n"
             "      </PointData>\n      <Points>\n"
             "        <DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\"%zu\"/>\n"
             "      </Points>\n      <Lines>\n"
             "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"%zu\"/>\n"
             "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"%zu\"/>\n"
             "      </Lines>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _",
             POINTS, at[0], at[1], at[2], at[3]);
    put_text(&file, head);
    put(&file, appended.data, appended.size);
    put_text(&file, "\n  </AppendedData>\n</VTKFile>\n");
    free(appended.data), free(points), free(radii), free(conn);
    return file;
}

/* A neuron of POINTS samples: a one-point soma, then dendrites grown
 * sample by sample, each step a little turn, forking now and then. */
static buffer make_neuron_swc(void)
{
    buffer file = {0};
    put_text(&file, "# made by bench/readers.c: n type x y z radius parent\n1 1 0 0 0 8 -1\n");
    typedef struct { double x, y, z, dx, dy, dz, r; int id, type; } tip;
    tip tips[64];
    int count = 0, n = 1;
    uint64_t seed = 1887;
    /* Six neurites leaving the soma 60 degrees apart (cos, sin), the first an axon. */
    static const double DIR[6][2] = {{1, 0}, {0.5, 0.8660254}, {-0.5, 0.8660254}, {-1, 0}, {-0.5, -0.8660254}, {0.5, -0.8660254}};
    for (int d = 0; d < 6; d++)
        tips[count++] = (tip){.x = 8 * DIR[d][0], .y = 8 * DIR[d][1], .dx = DIR[d][0], .dy = DIR[d][1], .dz = 0.1, .r = 1.5, .id = 1,
                              .type = d == 0 ? 2 : 3};
    while (n < POINTS) {
        tip *t = &tips[(int)(uniform(&seed) * count)];
        t->dx += (uniform(&seed) - 0.5) * 0.3, t->dy += (uniform(&seed) - 0.5) * 0.3, t->dz += (uniform(&seed) - 0.5) * 0.3;
        t->x += 2 * t->dx, t->y += 2 * t->dy, t->z += 2 * t->dz;
        t->r = t->r > 0.3 ? t->r * 0.998 : t->r;
        char line[160];
        snprintf(line, sizeof line, "%d %d %.4f %.4f %.4f %.4f %d\n", ++n, t->type, t->x, t->y, t->z, t->r, t->id);
        put_text(&file, line);
        t->id = n;
        if (count < 64 && uniform(&seed) < 0.01) {
            tips[count] = *t;
            tips[count].dx = -t->dy, tips[count].dy = t->dx;
            count++;
        }
    }
    return file;
}

typedef int (*reader)(const unsigned char *, size_t, const char *, tg_polylines *, tg_error *);

/* Read, made into paths, built on every core into large pages (as 3dgen does). */
static int read_and_build(reader read, const buffer *file, const char *name, tg_centreline *line, tg_tube *tube, tg_pool *pool)
{
    tg_error err;
    tg_polylines pl;
    if (read((const unsigned char *)file->data, file->size, name, &pl, &err) != 0) {
        fprintf(stderr, "%s\n", err.message);
        return -1;
    }
    tg_polylines_options opt = {0};
    tg_polylines_result res;
    int rc = tg_polylines_to_centreline(&pl, name, &opt, line, &res, &err);
    tg_polylines_free(&pl);
    if (rc == 0) {
        tg_tube_options topt = tg_tube_defaults(line);
        topt.executor = tg_pool_executor(pool);
        topt.allocator = tg_large_page_allocator();
        rc = tg_tube_build(line, &topt, tube, &err);
        if (rc != 0) tg_centreline_free(line);
    }
    if (rc != 0) fprintf(stderr, "%s\n", err.message);
    return rc;
}

static void run(const char *name, reader read, const buffer *file)
{
    double builds[7];
    tg_centreline line;
    tg_tube tube;
    tg_pool *build_pool = tg_pool_create(0);
    for (int i = 0; i < 7; i++) {
        double t0 = bench_now();
        if (read_and_build(read, file, name, &line, &tube, build_pool) != 0) exit(1);
        builds[i] = bench_now() - t0;
        if (i < 6) tg_tube_free(&tube), tg_centreline_free(&line);
    }
    double build_ms = bench_percentile(builds, 7, 0.5) * 1e3;
    tg_pool_destroy(build_pool);
    tg_scene scene = tg_scene_make(&line, &tube);
    tg_style style = tg_style_for(TG_PRESET_DEFAULT);
    tg_view views[2] = {tg_view_start(), tg_view_start()};
    views[1].kind = TG_VIEW_FRONT;
    const char *view_names[2] = {"start", "front"};
    int threads[2] = {1, tg_cpu_count()};
    for (int th = 0; th < (threads[1] > 1 ? 2 : 1); th++) {
        tg_framebuffer fb;
        tg_framebuffer_init(&fb, 500, 500);
        tg_context ctx;
        tg_context_init(&ctx, &fb);
        tg_pool *pool = tg_pool_create(threads[th]);
        ctx.executor = tg_pool_executor(pool);
        double times[2][FRAMES];
        for (int k = 0; k < 2; k++) tg_render_main(&ctx, &scene, &views[k], &style);  /* warm up */
        for (int first = 0; first < FRAMES; first += 5)
            for (int k = 0; k < 2; k++)
                for (int f = first; f < first + 5; f++) {
                    double t0 = bench_now();
                    tg_render_main(&ctx, &scene, &views[k], &style);
                    times[k][f] = bench_now() - t0;
                }
        for (int k = 0; k < 2; k++) {
            double med = bench_percentile(times[k], FRAMES, 0.5) * 1e3;
            printf("%-26s %6d %13.1f   %-6s %3d %10.2f %8.1f\n", name, POINTS, build_ms, view_names[k], threads[th], med, 1e3 / med);
        }
        tg_context_free(&ctx);
        tg_framebuffer_free(&fb);
        tg_pool_destroy(pool);
    }
    tg_tube_free(&tube);
    tg_centreline_free(&line);
}

int main(void)
{
    buffer vtp = make_vmtk_vtp(), swc = make_neuron_swc();
    printf("%-26s %6s %13s   %-6s %3s %10s %8s\n", "real data (500x500, lod on)", "points", "read+build ms", "view", "thr", "median ms",
           "fps");
    run("VMTK-like .vtp (zlib)", tg_vtk_xml_parse, &vtp);
    run("neuron .swc", tg_swc_parse, &swc);
    free(vtp.data), free(swc.data);
    return 0;
}
