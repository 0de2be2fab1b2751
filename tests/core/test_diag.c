/*
 * test_diag.c: the error channel (diag.h): pfam_diag_fail's formats,
 * pfam_diag_format's line, pfam_status_name, and numbers written with '.'
 * in any locale.
 */
#include <errno.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>

#include "pfam_test.h"

static void test_status_names(void **state)
{
  static const struct {
    pfam_status s;
    const char *name;
  } codes[] = {{PFAM_OK, "PFAM_OK"},
               {PFAM_EINVAL, "PFAM_EINVAL"},
               {PFAM_ENONFINITE, "PFAM_ENONFINITE"},
               {PFAM_EDOM, "PFAM_EDOM"},
               {PFAM_ENOTSPD, "PFAM_ENOTSPD"},
               {PFAM_ENOMEM, "PFAM_ENOMEM"},
               {PFAM_EMESH, "PFAM_EMESH"},
               {PFAM_EIO, "PFAM_EIO"},
               {PFAM_ECONVERGE, "PFAM_ECONVERGE"}};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof codes / sizeof codes[0]; ++i)
    assert_string_equal(pfam_status_name(codes[i].s), codes[i].name);
  assert_string_equal(pfam_status_name((pfam_status)1), "PFAM_UNKNOWN");
  assert_string_equal(pfam_status_name((pfam_status)-9), "PFAM_UNKNOWN");
}

/* the message of pfam_diag_fail(d, s, "f", fmt, x) for one double */
static const char *one(pfam_diag *d, const char *fmt, double x)
{
  (void)pfam_diag_fail(d, PFAM_EDOM, "f", fmt, x);
  return d->message;
}

/* %g is the shortest of 15, 16 and 17 digits that reads back as the same
 * double (as Python's repr, without its ".0"); %.Ng has N digits */
static void test_numbers(void **state)
{
  pfam_diag d = {0};
  (void)state;
  assert_string_equal(one(&d, "%g", 0.1), "0.1");
  assert_string_equal(one(&d, "%g", 9.0), "9");
  assert_string_equal(one(&d, "%g", -0.0), "-0");
  assert_string_equal(one(&d, "%g", 1.0 / 3.0), "0.3333333333333333");
  assert_string_equal(one(&d, "%g", 0.1 + 0.2), "0.30000000000000004");
  assert_string_equal(one(&d, "%g", 7.2), "7.2");
  assert_string_equal(one(&d, "%g", 1e22), "1e+22");
  /* any of them reads back as the smallest subnormal: the shortest, 15 */
  assert_string_equal(one(&d, "%g", 4.9406564584124654e-324), "4.94065645841247e-324");
  assert_string_equal(one(&d, "%g", DBL_MAX), "1.7976931348623157e+308");
  assert_string_equal(one(&d, "%g", PFAMT_INF), "inf");
  assert_string_equal(one(&d, "%g", -PFAMT_INF), "-inf");
  assert_true(strstr(one(&d, "%g", PFAMT_NAN), "nan") != NULL);
  assert_string_equal(one(&d, "x = %.4g!", 3.01843410774), "x = 3.018!");
  assert_string_equal(one(&d, "%.12g deg", 60.000000000000007), "60 deg");
  assert_string_equal(one(&d, "%.40g", 0.5), "0.5");    /* at most 17 digits */
  assert_string_equal(one(&d, "%.0g", 123.0), "1e+02"); /* precision 0 is 1, as printf's */
}

/* every conversion of the documented set, the rest written as they are */
static void test_conversions(void **state)
{
  pfam_diag d = {0};
  /* not literals, so that the compiler's format check lets the rest through */
  const char *rest = "%q 100%";
  const char *volatile null = NULL; /* the compiler would see the NULL otherwise */
  /* through a pointer, which has no format attribute: the compiler would
   * refuse the formats the function must survive */
  pfam_status (*unchecked)(pfam_diag *, pfam_status, const char *, const char *, ...) =
      pfam_diag_fail;
  (void)state;
  (void)pfam_diag_fail(&d, PFAM_EMESH, "mesh", "%s %c %d %u %ld %lu %zu %%", "face", 'x', -3, 4U,
                       -5L, 6UL, (size_t)7);
  assert_string_equal(d.message, "face x -3 4 -5 6 7 %");
  (void)unchecked(&d, PFAM_EMESH, "mesh", rest);
  assert_string_equal(d.message, "%q 100%");
  (void)pfam_diag_fail(&d, PFAM_EMESH, "mesh", "%s", null);
  assert_string_equal(d.message, "(null)");
}

/* status, field and message set; index_base kept; an empty message is the
 * status's own words; the return value is the status; NULL writes nothing */
