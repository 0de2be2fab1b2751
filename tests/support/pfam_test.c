/*
 * pfam_test.c: implementation of the shared test support.
 */
#include "pfam_test.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>

#include "files.h"
#include "ref_barrows2002.h"

void pfamt_close(double got, double want, double rtol, double floor_, const char *what,
                 const char *file, int line)
{
  double scale = fabs(want) > floor_ ? fabs(want) : floor_;
  double err = fabs(got - want);
  if (!(err <= rtol * scale)) {
    print_error("%s\n  want %.17g\n  got  %.17g\n  |err| %.3g > tol %.3g (rtol %.3g x %.3g)\n",
                what, want, got, err, rtol * scale, rtol, scale);
    _fail(file, line);
  }
}

void pfamt_close_abs(double got, double want, double atol, const char *what, const char *file,
                     int line)
{
  double err = fabs(got - want);
  if (!(err <= atol)) {
    print_error("%s\n  want %.17g\n  got  %.17g\n  |err| %.3g > tol %.3g (absolute)\n", what, want,
                got, err, atol);
    _fail(file, line);
  }
}

void pfamt_mat6_close(const pfam_mat6 *got, const pfam_mat6 *want, double rtol, const char *what,
                      const char *file, int line)
{
  double tol = rtol * pfamt_maxabs(want);
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      double err = fabs(got->m[i][j] - want->m[i][j]);
      if (!(err <= tol)) {
        print_error("%s [%d][%d]\n  want %.17g\n  got  %.17g\n  |err| %.3g > tol %.3g "
                    "(rtol %.3g x max|want|)\n",
                    what, i, j, want->m[i][j], got->m[i][j], err, tol, rtol);
        _fail(file, line);
      }
    }
}

void pfamt_fill(void *p, size_t n)
{
  memset(p, PFAMT_SENTINEL, n);
}

int pfamt_is_sentinel(const void *p, size_t n)
{
  const unsigned char *b = (const unsigned char *)p;
  size_t i;
  for (i = 0; i < n; ++i)
    if (b[i] != PFAMT_SENTINEL)
      return 0;
  return 1;
}

double pfamt_asym(const pfam_mat6 *A)
{
  double mx = 0.0;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      if (fabs(A->m[i][j] - A->m[j][i]) > mx)
        mx = fabs(A->m[i][j] - A->m[j][i]);
  return mx;
}

double pfamt_maxabs(const pfam_mat6 *A)
{
  double mx = 0.0;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      if (fabs(A->m[i][j]) > mx)
        mx = fabs(A->m[i][j]);
  return mx;
}

int pfamt_cholesky_ok(const pfam_mat6 *A)
{
  double L[6][6] = {{0.0}};
  int i, j, k;
  for (j = 0; j < 6; ++j) {
    double d = A->m[j][j];
    for (k = 0; k < j; ++k)
      d -= L[j][k] * L[j][k];
    if (!(d > 0.0))
      return 0;
    L[j][j] = sqrt(d);
    for (i = j + 1; i < 6; ++i) {
      double s = 0.5 * (A->m[i][j] + A->m[j][i]);
      for (k = 0; k < j; ++k)
        s -= L[i][k] * L[j][k];
      L[i][j] = s / L[j][j];
    }
  }
  return 1;
}

double pfamt_quad(const pfam_mat6 *A, const double v[3], const double w[3])
{
  double x[6], s = 0.0;
  int i, j;
  for (i = 0; i < 3; ++i) {
    x[i] = v[i];
    x[3 + i] = w[i];
  }
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      s += x[i] * A->m[i][j] * x[j];
  return s;
}

void pfamt_mat6_mul(const pfam_mat6 *A, const pfam_mat6 *B, pfam_mat6 *C)
{
  pfam_mat6 R;
  int i, j, k;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      double s = 0.0;
      for (k = 0; k < 6; ++k)
        s += A->m[i][k] * B->m[k][j];
      R.m[i][j] = s;
    }
  *C = R;
}

void pfamt_mat6_transpose(const pfam_mat6 *A, pfam_mat6 *T)
{
  pfam_mat6 R;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      R.m[i][j] = A->m[j][i];
  *T = R;
}

