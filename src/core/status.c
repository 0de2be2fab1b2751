/*
 * status.c: pfam_strerror and pfam_status_name.
 */
#include "internal.h"

/*
 * pfam_strerror: text for a status code. Never NULL; unknown codes are
 * answered rather than trusted, since callers may pass values from a newer
 * header.
 */
const char *pfam_strerror(pfam_status s)
{
  switch (s) {
  case PFAM_OK: return "success";
  case PFAM_EINVAL: return "NULL pointer or unknown enum value";
  case PFAM_ENONFINITE: return "NaN or infinite input";
  case PFAM_EDOM: return "finite input outside the model's domain";
  case PFAM_ENOTSPD: return "matrix is not symmetric positive definite";
  case PFAM_ENOMEM: return "out of memory";
  case PFAM_EMESH: return "malformed, open, misoriented or degenerate mesh";
  case PFAM_EIO: return "file cannot be read or written";
  case PFAM_ECONVERGE: return "iterative solver did not converge";
  default: return "unknown status";
  }
}

const char *pfam_status_name(pfam_status s)
{
  switch (s) {
  case PFAM_OK: return "PFAM_OK";
  case PFAM_EINVAL: return "PFAM_EINVAL";
  case PFAM_ENONFINITE: return "PFAM_ENONFINITE";
  case PFAM_EDOM: return "PFAM_EDOM";
  case PFAM_ENOTSPD: return "PFAM_ENOTSPD";
  case PFAM_ENOMEM: return "PFAM_ENOMEM";
  case PFAM_EMESH: return "PFAM_EMESH";
  case PFAM_EIO: return "PFAM_EIO";
  case PFAM_ECONVERGE: return "PFAM_ECONVERGE";
  default: return "PFAM_UNKNOWN";
  }
}
