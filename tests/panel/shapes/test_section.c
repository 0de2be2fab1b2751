/*
 * test_section.c: the canopy's sections (pfam_section_*) and the mesher that
 * takes them (pfam_mesh_canopy_section).
 *
 * References, each with its tolerance where it is used:
 * - the NACA 0012's ordinates, Abbott and von Doenhoff, "Theory of Wing
 *   Sections" (1959), Appendix I, to 0.001% of the chord;
 * - the NACA mean line's maximum m at p (its Eq. 6.4, exactly);
 * - the Clark Y's published ordinates (the table in src/panel/shapes/section.c);
 * - the volume of the mesh (pfam_mesh_air_matrix) against the integral of
 *   the section's thickness: Pappus's theorem for the arc, Cavalieri's for
 *   the caps;
 * - mirror symmetry: an up-down symmetric section has no u-w and u-q
 *   couplings about its chord plane, a cambered one has.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <parafoil_am/panel.h>

#include "mesh_support.h"
#include "pfam_test.h"

static pfam_section parse(const char *spec, double *tr)
{
  pfam_section s;
  assert_status(pfam_section_parse(spec, &s, tr, NULL), PFAM_OK);
  return s;
}

static void eval(const pfam_section *s, double tr, double x, double *m, double *h)
{
  assert_status(pfam_section_eval(s, tr, x, m, h, NULL), PFAM_OK);
}

/* the maximum of f over [0, 1] by a scan and golden-section refinement:
 * to 1e-15 of x for the smooth maxima here */
typedef double (*curve)(const pfam_section *s, double tr, double x);

static double thickness_at(const pfam_section *s, double tr, double x)
{
  double m, h;
  eval(s, tr, x, &m, &h);
  return 2.0 * h;
}

static double mean_at(const pfam_section *s, double tr, double x)
{
  double m, h;
  eval(s, tr, x, &m, &h);
  return m;
}

static double maximum(curve f, const pfam_section *s, double tr, double *where)
{
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double a, b, best = -1.0, x1, x2, f1, f2;
  int k, kb = 0;
  for (k = 0; k <= 1000; ++k) {
    const double v = f(s, tr, k / 1000.0);
    if (v > best) {
      best = v;
      kb = k;
    }
  }
  a = (kb > 0 ? kb - 1 : 0) / 1000.0;
  b = (kb < 1000 ? kb + 1 : 1000) / 1000.0;
  x1 = b - g * (b - a);
  x2 = a + g * (b - a);
  f1 = f(s, tr, x1);
  f2 = f(s, tr, x2);
  for (k = 0; k < 80; ++k) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(s, tr, x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(s, tr, x1);
    }
  }
  *where = 0.5 * (a + b);
  return fmax(f1, f2);
}

/* ---- the names ---------------------------------------------------------- */

