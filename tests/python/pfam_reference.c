/*
 * pfam_reference: prints, as one JSON object at 17 significant digits, the
 * outputs of the C library for the fixed inputs that test_parafoil_am.py also
 * feeds the Python wrapper, so that the two can be compared exactly, and
 * pfam_diag_format's line of each refusal of refusals.h ("messages").
 */
#include <stdio.h>
#include <stdlib.h>

#include <parafoil_am/parafoil_am.h>

#include "refusals.h"

static void m6(const char *key, const pfam_mat6 *A)
{
  int i, j;
  printf("\"%s\":[", key);
  for (i = 0; i < 6; ++i) {
    printf("%s[", i ? "," : "");
    for (j = 0; j < 6; ++j)
      printf("%s%.17g", j ? "," : "", A->m[i][j]);
    printf("]");
  }
  printf("],");
}

static void v3(const char *key, const double v[3])
{
  printf("\"%s\":[%.17g,%.17g,%.17g],", key, v[0], v[1], v[2]);
}

static void terms(const char *key, const pfam_terms *t)
{
  printf("\"%s\":[%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g],", key, t->m[0], t->m[1],
         t->m[2], t->I[0], t->I[1], t->I[2], t->a_pc, t->a_rc);
}

/* "key":"line", as JSON */
static void message(const char *key, const char *line)
{
  printf("\"%s\":\"", key);
  for (; *line; ++line) {
    if (*line == '"' || *line == '\\')
      putchar('\\');
    putchar(*line);
  }
  printf("\",");
}

#define OK(call)                                                                                   \
  do {                                                                                             \
    if ((call) != PFAM_OK) {                                                                       \
      fprintf(stderr, "pfam_reference: %s failed\n", #call);                                       \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

int main(void)
{
  pfam_canopy c;
  const double o[3] = {0.1, -0.2, 0.3}, d[3] = {0.5, 0.25, -1.5}, zero[3] = {0, 0, 0};
  const double r[3] = {0.05, 0.0, 0.4}, v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5};
  const double wind[3] = {1.0, -2.0, 0.5}, f[3] = {5.0, -3.0, 110.0}, g[3] = {1.5, -8.0, 0.7};
  const double ax[3] = {3.0, 2.0, 1.0};
  const pfam_mat3 J = {{{12.0, 0.0, 0.3}, {0.0, 11.0, 0.0}, {0.3, 0.0, 3.0}}};
  pfam_terms ta, tf, tl, tc, tc0, tc1;
  pfam_canopy c0, c1;
  pfam_mat6 A, Q, A0, R, E;
  double pc, rc, p[3], h[3], f0[3], g0[3], f1[3], g1[3], dv[3], dw[3];

  OK(pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, NULL));
  c.hstar = PFAM_HSTAR_ARC;
  OK(pfam_arched_terms(&c, &ta, NULL));
  OK(pfam_flat_terms(&c, &tf, NULL));
  OK(pfam_lissaman_brown_terms(&c, &tl, NULL));
  /* the corrected model on the canopy above, on its flat wing and on one
   * near a corner of the fitted box (b/c = 5.6, t/c = 0.24, 57 deg) */
  OK(pfam_corrected_terms(&c, &tc, NULL));
  c0 = c;
  c0.arc_half_angle = 0.0;
  OK(pfam_corrected_terms(&c0, &tc0, NULL));
  OK(pfam_canopy_from_span_angle(7.0, 1.25, 0.3, 0.995, &c1, NULL));
  OK(pfam_corrected_terms(&c1, &tc1, NULL));
  OK(pfam_matrix(&ta, 1.225, o, &A, NULL));
  OK(pfam_translate(&A, d, &Q, NULL));
  OK(pfam_matrix(&ta, 1.225, zero, &A0, NULL));
  OK(pfam_centres(&A0, &pc, &rc, NULL));
  OK(pfam_rigid_matrix(12.0, r, &J, &R, NULL));
  OK(pfam_momentum(&A, v, w, p, h, NULL));
  OK(pfam_nonlinear(&A, v, w, 0u, f0, g0, NULL));
  OK(pfam_nonlinear(&A, v, w, PFAM_OMIT_MUNK, f1, g1, NULL));
  OK(pfam_accelerations(&R, &A, v, w, wind, f, g, PFAM_OMIT_MUNK, dv, dw, NULL));
  OK(pfam_ellipsoid_matrix(ax, 1.225, &E, NULL));
  printf("{");
  terms("arched", &ta);
  terms("flat", &tf);
  terms("lissaman_brown", &tl);
  terms("corrected", &tc);
  terms("corrected_flat", &tc0);
  terms("corrected_corner", &tc1);
  printf("\"corrected_corner_canopy\":[%.17g,%.17g],", c1.arc_radius, c1.arc_half_angle);
  m6("matrix", &A);
  m6("translate", &Q);
  printf("\"centres\":[%.17g,%.17g],", pc, rc);
  m6("rigid", &R);
  v3("p", p);
  v3("h", h);
  v3("f", f0);
  v3("g", g0);
  v3("f_omit", f1);
  v3("g_omit", g1);
  v3("dv", dv);
  v3("dw", dw);
  m6("ellipsoid", &E);
  printf("\"messages\":{");
  if (pfamt_refusals(message) != 0) {
    fprintf(stderr, "pfam_reference: a refusal was not refused\n");
    exit(1);
  }
  printf("\"end\":\"\"},");
  printf("\"version\":\"%s\"}\n", pfam_version());
  return 0;
}
