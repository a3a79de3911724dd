/* 3dgen/pool.h - a pool of worker threads for the renderer's tg_executor
 * (POSIX threads; on Windows, MinGW's winpthreads). Outside the core.
 * Links against: pthreads (-lpthread). */
#ifndef TG_POOL_H
#define TG_POOL_H

#include "3dgen/render.h"

typedef struct tg_pool tg_pool;

/* threads <= 0: the number of processors. NULL when only one thread is
 * asked for or none can be started: then work runs on the caller's thread. */
tg_pool *tg_pool_create(int threads);
void tg_pool_destroy(tg_pool *pool);
/* An executor running tasks on the pool (or serially for a NULL pool). */
tg_executor tg_pool_executor(tg_pool *pool);
int tg_cpu_count(void);

#endif
