/*
 * test_stl.c: the STL reader and pfam_mesh_read's choice of format, against
 * what CAD programs write: binary files (with and without "solid" at the
 * head), ASCII files in any case and spacing, several solids, triangles in
 * any order, vertices repeated and slightly apart, files that are cut
 * short, hold NaN or are not closed, pipes and FIFOs, and a host program's
 * comma-decimal locale.
 *
 * The reference body is the unit cube [0, 1]^3 as 12 outward triangles,
 * written here by hand: 8 vertices, 12 faces and volume 1 exactly (every
 * coordinate is 0 or 1, exact in float32 and in decimal). Its added mass
 * is not known in closed form; the reference is the panel solve of the
 * same triangles read from OBJ, which the STL mesh must give to rounding.
 *
 * argv[1]: a scratch directory.
 */
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mesh_support.h"
#include "pfam_test.h"

static const char *scratch = ".";

/* ---- meshes and files made here ------------------------------------------ */

/* the unit cube's corners, i = 4x + 2y + z, and its 12 outward triangles */
static const double cube_v[8][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1},
                                    {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}};
static const int cube_f[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                                  {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};

/* Triangles as 9 coordinates each: the corners, in order. */
typedef struct tris {
  size_t n;
  double (*t)[9];
} tris;

static tris tris_alloc(size_t n)
{
  tris r;
  r.n = n;
  r.t = calloc(n, sizeof *r.t);
  assert_non_null(r.t);
  return r;
}

static tris cube_tris(void)
{
  tris r = tris_alloc(12);
  size_t i;
  int k;
  for (i = 0; i < 12; ++i)
    for (k = 0; k < 3; ++k)
      memcpy(&r.t[i][3 * k], cube_v[cube_f[i][k]], sizeof cube_v[0]);
  return r;
}

/* The triangles of a mesh: each quadrilateral split along its shorter
 * diagonal, wound as it is. */
static tris mesh_tris(const pfam_mesh *m)
{
  size_t i, n = 0;
  tris r;
  for (i = 0; i < m->nf; ++i)
    n += m->f[i][3] < 0 ? 1 : 2;
  r = tris_alloc(n);
  n = 0;
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    int32_t t[2][3];
    int nt = 1, a, k;
    if (f[3] < 0) {
      memcpy(t[0], f, sizeof t[0]);
    } else {
      double d02 = 0.0, d13 = 0.0;
      for (k = 0; k < 3; ++k) {
        d02 += (m->v[f[2]][k] - m->v[f[0]][k]) * (m->v[f[2]][k] - m->v[f[0]][k]);
        d13 += (m->v[f[3]][k] - m->v[f[1]][k]) * (m->v[f[3]][k] - m->v[f[1]][k]);
      }
      nt = 2;
      if (d02 <= d13) {
        const int32_t a0[3] = {f[0], f[1], f[2]}, a1[3] = {f[0], f[2], f[3]};
        memcpy(t[0], a0, sizeof a0);
        memcpy(t[1], a1, sizeof a1);
      } else {
        const int32_t a0[3] = {f[0], f[1], f[3]}, a1[3] = {f[1], f[2], f[3]};
        memcpy(t[0], a0, sizeof a0);
        memcpy(t[1], a1, sizeof a1);
      }
    }
    for (a = 0; a < nt; ++a, ++n)
      for (k = 0; k < 3; ++k)
        memcpy(&r.t[n][3 * k], m->v[t[a][k]], sizeof m->v[0]);
  }
  return r;
}

/* The mesh of triangles with every corner its own vertex, welded by exact
 * equality here (a quadratic search: small meshes only). */
static pfam_mesh tris_mesh(const tris *t)
{
  pfam_mesh m;
  size_t i, nv = 0;
  int k;
  assert_status(pfam_mesh_alloc(3 * t->n, t->n, &m, NULL), PFAM_OK);
  for (i = 0; i < t->n; ++i) {
    for (k = 0; k < 3; ++k) {
      const double *p = &t->t[i][3 * k];
      size_t j;
      for (j = 0; j < nv && memcmp(m.v[j], p, sizeof m.v[0]) != 0; ++j)
        ;
      if (j == nv)
        memcpy(m.v[nv++], p, sizeof m.v[0]);
      m.f[i][k] = (int32_t)j;
    }
    m.f[i][3] = -1;
  }
  m.nv = nv;
  return m;
}

static void put_le32(unsigned char *b, uint32_t u)
{
  int k;
  for (k = 0; k < 4; ++k)
    b[k] = (unsigned char)(u >> (8 * k));
}

static void put_float(unsigned char *b, double x)
{
  const float f = (float)x;
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  put_le32(b, u);
}

/* the right-hand normal of a triangle, unit length, times sign */
static void normal_of(const double *t, double sign, double n[3])
{
  const double a[3] = {t[3] - t[0], t[4] - t[1], t[5] - t[2]};
  const double b[3] = {t[6] - t[0], t[7] - t[1], t[8] - t[2]};
  double len;
  int k;
  n[0] = a[1] * b[2] - a[2] * b[1];
  n[1] = a[2] * b[0] - a[0] * b[2];
  n[2] = a[0] * b[1] - a[1] * b[0];
  len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (k = 0; k < 3; ++k)
    n[k] = len > 0.0 ? sign * n[k] / len : 0.0;
}

/* A binary STL of the triangles (float32), its 80-byte header from
 * `header` (padded with spaces), its normals those of the winding times
 * normal_sign; *len is set. */
static unsigned char *binary_stl(const tris *t, const char *header, double normal_sign, size_t *len)
{
  const size_t n = 84 + 50 * t->n;
  unsigned char *b = malloc(n);
  size_t i;
  int k;
  assert_non_null(b);
  memset(b, ' ', 80);
  memcpy(b, header, strlen(header) < 80 ? strlen(header) : 80);
  put_le32(b + 80, (uint32_t)t->n);
  for (i = 0; i < t->n; ++i) {
    unsigned char *p = b + 84 + 50 * i;
    double nn[3];
    normal_of(t->t[i], normal_sign, nn);
    for (k = 0; k < 3; ++k)
      put_float(p + 4 * k, nn[k]);
    for (k = 0; k < 9; ++k)
      put_float(p + 12 + 4 * k, t->t[i][k]);
    p[48] = p[49] = 0;
  }
  *len = n;
  return b;
}

