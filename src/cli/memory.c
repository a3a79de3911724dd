/* --max-memory: every command works out the memory its job will need (the
 * rows, the mesh, the framebuffers and the threads' scratch) before it
 * takes any of it, and refuses, with the figure, a job over the limit:
 * rather a clear message than a machine brought to its knees or a process
 * killed by the kernel. The default is three quarters of the physical
 * memory, read here (the core only receives the numbers). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#ifndef _WIN32
#include <unistd.h>
#endif

#include "3dgen/text.h"
#include "cli.h"

/* Where the physical memory cannot be read. */
#define FALLBACK_MEMORY ((size_t)4 << 30)
/* A thread's stack and its share of the pool, at most (per-thread scratch). */
#define PER_THREAD ((size_t)8 << 20)

size_t cli_default_max_memory(void)
{
#if !defined(_WIN32) && defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0 && (double)pages * (double)page < (double)((size_t)-1 / 2))
        return (size_t)pages * (size_t)page / 4 * 3;
#endif
    return FALLBACK_MEMORY;
}

/* SIZE is a decimal number (as every option's, tg_parse_decimal: no 0x10,
 * inf or leading space) and an optional unit K, M, G or T (powers of 1024,
 * any case, B after it allowed: 8G and 8GB alike). At least 1 MiB. */
int cli_read_memory_size(const char *value, size_t *bytes)
{
    static const char units[] = "KMGT";
    size_t length = strlen(value);
    double unit = 1, v;
    if (length && (value[length - 1] == 'B' || value[length - 1] == 'b')) length--;
    const char *u = length ? strchr(units, value[length - 1] >= 'a' && value[length - 1] <= 'z' ? value[length - 1] - 'a' + 'A' : value[length - 1]) : NULL;
    if (u && *u) {
        for (const char *p = units; p <= u; p++) unit *= 1024;
        length--;
    } else if (length < strlen(value)) {
        return -1;  /* a B with no unit before it */
    }
    if (!length || tg_parse_decimal(value, length, &v) != 0) return -1;
    if (!(v * unit >= 1 << 20) || !(v * unit < 1e18)) return -1;
    *bytes = (size_t)(v * unit);
    return 0;
}

/* 1.5 GiB, 512 MiB. */
static const char *bytes_text(size_t bytes, char buf[32])
{
    double gib = (double)bytes / (1 << 30), mib = (double)bytes / (1 << 20);
    if (gib >= 1) snprintf(buf, 32, gib == (double)(size_t)gib ? "%.0f GiB" : "%.1f GiB", gib);
    else snprintf(buf, 32, mib == (double)(size_t)mib ? "%.0f MiB" : "%.1f MiB", mib);
    return buf;
}

static size_t limit_of(const cli_options *o) { return o->max_memory_given ? o->max_memory : cli_default_max_memory(); }

/* The threads that draw at once, and the frames drawn at once (fly: one a
 * thread; the other drawing commands one; info and export none). */
static int thread_count(const cli_options *o)
{
    int threads = o->threads > 0 ? o->threads : tg_cpu_count();
    return threads > TG_MAX_THREADS ? TG_MAX_THREADS : threads;
}

static int frames_at_once(const cli_options *o)
{
    if (!strcmp(o->command, "info") || !strcmp(o->command, "export")) return 0;
    return !strcmp(o->command, "fly") ? thread_count(o) : 1;
}

/* The job beside the mesh: the frames drawn at once and the threads. */
static double frame_bytes(const cli_options *o, size_t vertices, size_t triangles)
{
    int frames = frames_at_once(o);
    double bytes = (double)thread_count(o) * PER_THREAD;
    double overdraw = o->stage == TG_STAGE_OVERDRAW ? 4.0 * o->width * o->height : 0;  /* its counter per pixel */
    if (frames) bytes += frames * ((double)tg_context_bytes(vertices, triangles, o->width, o->height) + overdraw);
    return bytes;
}

static int refuse(const cli_options *o, tg_error *err, int at_least, double need, size_t vertices)
{
    char a[32], b[32], what[160];
    int frames = frames_at_once(o), threads = thread_count(o);
    int n = snprintf(what, sizeof what, "a mesh of %s%zu vertices", at_least ? "at least " : "", vertices);
    if (frames && n > 0 && (size_t)n < sizeof what)
        n += snprintf(what + n, sizeof what - (size_t)n, ", --size %dx%d", o->width, o->height);
    if (threads > 1 && n > 0 && (size_t)n < sizeof what)
        snprintf(what + n, sizeof what - (size_t)n, ", %d threads", threads);
    snprintf(err->message, sizeof err->message, "3dgen %s: this job needs about %s (%s), over %s %s", o->command,
             bytes_text((size_t)need, a), what,
             o->max_memory_given ? "--max-memory" : "the default --max-memory (three quarters of the memory) of",
             bytes_text(limit_of(o), b));
    return -1;
}

/* Before any row is stored: the mesh has at least a ring of `sides`
 * vertices per row, whatever the geometry and normals. */
int cli_rows_check(void *self, size_t rows, tg_error *err)
{
    cli_job *job = self;
    const cli_options *o = job->o;
    size_t sides = (size_t)(o->sides >= 0 ? o->sides : tg_tube_defaults(&(tg_centreline){0}).sides);
    double vertices = (double)rows * (double)sides;
    if (vertices > TG_MAX_VERTICES) {
        size_t fit = TG_MAX_VERTICES / rows;
        if (fit < TG_MIN_SIDES)
            snprintf(err->message, sizeof err->message,
                     "%s: expected at most %u rows (a mesh of at most %u vertices at --sides %d, the fewest), found %zu",
                     o->file, TG_MAX_VERTICES / TG_MIN_SIDES, TG_MAX_VERTICES, TG_MIN_SIDES, rows);
        else
            snprintf(err->message, sizeof err->message,
                     "%s: expected a mesh of at most %u vertices, found at least %.0f (%zu rows at --sides %zu): use --sides %zu or fewer",
                     o->file, TG_MAX_VERTICES, vertices, rows, sides, fit);
        return -1;
    }
    size_t v = (size_t)vertices, triangles = v * 2;
    double need = (double)tg_tube_bytes(rows, rows, v, triangles) + frame_bytes(o, v, triangles);
    if (need > (double)limit_of(o)) {
        job->own_message = 1;
        return refuse(o, err, 1, need, v);
    }
    return 0;
}

/* Once the rings are made: the mesh's exact size. */
int cli_mesh_check(void *self, const tg_mesh_need *mesh, tg_error *err)
{
    cli_job *job = self;
    double need = (double)mesh->bytes + frame_bytes(job->o, mesh->vertices, mesh->triangles);
    if (need > (double)limit_of(job->o)) {
        job->own_message = 1;
        return refuse(job->o, err, 0, need, mesh->vertices);
    }
    return 0;
}
