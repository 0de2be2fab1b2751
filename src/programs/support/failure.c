/*
 * failure.c: a failed library call, in the library's words.
 */
#include "failure.h"

#include <stdio.h>

/* room for the longest line: where, name, field, message and strerror */
#define LINE_LEN (64 + PFAM_DIAG_FIELD_LEN + PFAM_DIAG_MESSAGE_LEN + 128)

int pfamp_fail(const char *prog, const pfam_diag *d, const char *hint)
{
  char line[LINE_LEN];
  (void)pfam_diag_format(d, prog, line, sizeof line);
  if (hint != NULL)
    fprintf(stderr, "%s; %s\n", line, hint);
  else
    fprintf(stderr, "%s\n", line);
  return 1;
}

void pfamp_warn(const char *prog, const char *what, const pfam_diag *d)
{
  if (d->field[0] != '\0')
    fprintf(stderr, "%s: %s: %s: %s\n", prog, what, d->field, d->message);
  else
    fprintf(stderr, "%s: %s: %s\n", prog, what, d->message);
}
