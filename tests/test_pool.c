#define _POSIX_C_SOURCE 200809L /* nanosleep */
/* The thread pool (src/io/pool.c): every task of a run is run exactly once,
 * whatever the number of threads and tasks, and the run returns only after
 * the last one has finished; shares that one thread is slow in are taken
 * over by the others. */
#include "support.h"

#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "3dgen/pool.h"

typedef struct {
    _Atomic int *runs;
    int slow_task;  /* -1: none */
} counting;

static void count_task(void *data, size_t task)
{
    counting *c = data;
    if ((int)task == c->slow_task) {
        struct timespec pause = {0, 5 * 1000 * 1000};
        nanosleep(&pause, NULL);
    }
    atomic_fetch_add(&c->runs[task], 1);
}

static void check_runs(int threads, size_t tasks, int slow_task)
{
    tg_pool *pool = tg_pool_create(threads);
    assert_non_null(pool);
    tg_executor ex = tg_pool_executor(pool);
    _Atomic int *runs = calloc(tasks + 1, sizeof *runs);
    assert_non_null(runs);
    counting c = {runs, slow_task};
    for (int round = 0; round < 3; round++) {
        for (size_t i = 0; i < tasks; i++) atomic_store(&runs[i], 0);
        ex.run(ex.pool, tasks, count_task, &c);
        for (size_t i = 0; i < tasks; i++) {
            if (atomic_load(&runs[i]) != 1)
                fail_msg("%d threads, %zu tasks: task %zu ran %d times", threads, tasks, i, atomic_load(&runs[i]));
        }
    }
    free((void *)runs);
    tg_pool_destroy(pool);
}

static void test_every_task_runs_once(void **state)
{
    (void)state;
    static const int threads[] = {2, 3, 8};
    static const size_t tasks[] = {0, 1, 2, 3, 5, 7, 17, 100, 1000};
    for (size_t t = 0; t < sizeof threads / sizeof *threads; t++)
        for (size_t n = 0; n < sizeof tasks / sizeof *tasks; n++) check_runs(threads[t], tasks[n], -1);
}

static void test_a_slow_task_holds_no_share_back(void **state)
{
    (void)state;
    /* The first task of each thread's share slow in turn: the others' tasks,
     * and the rest of its share, still run once each. */
    for (int slow = 0; slow < 40; slow += 13) check_runs(3, 40, slow);
    check_runs(2, 64, 0);
    check_runs(2, 64, 32);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_task_runs_once),
        cmocka_unit_test(test_a_slow_task_holds_no_share_back),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
