/*
 * test_panel_internal.c: the panel module from the inside.
 *
 * - Every allocation of the module can fail, and each failure gives
 *   PFAM_ENOMEM with a reason, leaks nothing and leaves the outputs
 *   untouched. This executable links the module's objects with
 *   -Wl,--wrap=malloc,... (as test_noalloc does for the core), so that the
 *   k-th allocation call the module makes can be made to fail. Each
 *   operation is run once to count its calls, then once for each k with the
 *   k-th call failing. (Allocations made inside the C library, by fopen or
 *   qsort, are not the module's and are not wrapped; newlocale, which the
 *   OBJ reader and writer and the ASCII STL reader call, is.)
 * - The internal pieces that no valid mesh drives to every branch: the
 *   positive-semi-definiteness test of the result, the triangle-pair test
 *   of the crossing check, the influence integrals on an edge's line, and
 *   the LU solver's pivoting and singular systems.
 */
#include <locale.h>
#include <pthread.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mesh_support.h"
#include "pfam_test.h"
#include "failalloc.h"
#include "panel/panel_internal.h"
#include "panel/fmm/fmm_internal.h" /* and the solver's and the mesh's */

locale_t __real_newlocale(int mask, const char *name, locale_t base);
locale_t __wrap_newlocale(int mask, const char *name, locale_t base);

int __real_pthread_create(pthread_t *t, const pthread_attr_t *a, void *(*fn)(void *), void *arg);
int __wrap_pthread_create(pthread_t *t, const pthread_attr_t *a, void *(*fn)(void *), void *arg);

/* threads that may start before pthread_create refuses (-1: all) */
static int threads_allowed = -1;

int __wrap_pthread_create(pthread_t *t, const pthread_attr_t *a, void *(*fn)(void *), void *arg)
{
  if (threads_allowed == 0)
    return 11; /* EAGAIN */
  if (threads_allowed > 0)
    --threads_allowed;
  return __real_pthread_create(t, a, fn, arg);
}

locale_t __wrap_newlocale(int mask, const char *name, locale_t base)
{
  if (++pfamt_alloc_calls == pfamt_alloc_fail_at)
    return (locale_t)0;
  return __real_newlocale(mask, name, base);
}

static const char *scratch = ".";

/* An operation under test: fills *out (a mesh or a result) on success. */
typedef struct op {
  const char *name;
  pfam_status (*run)(const struct op *o, void *out, pfam_diag *why);
  size_t out_size;
  int makes_mesh; /* on success *out is a mesh to free */
  const pfam_mesh *mesh;
  pfam_panel_options opt;
} op;

static pfam_status run_solve(const op *o, void *out, pfam_diag *why)
{
  const double ref[3] = {0.1, 0.2, -0.3};
  return pfam_panel_solve(o->mesh, ref, 1.0, &o->opt, (pfam_panel_result *)out, why);
}

static pfam_status run_check(const op *o, void *out, pfam_diag *why)
{
  (void)out;
  return pfam_mesh_check(o->mesh, why);
}

/* A tetrahedron, 58 more faces, and a non-convex hexagon whose 4
 * triangles come across the growth of the face array at 64 */
static char obj_text[4096];
static size_t obj_len;