/* An ASCII STL of the triangles, 17 significant digits, normals as above. */
static char *ascii_stl(const tris *t, double normal_sign, size_t *len)
{
  char *s = malloc(400 * t->n + 64), *p;
  size_t i;
  assert_non_null(s);
  p = s + sprintf(s, "solid test\n");
  for (i = 0; i < t->n; ++i) {
    const double *x = t->t[i];
    double nn[3];
    normal_of(x, normal_sign, nn);
    p += sprintf(p,
                 "  facet normal %.17g %.17g %.17g\n    outer loop\n"
                 "      vertex %.17g %.17g %.17g\n      vertex %.17g %.17g %.17g\n"
                 "      vertex %.17g %.17g %.17g\n    endloop\n  endfacet\n",
                 nn[0], nn[1], nn[2], x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]);
  }
  p += sprintf(p, "endsolid test\n");
  *len = (size_t)(p - s);
  return s;
}

static char *cube_obj(size_t *len)
{
  char *s = malloc(1024), *p = s;
  int i;
  assert_non_null(s);
  for (i = 0; i < 8; ++i)
    p += sprintf(p, "v %g %g %g\n", cube_v[i][0], cube_v[i][1], cube_v[i][2]);
  for (i = 0; i < 12; ++i)
    p += sprintf(p, "f %d %d %d\n", cube_f[i][0] + 1, cube_f[i][1] + 1, cube_f[i][2] + 1);
  *len = (size_t)(p - s);
  return s;
}

/* a small deterministic generator (xorshift64) for shuffles and jitter */
static uint64_t rng = 88172645463325252ULL;
static uint64_t next_random(void)
{
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return rng;
}
/* uniform in [-1, 1] */
static double random_unit(void)
{
  return (double)(next_random() >> 11) * 0x1p-52 - 1.0;
}

/* ---- what a mesh gives ---------------------------------------------------- */

static pfam_mat6 solve_lu(const pfam_mesh *m)
{
  const double ref[3] = {0.5, 0.5, 0.5};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  o.engine = PFAM_ENGINE_DENSE_LU; /* rounding only, no iteration tolerance */
  if (pfam_panel_solve(m, ref, 1.0, &o, &r, &why) != PFAM_OK)
    fail_msg("solve: %s", why.message);
  return r.A;
}

static double volume(const pfam_mesh *m)
{
  const double o[3] = {0, 0, 0};
  pfam_mat6 A;
  pfam_diag why = PFAMT_DIAG1;
  if (pfam_mesh_air_matrix(m, 1.0, o, &A, &why) != PFAM_OK)
    fail_msg("air: %s", why.message);
  return A.m[0][0];
}

static int point_cmp(const void *pa, const void *pb)
{
  const double *a = (const double *)pa, *b = (const double *)pb;
  int j;
  for (j = 0; j < 3; ++j)
    if (a[j] != b[j])
      return a[j] < b[j] ? -1 : 1;
  return 0;
}

/* the vertices of a and b are the same points, in any order, bit for bit */
static void assert_same_points(const pfam_mesh *a, const pfam_mesh *b)
{
  double(*pa)[3] = malloc(a->nv * sizeof *pa), (*pb)[3] = malloc(b->nv * sizeof *pb);
  assert_int_equal(a->nv, b->nv);
  assert_non_null(pa);
  assert_non_null(pb);
  memcpy(pa, a->v, a->nv * sizeof *pa);
  memcpy(pb, b->v, b->nv * sizeof *pb);
  qsort(pa, a->nv, sizeof *pa, point_cmp);
  qsort(pb, b->nv, sizeof *pb, point_cmp);
  assert_memory_equal(pa, pb, a->nv * sizeof *pa);
  free(pa);
  free(pb);
}

/* read as the options say: a format forced, or NULL (told by content) */
static pfam_mesh parse_ok(const pfam_mesh_read_options *parse, const void *data, size_t len)
{
  pfam_mesh m;
  pfam_diag why = PFAMT_DIAG1;
  if (pfam_mesh_read_memory(data, len, NULL, parse, &m, NULL, &why) != PFAM_OK)
    fail_msg("parse: %s", why.message);
  return m;
}

/* parse fails with status s, why holding needle, the output untouched */
static void parse_fails(const pfam_mesh_read_options *parse, const void *data, size_t len,
                        pfam_status s, const char *needle)
{
  pfam_mesh m;
  pfam_diag why = PFAMT_DIAG1;
  pfam_status got;
  pfamt_fill(&m, sizeof m);
  got = pfam_mesh_read_memory(data, len, NULL, parse, &m, NULL, &why);
  if (got != s || why.status != s || strstr(why.message, needle) == NULL)
    fail_msg("want %d '%s', got %d '%s'", (int)s, needle, (int)got, why.message);
  assert_untouched(&m);
}

/* ---- the tests ------------------------------------------------------------ */

/* The cube by hand, as ASCII, as binary, as binary with a "solid" header,
 * with its normals reversed (they are not used), and through
 * (const pfam_mesh_read_options *)NULL: 8 vertices, 12 faces, volume 1 (exact coordinates: to
 * rounding), the OBJ cube's added mass to rounding (LU, same faces in the
 * same order: 16 eps of the largest entry). */
static void test_cube(void **state)
{
  tris t = cube_tris();
  size_t len, k;
  char *obj = cube_obj(&len), *ascii, *ascii_flipped;
  pfam_mesh mo = parse_ok(&pfamt_as_obj, obj, len);
  const pfam_mat6 Ao = solve_lu(&mo);
  unsigned char *bin[3];
  size_t blen[3], alen, aflen;
  (void)state;
  assert_rel(volume(&mo), 1.0, TOL_2EPS);
  ascii = ascii_stl(&t, 1.0, &alen);
  ascii_flipped = ascii_stl(&t, -1.0, &aflen);
  bin[0] = binary_stl(&t, "exported by hand", 1.0, &blen[0]);
  bin[1] = binary_stl(&t, "solid cube, a binary file all the same", 1.0, &blen[1]);
  bin[2] = binary_stl(&t, "solid", -1.0, &blen[2]);
  for (k = 0; k < 10; ++k) {
    const void *d = k % 5 == 0   ? (const void *)ascii
                    : k % 5 == 1 ? (const void *)ascii_flipped
                                 : (const void *)bin[k % 5 - 2];
    const size_t n = k % 5 == 0 ? alen : k % 5 == 1 ? aflen : blen[k % 5 - 2];
    pfam_mesh m = parse_ok(k < 5 ? &pfamt_as_stl : (const pfam_mesh_read_options *)NULL, d, n);
    pfam_mat6 A;
    assert_int_equal(m.nv, 8);
    assert_int_equal(m.nf, 12);
    assert_same_points(&m, &mo);
    assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
    assert_rel(volume(&m), 1.0, TOL_2EPS);
    A = solve_lu(&m);
    assert_mat6(&A, &Ao, TOL_16EPS);
    pfam_mesh_free(&m);
  }
  { /* and (const pfam_mesh_read_options *)NULL still reads the OBJ as OBJ */
    pfam_mesh m = parse_ok((const pfam_mesh_read_options *)NULL, obj, len);
    assert_int_equal(m.nv, 8);
    assert_memory_equal(m.v, mo.v, sizeof cube_v);
    pfam_mesh_free(&m);
  }
  for (k = 0; k < 3; ++k)
    free(bin[k]);
  free(ascii);
  free(ascii_flipped);
  free(obj);
  free(t.t);
  pfam_mesh_free(&mo);
}

