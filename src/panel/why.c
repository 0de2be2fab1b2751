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

const char *pfami_face_name(const pfam_mesh *m, size_t i, char buf[PFAMI_FACE_NAME])
{
  const long *f = m->f[i];
  if (f[3] < 0)
    (void)snprintf(buf, PFAMI_FACE_NAME, "face %zu (vertices %ld %ld %ld)", i + 1, f[0] + 1,
                   f[1] + 1, f[2] + 1);
  else
    (void)snprintf(buf, PFAMI_FACE_NAME, "face %zu (vertices %ld %ld %ld %ld)", i + 1, f[0] + 1,
                   f[1] + 1, f[2] + 1, f[3] + 1);
  return buf;
}
