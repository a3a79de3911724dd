/* 3dgen/pages.h - a tg_allocator that asks the system for large pages, for
 * the mesh, the framebuffer and the context's scratch. Outside the core.
 *
 *   tg_allocator big = tg_large_page_allocator();
 *   options.allocator = big;              (tg_tube_build)
 *   tg_framebuffer_init_with(&fb, w, h, big);
 *   tg_context_init(&ctx, &fb);           (its scratch from big too)
 *
 * Links against: the C library only (mmap and madvise on Linux).
 */
#ifndef TG_PAGES_H
#define TG_PAGES_H

#include "3dgen/render.h"

/* On Linux, blocks of 2 MiB or more come 2 MiB-aligned, with their whole
 * 2 MiB pages marked MADV_HUGEPAGE; smaller blocks, and every block
 * elsewhere, come from malloc. */
tg_allocator tg_large_page_allocator(void);

#endif
