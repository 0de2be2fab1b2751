/*
 * pfam_test.h: shared support for the cmocka tests.
 *
 * Tolerance ladder (GSL style). Every numerical assertion names one rung, or
 * states why it needs its own tolerance (e.g. half a unit in a printed digit).
 */
#ifndef PFAM_TEST_H
#define PFAM_TEST_H

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include <parafoil_am/parafoil_am.h>

#include "files.h"

#define TOL_2EPS (2.0 * DBL_EPSILON)        /* one or two roundings */
#define TOL_16EPS (16.0 * DBL_EPSILON)      /* a short chain of operations */
#define TOL_256EPS (256.0 * DBL_EPSILON)    /* long chains, mild cancellation */
#define TOL_SQRT_EPS 1.4901161193847656e-08 /* sqrt(DBL_EPSILON) */
#define TOL_1E6 1e-6                        /* series and limits */

/* NAN and INFINITY are float expressions; these are the doubles. */
#define PFAMT_NAN ((double)NAN)
#define PFAMT_INF ((double)INFINITY)

/* |got - want| <= tol * max(|want|, floor): relative, with an absolute floor
 * for values that should be zero. Prints want, got and tol with %.17g. */
void pfamt_close(double got, double want, double rtol, double floor_, const char *what,
                 const char *file, int line);
/* |got - want| <= atol */
void pfamt_close_abs(double got, double want, double atol, const char *what, const char *file,
                     int line);
/* every entry of two matrices within rtol * max|B| */
void pfamt_mat6_close(const pfam_mat6 *got, const pfam_mat6 *want, double rtol, const char *what,
                      const char *file, int line);

#define assert_rel(got, want, rtol)                                                                \
  pfamt_close((got), (want), (rtol), 0.0, #got, __FILE__, __LINE__)
#define assert_rel_floor(got, want, rtol, fl)                                                      \
  pfamt_close((got), (want), (rtol), (fl), #got, __FILE__, __LINE__)
#define assert_abs(got, want, atol) pfamt_close_abs((got), (want), (atol), #got, __FILE__, __LINE__)
#define assert_mat6(got, want, rtol)                                                               \
  pfamt_mat6_close((got), (want), (rtol), #got, __FILE__, __LINE__)
#define assert_status(call, want) assert_int_equal((int)(call), (int)(want))

/* Sentinel: a byte pattern that is not a plausible result. */
#define PFAMT_SENTINEL 0xA5
void pfamt_fill(void *p, size_t n);
int pfamt_is_sentinel(const void *p, size_t n);
#define assert_untouched(p) assert_true(pfamt_is_sentinel((p), sizeof *(p)))

/* max |A_ij - A_ji| */
double pfamt_asym(const pfam_mat6 *A);
/* max |A_ij| */
double pfamt_maxabs(const pfam_mat6 *A);
/* 1 if the symmetric part of A has a Cholesky factor with positive pivots */
int pfamt_cholesky_ok(const pfam_mat6 *A);
/* x^T A x for x = [v; w] */
double pfamt_quad(const pfam_mat6 *A, const double v[3], const double w[3]);
/* C = A B, naive */
void pfamt_mat6_mul(const pfam_mat6 *A, const pfam_mat6 *B, pfam_mat6 *C);
void pfamt_mat6_transpose(const pfam_mat6 *A, pfam_mat6 *T);

/* the paper's canopies */
pfam_canopy pfamt_paper_flat(void);
pfam_canopy pfamt_paper_arched(void);
/* A canopy with the paper's constants (k_A = 0.85, k_B = 1, h* = Theta/4),
 * NOT checked: the tests' way to make the canopies the library refuses. */
pfam_canopy pfamt_canopy(double span, double chord, double thickness, double arc_radius,
                         double arc_half_angle);

/* A diag a failed call filled: its status, its field (exactly) and a message
 * that contains `part` (NULL: any non-empty message); prints all three on a
 * mismatch. */
void pfamt_diag_is(const pfam_diag *d, pfam_status status, const char *field, const char *part,
                   const char *file, int line);
#define assert_diag(d, status, field, part)                                                        \
  pfamt_diag_is((d), (status), (field), (part), __FILE__, __LINE__)

/* Runs every bad canopy of the shared table through fn and asserts the exact
 * status, the member the diag names and that the output is untouched. Used
 * by each terms function. */
typedef pfam_status (*pfamt_terms_fn)(const pfam_canopy *c, pfam_terms *out, pfam_diag *diag);
void pfamt_check_bad_canopies(pfamt_terms_fn fn);
/* Runs "prog args" through the shell with stdout and stderr captured in
 * files under dir (named after tag), read back into out and err (NUL
 * terminated, truncated to their sizes). Returns the exit status, or -1 if
 * the program did not exit normally. POSIX: needs system() and wait macros. */
int pfamt_run(const char *prog, const char *args, const char *dir, const char *tag, char *out,
              size_t nout, char *err, size_t nerr);

/* Each "prog args[i]" run with standard output on /dev/full (a full disk):
 * exit status 1, and stderr exactly "name: error writing standard output:
 * " and ENOSPC's words. The captured streams go to out and err. */
void pfamt_assert_stdout_full(const char *prog, const char *name, const char *const *args, size_t n,
                              const char *dir, char *out, size_t nout, char *err, size_t nerr);

/* 1 if s is exactly one JSON object (RFC 8259 values), then whitespace */
int pfamt_json_object(const char *s);
/* the number after the first "key": in s (asserts that the key is there) */
double pfamt_json_number(const char *s, const char *key);
/* the 36 numbers of the first "key":[[...],...] in s, rows of six (asserts
 * the shape) */
void pfamt_json_matrix(const char *s, const char *key, pfam_mat6 *A);

#endif /* PFAM_TEST_H */