static void test_parse(void **state)
{
  pfam_section s;
  double tr;
  (void)state;
  s = parse("ellipse", &tr);
  assert_int_equal(s.kind, PFAM_SECTION_ELLIPSE);
  assert_true(s.camber == 0.0 && s.camber_position == 0.5 && tr == 0.0);
  s = pfam_section_ellipse();
  assert_true(s.kind == PFAM_SECTION_ELLIPSE && s.camber == 0.0 && s.camber_position == 0.5);
  s = parse("naca4:2412", &tr);
  assert_int_equal(s.kind, PFAM_SECTION_NACA4);
  assert_true(s.camber == 0.02 && s.camber_position == 0.4 && tr == 0.12);
  s = parse("naca4:0012", &tr);
  assert_true(s.kind == PFAM_SECTION_NACA4 && s.camber == 0.0 && s.camber_position == 0.5);
  assert_true(tr == 0.12);
  s = parse("naca4:9999", &tr);
  assert_true(s.camber == 0.09 && s.camber_position == 0.9 && tr == 0.99);
  s = parse("naca4:0001", NULL); /* no thickness ratio wanted */
  assert_int_equal(s.kind, PFAM_SECTION_NACA4);
  /* the Clark Y's own mean line: its maximum and where (the spline through
   * the published stations, src/panel/shapes/section.c), and its 11.7% */
  s = parse("clarky", &tr);
  assert_int_equal(s.kind, PFAM_SECTION_CLARKY);
  assert_abs(s.camber, 0.03603, 5e-6);
  assert_abs(s.camber_position, 0.4165, 5e-5);
  assert_true(tr == PFAM_SECTION_CLARKY_THICKNESS && tr == 0.117);
  {
    double where;
    const double top = maximum(mean_at, &s, 0.117, &where);
    assert_rel(top, s.camber, 1e-13); /* the published mean line, unscaled */
    assert_abs(where, s.camber_position, 1e-6);
  }

  /* refused, outputs untouched */
  {
    static const char *const einval[] = {
        "",           "Ellipse",    "ellipse ",    "naca",    "naca4:", "naca4:241",  "naca4:24120",
        "naca4:24a2", "naca4:-412", "naca5:23012", "clark-y", "clarkY", "naca4: 2412"};
    static const char *const edom[] = {"naca4:2012", "naca4:0412", "naca4:2400", "naca4:0000"};
    size_t i;
    pfamt_fill(&s, sizeof s);
    pfamt_fill(&tr, sizeof tr);
    for (i = 0; i < sizeof einval / sizeof einval[0]; ++i) {
      if (pfam_section_parse(einval[i], &s, &tr, NULL) != PFAM_EINVAL)
        fail_msg("'%s' was not refused as PFAM_EINVAL", einval[i]);
      assert_untouched(&s);
      assert_untouched(&tr);
    }
    for (i = 0; i < sizeof edom / sizeof edom[0]; ++i) {
      if (pfam_section_parse(edom[i], &s, &tr, NULL) != PFAM_EDOM)
        fail_msg("'%s' was not refused as PFAM_EDOM", edom[i]);
      assert_untouched(&s);
      assert_untouched(&tr);
    }
    assert_status(pfam_section_parse(NULL, &s, &tr, NULL), PFAM_EINVAL);
    assert_status(pfam_section_parse("clarky", NULL, &tr, NULL), PFAM_EINVAL);
    assert_untouched(&s);
    assert_untouched(&tr);
  }
}

/* ---- the shapes ---------------------------------------------------------- */

/* The NACA 0012 against Abbott and von Doenhoff's table (Appendix I, in per
 * cent of the chord, printed to 0.001). This thickness form closes the
 * trailing edge (-0.1036 for -0.1015 in Eq. 6.2), which takes 5 (0.12)
 * 0.0021 x^4 = 0.00126 x^4 off the published half-thickness (0.126% at the
 * trailing edge, 0.008% at mid-chord), and is normalised to 6% exactly (the
 * published form's maximum is 6.0017%, 1.2e-5 of 6% off the closed one's);
 * with that taken off the table it agrees within 1e-5 of the chord (the
 * printed half-unit, 5e-6, plus the normalisation). */
static void test_naca0012_ordinates(void **state)
{
  static const double x[18] = {0,  1.25, 2.5, 5,  7.5, 10, 15, 20, 25,
                               30, 40,   50,  60, 70,  80, 90, 95, 100};
  static const double y[18] = {0,     1.894, 2.615, 3.555, 4.200, 4.683, 5.345, 5.737, 5.941,
                               6.002, 5.803, 5.294, 4.563, 3.664, 2.623, 1.448, 0.807, 0.126};
  double tr, m, h, where;
  const pfam_section s = parse("naca4:0012", &tr);
  int i;
  (void)state;
  for (i = 0; i < 18; ++i) {
    const double xc = x[i] / 100.0, x4 = xc * xc * xc * xc;
    eval(&s, tr, xc, &m, &h);
    assert_true(m == 0.0);
    assert_abs(h, y[i] / 100.0 - 0.00126 * x4, 1e-5);
  }
  eval(&s, tr, 1.0, &m, &h);
  assert_true(h == 0.0); /* closed, at one point */
  eval(&s, tr, 0.0, &m, &h);
  assert_true(h == 0.0 && m == 0.0);
  /* the maximum is t exactly, at x = 0.2995 (0.2998 for the open form) */
  assert_rel(maximum(thickness_at, &s, tr, &where), 0.12, 1e-12);
  assert_abs(where, 0.29953, 5e-5);
}

