/*
 * pfam_mex_reference: the C library's outputs for the fixed inputs that
 * tests/matlab/test_pfam.m also gives the MEX functions, so that the two can
 * be compared bit for bit. One line per result: a name, then the numbers at
 * 17 significant digits (a 6x6 matrix row by row, as C stores it; terms as
 * m11 m22 m33 I11 I22 I33 a_pc a_rc; a canopy as its seven numbers and
 * hstar); and "msg_KEY" then pfam_diag_format's line of each refusal of
 * tests/support/refusals.h. Exit status 1 if a call fails.
 */
#include <stdio.h>
#include <stdlib.h>

#include <parafoil_am/parafoil_am.h>

#include "refusals.h"

static int failed;

static void check(pfam_status s, const char *what)
{
  if (s != PFAM_OK) {
    fprintf(stderr, "pfam_mex_reference: %s: %s\n", what, pfam_strerror(s));
    failed = 1;
  }
}

static void numbers(const char *name, const double *x, int n)
{
  int i;
  printf("%s", name);
  for (i = 0; i < n; ++i)
    printf(" %.17g", x[i]);
  printf("\n");
}

/* "msg_KEY LINE": pfam_diag_format's line of a refusal of refusals.h */
static void message(const char *key, const char *line)
{
  printf("msg_%s %s\n", key, line);
}

static void mat6(const char *name, const pfam_mat6 *A)
{
  numbers(name, &A->m[0][0], 36);
}

static void terms(const char *name, const pfam_terms *t)
{
  const double x[8] = {t->m[0], t->m[1], t->m[2], t->I[0], t->I[1], t->I[2], t->a_pc, t->a_rc};
  numbers(name, x, 8);
}

static void canopy(const char *name, const pfam_canopy *c)
{
  const double x[8] = {c->span,           c->chord, c->thickness, c->arc_radius,
                       c->arc_half_angle, c->k_A,   c->k_B,       (double)c->hstar};
  numbers(name, x, 8);
}

/* The canopies of test_pfam.m, in its order: the paper's arched wing
 * (Table 2, R = 2.5) with h* = Theta/4 and with the exact arc, its flat wing
 * (Table 1), and a wing of other proportions with other k_A, k_B. */
static pfam_canopy nth_canopy(int k)
{
  pfam_canopy c;
  check(pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, NULL), "make");
  if (k == 1)
    c.hstar = PFAM_HSTAR_ARC;
  if (k == 2)
    c.arc_half_angle = 0.0;
  if (k == 3) {
    check(pfam_canopy_make(8.0, 2.5, 0.4, 6.74, 0.6, &c, NULL), "make");
    c.k_A = 0.9;
    c.k_B = 0.339;
  }
  return c;
}

int main(void)
{
  const double o[3] = {0.1, -0.2, 0.3}, d[3] = {0.5, 0.25, -1.5};
  const double r[3] = {0.05, 0.0, 0.4}, v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5};
  const double wind[3] = {1.0, -2.0, 0.5}, f[3] = {5.0, -3.0, 110.0}, g[3] = {1.5, -8.0, 0.7};
  const double ax[3] = {3.0, 2.0, 1.0};
  const pfam_mat3 J = {{{12.0, 0.0, 0.3}, {0.0, 11.0, 0.0}, {0.3, 0.0, 3.0}}};
  pfam_canopy c;
  pfam_terms t;
  pfam_mat6 A, Q, R;
  double pc, rc, p[3], h[3], dv[3], dw[3], x[6];
  char name[32];
  int k;

  for (k = 0; k < 4; ++k) {
    const pfam_canopy ck = nth_canopy(k);
    snprintf(name, sizeof name, "flat%d", k);
    check(pfam_flat_terms(&ck, &t, NULL), name);
    terms(name, &t);
    snprintf(name, sizeof name, "lb%d", k);
    check(pfam_lissaman_brown_terms(&ck, &t, NULL), name);
    terms(name, &t);
    snprintf(name, sizeof name, "corrected%d", k); /* all four inside the fitted box */
    check(pfam_corrected_terms(&ck, &t, NULL), name);
    terms(name, &t);
    snprintf(name, sizeof name, "air%d", k);
    check(pfam_enclosed_air_matrix(&ck, 1.225, o, &A, NULL), name);
    mat6(name, &A);
    snprintf(name, sizeof name, "arched%d", k);
    check(pfam_arched_terms(&ck, &t, NULL), name);
    terms(name, &t);
    snprintf(name, sizeof name, "matrix%d", k);
    check(pfam_matrix(&t, 1.225, o, &A, NULL), name);
    mat6(name, &A);
  }
  check(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &c, NULL), "from_span_angle");
  canopy("from_span_angle", &c);
  check(pfam_canopy_from_span_radius(4.0, 1.3, 0.2, 3.0, &c, NULL), "from_span_radius");
  canopy("from_span_radius", &c);
  check(pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, NULL), "make");
  canopy("make", &c);

  /* the dynamics on the paper's arched wing's matrix about o */
  c = nth_canopy(0);
  check(pfam_arched_terms(&c, &t, NULL), "arched");
  check(pfam_matrix(&t, 1.225, o, &A, NULL), "matrix");
  check(pfam_translate(&A, d, &Q, NULL), "translate");
  mat6("translate", &Q);
  check(pfam_centres(&Q, &pc, &rc, NULL), "centres");
  x[0] = pc;
  x[1] = rc;
  numbers("centres", x, 2);
  check(pfam_rigid_matrix(12.0, r, &J, &R, NULL), "rigid");
  mat6("rigid", &R);
  check(pfam_momentum(&A, v, w, p, h, NULL), "momentum");
  numbers("momentum_p", p, 3);
  numbers("momentum_h", h, 3);
  check(pfam_nonlinear(&A, v, w, 0u, p, h, NULL), "nonlinear");
  numbers("nonlinear_f", p, 3);
  numbers("nonlinear_g", h, 3);
  check(pfam_nonlinear(&A, v, w, PFAM_OMIT_MUNK, p, h, NULL), "nonlinear omit");
  numbers("nonlinear_omit_f", p, 3);
  numbers("nonlinear_omit_g", h, 3);
  check(pfam_accelerations(&R, &A, v, w, wind, f, g, 0u, dv, dw, NULL), "accelerations");
  numbers("accelerations_dv", dv, 3);
  numbers("accelerations_dw", dw, 3);
  check(pfam_accelerations(&R, &A, v, w, wind, f, g, PFAM_OMIT_MUNK, dv, dw, NULL),
        "accelerations omit");
  numbers("accelerations_omit_dv", dv, 3);
  numbers("accelerations_omit_dw", dw, 3);
  check(pfam_ellipsoid_matrix(ax, 1.225, &A, NULL), "ellipsoid");
  mat6("ellipsoid", &A);
  if (pfamt_refusals(message) != 0) {
    fprintf(stderr, "pfam_mex_reference: a refusal was not refused\n");
    failed = 1;
  }
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
