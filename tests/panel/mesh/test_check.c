/*
 * test_mesh_check.c: pfam_mesh_check against the meshes users make: open,
 * misoriented, degenerate, far from the origin, in any units, in several
 * parts, nested, overlapping, self-intersecting. Each bad mesh must be
 * refused with PFAM_EMESH and a reason that names the face, edge, vertex or
 * component; each good one accepted, including thin and large ones.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mesh_support.h"
#include "pfam_test.h"

/* The first checks: closed, consistently wound, indices, NaN, zero area. */
static void test_topology(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  int32_t save[4];
  double vsave[3];
  (void)state;
  assert_check(&m, PFAM_OK, NULL, NULL);

  m.nf -= 1; /* drop the last face: open */
  assert_check(&m, PFAM_EMESH, "edge", "not closed");
  m.nf += 1;

  memcpy(save, m.f[10], sizeof save); /* reverse one quad (0..7 are the pole's triangles) */
  m.f[10][1] = save[3];
  m.f[10][3] = save[1];
  assert_check(&m, PFAM_EMESH, "faces 3 and 11 run along edge", "inconsistent orientation");
  memcpy(m.f[10], save, sizeof save);

  m.f[7][2] = (int32_t)m.nv; /* out of range */
  assert_check(&m, PFAM_EMESH, "face 8 refers to vertex", NULL);
  m.f[7][2] = -5;
  assert_check(&m, PFAM_EMESH, "face 8 refers to vertex -4", NULL);
  m.f[7][2] = m.f[7][1];
  m.f[7][0] = (int32_t)m.nv + 3; /* the first vertex of a face too */
  assert_check(&m, PFAM_EMESH, "face 8 refers to vertex", NULL);
  m.f[7][0] = m.f[8][0];
  m.f[7][2] = m.f[7][0]; /* repeated vertex */
  assert_check(&m, PFAM_EMESH, "face 8 uses vertex", "twice");
  pfam_mesh_free(&m);

  m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  memcpy(vsave, m.v[3], sizeof vsave);
  m.v[3][1] = PFAMT_NAN;
  assert_check(&m, PFAM_ENONFINITE, "vertex 4", NULL);
  m.v[3][1] = -PFAMT_INF;
  assert_check(&m, PFAM_ENONFINITE, "vertex 4", NULL);
  memcpy(m.v[3], vsave, sizeof vsave);
  pfamt_reverse(&m, 0, m.nf); /* every face reversed: inward */
  assert_check(&m, PFAM_EMESH, "component 1", "inward");
  pfam_mesh_free(&m);

  m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4); /* a triangle of zero area, named with its vertices */
  {
    char want[160];
    const int32_t *f = m.f[2];
    m.v[f[2]][0] = 0.5 * (m.v[f[0]][0] + m.v[f[1]][0]); /* its third vertex onto its first edge */
    m.v[f[2]][1] = 0.5 * (m.v[f[0]][1] + m.v[f[1]][1]);
    m.v[f[2]][2] = 0.5 * (m.v[f[0]][2] + m.v[f[1]][2]);
    snprintf(want, sizeof want, "face 3 (vertices %ld %ld %ld) is degenerate: its area is zero",
             (long)f[0] + 1, (long)f[1] + 1, (long)f[2] + 1);
    assert_check(&m, PFAM_EMESH, want, NULL);
  }
  pfam_mesh_free(&m);

  m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4); /* a face of zero area */
  memcpy(m.v[m.f[9][1]], m.v[m.f[9][0]], sizeof m.v[0]);
  assert_check(&m, PFAM_EMESH, "degenerate", NULL);
  pfam_mesh_free(&m);

  { /* two cubes joined along one edge: four faces on it */
    pfam_mesh a = pfamt_cube(1, 1.0), b = pfamt_cube(1, 1.0);
    const double diag[3] = {1.0, 1.0, 0.0};
    size_t i, j;
    pfamt_affine(&b, 1.0, diag);
    m = pfamt_merge(&a, &b);
    for (i = a.nv; i < m.nv; ++i) /* weld b's vertices onto a's where they coincide */
      for (j = 0; j < a.nv; ++j)
        if (memcmp(m.v[i], m.v[j], sizeof m.v[i]) == 0) {
          size_t f;
          int k;
          for (f = a.nf; f < m.nf; ++f)
            for (k = 0; k < 4; ++k)
              if (m.f[f][k] == (int32_t)i)
                m.f[f][k] = (int32_t)j;
        }
    assert_check(&m, PFAM_EMESH, "edge 7-8 is used by 4 faces (2, 4, ...)", "not a manifold");
    pfam_mesh_free(&m);
    pfam_mesh_free(&a);
    pfam_mesh_free(&b);
  }
  { /* a quadrilateral with two coincident vertices: an edge of no length */
    m = pfamt_cube(2, 1.0);
    memcpy(m.v[m.f[3][2]], m.v[m.f[3][1]], sizeof m.v[0]);
    assert_check(&m, PFAM_EMESH, "degenerate: its vertices", "coincide");
    {
      char want[128];
      pfam_diag why = PFAMT_DIAG1;
      long a = -1, b = -1;
      int k;
      assert_status(pfam_mesh_check(&m, &why), PFAM_EMESH);
      for (k = 0; k < 4; ++k) /* the two coincident vertices of the face named */
        if (memcmp(m.v[m.f[3][k]], m.v[m.f[3][(k + 1) % 4]], sizeof m.v[0]) == 0) {
          a = m.f[3][k] + 1;
          b = m.f[3][(k + 1) % 4] + 1;
        }
      snprintf(want, sizeof want, "its vertices %ld and %ld coincide", a, b);
      assert_non_null(strstr(why.message, want));
    }
    pfam_mesh_free(&m);
  }

  assert_status(pfam_mesh_check(NULL, NULL), PFAM_EINVAL);
  memset(&m, 0, sizeof m);
  m.nv = m.nf = 8;
  assert_check(&m, PFAM_EINVAL, "no vertex array", NULL);
  assert_status(pfam_mesh_alloc(3, 4, &m, NULL), PFAM_OK);
  assert_check(&m, PFAM_EMESH, "cannot close a surface", NULL);
  pfam_mesh_free(&m);
}