/* The NACA mean line of Eq. 6.4: 0 at both edges, its maximum m at p, the
 * two parabolas; the thickness laid off normal to the chord about it. */
static void test_naca_mean_line(void **state)
{
  double tr, m, h, m0, h0, where;
  const pfam_section s = parse("naca4:2412", &tr);
  const pfam_section s0 = parse("naca4:0012", NULL);
  int k;
  (void)state;
  assert_rel(maximum(mean_at, &s, tr, &where), 0.02, 1e-13);
  assert_abs(where, 0.4, 1e-7);
  eval(&s, tr, 0.4, &m, &h);
  assert_rel(m, 0.02, TOL_16EPS);
  for (k = 0; k <= 20; ++k) {
    const double x = k / 20.0;
    const double want =
        x <= 0.4 ? 0.02 / 0.16 * (0.8 * x - x * x) : 0.02 / 0.36 * (0.2 + 0.8 * x - x * x);
    eval(&s, tr, x, &m, &h);
    eval(&s0, tr, x, &m0, &h0);
    assert_abs(m, want, TOL_16EPS * 0.02);
    assert_true(h == h0); /* the same thickness form, whatever the camber */
  }
  /* the paper's ellipse with camber: its thickness (t/2) 2 sqrt(x (1 - x)),
   * the NACA mean line */
  {
    pfam_section e = pfam_section_ellipse();
    e.camber = 0.05;
    e.camber_position = 0.3;
    eval(&e, 0.15, 0.3, &m, &h);
    assert_rel(m, 0.05, TOL_16EPS);
    assert_rel(h, 0.075 * 2.0 * sqrt(0.21), TOL_16EPS);
    assert_rel(maximum(thickness_at, &e, 0.15, &where), 0.15, 1e-12);
    assert_abs(where, 0.5, 1e-7);
  }
}

/* The Clark Y against its published ordinates (src/panel/shapes/section.c): at the
 * 17 stations the section's thickness is the table's (with the trailing
 * edge closed by 0.12 x^4 per cent off the upper surface) times one factor,
 * t over the splines' maximum (11.7012% at x = 0.290, between the stations
 * 20 and 40: above the printed 11.70 by the spline's 0.001%); with t/c that
 * maximum the ordinates are the table's (to 1e-12 of the chord), the lower
 * surface flat from 30% aft (within 1e-5 of the chord between the
 * stations: 9.4e-6 at x = 0.336, where the splines of the thickness and the
 * mean line part; the table's last digit is 1e-4). */
