/*
 * fuzz_core: libFuzzer harness over every public function of the core
 * library. The input's first byte picks the function; the rest is read as
 * raw doubles (so NaN, Inf, denormals and extremes all occur) and as an int
 * for enums and flags.
 *
 * Invariants, each a trap when broken:
 * - the status is one of the core's documented codes (0 to -4);
 * - on PFAM_OK every output is finite, and the matrices that are promised
 *   symmetric (pfam_matrix, pfam_rigid_matrix, pfam_ellipsoid_matrix) are
 *   exactly symmetric, with non-negative diagonals and |A_ij| <= sqrt(A_ii
 *   A_jj) up to rounding (necessary for positive semi-definiteness);
 * - on any error every output is byte-identical to what it was.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>

#define CHECK(c)                                                                                   \
  do {                                                                                             \
    if (!(c))                                                                                      \
      __builtin_trap();                                                                            \
  } while (0)

static const unsigned char FILL = 0x5A;

static void fill(void *p, size_t n)
{
  memset(p, FILL, n);
}

static int filled(const void *p, size_t n)
{
  const unsigned char *b = (const unsigned char *)p;
  size_t i;
  for (i = 0; i < n; ++i)
    if (b[i] != FILL)
      return 0;
  return 1;
}

static int finite_all(const double *x, size_t n)
{
  size_t i;
  for (i = 0; i < n; ++i)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}

static void check_status(pfam_status s)
{
  CHECK(s == PFAM_OK || s == PFAM_EINVAL || s == PFAM_ENONFINITE || s == PFAM_EDOM ||
        s == PFAM_ENOTSPD);
}

/* the output of a call: finite and as promised on success, untouched otherwise */
static void check_out(pfam_status s, const void *out, size_t n)
{
  check_status(s);
  if (s == PFAM_OK)
    CHECK(finite_all((const double *)out, n / sizeof(double)));
  else
    CHECK(filled(out, n));
}

/* Symmetric, non-negative diagonal, and the Cauchy-Schwarz bound
 * |A_ij| <= sqrt(A_ii) sqrt(A_jj) of a positive semi-definite matrix, to
 * rounding. The square roots are taken separately (their product would
 * underflow for tiny inputs), and pairs with a subnormal diagonal are skipped:
 * their rounding error is not bounded relatively. */
static void check_psd_shape(const pfam_mat6 *A)
{
  int i, j;
  for (i = 0; i < 6; ++i) {
    CHECK(A->m[i][i] >= 0.0);
    for (j = 0; j < 6; ++j) {
      CHECK(A->m[i][j] == A->m[j][i]);
      if (A->m[i][i] >= DBL_MIN && A->m[j][j] >= DBL_MIN)
        CHECK(fabs(A->m[i][j]) <= sqrt(A->m[i][i]) * sqrt(A->m[j][j]) * (1.0 + 1e-9));
    }
  }
}

