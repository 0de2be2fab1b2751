/* examples/c/glide.c: pfam_accelerations() in a simulator's loop. pfam-sim's
 * vehicle glides in still air with a roll rate of 0.2 rad/s at the start,
 * and RK4 follows its pendulum motion for 5 s.
 *
 * Build it against the installed package (docs/c.md; -lm for its own
 * sqrt, atan2 and isfinite):
 *   cc glide.c $(pkg-config --cflags --libs parafoil_am) -lm -o glide && ./glide
 */
#include <math.h>
#include <stdio.h>

#include <parafoil_am/parafoil_am.h>

/* pfam-sim's vehicle: the paper's wing at 1 m chord (0.8 kg, plus 0.45 kg of
 * enclosed air) and an 8 kg payload 0.25 m below the confluence point c,
 * gliding in still air. The equations are about O, the centre of mass,
 * 0.0991 m above c. */
typedef struct vehicle {
  pfam_mat6 A_real, A_app; /* both about O */
  double weight;           /* N, of the solid mass */
  double r_canopy[3];      /* where the air force acts, from O */
} vehicle;

static void cross(const double a[3], const double b[3], double out[3])
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/* x = [v, w, d]: the velocity of O, the angular velocity and the earth's
 * down direction, all in body axes (d turns as dd/dt = d x w) */
static pfam_status derivative(const vehicle *veh, const double x[9], double dx[9], pfam_diag *diag)
{
  const double still_air[3] = {0.0, 0.0, 0.0};
  double va[3], f[3], g[3], q, alpha, cl, cd;
  pfam_status s;
  int i;

  cross(x + 3, veh->r_canopy, va); /* the canopy's air velocity: v + w x r */
  for (i = 0; i < 3; ++i)
    va[i] += x[i];
  q = 0.5 * 1.225 * 3.0 * sqrt(va[0] * va[0] + va[1] * va[1] + va[2] * va[2]);
  alpha = atan2(va[2], va[0]);
  cl = 0.091 + 0.90 * alpha; /* pfam-sim's lift and drag coefficients */
  cd = 0.25 + 0.12 * alpha * alpha;
  f[0] = q * (cl * va[2] - cd * va[0]); /* lift across va, drag against it */
  f[1] = q * -cd * va[1];
  f[2] = q * (-cl * va[0] - cd * va[2]);
  cross(veh->r_canopy, f, g); /* the moment about O */
  for (i = 0; i < 3; ++i)
    f[i] += veh->weight * x[6 + i];
  /* coefficients from flight tests already hold the Munk moment */
  s = pfam_accelerations(&veh->A_real, &veh->A_app, x, x + 3, still_air, f, g, PFAM_OMIT_MUNK, dx,
                         dx + 3, diag);
  if (s == PFAM_OK)
    cross(x + 6, x + 3, dx + 6);
  return s;
}

int main(void)
{
  pfam_canopy c; /* b, c, t and Theta; R = (b - t)/(2 sin Theta) = 2.484 */
  const double o[3] = {0.0, 0.0, -0.0991}; /* O from c; z is down */
  const double r_cg[3] = {0.0, 0.0, 0.0};  /* the centre of mass from O */
  const pfam_mat3 J_cg = {{{8.26, 0.0, 0.0}, {0.0, 7.44, 0.0}, {0.0, 0.0, 1.13}}}; /* kg m^2 */
  vehicle veh = {.weight = 8.8 * 9.80665, .r_canopy = {0.0, 0.0, -2.233}};
  double x[9] = {7.848, 0.0, 4.138, 0.2, 0.0, 0.0, 0.0, 0.0, 1.0}; /* trim, and p = 0.2 rad/s */
  const double h = 0.005;                                          /* s */
  double bank = 0.0, peak = 0.0, t_peak = 0.0;                     /* deg, deg, s */
  pfam_terms t;
  pfam_diag d = {0};
  char line[512];
  int n, i, k;

  /* once: both inertias about O, in sea-level air */
  if (pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &c, &d) != PFAM_OK ||
      pfam_arched_terms(&c, &t, &d) != PFAM_OK ||
      pfam_matrix(&t, 1.225, o, &veh.A_app, &d) != PFAM_OK ||
      pfam_rigid_matrix(9.25, r_cg, &J_cg, &veh.A_real, &d) != PFAM_OK)
    goto fail;
  for (n = 1; n <= 1000; ++n) { /* 5 s of RK4 */
    double dx[4][9], y[9];
    for (k = 0; k < 4; ++k) {
      for (i = 0; i < 9; ++i)
        y[i] = k == 0 ? x[i] : x[i] + (k == 3 ? h : 0.5 * h) * dx[k - 1][i];
      if (derivative(&veh, y, dx[k], &d) != PFAM_OK)
        goto fail;
    }
    for (i = 0; i < 9; ++i)
      x[i] += h / 6.0 * (dx[0][i] + 2.0 * dx[1][i] + 2.0 * dx[2][i] + dx[3][i]);
    bank = atan2(x[7], x[8]) * 57.29577951308232;
    if (bank > peak) {
      peak = bank;
      t_peak = n * h;
    }
  }
  for (i = 0; i < 9; ++i)
    if (!isfinite(x[i])) {
      fprintf(stderr, "glide: the state is not finite at 5 s\n");
      return 1;
    }
  printf("p = 0.2 rad/s at 0 s: the bank peaks at %.2f deg at %.2f s; at 5 s, p = %.4f rad/s, "
         "bank %.2f deg, u = %.2f m/s\n",
         peak, t_peak, x[3], bank, x[0]);
  return 0;
fail:
  pfam_diag_format(&d, "glide", line, sizeof line);
  fprintf(stderr, "%s\n", line);
  return 1;
}
