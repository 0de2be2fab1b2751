/*
 * pfam-sim: a 6-DOF glide and turn of a rigid parafoil and payload, run with
 * three apparent-mass models side by side (none, Lissaman-Brown, Barrows
 * arched), written as CSV and plotted as SVG.
 *
 * The model:
 * - One rigid body: the canopy's fabric, the air it encloses
 *   (pfam_enclosed_air_matrix(), real mass, not apparent) and the payload.
 *   The equations of motion are about the centre of the real mass, O.
 * - Apparent mass from the library: pfam_matrix() about O, added to the
 *   real mass in pfam_accelerations() (Eq. 69, with wind). The steady Munk
 *   moment is omitted (PFAM_OMIT_MUNK), because the aerodynamic moment
 *   coefficients contain it (text after Eq. 66).
 * - Gravity on the solid mass; the enclosed air's weight and buoyancy
 *   cancel.
 * - Linear aerodynamics at the canopy (the arc centroid, well above O: the
 *   lever arm that makes the system a pendulum), with the coefficient set of
 *   the Snowflake
 *   airdrop system (Mortaloni, Yakimenko, Dobrokhodov and Howard, "On the
 *   Development of a Six-Degree-of-Freedom Model of a Low-Aspect-Ratio
 *   Parafoil Delivery System", AIAA 2003-2105; also tabulated in
 *   O. A. Yakimenko (ed.), Precision Aerial Delivery Systems, AIAA 2015):
 *   CL0 0.091, CLa 0.90, CD0 0.25, CDa2 0.12, CYb -0.23, Clb -0.036,
 *   Clp -0.84, Clr -0.082, Clda -0.0035, Cm0 0.35, Cma -0.72, Cmq -1.49,
 *   Cnb -0.0015, Cnp -0.082, Cnr -0.27, Cnda 0.0115 (rates made
 *   dimensionless with b/2V and c/2V; da the asymmetric brake, -1..1). They
 *   are applied here to the geometry given on the command line: this is a
 *   demonstration of the apparent-mass models, not a model of that vehicle.
 * - Fixed-step RK4 on position, attitude quaternion, v and omega.
 *
 * Scenario: a glide from an approximate trim, then at --brake-time a step of
 * asymmetric brake. Output: CSV of the three runs, with each record's roll
 * acceleration minus that of the run without apparent mass at the same
 * time; an SVG of five panels: the roll acceleration and that difference
 * over the 3.5 s about the step, the roll rate over the 8 s about it, and
 * the bank and turn rate over the whole run (both files or neither); and a
 * summary with the roll acceleration at the step and its peak for each
 * model. The brake is held constant over each RK4 step; the step that
 * contains --brake-time is split there, where the response to the brake
 * alone is taken.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "failure.h"
#include "output.h"
#include "svgplot.h"

#define PROG "pfam-sim"
#define PI 3.14159265358979323846
#define G0 9.80665
#define NMODELS 3

typedef struct aero {
  double CL0, CLa, CD0, CDa2, CYb, Clb, Clp, Clr, Clda, Cm0, Cma, Cmq, Cnb, Cnp, Cnr, Cnda;
} aero;

/* Snowflake ADS coefficients (see the header comment for the source). */
static const aero SNOWFLAKE = {0.091,   0.90, 0.25,  0.12,  -0.23,   -0.036, -0.84, -0.082,
                               -0.0035, 0.35, -0.72, -1.49, -0.0015, -0.082, -0.27, 0.0115};

enum model { NONE, LISSAMAN_BROWN, BARROWS };
static const char *const model_name[NMODELS] = {"none", "lissaman-brown", "barrows"};
static const char *const model_label[NMODELS] = {"no apparent mass", "Lissaman-Brown (1993)",
                                                 "Barrows (2002) arched"};
static const char *const model_color[NMODELS] = {"#7f7f7f", "#1f77b4", "#d62728"};

typedef struct options {
  pfamp_cli_canopy cc; /* the flags; canopy below once the geometry rule is applied */
  pfam_canopy canopy;
  double duration, step, brake, brake_time, density, canopy_mass, payload_mass;
  double wind[3]; /* earth axes: north, east, down */
  const char *csv, *svg;
} options;

typedef struct vehicle {
  pfam_mat6 A_real, A_app;
  double S, b, c, rho, m_solid;
  double r_solid[3]; /* centre of the solid mass relative to O */
  double r_aero[3];  /* where the aerodynamic force acts (the canopy), from O */
  const aero *k;
  double da; /* the asymmetric brake applied now: the run sets it per step */
  double wind_n[3];
  pfam_diag *diag; /* where a failed library call says why */
} vehicle;

/* ---- small vector helpers ------------------------------------------- */
static void cross(const double a[3], const double b[3], double o[3])
{
  const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
               z = a[0] * b[1] - a[1] * b[0];
  o[0] = x;
  o[1] = y;
  o[2] = z;
}

