/*
 * version.c: pfam_version.
 */
#include "internal.h"

#define PFAMI_STR2(x) #x
#define PFAMI_STR(x) PFAMI_STR2(x)

/* pfam_version: the version compiled into the library (see version.h). */
const char *pfam_version(void)
{
  return PFAMI_STR(PFAM_VERSION_MAJOR) "." PFAMI_STR(PFAM_VERSION_MINOR) "." PFAMI_STR(
      PFAM_VERSION_PATCH);
}