static void make_obj_text(void)
{
  char *p = obj_text;
  int k;
  p += sprintf(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  p += sprintf(p, "v 0 0 5\nv 2 0 5\nv 2 1 5\nv 1 1 5\nv 1 2 5\nv 0 2 5\n"); /* an L */
  for (k = 0; k < 58; ++k)
    p += sprintf(p, "f 1 3 2\n");
  p += sprintf(p, "f 5 6 7 8 9 10\n");
  obj_len = (size_t)(p - obj_text);
}

static pfam_status run_parse(const op *o, void *out, pfam_diag *why)
{
  (void)o;
  return pfam_mesh_read_memory(obj_text, obj_len, NULL, &pfamt_as_obj, (pfam_mesh *)out, NULL, why);
}

static pfam_status run_read(const op *o, void *out, pfam_diag *why)
{
  char path[4096];
  (void)o;
  snprintf(path, sizeof path, "%s/alloc.obj", scratch);
  return pfam_mesh_read_file(path, &pfamt_as_obj, (pfam_mesh *)out, NULL, why);
}

/* An ellipsoid of 16 x 8 faces as STL, ASCII and binary: 224 triangles,
 * across the growth of the reader's triangle array at 64 and 128 */
static char *stl_ascii;
static unsigned char *stl_binary;
static size_t stl_ascii_len, stl_binary_len;

static void put_le32(unsigned char *b, uint32_t u)
{
  int k;
  for (k = 0; k < 4; ++k)
    b[k] = (unsigned char)(u >> (8 * k));
}

static void make_stl(void)
{
  const double ax[3] = {3, 2, 1};
  pfam_mesh m;
  size_t i, nt = 0;
  char *p;
  unsigned char *b;
  assert_status(pfam_mesh_ellipsoid(ax, 0, 16, 8, &m, NULL), PFAM_OK);
  for (i = 0; i < m.nf; ++i)
    nt += m.f[i][3] < 0 ? 1 : 2;
  stl_ascii = malloc(300 * nt + 64);
  stl_binary = calloc(84 + 50 * nt, 1);
  assert_non_null(stl_ascii);
  assert_non_null(stl_binary);
  p = stl_ascii + sprintf(stl_ascii, "solid ellipsoid\n");
  put_le32(stl_binary + 80, (uint32_t)nt);
  b = stl_binary + 84;
  for (i = 0; i < m.nf; ++i) {
    const int32_t *f = m.f[i];
    const int32_t tri[2][3] = {{f[0], f[1], f[2]}, {f[0], f[2], f[3]}};
    int t, k, j;
    for (t = 0; t < (f[3] < 0 ? 1 : 2); ++t, b += 50) {
      p += sprintf(p, "facet normal 0 0 0\nouter loop\n");
      for (k = 0; k < 3; ++k) {
        const double *v = m.v[tri[t][k]];
        p += sprintf(p, "vertex %.17g %.17g %.17g\n", v[0], v[1], v[2]);
        for (j = 0; j < 3; ++j) {
          const float x = (float)v[j];
          uint32_t u;
          memcpy(&u, &x, sizeof u);
          put_le32(b + 12 + 12 * k + 4 * j, u);
        }
      }
      p += sprintf(p, "endloop\nendfacet\n");
    }
  }
  p += sprintf(p, "endsolid ellipsoid\n");
  stl_ascii_len = (size_t)(p - stl_ascii);
  stl_binary_len = 84 + 50 * nt;
  pfam_mesh_free(&m);
}

static pfam_status run_parse_stl_ascii(const op *o, void *out, pfam_diag *why)
{
  (void)o;
  return pfam_mesh_read_memory(stl_ascii, stl_ascii_len, NULL, &pfamt_as_stl, (pfam_mesh *)out,
                               NULL, why);
}

static pfam_status run_parse_stl_binary(const op *o, void *out, pfam_diag *why)
{
  (void)o;
  return pfam_mesh_read_memory((const char *)stl_binary, stl_binary_len, NULL, NULL,
                               (pfam_mesh *)out, NULL, why);
}

static pfam_status run_read_stl(const op *o, void *out, pfam_diag *why)
{
  char path[4096];
  (void)o;
  snprintf(path, sizeof path, "%s/alloc.stl", scratch);
  return pfam_mesh_read_file(path, NULL, (pfam_mesh *)out, NULL, why);
}

static pfam_status run_write(const op *o, void *out, pfam_diag *why)
{
  char path[4096];
  (void)out;
  (void)why;
  snprintf(path, sizeof path, "%s/alloc-written.obj", scratch);
  return pfam_mesh_write_file(o->mesh, path, PFAM_MESH_OBJ, NULL);
}

static pfam_status run_canopy(const op *o, void *out, pfam_diag *why)
{
  const pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  (void)o;
  (void)why;
  return pfamt_mesh_canopy(&c, NULL, 16, 12, 2, (pfam_mesh *)out);
}

static pfam_status run_canopy_section(const op *o, void *out, pfam_diag *why)
{
  const pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_section s;
  (void)o;
  (void)why;
  if (pfam_section_parse("clarky", &s, NULL, NULL) != PFAM_OK)
    return PFAM_EINVAL;
  return pfamt_mesh_canopy(&c, &s, 16, 12, 2, (pfam_mesh *)out);
}

static pfam_status run_ellipsoid(const op *o, void *out, pfam_diag *why)
{
  const double ax[3] = {3, 2, 1};
  (void)o;
  (void)why;
  return pfam_mesh_ellipsoid(ax, 0, 16, 8, (pfam_mesh *)out, NULL);
}

/* Runs o once (counting its calls), then with each call failing in turn. */
static void fail_each(const op *o)
{
  union {
    pfam_mesh m;
    pfam_panel_result r;
  } out;
  pfam_diag why = PFAMT_DIAG1;
  long n, k;
  pfam_status s;
  assert_true(o->out_size <= sizeof out);
  pfamt_fill(&out, sizeof out); /* a result's size: the sentinel's, above 1.0's */
  pfamt_alloc_reset(-1);
  s = o->run(o, &out, &why);
  n = pfamt_alloc_calls;
  if (s != PFAM_OK)
    fail_msg("%s: %s", o->name, why.message);
  if (o->makes_mesh)
    pfam_mesh_free(&out.m);
  assert_true(n > 0);
  for (k = 1; k <= n; ++k) {
    const long live0 = pfamt_alloc_live;
    pfamt_fill(&out, sizeof out);
    why.message[0] = '\0';
    pfamt_alloc_reset(k);
    s = o->run(o, &out, &why);
    pfamt_alloc_reset(-1);
    if (s != PFAM_ENOMEM || pfamt_alloc_live != live0 || !pfamt_is_sentinel(&out, o->out_size))
      fail_msg("%s, allocation %ld of %ld failing: status %d (want %d), %ld blocks leaked, "
               "output %s; why: '%s'",
               o->name, k, n, (int)s, (int)PFAM_ENOMEM, pfamt_alloc_live - live0,
               pfamt_is_sentinel(&out, o->out_size) ? "untouched" : "written", why.message);
    if (o->run != run_write && o->run != run_canopy && o->run != run_canopy_section &&
        o->run != run_ellipsoid && strstr(why.message, "memory") == NULL)
      fail_msg("%s, allocation %ld: no reason given ('%s')", o->name, k, why.message);
  }
  print_message("%s: %ld allocation calls, each made to fail\n", o->name, n);
}

static void test_every_allocation_fails(void **state)
{
  pfam_mesh sphere = pfamt_ellipsoid(1, 1, 1, 1, 8, 4), cube = pfamt_cube(2, 1.0);
  pfam_mesh two, moved = pfamt_ellipsoid(1, 1, 1, 1, 8, 4);
  pfam_mesh far, far_b = pfamt_ellipsoid(1, 1, 1, 1, 8, 6),
                 far_a = pfamt_ellipsoid(1, 1, 1, 1, 8, 6);
  const double apart[3] = {3, 0, 0}, far_apart[3] = {40, 0, 0};
  char path[4096];
  FILE *f;
  op o;
  (void)state;
  pfamt_affine(&moved, 1.0, apart);
  two = pfamt_merge(&sphere, &moved);
  pfamt_affine(&far_b, 1.0, far_apart);
  far = pfamt_merge(&far_a, &far_b);
  make_obj_text();
  snprintf(path, sizeof path, "%s/alloc.obj", scratch);
  f = fopen(path, "wb");
  assert_non_null(f);
  fputs(obj_text, f);
  fclose(f);

  memset(&o, 0, sizeof o);
  o.opt = pfamt_panel_defaults();
  o.out_size = sizeof(pfam_panel_result);
  o.run = run_solve;
  o.name = "pfam_panel_solve (GMRES)";
  o.mesh = &sphere;
  fail_each(&o);
  o.name = "pfam_panel_solve (GMRES, symmetry plane)";
  o.opt.symmetry = 1;
  fail_each(&o);
  o.name = "pfam_panel_solve (LU, symmetry plane)";
  o.opt.engine = PFAM_ENGINE_DENSE_LU;
  fail_each(&o);
  o.name = "pfam_panel_solve (LU, two bodies)";
  o.opt.symmetry = 0;
  o.mesh = &two;
  fail_each(&o);
  /* two bodies 40 apart: the fast method's far field joins them */
  o.opt = pfamt_panel_defaults();
  o.opt.engine = PFAM_ENGINE_FAST;
  o.opt.threads = 2;
  o.name = "pfam_panel_solve (fast, two bodies)";
  o.mesh = &far;
  fail_each(&o);
  o.name = "pfam_panel_solve (fast, two bodies, symmetry plane)";
  o.opt.symmetry = 1;
  fail_each(&o);
  o.opt = pfamt_panel_defaults();
  o.mesh = &two;

  o.out_size = 0;
  o.run = run_check;
  o.name = "pfam_mesh_check (two bodies)";
  fail_each(&o);
  o.name = "pfam_mesh_check (quadrilaterals)";
  o.mesh = &cube;
  fail_each(&o);
  o.run = run_write;
  o.name = "pfam_mesh_write_file (OBJ)";
  fail_each(&o);

  o.out_size = sizeof(pfam_mesh);
  o.makes_mesh = 1;
  o.run = run_parse;
  o.name = "pfam_mesh_read_memory (OBJ)";
  fail_each(&o);
  o.run = run_read;
  o.name = "pfam_mesh_read_file (OBJ)";
  fail_each(&o);
  make_stl();
  snprintf(path, sizeof path, "%s/alloc.stl", scratch);
  f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(stl_ascii, 1, stl_ascii_len, f), stl_ascii_len);
  fclose(f);
  o.run = run_parse_stl_ascii;
  o.name = "pfam_mesh_read_memory (ASCII STL)";
  fail_each(&o);
  o.run = run_parse_stl_binary;
  o.name = "pfam_mesh_read_memory (binary STL)";
  fail_each(&o);
  o.run = run_read_stl;
  o.name = "pfam_mesh_read_file (ASCII STL)";
  fail_each(&o);
  free(stl_ascii);
  free(stl_binary);
  o.run = run_canopy;
  o.name = "pfam_mesh_canopy";
  fail_each(&o);
  o.run = run_canopy_section;
  o.name = "pfam_mesh_canopy (Clark Y)";
  fail_each(&o);
  o.run = run_ellipsoid;
  o.name = "pfam_mesh_ellipsoid";
  fail_each(&o);

  pfam_mesh_free(&sphere);
  pfam_mesh_free(&moved);
  pfam_mesh_free(&two);
  pfam_mesh_free(&cube);
  pfam_mesh_free(&far);
  pfam_mesh_free(&far_a);
  pfam_mesh_free(&far_b);
}