/* body-to-earth rotation matrix of the unit quaternion q = (w, x, y, z) */
static void quat_dcm(const double q[4], double R[3][3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  R[0][0] = 1 - 2 * (y * y + z * z);
  R[0][1] = 2 * (x * y - w * z);
  R[0][2] = 2 * (x * z + w * y);
  R[1][0] = 2 * (x * y + w * z);
  R[1][1] = 1 - 2 * (x * x + z * z);
  R[1][2] = 2 * (y * z - w * x);
  R[2][0] = 2 * (x * z - w * y);
  R[2][1] = 2 * (y * z + w * x);
  R[2][2] = 1 - 2 * (x * x + y * y);
}

static void euler(const double q[4], double *phi, double *theta, double *psi)
{
  double R[3][3];
  quat_dcm(q, R);
  *phi = atan2(R[2][1], R[2][2]);
  *theta = -asin(fmax(-1.0, fmin(1.0, R[2][0])));
  *psi = atan2(R[1][0], R[0][0]);
}

/* ---- the vehicle ----------------------------------------------------- */

/* Builds the real and apparent inertia about the centre of real mass. The
 * real mass is two bodies, each as a matrix about the confluence point c
 * (Eq. 59's form), summed and moved to their centre of mass O:
 * - the solid: the fabric, its mass spread evenly over the arc (a curved
 *   sheet of one chord), and the payload, a 0.3 m cube a quarter chord
 *   below c (one body, so that a fabric of almost no mass still has a
 *   positive definite inertia);
 * - the enclosed air, pfam_enclosed_air_matrix() (the model's body:
 *   elliptic sections along the arc, tip caps). */
static pfam_status build(const options *o, enum model m, vehicle *veh, pfam_diag *d)
{
  const pfam_canopy *c = &o->canopy;
  const double th = c->arc_half_angle, R = c->arc_radius, rho = o->density;
  const double m_f = o->canopy_mass, m_p = o->payload_mass, m_s = m_f + m_p;
  const double z_can = th > 0.0 ? -R * sin(th) / th : -R; /* arc centroid, z down */
  const double z_pay = 0.25 * c->chord;                   /* payload just below c */
  const double z_s = (m_f * z_can + m_p * z_pay) / m_s;   /* the solid's centroid */
  const double zero[3] = {0.0, 0.0, 0.0};
  const double df = z_can - z_s, dp = z_pay - z_s;
  veh->diag = d;
  double y2, z2, z_cg, r[3] = {0.0, 0.0, 0.0};
  pfam_mat3 J = {{{0}}};
  pfam_mat6 A_c, A_air;
  pfam_terms t;
  pfam_status s;
  double o_app[3];
  int i, j;

  /* the fabric: second moments of the arc about its centroid */
  if (th > 0.0) {
    const double zbar = R * sin(th) / th;
    y2 = R * R * (0.5 - sin(2.0 * th) / (4.0 * th));
    z2 = R * R * (0.5 + sin(2.0 * th) / (4.0 * th)) - zbar * zbar;
  } else {
    y2 = c->span * c->span / 12.0;
    z2 = 0.0;
  }
  /* the solid about its centroid: fabric and payload, parallel axes along z */
  J.m[0][0] = m_f * (y2 + z2 + df * df) + m_p * (0.09 / 6.0 + dp * dp);
  J.m[1][1] = m_f * (c->chord * c->chord / 12.0 + z2 + df * df) + m_p * (0.09 / 6.0 + dp * dp);
  J.m[2][2] = m_f * (c->chord * c->chord / 12.0 + y2) + m_p * 0.09 / 6.0;
  r[2] = z_s;
  if ((s = pfam_rigid_matrix(m_s, r, &J, &A_c, d)) != PFAM_OK)
    return s;
  /* the enclosed air */
  if ((s = pfam_enclosed_air_matrix(c, rho, zero, &A_air, d)) != PFAM_OK)
    return s;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      A_c.m[i][j] += A_air.m[i][j];
  /* O, the centre of the real mass: on the z axis, where A_15 / A_11 puts it */
  z_cg = A_c.m[0][4] / A_c.m[0][0];
  r[2] = z_cg;
  if ((s = pfam_translate(&A_c, r, &veh->A_real, d)) != PFAM_OK)
    return s;

  /* apparent mass about O: the library's matrix at O = (0, 0, z_cg) from c */
  o_app[0] = 0.0;
  o_app[1] = 0.0;
  o_app[2] = z_cg;
  if (m == NONE) {
    memset(&veh->A_app, 0, sizeof veh->A_app);
  } else {
    /* the library refuses a density whose apparent mass underflows, which
     * would fly the model with none */
    s = m == BARROWS ? pfam_arched_terms(c, &t, d) : pfam_lissaman_brown_terms(c, &t, d);
    if (s != PFAM_OK)
      return s;
    if ((s = pfam_matrix(&t, rho, o_app, &veh->A_app, d)) != PFAM_OK)
      return s;
  }

  veh->S = c->span * c->chord;
  veh->b = c->span;
  veh->c = c->chord;
  veh->rho = rho;
  veh->m_solid = m_s;
  veh->r_solid[0] = veh->r_solid[1] = 0.0;
  veh->r_solid[2] = z_s - z_cg;
  veh->r_aero[0] = veh->r_aero[1] = 0.0;
  veh->r_aero[2] = z_can - z_cg;
  veh->k = &SNOWFLAKE;
  veh->da = 0.0;
  memcpy(veh->wind_n, o->wind, sizeof veh->wind_n);
  return PFAM_OK;
}

/* state x: position NED (3), quaternion body->NED (4), v body (3), w body (3) */
#define NX 13

/* External force and moment about O, and the body-axis wind. The
 * aerodynamic force and the coefficient moments act at the canopy, r_aero,
 * with the airspeed there; r_aero x F carries them to O. */
static void loads(const vehicle *veh, const double x[NX], double f[3], double g[3],
                  double wind_b[3], double *alpha, double *beta, double *V)
{
  const aero *k = veh->k;
  const double *v = x + 7, *w = x + 10;
  const double da = veh->da;
  double R[3][3], va[3], wr[3], qbar, a, bta, CL, CD, CY, gb[3], fg[3], mg[3], fa[3], ma[3];
  int i;
  quat_dcm(x + 3, R);
  cross(w, veh->r_aero, wr);
  for (i = 0; i < 3; ++i) { /* earth-to-body: R^T */
    wind_b[i] = R[0][i] * veh->wind_n[0] + R[1][i] * veh->wind_n[1] + R[2][i] * veh->wind_n[2];
    gb[i] = R[2][i] * G0;
    va[i] = v[i] + wr[i] - wind_b[i];
  }
  *V = sqrt(va[0] * va[0] + va[1] * va[1] + va[2] * va[2]);
  a = atan2(va[2], va[0]);
  bta = asin(va[1] / *V);
  *alpha = a;
  *beta = bta;
  qbar = 0.5 * veh->rho * *V * *V;
  CL = k->CL0 + k->CLa * a;
  CD = k->CD0 + k->CDa2 * a * a;
  CY = k->CYb * bta;
  for (i = 0; i < 3; ++i)
    f[i] = -qbar * veh->S * CD * va[i] / *V;
  f[0] += qbar * veh->S * CL * sin(a);
  f[2] -= qbar * veh->S * CL * cos(a);
  f[1] += qbar * veh->S * CY;
  {
    const double ph = w[0] * veh->b / (2.0 * *V), qh = w[1] * veh->c / (2.0 * *V),
                 rh = w[2] * veh->b / (2.0 * *V);
    g[0] = qbar * veh->S * veh->b * (k->Clb * bta + k->Clp * ph + k->Clr * rh + k->Clda * da);
    g[1] = qbar * veh->S * veh->c * (k->Cm0 + k->Cma * a + k->Cmq * qh);
    g[2] = qbar * veh->S * veh->b * (k->Cnb * bta + k->Cnp * ph + k->Cnr * rh + k->Cnda * da);
  }
  /* the aerodynamic force, moved from the canopy to O */
  cross(veh->r_aero, f, ma);
  /* gravity on the solid mass, at its own centre */
  for (i = 0; i < 3; ++i) {
    fa[i] = f[i];
    fg[i] = veh->m_solid * gb[i];
  }
  cross(veh->r_solid, fg, mg);
  for (i = 0; i < 3; ++i) {
    f[i] = fa[i] + fg[i];
    g[i] += ma[i] + mg[i];
  }
}

static pfam_status deriv(const vehicle *veh, const double x[NX], double dx[NX])
{
  const double *q = x + 3, *v = x + 7, *w = x + 10;
  double f[3], g[3], wind_b[3], a, b, V, R[3][3];
  int i;
  loads(veh, x, f, g, wind_b, &a, &b, &V);
  quat_dcm(q, R);
  for (i = 0; i < 3; ++i)
    dx[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
  dx[3] = -0.5 * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]);
  dx[4] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
  dx[5] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
  dx[6] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
  return pfam_accelerations(&veh->A_real, &veh->A_app, v, w, wind_b, f, g, PFAM_OMIT_MUNK, dx + 7,
                            dx + 10, veh->diag);
}

