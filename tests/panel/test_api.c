/*
 * test_api.c: the panel module's 1.0 API as a caller meets it: the diag's
 * field and words for the main refusals (numbered from 0 or from 1), the
 * versioned structs' size rule, units and the read options' scale, the
 * read info, the binary STL writer, the engines, and the canopy mesh
 * options.
 *
 * Reference values: the FNV-1a hashes below are of the meshes and matrices
 * that parafoil_am made before 1.0 (main at fe4c262, through
 * pfam_mesh_canopy_section, pfam_mesh_ellipsoid and pfam_panel_solve with
 * method x solver), so that the 1.0 calls are shown to make them bit for
 * bit (tolerance 0).
 *
 * argv[1]: a scratch directory.
 */
#include <errno.h>
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mesh_support.h"
#include "pfam_test.h"

static const char *scratch = ".";

/* ---- helpers ------------------------------------------------------------- */

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
  const unsigned char *b = (const unsigned char *)p;
  size_t i;
  for (i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ULL;
  }
  return h;
}

/* the vertices' bytes, then each face's four indices as int32 (-1 for a
 * triangle's fourth) */
static uint64_t mesh_hash(const pfam_mesh *m)
{
  uint64_t h = fnv(1469598103934665603ULL, m->v, m->nv * sizeof m->v[0]);
  size_t i;
  int k;
  for (i = 0; i < m->nf; ++i)
    for (k = 0; k < 4; ++k) {
      const int32_t x = m->f[i][k] < 0 ? -1 : m->f[i][k];
      h = fnv(h, &x, sizeof x);
    }
  return h;
}

static uint64_t mat_hash(const pfam_mat6 *A)
{
  return fnv(1469598103934665603ULL, A, sizeof *A);
}

static pfam_diag diag_base(int base)
{
  pfam_diag d;
  memset(&d, 0, sizeof d);
  d.index_base = base;
  return d;
}

static pfam_canopy paper_wing(void)
{
  return pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
}

/* ---- the diag ------------------------------------------------------------ */

/* A check refusal names the face and component from the diag's base; the
 * diag is untouched on success. */
static void test_check_numbering(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  pfam_diag d0 = diag_base(0), d1 = diag_base(1), keep;
  (void)state;
  pfamt_fill(&keep, sizeof keep);
  assert_status(pfam_mesh_check(&m, &keep), PFAM_OK);
  assert_untouched(&keep);
  m.f[7][2] = (int32_t)m.nv; /* out of range: face 7 from 0, face 8 from 1 */
  assert_status(pfam_mesh_check(&m, &d0), PFAM_EMESH);
  assert_diag(&d0, PFAM_EMESH, "mesh", "face 7 refers to vertex 26, but there are 26");
  assert_status(pfam_mesh_check(&m, &d1), PFAM_EMESH);
  assert_diag(&d1, PFAM_EMESH, "mesh", "face 8 refers to vertex 27, but there are 26");
  assert_status(pfam_mesh_check(&m, NULL), PFAM_EMESH);
  m.f[7][2] = m.f[7][1];
  m.f[7][2] = m.f[6][2];
  pfam_mesh_free(&m);
  m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  pfamt_reverse(&m, 0, m.nf);
  d0 = diag_base(0);
  d1 = diag_base(1);
  assert_status(pfam_mesh_check(&m, &d0), PFAM_EMESH);
  assert_diag(&d0, PFAM_EMESH, "mesh", "component 0 (32 faces from face 0) is wound inward");
  assert_status(pfam_mesh_check(&m, &d1), PFAM_EMESH);
  assert_diag(&d1, PFAM_EMESH, "mesh", "component 1 (32 faces from face 1) is wound inward");
  { /* the solver's refusal of the same mesh is the check's, through the same diag */
    const double zero[3] = {0, 0, 0};
    pfam_panel_result r = pfamt_result();
    pfam_diag ds = diag_base(1);
    assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &r, &ds), PFAM_EMESH);
    assert_string_equal(ds.message, d1.message);
    assert_string_equal(ds.field, "mesh");
  }
  pfam_mesh_free(&m);
}

