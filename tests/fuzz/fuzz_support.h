/*
 * fuzz_support.h: what the fuzz harnesses share: a check that traps, and
 * the diag's invariants around a call.
 */
#ifndef PFAM_FUZZ_SUPPORT_H
#define PFAM_FUZZ_SUPPORT_H

#include <string.h>

#include <parafoil_am/diag.h>

#define CHECK(c)                                                                                   \
  do {                                                                                             \
    if (!(c))                                                                                      \
      __builtin_trap();                                                                            \
  } while (0)

/* A diag before a call: every byte but index_base set, so that a call that
 * writes it on success is seen. */
static inline void diag_arm(pfam_diag *d)
{
  memset(d, 0x5A, sizeof *d);
  d->index_base = 0;
}

/* After the call that returned s: on failure the diag holds s, a
 * NUL-terminated field and a NUL-terminated, non-empty message, index_base
 * kept; on success it is as diag_arm left it. */
static inline void diag_after(const pfam_diag *d, pfam_status s)
{
  pfam_diag armed;
  diag_arm(&armed);
  if (s == PFAM_OK) {
    CHECK(memcmp(d, &armed, sizeof *d) == 0);
    return;
  }
  CHECK(d->status == s);
  CHECK(d->index_base == 0);
  CHECK(memchr(d->field, '\0', sizeof d->field) != NULL);
  CHECK(memchr(d->message, '\0', sizeof d->message) != NULL);
  CHECK(d->message[0] != '\0');
}

#endif /* PFAM_FUZZ_SUPPORT_H */