pfam_canopy pfamt_canopy(double span, double chord, double thickness, double arc_radius,
                         double arc_half_angle)
{
  pfam_canopy c;
  c.span = span;
  c.chord = chord;
  c.thickness = thickness;
  c.arc_radius = arc_radius;
  c.arc_half_angle = arc_half_angle;
  c.k_A = 0.85;
  c.k_B = 1.0;
  c.hstar = PFAM_HSTAR_QUARTER_THETA;
  return c;
}

pfam_canopy pfamt_paper_flat(void)
{
  return pfamt_canopy(REF_SPAN, REF_CHORD, REF_THICKNESS, 0.0, 0.0);
}

pfam_canopy pfamt_paper_arched(void)
{
  return pfamt_canopy(REF_SPAN, REF_CHORD, REF_THICKNESS, REF_ARC_RADIUS, REF_ARC_HALF_ANGLE);
}

void pfamt_diag_is(const pfam_diag *d, pfam_status status, const char *field, const char *part,
                   const char *file, int line)
{
  const int ok = d->status == status && strcmp(d->field, field) == 0 && d->message[0] != '\0' &&
                 (part == NULL || strstr(d->message, part) != NULL);
  if (!ok) {
    print_error("%s:%d: diag: status %d, field \"%s\", message \"%s\"; want status %d, field "
                "\"%s\", a message with \"%s\"\n",
                file, line, (int)d->status, d->field, d->message, (int)status, field,
                part != NULL ? part : "");
    fail();
  }
}

/* One bad canopy: which member, what value, and the status it must give. */
typedef struct bad_case {
  int member; /* 0..6 as in set_member, 7 = hstar */
  double value;
  pfam_status want;
} bad_case;

static void set_member(pfam_canopy *c, int member, double v)
{
  switch (member) {
  case 0: c->span = v; break;
  case 1: c->chord = v; break;
  case 2: c->thickness = v; break;
  case 3: c->arc_radius = v; break;
  case 4: c->arc_half_angle = v; break;
  case 5: c->k_A = v; break;
  case 6: c->k_B = v; break;
  default: c->hstar = (pfam_hstar)(int)v; break;
  }
}