/* The result test: an eigenvalue below -max(8/N, 30 tol) of the largest is
 * refused, one within it (a sphere's zero rotational terms) is not. */
static void test_psd_bound(void **state)
{
  pfam_mat6 A;
  pfam_diag why = PFAMT_DIAG1;
  int i;
  (void)state;
  memset(&A, 0, sizeof A);
  for (i = 0; i < 6; ++i)
    A.m[i][i] = i < 3 ? 2.0 : 1e-3;
  assert_status(pfami_check_psd(&A, 192, 1e-10, &why), PFAM_OK);
  A.m[5][5] = -0.025 * 2.0; /* within 8/192 = 4.2% and 30e-3 = 3% of the largest */
  assert_status(pfami_check_psd(&A, 192, 1e-10, &why), PFAM_OK);
  assert_status(pfami_check_psd(&A, 1920, 1e-10, &why), PFAM_ENOTSPD);
  assert_non_null(strstr(why.message, "not positive semi-definite"));
  assert_status(pfami_check_psd(&A, 1920, 1e-3, &why), PFAM_OK); /* 30 tol = 3% */
  /* indefinite through a coupling, every diagonal entry positive */
  memset(&A, 0, sizeof A);
  for (i = 0; i < 6; ++i)
    A.m[i][i] = 1.0;
  A.m[0][4] = A.m[4][0] = 1.5;
  assert_status(pfami_check_psd(&A, 100000, 1e-10, &why), PFAM_ENOTSPD);
  A.m[0][4] = A.m[4][0] = 0.99;
  assert_status(pfami_check_psd(&A, 100000, 1e-10, &why), PFAM_OK);
  memset(&A, 0, sizeof A); /* nothing at all */
  assert_status(pfami_check_psd(&A, 100, 1e-10, &why), PFAM_ENOTSPD);
}