static void test_clarky_ordinates(void **state)
{
  static const double x[17] = {0,  1.25, 2.5, 5,  7.5, 10, 15, 20, 30,
                               40, 50,   60,  70, 80,  90, 95, 100};
  static const double up[17] = {3.50,  5.45,  6.50, 7.90, 8.85, 9.60, 10.69, 11.36, 11.70,
                                11.40, 10.52, 9.15, 7.35, 5.22, 2.80, 1.49,  0.12};
  static const double lo[17] = {3.50, 1.93, 1.47, 0.93, 0.63, 0.42, 0.15, 0.03, 0,
                                0,    0,    0,    0,    0,    0,    0,    0};
  double tr, m, h, dmax = 0.0, where;
  const pfam_section s = parse("clarky", &tr);
  int i, k;
  (void)state;
  /* the thickness form over the table's thickness: one factor */
  for (i = 1; i < 16; ++i) {
    const double xc = x[i] / 100.0, d = (up[i] - lo[i] - 0.12 * pow(xc, 4.0)) / 100.0;
    eval(&s, 1.0, xc, &m, &h);
    if (i == 1)
      dmax = d / (2.0 * h);
    assert_rel(d / (2.0 * h), dmax, 1e-12);
  }
  assert_abs(dmax, 0.1170123, 1e-7);
  {
    pfam_section c0 = s;
    c0.camber = 0.0;
    assert_rel(maximum(thickness_at, &c0, dmax, &where), dmax, 1e-12);
    assert_abs(where, 0.2904, 1e-4);
  }
  /* with t/c = dmax, the published ordinates, heights from the chord line
   * from the leading edge (3.50) to the closed trailing edge (0) */
  for (i = 0; i < 17; ++i) {
    const double xc = x[i] / 100.0, chord = 0.035 * (1.0 - xc);
    eval(&s, dmax, xc, &m, &h);
    assert_abs(m + h + chord, (up[i] - 0.12 * pow(xc, 4.0)) / 100.0, 1e-12);
    assert_abs(m - h + chord, lo[i] / 100.0, 1e-12);
  }
  /* and at its own 11.7%, within the factor's 1e-4 */
  for (i = 0; i < 17; ++i) {
    const double xc = x[i] / 100.0, chord = 0.035 * (1.0 - xc);
    eval(&s, tr, xc, &m, &h);
    assert_abs(m + h + chord, (up[i] - 0.12 * pow(xc, 4.0)) / 100.0, 2e-5);
    assert_abs(m - h + chord, lo[i] / 100.0, 2e-5);
  }
  for (k = 0; k <= 7000; ++k) {
    const double xc = 0.3 + 0.0001 * k;
    eval(&s, dmax, xc, &m, &h);
    assert_abs(m - h + 0.035 * (1.0 - xc), 0.0, 1e-5); /* 9.4e-6 at 0.336 */
  }
  /* camber 0: the symmetric Clark Y thickness form; camber scales the
   * published mean line */
  {
    pfam_section c0 = s, c2 = s;
    double m2, h2;
    c0.camber = 0.0;
    c2.camber = 2.0 * s.camber;
    for (k = 0; k <= 10; ++k) {
      eval(&s, tr, k / 10.0, &m, &h);
      eval(&c0, tr, k / 10.0, &m2, &h2);
      assert_true(m2 == 0.0 && h2 == h);
      eval(&c2, tr, k / 10.0, &m2, &h2);
      assert_rel_floor(m2, 2.0 * m, 1e-15, 1e-300);
    }
  }
}

/* The maximum thickness of every section is t (the continuous curves, to
 * 1e-12), at t/c from 0.05 to 0.5 */
static void test_max_thickness(void **state)
{
  static const char *const specs[] = {"ellipse", "naca4:0012", "naca4:6309", "clarky"};
  static const double tr[] = {0.05, 0.08, 0.15, 0.25, 0.5};
  size_t i, j;
  double where;
  (void)state;
  for (i = 0; i < sizeof specs / sizeof specs[0]; ++i)
    for (j = 0; j < sizeof tr / sizeof tr[0]; ++j) {
      const pfam_section s = parse(specs[i], NULL);
      assert_rel(maximum(thickness_at, &s, tr[j], &where), tr[j], 1e-12);
    }
}