/* The verdict does not depend on where the mesh is or on its units: the
 * same valid, inward and degenerate cubes at 10^6 and 10^12 from the origin
 * and scaled by 10^+-100. (The old test summed the volume from the origin:
 * it cancelled for the inward cube at 10^6 and refused the valid one at
 * 10^12.) */
static void test_position_and_scale(void **state)
{
  const double far[3][3] = {{0, 0, 0}, {1e6, 1e6, 1e6}, {1e12, -3e12, 2e12}};
  const double scales[5] = {1.0, 1e100, 1e-100, 1e300, 1e-300};
  int k;
  (void)state;
  for (k = 0; k < 3; ++k) {
    pfam_mesh m = pfamt_cube(3, 1.0);
    pfamt_affine(&m, 1.0, far[k]);
    assert_check(&m, PFAM_OK, NULL, NULL);
    pfamt_reverse(&m, 0, m.nf);
    assert_check(&m, PFAM_EMESH, "component 1", "inward");
    pfamt_reverse(&m, 0, m.nf);
    memcpy(m.v[m.f[5][2]], m.v[m.f[5][1]], sizeof m.v[0]);
    assert_check(&m, PFAM_EMESH, "face", NULL);
    pfam_mesh_free(&m);
  }
  {
    /* at 7e15 the coordinates are spaced by 1: the unit cube cannot be
     * told apart from a point, a true reason to refuse it */
    const double beyond[3] = {-7e15, 0, 0};
    pfam_mesh m = pfamt_cube(3, 1.0);
    pfamt_affine(&m, 1.0, beyond);
    assert_check(&m, PFAM_EMESH, "degenerate", NULL);
    pfam_mesh_free(&m);
  }
  for (k = 0; k < 5; ++k) {
    const double zero[3] = {0, 0, 0};
    pfam_mesh m = pfamt_cube(3, 1.0);
    pfamt_affine(&m, scales[k], zero);
    assert_check(&m, PFAM_OK, NULL, NULL);
    pfamt_reverse(&m, 3, 7); /* part of one side: inconsistent */
    assert_check(&m, PFAM_EMESH, "inconsistent orientation", NULL);
    pfamt_reverse(&m, 3, 7);
    pfamt_reverse(&m, 0, m.nf);
    assert_check(&m, PFAM_EMESH, "inward", NULL);
    pfam_mesh_free(&m);
  }
}