static pfam_canopy canopy_from(const double *d, int e)
{
  pfam_canopy c;
  c.span = d[0];
  c.chord = d[1];
  c.thickness = d[2];
  c.arc_radius = d[3];
  c.arc_half_angle = d[4];
  c.k_A = d[5];
  c.k_B = d[6];
  c.hstar = (pfam_hstar)e;
  return c;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  double d[100];
  int e = 0;
  unsigned sel;
  pfam_status s;
  if (size < 1)
    return 0;
  sel = data[0] % 15u;
  memset(d, 0, sizeof d);
  if (size > 1) {
    const size_t n = size - 1 < sizeof d ? size - 1 : sizeof d;
    memcpy(d, data + 1, n);
    if (size - 1 >= sizeof d + sizeof e)
      memcpy(&e, data + 1 + sizeof d, sizeof e);
    else
      e = (int)(data[size - 1] % 4u) - 1; /* -1..2: the valid enums and two bad ones */
  }

  switch (sel) {
  case 0: { /* canopy check */
    const pfam_canopy c = canopy_from(d, e);
    const char *field = (const char *)&FILL;
    s = pfam_canopy_check(&c, &field);
    check_status(s);
    CHECK(s == PFAM_OK ? field == (const char *)&FILL : field != NULL && field[0] != '\0');
    break;
  }
  case 1:
  case 2:
  case 3: { /* the three term models */
    const pfam_canopy c = canopy_from(d, e);
    pfam_terms t;
    fill(&t, sizeof t);
    s = sel == 1 ? pfam_flat_terms(&c, &t)
        : sel == 2 ? pfam_arched_terms(&c, &t)
                   : pfam_lissaman_brown_terms(&c, &t);
    check_out(s, &t, sizeof t);
    CHECK(s != PFAM_OK || pfam_canopy_check(&c, NULL) == PFAM_OK);
    break;
  }
  case 4: { /* pfam_matrix */
    pfam_terms t;
    pfam_mat6 A;
    memcpy(&t, d, sizeof t);
    fill(&A, sizeof A);
    s = pfam_matrix(&t, d[8], d + 9, &A);
    check_out(s, &A, sizeof A);
    if (s == PFAM_OK)
      check_psd_shape(&A);
    break;
  }
  case 5: { /* pfam_translate, also in place */
    pfam_mat6 A, Q, B;
    memcpy(&A, d, sizeof A);
    fill(&Q, sizeof Q);
    s = pfam_translate(&A, d + 36, &Q);
    check_out(s, &Q, sizeof Q);
    B = A;
    CHECK(pfam_translate(&B, d + 36, &B) == s);
    CHECK(s != PFAM_OK || memcmp(&B, &Q, sizeof B) == 0);
    CHECK(s == PFAM_OK || memcmp(&B, &A, sizeof B) == 0);
    break;
  }
  case 6: { /* pfam_centres */
    pfam_mat6 A;
    double pr[2];
    memcpy(&A, d, sizeof A);
    fill(pr, sizeof pr);
    s = pfam_centres(&A, &pr[0], &pr[1]);
    check_out(s, pr, sizeof pr);
    break;
  }
  case 7: { /* pfam_rigid_matrix */
    pfam_mat3 J;
    pfam_mat6 A;
    memcpy(&J, d + 4, sizeof J);
    fill(&A, sizeof A);
    s = pfam_rigid_matrix(d[0], d + 1, &J, &A);
    check_out(s, &A, sizeof A);
    if (s == PFAM_OK)
      check_psd_shape(&A);
    break;
  }
  case 8: { /* pfam_momentum */
    pfam_mat6 A;
    double ph[6];
    memcpy(&A, d, sizeof A);
    fill(ph, sizeof ph);
    s = pfam_momentum(&A, d + 36, d + 39, ph, ph + 3);
    check_out(s, ph, sizeof ph);
    break;
  }
  case 9: { /* pfam_nonlinear, any flags */
    pfam_mat6 A;
    double fg[6];
    memcpy(&A, d, sizeof A);
    fill(fg, sizeof fg);
    s = pfam_nonlinear(&A, d + 36, d + 39, (unsigned)e, fg, fg + 3);
    check_out(s, fg, sizeof fg);
    CHECK(((unsigned)e & ~PFAM_OMIT_MUNK) == 0u || s == PFAM_EINVAL);
    break;
  }
  case 10: { /* pfam_accelerations on arbitrary matrices */
    pfam_mat6 R, A;
    double rates[6];
    memcpy(&R, d, sizeof R);
    memcpy(&A, d + 36, 28 * sizeof(double)); /* the rest of A from the vectors' bytes */
    memcpy(&A.m[4][4], d + 64, 8 * sizeof(double));
    fill(rates, sizeof rates);
    s = pfam_accelerations(&R, &A, d + 72, d + 75, d + 78, d + 81, d + 84, (unsigned)e, rates,
                           rates + 3);
    check_out(s, rates, sizeof rates);
    break;
  }
  case 11: { /* pfam_accelerations on symmetric matrices: reaches the solve */
    pfam_mat6 R, A;
    double rates[6];
    int i, j, k = 0;
    for (i = 0; i < 6; ++i)
      for (j = i; j < 6; ++j, ++k) {
        R.m[i][j] = R.m[j][i] = d[k];
        A.m[i][j] = A.m[j][i] = d[21 + k];
      }
    for (i = 0; i < 6; ++i) /* often positive definite */
      R.m[i][i] = fabs(R.m[i][i]) + 6.0 * (fabs(d[90]) < 1e3 ? fabs(d[90]) : 1.0);
    fill(rates, sizeof rates);
    s = pfam_accelerations(&R, &A, d + 42, d + 45, d + 48, d + 51, d + 54, (unsigned)e & 1u,
                           rates, rates + 3);
    check_out(s, rates, sizeof rates);
    break;
  }
  case 12: { /* pfam_ellipsoid_matrix */
    pfam_mat6 A;
    int i, j;
    fill(&A, sizeof A);
    s = pfam_ellipsoid_matrix(d, d[3], &A);
    check_out(s, &A, sizeof A);
    if (s == PFAM_OK) {
      check_psd_shape(&A);
      for (i = 0; i < 6; ++i)
        for (j = 0; j < 6; ++j)
          CHECK(i == j || A.m[i][j] == 0.0);
    }
    break;
  }
  case 13: { /* pfam_carlson_rd */
    double r;
    fill(&r, sizeof r);
    s = pfam_carlson_rd(d[0], d[1], d[2], &r);
    check_out(s, &r, sizeof r);
    CHECK(s != PFAM_OK || r > 0.0);
    break;
  }
  default: { /* strerror and version: never NULL, for any code */
    const char *t = pfam_strerror((pfam_status)e);
    CHECK(t != NULL && t[0] != '\0');
    CHECK(pfam_version() != NULL);
    break;
  }
  }
  return 0;
}
