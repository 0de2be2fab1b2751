/*
 * failure.h: how the programs say that a library call failed: the library's
 * own line (pfam_diag_format), never a reason worked out again.
 */
#ifndef PFAMP_FAILURE_H
#define PFAMP_FAILURE_H

#include <parafoil_am/diag.h>

/* Prints "prog: STATUS_NAME: FIELD: MESSAGE (STRERROR)" on stderr, then
 * "; hint" on the same line when hint is not NULL; returns 1, the exit
 * status of a refused value. */
int pfamp_fail(const char *prog, const pfam_diag *d, const char *hint);

/* The same line for a failure the program goes on after, as
 * "prog: what: FIELD: MESSAGE" (a warning: the status's words left out). */
void pfamp_warn(const char *prog, const char *what, const pfam_diag *d);

#endif /* PFAMP_FAILURE_H */
