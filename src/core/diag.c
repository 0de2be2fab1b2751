/*
 * diag.c: the reason that goes with a failing status (diag.h), and the one
 * line front ends print for it.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Appends the text t[0, n) to buf (size bytes, *used of them written so
 * far), keeping room for the NUL; *used counts what did not fit too. */
static void put(char *buf, size_t size, size_t *used, const char *t, size_t n)
{
  if (*used < size) {
    const size_t room = size - 1 - *used;
    memcpy(buf + *used, t, n < room ? n : room);
  }
  *used += n;
}

/* strlen of s, reading at most max bytes (C99 has no strnlen) */
static size_t bounded_len(const char *s, size_t max)
{
  size_t n = 0;
  while (n < max && s[n] != '\0')
    ++n;
  return n;
}

/* A locale's decimal point (a comma, or a multibyte one) made '.': in a
 * number that printf wrote, whatever is not a digit, a sign, an exponent's
 * 'e' or the letters of inf and nan is the decimal point. Returns the new
 * length. */
static size_t c_locale_number(char *s, size_t n)
{
  size_t i, k = 0;
  int point = 0;
  for (i = 0; i < n; ++i) {
    const char ch = s[i];
    const int plain = (ch >= '0' && ch <= '9') || ch == '-' || ch == '+' || ch == 'e' ||
                      ch == 'E' || ch == 'i' || ch == 'n' || ch == 'f' || ch == 'a';
    if (plain) {
      s[k++] = ch;
      point = 0;
    } else if (!point) {
      s[k++] = '.';
      point = 1; /* the bytes of one multibyte point make one '.' */
    }
  }
  s[k] = '\0';
  return k;
}

/* x with `digits` significant digits (0: the shortest of 15, 16 and 17 that
 * reads back as x) into t (room for 40), '.' as its decimal point. */
static size_t number(char *t, double x, int digits)
{
  int n;
  if (digits > 0) {
    n = snprintf(t, 40, "%.*g", digits > 17 ? 17 : digits, x);
  } else {
    int d;
    n = 0;
    for (d = 15; d <= 17; ++d) {
      char *end;
      n = snprintf(t, 40, "%.*g", d, x);
      /* strtod reads the same locale's point that snprintf wrote */
      if (!isfinite(x) || strtod(t, &end) == x)
        break;
    }
  }
  return n > 0 ? c_locale_number(t, (size_t)n) : 0;
}

pfam_status pfam_diag_fail(pfam_diag *d, pfam_status s, const char *field, const char *fmt, ...)
{
  const int saved = errno; /* strtod may set it for a subnormal */
  va_list ap;
  size_t used = 0;
  const char *p;
  if (d == NULL)
    return s;
  d->status = s;
  d->field[0] = '\0';
  if (field != NULL) {
    const size_t n = strlen(field);
    const size_t k = n < PFAM_DIAG_FIELD_LEN - 1 ? n : PFAM_DIAG_FIELD_LEN - 1;
    memcpy(d->field, field, k);
    d->field[k] = '\0';
  }
  va_start(ap, fmt);
  /* clang-analyzer 14 misreads va_list (an array type on x86-64) as
   * uninitialised after va_start: a known false positive at each va_arg */
  /* NOLINTBEGIN(clang-analyzer-valist.Uninitialized) */
  for (p = fmt != NULL ? fmt : ""; *p != '\0'; ++p) {
    char t[48];
    size_t n = 0;
    int digits = 0;
    const char *q = p + 1;
    if (*p != '%') {
      put(d->message, PFAM_DIAG_MESSAGE_LEN, &used, p, 1);
      continue;
    }
    if (*q == '.') { /* %.Ng */
      digits = 0;
      for (++q; *q >= '0' && *q <= '9'; ++q)
        digits = 10 * digits + (*q - '0');
      if (digits == 0)
        digits = 1;
    }
    switch (*q) {
    case 's': {
      const char *a = va_arg(ap, const char *);
      if (a == NULL)
        a = "(null)";
      put(d->message, PFAM_DIAG_MESSAGE_LEN, &used, a, strlen(a));
      break;
    }
    case 'c':
      t[0] = (char)va_arg(ap, int);
      n = 1;
      break;
    case 'd': n = (size_t)snprintf(t, sizeof t, "%d", va_arg(ap, int)); break;
    case 'u': n = (size_t)snprintf(t, sizeof t, "%u", va_arg(ap, unsigned)); break;
    case 'l':
      ++q;
      if (*q == 'u')
        n = (size_t)snprintf(t, sizeof t, "%lu", va_arg(ap, unsigned long));
      else
        n = (size_t)snprintf(t, sizeof t, "%ld", va_arg(ap, long));
      break;
    case 'z':
      ++q;
      n = (size_t)snprintf(t, sizeof t, "%zu", va_arg(ap, size_t));
      break;
    case 'g': n = number(t, va_arg(ap, double), digits); break;
    case '%':
      t[0] = '%';
      n = 1;
      break;
    default: /* not a conversion of ours: the '%' written as it is */
      t[0] = '%';
      n = 1;
      q = p;
      break;
    }
    put(d->message, PFAM_DIAG_MESSAGE_LEN, &used, t, n);
    p = q;
  }
  /* NOLINTEND(clang-analyzer-valist.Uninitialized) */
  va_end(ap);
  d->message[used < PFAM_DIAG_MESSAGE_LEN ? used : PFAM_DIAG_MESSAGE_LEN - 1] = '\0';
  if (d->message[0] == '\0') /* never empty: the status's own words */
    (void)snprintf(d->message, PFAM_DIAG_MESSAGE_LEN, "%s", pfam_strerror(s));
  errno = saved;
  return s;
}

size_t pfam_diag_format(const pfam_diag *d, const char *where, char *buf, size_t size)
{
  const char *name, *text;
  size_t used = 0;
  if (d == NULL)
    return 0;
  name = pfam_status_name(d->status);
  text = pfam_strerror(d->status);
  if (where != NULL && where[0] != '\0') {
    put(buf, size, &used, where, strlen(where));
    put(buf, size, &used, ": ", 2);
  }
  put(buf, size, &used, name, strlen(name));
  put(buf, size, &used, ": ", 2);
  if (d->field[0] != '\0') {
    put(buf, size, &used, d->field, bounded_len(d->field, PFAM_DIAG_FIELD_LEN));
    put(buf, size, &used, ": ", 2);
  }
  put(buf, size, &used, d->message, bounded_len(d->message, PFAM_DIAG_MESSAGE_LEN));
  put(buf, size, &used, " (", 2);
  put(buf, size, &used, text, strlen(text));
  put(buf, size, &used, ")", 1);
  if (size > 0)
    buf[used < size ? used : size - 1] = '\0';
  return used;
}