void pfamt_check_bad_canopies(pfamt_terms_fn fn)
{
  const double half_pi = 1.5707963267948966;
  const bad_case cases[] = {
      /* non-finite, every member */
      {0, PFAMT_NAN, PFAM_ENONFINITE},
      {0, PFAMT_INF, PFAM_ENONFINITE},
      {0, -PFAMT_INF, PFAM_ENONFINITE},
      {1, PFAMT_NAN, PFAM_ENONFINITE},
      {1, PFAMT_INF, PFAM_ENONFINITE},
      {1, -PFAMT_INF, PFAM_ENONFINITE},
      {2, PFAMT_NAN, PFAM_ENONFINITE},
      {2, PFAMT_INF, PFAM_ENONFINITE},
      {2, -PFAMT_INF, PFAM_ENONFINITE},
      {3, PFAMT_NAN, PFAM_ENONFINITE},
      {3, PFAMT_INF, PFAM_ENONFINITE},
      {3, -PFAMT_INF, PFAM_ENONFINITE},
      {4, PFAMT_NAN, PFAM_ENONFINITE},
      {4, PFAMT_INF, PFAM_ENONFINITE},
      {4, -PFAMT_INF, PFAM_ENONFINITE},
      {5, PFAMT_NAN, PFAM_ENONFINITE},
      {5, PFAMT_INF, PFAM_ENONFINITE},
      {5, -PFAMT_INF, PFAM_ENONFINITE},
      {6, PFAMT_NAN, PFAM_ENONFINITE},
      {6, PFAMT_INF, PFAM_ENONFINITE},
      {6, -PFAMT_INF, PFAM_ENONFINITE},
      /* each edge of the domain, from the outside */
      {0, 0.0, PFAM_EDOM},
      {0, -1.0, PFAM_EDOM},
      {0, -0.0, PFAM_EDOM},
      {1, 0.0, PFAM_EDOM},
      {1, -1.0, PFAM_EDOM},
      {2, 0.0, PFAM_EDOM},
      {2, -0.15, PFAM_EDOM},
      {2, 1.0000000000000002, PFAM_EDOM}, /* t > c */
      {3, -1e-300, PFAM_EDOM},
      {3, 0.0, PFAM_EDOM}, /* R = 0 with Theta > 0 */
      {4, -1e-300, PFAM_EDOM},
      {4, 1.5707963267948968, PFAM_EDOM},
      {4, 3.2, PFAM_EDOM},
      {5, 0.0, PFAM_EDOM},
      {5, -0.85, PFAM_EDOM},
      {6, 0.0, PFAM_EDOM},
      {6, -1.0, PFAM_EDOM},
      /* unknown enum values */
      {7, 2.0, PFAM_EINVAL},
      {7, -1.0, PFAM_EINVAL},
      {7, 1000.0, PFAM_EINVAL},
      /* an arched wing whose span does not fit its arc and tip caps: the
       * wing spans L = 2 R sin(Theta) + t = 3.0184 by its arc, and b must lie
       * in [L/1.05, L/0.95] = [2.8747, 3.1773] (canopy.h, PFAM_SPAN_RTOL) */
      {0, 2.874, PFAM_EDOM},
      {0, 3.178, PFAM_EDOM},
      {0, 1e300, PFAM_EDOM},
      {0, 1e-300, PFAM_EDOM},
      {3, 2.3, PFAM_EDOM},
      {3, 2.8, PFAM_EDOM},
      {3, 1e300, PFAM_EDOM},
      {3, 1e-300, PFAM_EDOM},
      {4, 0.5, PFAM_EDOM},
      {4, 0.75, PFAM_EDOM},
      {4, half_pi, PFAM_EDOM},
      {4, 1e-300, PFAM_EDOM},
  };
  static const char *const names[8] = {"span",           "chord", "thickness", "arc_radius",
                                       "arc_half_angle", "k_A",   "k_B",       "hstar"};
  size_t i;
  pfam_terms out;
  pfam_diag d;

  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    /* the member at fault: the one set, but the span for an arc it does not fit */
    const int span_rule =
        cases[i].want == PFAM_EDOM &&
        ((cases[i].member == 0 && cases[i].value > 0.0) ||
         (cases[i].member == 3 && cases[i].value > 0.0) ||
         (cases[i].member == 4 && cases[i].value > 0.0 && cases[i].value <= half_pi));
    set_member(&c, cases[i].member, cases[i].value);
    pfamt_fill(&out, sizeof out);
    memset(&d, 0, sizeof d);
    if (fn(&c, &out, &d) != cases[i].want) {
      print_error("bad canopy case %u (member %d, value %g): want status %d, got %d\n", (unsigned)i,
                  cases[i].member, cases[i].value, (int)cases[i].want, (int)fn(&c, &out, NULL));
      fail();
    }
    assert_diag(&d, cases[i].want, span_rule ? "span" : names[cases[i].member], NULL);
    assert_untouched(&out);
  }

  /* two bad members at once: the first code of EINVAL, ENONFINITE, EDOM
   * (status.h) wins, whichever member comes first in the struct */
  {
    pfam_canopy c = pfamt_canopy(-3.0, 1.0, 0.15, 2.5, PFAMT_NAN); /* EDOM, then NaN */
    pfamt_fill(&out, sizeof out);
    assert_status(fn(&c, &out, NULL), PFAM_ENONFINITE);
    c = pfamt_canopy(3.0, 1.0, 2.0, 2.5, 0.611); /* t > c, and k_B infinite */
    c.k_B = PFAMT_INF;
    assert_status(fn(&c, &out, NULL), PFAM_ENONFINITE);
    c.hstar = (pfam_hstar)7; /* and an unknown enum */
    assert_status(fn(&c, &out, NULL), PFAM_EINVAL);
    c = pfamt_canopy(1e120, 1e100, 1e100, 1e120, -0.5); /* overflow and Theta < 0 */
    assert_status(fn(&c, &out, NULL), PFAM_EDOM);
    assert_status(fn(NULL, NULL, NULL), PFAM_EINVAL);
    /* a span that does not fit the arc (b = 4 against 3.018), with a
     * non-finite member, then an unknown enum: those come first */
    c = pfamt_canopy(4.0, 1.0, 0.15, 2.5, 0.611);
    assert_status(fn(&c, &out, NULL), PFAM_EDOM);
    c.k_B = PFAMT_NAN;
    assert_status(fn(&c, &out, NULL), PFAM_ENONFINITE);
    c.hstar = (pfam_hstar)2;
    assert_status(fn(&c, &out, NULL), PFAM_EINVAL);
    assert_untouched(&out);
  }

  /* NULL arguments */
  {
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    pfamt_fill(&out, sizeof out);
    assert_status(fn(NULL, &out, NULL), PFAM_EINVAL);
    assert_untouched(&out);
    assert_status(fn(&c, NULL, NULL), PFAM_EINVAL);
  }

  /* the edges themselves are inside the domain */
  {
    /* t = c, and the semicircle of that wing: b = 2R + t */
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 1.0, 1.0, half_pi);
    assert_status(fn(&c, &out, NULL), PFAM_OK);
    c = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0); /* flat, R = 0 */
    assert_status(fn(&c, &out, NULL), PFAM_OK);
    c = pfamt_canopy(3.0, 1.0, 0.15, 1e300, 0.0); /* flat: any R, the span is free */
    assert_status(fn(&c, &out, NULL), PFAM_OK);
    /* the span rule's edges from the inside (the table above has them from
     * the outside): b in [L/1.05, L/0.95], L = 3.0184, and for b = 3, R in
     * [(0.95 b - t), (1.05 b - t)]/(2 sin Theta) = [2.3532, 2.6147] */
    c = pfamt_canopy(2.8748, 1.0, 0.15, 2.5, 0.611);
    assert_status(fn(&c, &out, NULL), PFAM_OK);
    c.span = 3.1772;
    assert_status(fn(&c, &out, NULL), PFAM_OK);
    c = pfamt_canopy(3.0, 1.0, 0.15, 2.3533, 0.611);
    assert_status(fn(&c, &out, NULL), PFAM_OK);
    c.arc_radius = 2.6146;
    assert_status(fn(&c, &out, NULL), PFAM_OK);
  }

  /* finite inputs whose result overflows: b^3 t^2 */
  {
    pfam_canopy c = pfamt_canopy(1e120, 1e100, 1e100, 1e120, 0.5);
    pfamt_fill(&out, sizeof out);
    assert_status(fn(&c, &out, NULL), PFAM_EDOM);
    assert_untouched(&out);
  }
}