static void test_eval_refusals(void **state)
{
  pfam_section s = pfam_section_ellipse(), bad;
  double m, h;
  (void)state;
  pfamt_fill(&m, sizeof m);
  pfamt_fill(&h, sizeof h);
  assert_status(pfam_section_eval(NULL, 0.1, 0.5, &m, &h, NULL), PFAM_EINVAL);
  assert_status(pfam_section_eval(&s, 0.1, 0.5, NULL, &h, NULL), PFAM_EINVAL);
  assert_status(pfam_section_eval(&s, 0.1, 0.5, &m, NULL, NULL), PFAM_EINVAL);
  bad = s;
  bad.kind = (pfam_section_kind)3;
  assert_status(pfam_section_eval(&bad, PFAMT_NAN, 0.5, &m, &h, NULL), PFAM_EINVAL);
  bad.kind = (pfam_section_kind)-1;
  assert_status(pfam_section_eval(&bad, 0.1, 0.5, &m, &h, NULL), PFAM_EINVAL);
  assert_status(pfam_section_eval(&s, PFAMT_NAN, 0.5, &m, &h, NULL), PFAM_ENONFINITE);
  assert_status(pfam_section_eval(&s, 0.1, PFAMT_INF, &m, &h, NULL), PFAM_ENONFINITE);
  assert_status(pfam_section_eval(&s, 0.0, 0.5, &m, &h, NULL), PFAM_EDOM);
  assert_status(pfam_section_eval(&s, 1.01, 0.5, &m, &h, NULL), PFAM_EDOM);
  assert_status(pfam_section_eval(&s, 0.1, -1e-17, &m, &h, NULL), PFAM_EDOM);
  assert_status(pfam_section_eval(&s, 0.1, 1.0 + 1e-15, &m, &h, NULL), PFAM_EDOM);
  bad = s;
  bad.camber = PFAMT_NAN;
  assert_status(pfam_section_eval(&bad, 0.0, 0.5, &m, &h, NULL), PFAM_ENONFINITE);
  bad.camber = 0.02;
  bad.camber_position = PFAMT_INF;
  assert_status(pfam_section_eval(&bad, 0.0, 0.5, &m, &h, NULL), PFAM_ENONFINITE);
  bad.camber_position = 0.05;
  assert_status(pfam_section_eval(&bad, 0.1, 0.5, &m, &h, NULL), PFAM_EDOM);
  bad.camber_position = 0.95;
  assert_status(pfam_section_eval(&bad, 0.1, 0.5, &m, &h, NULL), PFAM_EDOM);
  bad.camber_position = 0.4;
  bad.camber = 0.2000001;
  assert_status(pfam_section_eval(&bad, 0.1, 0.5, &m, &h, NULL), PFAM_EDOM);
  bad.camber = -1e-300;
  assert_status(pfam_section_eval(&bad, 0.1, 0.5, &m, &h, NULL), PFAM_EDOM);
  assert_untouched(&m);
  assert_untouched(&h);
  /* what is not read may be anything: the position without camber, or of
   * the Clark Y; the limits themselves are in */
  bad.camber = 0.0;
  bad.camber_position = PFAMT_NAN;
  assert_status(pfam_section_eval(&bad, 0.1, 0.5, &m, &h, NULL), PFAM_OK);
  bad = parse("clarky", NULL);
  bad.camber = 0.2;
  bad.camber_position = PFAMT_NAN;
  assert_status(pfam_section_eval(&bad, 1.0, 1.0, &m, &h, NULL), PFAM_OK);
  bad = parse("naca4:0012", NULL);
  bad.camber = 0.2;
  bad.camber_position = 0.0500001;
  assert_status(pfam_section_eval(&bad, 1.0, 0.0, &m, &h, NULL), PFAM_OK);
}

/* ---- the mesh ------------------------------------------------------------ */

/* The ellipse is pfam_mesh_canopy's mesh, bit for bit, on flat and arched
 * canopies. */
