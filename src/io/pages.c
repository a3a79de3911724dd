/* Large pages for the big arrays (3dgen/pages.h).
 *
 * A frame from outside at full detail reads some 8 MB of vertex positions
 * and fills a batch of set-up triangles of 15 MB. In 4 KiB pages that is
 * thousands of address translations that miss the processor's TLB, and in
 * a virtual machine each miss walks two page tables. With transparent huge
 * pages (Linux, "madvise" mode) one 2 MiB page covers 512 of them.
 * Measured on the 2-core machine of make bench, the same frames drawn one
 * way and the other in one process: at 500x500, full detail from outside
 * 2-10% less time, the default level of detail 2-6% less; at 1920x1080 up
 * to 15% less; the mesh build, much of which is the kernel handing over
 * fresh pages, about 18% less. The pages are only where the memory lies:
 * every byte drawn is the same with any allocator.
 *
 * The kernel may not have a huge page at hand; then the block simply stays
 * in small pages. Fresh huge pages can also cost more to hand over than
 * they save: on that machine, after some 20 seconds idle, a one-frame
 * render at full detail spent 0.3 s more in the kernel. So 3dgen uses them
 * for the commands that draw many frames (src/cli/options.c,
 * cli_allocator). */
#define _DEFAULT_SOURCE  /* madvise and MADV_HUGEPAGE, posix_memalign */
#include "3dgen/pages.h"

#include <stdlib.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#if defined(__linux__) && defined(MADV_HUGEPAGE)
#define HUGE_PAGE ((size_t)2 << 20)

static void *large_alloc(void *self, size_t size)
{
    (void)self;
    if (size < HUGE_PAGE) return malloc(size);
    void *p = NULL;
    if (posix_memalign(&p, HUGE_PAGE, size) != 0) return NULL;
    /* Only the whole 2 MiB pages: the tail stays in small pages, so that it
     * is not rounded up. A block used only in part still takes whole 2 MiB
     * pages where it is touched (7 MB more for a full-detail frame at
     * 500x500, mostly the batch's item slots). The advice may be refused;
     * the block works the same in small pages. */
    (void)madvise(p, size / HUGE_PAGE * HUGE_PAGE, MADV_HUGEPAGE);
    return p;
}
#else
static void *large_alloc(void *self, size_t size)
{
    (void)self;
    return malloc(size);
}
#endif

static void large_release(void *self, void *p)
{
    (void)self;
    free(p);  /* posix_memalign's blocks are freed like malloc's */
}

tg_allocator tg_large_page_allocator(void) { return (tg_allocator){large_alloc, large_release, NULL}; }