/* Several bodies: each component closed and wound outward on its own. */
static void test_components(void **state)
{
  const double apart[3] = {3.0, 0.0, 0.0};
  pfam_mesh a = pfamt_ellipsoid(1, 1, 1, 2, 16, 12), b = pfamt_ellipsoid(1, 1, 1, 2, 16, 12);
  pfam_mesh m;
  (void)state;
  pfamt_affine(&b, 1.0, apart);
  m = pfamt_merge(&a, &b);
  assert_check(&m, PFAM_OK, NULL, NULL);
  pfamt_reverse(&m, a.nf, m.nf); /* the second body inward: m11 < 0 before */
  assert_check(&m, PFAM_EMESH, "component 2 (192 faces from face 193)", "inward");
  pfamt_reverse(&m, a.nf, m.nf);
  pfamt_reverse(&m, 0, a.nf);
  assert_check(&m, PFAM_EMESH, "component 1 (192 faces from face 1)", "inward");
  pfam_mesh_free(&m);
  {
    /* three bodies, the middle one a cube */
    pfam_mesh c = pfamt_cube(2, 1.0), t, u;
    const double there[3] = {-3.0, 0.0, 0.0};
    pfamt_affine(&c, 1.0, there);
    t = pfamt_merge(&a, &c);
    u = pfamt_merge(&t, &b);
    assert_check(&u, PFAM_OK, NULL, NULL);
    pfamt_reverse(&u, a.nf, a.nf + c.nf);
    assert_check(&u, PFAM_EMESH, "component 2 (24 faces from face 193)", "inward");
    pfam_mesh_free(&c);
    pfam_mesh_free(&t);
    pfam_mesh_free(&u);
  }
  pfam_mesh_free(&a);
  pfam_mesh_free(&b);
}

/* One closed surface inside another is not a body, in either order. */
static void test_nested(void **state)
{
  pfam_mesh big = pfamt_ellipsoid(2, 2, 2, 0, 16, 12),
            small = pfamt_ellipsoid(1, 0.5, 0.5, 1, 12, 8);
  pfam_mesh m;
  (void)state;
  m = pfamt_merge(&big, &small);
  assert_check(&m, PFAM_EMESH, "component 2 (from face 193) lies inside component 1", NULL);
  pfam_mesh_free(&m);
  m = pfamt_merge(&small, &big);
  assert_check(&m, PFAM_EMESH, "component 1 (from face 1) lies inside component 2", NULL);
  pfam_mesh_free(&m);
  /* inside a cube, off-centre, and the inner one wound inward (a cavity) */
  {
    pfam_mesh c = pfamt_cube(4, 10.0);
    const double off[3] = {2.0, -3.0, 1.0};
    pfamt_affine(&small, 1.0, off);
    m = pfamt_merge(&c, &small);
    assert_check(&m, PFAM_EMESH, "lies inside component 1", NULL);
    pfamt_reverse(&m, c.nf, m.nf);
    assert_check(&m, PFAM_EMESH, "component 2", "inward");
    pfam_mesh_free(&m);
    pfam_mesh_free(&c);
  }
  pfam_mesh_free(&big);
  pfam_mesh_free(&small);
}

/* Faces that cross: two overlapping bodies, bodies touching face to face, a
 * surface pushed through itself. */