static void test_ellipse_is_the_paper_mesh(void **state)
{
  pfam_canopy cs[3];
  const pfam_section e = pfam_section_ellipse();
  int i;
  (void)state;
  cs[0] = pfamt_paper_arched();
  cs[1] = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  assert_status(pfam_canopy_from_span_angle(2.0, 0.7, 0.2, 1.0, &cs[2], NULL), PFAM_OK);
  for (i = 0; i < 3; ++i) {
    pfam_mesh a, b;
    assert_status(pfamt_mesh_canopy(&cs[i], NULL, 24, 16, 3, &a), PFAM_OK);
    assert_status(pfamt_mesh_canopy(&cs[i], &e, 24, 16, 3, &b), PFAM_OK);
    assert_int_equal(a.nv, b.nv);
    assert_int_equal(a.nf, b.nf);
    assert_memory_equal(a.v, b.v, a.nv * sizeof a.v[0]);
    assert_memory_equal(a.f, b.f, a.nf * sizeof a.f[0]);
    pfam_mesh_free(&a);
    pfam_mesh_free(&b);
  }
}

/* Every section on flat and arched canopies, thin and thick, Theta up to 60
 * degrees: a mesh pfam_mesh_check() accepts (closed, outward, not crossing
 * itself), whose vertices lie on the section's curves (pfam_section_eval,
 * to rounding) and whose meshed thickness is at most t and, at 40 around,
 * within 1% of it (the cosine stations miss the maximum by at most that). */
static void test_meshes_accepted(void **state)
{
  static const char *const specs[] = {"ellipse", "naca4:0012", "naca4:2412", "naca4:6309",
                                      "clarky"};
  static const double theta[] = {0.0, 0.611, 1.0472};
  static const double tr[] = {0.08, 0.15, 0.25};
  size_t i, j, k;
  (void)state;
  for (i = 0; i < sizeof specs / sizeof specs[0]; ++i)
    for (j = 0; j < sizeof theta / sizeof theta[0]; ++j)
      for (k = 0; k < sizeof tr / sizeof tr[0]; ++k) {
        pfam_section s = parse(specs[i], NULL);
        pfam_canopy c;
        pfam_mesh m;
        pfam_diag why = PFAMT_DIAG1;
        const int na = 40, ns = 16, mid = ns / 2;
        double tmax = 0.0;
        int jv;
        if (i == 0)
          s.camber = k == 2 ? 0.2 : 0.0; /* the ellipse at the largest camber too */
        if (theta[j] == 0.0)
          c = pfamt_canopy(3.0, 1.0, tr[k], 0.0, 0.0);
        else
          assert_status(pfam_canopy_from_span_angle(3.0, 1.0, tr[k], theta[j], &c, NULL), PFAM_OK);
        assert_status(pfamt_mesh_canopy(&c, &s, na, ns, 4, &m), PFAM_OK);
        if (pfam_mesh_check(&m, &why) != PFAM_OK)
          fail_msg("%s, Theta %g, t/c %g: %s", specs[i], theta[j], tr[k], why.message);
        /* the centre station (k = ns/2) lies in y = 0, up is -z; the chord
         * line is at z = -rad (arched) or -R (flat, R = 0 here) */
        for (jv = 0; jv < na; ++jv) {
          const double *p = m.v[(size_t)(mid * na + jv)];
          const double ph = 2.0 * 3.14159265358979323846 * jv / na, sh = sin(0.5 * ph);
          const double z0 = theta[j] > 0.0
                                ? -(0.5 * c.span - 0.5 * c.thickness) / sin(c.arc_half_angle)
                                : -c.arc_radius;
          double ym, yh;
          eval(&s, tr[k], sh * sh, &ym, &yh);
          assert_abs(p[0], 0.5 * cos(ph), 1e-15);
          assert_abs(z0 - p[2], ym + (sin(ph) < 0.0 ? -yh : yh), 1e-14);
          if (jv > 0 && jv < na / 2)
            tmax = fmax(tmax, m.v[(size_t)(mid * na + na - jv)][2] - p[2]);
        }
        assert_true(tmax <= tr[k] * (1.0 + 1e-14));
        assert_true(tmax >= tr[k] * 0.99);
        pfam_mesh_free(&m);
      }
}