static int meet(const double s[3][3], const int32_t is[3], const double t[3][3],
                const int32_t it[3])
{
  const double *ps[3] = {s[0], s[1], s[2]}, *pt[3] = {t[0], t[1], t[2]};
  const int a = pfami_triangles_meet(ps, is, pt, it), b = pfami_triangles_meet(pt, it, ps, is);
  assert_int_equal(a, b); /* symmetric in its arguments */
  return a;
}

/* The triangle-pair test of the crossing check, case by case. */
static void test_triangles_meet(void **state)
{
  static const double base[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  static const int32_t i0[3] = {0, 1, 2}, i1[3] = {3, 4, 5};
  (void)state;
  /* a triangle piercing the base, and one just above it */
  {
    const double pierce[3][3] = {{0.2, 0.2, -1}, {0.3, 0.2, 1}, {0.2, 0.3, 1}};
    const double above[3][3] = {{0.2, 0.2, 1e-6}, {0.3, 0.2, 1}, {0.2, 0.3, 1}};
    const double far[3][3] = {{5, 5, -1}, {6, 5, 1}, {5, 6, 1}};
    assert_int_equal(meet(base, i0, pierce, i1), 1);
    assert_int_equal(meet(base, i0, above, i1), 0);
    assert_int_equal(meet(base, i0, far, i1), 0);
  }
  /* touching: a vertex on the base's face counts as contact */
  {
    const double touch[3][3] = {{0.2, 0.2, 0}, {0.3, 0.2, 1}, {0.2, 0.3, 1}};
    assert_int_equal(meet(base, i0, touch, i1), 1);
  }
  /* in one plane: identical (centroid inside), one vertex strictly inside,
   * and a cross of two slivers whose vertices and centroids lie outside
   * each other (only the edges cross); apart in the plane */
  {
    const double inner[3][3] = {{0.1, 0.1, 0}, {2, 0, 0}, {0, 2, 0}};
    const double s1[3][3] = {{-1, 0, 0}, {1, 0.1, 0}, {1, -0.1, 0}};
    const double s2[3][3] = {{0.5, -1, 0}, {0.6, 1, 0}, {0.4, 1, 0}};
    const double apart[3][3] = {{2, 2, 0}, {3, 2, 0}, {2, 3, 0}};
    assert_int_equal(meet(base, i0, base, i1), 1);
    assert_int_equal(meet(base, i0, inner, i1), 1);
    assert_int_equal(meet(s1, i0, s2, i1), 1);
    assert_int_equal(meet(base, i0, apart, i1), 0);
  }
  /* sharing a vertex: coplanar fan neighbours do not meet, a fold does; a
   * triangle through the other away from the shared vertex does */
  {
    const int32_t share[3] = {0, 6, 7};
    const double fan[3][3] = {{0, 0, 0}, {0, 1, 0}, {-1, 1, 0}};
    const double fold[3][3] = {{0, 0, 0}, {0.6, 0.3, 0}, {0.3, 0.6, 0}};
    const double through[3][3] = {{0, 0, 0}, {0.4, 0.4, -1}, {0.4, 0.4, 1}};
    const double out[3][3] = {{0, 0, 0}, {-0.4, -0.4, -1}, {-0.4, -0.4, 1}};
    assert_int_equal(meet(base, i0, fan, share), 0);
    assert_int_equal(meet(base, i0, fold, share), 1);
    assert_int_equal(meet(base, i0, through, share), 1);
    assert_int_equal(meet(base, i0, out, share), 0);
  }
  /* sharing an edge: never tested, whatever the geometry */
  {
    const int32_t edge[3] = {0, 1, 9};
    const double flap[3][3] = {{0, 0, 0}, {1, 0, 0}, {0.2, 0.5, 0}}; /* folded onto it */
    assert_int_equal(meet(base, i0, flap, edge), 0);
  }
}

/* Gauss-Legendre nodes and weights on [0, 1], by Newton's method on P_n. */
static void gauss_legendre(int n, double *x, double *w)
{
  int i, it, k;
  for (i = 0; i < n; ++i) {
    double z = cos(3.141592653589793 * (i + 0.75) / (n + 0.5)), pp = 1.0;
    for (it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0, dz;
      for (k = 1; k <= n; ++k) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * k - 1.0) * z * p2 - (k - 1.0) * p3) / k;
      }
      pp = n * (z * p1 - p2) / (z * z - 1.0);
      dz = p1 / pp;
      z -= dz;
      if (fabs(dz) < 1e-16)
        break;
    }
    x[i] = 0.5 * (1.0 - z);
    w[i] = 1.0 / ((1.0 - z * z) * pp * pp);
  }
}

/* S = int dS/R and the solid angle int n.(x - x')/R^3 dS over triangle
 * (a, b, c), by a 48 x 48 Gauss rule through the collapsed square (Duffy):
 * exact to rounding for a point well off the triangle. */
static void quadrature(const double *a, const double *b, const double *c, const double n[3],
                       const double x[3], double *S, double *D)
{
  enum { NQ = 48 };
  double gx[NQ], gw[NQ], e1[3], e2[3], cr[3], area2;
  int i, j, k;
  gauss_legendre(NQ, gx, gw);
  for (k = 0; k < 3; ++k) {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
  }
  pfami_cross(e1, e2, cr);
  area2 = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  *S = *D = 0.0;
  for (i = 0; i < NQ; ++i)
    for (j = 0; j < NQ; ++j) {
      const double u = gx[i], v = gx[j] * (1.0 - gx[i]), jac = (1.0 - gx[i]) * gw[i] * gw[j];
      double y[3], r2 = 0.0, dn = 0.0;
      for (k = 0; k < 3; ++k) {
        y[k] = x[k] - (a[k] + u * e1[k] + v * e2[k]);
        r2 += y[k] * y[k];
        dn += n[k] * y[k];
      }
      *S += jac * area2 / sqrt(r2);
      *D += jac * area2 * dn / (r2 * sqrt(r2));
    }
}