/* One RK4 step of h, the brake held at veh->da throughout. */
static pfam_status rk4(const vehicle *veh, double h, double x[NX])
{
  double k1[NX], k2[NX], k3[NX], k4[NX], y[NX], n;
  pfam_status s;
  int i;
  if ((s = deriv(veh, x, k1)) != PFAM_OK)
    return s;
  for (i = 0; i < NX; ++i)
    y[i] = x[i] + 0.5 * h * k1[i];
  if ((s = deriv(veh, y, k2)) != PFAM_OK)
    return s;
  for (i = 0; i < NX; ++i)
    y[i] = x[i] + 0.5 * h * k2[i];
  if ((s = deriv(veh, y, k3)) != PFAM_OK)
    return s;
  for (i = 0; i < NX; ++i)
    y[i] = x[i] + h * k3[i];
  if ((s = deriv(veh, y, k4)) != PFAM_OK)
    return s;
  for (i = 0; i < NX; ++i)
    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  n = sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]);
  for (i = 3; i < 7; ++i)
    x[i] /= n;
  return PFAM_OK;
}

/* ---- one run ----------------------------------------------------------- */
typedef struct trace {
  int n;
  double *t, *phi, *p, *pdot, *turn, *theta, *psi, *q, *r, *V, *alpha, *beta, *alt;
  double *dpdot;    /* pdot minus the no-apparent-mass run's at the same time */
  int has_step;     /* the brake steps in within the run (or before it) */
  double pdot_step; /* the roll acceleration at the step, deg/s^2 */
} trace;

static int trace_alloc(trace *tr, int n)
{
  double **cols[14];
  int i;
  cols[0] = &tr->t;
  cols[1] = &tr->phi;
  cols[2] = &tr->p;
  cols[3] = &tr->pdot;
  cols[4] = &tr->turn;
  cols[5] = &tr->theta;
  cols[6] = &tr->psi;
  cols[7] = &tr->q;
  cols[8] = &tr->r;
  cols[9] = &tr->V;
  cols[10] = &tr->alpha;
  cols[11] = &tr->beta;
  cols[12] = &tr->alt;
  cols[13] = &tr->dpdot;
  tr->n = 0;
  for (i = 0; i < 14; ++i)
    if ((*cols[i] = calloc((size_t)n, sizeof(double))) == NULL)
      return -1;
  return 0;
}