static void test_fail(void **state)
{
  pfam_diag d;
  char longname[100];
  (void)state;
  memset(&d, 0, sizeof d);
  d.index_base = 1;
  assert_status(pfam_diag_fail(&d, PFAM_ENOMEM, NULL, "%s", ""), PFAM_ENOMEM);
  assert_int_equal(d.index_base, 1);
  assert_int_equal(d.status, PFAM_ENOMEM);
  assert_string_equal(d.field, "");
  assert_string_equal(d.message, "out of memory");
  assert_status(pfam_diag_fail(NULL, PFAM_EDOM, "rho", "rho = %g", 1.0), PFAM_EDOM);
  /* too long: cut, NUL-terminated */
  memset(longname, 'f', sizeof longname - 1);
  longname[sizeof longname - 1] = '\0';
  (void)pfam_diag_fail(&d, PFAM_EDOM, longname, "%s%s%s%s", longname, longname, longname, longname);
  assert_int_equal(strlen(d.field), PFAM_DIAG_FIELD_LEN - 1);
  assert_int_equal(strlen(d.message), PFAM_DIAG_MESSAGE_LEN - 1);
}

/* errno is the caller's: strtod sets it for a subnormal's digits */
static void test_errno_kept(void **state)
{
  pfam_diag d = {0};
  (void)state;
  errno = 1234;
  (void)pfam_diag_fail(&d, PFAM_EDOM, "x", "%g", 4.9406564584124654e-324);
  assert_int_equal(errno, 1234);
  errno = 0;
}

/* the line every front end prints; cut to the room, with the whole length
 * returned as snprintf does */
static void test_format(void **state)
{
  pfam_diag d = {0};
  char line[256];
  size_t n;
  (void)state;
  (void)pfam_diag_fail(&d, PFAM_EDOM, "span", "b = %g is not > 0", -1.0);
  n = pfam_diag_format(&d, "pfam_arched_terms", line, sizeof line);
  assert_string_equal(line, "pfam_arched_terms: PFAM_EDOM: span: b = -1 is not > 0 (finite "
                            "input outside the model's domain)");
  assert_int_equal(n, strlen(line));
  assert_int_equal(pfam_diag_format(&d, NULL, line, sizeof line),
                   n - strlen("pfam_arched_terms: "));
  assert_string_equal(line, "PFAM_EDOM: span: b = -1 is not > 0 (finite input outside the "
                            "model's domain)");
  (void)pfam_diag_fail(&d, PFAM_ECONVERGE, "", "GMRES stopped at %d iterations", 600);
  (void)pfam_diag_format(&d, "", line, sizeof line);
  assert_string_equal(line, "PFAM_ECONVERGE: GMRES stopped at 600 iterations (iterative solver "
                            "did not converge)");
  /* cut */
  n = pfam_diag_format(&d, "w", line, sizeof line);
  assert_int_equal(n, strlen(line));
  memset(line, 'z', sizeof line);
  assert_int_equal(pfam_diag_format(&d, "w", line, 10), n);
  assert_string_equal(line, "w: PFAM_E");
  assert_true(line[10] == 'z');
  memset(line, 'z', sizeof line);
  assert_true(pfam_diag_format(&d, "w", line, 0) > 0);
  assert_true(line[0] == 'z');
  assert_int_equal(pfam_diag_format(NULL, "w", line, sizeof line), 0);
}

/* a comma-decimal locale does not reach the message: numbers keep '.'.
 * Skipped where no such locale is installed, failed instead with
 * PFAM_REQUIRE_LOCALE set (as in CI). */
static void test_locale(void **state)
{
  static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"};
  char saved[256];
  const char *old = setlocale(LC_ALL, NULL);
  pfam_diag d = {0};
  size_t k;
  int found = 0;
  (void)state;
  snprintf(saved, sizeof saved, "%s", old != NULL ? old : "C");
  for (k = 0; k < sizeof names / sizeof names[0] && !found; ++k) {
    if (setlocale(LC_ALL, names[k]) != NULL) {
      char probe[16];
      snprintf(probe, sizeof probe, "%.1f", 0.5);
      found = strcmp(probe, "0,5") == 0;
    }
  }
  if (!found) {
    setlocale(LC_ALL, saved);
    if (getenv("PFAM_REQUIRE_LOCALE") != NULL)
      fail_msg("no comma-decimal locale is installed (e.g. localedef -i de_DE -f UTF-8 "
               "de_DE.UTF-8)");
    print_message("test_locale: no comma-decimal locale installed, skipped\n");
    skip();
  }
  assert_string_equal(one(&d, "%g", 0.5), "0.5");
  assert_string_equal(one(&d, "%g", 1.0 / 3.0), "0.3333333333333333");
  assert_string_equal(one(&d, "%.4g", 3.01843), "3.018");
  assert_string_equal(one(&d, "%g", -2.5e-300), "-2.5e-300");
  setlocale(LC_ALL, saved);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_status_names), cmocka_unit_test(test_numbers),
      cmocka_unit_test(test_conversions),  cmocka_unit_test(test_fail),
      cmocka_unit_test(test_errno_kept),   cmocka_unit_test(test_format),
      cmocka_unit_test(test_locale),
  };
  return cmocka_run_group_tests_name("diag", tests, NULL, NULL);
}