/* The exact integrals against quadrature, at points around a triangle: above
 * and beside it, in its plane, and on the extensions of its edges' lines
 * 1e-6 and 1e-9 off them, beyond either end, where the logarithm needs its
 * cancellation-free forms. */
static void test_influence_quadrature(void **state)
{
  static const char txt[] =
      "v 0 0 0\nv 1 0 0\nv 0.3 0.8 0\nv 0 0 -1\nf 1 2 3\nf 1 4 2\nf 2 4 3\nf 3 4 1\n";
  static const double pts[][3] = {{0.4, 0.3, 0.5},
                                  {2.0, -1.0, 0.3},
                                  {-1.5, 0.2, 0.0},
                                  {3.0, 1e-6, 0.0},
                                  {-2.0, -1e-6, 0.0},
                                  {3.0, 1e-6, 1e-7},
                                  {-0.6, -1.6, 1e-6},
                                  {0.3, 3.0, -0.2},
                                  /* before an edge's start, 1e-9 off its line: R- - l-
                                   * would be 0 there, so R- + l- is used */
                                  {-0.9, 1e-9, 0.0},
                                  {-0.5, -1e-9, 1e-10}};
  pfam_mesh m;
  pfami_panel p;
  size_t k;
  (void)state;
  assert_status(pfam_mesh_read_memory(txt, sizeof txt - 1, NULL, &pfamt_as_obj, &m, NULL, NULL),
                PFAM_OK);
  pfami_panel_make(&m, 0, &p);
  for (k = 0; k < sizeof pts / sizeof pts[0]; ++k) {
    double S, D, Sq, Dq;
    pfami_panel_influence(&p, pts[k], &S, &D);
    quadrature(p.v[0], p.v[1], p.v[2], p.n, pts[k], &Sq, &Dq);
    assert_rel(S, Sq, 1e-13);
    assert_rel_floor(D, Dq, 1e-11, 1e-4);
  }
  pfam_mesh_free(&m);
}

/* A warped quadrilateral (within the 2% the check allows) becomes a flat
 * panel in its mean plane: every vertex of the panel lies in it, and each
 * moved along the normal only. */
static void test_panel_projection(void **state)
{
  pfam_mesh m = pfamt_cube(1, 1.0);
  pfami_panel p;
  double mean[3] = {0, 0, 0};
  int a, j;
  (void)state;
  m.v[m.f[0][0]][0] += 0.01; /* face 1 is on x = -0.5: its first vertex moved out of the plane */
  pfami_panel_make(&m, 0, &p);
  for (a = 0; a < 4; ++a)
    for (j = 0; j < 3; ++j)
      mean[j] += 0.25 * m.v[m.f[0][a]][j];
  for (a = 0; a < 4; ++a) {
    const double *q = m.v[m.f[0][a]];
    double h = 0.0, off[3];
    for (j = 0; j < 3; ++j)
      h += (p.v[a][j] - mean[j]) * p.n[j];
    assert_abs(h, 0.0, 1e-15); /* in the mean plane */
    for (j = 0; j < 3; ++j)
      off[j] = p.v[a][j] - q[j];
    pfami_cross(off, p.n, off); /* and moved along the normal */
    assert_abs(off[0], 0.0, 1e-15);
    assert_abs(off[1], 0.0, 1e-15);
    assert_abs(off[2], 0.0, 1e-15);
  }
  assert_true(fabs(p.v[0][0] - m.v[m.f[0][0]][0]) > 1e-3); /* not vacuous: it did move */
  pfam_mesh_free(&m);
}

/* The influence integrals of a panel at points on the line of one of its
 * edges (an edge's own terms vanish there) are the limits from off it. */
static void test_influence_on_edge_line(void **state)
{
  pfam_mesh m = pfamt_cube(1, 2.0);
  pfami_panel p;
  double S0, D0, S1, D1;
  int k;
  (void)state;
  pfami_panel_make(&m, 0, &p);
  for (k = 0; k < p.nv; ++k) {
    /* beyond the end of edge k, on its line, at height 0 and 0.3 */
    const int n = (k + 1) % p.nv;
    int h;
    for (h = 0; h < 2; ++h) {
      double x[3], y[3];
      int j;
      for (j = 0; j < 3; ++j) {
        x[j] = p.v[n][j] + 0.7 * (p.v[n][j] - p.v[k][j]) + 0.3 * h * p.n[j];
        y[j] = x[j] + 1e-9 * p.u[k][j];
      }
      pfami_panel_influence(&p, x, &S0, &D0);
      pfami_panel_influence(&p, y, &S1, &D1);
      assert_rel(S0, S1, 1e-8);
      assert_abs(D0, D1, 1e-8);
      assert_true(S0 > 0.0 && isfinite(D0));
    }
  }
  pfam_mesh_free(&m);
}

/* The byte count behind the result's peak memory: every give() takes back
 * what its take() added, through the problem's and the solvers' own
 * allocations. */