/* The enclosed volume against the section's area: for a flat wing the
 * constant part is A (b - t) and each cap A t/3 (its rings, of area A
 * cos^2(psi), at (t/2) sin(psi): Cavalieri), so V = A (b - t/3), A = c t
 * times the thickness form's integral; arched, the constant part is A
 * (rad + h) 2 Theta, h the height of the section's centroid over its chord
 * (Pappus). The inscribed mesh is low by O(h^2): 4x less at twice the
 * resolution, within 0.3% at 64 around. */
static double integral(const pfam_section *s, double tr, int moment)
{
  /* Simpson's rule in u = sqrt(x), where the thickness is smooth: dx = 2u du */
  const int n = 2000;
  double sum = 0.0;
  int k;
  for (k = 0; k <= n; ++k) {
    const double u = (double)k / n, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    double m, h;
    eval(s, tr, u * u, &m, &h);
    sum += w * 2.0 * h * (moment ? m : 1.0) * 2.0 * u;
  }
  return sum / (3.0 * n);
}

static double mesh_volume(const pfam_canopy *c, const pfam_section *s, int na, int ns, int nt)
{
  pfam_mesh m;
  pfam_mat6 A;
  const double o[3] = {0, 0, 0};
  assert_status(pfamt_mesh_canopy(c, s, na, ns, nt, &m), PFAM_OK);
  assert_status(pfam_mesh_air_matrix(&m, 1.0, o, &A, NULL), PFAM_OK);
  pfam_mesh_free(&m);
  return A.m[0][0];
}

static void test_volume(void **state)
{
  static const char *const specs[] = {"naca4:0015", "naca4:4415", "clarky"};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof specs / sizeof specs[0]; ++i) {
    const pfam_section s = parse(specs[i], NULL);
    const pfam_canopy flat = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
    pfam_canopy arched;
    const double area = integral(&s, 0.15, 0), centroid = integral(&s, 0.15, 1) / area;
    double want, v1, v2, rad;
    want = area * (3.0 - 0.05);
    v1 = mesh_volume(&flat, &s, 32, 32, 6);
    v2 = mesh_volume(&flat, &s, 64, 64, 12);
    assert_true(v1 < v2 && v2 < want);
    assert_true((want - v1) / (want - v2) > 3.0 && (want - v1) / (want - v2) < 5.0);
    assert_rel(v2, want, 3e-3);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &arched, NULL), PFAM_OK);
    rad = (1.5 - 0.075) / sin(0.611);
    want = area * ((rad + centroid) * 2.0 * 0.611 + 0.1);
    v1 = mesh_volume(&arched, &s, 32, 32, 6);
    v2 = mesh_volume(&arched, &s, 64, 64, 12);
    assert_true(v1 < v2 && v2 < want);
    assert_true((want - v1) / (want - v2) > 3.0 && (want - v1) / (want - v2) < 5.0);
    assert_rel(v2, want, 3e-3);
  }
}

/* The flat wing about the centre of its chord plane (R = 0), 480 panels:
 * the ellipse is symmetric fore and aft and up and down, so that the u-w,
 * u-q and w-q couplings vanish; the NACA 0012 only up and down, so that the
 * u-w and u-q ones do (to rounding) but not w-q (its thickness is forward);
 * a cambered section has all three. */
