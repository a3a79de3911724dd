/* A fixed pool of worker threads. run() hands out task numbers under a
 * mutex; the caller's thread works too. Which thread runs a task never
 * matters to the result: tasks write disjoint memory.
 *
 * It matters to the caches. A batch's phases run in turn over the same
 * data (vertex blocks, then set-up parts over those vertices, then the
 * framebuffer's stripes, batch after batch), so thread t of T starts every
 * run on the t-th T-th of its tasks, in order, and only when that share is
 * done takes tasks from the end of the largest share left: thread t keeps
 * meeting the memory it touched in the phase before. Handing out tasks
 * from one shared counter instead was some 2% slower inside the tube and
 * 6-8% outside at the default level of detail, and 3% faster at full
 * detail (500x500, 2 threads).
 *
 * A frame runs the pool a few dozen times, a millisecond or less apart, and
 * a sleeping thread takes some 80 microseconds to wake (measured on the
 * 2-core machine of make bench): so after a run a worker first watches for
 * the next one for up to SPIN_NS, yielding the core, and only then sleeps;
 * and the caller, its share done, watches the last tasks finish the same
 * way before it sleeps. */
#define _POSIX_C_SOURCE 200809L
#include "3dgen/pool.h"

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <time.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <unistd.h>
#endif

typedef struct share { size_t next, end; } share;  /* tasks [next, end) not yet taken */
typedef struct worker_arg { struct tg_pool *pool; int self; } worker_arg;

struct tg_pool {
    pthread_t *workers;
    worker_arg *args;
    share *shares;            /* one per thread, the caller's first */
    int count;                /* workers running */
    pthread_mutex_t lock;
    pthread_cond_t wake, done;
    tg_task_fn fn;
    void *data;
    size_t total;
    atomic_size_t finished;   /* written under the lock; read without it while the caller waits */
    atomic_ulong generation;  /* written under the lock; read without it while spinning */
    atomic_int quit;
};

int tg_cpu_count(void)
{
#ifdef _WIN32
    SYSTEM_INFO info;
    GetSystemInfo(&info);
    long n = (long)info.dwNumberOfProcessors;
#else
    long n = sysconf(_SC_NPROCESSORS_ONLN);
#endif
    return n > 0 && n < 256 ? (int)n : 1;
}

/* The next task for thread `self`: the first of its own share, else the
 * last of the largest share left; 0 when none is left. Lock held. */
static int take_task(tg_pool *p, int self, size_t *task)
{
    share *own = &p->shares[self];
    if (own->next < own->end) {
        *task = own->next++;
        return 1;
    }
    share *largest = NULL;
    for (int t = 0; t <= p->count; t++) {
        share *s = &p->shares[t];
        if (s->next < s->end && (!largest || s->end - s->next > largest->end - largest->next)) largest = s;
    }
    if (!largest) return 0;
    *task = --largest->end;
    return 1;
}

/* Runs tasks until none is left; called with the lock held. */
static void work(tg_pool *p, int self)
{
    size_t task;
    while (take_task(p, self, &task)) {
        pthread_mutex_unlock(&p->lock);
        p->fn(p->data, task);
        pthread_mutex_lock(&p->lock);
        if (atomic_fetch_add(&p->finished, 1) + 1 == p->total) pthread_cond_broadcast(&p->done);
    }
}

#define SPIN_NS 1000000L

static long elapsed_ns(const struct timespec *since)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (now.tv_sec - since->tv_sec) * 1000000000L + (now.tv_nsec - since->tv_nsec);
}

/* The caller, its own tasks done, watches the last ones finish for up to
 * SPIN_NS before it sleeps: most runs end within microseconds, far sooner
 * than a sleeping thread wakes. Called without the lock. */
static void spin_until_finished(tg_pool *p, size_t total)
{
    struct timespec start;
    clock_gettime(CLOCK_MONOTONIC, &start);
    for (int i = 0; atomic_load(&p->finished) < total; i++) {
        if ((i & 15) == 15 && elapsed_ns(&start) > SPIN_NS) return;
        sched_yield();
    }
}

/* Watches for a new run for up to SPIN_NS; called without the lock. */
static void spin_for_work(tg_pool *p, unsigned long seen)
{
    struct timespec start;
    clock_gettime(CLOCK_MONOTONIC, &start);
    for (int i = 0; atomic_load(&p->generation) == seen && !atomic_load(&p->quit); i++) {
        if ((i & 15) == 15 && elapsed_ns(&start) > SPIN_NS) return;
        sched_yield();
    }
}

static void *worker(void *arg)
{
    tg_pool *p = ((worker_arg *)arg)->pool;
    const int self = ((worker_arg *)arg)->self;
    unsigned long seen = 0;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        pthread_mutex_unlock(&p->lock);
        spin_for_work(p, seen);
        pthread_mutex_lock(&p->lock);
        while (!p->quit && p->generation == seen) pthread_cond_wait(&p->wake, &p->lock);
        if (p->quit) break;
        seen = p->generation;
        work(p, self);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

static void pool_run(void *pool, size_t n, tg_task_fn fn, void *data)
{
    tg_pool *p = pool;
    pthread_mutex_lock(&p->lock);
    p->fn = fn, p->data = data;
    p->total = n;
    size_t threads = (size_t)p->count + 1;
    for (size_t t = 0; t < threads; t++) p->shares[t] = (share){t * n / threads, (t + 1) * n / threads};
    atomic_store(&p->finished, 0);
    p->generation++;
    pthread_cond_broadcast(&p->wake);
    work(p, 0);
    if (atomic_load(&p->finished) < n) {
        pthread_mutex_unlock(&p->lock);
        spin_until_finished(p, n);
        pthread_mutex_lock(&p->lock);
    }
    while (atomic_load(&p->finished) < p->total) pthread_cond_wait(&p->done, &p->lock);
    pthread_mutex_unlock(&p->lock);
}

tg_pool *tg_pool_create(int threads)
{
    if (threads <= 0) threads = tg_cpu_count();
    if (threads <= 1) return NULL;
    tg_pool *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->workers = calloc((size_t)threads - 1, sizeof *p->workers);
    p->args = calloc((size_t)threads - 1, sizeof *p->args);
    p->shares = calloc((size_t)threads, sizeof *p->shares);
    if (!p->workers || !p->args || !p->shares) {
        free(p->workers);
        free(p->args);
        free(p->shares);
        free(p);
        return NULL;
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    pthread_cond_init(&p->done, NULL);
    for (int i = 0; i < threads - 1; i++) {
        p->args[i] = (worker_arg){p, i + 1};
        if (pthread_create(&p->workers[i], NULL, worker, &p->args[i]) != 0) break;
        p->count++;
    }
    return p;
}

void tg_pool_destroy(tg_pool *p)
{
    if (!p) return;
    pthread_mutex_lock(&p->lock);
    p->quit = 1;
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
    for (int i = 0; i < p->count; i++) pthread_join(p->workers[i], NULL);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->wake);
    pthread_cond_destroy(&p->done);
    free(p->workers);
    free(p->args);
    free(p->shares);
    free(p);
}

tg_executor tg_pool_executor(tg_pool *pool)
{
    tg_executor e = {NULL, NULL, 1};
    if (pool) {
        e.run = pool_run;
        e.pool = pool;
        e.threads = pool->count + 1;
    }
    return e;
}