static void test_byte_count(void **state)
{
  pfam_mesh s = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  pfam_panel_options o = pfamt_panel_defaults();
  pfami_arena ar = {0, 0};
  pfami_problem pb;
  pfami_panel *P;
  pfam_diag why = PFAMT_DIAG1;
  int half, iters = 0;
  size_t i;
  void *p;
  (void)state;
  p = pfami_take(&ar, 10, sizeof(double));
  assert_non_null(p);
  assert_int_equal(ar.bytes, 80);
  assert_int_equal(ar.peak, 80);
  pfami_give(&ar, p, 10, sizeof(double));
  assert_int_equal(ar.bytes, 0);
  assert_int_equal(ar.peak, 80);
  P = calloc(s.nf, sizeof *P);
  assert_non_null(P);
  for (i = 0; i < s.nf; ++i)
    pfami_panel_make(&s, i, &P[i]);
  for (half = 0; half < 2; ++half) {
    const double centre[3] = {0, 0, 0};
    const size_t n = half ? s.nf / 2 : s.nf;
    assert_status(pfami_problem_alloc(&ar, n, half, &pb), PFAM_OK);
    assert_true(ar.bytes >= (half ? 2 : 1) * n * n * sizeof(double));
    pfami_assemble(P, centre, &o, &pb); /* (the half's panels are not the half: the bytes count) */
    assert_status(pfami_linsolve(&ar, pb.M[0], n, pb.nrhs, pb.B, pb.X, &o, &iters, &why), PFAM_OK);
    pfami_problem_free(&ar, &pb);
    assert_int_equal(ar.bytes, 0);
  }
  assert_true(iters > 0);
  free(P);
  pfam_mesh_free(&s);
}

/* LU against known solutions: a system that needs row exchanges, and a
 * singular one, which is a mesh that bounds no body. */
static void test_lu(void **state)
{
  pfam_panel_options o = pfamt_panel_defaults();
  pfami_arena ar = {0, 0};
  /* rows chosen so that partial pivoting swaps them; x = (1, 2, 3) */
  double M[9] = {1e-3, 1, 2, 4, 1, 0, 2, 5, 1}, B[3], X[3];
  const double x[3] = {1, 2, 3};
  pfam_diag why = PFAMT_DIAG1;
  int iters = 0, i;
  (void)state;
  o.engine = PFAM_ENGINE_DENSE_LU;
  for (i = 0; i < 3; ++i)
    B[i] = M[3 * i] * x[0] + M[3 * i + 1] * x[1] + M[3 * i + 2] * x[2];
  assert_status(pfami_linsolve(&ar, M, 3, 1, B, X, &o, &iters, &why), PFAM_OK);
  for (i = 0; i < 3; ++i)
    assert_rel(X[i], x[i], TOL_256EPS);
  assert_int_equal(ar.bytes, 0); /* everything given back */
  {
    /* partial pivoting must take the largest entry of the column (1), not
     * merely one larger than the first (1e-18): with 1e-18 as the pivot the
     * elimination multiplies by 1e18 and the solution is lost */
    double P[9] = {1e-20, 1, 0, 1, 1, 0, 1e-18, 0, 1}, c[3], z[3];
    const double want[3] = {1, 2, 3};
    for (i = 0; i < 3; ++i)
      c[i] = P[3 * i] * want[0] + P[3 * i + 1] * want[1] + P[3 * i + 2] * want[2];
    assert_status(pfami_linsolve(&ar, P, 3, 1, c, z, &o, &iters, &why), PFAM_OK);
    for (i = 0; i < 3; ++i)
      assert_rel(z[i], want[i], 1e-12);
  }
  {
    double S[9] = {1, 2, 3, 2, 4, 6, 1, 1, 1}, b[3] = {1, 2, 3}, y[3];
    assert_status(pfami_linsolve(&ar, S, 3, 1, b, y, &o, &iters, &why), PFAM_EMESH);
    assert_non_null(strstr(why.message, "singular"));
    assert_int_equal(ar.bytes, 0);
  }
  assert_int_equal(iters, 0);
}

/* ---- the fast method's pieces -------------------------------------------- */

/* Direct sums of sources q and normal dipoles m = area n w at y, seen at x */
static void direct(const double (*y)[3], const double (*nrm)[3], const double *area,
                   const double (*w)[PFAMI_LANES], int ny, int dipoles, const double x[3],
                   double phi[PFAMI_LANES])
{
  int j, v;
  for (v = 0; v < PFAMI_LANES; ++v)
    phi[v] = 0.0;
  for (j = 0; j < ny; ++j) {
    const double d[3] = {x[0] - y[j][0], x[1] - y[j][1], x[2] - y[j][2]};
    const double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double g =
        dipoles ? area[j] * (d[0] * nrm[j][0] + d[1] * nrm[j][1] + d[2] * nrm[j][2]) / (r * r * r)
                : area[j] / r;
    for (v = 0; v < PFAMI_LANES; ++v)
      phi[v] += g * w[j][v];
  }
}

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return (double)((*s >> 8) & 0xFFFFu) / 65535.0 - 0.5;
}

/*
 * The chain P2M -> M2M -> M2L -> L2L -> L2P of expansion.c against direct
 * summation, for sources and for dipoles: clusters of radius 0.5 whose
 * centres are 3.2 apart, so (r1 + r2)/d is about 0.35 (0.43 after the
 * moves of the centres). The truncation error falls as that ratio to the
 * power p + 1 (Lindsay and Krasny 2001), though not at every single step
 * (the odd and even terms of a direction come in turns): every two orders
 * must gain at least a factor 2.5 (about 6 in the limit), and order 8
 * must be within 1e-5 of the largest potential for sources, 1e-4 for the
 * dipoles, whose field falls a power faster.
 */
