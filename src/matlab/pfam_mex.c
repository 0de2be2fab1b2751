/*
 * pfam_mex.c: the argument checks, conversions and errors of the MEX
 * functions (pfam_mex.h).
 */
#include "pfam_mex.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const CANOPY_FIELDS[8] = {"span",           "chord", "thickness", "arc_radius",
                                             "arc_half_angle", "k_A",   "k_B",       "hstar"};
static const char *const TERMS_FIELDS[4] = {"m", "I", "a_pc", "a_rc"};

/* Raises id with "fn: " and the formatted text. Octave puts the MEX
 * function's name before the message itself, so the Octave build
 * (PFAMX_OCTAVE) leaves it out. */
#if defined(__GNUC__)
#  define PFAMX_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#  define PFAMX_PRINTF(f, a)
#endif
static void fail_with(const char *id, const char *fn, const char *fmt, ...) PFAMX_PRINTF(3, 4);
static void fail_with(const char *id, const char *fn, const char *fmt, ...)
{
  char text[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
#ifdef PFAMX_OCTAVE
  (void)fn;
  mexErrMsgIdAndTxt(id, "%s", text);
#else
  mexErrMsgIdAndTxt(id, "%s: %s", fn, text);
#endif
}

/* "6x6", "1x3x2": the size of an array, for the messages */
static void size_text(const mxArray *a, char *buf, size_t len)
{
  const mwSize nd = mxGetNumberOfDimensions(a);
  const mwSize *d = mxGetDimensions(a);
  size_t used = 0;
  mwSize i;
  buf[0] = '\0';
  for (i = 0; i < nd && used + 24 < len; ++i) {
    const int n = snprintf(buf + used, len - used, "%s%lu", i ? "x" : "", (unsigned long)d[i]);
    if (n < 0)
      break;
    used += (size_t)n;
  }
}

/* raises pfam:usage: "fn: argument k (name) must be WANT, not a CLASS of size S" */
static void bad_arg(const char *fn, const mxArray *a, int k, const char *name, const char *want)
{
  char size[64];
  size_text(a, size, sizeof size);
  fail_with("pfam:usage", fn, "argument %d (%s) must be %s, not a %s%s%s of size %s (help %s)", k,
            name, want, mxIsComplex(a) ? "complex " : "", mxIsSparse(a) ? "sparse " : "",
            mxGetClassName(a), size, fn);
}

static int real_double(const mxArray *a)
{
  return mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a);
}

int pfamx_nargs(const char *fn, int nlhs, int nrhs, int min_in, int max_in, int max_out)
{
  if (nrhs < min_in || nrhs > max_in) {
    if (min_in == max_in)
      fail_with("pfam:usage", fn, "expected %d input%s, got %d (help %s)", min_in,
                min_in == 1 ? "" : "s", nrhs, fn);
    else
      fail_with("pfam:usage", fn, "expected %d to %d inputs, got %d (help %s)", min_in, max_in,
                nrhs, fn);
    return 0;
  }
  if (nlhs > max_out) {
    fail_with("pfam:usage", fn, "at most %d output%s, asked for %d (help %s)", max_out,
              max_out == 1 ? "" : "s", nlhs, fn);
    return 0;
  }
  return 1;
}

int pfamx_scalar(const char *fn, const mxArray *a, int k, const char *name, double *out)
{
  *out = 0.0;
  if (!real_double(a) || mxGetNumberOfElements(a) != 1) {
    bad_arg(fn, a, k, name, "a real double scalar");
    return 0;
  }
  *out = mxGetPr(a)[0];
  return 1;
}

int pfamx_vec3(const char *fn, const mxArray *a, int k, const char *name, double out[3])
{
  int i;
  for (i = 0; i < 3; ++i)
    out[i] = 0.0;
  if (!real_double(a) || mxGetNumberOfDimensions(a) != 2 || mxGetNumberOfElements(a) != 3 ||
      (mxGetM(a) != 1 && mxGetN(a) != 1)) {
    bad_arg(fn, a, k, name, "a real double vector of 3 elements");
    return 0;
  }
  for (i = 0; i < 3; ++i)
    out[i] = mxGetPr(a)[i];
  return 1;
}

/* n x n column-major into row-major */
static int square(const char *fn, const mxArray *a, int k, const char *name, size_t n, double *rows)
{
  size_t i, j;
  for (i = 0; i < n * n; ++i)
    rows[i] = 0.0;
  if (!real_double(a) || mxGetNumberOfDimensions(a) != 2 || mxGetM(a) != n || mxGetN(a) != n) {
    bad_arg(fn, a, k, name, n == 6 ? "a real double 6x6 matrix" : "a real double 3x3 matrix");
    return 0;
  }
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j)
      rows[i * n + j] = mxGetPr(a)[j * n + i];
  return 1;
}