/* An ellipsoid of pfam_mesh_ellipsoid, triangulated, as binary STL: the
 * float32 coordinates are the doubles rounded to float (to within 2^-24 of
 * each, 6e-8 of the mesh's size), so that the STL gives exactly the mesh of
 * the rounded vertices (the same points bit for bit, and its matrix to
 * rounding: 16 eps) and the matrix of the double mesh within 1e-6: a
 * smooth function of the vertices, moved by 6e-8 of the size, changes by a
 * few times that (it changes by 1.2e-8 of the largest entry here), and 1e-6
 * leaves room for 16 times 6e-8. */
static void test_ellipsoid_float32(void **state)
{
  pfam_mesh e = pfamt_ellipsoid(1.0, 0.6, 0.3, 0, 16, 8), md, mf, s;
  tris t = mesh_tris(&e), tf;
  unsigned char *bin;
  size_t len, i;
  pfam_mat6 Ad, Af, As;
  int k;
  (void)state;
  md = tris_mesh(&t);
  assert_status(pfam_mesh_check(&md, NULL), PFAM_OK);
  tf = tris_alloc(t.n);
  for (i = 0; i < t.n; ++i)
    for (k = 0; k < 9; ++k)
      tf.t[i][k] = (double)(float)t.t[i][k];
  mf = tris_mesh(&tf);
  bin = binary_stl(&t, "ellipsoid", 1.0, &len);
  s = parse_ok(&pfamt_as_stl, bin, len);
  assert_int_equal(s.nv, e.nv);
  assert_int_equal(s.nf, t.n);
  assert_same_points(&s, &mf);
  Ad = solve_lu(&md);
  Af = solve_lu(&mf);
  As = solve_lu(&s);
  assert_mat6(&As, &Af, TOL_16EPS);
  assert_mat6(&As, &Ad, 1e-6);
  free(bin);
  free(t.t);
  free(tf.t);
  pfam_mesh_free(&e);
  pfam_mesh_free(&md);
  pfam_mesh_free(&mf);
  pfam_mesh_free(&s);
}

/* Triangles in another order, each starting from another corner (the same
 * winding), give the same points bit for bit and the same matrix to
 * rounding (LU: the sums go in another order; 1e-12 of the largest entry,
 * about 20 N eps for N = 224 panels). */
static void test_order(void **state)
{
  pfam_mesh e = pfamt_ellipsoid(1.0, 0.6, 0.3, 0, 16, 8), a, b;
  tris t = mesh_tris(&e);
  unsigned char *b1, *b2;
  char *a2;
  size_t l1, l2, la, i;
  pfam_mat6 A1, A2;
  (void)state;
  b1 = binary_stl(&t, "in order", 1.0, &l1);
  for (i = t.n; i-- > 1;) { /* Fisher-Yates, then a turn of each triangle */
    const size_t j = (size_t)(next_random() % (i + 1));
    double tmp[9];
    memcpy(tmp, t.t[i], sizeof tmp);
    memcpy(t.t[i], t.t[j], sizeof tmp);
    memcpy(t.t[j], tmp, sizeof tmp);
  }
  for (i = 0; i < t.n; ++i) {
    const int r = (int)(next_random() % 3);
    double tmp[9];
    int k;
    for (k = 0; k < 9; ++k)
      tmp[k] = t.t[i][(3 * r + k) % 9];
    memcpy(t.t[i], tmp, sizeof tmp);
  }
  b2 = binary_stl(&t, "shuffled", -1.0, &l2);
  a = parse_ok(&pfamt_as_stl, b1, l1);
  b = parse_ok(&pfamt_as_stl, b2, l2);
  assert_int_equal(a.nf, b.nf);
  assert_same_points(&a, &b);
  A1 = solve_lu(&a);
  A2 = solve_lu(&b);
  assert_mat6(&A2, &A1, 1e-12);
  pfam_mesh_free(&b);
  { /* the same shuffled triangles in ASCII: the doubles themselves */
    pfam_mesh d = tris_mesh(&t);
    a2 = ascii_stl(&t, 1.0, &la);
    b = parse_ok(&pfamt_as_stl, a2, la);
    assert_same_points(&b, &d);
    pfam_mesh_free(&d);
    pfam_mesh_free(&b);
    free(a2);
  }
  free(b1);
  free(b2);
  free(t.t);
  pfam_mesh_free(&a);
  pfam_mesh_free(&e);
}

/* A cube with a triangle missing is not watertight: the reason names one
 * of the three edges of the hole by its vertices and its midpoint, and
 * counts three open edges. */
static void test_not_watertight(void **state)
{
  tris t = cube_tris(), u;
  const size_t gone = 6; /* triangle 2 3 7 of the face y = 1 */
  unsigned char *bin;
  size_t len, i;
  char mid[3][64];
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh m;
  int k, found = 0;
  (void)state;
  u = tris_alloc(11);
  for (i = 0; i < 12; ++i)
    if (i != gone)
      memcpy(u.t[i - (i > gone)], t.t[i], sizeof t.t[0]);
  for (k = 0; k < 3; ++k) {
    const double *p = &t.t[gone][3 * k], *q = &t.t[gone][3 * ((k + 1) % 3)];
    snprintf(mid[k], sizeof mid[k], "(at %.6g, %.6g, %.6g)", 0.5 * p[0] + 0.5 * q[0],
             0.5 * p[1] + 0.5 * q[1], 0.5 * p[2] + 0.5 * q[2]);
  }
  bin = binary_stl(&u, "open", 1.0, &len);
  pfamt_fill(&m, sizeof m);
  assert_status(pfam_mesh_read_memory((const char *)bin, len, NULL, &pfamt_as_stl, &m, NULL, &why),
                PFAM_EMESH);
  assert_untouched(&m);
  assert_non_null(strstr(why.message,
                         "the STL surface is not watertight after welding vertices within "
                         "1.2e-07: edge "));
  assert_non_null(strstr(why.message, "is used by one face only (3 open edges in all)"));
  for (k = 0; k < 3; ++k)
    found += strstr(why.message, mid[k]) != NULL;
  assert_int_equal(found, 1);
  free(bin);
  free(u.t);
  free(t.t);
}

