/*
 * failalloc.h: malloc, calloc, realloc and free wrapped, for the tests that
 * prove what a library allocates. Link failalloc.c with
 * -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free: every call of
 * the objects linked so is counted, and the k-th allocation can be made to
 * fail (NULL), as a full memory would.
 */
#ifndef PFAMT_FAILALLOC_H
#define PFAMT_FAILALLOC_H

/* allocation calls (malloc, calloc, realloc) since pfamt_alloc_reset */
extern long pfamt_alloc_calls;
/* free calls since pfamt_alloc_reset */
extern long pfamt_alloc_frees;
/* the allocation call that fails, counted from 1; -1: none */
extern long pfamt_alloc_fail_at;
/* blocks allocated and not yet freed, since the program began */
extern long pfamt_alloc_live;

/* Counts from zero again, the fail_at-th allocation call to fail (-1: none). */
void pfamt_alloc_reset(long fail_at);

#endif /* PFAMT_FAILALLOC_H */
