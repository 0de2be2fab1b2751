/*
 * fail.c: what the module's failures share: faces named in messages, and
 * the size rule of the versioned structs (panel.h).
 */
#include "panel_internal.h"

const char *pfami_face_name(const pfam_mesh *m, size_t i, long base, char buf[PFAMI_FACE_NAME])
{
  const int32_t *f = m->f[i];
  /* integers only: no decimal point for a locale to change */
  if (f[3] < 0)
    (void)snprintf(buf, PFAMI_FACE_NAME, "face %zu (vertices %ld %ld %ld)", i + (size_t)base,
                   f[0] + base, f[1] + base, f[2] + base);
  else
    (void)snprintf(buf, PFAMI_FACE_NAME, "face %zu (vertices %ld %ld %ld %ld)", i + (size_t)base,
                   f[0] + base, f[1] + base, f[2] + base, f[3] + base);
  return buf;
}

pfam_status pfami_check_size(const void *s, size_t size, size_t known, const char *field,
                             pfam_diag *d)
{
  const unsigned char *b = (const unsigned char *)s;
  size_t i;
  if (size < known)
    return pfam_diag_fail(d, PFAM_EINVAL, field,
                          "%zu bytes is smaller than this version's struct (%zu): set it with "
                          "the struct's init function",
                          size, known);
  for (i = known; i < size; ++i)
    if (b[i] != 0)
      return pfam_diag_fail(d, PFAM_EINVAL, field,
                            "the struct's %zu bytes beyond this version's %zu are not all "
                            "zero (byte %zu is %u): it asks for what this version lacks",
                            size - known, known, i, (unsigned)b[i]);
  return PFAM_OK;
}

pfam_status pfami_versioned_init(void *s, size_t size, size_t known, const char *name, pfam_diag *d)
{
  if (s == NULL)
    return pfami_fail_null(d, name);
  if (size < known)
    return pfami_check_size(s, size, known, "size", d);
  memset(s, 0, size);
  *(size_t *)s = size; /* every versioned struct begins with its size */
  return PFAM_OK;
}