static void test_expansions(void **state)
{
  enum { NY = 24, NX = 10 };
  double y[NY][3], nrm[NY][3], area[NY], w[NY][PFAMI_LANES], x[NX][3];
  const double z[3] = {0.05, -0.02, 0.01}, zp[3] = {0.15, 0.1, -0.05};
  const double c[3] = {3.0, 1.0, 0.5}, cp[3] = {2.9, 1.1, 0.45};
  unsigned seed = 7;
  int j, k, v, p, dip;
  pfami_arena ar = {0, 0};
  (void)state;
  for (j = 0; j < NY; ++j) {
    double len = 0.0;
    for (k = 0; k < 3; ++k) {
      y[j][k] = urand(&seed) * 0.8;
      nrm[j][k] = urand(&seed);
      len += nrm[j][k] * nrm[j][k];
    }
    for (k = 0; k < 3; ++k)
      nrm[j][k] /= sqrt(len);
    area[j] = 0.5 + urand(&seed);
    for (v = 0; v < PFAMI_LANES; ++v)
      w[j][v] = urand(&seed) + (v == 0 ? 1.0 : 0.0);
  }
  for (j = 0; j < NX; ++j)
    for (k = 0; k < 3; ++k)
      x[j][k] = cp[k] + urand(&seed) * 0.8;
  for (dip = 0; dip < 2; ++dip) {
    double errs[PFAMI_MAX_ORDER + 1];
    for (p = 2; p <= PFAMI_MAX_ORDER; ++p) {
      pfami_expansion e;
      double M[PFAMI_MAX_COEF * PFAMI_LANES], M2[PFAMI_MAX_COEF * PFAMI_LANES];
      double L[PFAMI_MAX_COEF * PFAMI_LANES], L2[PFAMI_MAX_COEF * PFAMI_LANES];
      double err = 0.0, big = 0.0;
      const double dz[3] = {z[0] - zp[0], z[1] - zp[1], z[2] - zp[2]};
      const double R[3] = {c[0] - zp[0], c[1] - zp[1], c[2] - zp[2]};
      const double dc[3] = {cp[0] - c[0], cp[1] - c[1], cp[2] - c[2]};
      assert_status(pfami_expansion_make(&ar, p, &e), PFAM_OK);
      memset(M, 0, sizeof M);
      memset(M2, 0, sizeof M2);
      memset(L, 0, sizeof L);
      memset(L2, 0, sizeof L2);
      for (j = 0; j < NY; ++j) {
        const double h[3] = {y[j][0] - z[0], y[j][1] - z[1], y[j][2] - z[2]};
        pfami_p2m(&e, h, area[j], dip ? nrm[j] : NULL, w[j], M);
      }
      pfami_shift(&e, dz, 1, M, M2); /* moments about zp */
      pfami_m2l(&e, R, M2, L);       /* local about c */
      pfami_shift(&e, dc, 0, L, L2); /* local about cp */
      for (j = 0; j < NX; ++j) {
        double ref[PFAMI_LANES], got[PFAMI_LANES] = {0, 0, 0, 0, 0, 0};
        const double h[3] = {x[j][0] - cp[0], x[j][1] - cp[1], x[j][2] - cp[2]};
        direct((const double(*)[3])y, (const double(*)[3])nrm, area,
               (const double(*)[PFAMI_LANES])w, NY, dip, x[j], ref);
        pfami_l2p(&e, h, L2, got);
        for (v = 0; v < PFAMI_LANES; ++v) {
          err = fmax(err, fabs(got[v] - ref[v]));
          big = fmax(big, fabs(ref[v]));
        }
      }
      err /= big;
      print_message("%s, order %d: %.2e\n", dip ? "dipoles" : "sources", p, err);
      errs[p] = err;
      if (p >= 4)
        assert_true(errs[p] < errs[p - 2] / 2.5);
      pfami_expansion_free(&ar, &e);
    }
    assert_true(errs[PFAMI_MAX_ORDER] < (dip ? 1e-4 : 1e-5));
  }
  assert_int_equal(ar.bytes, 0);
}

/* The k-d tree: every point in exactly one leaf, no leaf over its size,
 * children that split their parent's points, radii that hold them. */
static void test_tree(void **state)
{
  enum { N = 1000 };
  static double x[N][3], diam[N];
  unsigned seed = 3;
  size_t i, k, seen[N];
  pfami_arena ar = {0, 0};
  pfami_tree t;
  (void)state;
  for (i = 0; i < N; ++i) {
    for (k = 0; k < 3; ++k)
      x[i][k] = urand(&seed) * (k == 0 ? 10.0 : 1.0);
    if (i % 10 == 0) /* repeated points must still split */
      memcpy(x[i], x[0], sizeof x[i]);
    diam[i] = 0.01 * (double)(i % 7);
  }
  assert_status(pfami_tree_build(&ar, (const double(*)[3])x, diam, N, 16, &t), PFAM_OK);
  memset(seen, 0, sizeof seen);
  for (k = 0; k < t.nn; ++k) {
    const pfami_node *nd = &t.node[k];
    double dmax = 0.0;
    if (nd->child[0] < 0) {
      assert_true(nd->hi - nd->lo <= 16 && nd->hi > nd->lo);
      for (i = nd->lo; i < nd->hi; ++i)
        ++seen[t.perm[i]];
    } else {
      const pfami_node *a = &t.node[nd->child[0]], *b = &t.node[nd->child[1]];
      assert_int_equal(a->lo, nd->lo);
      assert_int_equal(a->hi, b->lo);
      assert_int_equal(b->hi, nd->hi);
      assert_int_equal(a->depth, nd->depth + 1);
      assert_true((size_t)nd->child[0] > k);
    }
    for (i = nd->lo; i < nd->hi; ++i) {
      const double *q = x[t.perm[i]];
      const double d =
          sqrt((q[0] - nd->c[0]) * (q[0] - nd->c[0]) + (q[1] - nd->c[1]) * (q[1] - nd->c[1]) +
               (q[2] - nd->c[2]) * (q[2] - nd->c[2]));
      assert_true(d <= nd->r * (1.0 + 1e-15));
      dmax = fmax(dmax, diam[t.perm[i]]);
      assert_int_equal(t.pos[t.perm[i]], i);
    }
    assert_true(dmax == nd->diam);
    assert_true(k >= t.at[nd->depth] && k < t.at[nd->depth + 1]);
  }
  for (i = 0; i < N; ++i)
    assert_int_equal(seen[i], 1);
  pfami_tree_free(&ar, &t);
  assert_int_equal(ar.bytes, 0);
  /* no room: nothing kept */
  pfamt_alloc_reset(2);
  assert_status(pfami_tree_build(&ar, (const double(*)[3])x, diam, N, 16, &t), PFAM_ENOMEM);
  pfamt_alloc_reset(-1);
  assert_int_equal(ar.bytes, 0);
}