/* every value of record i is finite: the CSV never carries a NaN */
static int trace_finite(const trace *tr, int i)
{
  const double v[13] = {tr->t[i],     tr->phi[i],  tr->p[i],  tr->pdot[i], tr->turn[i],
                        tr->theta[i], tr->psi[i],  tr->q[i],  tr->r[i],    tr->V[i],
                        tr->alpha[i], tr->beta[i], tr->alt[i]};
  int k;
  for (k = 0; k < 13; ++k)
    if (!isfinite(v[k]))
      return 0;
  return 1;
}

static void trace_free(trace *tr)
{
  free(tr->t), free(tr->phi), free(tr->p), free(tr->pdot), free(tr->turn), free(tr->theta);
  free(tr->psi), free(tr->q), free(tr->r), free(tr->V), free(tr->alpha), free(tr->beta);
  free(tr->alt), free(tr->dpdot);
}

static double wall(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The number of RK4 steps: at least one, at most 2e7 + 1 (scenario_error). */
static long step_count(const options *o)
{
  const long steps = (long)ceil(o->duration / o->step - 1e-9);
  return steps > 0 ? steps : 1;
}

/* the time after n of the steps: the last one ends on the duration */
static double time_at(const options *o, long n, long steps)
{
  return n >= steps ? o->duration : (double)n * o->step;
}

/* The roll acceleration at the brake step, into tr: dp/dt from the state
 * x at the step time, with the brake on (veh->da). */
static pfam_status at_step(const vehicle *veh, const double x[NX], trace *tr)
{
  double dx[NX];
  const pfam_status s = deriv(veh, x, dx);
  if (s != PFAM_OK)
    return s;
  tr->pdot_step = dx[10] * 180.0 / PI;
  tr->has_step = 1;
  return isfinite(tr->pdot_step) ? PFAM_OK : PFAM_ENONFINITE;
}

/* Advances x from t to t1. The brake steps in at t_b: a step that contains
 * t_b is split there, and each part holds the brake constant, so that no
 * RK4 stage beyond t_b applies the brake to the state before it (the state
 * at t_b would already roll, and a discontinuity inside a step costs RK4
 * its order). At t_b, the response to the brake alone goes into tr. */
static pfam_status advance(vehicle *veh, const options *o, double t, double t1, double x[NX],
                           trace *tr)
{
  const double tb = o->brake_time;
  if (t < tb && tb < t1) {
    pfam_status s;
    veh->da = 0.0;
    if ((s = rk4(veh, tb - t, x)) != PFAM_OK)
      return s;
    veh->da = o->brake;
    if ((s = at_step(veh, x, tr)) != PFAM_OK)
      return s;
    return rk4(veh, t1 - tb, x);
  }
  veh->da = t >= tb ? o->brake : 0.0;
  return rk4(veh, t1 - t, x);
}

/* The release altitude: the ground is this far below the start. */
#define RELEASE_M 1000.0

/* Runs one model; records every `every` steps and the last, and the roll
 * acceleration at the brake step if it is within the run (at its start for
 * a brake from t <= 0). With ground set, the run ends where the vehicle
 * reaches the ground: the step that crosses it is taken again, shortened
 * to where the altitude, linear over the step, is 0, and *t_ground says
 * when (+inf if it stays in the air). Returns the library status
 * (PFAM_ENONFINITE for a record that is not finite). */
static pfam_status run(const options *o, enum model m, long every, int ground, trace *tr,
                       double t_start, double *t_ground, pfam_diag *d)
{
  vehicle veh;
  pfam_status s = build(o, m, &veh, d);
  const long steps = step_count(o);
  const double V0 = 9.0, a0 = 0.45, th0 = 0.0;
  double x[NX] = {0}, t = 0.0;
  long n;
  int end = 0;
  tr->n = 0;
  tr->has_step = 0;
  *t_ground = (double)INFINITY;
  if (s != PFAM_OK)
    return s;
  x[2] = -RELEASE_M;
  x[3] = cos(0.5 * th0);
  x[5] = sin(0.5 * th0);
  /* trim is relative to the air: the inertial velocity adds the wind */
  {
    double R[3][3];
    int i;
    quat_dcm(x + 3, R);
    x[7] = V0 * cos(a0);
    x[9] = V0 * sin(a0);
    for (i = 0; i < 3; ++i)
      x[7 + i] += R[0][i] * o->wind[0] + R[1][i] * o->wind[1] + R[2][i] * o->wind[2];
  }
  for (n = 0;; ++n) {
    veh.da = t >= o->brake_time ? o->brake : 0.0;
    /* the step on a step boundary, or before the start: the response to
     * the brake alone, from the state there (advance() finds the others) */
    if (!tr->has_step && t >= o->brake_time && (s = at_step(&veh, x, tr)) != PFAM_OK)
      return s;
    if (n % every == 0 || end) {
      double dx[NX], f[3], g[3], wb[3], a, b, V, phi, th, psi;
      const int i = tr->n++;
      s = deriv(&veh, x, dx);
      if (s != PFAM_OK)
        return s;
      loads(&veh, x, f, g, wb, &a, &b, &V);
      euler(x + 3, &phi, &th, &psi);
      tr->t[i] = t;
      tr->phi[i] = phi * 180.0 / PI;
      tr->theta[i] = th * 180.0 / PI;
      tr->psi[i] = psi * 180.0 / PI;
      tr->p[i] = x[10] * 180.0 / PI;
      tr->q[i] = x[11] * 180.0 / PI;
      tr->r[i] = x[12] * 180.0 / PI;
      tr->pdot[i] = dx[10] * 180.0 / PI;
      /* turn rate: d(psi)/dt = (q sin phi + r cos phi) / cos theta */
      tr->turn[i] = (x[11] * sin(phi) + x[12] * cos(phi)) / cos(th) * 180.0 / PI;
      tr->V[i] = V;
      tr->alpha[i] = a * 180.0 / PI;
      tr->beta[i] = b * 180.0 / PI;
      tr->alt[i] = -x[2];
      if (!trace_finite(tr, i))
        return PFAM_ENONFINITE;
      if (i > 0 && i % 500 == 0 && wall() - t_start > 1.0)
        fprintf(stderr, PROG ": %s: t = %.0f of %.0f s\n", model_name[m], t, o->duration);
    }
    if (end)
      break;
    {
      double t1 = time_at(o, n + 1, steps), x0[NX];
      const int had_step = tr->has_step;
      memcpy(x0, x, sizeof x0);
      if ((s = advance(&veh, o, t, t1, x, tr)) != PFAM_OK)
        return s;
      if (ground && x[2] >= 0.0) {            /* on or below the ground */
        const double h0 = -x0[2], h1 = -x[2]; /* the heights at the step's ends */
        t1 = t + h0 / (h0 - h1) * (t1 - t);
        memcpy(x, x0, sizeof x0);
        tr->has_step = had_step; /* a brake step beyond the ground is not in the run */
        if ((s = advance(&veh, o, t, t1, x, tr)) != PFAM_OK)
          return s;
        *t_ground = t1;
        end = 1;
      }
      t = t1;
      end = end || n + 1 == steps;
    }
  }
  return PFAM_OK;
}

/* ---- command line ------------------------------------------------------ */
static void usage(FILE *f)
{
  fprintf(f,
          "usage: " PROG " [options]\n"
          "A 6-DOF glide and turn of a parafoil and payload with three apparent-mass\n"
          "models side by side: none, Lissaman-Brown (1993), Barrows (2002) arched.\n"
          "Lengths in metres, masses in kg.\n"
          "\n"
          "geometry (in metres: the aerodynamics and the density are SI):\n"
          "%s"
          "vehicle and air:\n"
          "  --canopy-mass KG    solid canopy mass            [0.8]\n"
          "  --payload-mass KG   payload mass                 [8]\n"
          "  --density RHO       air density, kg/m^3          [1.225]\n"
          "                      (refused if the apparent mass underflows)\n"
          "  --wind N,E,D        steady wind, earth axes, m/s [0,0,0]\n"
          "scenario:\n"
          "  --duration S        simulated time               [40]\n"
          "                      the runs end sooner where the first of them reaches\n"
          "                      the ground, 1000 m below the release (the summary\n"
          "                      says so)\n"
          "  --step S            RK4 step                     [0.005]\n"
          "  --brake DA          asymmetric brake, -1..1      [0.5]\n"
          "  --brake-time S      when the brake steps in      [15]\n"
          "output:\n"
          "  --csv PATH          time histories               [pfam-sim.csv]\n"
          "  --svg PATH          plot                         [pfam-sim.svg]\n"
          "                      both are written or neither; '' skips one\n"
          "  --help              this text\n"
          "\n"
          "The summary gives per model the roll acceleration at the brake step (the\n"
          "brake on, from the glide's state at that time; '-' if the run ends first),\n"
          "the peaks of |p'| and |p| from the step on, and the bank and turn rate at\n"
          "the end.\n"
          "\n"
          "Exit status: 0 success, 1 a value refused (by the library, or a scenario\n"
          "value out of its range) or an output error, 2 a usage error.\n",
          pfamp_cli_canopy_help);
}

static int usage_error(const char *fmt, const char *arg)
{
  return pfamp_cli_usage_line(PROG, fmt, arg);
}

/* the options that take a value, beside the canopy's */
static int known(const char *name)
{
  static const char names[][20] = {
      "--span",           "--chord", "--thickness",  "--radius",  "--half-angle",
      "--half-angle-deg", "--kA",    "--kB",         "--hstar",   "--duration",
      "--step",           "--brake", "--brake-time", "--density", "--canopy-mass",
      "--payload-mass",   "--wind",  "--csv",        "--svg"};
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i)
    if (strcmp(name, names[i]) == 0)
      return 1;
  return 0;
}

