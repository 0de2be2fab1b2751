/**
 * @file version.h
 * @brief Library version. This file is the single source of the version:
 *        CMakeLists.txt reads the three macros below.
 */
#ifndef PARAFOIL_AM_VERSION_H
#define PARAFOIL_AM_VERSION_H

#include "defs.h"

/** Major version: changes break the API or the ABI. */
#define PFAM_VERSION_MAJOR 1
/** Minor version: additions that keep compatibility. */
#define PFAM_VERSION_MINOR 0
/** Patch version: fixes only. */
#define PFAM_VERSION_PATCH 0

PFAM_BEGIN_DECLS

/**
 * @brief The version of the library actually linked, as "MAJOR.MINOR.PATCH".
 *
 * Compare it with the macros to detect a header/library mismatch.
 * @return a static string; never NULL.
 */
PFAM_API const char *pfam_version(void);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_VERSION_H */
