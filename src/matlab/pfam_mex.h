/*
 * pfam_mex.h: what the MEX functions of src/matlab/ share: checking the
 * arguments Octave or MATLAB passes, converting structs and matrices both
 * ways, and raising the errors (README.md, "From Octave and
 * MATLAB"). The gateways (gateways/, one per function) and their help files
 * are generated from src/bindings/api.py and the headers
 * (src/bindings/generate.py); this runtime is written once, here.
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
 *   any other value is passed on (an unknown name as 2), for the library
 *   to refuse in its words;
 * - terms are a 1x1 struct with m (1x3), I (1x3), a_pc and a_rc.
 *
 * Errors: every check raises with mexErrMsgIdAndTxt, which does not return
 * (in Octave and MATLAB it unwinds to the prompt). The helpers below are
 * written so that the code after a failed check never reads an
 * uninitialised value all the same, and every caller returns right after.
 * Identifiers: pfam:usage for a wrong argument count, class, size or field
 * (before any call into the library); pfam:EINVAL, pfam:ENONFINITE,
 * pfam:EDOM, pfam:ENOTSPD for the library's status, with the line
 * pfam_diag_format makes of the diag the library filled as the message.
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

/* A diag for a call: zeroed, items numbered from 1 as MATLAB numbers them */
void pfamx_diag_init(pfam_diag *d);

/* Raises the status of the diag a failed call of fn filled, as pfam:EDOM
 * (pfam_status_name without "PFAM_"), with pfam_diag_format's line as the
 * message: "fn: PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + t =
 * 3.018 within 5% (finite input outside the model's domain)". */
void pfamx_fail(const char *fn, const pfam_diag *d);

#endif /* PFAM_MEX_H */