static void test_crossing(void **state)
{
  pfam_mesh a = pfamt_ellipsoid(1, 1, 1, 0, 16, 12), b = pfamt_ellipsoid(1, 1, 1, 0, 16, 12);
  pfam_mesh m;
  const double overlap[3] = {1.2, 0.1, 0.0};
  (void)state;
  pfamt_affine(&b, 1.0, overlap);
  m = pfamt_merge(&a, &b);
  assert_check(&m, PFAM_EMESH, "cross", "components 1 and 2 overlap");
  {
    pfam_diag why = PFAMT_DIAG1;
    unsigned long fa = 0, fb = 0;
    assert_status(pfam_mesh_check(&m, &why),
                  PFAM_EMESH); /* the faces named are the crossing pair */
    assert_int_equal(sscanf(why.message, "faces %lu and %lu cross", &fa, &fb), 2);
    assert_true(fa >= 1 && fa <= a.nf && fb > a.nf && fb <= m.nf);
  }
  pfam_mesh_free(&m);
  {
    /* two cubes sharing a face, as separate parts */
    pfam_mesh c = pfamt_cube(2, 1.0), d = pfamt_cube(2, 1.0);
    const double next[3] = {1.0, 0.0, 0.0};
    pfamt_affine(&d, 1.0, next);
    m = pfamt_merge(&c, &d);
    assert_check(&m, PFAM_EMESH, "cross", "overlap");
    pfam_mesh_free(&m);
    pfam_mesh_free(&c);
    pfam_mesh_free(&d);
  }
  {
    /* the north pole pulled down into the body is still a body (a dimple);
     * pulled through the south pole, its fan crosses the southern faces */
    pfam_mesh e = pfamt_ellipsoid(1, 1, 1, 2, 12, 8);
    e.v[e.nv - 1][2] = -0.5;
    assert_check(&e, PFAM_OK, NULL, NULL);
    e.v[e.nv - 1][2] = -1.5;
    assert_check(&e, PFAM_EMESH, "cross", "intersects itself");
    pfam_mesh_free(&e);
  }
  {
    /* a small cube through the first face of a larger one, near a corner of
     * its first triangle: the crossing involves face 1 and nothing else */
    pfam_mesh c = pfamt_cube(1, 1.0), d = pfamt_cube(1, 0.1), u;
    const double poke[3] = {-0.5, -0.3, -0.3};
    pfamt_affine(&d, 1.0, poke);
    u = pfamt_merge(&c, &d);
    assert_check(&u, PFAM_EMESH, "faces 1 and", "components 1 and 2 overlap");
    pfam_mesh_free(&u);
    pfam_mesh_free(&c);
    pfam_mesh_free(&d);
  }
  {
    /* a cube with one vertex of its top pushed through the bottom: its four
     * quadrilaterals are no longer flat panels, and that is said first */
    pfam_mesh c = pfamt_cube(3, 1.0);
    size_t i, top = 0;
    for (i = 0; i < c.nv; ++i)
      if (c.v[i][2] > 0.4 && fabs(c.v[i][0]) < 0.3 && fabs(c.v[i][1]) < 0.3)
        top = i;
    c.v[top][2] = -0.9;
    assert_check(&c, PFAM_EMESH, "is not planar", "split it into triangles");
    pfam_mesh_free(&c);
  }
  pfam_mesh_free(&a);
  pfam_mesh_free(&b);
}

/* Faces that are not the flat panels the solver makes of them: a strongly
 * warped quadrilateral (a tetrahedron written as one quadrilateral and two
 * triangles: the check would see the tetrahedron and the solver a flat
 * square), a non-convex one; and two bodies that share only a vertex; and
 * an unwelded mesh, whose open edges come from duplicate vertices. */
static void test_panel_shapes(void **state)
{
  static const char tet[] = "v 0 0 0\nv 1 0 1\nv 1 1 0\nv 0 1 1\nf 3 2 1 4\nf 2 3 4\nf 1 2 4\n"
                            "v 100 0 0\nv 101 0 1\nv 101 1 0\nv 100 1 1\nf 7 6 5 8\nf 6 7 8\n"
                            "f 5 6 8\n";
  pfam_mesh m, c = pfamt_cube(2, 1.0);
  (void)state;
  assert_status(pfam_mesh_read_memory(tet, sizeof tet - 1, NULL, &pfamt_as_obj, &m, NULL, NULL),
                PFAM_OK);
  assert_check(&m, PFAM_EMESH, "face 1 (vertices 3 2 1 4) is not planar",
               "split it into triangles");
  pfam_mesh_free(&m);
  { /* a dart: the centre vertex of a face of the 2 x 2 cube pulled across a diagonal */
    m = pfamt_cube(2, 1.0);
    {
      const long a = m.f[0][0], b = m.f[0][2];
      double mid[3];
      int j;
      for (j = 0; j < 3; ++j) /* vertex 1 moved past the diagonal 0-2, in the plane */
        mid[j] = m.v[m.f[0][1]][j] + 1.6 * (0.5 * (m.v[a][j] + m.v[b][j]) - m.v[m.f[0][1]][j]);
      memcpy(m.v[m.f[0][1]], mid, sizeof mid);
    }
    assert_check(&m, PFAM_EMESH, "non-convex quadrilateral", NULL);
    pfam_mesh_free(&m);
  }
  { /* two cubes at a corner, sharing that one vertex */
    pfam_mesh b = pfamt_cube(1, 1.0), u;
    const double corner[3] = {1.0, 1.0, 1.0};
    size_t i, j;
    pfamt_affine(&b, 1.0, corner);
    u = pfamt_merge(&c, &b);
    for (i = c.nv; i < u.nv; ++i)
      for (j = 0; j < c.nv; ++j)
        if (memcmp(u.v[i], u.v[j], sizeof u.v[i]) == 0) {
          size_t f;
          int k;
          for (f = c.nf; f < u.nf; ++f)
            for (k = 0; k < 4; ++k)
              if (u.f[f][k] == (int32_t)i)
                u.f[f][k] = (int32_t)j;
        }
    assert_check(&u, PFAM_EMESH, "is shared by components 1 and 2", "not apart");
    pfam_mesh_free(&u);
    pfam_mesh_free(&b);
  }
  { /* every face with vertices of its own: open everywhere, and said why */
    pfam_mesh w;
    size_t i;
    int k;
    assert_status(pfam_mesh_alloc(4 * c.nf, c.nf, &w, NULL), PFAM_OK);
    for (i = 0; i < c.nf; ++i)
      for (k = 0; k < 4; ++k) {
        memcpy(w.v[4 * i + (size_t)k], c.v[c.f[i][k]], sizeof w.v[0]);
        w.f[i][k] = (int32_t)(4 * i + (size_t)k);
      }
    assert_check(&w, PFAM_EMESH,
                 "edge 1-2 is used by face 1 only: the mesh is not closed (vertices",
                 "weld duplicate vertices");
    pfam_mesh_free(&w);
  }
  { /* a small body beside a large one: small is not degenerate */
    pfam_mesh s = pfamt_ellipsoid(1e-6, 1e-6, 1e-6, 0, 16, 8), u;
    const double beside[3] = {3.0, 0.0, 0.0};
    pfamt_affine(&s, 1.0, beside);
    u = pfamt_merge(&c, &s);
    assert_check(&u, PFAM_OK, NULL, NULL);
    pfam_mesh_free(&u);
    pfam_mesh_free(&s);
  }
  pfam_mesh_free(&c);
}