static int parse_args(int argc, char **argv, options *o)
{
  static const struct {
    const char *name;
    size_t off;
  } nums[] = {
      {"--duration", offsetof(options, duration)},
      {"--step", offsetof(options, step)},
      {"--brake", offsetof(options, brake)},
      {"--brake-time", offsetof(options, brake_time)},
      {"--density", offsetof(options, density)},
      {"--canopy-mass", offsetof(options, canopy_mass)},
      {"--payload-mass", offsetof(options, payload_mass)},
  };
  pfamp_cli it;
  int r;
  pfamp_cli_init(&it, argc, argv);
  while ((r = pfamp_cli_next(&it)) != 0) {
    const char *val;
    size_t i;
    int k, done = 0;
    if (r < 0)
      return pfamp_cli_bad_argument(PROG, &it);
    if (strcmp(it.name, "--help") == 0) {
      usage(stdout);
      exit(pfamp_output_stdout(PROG));
    }
    if (!known(it.name))
      return usage_error("unknown option '%s'", it.name);
    val = pfamp_cli_value(&it);
    if (val == NULL)
      return usage_error("%s needs a value", it.name);
    k = pfamp_cli_canopy_flag(it.name, val, &o->cc);
    if (k < 0)
      return pfamp_cli_bad_value(PROG, it.name, val);
    if (k > 0)
      continue;
    for (i = 0; i < sizeof nums / sizeof nums[0] && !done; ++i)
      if (strcmp(it.name, nums[i].name) == 0) {
        if (!pfamp_cli_double(val, (double *)(void *)((char *)o + nums[i].off)))
          return pfamp_cli_bad_value(PROG, it.name, val);
        done = 1;
      }
    if (done)
      continue;
    if (strcmp(it.name, "--wind") == 0) {
      if (!pfamp_cli_vec3(val, o->wind))
        return usage_error("--wind wants N,E,D, got '%s'", val);
    } else if (strcmp(it.name, "--csv") == 0) {
      o->csv = val;
    } else {
      o->svg = val;
    }
  }
  return 0;
}

