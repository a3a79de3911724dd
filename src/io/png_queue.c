/* A writer thread for 3dgen fly: frame N is encoded while frame N+1 is
 * rendered. One frame waits at most; the caller's buffer is copied, so it
 * may be drawn into at once. POSIX threads (MinGW's winpthreads on
 * Windows), as in pool.c. */
#define _POSIX_C_SOURCE 200809L
#include "3dgen/image.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct tg_png_queue {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    int width, height, level;
    uint8_t *pixels;       /* the frame being written */
    char path[4200];
    int pending;           /* a frame is waiting or being written */
    int quit;
    int failed;
    char error[600];       /* the first failure */
};

static void *writer(void *arg)
{
    tg_png_queue *q = arg;
    pthread_mutex_lock(&q->lock);
    for (;;) {
        while (!q->pending && !q->quit) pthread_cond_wait(&q->changed, &q->lock);
        if (!q->pending) break;
        pthread_mutex_unlock(&q->lock);
        char err[600];
        int rc = tg_png_write(q->path, q->pixels, q->width, q->height, q->level, err, sizeof err);
        pthread_mutex_lock(&q->lock);
        if (rc != 0 && !q->failed) {
            q->failed = 1;
            snprintf(q->error, sizeof q->error, "%s", err);
        }
        q->pending = 0;
        pthread_cond_broadcast(&q->changed);
    }
    pthread_mutex_unlock(&q->lock);
    return NULL;
}

tg_png_queue *tg_png_queue_create(int width, int height, int level)
{
    tg_png_queue *q = calloc(1, sizeof *q);
    if (!q) return NULL;
    q->width = width, q->height = height, q->level = level;
    q->pixels = malloc((size_t)width * (size_t)height * 4u);
    if (!q->pixels) {
        free(q);
        return NULL;
    }
    pthread_mutex_init(&q->lock, NULL);
    pthread_cond_init(&q->changed, NULL);
    if (pthread_create(&q->thread, NULL, writer, q) != 0) {
        pthread_mutex_destroy(&q->lock);
        pthread_cond_destroy(&q->changed);
        free(q->pixels);
        free(q);
        return NULL;
    }
    return q;
}

/* Waits for the frame in flight; 0, or -1 with the first failure. Lock held. */
static int wait_idle(tg_png_queue *q, char *err, size_t n)
{
    while (q->pending) pthread_cond_wait(&q->changed, &q->lock);
    if (!q->failed) return 0;
    snprintf(err, n, "%s", q->error);
    return -1;
}

int tg_png_queue_put(tg_png_queue *q, const char *path, const uint8_t *rgba, char *err, size_t n)
{
    pthread_mutex_lock(&q->lock);
    int rc = wait_idle(q, err, n);
    if (rc == 0 && strlen(path) >= sizeof q->path) {
        snprintf(err, n, "%s: path too long", path);
        rc = -1;
    }
    if (rc == 0) {
        memcpy(q->pixels, rgba, (size_t)q->width * (size_t)q->height * 4u);
        snprintf(q->path, sizeof q->path, "%s", path);
        q->pending = 1;
        pthread_cond_broadcast(&q->changed);
    }
    pthread_mutex_unlock(&q->lock);
    return rc;
}

int tg_png_queue_finish(tg_png_queue *q, char *err, size_t n)
{
    pthread_mutex_lock(&q->lock);
    int rc = wait_idle(q, err, n);
    q->quit = 1;
    pthread_cond_broadcast(&q->changed);
    pthread_mutex_unlock(&q->lock);
    pthread_join(q->thread, NULL);
    pthread_mutex_destroy(&q->lock);
    pthread_cond_destroy(&q->changed);
    free(q->pixels);
    free(q);
    return rc;
}