static void test_couplings(void **state)
{
  static const char *const specs[] = {"ellipse", "naca4:0012", "naca4:4412", "clarky"};
  const pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults();
  size_t i;
  (void)state;
  o.tolerance = 1e-12;
  for (i = 0; i < sizeof specs / sizeof specs[0]; ++i) {
    const pfam_section s = parse(specs[i], NULL);
    pfam_mesh m;
    pfam_panel_result r = pfamt_result();
    pfam_diag why = PFAMT_DIAG1;
    double c13, c15, c35;
    assert_status(pfamt_mesh_canopy(&c, &s, 20, 20, 2, &m), PFAM_OK);
    assert_int_equal(m.nf, 480);
    if (pfam_panel_solve(&m, zero, 1.0, &o, &r, &why) != PFAM_OK)
      fail_msg("%s: %s", specs[i], why.message);
    /* each coupling over the geometric mean of its two diagonal terms */
    c13 = fabs(r.A.m[0][2]) / sqrt(r.A.m[0][0] * r.A.m[2][2]);
    c15 = fabs(r.A.m[0][4]) / sqrt(r.A.m[0][0] * r.A.m[4][4]);
    c35 = fabs(r.A.m[2][4]) / sqrt(r.A.m[2][2] * r.A.m[4][4]);
    if (i == 0) {
      assert_true(c13 < 1e-12 && c15 < 1e-12 && c35 < 1e-12);
    } else if (i == 1) {
      assert_true(c13 < 1e-12 && c15 < 1e-12);
      assert_true(c35 > 5e-3); /* 0.019 */
    } else {
      assert_true(c13 > 1e-2 && c15 > 1e-2 && c35 > 5e-3); /* 0.04 to 0.1, 0.018 */
    }
    pfam_mesh_free(&m);
  }
}

/* Bad arguments: the first of EINVAL, ENONFINITE, EDOM decides across the
 * canopy and the section; the mesh is untouched. */
static void test_mesh_refusals(void **state)
{
  const pfam_canopy ok = pfamt_paper_arched();
  pfam_canopy nan_c = ok, dom_c = ok;
  pfam_section e = pfam_section_ellipse(), bad_kind = e, nan_s = e, dom_s = e;
  pfam_mesh m;
  (void)state;
  nan_c.chord = PFAMT_NAN;
  dom_c.chord = -1.0;
  bad_kind.kind = (pfam_section_kind)9;
  nan_s.camber = PFAMT_NAN;
  dom_s.camber = 0.3;
  pfamt_fill(&m, sizeof m);
  { /* the section's place: options whose size is not a struct's */
    pfam_canopy_mesh_options bad;
    assert_status(pfam_canopy_mesh_options_init(&bad, sizeof bad, NULL), PFAM_OK);
    bad.size = sizeof bad - 1;
    assert_status(pfam_mesh_canopy(&ok, &bad, &m, NULL), PFAM_EINVAL);
  }
  assert_status(pfamt_mesh_canopy(NULL, &e, 16, 12, 2, &m), PFAM_EINVAL);
  assert_status(pfamt_mesh_canopy(&ok, &e, 16, 12, 2, NULL), PFAM_EINVAL);
  assert_status(pfamt_mesh_canopy(&dom_c, &bad_kind, 16, 12, 2, &m), PFAM_EINVAL);
  assert_status(pfamt_mesh_canopy(&nan_c, &dom_s, 16, 12, 2, &m), PFAM_ENONFINITE);
  assert_status(pfamt_mesh_canopy(&dom_c, &nan_s, 16, 12, 2, &m), PFAM_ENONFINITE);
  assert_status(pfamt_mesh_canopy(&ok, &nan_s, 16, 12, 2, &m), PFAM_ENONFINITE);
  assert_status(pfamt_mesh_canopy(&dom_c, &e, 16, 12, 2, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(&ok, &dom_s, 16, 12, 2, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(&ok, &e, 15, 12, 2, &m), PFAM_EDOM);
  dom_s.camber = 0.02;
  dom_s.camber_position = 0.99;
  assert_status(pfamt_mesh_canopy(&ok, &dom_s, 16, 12, 2, &m), PFAM_EDOM);
  assert_untouched(&m);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_parse),
      cmocka_unit_test(test_naca0012_ordinates),
      cmocka_unit_test(test_naca_mean_line),
      cmocka_unit_test(test_clarky_ordinates),
      cmocka_unit_test(test_max_thickness),
      cmocka_unit_test(test_eval_refusals),
      cmocka_unit_test(test_ellipse_is_the_paper_mesh),
      cmocka_unit_test(test_meshes_accepted),
      cmocka_unit_test(test_volume),
      cmocka_unit_test(test_couplings),
      cmocka_unit_test(test_mesh_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
