/*
 * solve.c: pfam_panel_solve, the order of its steps, and the checks of its
 * inputs and of its result.
 *
 * The steps: check the arguments and the mesh; move the mesh to its own
 * centre and scale it by a power of two to unit size (so that every
 * geometric quantity, tolerance and intermediate value is the same wherever
 * the body lies and whatever its units, and the scaling itself is exact);
 * build the panels; assemble and solve (assembly.c, linsolve.c); check that
 * the matrix is positive semi-definite; scale it back.
 */
#include <stdlib.h>
#include <time.h>

#include "solver_internal.h"
#include "../fmm/fmm_internal.h" /* the fast engine */

/* The asymmetry beyond which a result is refused (see pfam_panel_solve). */
#define MAX_ASYMMETRY 0.1

pfam_status pfam_panel_options_init(pfam_panel_options *o, size_t size, pfam_diag *diag)
{
  const pfam_status s = pfami_versioned_init(o, size, sizeof *o, "o", diag);
  if (s != PFAM_OK)
    return s;
  o->engine = PFAM_ENGINE_AUTO;
  o->symmetry = 0;
  o->exact_diameters = 10.0;
  o->tolerance = 1e-10;
  o->max_iterations = 600;
  o->progress = NULL;
  o->progress_ctx = NULL;
  o->far_tolerance = 1e-5;
  o->threads = 0;
  return PFAM_OK;
}

pfam_status pfam_panel_result_init(pfam_panel_result *r, size_t size, pfam_diag *diag)
{
  return pfami_versioned_init(r, size, sizeof *r, "r", diag);
}

double pfami_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The arguments other than the mesh, in the order of status.h. */
static pfam_status check_args(const double ref[3], double rho, const pfam_panel_options *o,
                              pfam_diag *diag)
{
  if (o->engine != PFAM_ENGINE_AUTO && o->engine != PFAM_ENGINE_DENSE_GMRES &&
      o->engine != PFAM_ENGINE_DENSE_LU && o->engine != PFAM_ENGINE_FAST)
    return pfam_diag_fail(diag, PFAM_EINVAL, "options.engine", "unknown engine %d", (int)o->engine);
  if (!pfami_all_finite(ref, 3))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "ref", "the reference point is NaN or infinite");
  if (!isfinite(rho))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "rho", "the density is NaN or infinite");
  if (isnan(o->exact_diameters))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "options.exact_diameters",
                          "exact_diameters is NaN");
  if (!isfinite(o->tolerance))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "options.tolerance",
                          "the tolerance is NaN or infinite");
  if (!isfinite(o->far_tolerance))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "options.far_tolerance",
                          "the far-field tolerance is NaN or infinite");
  return PFAM_OK;
}

