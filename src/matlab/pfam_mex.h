/*
 * pfam_mex.h: what the MEX functions of src/matlab/ share: checking the
 * arguments Octave or MATLAB passes, converting structs and matrices both
 * ways, and raising the errors (README.md, "From Octave and
 * MATLAB").
 *
 * Prefix pfamx_ ("x" for MEX): these are not part of the C library, and
 * every MEX file links its own copy.
 *
 * Conversions:
 * - a MATLAB matrix is column-major and the library's pfam_mat6 row-major:
 *   A(i, j) in MATLAB is A.m[i-1][j-1] in C, both ways;
 * - a 3-vector argument is any real double array of 3 elements (row or
 *   column); a returned 3-vector is a 3x1 column;
 * - a canopy is a 1x1 struct with exactly the C member names; hstar is the
 *   string 'quarter-theta' or 'arc' (as pfam-print names them) or the
 *   number 0 or 1 (the pfam_hstar values) on input, the string on output;
 * - terms are a 1x1 struct with m (1x3), I (1x3), a_pc and a_rc.
 *
 * Errors: every check raises with mexErrMsgIdAndTxt, which does not return
 * (in Octave and MATLAB it unwinds to the prompt). The helpers below are
 * written so that the code after a failed check never reads an
 * uninitialised value all the same, and every caller returns right after.
 * Identifiers: pfam:usage for a wrong argument count, class, size or field
 * (before any call into the library); pfam:EINVAL, pfam:ENONFINITE,
 * pfam:EDOM, pfam:ENOTSPD for the library's status.
 */
#ifndef PFAM_MEX_H
#define PFAM_MEX_H

#include "mex.h"

#include <parafoil_am/parafoil_am.h>

/* argument counts: raises pfam:usage and returns 0 when they are wrong */
int pfamx_nargs(const char *fn, int nlhs, int nrhs, int min_in, int max_in, int max_out);

/* a real, non-sparse double scalar; argument number k (1-based) named name */
int pfamx_scalar(const char *fn, const mxArray *a, int k, const char *name, double *out);
/* a real, non-sparse double array of 3 elements */
int pfamx_vec3(const char *fn, const mxArray *a, int k, const char *name, double out[3]);
/* a real, non-sparse double 6x6 (3x3) matrix, into row-major C */
int pfamx_mat6(const char *fn, const mxArray *a, int k, const char *name, pfam_mat6 *out);
int pfamx_mat3(const char *fn, const mxArray *a, int k, const char *name, pfam_mat3 *out);
/* flags: a real double scalar that is a whole number in [0, 2^32) */
int pfamx_flags(const char *fn, const mxArray *a, int k, const char *name, unsigned *out);
/* the structs */
int pfamx_canopy(const char *fn, const mxArray *a, int k, const char *name, pfam_canopy *out);
int pfamx_terms(const char *fn, const mxArray *a, int k, const char *name, pfam_terms *out);

mxArray *pfamx_from_canopy(const pfam_canopy *c);
mxArray *pfamx_from_terms(const pfam_terms *t);
mxArray *pfamx_from_mat6(const pfam_mat6 *A);
mxArray *pfamx_from_vec3(const double v[3]);

/* Raises the library's status s as pfam:<code>, with a message
 * "fn: <pfam_strerror(s)> (PFAM_<code>)"; when c is not NULL and
 * pfam_canopy_check() refuses it with the same status, the member at fault
 * is named as the C programs do: "fn: invalid span: ...". */
void pfamx_fail(const char *fn, pfam_status s, const pfam_canopy *c);

/* As pfamx_fail for pfam_corrected_terms' status s on the canopy c: a valid
 * canopy that pfam_corrected_check() refuses is outside the fitted box, and
 * the message says the member, the quantity outside and the box:
 * "fn: invalid span: b/c = 7.2 is outside the corrected model's fitted box,
 * b/c in [2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]: ...". */
void pfamx_fail_corrected(const char *fn, pfam_status s, const pfam_canopy *c);

#endif /* PFAM_MEX_H */
