/**
 * @file status.h
 * @brief The single status type returned by every fallible function.
 */
#ifndef PARAFOIL_AM_STATUS_H
#define PARAFOIL_AM_STATUS_H

#include "defs.h"

PFAM_BEGIN_DECLS

/**
 * @brief Result of a library call.
 *
 * Every function that can fail checks all of its inputs before it writes
 * anything, so whenever the status is not ::PFAM_OK every output is left
 * byte-for-byte as it was. When several inputs are bad, the first failing
 * check decides the code, in this order: ::PFAM_EINVAL, ::PFAM_ENONFINITE,
 * ::PFAM_EDOM, ::PFAM_ENOTSPD. The codes from ::PFAM_ENOMEM on are returned by
 * the optional panel module (parafoil_am/panel.h) only. The reason goes with
 * the status through ::pfam_diag (diag.h); errno is left as it was.
 */
typedef enum pfam_status {
  PFAM_OK = 0,          /**< success */
  PFAM_EINVAL = -1,     /**< a NULL pointer or an unknown enum value or flag */
  PFAM_ENONFINITE = -2, /**< a NaN or infinite input */
  PFAM_EDOM = -3,       /**< a finite input outside the model's domain */
  PFAM_ENOTSPD = -4,    /**< a matrix that must be symmetric positive definite is not */
  PFAM_ENOMEM = -5,   /**< memory allocation failed (panel module only; the core never allocates) */
  PFAM_EMESH = -6,    /**< a mesh that is malformed, open, inconsistently oriented or degenerate */
  PFAM_EIO = -7,      /**< a file could not be read or written */
  PFAM_ECONVERGE = -8 /**< an iterative solver did not converge */
} pfam_status;

/**
 * @brief A short English description of a status code.
 *
 * @param[in] s any value, including codes this version does not know.
 * @return a static, NUL-terminated string; never NULL. Unknown codes give
 *         "unknown status".
 *
 * Thread-safe: the strings are constant.
 */
PFAM_API const char *pfam_strerror(pfam_status s);

/**
 * @brief The name of a status code, as the header spells it.
 *
 * @param[in] s any value.
 * @return a static string: "PFAM_OK", "PFAM_EDOM", ...; "PFAM_UNKNOWN" for a
 *         code this version does not know. Never NULL.
 *
 * Thread-safe: the strings are constant.
 */
PFAM_API const char *pfam_status_name(pfam_status s);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_STATUS_H */