/* A program's captured output, less the lines that gcc's coverage runtime
 * adds when it cannot write its data at exit (under a file-size limit the
 * tests set to simulate a full disk): they are the build's, not the
 * program's. */
static void slurp(const char *path, char *buf, size_t n)
{
  static const char gcov[] = "libgcov profiling error:";
  char *line;
  pfamt_read_file(path, buf, n);
  line = buf;
  while ((line = strstr(line, gcov)) != NULL) {
    char *eol = strchr(line, '\n');
    if (line != buf && line[-1] != '\n') {
      ++line;
      continue;
    }
    memmove(line, eol != NULL ? eol + 1 : line + strlen(line),
            strlen(eol != NULL ? eol + 1 : line + strlen(line)) + 1);
  }
}

int pfamt_run(const char *prog, const char *args, const char *dir, const char *tag, char *out,
              size_t nout, char *err, size_t nerr)
{
  char cmd[16384], op[4096], ep[4096];
  int st, n;
  snprintf(op, sizeof op, "%s/%s.out", dir, tag);
  snprintf(ep, sizeof ep, "%s/%s.err", dir, tag);
  n = snprintf(cmd, sizeof cmd, "\"%s\" %s >\"%s\" 2>\"%s\"", prog, args, op, ep);
  if (n <= 0 || (size_t)n >= sizeof cmd)
    return -1;
  st = system(cmd);
  slurp(op, out, nout);
  slurp(ep, err, nerr);
  if (st == -1 || !WIFEXITED(st))
    return -1;
  return WEXITSTATUS(st);
}