/* A reader names the line (from 1 whatever the base) and the argument the
 * bytes came through. */
static void test_reader_line(void **state)
{
  static const char txt[] = "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n";
  char path[4096];
  pfam_mesh m;
  pfam_diag d = diag_base(0);
  FILE *f;
  (void)state;
  pfamt_fill(&m, sizeof m);
  assert_status(pfam_mesh_read_memory(txt, sizeof txt - 1, "mem", NULL, &m, NULL, &d), PFAM_EMESH);
  assert_diag(&d, PFAM_EMESH, "data", "line 3: a vertex needs three numbers, got 'zero'");
  assert_untouched(&m);
  snprintf(path, sizeof path, "%s/api-line.obj", scratch);
  f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(txt, 1, sizeof txt - 1, f), sizeof txt - 1);
  assert_int_equal(fclose(f), 0);
  d = diag_base(1);
  assert_status(pfam_mesh_read_file(path, NULL, &m, NULL, &d), PFAM_EMESH);
  assert_diag(&d, PFAM_EMESH, "path", "line 3: a vertex needs three numbers, got 'zero'");
  f = fopen(path, "rb");
  assert_non_null(f);
  d = diag_base(0);
  assert_status(pfam_mesh_read_stream(f, "the pipe", NULL, &m, NULL, &d), PFAM_EMESH);
  assert_diag(&d, PFAM_EMESH, "stream", "line 3:");
  fclose(f);
  assert_untouched(&m);
  d = diag_base(0);
  assert_status(pfam_mesh_read_file(scratch, NULL, &m, NULL, &d), PFAM_EIO);
  assert_diag(&d, PFAM_EIO, "path", "it is a directory");
  d = diag_base(0);
  assert_status(pfam_mesh_read_memory(NULL, 0, NULL, NULL, &m, NULL, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "data", NULL);
}