/* Scenario values the library does not check. */
static const char *scenario_error(const options *o)
{
  if (!(o->duration > 0.0 && o->duration <= 1e5))
    return "--duration must be in (0, 1e5]";
  if (!(o->step > 0.0 && o->step <= 0.1))
    return "--step must be in (0, 0.1]";
  if (!(o->duration / o->step <= 2e7))
    return "--duration / --step must be at most 2e7";
  if (!(fabs(o->brake) <= 1.0))
    return "--brake must be in [-1, 1]";
  if (!isfinite(o->brake_time))
    return "--brake-time must be finite";
  if (!(o->canopy_mass > 0.0 && isfinite(o->canopy_mass)))
    return "--canopy-mass must be positive";
  if (!(o->payload_mass > 0.0 && isfinite(o->payload_mass)))
    return "--payload-mass must be positive";
  if (!(o->density > 0.0 && isfinite(o->density)))
    return "--density must be positive";
  if (!isfinite(o->wind[0]) || !isfinite(o->wind[1]) || !isfinite(o->wind[2]))
    return "--wind must be finite";
  return NULL;
}

static void put_csv(FILE *f, const void *ctx)
{
  const trace *tr = (const trace *)ctx;
  int m, i;
  fprintf(f, "model,t_s,phi_deg,theta_deg,psi_deg,p_dps,q_dps,r_dps,pdot_dps2,turn_rate_dps,"
             "airspeed_mps,alpha_deg,beta_deg,altitude_m,pdot_minus_none_dps2\n");
  /* t to 12 digits: up to 2e7 steps apart, whatever --step */
  for (m = 0; m < NMODELS; ++m)
    for (i = 0; i < tr[m].n; ++i)
      fprintf(f, "%s,%.12g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
              model_name[m], tr[m].t[i], tr[m].phi[i], tr[m].theta[i], tr[m].psi[i], tr[m].p[i],
              tr[m].q[i], tr[m].r[i], tr[m].pdot[i], tr[m].turn[i], tr[m].V[i], tr[m].alpha[i],
              tr[m].beta[i], tr[m].alt[i], tr[m].dpdot[i]);
}

/* The plot, five panels. The step's effect lasts a few seconds of a run of
 * forty, so the first three are zoomed on it: the roll acceleration, where
 * the models differ most (the legend gives each one's value at the step),
 * its difference from the run without apparent mass, and the roll rate.
 * The bank and the turn rate are over the whole run. */
#define NPANELS 5
typedef struct plot {
  pfamp_svg_series s[NPANELS][NMODELS];
  pfamp_svg_panel panels[NPANELS];
  pfamp_svg_view views[NPANELS];
  pfamp_svg_extras extras;
  char title[160], step_label[NMODELS][80], caption[NPANELS][120];
  pfamp_svg_plot svg;
} plot;

/* [brake + lo, brake + hi] within the run, or the whole run (0, 0) */
static void zoom(pfamp_svg_view *v, const options *o, double lo, double hi)
{
  const double a = fmax(0.0, o->brake_time + lo), b = fmin(o->duration, o->brake_time + hi);
  v->x_lo = 0.0;
  v->x_hi = 0.0;
  if (o->brake_time >= 0.0 && o->brake_time < o->duration && a < b) {
    v->x_lo = a;
    v->x_hi = b;
  }
}