/* Welding: copies of a vertex 1e-9 of the size apart merge (tol is 2^-23 =
 * 1.2e-7 of the size); 1e-3 apart they do not, and nothing is closed (36
 * open edges: every triangle alone). Copies on either side of a cell's
 * boundary merge; the merged vertex is the least copy in x, y, z order,
 * whatever the order of the triangles; copies further apart merge through
 * a chain of others. */
static void test_weld_tolerance(void **state)
{
  tris t = cube_tris();
  size_t i, len;
  int k, r;
  (void)state;
  for (r = 0; r < 2; ++r) {
    const double jitter = r == 0 ? 1e-9 : 1e-3;
    tris u = tris_alloc(12);
    char *a;
    for (i = 0; i < 12; ++i)
      for (k = 0; k < 9; ++k)
        u.t[i][k] = t.t[i][k] + jitter * random_unit();
    a = ascii_stl(&u, 1.0, &len);
    if (r == 0) {
      pfam_mesh m = parse_ok(&pfamt_as_stl, a, len);
      assert_int_equal(m.nv, 8);
      assert_int_equal(m.nf, 12);
      assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
      for (i = 0; i < 8; ++i) { /* each within the jitter of a corner */
        double best = 1.0;
        size_t c;
        for (c = 0; c < 8; ++c)
          best = fmin(best,
                      fmax(fabs(m.v[i][0] - cube_v[c][0]),
                           fmax(fabs(m.v[i][1] - cube_v[c][1]), fabs(m.v[i][2] - cube_v[c][2]))));
        assert_true(best <= jitter);
      }
      assert_rel(volume(&m), 1.0, 1e-8); /* a change of about 3 jitter */
      pfam_mesh_free(&m);
    } else {
      parse_fails(&pfamt_as_stl, a, len, PFAM_EMESH, "(36 open edges in all)");
    }
    free(a);
    free(u.t);
  }
  { /* corner (1, 1, 1) written as 1 and as the float below 1, 1 - 2^-24, in
     * x: in cells 2^23 and 2^23 - 1 of the grid from 0 (side 2^-23) */
    const double below = 1.0 - 0x1p-24;
    unsigned char *b1, *b2;
    pfam_mesh m1, m2;
    size_t l1, l2, changed = 0;
    for (i = 0; i < 12; ++i)
      for (k = 0; k < 3; ++k)
        if (t.t[i][3 * k] == 1 && t.t[i][3 * k + 1] == 1 && t.t[i][3 * k + 2] == 1 && i % 2 == 0) {
          t.t[i][3 * k] = below;
          ++changed;
        }
    assert_true(changed > 0 && changed < 6);
    b1 = binary_stl(&t, "a corner written twice", 1.0, &l1);
    for (i = 0; i < 6; ++i) { /* reversed order */
      double tmp[9];
      memcpy(tmp, t.t[i], sizeof tmp);
      memcpy(t.t[i], t.t[11 - i], sizeof tmp);
      memcpy(t.t[11 - i], tmp, sizeof tmp);
    }
    b2 = binary_stl(&t, "a corner written twice", 1.0, &l2);
    m1 = parse_ok(&pfamt_as_stl, b1, l1);
    m2 = parse_ok(&pfamt_as_stl, b2, l2);
    assert_int_equal(m1.nv, 8);
    assert_same_points(&m1, &m2);
    for (i = 0, changed = 0; i < 8; ++i)
      changed += m1.v[i][0] == below && m1.v[i][1] == 1.0 && m1.v[i][2] == 1.0;
    assert_int_equal(changed, 1);
    assert_status(pfam_mesh_check(&m1, NULL), PFAM_OK);
    free(b1);
    free(b2);
    pfam_mesh_free(&m1);
    pfam_mesh_free(&m2);
  }
  { /* a chain: copies of corner 0 in cells (0, 0, 0), (1, 1, 1) and (0, 2, 2)
     * of the grid of side t = 2^-23 (for this cube the cell of x is
     * floor(x / t)); the third is 2.5 t from the first in y and z, beyond
     * 2 t, and merges through the second */
    const double c = 0x1p-23;
    int seen = 0;
    char *a;
    pfam_mesh m;
    for (i = 0; i < 12; ++i)
      for (k = 0; k < 3; ++k)
        if (t.t[i][3 * k] == 0 && t.t[i][3 * k + 1] == 0 && t.t[i][3 * k + 2] == 0) {
          if (seen == 1)
            t.t[i][3 * k] = t.t[i][3 * k + 1] = t.t[i][3 * k + 2] = 1.5 * c;
          if (seen == 2)
            t.t[i][3 * k + 1] = t.t[i][3 * k + 2] = 2.5 * c;
          ++seen;
        }
    assert_int_equal(seen, 6);
    a = ascii_stl(&t, 1.0, &len);
    m = parse_ok(&pfamt_as_stl, a, len);
    assert_int_equal(m.nv, 8);
    for (i = 0, seen = 0; i < 8; ++i) /* merged at the least copy, (0, 0, 0) */
      seen += m.v[i][0] == 0.0 && m.v[i][1] == 0.0 && m.v[i][2] == 0.0;
    assert_int_equal(seen, 1);
    assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
    pfam_mesh_free(&m);
    free(a);
  }
  free(t.t);
}

/* Triangles that collapse once welded (two corners equal, or within the
 * tolerance) are dropped and the cube stays closed, and why counts them
 * (of zero area in the file, or with area and collapsed by the welding);
 * a file of nothing else is refused. A cube wound inward (its normals still outward) reads,
 * and pfam_mesh_check says it is wound inward. */