/* A closed surface that encloses nothing: a flat "tetrahedron". */
static void test_flat_body(void **state)
{
  static const char txt[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0.25 0.25 0\n"
                            "f 1 2 4\nf 2 3 4\nf 3 1 4\nf 1 3 2\n";
  pfam_mesh m;
  (void)state;
  assert_status(pfam_mesh_read_memory(txt, sizeof txt - 1, NULL, &pfamt_as_obj, &m, NULL, NULL),
                PFAM_OK);
  assert_check(&m, PFAM_EMESH, "component 1", "encloses no volume");
  pfam_mesh_free(&m);
}

/* No false refusals: thin, fine, large and far meshes, and the canopies. */
static void test_valid_meshes(void **state)
{
  static const double thin[][3] = {{1.5, 0.5, 0.075}, {1, 1, 1e-3}, {1, 1e-4, 1}, {10, 1, 1}};
  const pfam_canopy canopies[3] = {pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611),
                                   pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0),
                                   pfamt_canopy(6.0, 1.0, 0.02, 3.0, 1.5)};
  size_t k;
  (void)state;
  for (k = 0; k < sizeof thin / sizeof thin[0]; ++k) {
    pfam_mesh m = pfamt_ellipsoid(thin[k][0], thin[k][1], thin[k][2], (int)k % 3, 48, 32);
    assert_check(&m, PFAM_OK, NULL, NULL);
    pfam_mesh_free(&m);
  }
  for (k = 0; k < 3; ++k) {
    pfam_mesh m;
    assert_status(pfamt_mesh_canopy(&canopies[k], NULL, 64, 64, 6, &m), PFAM_OK);
    assert_check(&m, PFAM_OK, NULL, NULL);
    pfam_mesh_free(&m);
  }
  {
    pfam_mesh m = pfamt_cube(1, 1.0); /* six quads: coplanar halves, neighbours at 90 degrees */
    assert_check(&m, PFAM_OK, NULL, NULL);
    pfam_mesh_free(&m);
    m = pfamt_cube(40, 2.0); /* 9600 faces */
    assert_check(&m, PFAM_OK, NULL, NULL);
    pfam_mesh_free(&m);
  }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_topology),     cmocka_unit_test(test_position_and_scale),
      cmocka_unit_test(test_components),   cmocka_unit_test(test_nested),
      cmocka_unit_test(test_crossing),     cmocka_unit_test(test_flat_body),
      cmocka_unit_test(test_panel_shapes), cmocka_unit_test(test_valid_meshes),
  };
  return cmocka_run_group_tests_name("mesh_check", tests, NULL, NULL);
}
