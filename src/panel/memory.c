/*
 * memory.c: the panel module's allocations, counted, so that a result can
 * report its peak memory.
 */
#include <stdlib.h>

#include "panel_internal.h"

void *pfami_take(pfami_arena *a, size_t count, size_t size)
{
  void *p = calloc(count, size); /* calloc refuses an overflowing count * size */
  if (p != NULL) {
    a->bytes += count * size;
    if (a->bytes > a->peak)
      a->peak = a->bytes;
  }
  return p;
}

void pfami_give(pfami_arena *a, void *p, size_t count, size_t size)
{
  if (p != NULL) {
    free(p);
    a->bytes -= count * size;
  }
}