static void test_collapsed_and_inward(void **state)
{
  tris t = cube_tris(), u = tris_alloc(14);
  const double p[9] = {0.5, 0, 0, 0.5, 0, 0, 1, 0, 0};           /* two corners equal */
  const double q[9] = {0, 0, 0, 1, 1, 1, 1 + 1e-9, 1 - 1e-9, 1}; /* two within 1e-9 */
  unsigned char *bin;
  size_t len, i;
  pfam_mesh m;
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh_read_info info;
  (void)state;
  info.size = sizeof info;
  memcpy(u.t, t.t, 12 * sizeof t.t[0]);
  memcpy(u.t[12], p, sizeof p);
  memcpy(u.t[13], q, sizeof q);
  bin = binary_stl(&u, "", 1.0, &len);
  assert_status(pfam_mesh_read_memory((const char *)bin, len, NULL, &pfamt_as_stl, &m, &info, &why),
                PFAM_OK);
  assert_int_equal(m.nf, 12);
  assert_int_equal(m.nv, 8); /* (0.5, 0, 0) is used by no face that is left */
  assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
  /* float32 makes q's corners 2 and 3 one number: both are of zero area in
   * the file */
  assert_string_equal(info.note,
                      "STL: 2 of its 14 triangles dropped, enclosing nothing: 2 of zero "
                      "area in the file, 0 collapsed by welding vertices within 1.2e-07");
  assert_int_equal(info.dropped, 2);
  assert_int_equal(info.format, PFAM_MESH_STL);
  assert_string_equal(why.message, ""); /* the diag untouched on success */
  pfam_mesh_free(&m);
  free(bin);
  { /* in ASCII, q has area (1e-9 of the size), and the welding collapses it */
    char *a = ascii_stl(&u, 1.0, &len);
    assert_status(pfam_mesh_read_memory(a, len, NULL, &pfamt_as_stl, &m, &info, &why), PFAM_OK);
    assert_int_equal(m.nf, 12);
    assert_string_equal(info.note,
                        "STL: 2 of its 14 triangles dropped, enclosing nothing: 1 of zero "
                        "area in the file, 1 collapsed by welding vertices within 1.2e-07");
    assert_int_equal(info.dropped, 2);
    pfam_mesh_free(&m);
    free(a);
  }
  /* nothing dropped: the note is emptied */
  bin = binary_stl(&t, "", 1.0, &len);
  strcpy(info.note, "stale");
  info.dropped = 99;
  assert_status(pfam_mesh_read_memory((const char *)bin, len, NULL, &pfamt_as_stl, &m, &info, &why),
                PFAM_OK);
  assert_string_equal(info.note, "");
  assert_int_equal(info.dropped, 0);
  pfam_mesh_free(&m);
  free(bin);
  u.n = 1;
  memcpy(u.t[0], p, sizeof p);
  bin = binary_stl(&u, "", 1.0, &len);
  parse_fails(&pfamt_as_stl, bin, len, PFAM_EMESH, "all 1 triangles collapse when vertices within");
  free(bin);
  memset(u.t[0], 0, sizeof u.t[0]); /* one point: no size at all */
  bin = binary_stl(&u, "", 1.0, &len);
  parse_fails(&pfamt_as_stl, bin, len, PFAM_EMESH, "no face is left");
  free(bin);

  u.n = 12;
  for (i = 0; i < 12; ++i) { /* corners 0 2 1: wound the other way */
    memcpy(u.t[i], t.t[i], sizeof t.t[0]);
    memcpy(&u.t[i][3], &t.t[i][6], 3 * sizeof(double));
    memcpy(&u.t[i][6], &t.t[i][3], 3 * sizeof(double));
  }
  bin = binary_stl(&t, "", 1.0, &len); /* the normals of the outward cube */
  {
    unsigned char *b2 = binary_stl(&u, "", 1.0, &len);
    for (i = 0; i < 12; ++i) /* copy the outward normals over */
      memcpy(b2 + 84 + 50 * i, bin + 84 + 50 * i, 12);
    m = parse_ok(&pfamt_as_stl, b2, len);
    assert_check(&m, PFAM_EMESH, "is wound inward", "reverse its faces");
    pfam_mesh_free(&m);
    free(b2);
  }
  free(bin);
  free(u.t);
  free(t.t);
}

/* A body far from the origin in float32: the ellipsoid of semi-axes 1,
 * 0.6, 0.3 (L = 2, its largest side, exact in float32 at every offset
 * here) moved by (X, X, X). Float32 holds its coordinates to the spacing s
 * at X + 1: 2^(e - 23) for X + 1 in [2^e, 2^(e+1)). With s at most 2^-14 L
 * it reads, and its matrix about (X, X, X) is that of the ellipsoid about
 * the origin to the rounding of the vertices (the matrix moves by 1.3 to
 * 2.1 times s/L, stl.c; 4 s/L here); above, it is refused (PFAM_EMESH),
 * naming s, s/L and L, and counting the triangles that rounding collapsed
 * (two corners one float32, counted here). The bound itself: X = 1500
 * (s = 2^-13 = 2^-14 L) reads, X = 2100 (s = 2^-12) does not. */
static void test_far_from_origin(void **state)
{
  static const struct {
    double X;
    int reads;
  } cases[] = {{0.0, 1}, {64.0, 1}, {1500.0, 1}, {2100.0, 0}, {131072.0, 0}, {4194304.0, 0}};
  pfam_mesh e = pfamt_ellipsoid(1.0, 0.6, 0.3, 0, 16, 8);
  tris t = mesh_tris(&e), u = tris_alloc(t.n);
  pfam_mat6 A0;
  size_t c;
  (void)state;
  for (c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
    const double X = cases[c].X;
    const double s = ldexp(1.0, ilogb(X + 1.0) - 23), L = 2.0;
    size_t i, len, lost = 0;
    unsigned char *bin;
    int k;
    for (i = 0; i < t.n; ++i) {
      float f[9];
      for (k = 0; k < 9; ++k) {
        u.t[i][k] = t.t[i][k] + X;
        f[k] = (float)u.t[i][k];
      }
      lost += memcmp(f, f + 3, 3 * sizeof f[0]) == 0 ||
              memcmp(f + 3, f + 6, 3 * sizeof f[0]) == 0 || memcmp(f + 6, f, 3 * sizeof f[0]) == 0;
    }
    bin = binary_stl(&u, "far", 1.0, &len);
    if (cases[c].reads) {
      const double ref[3] = {X, X, X};
      pfam_mesh m = parse_ok(&pfamt_as_stl, bin, len);
      pfam_panel_options o = pfamt_panel_defaults();
      pfam_panel_result r = pfamt_result();
      pfam_diag why = PFAMT_DIAG1;
      assert_int_equal(lost, 0);
      assert_int_equal(m.nf, t.n);
      assert_true(s <= 0x1p-14 * L);
      o.engine = PFAM_ENGINE_DENSE_LU;
      if (pfam_panel_solve(&m, ref, 1.0, &o, &r, &why) != PFAM_OK)
        fail_msg("solve: %s", why.message);
      if (X == 0.0)
        A0 = r.A;
      else
        assert_mat6(&r.A, &A0, 4.0 * s / L);
      pfam_mesh_free(&m);
    } else {
      char want[PFAM_DIAG_MESSAGE_LEN];
      assert_true(s > 0x1p-14 * L);
      snprintf(want, sizeof want,
               "binary STL: float32 holds coordinates as far out as %.3g only to %.2g, %.2g of "
               "the body's size %.3g (more than 2^-14): rounding has moved its vertices",
               X + 1.0, s, s / L, L);
      parse_fails(&pfamt_as_stl, bin, len, PFAM_EMESH, want);
      if (lost > 0) {
        snprintf(want, sizeof want, " and collapsed %zu of its %zu triangles; move the body", lost,
                 t.n);
        parse_fails(&pfamt_as_stl, bin, len, PFAM_EMESH, want);
      } else {
        parse_fails(&pfamt_as_stl, bin, len, PFAM_EMESH,
                    "vertices; move the body near the origin, or export ASCII");
      }
      assert_true(X < 4e6 || lost > 10); /* s = 0.5: rounding collapses many */
    }
    free(bin);
  }
  free(t.t);
  free(u.t);
  pfam_mesh_free(&e);
}