/* A bad option or argument is named by its member. */
static void test_bad_member(void **state)
{
  const double zero[3] = {0, 0, 0};
  const pfam_canopy c = paper_wing();
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4), out;
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r = pfamt_result();
  pfam_mesh_read_options ro;
  pfam_canopy_mesh_options co;
  pfam_diag d = diag_base(0);
  (void)state;
  o.tolerance = 2.0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.tolerance", "the tolerance 2 is not in (0, 1e-3]");
  o = pfamt_panel_defaults();
  assert_status(pfam_panel_solve(&m, zero, -1.0, &o, &r, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "rho", "the density -1 is not positive");
  o.engine = (pfam_panel_engine)9;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "options.engine", "unknown engine 9");
  o = pfamt_panel_defaults();
  o.max_iterations = 0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.max_iterations", "max_iterations 0 is not in [1, 10^6]");

  assert_status(pfam_mesh_read_options_init(&ro, sizeof ro, NULL), PFAM_OK);
  ro.scale = -2.0;
  assert_status(pfam_mesh_read_memory("v", 1, NULL, &ro, &out, NULL, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.scale", "scale = -2 is not positive");
  ro.scale = PFAMT_NAN;
  assert_status(pfam_mesh_read_memory("v", 1, NULL, &ro, &out, NULL, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "options.scale", NULL);
  ro.scale = 1.0;
  ro.format = (pfam_mesh_format)7;
  assert_status(pfam_mesh_read_memory("v", 1, NULL, &ro, &out, NULL, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "options.format", "7 is not PFAM_MESH_AUTO");

  assert_status(pfam_canopy_mesh_options_init(&co, sizeof co, NULL), PFAM_OK);
  co.panels = 0;
  co.n_around = 15;
  assert_status(pfam_mesh_canopy(&c, &co, &out, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.n_around", "n_around = 15 is not even in [8, 4096]");
  co.n_around = 16;
  co.section.camber = 0.5;
  assert_status(pfam_mesh_canopy(&c, &co, &out, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "section.camber", "camber = 0.5 is not in [0, 0.2]");
  { /* the canopy's own failure, in the order of status.h before the section's EDOM */
    pfam_canopy nan_c = c;
    nan_c.chord = PFAMT_NAN;
    assert_status(pfam_mesh_canopy(&nan_c, &co, &out, &d), PFAM_ENONFINITE);
    assert_diag(&d, PFAM_ENONFINITE, "chord", NULL);
  }
  co.section.camber = 0.0;
  co.n_tip = 0;
  assert_status(pfam_mesh_canopy(&c, &co, &out, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.n_tip", "n_tip = 0 is not in [1, 256]");
  {
    pfam_section s;
    assert_status(pfam_section_parse("naca4:24x2", &s, NULL, &d), PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "section", "naca4:24x2 is not naca4: and four digits");
    assert_status(pfam_section_parse("naca4:2400", &s, NULL, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "section", "naca4:2400 has no thickness");
  }
  {
    const double ax[3] = {1.0, -1.0, 1.0};
    assert_status(pfam_mesh_ellipsoid(ax, 0, 8, 4, &out, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "semi_axes", "semi_axes[1] = -1 is not positive");
  }
  {
    pfam_mat6 A1, A2, R;
    memset(&A1, 0, sizeof A1);
    memset(&A2, 0, sizeof A2);
    assert_status(pfam_panel_richardson(&A1, 100.0, &A2, 120.0, 1.0, &R, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "n1", "n1 = 100 is above 2/3 of n2 = 120");
  }
  pfam_mesh_free(&m);
}

/* ---- versioned structs ----------------------------------------------------- */

/* Smaller than 1.0's: refused; larger with the bytes beyond 1.0's zero:
 * taken; larger with a byte beyond set: refused. The result is written to
 * 1.0's size exactly. */
static void test_versioned(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4), out;
  struct {
    pfam_panel_options o;
    unsigned char tail[24];
  } big;
  struct {
    pfam_panel_result r;
    unsigned char tail[24];
  } bigr;
  pfam_panel_options o;
  pfam_panel_result r = pfamt_result(), ref = pfamt_result();
  pfam_diag d = diag_base(0);
  size_t i;
  (void)state;
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &ref, NULL), PFAM_OK);

  /* options */
  assert_status(pfam_panel_options_init(&o, sizeof o - 1, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "size", "smaller than this version's struct");
  assert_status(pfam_panel_options_init(&big.o, sizeof big, NULL), PFAM_OK);
  assert_int_equal(big.o.size, sizeof big);
  for (i = 0; i < sizeof big.tail; ++i)
    assert_int_equal(big.tail[i], 0);
  assert_status(pfam_panel_solve(&m, zero, 1.0, &big.o, &r, &d), PFAM_OK);
  assert_memory_equal(&r.A, &ref.A, sizeof r.A);
  big.tail[5] = 1;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &big.o, &r, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "options.size", "are not all zero");
  o = pfamt_panel_defaults();
  o.size = sizeof o - 8;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "options.size", "smaller than this version's struct");

  /* the result */
  assert_status(pfam_panel_result_init(&bigr.r, sizeof bigr, NULL), PFAM_OK);
  pfamt_fill(bigr.tail, sizeof bigr.tail);
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &bigr.r, NULL), PFAM_OK);
  assert_true(pfamt_is_sentinel(bigr.tail, sizeof bigr.tail)); /* 1.0's size exactly */
  assert_int_equal(bigr.r.size, sizeof bigr);
  assert_memory_equal(&bigr.r.A, &ref.A, sizeof ref.A);
  assert_int_equal(bigr.r.panels, m.nf);
  r = pfamt_result();
  r.size = sizeof r - 1;
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &r, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "out.size", NULL);
  assert_status(pfam_panel_result_init(&r, 4, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "size", NULL);

  /* read options and info */
  {
    struct {
      pfam_mesh_read_options o;
      unsigned char tail[8];
    } bro;
    pfam_mesh_read_info info;
    static const char tet[] =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
    assert_status(pfam_mesh_read_options_init(&bro.o, sizeof bro, NULL), PFAM_OK);
    assert_status(pfam_mesh_read_memory(tet, sizeof tet - 1, NULL, &bro.o, &out, NULL, &d),
                  PFAM_OK);
    pfam_mesh_free(&out);
    bro.tail[0] = 3;
    assert_status(pfam_mesh_read_memory(tet, sizeof tet - 1, NULL, &bro.o, &out, NULL, &d),
                  PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "options.size", NULL);
    bro.o.size = 8;
    assert_status(pfam_mesh_read_memory(tet, sizeof tet - 1, NULL, &bro.o, &out, NULL, &d),
                  PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "options.size", NULL);
    info.size = 8;
    assert_status(pfam_mesh_read_memory(tet, sizeof tet - 1, NULL, NULL, &out, &info, &d),
                  PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "info.size", NULL);
  }

  /* canopy mesh options */
  {
    const pfam_canopy c = paper_wing();
    struct {
      pfam_canopy_mesh_options o;
      unsigned char tail[8];
    } bco;
    assert_status(pfam_canopy_mesh_options_init(&bco.o, sizeof bco, NULL), PFAM_OK);
    bco.o.panels = 200;
    assert_status(pfam_mesh_canopy(&c, &bco.o, &out, &d), PFAM_OK);
    pfam_mesh_free(&out);
    bco.tail[7] = 1;
    assert_status(pfam_mesh_canopy(&c, &bco.o, &out, &d), PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "options.size", NULL);
    bco.o.size = sizeof bco.o - 1;
    assert_status(pfam_mesh_canopy(&c, &bco.o, &out, &d), PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "options.size", NULL);
  }
  pfam_mesh_free(&m);
}

/* ---- files ---------------------------------------------------------------- */

static void test_length_unit(void **state)
{
  static const char *names[5] = {"m", "cm", "mm", "in", "ft"};
  static const double want[5] = {1.0, 0.01, 0.001, 0.0254, 0.3048}; /* exact by definition */
  pfam_diag d = diag_base(0);
  double x;
  int k;
  (void)state;
  for (k = 0; k < 5; ++k) {
    assert_status(pfam_length_unit(names[k], &x, NULL), PFAM_OK);
    assert_true(x == want[k]);
  }
  x = 42.0;
  assert_status(pfam_length_unit("furlong", &x, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "name", "furlong is not m, cm, mm, in or ft");
  assert_true(x == 42.0);
  assert_status(pfam_length_unit("MM", &x, &d), PFAM_EINVAL);
  assert_status(pfam_length_unit(NULL, &x, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "name", NULL);
  assert_status(pfam_length_unit("m", NULL, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "metres", NULL);
}

/* A mesh in millimetres read in metres is the millimetre file's numbers
 * times 0.001, each rounded once; OBJ and STL alike. The info says what
 * was read. */
static void test_scale_and_info(void **state)
{
  pfam_mesh e = pfamt_ellipsoid(300.0, 200.0, 100.0, 0, 16, 8), mm, me, sm, se;
  pfam_mesh_read_options o;
  pfam_mesh_read_info info;
  char obj[4096], stl[4096];
  pfam_diag d = diag_base(0);
  size_t i;
  int j;
  (void)state;
  snprintf(obj, sizeof obj, "%s/api-mm.obj", scratch);
  snprintf(stl, sizeof stl, "%s/api-mm.stl", scratch);
  assert_status(pfam_mesh_write_file(&e, obj, PFAM_MESH_AUTO, &d), PFAM_OK);
  assert_status(pfam_mesh_write_file(&e, stl, PFAM_MESH_AUTO, &d), PFAM_OK);
  assert_status(pfam_mesh_read_options_init(&o, sizeof o, NULL), PFAM_OK);
  info.size = sizeof info;
  assert_status(pfam_mesh_read_file(obj, &o, &mm, &info, &d), PFAM_OK);
  assert_int_equal(info.format, PFAM_MESH_OBJ);
  assert_int_equal(info.dropped, 0);
  assert_string_equal(info.note, "");
  assert_status(pfam_length_unit("mm", &o.scale, NULL), PFAM_OK);
  assert_status(pfam_mesh_read_file(obj, &o, &me, &info, &d), PFAM_OK);
  assert_int_equal(me.nv, mm.nv);
  for (i = 0; i < mm.nv; ++i)
    for (j = 0; j < 3; ++j)
      assert_true(me.v[i][j] == mm.v[i][j] * 0.001);
  assert_memory_equal(me.f, mm.f, mm.nf * sizeof mm.f[0]);
  o.scale = 1.0;
  assert_status(pfam_mesh_read_file(stl, &o, &sm, &info, &d), PFAM_OK);
  assert_int_equal(info.format, PFAM_MESH_STL);
  assert_int_equal(info.dropped, 0);
  o.scale = 0.001;
  assert_status(pfam_mesh_read_file(stl, &o, &se, &info, &d), PFAM_OK);
  assert_int_equal(se.nv, sm.nv);
  for (i = 0; i < sm.nv; ++i)
    for (j = 0; j < 3; ++j)
      assert_true(se.v[i][j] == sm.v[i][j] * 0.001);
  /* a scale that overflows a coordinate */
  o.scale = 1e307;
  pfamt_fill(&info, sizeof info);
  info.size = sizeof info;
  assert_status(pfam_mesh_read_file(obj, &o, &se, &info, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.scale", "times the scale 1e+307 overflows");
  assert_true(pfamt_is_sentinel(info.note, sizeof info.note)); /* written on success only */
  pfam_mesh_free(&e);
  pfam_mesh_free(&mm);
  pfam_mesh_free(&me);
  pfam_mesh_free(&sm);
  pfam_mesh_free(&se);
}

/* The triangles of face f as pfam_mesh_check() splits a quadrilateral:
 * along its shorter diagonal, a tie to the diagonal of the smaller index. */
static int split(const pfam_mesh *m, const int32_t *f, int32_t t[2][3])
{
  double d02 = 0.0, d13 = 0.0;
  int s, k;
  if (f[3] < 0) {
    memcpy(t[0], f, 3 * sizeof *f);
    return 1;
  }
  for (k = 0; k < 3; ++k) {
    d02 += (m->v[f[2]][k] - m->v[f[0]][k]) * (m->v[f[2]][k] - m->v[f[0]][k]);
    d13 += (m->v[f[3]][k] - m->v[f[1]][k]) * (m->v[f[3]][k] - m->v[f[1]][k]);
  }
  s = d13 < d02 || (d13 == d02 && (f[1] < f[3] ? f[1] : f[3]) < (f[0] < f[2] ? f[0] : f[2]));
  t[0][0] = f[s];
  t[0][1] = f[s + 1];
  t[0][2] = f[s + 2];
  t[1][0] = f[s];
  t[1][1] = f[s + 2];
  t[1][2] = f[(s + 3) % 4];
  return 2;
}

/* Binary STL written and read back: the same vertices to float32, the
 * quadrilaterals as the triangles of the check's split, in order; the file
 * is 84 + 50 n bytes and does not begin with "solid". Refusals write
 * nothing. */
static void test_stl_writer(void **state)
{
  pfam_mesh e = pfamt_ellipsoid(1.0, 0.6, 0.3, 0, 16, 8), back;
  char path[4096], bad[4096];
  pfam_diag d = diag_base(0);
  size_t i, nt = 0, k;
  int32_t *map;
  struct stat sb;
  FILE *f;
  char head[6] = "";
  (void)state;
  for (i = 0; i < e.nf; ++i)
    nt += e.f[i][3] < 0 ? 1 : 2;
  snprintf(path, sizeof path, "%s/api-written.STL", scratch); /* AUTO: STL in any case */
  assert_status(pfam_mesh_write_file(&e, path, PFAM_MESH_AUTO, &d), PFAM_OK);
  assert_int_equal(stat(path, &sb), 0);
  assert_int_equal((size_t)sb.st_size, 84 + 50 * nt);
  f = fopen(path, "rb");
  assert_non_null(f);
  assert_int_equal(fread(head, 1, 5, f), 5);
  fclose(f);
  assert_true(strncmp(head, "solid", 5) != 0);
  assert_status(pfam_mesh_read_file(path, NULL, &back, NULL, &d), PFAM_OK);
  assert_int_equal(back.nv, e.nv);
  assert_int_equal(back.nf, nt);
  map = malloc(back.nv * sizeof *map);
  assert_non_null(map);
  for (i = 0; i < back.nv; ++i) { /* each vertex read is one of e's to float32 */
    size_t j;
    map[i] = -1;
    for (j = 0; j < e.nv; ++j)
      if (back.v[i][0] == (double)(float)e.v[j][0] && back.v[i][1] == (double)(float)e.v[j][1] &&
          back.v[i][2] == (double)(float)e.v[j][2])
        map[i] = (int32_t)j;
    assert_true(map[i] >= 0);
  }
  for (i = 0, k = 0; i < e.nf; ++i) {
    int32_t t[2][3];
    const int n = split(&e, e.f[i], t);
    int a;
    for (a = 0; a < n; ++a, ++k) {
      assert_int_equal(map[back.f[k][0]], t[a][0]);
      assert_int_equal(map[back.f[k][1]], t[a][1]);
      assert_int_equal(map[back.f[k][2]], t[a][2]);
      assert_true(back.f[k][3] < 0);
    }
  }
  assert_status(pfam_mesh_check(&back, NULL), PFAM_OK);
  free(map);
  pfam_mesh_free(&back);
  /* the stream, STL named */
  f = tmpfile();
  assert_non_null(f);
  assert_status(pfam_mesh_write_stream(&e, f, PFAM_MESH_STL, &d), PFAM_OK);
  rewind(f);
  assert_status(pfam_mesh_read_stream(f, NULL, &pfamt_as_stl, &back, NULL, &d), PFAM_OK);
  assert_int_equal(back.nf, nt);
  pfam_mesh_free(&back);
  fclose(f);
  /* refusals: nothing written */
  snprintf(bad, sizeof bad, "%s/api-refused.stl", scratch);
  (void)remove(bad);
  assert_status(pfam_mesh_write_file(&e, bad, (pfam_mesh_format)5, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "format", NULL);
  e.f[3][1] = (int32_t)e.nv + 2;
  d = diag_base(1);
  assert_status(pfam_mesh_write_file(&e, bad, PFAM_MESH_STL, &d), PFAM_EMESH);
  assert_diag(&d, PFAM_EMESH, "mesh", "face 4 refers to vertex 117, but there are 114");
  e.f[3][1] = e.f[3][0] + 1;
  e.f[3][1] = e.f[2][1];
  pfam_mesh_free(&e);
  e = pfamt_ellipsoid(1.0, 0.6, 0.3, 0, 16, 8);
  e.v[5][2] = 1e39; /* beyond float32 */
  d = diag_base(0);
  assert_status(pfam_mesh_write_file(&e, bad, PFAM_MESH_AUTO, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "mesh", "vertex 5's coordinate 1e+39 is beyond float32's range");
  assert_int_equal(stat(bad, &sb), -1);
  /* the system's words for a file that cannot be written */
  snprintf(bad, sizeof bad, "%s/no-such-folder/out.obj", scratch);
  assert_status(pfam_mesh_write_file(&e, bad, PFAM_MESH_OBJ, &d), PFAM_EIO);
  assert_diag(&d, PFAM_EIO, "path", strerror(ENOENT));
  assert_non_null(strstr(d.message, "cannot write"));
  assert_non_null(strstr(d.message, "out.obj"));
  pfam_mesh_free(&e);
}

/* ---- engines ----------------------------------------------------------------- */

/* Each engine gives the matrix of the method x solver it replaces, bit for
 * bit (hashes of the pre-1.0 library, tolerance 0); AUTO picks dense GMRES
 * below PFAM_PANEL_FAST_FROM unknowns and the fast engine from there, and
 * the result says which ran. */
static void test_engines(void **state)
{
  static const struct {
    pfam_panel_engine engine;
    uint64_t hash;
  } want[3] = {{PFAM_ENGINE_DENSE_GMRES, 0x160d02e72e5af5e0ULL},
               {PFAM_ENGINE_DENSE_LU, 0xeb091e81cb4fa171ULL},
               {PFAM_ENGINE_FAST, 0x0a27f50b697bea79ULL}};
  const double ref[3] = {0.1, 0.2, -0.3};
  pfam_mesh e = pfamt_ellipsoid(3, 2, 1, 0, 24, 12), big = pfamt_ellipsoid(3, 2, 1, 0, 64, 32);
  pfam_panel_options o;
  pfam_panel_result r = pfamt_result(), ra = pfamt_result();
  int k;
  (void)state;
  for (k = 0; k < 3; ++k) {
    o = pfamt_panel_defaults();
    o.engine = want[k].engine;
    if (o.engine == PFAM_ENGINE_FAST) {
      o.threads = 2;
      o.exact_diameters = 7.0;
    }
    assert_status(pfam_panel_solve(&e, ref, 1.225, &o, &r, NULL), PFAM_OK);
    assert_int_equal(r.engine, want[k].engine);
    assert_true(mat_hash(&r.A) == want[k].hash);
  }
  o = pfamt_panel_defaults(); /* AUTO, 288 unknowns: dense GMRES */
  assert_status(pfam_panel_solve(&e, ref, 1.225, &o, &ra, NULL), PFAM_OK);
  assert_int_equal(ra.engine, PFAM_ENGINE_DENSE_GMRES);
  assert_true(mat_hash(&ra.A) == want[0].hash);
  o.threads = 2; /* AUTO, 2048 unknowns: fast; 1024 with the plane: dense GMRES */
  assert_status(pfam_panel_solve(&big, ref, 1.225, &o, &ra, NULL), PFAM_OK);
  assert_int_equal(ra.engine, PFAM_ENGINE_FAST);
  assert_true(mat_hash(&ra.A) == 0xf6878d9a5fcbc59fULL);
  o.symmetry = 1;
  assert_status(pfam_panel_solve(&big, ref, 1.225, &o, &ra, NULL), PFAM_OK);
  assert_int_equal(ra.engine, PFAM_ENGINE_DENSE_GMRES);
  assert_true(mat_hash(&ra.A) == 0x690bafbc8d1cb624ULL);
  pfam_mesh_free(&e);
  pfam_mesh_free(&big);
}

/* ---- canopy mesh options ---------------------------------------------------- */

/* panels = 1920 (the default) gives 40, 40, 4; explicit counts; every
 * section through the options makes pfam_mesh_canopy_section's mesh bit for
 * bit (hashes of the pre-1.0 library). */
static void test_canopy_options(void **state)
{
  static const struct {
    const char *spec;
    uint64_t h40, h16;
  } want[4] = {{"ellipse", 0x72d9cc2d69785da0ULL, 0x8f0d9618e7daf0c6ULL},
               {"naca4:2412", 0xf6471eae54fdee16ULL, 0xc03e003fa2eda496ULL},
               {"naca4:0012", 0xcff28fa1677be2b6ULL, 0x444ef16dd1b81585ULL},
               {"clarky", 0x7a303e2758899144ULL, 0x82d078ae00c53d40ULL}};
  const pfam_canopy c = paper_wing();
  pfam_canopy_mesh_options o;
  pfam_mesh m, n;
  pfam_diag d = diag_base(0);
  int k;
  (void)state;
  assert_status(pfam_canopy_mesh_options_init(&o, sizeof o, NULL), PFAM_OK);
  assert_int_equal(o.panels, 1920);
  assert_int_equal(o.section.kind, PFAM_SECTION_ELLIPSE);
  assert_status(pfam_mesh_canopy(&c, &o, &m, NULL), PFAM_OK);
  assert_int_equal(m.nf, 40 * 40 + 2 * 4 * 40); /* 40 around, 40 along, 4 rings */
  assert_true(mesh_hash(&m) == want[0].h40);
  assert_status(pfam_mesh_canopy(&c, NULL, &n, NULL), PFAM_OK); /* NULL: the defaults */
  assert_true(mesh_hash(&n) == want[0].h40);
  pfam_mesh_free(&n);
  o.panels = 0; /* the explicit counts, 40/40/4 by default */
  assert_status(pfam_mesh_canopy(&c, &o, &n, NULL), PFAM_OK);
  assert_true(mesh_hash(&n) == mesh_hash(&m));
  pfam_mesh_free(&n);
  pfam_mesh_free(&m);
  for (k = 0; k < 4; ++k) {
    assert_status(pfam_canopy_mesh_options_init(&o, sizeof o, NULL), PFAM_OK);
    assert_status(pfam_section_parse(want[k].spec, &o.section, NULL, NULL), PFAM_OK);
    assert_status(pfam_mesh_canopy(&c, &o, &m, NULL), PFAM_OK);
    assert_true(mesh_hash(&m) == want[k].h40);
    pfam_mesh_free(&m);
    o.panels = 0;
    o.n_around = 16;
    o.n_span = 12;
    o.n_tip = 2;
    assert_status(pfam_mesh_canopy(&c, &o, &m, NULL), PFAM_OK);
    assert_int_equal(m.nf, 16 * 12 + 2 * 2 * 16);
    assert_true(mesh_hash(&m) == want[k].h16);
    pfam_mesh_free(&m);
  }
  /* few panels: at least 8 around, 1 ring; 480: 20, 20, 2 */
  assert_status(pfam_canopy_mesh_options_init(&o, sizeof o, NULL), PFAM_OK);
  o.panels = 10;
  assert_status(pfam_mesh_canopy(&c, &o, &m, NULL), PFAM_OK);
  assert_int_equal(m.nf, 8 * 8 + 2 * 1 * 8);
  pfam_mesh_free(&m);
  o.panels = 480;
  assert_status(pfam_mesh_canopy(&c, &o, &m, NULL), PFAM_OK);
  assert_int_equal(m.nf, 20 * 20 + 2 * 2 * 20);
  pfam_mesh_free(&m);
  o.panels = 100000000; /* 18258 around: beyond 4096 */
  assert_status(pfam_mesh_canopy(&c, &o, &m, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "options.panels", "panels = 100000000 asks for");
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_check_numbering), cmocka_unit_test(test_reader_line),
      cmocka_unit_test(test_bad_member),      cmocka_unit_test(test_versioned),
      cmocka_unit_test(test_length_unit),     cmocka_unit_test(test_scale_and_info),
      cmocka_unit_test(test_stl_writer),      cmocka_unit_test(test_engines),
      cmocka_unit_test(test_canopy_options),
  };
  if (argc > 1)
    scratch = argv[1];
  return cmocka_run_group_tests(tests, NULL, NULL);
}
