/*
 * failalloc.c: the allocators wrapped (failalloc.h).
 */
#include "failalloc.h"

#include <stddef.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

long pfamt_alloc_calls, pfamt_alloc_frees, pfamt_alloc_fail_at = -1, pfamt_alloc_live;

void pfamt_alloc_reset(long fail_at)
{
  pfamt_alloc_calls = 0;
  pfamt_alloc_frees = 0;
  pfamt_alloc_fail_at = fail_at;
}

void *__wrap_malloc(size_t n)
{
  void *p;
  if (++pfamt_alloc_calls == pfamt_alloc_fail_at)
    return NULL;
  p = __real_malloc(n);
  pfamt_alloc_live += p != NULL;
  return p;
}

void *__wrap_calloc(size_t n, size_t m)
{
  void *p;
  if (++pfamt_alloc_calls == pfamt_alloc_fail_at)
    return NULL;
  p = __real_calloc(n, m);
  pfamt_alloc_live += p != NULL;
  return p;
}

void *__wrap_realloc(void *p, size_t n)
{
  void *q;
  if (++pfamt_alloc_calls == pfamt_alloc_fail_at)
    return NULL;
  q = __real_realloc(p, n);
  pfamt_alloc_live += p == NULL && q != NULL;
  return q;
}

void __wrap_free(void *p)
{
  ++pfamt_alloc_frees;
  pfamt_alloc_live -= p != NULL;
  __real_free(p);
}
