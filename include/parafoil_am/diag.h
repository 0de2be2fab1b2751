/**
 * @file diag.h
 * @brief Why a call failed: the one error-detail channel of both libraries.
 *
 * Index: ::pfam_diag, pfam_diag_format(), pfam_diag_fail().
 *
 * Every function that can fail takes a `pfam_diag *diag` as its last
 * argument, after its outputs. It may be NULL. On failure the function fills
 * it with the status, the argument or member at fault and a reason a person
 * can act on, then returns the same status; on success it leaves the diag as
 * it was. So a front end (a program, a binding) prints the diag and never
 * works the reason out again:
 *
 * @code
 * pfam_diag d = {0};
 * char line[512];
 * if (pfam_arched_terms(&c, &t, &d) != PFAM_OK) {
 *   pfam_diag_format(&d, "pfam_arched_terms", line, sizeof line);
 *   fprintf(stderr, "%s\n", line);
 * }
 * @endcode
 *
 * prints, for a canopy whose span does not fit its arc,
 * "pfam_arched_terms: PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) +
 * t = 3.018 within 5% (finite input outside the model's domain)".
 */
#ifndef PARAFOIL_AM_DIAG_H
#define PARAFOIL_AM_DIAG_H

#include <stddef.h>

#include "defs.h"
#include "status.h"

PFAM_BEGIN_DECLS

/** @brief Room for ::pfam_diag::field, its terminating NUL included. */
#define PFAM_DIAG_FIELD_LEN 48
/** @brief Room for ::pfam_diag::message, its terminating NUL included. */
#define PFAM_DIAG_MESSAGE_LEN 320

/**
 * @brief The reason for a failure.
 *
 * Zero it before use (`pfam_diag d = {0};`); index_base is the only member
 * the caller sets.
 */
typedef struct pfam_diag {
  /** In: how messages number the faces, vertices, triangles and components
      (bodies) of a mesh: 0 (as C and Python index them; a zeroed diag) or 1
      (as an OBJ file and MATLAB do). Lines of a file are counted from 1
      always, and so are the entries of a 6x6 matrix written (row, column),
      as the paper's A11; an element named in C syntax ("o[1] = nan",
      "terms.m[0]") is its C index, from 0, whatever the base. */
  int index_base;
  /** Out: the status the call returned. */
  pfam_status status;
  /** Out: the argument or member at fault, as the header names it: a
      canopy's member ("span", "arc_half_angle"), an argument ("rho", "o",
      "path", "mesh"), a member of one ("terms.m", "options.tolerance"); ""
      when no one argument is at fault (an overflow of the result, a
      solver that did not converge). NUL-terminated. */
  char field[PFAM_DIAG_FIELD_LEN];
  /** Out: what is wrong, without the field's name in front, e.g. "b = 9
      does not fit 2 R sin(Theta) + t = 3.018 within 5%" or "edge 12-57 (at
      0.5, 0, 1) is used by one face only". Never empty on failure;
      NUL-terminated, cut at PFAM_DIAG_MESSAGE_LEN - 1 bytes. Numbers are
      written with '.' as the decimal point whatever the locale. */
  char message[PFAM_DIAG_MESSAGE_LEN];
} pfam_diag;

/**
 * @brief The one line a front end prints for a failure:
 *        "WHERE: STATUS_NAME: FIELD: MESSAGE (STRERROR)".
 *
 * "FIELD: " is left out when the field is empty, "WHERE: " when @p where is
 * NULL or empty; STATUS_NAME is pfam_status_name(d->status) and STRERROR
 * pfam_strerror(d->status).
 *
 * @param[in]  d      a diag a failed call filled.
 * @param[in]  where  what failed, e.g. the function or the program; may be NULL.
 * @param[out] buf    the line, NUL-terminated (cut to fit), unless @p size is 0.
 * @param[in]  size   the room in @p buf, in bytes.
 * @return the length of the whole line (as snprintf: the line was cut when
 *         this is >= @p size); 0 and nothing written when @p d is NULL.
 *
 * Thread-safe; no allocation.
 */
PFAM_API size_t pfam_diag_format(const pfam_diag *d, const char *where, char *buf, size_t size);

/**
 * @brief Fill a diag with a failure and return its status: how the libraries
 *        (and code built on them) report through the channel.
 *
 * @param[out] d       the diag, or NULL (nothing is written).
 * @param[in]  s       the status to report (not ::PFAM_OK).
 * @param[in]  field   the argument or member at fault, or NULL or "" for none.
 * @param[in]  fmt     the message, a printf format of which only %%s, %%c,
 *                     %%d, %%ld, %%u, %%lu, %%zu, %%g, %%.Ng and %%%% are
 *                     read: %%g writes the shortest of 15, 16 and 17
 *                     significant digits that reads back as the same
 *                     double; every number has '.' as its decimal point.
 * @return @p s.
 *
 * d->index_base is kept. Thread-safe; no allocation.
 */
PFAM_API pfam_status pfam_diag_fail(pfam_diag *d, pfam_status s, const char *field, const char *fmt,
                                    ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

PFAM_END_DECLS

#endif /* PARAFOIL_AM_DIAG_H */