void pfamt_assert_stdout_full(const char *prog, const char *name, const char *const *args, size_t n,
                              const char *dir, char *out, size_t nout, char *err, size_t nerr)
{
  char script[8192], sh[8300], msg[256];
  size_t i;
  snprintf(msg, sizeof msg, "%s: error writing standard output: %s\n", name, strerror(ENOSPC));
  for (i = 0; i < n; ++i) {
    snprintf(script, sizeof script, "exec \"%s\" %s >/dev/full", prog, args[i]);
    snprintf(sh, sizeof sh, "-c '%s'", script);
    if (pfamt_run("/bin/sh", sh, dir, "stdout-full", out, nout, err, nerr) != 1) {
      print_error("'%s' >/dev/full did not give exit status 1\n", args[i]);
      fail();
    }
    assert_string_equal(err, msg);
  }
}

/* --- a minimal JSON validator (RFC 8259 values) ------------------------- */
static const char *ws(const char *p)
{
  while (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')
    ++p;
  return p;
}
static const char *value(const char *p);
static const char *string(const char *p)
{
  if (*p != '"')
    return NULL;
  for (++p; *p != '"'; ++p) {
    if (*p == '\0' || (unsigned char)*p < 0x20)
      return NULL;
    if (*p == '\\' && *++p == '\0')
      return NULL;
  }
  return p + 1;
}
static const char *number(const char *p)
{
  const char *s = p;
  if (*p == '-')
    ++p;
  if (!isdigit((unsigned char)*p))
    return NULL;
  while (isdigit((unsigned char)*p) || *p == '.' || *p == 'e' || *p == 'E' || *p == '+' ||
         *p == '-')
    ++p;
  return p > s ? p : NULL;
}
static const char *seq(const char *p, char close, int keyed)
{
  p = ws(p + 1);
  if (*p == close)
    return p + 1;
  for (;;) {
    if (keyed) {
      if ((p = string(p)) == NULL)
        return NULL;
      p = ws(p);
      if (*p++ != ':')
        return NULL;
    }
    if ((p = value(ws(p))) == NULL)
      return NULL;
    p = ws(p);
    if (*p == close)
      return p + 1;
    if (*p++ != ',')
      return NULL;
    p = ws(p);
  }
}
static const char *value(const char *p)
{
  if (*p == '{')
    return seq(p, '}', 1);
  if (*p == '[')
    return seq(p, ']', 0);
  if (*p == '"')
    return string(p);
  if (strncmp(p, "true", 4) == 0 || strncmp(p, "null", 4) == 0)
    return p + 4;
  if (strncmp(p, "false", 5) == 0)
    return p + 5;
  return number(p);
}
/* exactly one JSON object, then only whitespace */
int pfamt_json_object(const char *s)
{
  const char *p = ws(s);
  if (*p != '{')
    return 0;
  p = value(p);
  return p != NULL && *ws(p) == '\0';
}

/* the number after "key": */
double pfamt_json_number(const char *s, const char *key)
{
  char pat[64];
  const char *p;
  snprintf(pat, sizeof pat, "\"%s\":", key);
  p = strstr(s, pat);
  assert_non_null(p);
  return strtod(p + strlen(pat), NULL);
}

void pfamt_json_matrix(const char *s, const char *key, pfam_mat6 *A)
{
  char pat[64];
  const char *p;
  int i, j;
  snprintf(pat, sizeof pat, "\"%s\":[", key);
  p = strstr(s, pat);
  assert_non_null(p);
  p += strlen(pat);
  for (i = 0; i < 6; ++i) {
    assert_true(*p == '[');
    ++p;
    for (j = 0; j < 6; ++j) {
      char *end;
      A->m[i][j] = strtod(p, &end);
      assert_true(end != p);
      assert_true(*end == (j < 5 ? ',' : ']'));
      p = end + 1;
    }
    if (*p == ',')
      ++p;
  }
  assert_true(*p == ']');
}