static pfam_status check_domain(double rho, const pfam_panel_options *o, pfam_diag *diag)
{
  if (!(rho > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "rho", "the density %.6g is not positive", rho);
  if (!(o->exact_diameters >= 7.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "options.exact_diameters",
                          "exact_diameters %.6g is below 7", o->exact_diameters);
  if (!(o->tolerance > 0.0 && o->tolerance <= 1e-3))
    return pfam_diag_fail(diag, PFAM_EDOM, "options.tolerance",
                          "the tolerance %.6g is not in (0, 1e-3]", o->tolerance);
  if (o->max_iterations < 1 || o->max_iterations > 1000000)
    return pfam_diag_fail(diag, PFAM_EDOM, "options.max_iterations",
                          "max_iterations %d is not in [1, 10^6]", o->max_iterations);
  if (!(o->far_tolerance >= 1e-7 && o->far_tolerance <= 1e-2))
    return pfam_diag_fail(diag, PFAM_EDOM, "options.far_tolerance",
                          "the far-field tolerance %.6g is not in [1e-7, 1e-2]", o->far_tolerance);
  if (o->threads < 0 || o->threads > 1024)
    return pfam_diag_fail(diag, PFAM_EDOM, "options.threads", "threads %d is not in [0, 1024]",
                          o->threads);
  if (o->engine == PFAM_ENGINE_FAST && isinf(o->exact_diameters))
    return pfam_diag_fail(diag, PFAM_EDOM, "options.exact_diameters",
                          "the fast method needs a finite exact_diameters: with exact integrals "
                          "everywhere there is no far field to be fast about");
  return PFAM_OK;
}

/* The eigenvalues of a symmetric 6x6 matrix by cyclic Jacobi rotations
 * (Golub and Van Loan, Matrix Computations, Alg. 8.5.3). */
static void eigenvalues6(const pfam_mat6 *A, double lam[6])
{
  double a[6][6];
  int sweep, p, q, k;
  memcpy(a, A->m, sizeof a);
  for (sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (p = 0; p < 6; ++p) {
      diag += a[p][p] * a[p][p];
      for (q = p + 1; q < 6; ++q)
        off += a[p][q] * a[p][q];
    }
    if (!(off > 1e-32 * diag))
      break;
    for (p = 0; p < 5; ++p)
      for (q = p + 1; q < 6; ++q) {
        double theta, t, c, s;
        if (a[p][q] == 0.0)
          continue;
        theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
        c = 1.0 / sqrt(t * t + 1.0);
        s = t * c;
        for (k = 0; k < 6; ++k) { /* columns p and q */
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (k = 0; k < 6; ++k) { /* rows p and q */
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  for (p = 0; p < 6; ++p)
    lam[p] = a[p][p];
}

/*
 * A generalized inertia is positive semi-definite. The discrete one may
 * carry an error of the order of the discretisation error, about 8/N
 * relative for N panels on a sphere (docs/validation.md), in either sign:
 * a sphere's rotational terms are exactly zero and come out as small
 * numbers of both signs; and GMRES stops at a relative residual tol. An
 * eigenvalue below -max(8/N, 30 tol) times the largest is more than the
 * method's error, and the result is refused.
 */
pfam_status pfami_check_psd(const pfam_mat6 *A, size_t panels, double tol, pfam_diag *diag)
{
  double lam[6], lmax = 0.0, lmin = HUGE_VAL, bound;
  int k;
  eigenvalues6(A, lam);
  for (k = 0; k < 6; ++k) {
    lmax = fmax(lmax, lam[k]);
    lmin = fmin(lmin, lam[k]);
  }
  bound = fmax(8.0 / (double)panels, 30.0 * tol);
  if (!(lmax > 0.0))
    return pfam_diag_fail(diag, PFAM_ENOTSPD, "",
                          "the computed matrix is zero: the panels enclose no fluid that moves "
                          "(faces that coincide?)");
  if (lmin < -bound * lmax)
    return pfam_diag_fail(diag, PFAM_ENOTSPD, "",
                          "the computed matrix is not positive semi-definite (eigenvalue %.3g "
                          "against a largest of %.3g): the mesh is not the surface of a body in "
                          "an unbounded fluid",
                          lmin, lmax);
  return PFAM_OK;
}

/* PFAM_EDOM for entry (i, j) of rho times the unit-size body's an times 2^p
 * beyond (over) or below the range of double: the density and the entry at
 * unit density are named apart, since their product may itself be 0 or
 * infinite ("0 times 2^6" says nothing), the power of two only where the
 * entry at unit density is out of range too (a body of side 1e-100). */
static pfam_status range_fail(pfam_diag *diag, int over, int i, int j, double rho, double an, int p)
{
  const double unit = ldexp(an, p);
  const char *what = over ? "overflows" : "underflows";
  const char *range =
      over ? "beyond double precision" : "below the normal range of double precision";
  if (isfinite(unit) && fabs(unit) >= DBL_MIN)
    return pfam_diag_fail(diag, PFAM_EDOM, "",
                          "the matrix %s: its entry (%d, %d) is the density %g times %.6g, %s",
                          what, i + 1, j + 1, rho, unit, range);
  return pfam_diag_fail(diag, PFAM_EDOM, "",
                        "the matrix %s: its entry (%d, %d) is the density %g times %.6g x 2^%d, %s",
                        what, i + 1, j + 1, rho, an, p, range);
}

/* A_ij of the unit-size body times rho L^(3 + [i >= 3] + [j >= 3]) with
 * L = 2^e: exact but for the one rounding of rho. Refused if an entry
 * overflows, or if a diagonal entry that matters (above 1e-6 of the largest
 * diagonal entry of its block) underflows out of the normal range. */
static pfam_status scale_back(const pfam_mat6 *An, double rho, int e, pfam_mat6 *A, pfam_diag *diag)
{
  double dmax[2] = {0.0, 0.0};
  int i, j;
  for (i = 0; i < 6; ++i)
    dmax[i / 3] = fmax(dmax[i / 3], An->m[i][i]);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      const int p = 3 + (i >= 3) + (j >= 3);
      const double v = rho * ldexp(An->m[i][j], p * e);
      if (!isfinite(v))
        return range_fail(diag, 1, i, j, rho, An->m[i][j], p * e);
      if (i == j && An->m[i][i] > 1e-6 * dmax[i / 3] && !(fabs(v) >= DBL_MIN))
        return range_fail(diag, 0, i, j, rho, An->m[i][j], p * e);
      A->m[i][j] = v;
    }
  return PFAM_OK;
}

static int cmp_double(const void *pa, const void *pb)
{
  const double a = *(const double *)pa, b = *(const double *)pb;
  return (a > b) - (a < b);
}

/* The largest panel diameter over the median one. */
static pfam_status size_ratio(pfami_arena *ar, const pfami_panel *P, size_t n, double *ratio,
                              pfam_diag *diag)
{
  double *d = pfami_take(ar, n, sizeof *d), big = 0.0;
  size_t i;
  if (d == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu panels", n);
  for (i = 0; i < n; ++i) {
    d[i] = P[i].diam;
    big = fmax(big, d[i]);
  }
  qsort(d, n, sizeof *d, cmp_double);
  *ratio = big / d[n / 2];
  pfami_give(ar, d, n, sizeof *d);
  return PFAM_OK;
}

/* The engine that runs for nu unknowns. */
static pfam_panel_engine pick(const pfam_panel_options *o, size_t nu)
{
  if (o->engine != PFAM_ENGINE_AUTO)
    return o->engine;
  return isfinite(o->exact_diameters) && nu >= PFAM_PANEL_FAST_FROM ? PFAM_ENGINE_FAST
                                                                    : PFAM_ENGINE_DENSE_GMRES;
}

/* The matrix of the unit-size body about its centre (the origin, which
 * lies in the plane y = 0 for the symmetry option): panels, one problem,
 * solved (the mesh as given, m, for the messages of the mirror check). */
static pfam_status solve_unit(pfami_arena *ar, const pfam_mesh *m, const pfam_mesh *mn,
                              const pfam_panel_options *o, pfam_panel_result *res, pfam_diag *diag)
{
  pfam_panel_options run = *o; /* with the engine picked */
  const double centre[3] = {0.0, 0.0, 0.0};
  const size_t n = mn->nf;
  pfami_panel *P = pfami_take(ar, n, sizeof *P), *H = NULL;
  const pfami_panel *use = P;
  pfami_problem pb;
  double t0;
  size_t i, nu = n;
  pfam_status st = PFAM_OK;
  int s;

  memset(&pb, 0, sizeof pb);
  if (P == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu panels", n);
  for (i = 0; i < n; ++i)
    pfami_panel_make(mn, i, &P[i]);
  if ((st = size_ratio(ar, P, n, &res->size_ratio, diag)) != PFAM_OK)
    goto out;
  if (o->symmetry) {
    H = pfami_take(ar, n, sizeof *H);
    if (H == NULL) {
      st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu panels", n);
      goto out;
    }
    /* the mirror check on the mesh as given, so that its messages are in
     * the user's coordinates */
    if ((st = pfami_half_of(m, P, n, H, &nu, diag)) != PFAM_OK)
      goto out;
    use = H;
  }
  res->engine = run.engine = pick(o, nu);
  o = &run;
  if (res->engine == PFAM_ENGINE_FAST) {
    int p;
    double theta;
    pfami_fast_params(o->far_tolerance, &p, &theta);
    st = pfami_fast_solve(ar, use, nu, o->symmetry, o, p, theta, &res->A, res, diag);
    goto out;
  }
  if ((st = pfami_problem_alloc(ar, nu, o->symmetry, &pb)) != PFAM_OK) {
    st =
        pfam_diag_fail(diag, st, "", "out of memory for the panel system of %zu unknowns (%.3g GB)",
                       nu, 8e-9 * (double)nu * (double)nu * (o->symmetry ? 2.0 : 1.0));
    goto out;
  }
  t0 = pfami_now();
  pfami_assemble(use, centre, o, &pb);
  res->seconds_assembly = pfami_now() - t0;
  t0 = pfami_now();
  for (s = 0; s < pb.nsys && st == PFAM_OK; ++s)
    st = pfami_linsolve(ar, pb.M[s], nu, pb.nrhs, pb.B + (size_t)(s * pb.nrhs) * nu,
                        pb.X + (size_t)(s * pb.nrhs) * nu, o, &res->iterations, diag);
  res->seconds_solve = pfami_now() - t0;
  if (st == PFAM_OK) {
    pfami_added_mass(&pb, use, 1.0, &res->A);
    res->unknowns = nu;
  }
out:
  pfami_problem_free(ar, &pb);
  pfami_give(ar, H, n, sizeof *H);
  pfami_give(ar, P, n, sizeof *P);
  return st;
}

pfam_status pfam_panel_solve(const pfam_mesh *m, const double ref[3], double rho,
                             const pfam_panel_options *opt, pfam_panel_result *out, pfam_diag *diag)
{
  pfam_panel_options o;
  pfam_panel_result res;
  pfami_arena ar = {0, 0};
  pfam_mesh mn;
  pfam_mat6 An;
  pfam_status st;
  double t0 = pfami_now(), amax = 0.0, asym = 0.0, c[3], s, refn[3];
  size_t i;
  int k, l, e, j;

  if (m == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "m", "no mesh");
  if (ref == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "ref", "no reference point");
  if (out == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "out", "no result");
  if (m->v == NULL || m->f == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "mesh", "the mesh has no %s array",
                          m->v == NULL ? "vertex" : "face");
  if (opt != NULL &&
      (st = pfami_check_size(opt, opt->size, sizeof *opt, "options.size", diag)) != PFAM_OK)
    return st;
  if (out->size < sizeof *out) /* an output: the bytes beyond are the caller's */
    return pfam_diag_fail(diag, PFAM_EINVAL, "out.size",
                          "%zu bytes is smaller than this version's struct (%zu): prepare it "
                          "with pfam_panel_result_init",
                          out->size, sizeof *out);
  if (opt != NULL)
    o = *opt;
  else if ((st = pfam_panel_options_init(&o, sizeof o, diag)) != PFAM_OK)
    return st;
  if ((st = check_args(ref, rho, &o, diag)) != PFAM_OK)
    return st;
  /* the mesh's own NaN check comes before the domain of the other inputs */
  for (i = 0; i < m->nv; ++i)
    if (!pfami_all_finite(m->v[i], 3))
      return pfam_diag_fail(diag, PFAM_ENONFINITE, "mesh",
                            "vertex %zu has a NaN or infinite coordinate",
                            i + (size_t)pfami_base(diag));
  if ((st = check_domain(rho, &o, diag)) != PFAM_OK)
    return st;
  if ((st = pfam_mesh_check(m, diag)) != PFAM_OK)
    return st;

  /* the unit-size copy */
  pfami_unit_frame(m, o.symmetry, c, &e);
  mn.nv = m->nv;
  mn.nf = m->nf;
  mn.f = m->f;
  mn.v = pfami_take(&ar, m->nv, sizeof *mn.v);
  if (mn.v == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu vertices", m->nv);
  pfami_unit_copy(m, c, e, mn.v);
  s = ldexp(1.0, -e);
  for (j = 0; j < 3; ++j)
    refn[j] = (ref[j] - c[j]) * s;

  memset(&res, 0, sizeof res);
  res.size = out->size;
  res.panels = m->nf;
  st = solve_unit(&ar, m, &mn, &o, &res, diag);
  pfami_give(&ar, mn.v, m->nv, sizeof *mn.v);
  if (st != PFAM_OK)
    return st;

  for (k = 0; k < 6; ++k)
    for (l = 0; l < 6; ++l) {
      amax = fmax(amax, fabs(res.A.m[k][l]));
      asym = fmax(asym, fabs(res.A.m[k][l] - res.A.m[l][k]));
    }
  res.asymmetry = amax > 0.0 ? asym / amax : 0.0;
  An = res.A;
  for (k = 0; k < 6; ++k)
    for (l = 0; l < k; ++l)
      An.m[k][l] = An.m[l][k] = 0.5 * (An.m[k][l] + An.m[l][k]);
  if (!pfami_mat6_finite(&An))
    return pfam_diag_fail(diag, PFAM_EMESH, "mesh", "the panel system gave a non-finite matrix");
  /* The exact matrix is symmetric, and a discretization that resolves the
   * body comes within 1e-3 of it (3e-5 for the canopy at 480 panels, 0 for a
   * regular tetrahedron); far from it, as for a sliver of a few panels, the
   * numbers mean nothing, however the check below's tolerance for coarse
   * meshes would take them. A body's translational masses are positive. */
  if (res.asymmetry > MAX_ASYMMETRY)
    return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                          "the panels do not resolve the body: the computed matrix is %.3g "
                          "asymmetric (a resolved one is within %.6g); use more, or better-shaped, "
                          "panels",
                          res.asymmetry, 1e-3);
  for (k = 0; k < 3; ++k)
    if (!(An.m[k][k] > 0.0))
      return pfam_diag_fail(diag, PFAM_ENOTSPD, "",
                            "the computed translational mass m%d%d = %.6g is not positive: the "
                            "panels do not resolve the body",
                            k + 1, k + 1, An.m[k][k]);
  if ((st = pfami_check_psd(&An, res.panels, o.tolerance, diag)) != PFAM_OK)
    return st;
  /* to the reference point: the discrete problem moves exactly with it */
  if (refn[0] != 0.0 || refn[1] != 0.0 || refn[2] != 0.0) {
    if (pfam_translate(&An, refn, &An, NULL) != PFAM_OK)
      return pfam_diag_fail(diag, PFAM_EDOM, "",
                            "the matrix overflows at the reference point, %.6g mesh sizes from the "
                            "body's centre",
                            fmax(fabs(refn[0]), fmax(fabs(refn[1]), fabs(refn[2]))));
    for (k = 0; k < 6; ++k) /* the move rounds each half of the matrix on its own */
      for (l = 0; l < k; ++l)
        An.m[k][l] = An.m[l][k] = 0.5 * (An.m[k][l] + An.m[l][k]);
  }
  if ((st = scale_back(&An, rho, e, &res.A, diag)) != PFAM_OK)
    return st;
  res.bytes = ar.peak;
  res.seconds = pfami_now() - t0;
  pfami_progress(&o, "done", 1.0);
  *out = res; /* the 1.0 struct: a later version's members beyond are not ours */
  return PFAM_OK;
}