static void make_plot(plot *pl, const trace tr[NMODELS], const options *o)
{
  static const char *const ylabel[NPANELS] = {"dp/dt [deg/s^2]", "difference [deg/s^2]",
                                              "p [deg/s]", "bank [deg]", "turn rate [deg/s]"};
  int m, k;
  for (m = 0; m < NMODELS; ++m) {
    const pfamp_svg_series base = {model_label[m], model_color[m], tr[m].t, NULL, tr[m].n, m == 0};
    for (k = 0; k < NPANELS; ++k)
      pl->s[k][m] = base;
    if (tr[m].has_step)
      snprintf(pl->step_label[m], sizeof pl->step_label[m], "%s: %.3g", model_label[m],
               tr[m].pdot_step);
    else /* no step within the run */
      snprintf(pl->step_label[m], sizeof pl->step_label[m], "%s", model_label[m]);
    pl->s[0][m].label = pl->step_label[m];
    pl->s[0][m].y = tr[m].pdot;
    pl->s[1][m].y = tr[m].dpdot;
    pl->s[2][m].y = tr[m].p;
    pl->s[3][m].y = tr[m].phi;
    pl->s[4][m].y = tr[m].turn;
  }
  snprintf(pl->caption[0], sizeof pl->caption[0],
           "Roll acceleration dp/dt; the legend gives its value at the step [deg/s^2]");
  snprintf(pl->caption[1], sizeof pl->caption[1],
           "Roll acceleration minus that of the run without apparent mass");
  snprintf(pl->caption[2], sizeof pl->caption[2], "Roll rate p");
  snprintf(pl->caption[3], sizeof pl->caption[3], "Bank angle, the whole run");
  snprintf(pl->caption[4], sizeof pl->caption[4], "Turn rate, the whole run");
  zoom(&pl->views[0], o, -0.5, 3.0);
  zoom(&pl->views[1], o, -0.5, 3.0);
  zoom(&pl->views[2], o, -1.0, 7.0);
  zoom(&pl->views[3], o, 0.0, 0.0);
  zoom(&pl->views[4], o, 0.0, 0.0);
  for (k = 0; k < NPANELS; ++k) {
    pl->panels[k].ylabel = ylabel[k];
    pl->panels[k].series = pl->s[k];
    pl->panels[k].nseries = NMODELS;
    pl->views[k].caption = pl->caption[k];
  }
  snprintf(pl->title, sizeof pl->title,
           "pfam-sim: asymmetric brake %.2g at t = %.3g s, three apparent-mass models", o->brake,
           o->brake_time);
  pl->svg.title = pl->title;
  pl->svg.xlabel = "time [s]";
  pl->svg.panels = pl->panels;
  pl->svg.npanels = NPANELS;
  pl->extras.views = pl->views;
  pl->extras.panel_height = 190.0;
  pl->extras.mark_label = "brake";
  pl->extras.mark_x = o->brake_time;
}

static void put_svg(FILE *f, const void *ctx)
{
  const plot *pl = (const plot *)ctx;
  pfamp_svg_print_ex(f, &pl->svg, &pl->extras);
}

/* Every vehicle first: an input out of a model's range is told as such,
 * before any run. Returns 0 or the exit status 1. */
static int build_all(const options *o, pfam_diag *d)
{
  int m;
  for (m = 0; m < NMODELS; ++m) {
    vehicle veh;
    if (build(o, (enum model)m, &veh, d) != PFAM_OK) {
      char where[64];
      snprintf(where, sizeof where, PROG ": model %s", model_name[m]);
      return pfamp_fail(where, d, NULL);
    }
  }
  return 0;
}

/* Every run to the ground or to --duration; if one reaches the ground, all
 * three again to that time, so that their records stay at the same times
 * and the run ends with none of them below the ground. *lander is the
 * model that landed first, or -1; *simulated the seconds flown in all.
 * Returns 0 or the exit status 1. */
static int run_all(options *o, long every, trace *tr, int *lander, double *simulated, pfam_diag *d)
{
  double t_ground[NMODELS];
  const double t0 = wall();
  int m, pass;
  *lander = -1;
  *simulated = 0.0;
  for (pass = 0; pass < 2; ++pass) {
    for (m = 0; m < NMODELS; ++m) {
      if (run(o, (enum model)m, every, pass == 0, &tr[m], t0, &t_ground[m], d) != PFAM_OK) {
        char where[96];
        snprintf(where, sizeof where, PROG ": model %s (the vehicle left the model's domain)",
                 model_name[m]);
        return pfamp_fail(where, d, NULL);
      }
      *simulated += tr[m].t[tr[m].n - 1];
      if (pass == 0 && t_ground[m] < o->duration &&
          (*lander < 0 || t_ground[m] < t_ground[*lander]))
        *lander = m;
    }
    if (*lander < 0)
      break;
    if (pass == 0)
      o->duration = t_ground[*lander];
  }
  return 0;
}

/* The difference from the run without apparent mass, record by record
 * (the runs share their steps, so their records are at the same times).
 * Returns 0 or the exit status 1. */
static int differences(trace *tr)
{
  int m, i;
  for (m = 0; m < NMODELS; ++m) {
    if (tr[m].n != tr[NONE].n) {
      fprintf(stderr, PROG ": model %s: %d records, not %d\n", model_name[m], tr[m].n, tr[NONE].n);
      return 1;
    }
    for (i = 0; i < tr[m].n; ++i) {
      tr[m].dpdot[i] = tr[m].pdot[i] - tr[NONE].pdot[i];
      if (!isfinite(tr[m].dpdot[i])) {
        fprintf(stderr,
                PROG ": model %s: the roll acceleration's difference from the run "
                     "without apparent mass overflows\n",
                model_name[m]);
        return 1;
      }
    }
  }
  return 0;
}