int pfamx_mat6(const char *fn, const mxArray *a, int k, const char *name, pfam_mat6 *out)
{
  return square(fn, a, k, name, 6, &out->m[0][0]);
}

int pfamx_mat3(const char *fn, const mxArray *a, int k, const char *name, pfam_mat3 *out)
{
  return square(fn, a, k, name, 3, &out->m[0][0]);
}

int pfamx_flags(const char *fn, const mxArray *a, int k, const char *name, unsigned *out)
{
  double x;
  *out = 0u;
  if (!pfamx_scalar(fn, a, k, name, &x))
    return 0;
  if (!(x >= 0.0 && x < 4294967296.0 && x == floor(x))) {
    fail_with("pfam:usage", fn,
              "argument %d (%s) must be a whole number from 0 to 2^32 - 1, not %g "
              "(help %s)",
              k, name, x, fn);
    return 0;
  }
  *out = (unsigned)x;
  return 1;
}

/* a 1x1 struct with exactly the n fields named */
static int struct_of(const char *fn, const mxArray *a, int k, const char *name,
                     const char *const *fields, int n, const char *what)
{
  int i, j;
  if (!mxIsStruct(a) || mxGetNumberOfElements(a) != 1) {
    bad_arg(fn, a, k, name, what);
    return 0;
  }
  for (i = 0; i < n; ++i)
    if (mxGetField(a, 0, fields[i]) == NULL) {
      fail_with("pfam:usage", fn, "argument %d (%s) has no field '%s' (help %s)", k, name,
                fields[i], fn);
      return 0;
    }
  for (j = 0; j < mxGetNumberOfFields(a); ++j) {
    const char *f = mxGetFieldNameByNumber(a, j);
    int known = 0;
    for (i = 0; i < n; ++i)
      known |= strcmp(f, fields[i]) == 0;
    if (!known) {
      fail_with("pfam:usage", fn, "argument %d (%s) has an unknown field '%s' (help %s)", k, name,
                f, fn);
      return 0;
    }
  }
  return 1;
}

/* a field that must be a real double scalar (want == 1) or 3-vector (3) */
static int field_values(const char *fn, const mxArray *s, int k, const char *name,
                        const char *field, size_t want, double *out)
{
  const mxArray *f = mxGetField(s, 0, field);
  size_t i;
  for (i = 0; i < want; ++i)
    out[i] = 0.0;
  if (f == NULL || !real_double(f) || mxGetNumberOfElements(f) != want ||
      mxGetNumberOfDimensions(f) != 2 || (mxGetM(f) != 1 && mxGetN(f) != 1)) {
    char size[64];
    if (f != NULL)
      size_text(f, size, sizeof size);
    fail_with("pfam:usage", fn,
              "argument %d (%s): field '%s' must be %s, not a %s%s%s of size %s (help %s)", k, name,
              field, want == 1 ? "a real double scalar" : "a real double vector of 3 elements",
              f != NULL && mxIsComplex(f) ? "complex " : "",
              f != NULL && mxIsSparse(f) ? "sparse " : "",
              f != NULL ? mxGetClassName(f) : "missing", f != NULL ? size : "0", fn);
    return 0;
  }
  for (i = 0; i < want; ++i)
    out[i] = mxGetPr(f)[i];
  return 1;
}

int pfamx_canopy(const char *fn, const mxArray *a, int k, const char *name, pfam_canopy *out)
{
  double *const member[7] = {&out->span,           &out->chord, &out->thickness, &out->arc_radius,
                             &out->arc_half_angle, &out->k_A,   &out->k_B};
  const mxArray *h;
  int i;
  memset(out, 0, sizeof *out);
  if (!struct_of(fn, a, k, name, CANOPY_FIELDS, 8,
                 "a 1x1 struct with the fields of pfam_canopy_make's result"))
    return 0;
  for (i = 0; i < 7; ++i)
    if (!field_values(fn, a, k, name, CANOPY_FIELDS[i], 1, member[i]))
      return 0;
  /* hstar: a name or a pfam_hstar value; any other whole number is passed
   * on as it is, and an unknown name as the value after the last, for the
   * library to refuse (PFAM_EINVAL, field "hstar") in its words */
  h = mxGetField(a, 0, "hstar");
  out->hstar = (pfam_hstar)(PFAM_HSTAR_ARC + 1);
  if (mxIsChar(h) && mxGetNumberOfDimensions(h) == 2 && mxGetM(h) <= 1) {
    char buf[32];
    if (mxGetNumberOfElements(h) < sizeof buf && mxGetString(h, buf, sizeof buf) == 0) {
      if (strcmp(buf, "quarter-theta") == 0)
        out->hstar = PFAM_HSTAR_QUARTER_THETA;
      else if (strcmp(buf, "arc") == 0)
        out->hstar = PFAM_HSTAR_ARC;
    }
  } else if (real_double(h) && mxGetNumberOfElements(h) == 1) {
    const double x = mxGetPr(h)[0];
    if (x == floor(x) && x >= -2147483647.0 && x <= 2147483647.0)
      out->hstar = (pfam_hstar)(int)x;
  } else {
    char size[64];
    size_text(h, size, sizeof size);
    fail_with("pfam:usage", fn,
              "argument %d (%s): field 'hstar' must be 'quarter-theta', 'arc', 0 or "
              "1, not a %s of size %s (help %s)",
              k, name, mxGetClassName(h), size, fn);
    return 0;
  }
  return 1;
}