/* Binary files of the wrong size, empty, short, with no triangles, with a
 * NaN or an infinity: refused with the sizes and the triangle at fault. */
static void test_binary_refusals(void **state)
{
  tris t = cube_tris();
  size_t len;
  unsigned char *b = binary_stl(&t, "solid cube", 1.0, &len);
  (void)state;
  assert_int_equal(len, 684);
  parse_fails(&pfamt_as_stl, b, 683, PFAM_EMESH,
              "binary STL: its header counts 12 triangles, which take 84 + 50 x 12 = 684 "
              "bytes, but it has 683 (truncated, or not an STL file)");
  parse_fails((const pfam_mesh_read_options *)NULL, b, 683, PFAM_EMESH,
              "but it has 683 (truncated");
  parse_fails((const pfam_mesh_read_options *)NULL, b, 100, PFAM_EMESH,
              "but it has 100 (truncated");
  put_le32(b + 80, 13);
  parse_fails((const pfam_mesh_read_options *)NULL, b, len, PFAM_EMESH,
              "= 734 bytes, but it has 684 (truncated");
  put_le32(b + 80, 11);
  parse_fails(&pfamt_as_stl, b, len, PFAM_EMESH,
              "= 634 bytes, but it has 684 (bytes after the last triangle");
  put_le32(b + 80, 0);
  parse_fails(&pfamt_as_stl, b, 84, PFAM_EMESH, "binary STL: 0 triangles (at least 1");
  put_le32(b + 80, 12);
  parse_fails(&pfamt_as_stl, b, 0, PFAM_EMESH, "STL: the input is empty");
  parse_fails((const pfam_mesh_read_options *)NULL, b, 0, PFAM_EMESH,
              "no vertices in the input"); /* as OBJ */
  parse_fails(&pfamt_as_stl, "hello", 5, PFAM_EMESH,
              "STL: 5 bytes, neither an ASCII STL (which begins with 'solid') nor a binary one");
  parse_fails((const pfam_mesh_read_options *)NULL, "hello", 5, PFAM_EMESH,
              "no vertices"); /* as OBJ */
  { /* a text of 84 bytes or more that is no STL: as binary, of the wrong size */
    char txt[200];
    memset(txt, 'x', sizeof txt);
    parse_fails(&pfamt_as_stl, txt, sizeof txt, PFAM_EMESH, "or not an STL file");
  }
  { /* a quiet NaN, -infinity and a signalling NaN */
    static const uint32_t bad[] = {0x7FC00000UL, 0xFF800000UL, 0x7F800001UL};
    size_t k;
    for (k = 0; k < 3; ++k) {
      unsigned char *c = malloc(len);
      assert_non_null(c);
      memcpy(c, b, len);
      put_le32(c + 84 + 50 * 2 + 12 + 4 * 4, bad[k]); /* triangle 3, vertex 2, y */
      parse_fails(&pfamt_as_stl, c, len, PFAM_ENONFINITE,
                  "binary STL, triangle 3: vertex 2 has a NaN or infinite coordinate");
      free(c);
    }
  }
  { /* a NaN normal is not used */
    unsigned char *c = malloc(len);
    pfam_mesh m;
    assert_non_null(c);
    memcpy(c, b, len);
    put_le32(c + 84 + 50 * 4, 0x7FC00000UL);
    m = parse_ok(&pfamt_as_stl, c, len);
    assert_int_equal(m.nf, 12);
    pfam_mesh_free(&m);
    free(c);
  }
  free(b);
  free(t.t);
}

/* ASCII as exporters and editors write it: CR LF, tabs and runs of blanks,
 * blank lines, upper and mixed case, no names or other names at
 * "endsolid", a byte-order mark, two solids, a last "endsolid" missing,
 * every number form, lone CR line ends: the cube each time. */
static void test_ascii_forms(void **state)
{
  static const char *const corner[8] = {"0 0 0",       "0\t0 1.0", "-0 1 0", "0 1E0 +1",
                                        "1.0e+00 0 0", "1 0. 1",   "1 1 .0", "1.000000e+00 1 1"};
  static const char *const style[][9] = {
      /* solid, facet normal, outer loop, vertex, endloop, endfacet, endsolid, line end, lead */
      {"solid cube", "facet normal", "outer loop", "vertex", "endloop", "endfacet", "endsolid cube",
       "\r\n", "  "},
      {"SOLID", "FACET  NORMAL", "OUTER\tLOOP", "VERTEX", "ENDLOOP", "ENDFACET", "ENDSOLID", "\n\n",
       "\t"},
      {"\xEF\xBB\xBF  Solid Part 1 (mm)", "Facet\tNormal", "Outer Loop", "Vertex", "EndLoop",
       "EndFacet", "EndSolid Part 2", "\r", " \f "},
      {"solid", "facet normal", "outer loop", "vertex", "endloop", "endfacet", "", "\n", ""},
  };
  size_t s;
  (void)state;
  for (s = 0; s < sizeof style / sizeof style[0]; ++s) {
    char txt[8192], *p = txt;
    pfam_mesh m;
    int i, k;
    p += sprintf(p, "%s%s", style[s][0], style[s][7]);
    for (i = 0; i < 12; ++i) {
      if (i == 6 && s < 2) /* a second solid */
        p += sprintf(p, "%s%ssolid second%s", style[s][6], style[s][7], style[s][7]);
      p += sprintf(p, "%s%s %s%s", style[s][8], style[s][1], i % 2 ? "0 0 0" : "nan -nan inf",
                   style[s][7]);
      p += sprintf(p, "%s%s%s", style[s][8], style[s][2], style[s][7]);
      for (k = 0; k < 3; ++k)
        p += sprintf(p, "%s%s  %s%s", style[s][8], style[s][3], corner[cube_f[i][k]], style[s][7]);
      p +=
          sprintf(p, "%s%s%s%s%s", style[s][8], style[s][4], style[s][7], style[s][5], style[s][7]);
    }
    p += sprintf(p, "%s%s", style[s][6], style[s][6][0] ? style[s][7] : "");
    m = parse_ok((const pfam_mesh_read_options *)NULL, txt, (size_t)(p - txt));
    assert_int_equal(m.nv, 8);
    assert_int_equal(m.nf, 12);
    assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
    assert_rel(volume(&m), 1.0, TOL_2EPS);
    pfam_mesh_free(&m);
  }
}

