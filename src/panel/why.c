/*
 * why.c: the reason that goes with a failing status.
 */
#include "panel_internal.h"

pfam_status pfami_fail(char *why, pfam_status s, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  if (why != NULL)
    /* clang-analyzer 14 misreads va_list (an array type on x86-64) as
     * uninitialised after va_start: a known false positive */
    (void)vsnprintf(why, PFAM_WHY_LEN, fmt, ap); /* NOLINT(clang-analyzer-valist.Uninitialized) */
  va_end(ap);
  return s;
}