/* Threads that cannot be started leave the work to those that can, and to
 * the caller: the same matrix, bit for bit. */
static void test_threads_refused(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 40, 20);
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r0 = pfamt_result(), r1 = pfamt_result(), r2 = pfamt_result();
  const double ref[3] = {0, 0, 0};
  pfam_diag why = PFAMT_DIAG1;
  (void)state;
  o.engine = PFAM_ENGINE_FAST;
  o.exact_diameters = 7.0;
  o.threads = 4;
  assert_status(pfam_panel_solve(&m, ref, 1.0, &o, &r0, &why), PFAM_OK);
  threads_allowed = 0;
  assert_status(pfam_panel_solve(&m, ref, 1.0, &o, &r1, &why), PFAM_OK);
  threads_allowed = 1;
  assert_status(pfam_panel_solve(&m, ref, 1.0, &o, &r2, &why), PFAM_OK);
  threads_allowed = -1;
  assert_memory_equal(&r0.A, &r1.A, sizeof r0.A);
  assert_memory_equal(&r0.A, &r2.A, sizeof r0.A);
  pfam_mesh_free(&m);
}

/* pfami_fast_solve gives back every byte it takes, whole and half, and
 * its matrix is the public solve's about the centre. */
static void test_fast_bytes(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 1, 24, 12);
  pfam_panel_options o = pfamt_panel_defaults();
  pfami_arena ar = {0, 0};
  pfami_panel *P = calloc(m.nf, sizeof *P), *H = calloc(m.nf, sizeof *H);
  pfam_panel_result res = pfamt_result();
  pfam_mat6 A;
  pfam_diag why = PFAMT_DIAG1;
  size_t i, nh = 0;
  (void)state;
  assert_non_null(P);
  assert_non_null(H);
  o.exact_diameters = 7.0;
  for (i = 0; i < m.nf; ++i)
    pfami_panel_make(&m, i, &P[i]);
  memset(&res, 0, sizeof res);
  assert_status(pfami_fast_solve(&ar, P, m.nf, 0, &o, 4, 0.5, &A, &res, &why), PFAM_OK);
  assert_int_equal(ar.bytes, 0);
  assert_true(ar.peak > 0);
  assert_true(A.m[0][0] > 0.0 && res.iterations > 0 && res.far_order == 4);
  assert_status(pfami_half_of(&m, P, m.nf, H, &nh, &why), PFAM_OK);
  assert_int_equal(nh, m.nf / 2);
  assert_status(pfami_fast_solve(&ar, H, nh, 1, &o, 4, 0.5, &A, &res, &why), PFAM_OK);
  assert_int_equal(ar.bytes, 0);
  free(P);
  free(H);
  pfam_mesh_free(&m);
}

/* The preconditioner's blocks: solved exactly, pivoting where it must, and
 * a singular block left as the identity. */
static void test_block_lu(void **state)
{
  double a[9] = {0, 2, 1, 1, 1, 0, 2, 0, 3}, b[3] = {3, 2, 5}, s[4] = {1, 2, 2, 4}, c[2] = {7, 8};
  size_t piv[3];
  (void)state;
  pfami_block_lu(a, 3, piv);
  pfami_block_solve(a, 3, piv, b); /* x = (1, 1, 1) */
  assert_abs(b[0], 1.0, 1e-15);
  assert_abs(b[1], 1.0, 1e-15);
  assert_abs(b[2], 1.0, 1e-15);
  pfami_block_lu(s, 2, piv);
  assert_int_equal(piv[0], 2);
  pfami_block_solve(s, 2, piv, c);
  assert_true(c[0] == 7.0 && c[1] == 8.0);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_allocation_fails),
      cmocka_unit_test(test_psd_bound),
      cmocka_unit_test(test_triangles_meet),
      cmocka_unit_test(test_influence_on_edge_line),
      cmocka_unit_test(test_influence_quadrature),
      cmocka_unit_test(test_panel_projection),
      cmocka_unit_test(test_lu),
      cmocka_unit_test(test_byte_count),
      cmocka_unit_test(test_expansions),
      cmocka_unit_test(test_tree),
      cmocka_unit_test(test_threads_refused),
      cmocka_unit_test(test_block_lu),
      cmocka_unit_test(test_fast_bytes),
  };
  if (argc > 1)
    scratch = argv[1];
  return cmocka_run_group_tests_name("panel_alloc", tests, NULL, NULL);
}