int pfamx_terms(const char *fn, const mxArray *a, int k, const char *name, pfam_terms *out)
{
  memset(out, 0, sizeof *out);
  if (!struct_of(fn, a, k, name, TERMS_FIELDS, 4,
                 "a 1x1 struct with the fields m, I, a_pc and a_rc"))
    return 0;
  return field_values(fn, a, k, name, "m", 3, out->m) &&
         field_values(fn, a, k, name, "I", 3, out->I) &&
         field_values(fn, a, k, name, "a_pc", 1, &out->a_pc) &&
         field_values(fn, a, k, name, "a_rc", 1, &out->a_rc);
}

mxArray *pfamx_from_canopy(const pfam_canopy *c)
{
  const double v[7] = {c->span,           c->chord, c->thickness, c->arc_radius,
                       c->arc_half_angle, c->k_A,   c->k_B};
  mxArray *s = mxCreateStructMatrix(1, 1, 8, (const char **)CANOPY_FIELDS);
  int i;
  for (i = 0; i < 7; ++i)
    mxSetField(s, 0, CANOPY_FIELDS[i], mxCreateDoubleScalar(v[i]));
  if (c->hstar == PFAM_HSTAR_QUARTER_THETA)
    mxSetField(s, 0, "hstar", mxCreateString("quarter-theta"));
  else if (c->hstar == PFAM_HSTAR_ARC)
    mxSetField(s, 0, "hstar", mxCreateString("arc"));
  else
    mxSetField(s, 0, "hstar", mxCreateDoubleScalar((double)c->hstar));
  return s;
}

static mxArray *row3(const double v[3])
{
  mxArray *a = mxCreateDoubleMatrix(1, 3, mxREAL);
  int i;
  for (i = 0; i < 3; ++i)
    mxGetPr(a)[i] = v[i];
  return a;
}

mxArray *pfamx_from_terms(const pfam_terms *t)
{
  mxArray *s = mxCreateStructMatrix(1, 1, 4, (const char **)TERMS_FIELDS);
  mxSetField(s, 0, "m", row3(t->m));
  mxSetField(s, 0, "I", row3(t->I));
  mxSetField(s, 0, "a_pc", mxCreateDoubleScalar(t->a_pc));
  mxSetField(s, 0, "a_rc", mxCreateDoubleScalar(t->a_rc));
  return s;
}

mxArray *pfamx_from_mat6(const pfam_mat6 *A)
{
  mxArray *a = mxCreateDoubleMatrix(6, 6, mxREAL);
  double *p = mxGetPr(a);
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      p[j * 6 + i] = A->m[i][j];
  return a;
}

mxArray *pfamx_from_vec3(const double v[3])
{
  mxArray *a = mxCreateDoubleMatrix(3, 1, mxREAL);
  int i;
  for (i = 0; i < 3; ++i)
    mxGetPr(a)[i] = v[i];
  return a;
}

void pfamx_diag_init(pfam_diag *d)
{
  memset(d, 0, sizeof *d);
  d->index_base = 1;
}

void pfamx_fail(const char *fn, const pfam_diag *d)
{
  char id[48], line[PFAM_DIAG_FIELD_LEN + PFAM_DIAG_MESSAGE_LEN + 256];
  const char *name = pfam_status_name(d->status);
  snprintf(id, sizeof id, "pfam:%s", strncmp(name, "PFAM_", 5) == 0 ? name + 5 : name);
  /* Octave puts the function's name before the message itself */
#ifdef PFAMX_OCTAVE
  pfam_diag_format(d, NULL, line, sizeof line);
  (void)fn;
#else
  pfam_diag_format(d, fn, line, sizeof line);
#endif
  mexErrMsgIdAndTxt(id, "%s", line);
}