/* The summary on standard output: the scenario, a line per model, the speed. */
static void summary(const options *o, const trace *tr, int lander, double asked, double simulated,
                    double elapsed)
{
  int m;
  printf("pfam-sim: parafoil_am %s, %g s simulated per model, RK4 step %g s\n", pfam_version(),
         o->duration, o->step);
  if (lander >= 0)
    printf("  the runs end at t = %g s, where the %s run reaches the ground, %g m below the "
           "release (--duration %g)\n",
           o->duration, model_label[lander], RELEASE_M, asked);
  printf("  canopy b = %g, c = %g, t = %g, R = %g, Theta = %g rad; payload %g kg\n", o->canopy.span,
         o->canopy.chord, o->canopy.thickness, o->canopy.arc_radius, o->canopy.arc_half_angle,
         o->payload_mass);
  printf("  brake %g at t = %g s%s\n\n", o->brake, o->brake_time,
         o->brake_time > o->duration ? " (after the end of the run)"
         : o->brake_time < 0.0 ? " (before the start: on from t = 0, where p' at step is taken)"
                               : "");
  printf("  %-24s %12s %12s %10s %10s %10s\n", "model", "p' at step", "peak |p'|", "peak |p|",
         "bank", "turn rate");
  printf("  %-24s %12s %12s %10s %10s %10s\n", "", "[deg/s^2]", "[deg/s^2]", "[deg/s]",
         "@end [deg]", "@end [d/s]");
  for (m = 0; m < NMODELS; ++m) {
    /* the response to the brake alone, from trim, to 6 digits as the CSV */
    double pk = tr[m].has_step ? fabs(tr[m].pdot_step) : 0.0, pp = 0.0;
    char p0[32] = "-";
    int i, last = tr[m].n - 1;
    if (tr[m].has_step)
      snprintf(p0, sizeof p0, "%.6g", tr[m].pdot_step);
    for (i = 0; i < tr[m].n; ++i)
      if (tr[m].t[i] >= o->brake_time) {
        pk = fmax(pk, fabs(tr[m].pdot[i]));
        pp = fmax(pp, fabs(tr[m].p[i]));
      }
    printf("  %-24s %12s %12.4g %10.4g %10.4g %10.4g\n", model_label[m], p0, pk, pp,
           tr[m].phi[last], tr[m].turn[last]);
  }
  if (elapsed > 0.0) { /* a clock too coarse for the run would print inf */
    const double speed = simulated / elapsed;
    if (speed >= 100.0)
      printf("\n  speed: %.0f", speed);
    else /* a short run: %.0f would say 0 */
      printf("\n  speed: %.3g", speed);
    printf(" simulated seconds per wall-clock second (%d models, %.3f s)\n", NMODELS, elapsed);
  }
}

/* The CSV and the SVG, both or neither. Returns 0 or the exit status 1. */
static int write_files(const options *o, trace *tr)
{
  plot pl;
  pfamp_output_file files[2];
  size_t nf = 0;
  make_plot(&pl, tr, o);
  if (o->csv[0] != '\0')
    files[nf++] = (pfamp_output_file){o->csv, put_csv, tr};
  if (o->svg[0] != '\0')
    files[nf++] = (pfamp_output_file){o->svg, put_svg, &pl};
  if (pfamp_output_files(PROG, files, nf) != 0)
    return 1;
  if (nf > 0) {
    pfamp_output_print_names("  wrote ", files, nf);
    printf("\n");
  }
  return 0;
}

int main(int argc, char **argv)
{
  options o;
  trace tr[NMODELS];
  double t0, asked, simulated, per;
  const char *err;
  pfam_diag d = {0};
  long steps, every;
  int rc, m, n_rec, lander;

  pfamp_output_init();
  memset(&o, 0, sizeof o);
  memset(tr, 0, sizeof tr); /* trace_free() is safe on every path */
  pfamp_cli_canopy_init(&o.cc);
  o.duration = 40.0;
  o.step = 0.005;
  o.brake = 0.5;
  o.brake_time = 15.0;
  o.density = 1.225;
  o.canopy_mass = 0.8;
  o.payload_mass = 8.0;
  o.csv = "pfam-sim.csv";
  o.svg = "pfam-sim.svg";
  if ((rc = parse_args(argc, argv, &o)) != 0)
    return rc;
  if ((rc = pfamp_cli_canopy_finish(PROG, &o.cc)) != 0)
    return rc;
  o.canopy = o.cc.c;
  asked = o.duration;
  if ((err = scenario_error(&o)) != NULL) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  if (pfam_canopy_check(&o.canopy, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);

  /* record at about 50 Hz; per is +inf for a subnormal step, and at most
   * steps records (<= 2e7 + 1, scenario_error) fit in an int */
  steps = step_count(&o);
  per = floor(0.02 / o.step + 0.5);
  every = per < 1.0 ? 1 : per >= (double)steps ? steps : (long)per;
  n_rec = (int)(steps / every) + 2;
  rc = 1;
  for (m = 0; m < NMODELS; ++m)
    if (trace_alloc(&tr[m], n_rec) != 0) {
      fprintf(stderr, PROG ": out of memory\n");
      goto out;
    }
  if (build_all(&o, &d) != 0)
    goto out;
  t0 = wall();
  if (run_all(&o, every, tr, &lander, &simulated, &d) != 0 || differences(tr) != 0)
    goto out;
  summary(&o, tr, lander, asked, simulated, wall() - t0);
  if (write_files(&o, tr) != 0)
    goto out;
  rc = pfamp_output_exit(PROG, 0);
out:
  for (m = 0; m < NMODELS; ++m)
    trace_free(&tr[m]);
  return rc;
}
