/*
 * threads.c: the one parallel construct of the fast method, a loop whose
 * iterations threads take in turn from a shared counter (POSIX threads).
 *
 * Each iteration writes only its own outputs, in a fixed order, so that
 * results are the same bit for bit whatever the number of threads.
 */
#include <pthread.h>
#include <unistd.h>

#include "fmm_internal.h"

#define MAX_THREADS 64

typedef struct loop {
  pthread_mutex_t lock;
  size_t next, n, chunk;
  void (*fn)(void *ctx, size_t i);
  void *ctx;
} loop;

static void *worker(void *arg)
{
  loop *l = arg;
  for (;;) {
    size_t i, lo, hi;
    pthread_mutex_lock(&l->lock);
    lo = l->next;
    hi = lo + l->chunk < l->n ? lo + l->chunk : l->n;
    l->next = hi;
    pthread_mutex_unlock(&l->lock);
    if (lo >= hi)
      return NULL;
    for (i = lo; i < hi; ++i)
      l->fn(l->ctx, i);
  }
}

void pfami_parallel(int threads, size_t n, void (*fn)(void *ctx, size_t i), void *ctx)
{
  pthread_t th[MAX_THREADS];
  loop l = {PTHREAD_MUTEX_INITIALIZER, 0, 0, 0, NULL, NULL};
  int k, started = 0;
  if (threads > MAX_THREADS)
    threads = MAX_THREADS;
  if (threads <= 1 || n < 2) {
    size_t i;
    for (i = 0; i < n; ++i)
      fn(ctx, i);
    return;
  }
  l.n = n;
  /* chunks small enough to balance, large enough that the lock is rare */
  l.chunk = n / ((size_t)threads * 16) + 1;
  l.fn = fn;
  l.ctx = ctx;
  for (k = 0; k + 1 < threads; ++k) {
    if (pthread_create(&th[k], NULL, worker, &l) != 0)
      break; /* fewer threads: the work is shared among those there are */
    ++started;
  }
  (void)worker(&l);
  for (k = 0; k < started; ++k)
    pthread_join(th[k], NULL);
  pthread_mutex_destroy(&l.lock);
}

int pfami_processors(void)
{
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : (int)n;
}