/* Malformed ASCII: the line at fault and what was expected. */
static void test_ascii_refusals(void **state)
{
  static const char head[] = "solid x\nfacet normal 0 0 1\n outer loop\n";
  static const char tri[] = "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n";
  static const struct {
    const char *text;
    size_t len; /* 0: strlen */
    const char *needle;
    pfam_status s;
  } bad[] = {
      {"solid x\nfacet normal 0 0 1\nouter lop\n", 0,
       "ASCII STL, line 3: expected 'loop', got 'lop'", PFAM_EMESH},
      {"solid x\rfacet normal 0 0 1\router lop\r", 0, "line 3: expected 'loop'", PFAM_EMESH},
      {"solid x\r\nfacet normal 0 0 1\r\nouter lop\r\n", 0, "line 3: expected 'loop'", PFAM_EMESH},
      {"solid x\nfacet outer loop\n", 0, "line 2: expected 'normal', got 'outer'", PFAM_EMESH},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 0 0\n", 0,
       "line 5: the text ends where 'vertex' should be (truncated?)", PFAM_EMESH},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 0\nendloop\n", 0,
       "line 5: expected a number, got 'endloop'", PFAM_EMESH},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 0 0,5\n", 0,
       "line 4: expected a number, got '0,5'", PFAM_EMESH},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 0 0.5\0 1\n", 57,
       "line 4: expected a number, got '0.5\\x00'", PFAM_EMESH},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 0 nan\n", 0,
       "ASCII STL, line 4: a vertex coordinate is NaN or infinite ('nan')", PFAM_ENONFINITE},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 -inf 0\n", 0, "('-inf')",
       PFAM_ENONFINITE},
      {"solid x\nfacet normal 0 0 1\n outer loop\nvertex 0 1e999 0\n", 0, "('1e999')",
       PFAM_ENONFINITE},
      {"solid x\nfacet normal x 0 1\n", 0, "line 2: expected a number, got 'x'", PFAM_EMESH},
      {"solid x\nhello\n", 0, "line 2: expected 'facet' or 'endsolid', got 'hello'", PFAM_EMESH},
      {"solid x\nendsolid x\n", 0, "ASCII STL: no facets", PFAM_EMESH},
      {"solid", 0, "ASCII STL: no facets", PFAM_EMESH},
  };
  char txt[512];
  size_t k;
  (void)state;
  for (k = 0; k < sizeof bad / sizeof bad[0]; ++k)
    parse_fails(k % 2 ? (const pfam_mesh_read_options *)NULL : &pfamt_as_stl, bad[k].text,
                bad[k].len ? bad[k].len : strlen(bad[k].text), bad[k].s, bad[k].needle);
  snprintf(txt, sizeof txt, "%s%svertex 1 1 1\nendloop\nendfacet\n", head, tri);
  parse_fails(&pfamt_as_stl, txt, strlen(txt), PFAM_EMESH,
              "line 7: a facet of more than three vertices (STL facets are triangles)");
  snprintf(txt, sizeof txt, "%s%send\n", head, tri);
  parse_fails(&pfamt_as_stl, txt, strlen(txt), PFAM_EMESH, "line 7: expected 'endloop', got 'end'");
  snprintf(txt, sizeof txt, "%s%sendloop\nendfacets\n", head, tri);
  parse_fails(&pfamt_as_stl, txt, strlen(txt), PFAM_EMESH,
              "line 8: expected 'endfacet', got 'endfacets'");
  snprintf(txt, sizeof txt, "%s%sendloop\n", head, tri);
  parse_fails(&pfamt_as_stl, txt, strlen(txt), PFAM_EMESH,
              "line 8: the text ends where 'endfacet' should be");
  /* one triangle alone: read, and open */
  snprintf(txt, sizeof txt, "%s%sendloop\nendfacet\n", head, tri);
  parse_fails(&pfamt_as_stl, txt, strlen(txt), PFAM_EMESH, "(3 open edges in all)");
  /* a NUL byte in the first 84 of a "solid" text: taken as binary */
  memset(txt, ' ', 100);
  memcpy(txt, "solid x\n", 8);
  txt[40] = '\0';
  parse_fails((const pfam_mesh_read_options *)NULL, txt, 100, PFAM_EMESH,
              "binary STL: its header counts");
  {
    pfam_mesh m;
    pfamt_fill(&m, sizeof m);
    assert_status(pfam_mesh_read_memory(NULL, 0, NULL, &pfamt_as_stl, &m, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_memory(NULL, 0, NULL, NULL, &m, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_memory("solid", 5, NULL, &pfamt_as_stl, NULL, NULL, NULL),
                  PFAM_EINVAL);
    assert_status(pfam_mesh_read_memory("solid", 5, NULL, NULL, NULL, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_file(NULL, &pfamt_as_stl, &m, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_file(NULL, NULL, &m, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_file("x.stl", &pfamt_as_stl, NULL, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_stream(NULL, "x", &pfamt_as_stl, &m, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_read_stream(NULL, "x", NULL, &m, NULL, NULL), PFAM_EINVAL);
    assert_untouched(&m);
  }
}

/* Files by content, not by name; a directory and a missing file; a pipe
 * written in pieces and a FIFO, read to their end. */
static void test_files_and_streams(void **state)
{
  tris t = cube_tris();
  size_t blen, alen, olen;
  unsigned char *bin = binary_stl(&t, "solid cube", 1.0, &blen);
  char *ascii = ascii_stl(&t, 1.0, &alen), *obj = cube_obj(&olen);
  char path[4096];
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh m;
  int fd[2], st, k;
  pid_t pid;
  (void)state;
  for (k = 0; k < 3; ++k) {
    /* names that say another format: the content decides */
    const char *name = k == 0 ? "binary.obj" : k == 1 ? "ascii.obj" : "mesh.stl";
    snprintf(path, sizeof path, "%s/%s", scratch, name);
    pfamt_write_file(path,
                     k == 0   ? (const void *)bin
                     : k == 1 ? (const void *)ascii
                              : (const void *)obj,
                     k == 0   ? blen
                     : k == 1 ? alen
                              : olen);
    assert_status(pfam_mesh_read_file(path, NULL, &m, NULL, &why), PFAM_OK);
    assert_int_equal(m.nv, 8);
    assert_int_equal(m.nf, 12);
    pfam_mesh_free(&m);
    if (k < 2) {
      assert_status(pfam_mesh_read_file(path, &pfamt_as_stl, &m, NULL, &why), PFAM_OK);
      assert_int_equal(m.nf, 12);
      pfam_mesh_free(&m);
    } else {
      assert_status(pfam_mesh_read_file(path, &pfamt_as_stl, &m, NULL, &why), PFAM_EMESH);
    }
    (void)remove(path);
  }
  pfamt_fill(&m, sizeof m);
  assert_status(pfam_mesh_read_file(scratch, &pfamt_as_stl, &m, NULL, &why), PFAM_EIO);
  assert_non_null(strstr(why.message, "it is a directory"));
  assert_status(pfam_mesh_read_file(scratch, NULL, &m, NULL, &why), PFAM_EIO);
  assert_non_null(strstr(why.message, "it is a directory"));
  snprintf(path, sizeof path, "%s/does-not-exist/none.stl", scratch);
  assert_status(pfam_mesh_read_file(path, NULL, &m, NULL, &why), PFAM_EIO);
  assert_non_null(strstr(why.message, "cannot open"));
  {
    FILE *d = fopen(scratch, "rb"); /* a directory, opened as a stream */
    if (d != NULL) {
      assert_status(pfam_mesh_read_stream(d, NULL, &pfamt_as_stl, &m, NULL, &why), PFAM_EIO);
      assert_non_null(strstr(why.message, "cannot read the input"));
      fclose(d);
    }
  }
  assert_untouched(&m);

  for (k = 0; k < 2; ++k) { /* a pipe, written by a child in pieces of 7 bytes */
    assert_int_equal(pipe(fd), 0);
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
      size_t i;
      close(fd[0]);
      for (i = 0; i < blen; i += 7)
        if (write(fd[1], bin + i, blen - i < 7 ? blen - i : 7) < 0)
          _exit(1);
      _exit(0);
    }
    close(fd[1]);
    {
      FILE *f = fdopen(fd[0], "rb");
      assert_non_null(f);
      assert_status(k == 0 ? pfam_mesh_read_stream(f, "the pipe", &pfamt_as_stl, &m, NULL, &why)
                           : pfam_mesh_read_stream(f, "the pipe", NULL, &m, NULL, &why),
                    PFAM_OK);
      fclose(f);
    }
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    assert_int_equal(m.nf, 12);
    pfam_mesh_free(&m);
  }

  /* a FIFO, by its path */
  snprintf(path, sizeof path, "%s/mesh-stl.fifo", scratch);
  (void)remove(path);
  assert_int_equal(mkfifo(path, 0600), 0);
  pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(ascii, 1, alen, f) != alen || fclose(f) != 0)
      _exit(1);
    _exit(0);
  }
  assert_status(pfam_mesh_read_file(path, NULL, &m, NULL, &why), PFAM_OK);
  assert_int_equal(waitpid(pid, &st, 0), pid);
  assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  assert_int_equal(m.nv, 8);
  pfam_mesh_free(&m);
  (void)remove(path);
  free(bin);
  free(ascii);
  free(obj);
  free(t.t);
}

/* A host program that set a comma-decimal locale still reads "0.5" in an
 * ASCII STL, and its own locale is as it was. Skipped, with a message,
 * where no such locale is installed; with PFAM_REQUIRE_LOCALE set (as in
 * CI) its absence is a failure. */
static void test_locale(void **state)
{
  static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8",
                                      "de_DE",       "fr_FR",      "ru_RU.UTF-8", "nl_NL.UTF-8"};
  char *old = setlocale(LC_ALL, NULL), saved[256], probe[16];
  const char *got = NULL;
  tris t = cube_tris();
  size_t k, len, i;
  char *ascii;
  pfam_mesh m;
  (void)state;
  snprintf(saved, sizeof saved, "%s", old != NULL ? old : "C");
  for (i = 0; i < 12; ++i) /* the cube of side 0.5 from 0.25 */
    for (k = 0; k < 9; ++k)
      t.t[i][k] = 0.25 + 0.5 * t.t[i][k];
  ascii = ascii_stl(&t, 1.0, &len); /* written in the C locale */
  assert_non_null(strstr(ascii, "vertex 0.25 0.25 0.75"));
  for (k = 0; k < sizeof names / sizeof names[0] && got == NULL; ++k) {
    got = setlocale(LC_ALL, names[k]);
    if (got != NULL) {
      snprintf(probe, sizeof probe, "%.1f", 0.5);
      if (strcmp(probe, "0,5") != 0) /* not a comma locale after all */
        got = NULL;
    }
  }
  if (got == NULL) {
    setlocale(LC_ALL, saved);
    free(ascii);
    free(t.t);
    if (getenv("PFAM_REQUIRE_LOCALE") != NULL)
      fail_msg("no comma-decimal locale is installed (e.g. localedef -i de_DE -f UTF-8 "
               "de_DE.UTF-8)");
    print_message("test_locale: no comma-decimal locale installed, skipped\n");
    skip();
  }
  m = parse_ok((const pfam_mesh_read_options *)NULL, ascii, len);
  assert_int_equal(m.nv, 8);
  for (i = 0; i < 8; ++i)
    for (k = 0; k < 3; ++k)
      assert_true(m.v[i][k] == 0.25 || m.v[i][k] == 0.75);
  snprintf(probe, sizeof probe, "%.1f", 0.5); /* the caller's locale as it was */
  assert_string_equal(probe, "0,5");
  pfam_mesh_free(&m);
  free(ascii);
  free(t.t);
  setlocale(LC_ALL, saved);
}

static int back_to_c(void **state)
{
  (void)state;
  setlocale(LC_ALL, "C");
  return 0;
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_cube),
      cmocka_unit_test(test_ellipsoid_float32),
      cmocka_unit_test(test_order),
      cmocka_unit_test(test_not_watertight),
      cmocka_unit_test(test_weld_tolerance),
      cmocka_unit_test(test_collapsed_and_inward),
      cmocka_unit_test(test_far_from_origin),
      cmocka_unit_test(test_binary_refusals),
      cmocka_unit_test(test_ascii_forms),
      cmocka_unit_test(test_ascii_refusals),
      cmocka_unit_test(test_files_and_streams),
      cmocka_unit_test_teardown(test_locale, back_to_c),
  };
  if (argc > 1)
    scratch = argv[1];
  return cmocka_run_group_tests_name("stl", tests, NULL, NULL);
}
