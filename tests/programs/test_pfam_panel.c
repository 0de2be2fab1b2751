/*
 * test_pfam_panel.c: pfam-panel, run as a user would run it.
 * argv[1]: pfam-panel, argv[2]: a scratch directory.
 * Also: output that cannot be written (stdout, --write-mesh on a full disk,
 * in a missing folder, onto a directory) gives exit status 1 and leaves no
 * partial file, and edge values of every numeric flag give a clear status.
 * The csv and sdf formats hold the numbers of the json one, bit for bit (sdf
 * turned into Gazebo's link frame: T A T^T, T = diag(1, -1, -1, 1, -1, -1),
 * computed here), and a mesh turned 180 degrees about x and solved again
 * gives that same element with --mesh-axes flu. --mesh reads OBJ and STL
 * (binary and ASCII) by their content. --section and its thickness rule.
 * A value or a mesh the library refuses is reported in the library's line
 * (pfam_diag_format), which the tests pin, the mesh's faces and vertices
 * numbered from 1. --engine and its two-word aliases --method and --solver;
 * --richardson's coarse mesh.
 */
#ifndef _POSIX_C_SOURCE
#  define _POSIX_C_SOURCE 200809L /* dirent, mkdir */
#endif
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "pfam_test.h"

static const char *prog, *dir;
static char out[1 << 16], err[1 << 16];

/* The progress lines a run longer than a second writes to stderr
 * ("pfam-panel: solve  20% (1.5 s)"), removed: on a slow or instrumented
 * build they come and go, the rest of stderr does not. */
static void drop_progress(char *text)
{
  char *line = text;
  while (*line != '\0') {
    char *eol = strchr(line, '\n');
    char *end = eol != NULL ? eol + 1 : line + strlen(line);
    const char *pct = strstr(line, "% (");
    const int progress = strncmp(line, "pfam-panel: ", 12) == 0 && pct != NULL && pct < end &&
                         end - line > 16 && strncmp(end - 4, " s)\n", 4) == 0;
    if (progress)
      memmove(line, end, strlen(end) + 1);
    else
      line = end;
  }
}

static int run(const char *args)
{
  const int st = pfamt_run(prog, args, dir, "pfam-panel", out, sizeof out, err, sizeof err);
  drop_progress(err);
  return st;
}

/* pfam_strerror's words, as pfam_diag_format ends the library's line */
#define EINVAL_WORDS " (NULL pointer or unknown enum value)"
#define ENONFINITE_WORDS " (NaN or infinite input)"
#define EDOM_WORDS " (finite input outside the model's domain)"
#define EMESH_WORDS " (malformed, open, misoriented or degenerate mesh)"
#define EIO_WORDS " (file cannot be read or written)"
#define ECONVERGE_WORDS " (iterative solver did not converge)"

/* A run refused: exit status, nothing on stdout, and stderr exactly line. */
static void expect(const char *args, int status, const char *line)
{
  const int st = run(args);
  if (st != status || strcmp(err, line) != 0 || out[0] != '\0') {
    print_error("'%s': exit status %d, want %d; stderr\n%swant\n%s", args, st, status, err, line);
    fail();
  }
}

/* ---- csv and sdf ------------------------------------------------------- */

/* The entry names of SDFormat's <fluid_added_mass> (sdf/1.10/inertial.sdf):
 * the upper triangle, row by row, in the order x y z p q r. */
static const char *const sdf_names[21] = {"xx", "xy", "xz", "xp", "xq", "xr", "yy",
                                          "yz", "yp", "yq", "yr", "zz", "zp", "zq",
                                          "zr", "pp", "pq", "pr", "qq", "qr", "rr"};

/* The matrix of a document of comments (no "--" inside) and one
 * <fluid_added_mass> element whose leaves are exactly sdf_names[], in
 * order, each tag closed by its own name around one number; fails the test
 * otherwise. */
static void sdf_matrix(const char *s, pfam_mat6 *L)
{
  const char *p = s;
  int i, j;
  for (;;) {
    while (*p == ' ' || *p == '\n')
      ++p;
    if (strncmp(p, "<!--", 4) != 0)
      break;
    p = strstr(p + 4, "--");
    assert_non_null(p);
    assert_true(p[2] == '>');
    p += 3;
  }
  assert_true(strncmp(p, "<fluid_added_mass>\n", 19) == 0);
  p += 19;
  for (i = 0; i < 6; ++i)
    for (j = i; j < 6; ++j) {
      const char *name = sdf_names[i * 6 - i * (i - 1) / 2 + (j - i)];
      char open[8], close[8], *end;
      snprintf(open, sizeof open, "  <%s>", name);
      snprintf(close, sizeof close, "</%s>\n", name);
      assert_true(strncmp(p, open, 6) == 0);
      L->m[i][j] = L->m[j][i] = strtod(p + 6, &end);
      assert_true(end != p + 6);
      assert_true(strncmp(end, close, 6) == 0);
      p = end + 6;
    }
  assert_string_equal(p, "</fluid_added_mass>\n");
}

/* T A T^T, the matrix product, T = diag(1, -1, -1, 1, -1, -1): v, w, q and
 * r point the other way in the link frame (x forward, y left, z up). */
static void link_frame(const pfam_mat6 *A, pfam_mat6 *L)
{
  pfam_mat6 T, TA, Tt;
  int i;
  memset(&T, 0, sizeof T);
  for (i = 0; i < 6; ++i)
    T.m[i][i] = (i == 1 || i == 2 || i == 4 || i == 5) ? -1.0 : 1.0;
  pfamt_mat6_mul(&T, A, &TA);
  pfamt_mat6_transpose(&T, &Tt);
  pfamt_mat6_mul(&TA, &Tt, L);
}

/* The header pfam-panel's csv must have */
static const char *csv_header(void)
{
  static char h[1024];
  int i, j;
  snprintf(h, sizeof h, "%s", "source,panels,richardson,density,ref_x,ref_y,ref_z,a_pc,a_rc");
  for (i = 1; i <= 6; ++i)
    for (j = 1; j <= 6; ++j)
      snprintf(h + strlen(h), sizeof h - strlen(h), ",A%d%d", i, j);
  strcat(h, ",air_volume,air_mass,air_x,air_y,air_z,length_unit,mesh_axes,box_min_x,box_min_y,"
            "box_min_z,box_max_x,box_max_y,box_max_z,span,chord,thickness,arc_radius,"
            "arc_half_angle\n");
  return h;
}

/* The n numbers of "key":[...] in s. */
static void numbers_after(const char *s, const char *key, double *v, int n)
{
  char pat[64];
  const char *p;
  int i;
  snprintf(pat, sizeof pat, "\"%s\":[", key);
  p = strstr(s, pat);
  assert_non_null(p);
  p += strlen(pat);
  for (i = 0; i < n; ++i) {
    char *end;
    v[i] = strtod(p, &end);
    assert_true(end != p && *end == (i + 1 < n ? ',' : ']'));
    p = end + 1;
  }
}

/* Checks the data line after the header against the json document js of
 * the same run: panels, density, ref, the centres (or empty fields), the
 * matrix of key, the air, the unit and axes, the bounding box and the
 * canopy (empty fields for a mesh). */
static void csv_check(const char *csv, const char *js, const char *source, int richardson,
                      const char *key)
{
  const char *h = csv_header(), *p;
  pfam_mat6 A;
  char lead[64], *end;
  int i, j;
  assert_true(strncmp(csv, h, strlen(h)) == 0);
  p = csv + strlen(h);
  snprintf(lead, sizeof lead, "%s,%.0f,%d,", source, pfamt_json_number(js, "panels"), richardson);
  assert_true(strncmp(p, lead, strlen(lead)) == 0);
  p += strlen(lead);
  assert_true(strtod(p, &end) == pfamt_json_number(js, "density"));
  p = end + 1;
  {
    const char *r = strstr(js, "\"reference_point\":[");
    assert_non_null(r);
    r += strlen("\"reference_point\":[");
    for (i = 0; i < 3; ++i) {
      char *e2;
      const double want = strtod(r, &e2);
      r = e2 + 1;
      assert_true(strtod(p, &end) == want);
      assert_true(*end == ',');
      p = end + 1;
    }
  }
  if (strstr(js, "\"a_pc\"") != NULL) {
    assert_true(strtod(p, &end) == pfamt_json_number(js, "a_pc"));
    p = end + 1;
    assert_true(strtod(p, &end) == pfamt_json_number(js, "a_rc"));
    p = end;
  } else {
    assert_true(p[0] == ','); /* two empty fields */
    p += 1;
  }
  pfamt_json_matrix(js, key, &A);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      assert_true(*p == ',');
      assert_true(strtod(p + 1, &end) == A.m[i][j]);
      p = end;
    }
  { /* the enclosed air: volume, mass, centroid, as in the json */
    const char *e = strstr(js, "\"enclosed_air\":{"), *c;
    double want[5];
    assert_non_null(e);
    want[0] = pfamt_json_number(e, "volume");
    want[1] = pfamt_json_number(e, "mass");
    c = strstr(e, "\"centroid\":[");
    assert_non_null(c);
    c += strlen("\"centroid\":[");
    for (i = 0; i < 3; ++i) {
      char *e2;
      want[2 + i] = strtod(c, &e2);
      c = e2 + 1;
    }
    for (i = 0; i < 5; ++i) {
      assert_true(*p == ',');
      assert_true(strtod(p + 1, &end) == want[i]);
      p = end;
    }
  }
  { /* the unit and axes as the json names them (null: empty) */
    char field[64], *q;
    const char *keys[2] = {"length_unit", "mesh_axes"};
    for (i = 0; i < 2; ++i) {
      char pat[64];
      const char *v;
      snprintf(pat, sizeof pat, "\"%s\":", keys[i]);
      v = strstr(js, pat);
      assert_non_null(v);
      v += strlen(pat);
      if (strncmp(v, "null", 4) == 0)
        field[0] = '\0';
      else {
        assert_true(*v == '"');
        snprintf(field, sizeof field, "%s", v + 1);
        q = strchr(field, '"');
        assert_non_null(q);
        *q = '\0';
      }
      assert_true(*p == ',');
      assert_true(strncmp(p + 1, field, strlen(field)) == 0);
      p += 1 + strlen(field);
    }
  }
  { /* the box, then the canopy or five empty fields */
    double box[6];
    numbers_after(js, "min", box, 3);
    numbers_after(js, "max", box + 3, 3);
    for (i = 0; i < 6; ++i) {
      assert_true(*p == ',');
      assert_true(strtod(p + 1, &end) == box[i]);
      p = end;
    }
    if (strcmp(source, "canopy") == 0) {
      const char *c = strstr(js, "\"canopy\":{");
      const char *const keys[5] = {"span", "chord", "thickness", "arc_radius", "arc_half_angle"};
      assert_non_null(c);
      for (i = 0; i < 5; ++i) {
        assert_true(*p == ',');
        assert_true(strtod(p + 1, &end) == pfamt_json_number(c, keys[i]));
        p = end;
      }
    } else {
      assert_true(strncmp(p, ",,,,,", 5) == 0);
      p += 5;
    }
  }
  assert_string_equal(p, "\n");
}

/* csv and sdf of the canopy: the json's numbers, the sdf's turned */
static void test_csv_and_sdf(void **state)
{
  const char *const refs[] = {"--density 1", "--ref 0.2,-0.3,-1.1 --density 1.225"};
  size_t n;
  (void)state;
  for (n = 0; n < 2; ++n) {
    char args[256], js[sizeof out];
    pfam_mat6 A, L, W;
    int i, j;
    snprintf(args, sizeof args, "--canopy --panels 240 --symmetry %s --format json", refs[n]);
    assert_int_equal(run(args), 0);
    memcpy(js, out, sizeof out);
    pfamt_json_matrix(js, "A", &A);
    snprintf(args, sizeof args, "--canopy --panels 240 --symmetry %s --format csv", refs[n]);
    assert_int_equal(run(args), 0);
    csv_check(out, js, "canopy", 0, "A");
    if (n == 1)
      assert_null(strstr(js, "\"a_pc\"")); /* so the csv's were empty */
    snprintf(args, sizeof args, "--canopy --panels 240 --symmetry %s --format sdf", refs[n]);
    assert_int_equal(run(args), 0);
    sdf_matrix(out, &L);
    link_frame(&A, &W);
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        assert_true(L.m[i][j] == W.m[i][j]);
    /* the paper's coupling terms change sign: A15 < 0 (the canopy is above
     * c, Eq. 29) is xq > 0 */
    if (n == 0)
      assert_true(A.m[0][4] < 0.0 && L.m[0][4] == -A.m[0][4]);
  }
}

/* --ref moves the element rigidly: about d (body axes) it is the element
 * about c moved in the link frame to (d_x, -d_y, -d_z) */
static void test_sdf_ref(void **state)
{
  const double d_link[3] = {0.2, 0.3, 1.1};
  pfam_mat6 L0, Ld, M;
  (void)state;
  assert_int_equal(run("--canopy --panels 240 --symmetry --format sdf --density 1"), 0);
  sdf_matrix(out, &L0);
  assert_int_equal(
      run("--canopy --panels 240 --symmetry --ref 0.2,-0.3,-1.1 --format sdf --density 1"), 0);
  sdf_matrix(out, &Ld);
  assert_status(pfam_translate(&L0, d_link, &M, NULL), PFAM_OK);
  assert_mat6(&Ld, &M, 1e-12);
}

/* The canopy's mesh turned 180 degrees about x (y -> -y, z -> -z, a proper
 * rotation: the winding stays outward) is the canopy in Gazebo's link
 * frame. Solved with --mesh-axes flu about the turned reference point, it
 * gives the element of the original mesh with the default frd, to the
 * solver's tolerance: the turn the program applies is the geometry's. */
static void test_mesh_axes(void **state)
{
  char args[8192], path[4096], turned[4096], line[512];
  pfam_mat6 Lf, Lt, A;
  FILE *in, *to;
  int i, j;
  (void)state;
  snprintf(path, sizeof path, "%s/axes.obj", dir);
  snprintf(turned, sizeof turned, "%s/axes_flu.obj", dir);
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s\" --format sdf --density 1",
           path);
  assert_int_equal(run(args), 0);
  /* sdf of a --mesh needs its axes and its unit (and any sdf a density) */
  snprintf(args, sizeof args,
           "--mesh \"%s\" --ref 0.1,-0.2,-0.5 --format sdf --density 1 "
           "--mesh-unit m",
           path);
  assert_int_equal(run(args), 2);
  assert_non_null(strstr(err, "pfam-panel: --format sdf with --mesh needs --mesh-axes frd|flu: "
                              "which way is up in the file decides the signs"));
  assert_string_equal(out, "");
  snprintf(args, sizeof args,
           "--mesh \"%s\" --ref 0.1,-0.2,-0.5 --format sdf --density 1 "
           "--mesh-unit m --mesh-axes frd",
           path);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "the mesh's coordinates"));
  sdf_matrix(out, &Lf);
  /* --mesh-axes flu on the same mesh: the matrix as it is */
  snprintf(args, sizeof args, "--mesh \"%s\" --ref 0.1,-0.2,-0.5 --format json", path);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &A);
  snprintf(args, sizeof args,
           "--mesh \"%s\" --ref 0.1,-0.2,-0.5 --format sdf --mesh-axes flu "
           "--mesh-unit m --density 1",
           path);
  assert_int_equal(run(args), 0);
  sdf_matrix(out, &Lt);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      assert_true(Lt.m[i][j] == A.m[i][j] + 0.0);

  in = fopen(path, "r");
  to = fopen(turned, "w");
  assert_non_null(in);
  assert_non_null(to);
  while (fgets(line, sizeof line, in) != NULL) {
    double x, y, z;
    if (sscanf(line, "v %lf %lf %lf", &x, &y, &z) == 3)
      fprintf(to, "v %.17g %.17g %.17g\n", x, -y, -z);
    else
      fputs(line, to);
  }
  fclose(in);
  assert_int_equal(fclose(to), 0);
  snprintf(args, sizeof args,
           "--mesh \"%s\" --ref 0.1,0.2,0.5 --format sdf --mesh-axes flu "
           "--mesh-unit m --density 1",
           turned);
  assert_int_equal(run(args), 0);
  sdf_matrix(out, &Lt);
  assert_mat6(&Lt, &Lf, 1e-8);
}

/* The air a mesh encloses: a unit cube's volume is 1 and its centroid its
 * centre, exactly but for rounding (1e-14), its mass rho times that; the
 * canopy mesh's volume tends to the body's exact volume (Pappus's theorem,
 * pi a h 2 R Theta + (4/3) pi a h^2, a = c/2, h = t/2, the paper's wing:
 * 0.369377) from below, its error falling about fourfold for four times
 * the panels (an inscribed mesh is O(h^2) low); text, csv and sdf show it. */
static void test_enclosed_air(void **state)
{
  char path[4096], args[8192];
  const double pi = 3.14159265358979323846, R = 2.85 / (2.0 * 0.5736868215480125);
  const double V = pi * 0.5 * 0.075 * 2.0 * R * 0.611 + 4.0 / 3.0 * pi * 0.5 * 0.075 * 0.075;
  double rel_err[2];
  const char *e;
  FILE *f;
  int k;
  (void)state;
  snprintf(path, sizeof path, "%s/cube.obj", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  fputs("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
        "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nf 5 6 7 8\n",
        f);
  assert_int_equal(fclose(f), 0);
  snprintf(args, sizeof args, "--mesh \"%s\" --density 1.225 --format json", path);
  assert_int_equal(run(args), 0);
  e = strstr(out, "\"enclosed_air\":{");
  assert_non_null(e);
  assert_rel(pfamt_json_number(e, "volume"), 1.0, 1e-14);
  assert_rel(pfamt_json_number(e, "mass"), 1.225, 1e-14);
  assert_non_null(strstr(e, "\"centroid\":[0.5"));
  snprintf(args, sizeof args,
           "--mesh \"%s\" --density 1.225 --ref 0.5,0.5,0 --format sdf "
           "--mesh-unit m --mesh-axes frd",
           path);
  assert_int_equal(run(args), 0);
  /* the centroid 0.5 below the reference point in the mesh's (frd) axes, z
   * down: 0.5 below it in the link frame too, z up */
  assert_non_null(strstr(out, "mass 1.225, volume 1, centroid (0, 0, -0.5)\n"));
  snprintf(args, sizeof args, "--mesh \"%s\" --density 1.225", path);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "enclosed air (real mass, not in A): volume 1, mass 1.225, "
                              "centroid (0.5, 0.5, 0.5)"));

  for (k = 0; k < 2; ++k) {
    snprintf(args, sizeof args, "--canopy --panels %d --symmetry --format json", k ? 960 : 240);
    assert_int_equal(run(args), 0);
    e = strstr(out, "\"enclosed_air\":{");
    assert_non_null(e);
    rel_err[k] = (V - pfamt_json_number(e, "volume")) / V;
    assert_true(rel_err[k] > 0.0 && rel_err[k] < 0.1);
    assert_true(pfamt_json_number(e, "mass") == pfamt_json_number(e, "volume"));
  }
  assert_true(rel_err[0] / rel_err[1] > 3.0 && rel_err[0] / rel_err[1] < 5.0);
}

static void test_canopy_json(void **state)
{
  pfam_mat6 A;
  double pc, rc;
  (void)state;
  assert_int_equal(run("--canopy --panels 240 --symmetry --format json"), 0);
  assert_true(pfamt_json_object(out));
  pfamt_json_matrix(out, "A", &A);
  assert_true(pfamt_asym(&A) == 0.0); /* symmetrised */
  assert_true(pfamt_cholesky_ok(&A));
  assert_true(pfamt_json_number(out, "panels") > 200);
  assert_true(pfamt_json_number(out, "asymmetry") < 1e-2);
  assert_true(pfamt_json_number(out, "seconds") > 0.0);
  /* the centres printed are Eqs. 56-57 of the matrix printed */
  assert_status(pfam_centres(&A, &pc, &rc, NULL), PFAM_OK);
  assert_rel(pfamt_json_number(out, "a_pc"), pc, 1e-15);
  assert_rel(pfamt_json_number(out, "a_rc"), rc, 1e-15);
  assert_non_null(strstr(out, "\"parametric\":[["));
}

/* --section, --camber and --camber-position: the thickness rule (a
 * section's thickness ratio is t/c without --thickness; with it, --thickness
 * stands, and naca4 digits more than 0.005 from it are refused), the
 * section in the json, the default the paper's ellipse bit for bit, the
 * written mesh and --richardson's coarse one of the section. */
static void test_sections(void **state)
{
  char args[8192];
  pfam_mat6 A, B;
  (void)state;
  /* no --thickness: the digits' */
  assert_int_equal(run("--canopy --panels 240 --section naca4:2412 --format json"), 0);
  assert_true(pfamt_json_object(out));
  assert_true(pfamt_json_number(out, "thickness") == 0.12);
  assert_non_null(strstr(out, "\"section\":{\"kind\":\"naca4\",\"camber\":0.02,"));
  assert_true(pfamt_json_number(out, "camber_position") == 0.4);
  assert_true(pfamt_json_number(out, "thickness_ratio") == 0.12);
  assert_int_equal(run("--canopy --panels 240 --section naca4:2412 --chord 2 --format json"), 0);
  assert_true(pfamt_json_number(out, "thickness") == 0.24);
  assert_int_equal(run("--canopy --panels 240 --section clarky --format json"), 0);
  assert_true(pfamt_json_number(out, "thickness") == 0.117);
  assert_abs(pfamt_json_number(out, "camber"), 0.03603, 5e-6);
  /* --thickness stands: within 0.005 of naca4's digits, or any for clarky */
  assert_int_equal(run("--canopy --panels 240 --section naca4:2414 --thickness 0.142 "
                       "--format json"),
                   0);
  assert_true(pfamt_json_number(out, "thickness") == 0.142);
  assert_int_equal(run("--canopy --panels 240 --section clarky --thickness 0.15 --format json"), 0);
  assert_true(pfamt_json_number(out, "thickness") == 0.15);
  assert_int_equal(run("--canopy --panels 240 --section naca4:2412 --thickness 0.15"), 2);
  assert_non_null(strstr(err, "naca4:2412 is 12% thick, but --thickness 0.15 on --chord 1 is 15%"));
  assert_string_equal(out, "");
  assert_int_equal(run("--canopy --panels 240 --section naca4:2412 --thickness 0.3 --chord 2"), 2);
  /* the paper's ellipse with camber; the Clark Y's camber scaled or none */
  assert_int_equal(run("--canopy --panels 240 --camber 0.03 --camber-position 0.3 "
                       "--format json"),
                   0);
  assert_non_null(strstr(out, "\"section\":{\"kind\":\"ellipse\",\"camber\":0.029999"));
  assert_true(pfamt_json_number(out, "camber_position") == 0.3);
  assert_true(pfamt_json_number(out, "thickness") == 0.15);
  assert_int_equal(run("--canopy --panels 240 --section clarky --camber 0"), 0);
  assert_non_null(strstr(out, "section: clarky, 0.117 thick over the chord, camber 0\n"));
  assert_int_equal(run("--canopy --panels 240 --section naca4:4415"), 0);
  assert_non_null(strstr(out, "section: naca4, 0.15 thick over the chord, camber 0.04 at 0.4"));
  /* the default is the ellipse, bit for bit */
  assert_int_equal(run("--canopy --panels 240 --format json"), 0);
  pfamt_json_matrix(out, "A", &A);
  assert_int_equal(run("--canopy --panels 240 --section ellipse --format json"), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  /* the written mesh is the section's */
  snprintf(args, sizeof args,
           "--canopy --panels 240 --section naca4:2415 --thickness 0.15 --write-mesh "
           "\"%s/s.obj\" --format json",
           dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &A);
  assert_true(fabs(A.m[0][2]) > 1e-4); /* the u-w coupling of camber */
  snprintf(args, sizeof args, "--mesh \"%s/s.obj\" --format json", dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  /* --richardson meshes the section twice */
  assert_int_equal(run("--canopy --panels 400 --section naca4:2415 --richardson --symmetry "
                       "--format json"),
                   0);
  pfamt_json_matrix(out, "A_fine", &A);
  assert_int_equal(run("--canopy --panels 400 --section naca4:2415 --symmetry --format json"), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  /* refusals: usage (2), values the library refuses (1), each in the
   * library's line (pfam_diag_format): the section's member at fault */
  {
    static const char *const usage[] = {"--mesh x.obj --section clarky",
                                        "--mesh x.obj --camber 0.02",
                                        "--mesh x.obj --camber-position 0.3",
                                        "--canopy --section",
                                        "--canopy --section clarky --camber-position 0.3",
                                        "--canopy --camber 2%",
                                        "--canopy --camber-position x"};
    static const struct {
      const char *args, *line;
    } sections[] = {
        {"--canopy --section bogus",
         "pfam-panel: --section: PFAM_EINVAL: section: bogus is not ellipse, naca4:MPXX or "
         "clarky" EINVAL_WORDS "; see --help\n"},
        {"--canopy --section naca4:241",
         "pfam-panel: --section: PFAM_EINVAL: section: naca4:241 is not naca4: and four "
         "digits" EINVAL_WORDS "; see --help\n"},
        {"--canopy --section naca4:2012",
         "pfam-panel: --section: PFAM_EDOM: section: naca4:2012 has camber at the leading edge: "
         "camber and its position are both zero or both not" EDOM_WORDS "; see --help\n"},
        {"--canopy --section naca4:2400",
         "pfam-panel: --section: PFAM_EDOM: section: naca4:2400 has no thickness" EDOM_WORDS
         "; see --help\n"},
    };
    static const struct {
      const char *args, *line;
    } values[] = {
        {"--canopy --panels 100 --camber 0.5",
         "pfam-panel: PFAM_EDOM: section.camber: camber = 0.5 is not in [0, 0.2]" EDOM_WORDS "\n"},
        {"--canopy --panels 100 --camber -0.01",
         "pfam-panel: PFAM_EDOM: section.camber: camber = -0.01 is not in [0, 0.2]" EDOM_WORDS
         "\n"},
        {"--canopy --panels 100 --camber nan",
         "pfam-panel: PFAM_ENONFINITE: section.camber: camber = nan" ENONFINITE_WORDS "\n"},
        {"--canopy --panels 100 --camber 0.02 --camber-position 0.99",
         "pfam-panel: PFAM_EDOM: section.camber_position: camber_position = 0.99 is not in "
         "(0.05, 0.95)" EDOM_WORDS "\n"},
        {"--canopy --panels 100 --section naca4:2412 --camber 0.02 --camber-position inf",
         "pfam-panel: PFAM_ENONFINITE: section.camber_position: camber_position = "
         "inf" ENONFINITE_WORDS "\n"},
        /* the canopy's fault first when the library's status is its, and
         * before the section's when the span rule needs the canopy */
        {"--canopy --panels 100 --thickness nan --camber 0.5",
         "pfam-panel: PFAM_ENONFINITE: thickness: thickness = nan" ENONFINITE_WORDS "\n"},
        {"--canopy --panels 100 --thickness -1 --camber nan",
         "pfam-panel: PFAM_EDOM: thickness: thickness = -1 is not > 0" EDOM_WORDS "\n"},
    };
    size_t i;
    for (i = 0; i < sizeof usage / sizeof usage[0]; ++i)
      if (run(usage[i]) != 2) {
        print_error("'%s' did not give exit status 2\n", usage[i]);
        fail();
      }
    for (i = 0; i < sizeof sections / sizeof sections[0]; ++i)
      expect(sections[i].args, 2, sections[i].line);
    for (i = 0; i < sizeof values / sizeof values[0]; ++i)
      expect(values[i].args, 1, values[i].line);
  }
  assert_int_equal(run("--help"), 0);
  assert_non_null(strstr(out, "--section S"));
  assert_non_null(strstr(out, "--camber-position P"));
}

/* the generated mesh, written and read back, gives the same matrix (OBJ:
 * bit for bit; STL, float32: to its rounding) */
static void test_write_and_read_mesh(void **state)
{
  char args[8192];
  pfam_mat6 A, B;
  (void)state;
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s/c.obj\" --format json", dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &A);
  snprintf(args, sizeof args, "--mesh \"%s/c.obj\" --format json", dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  assert_int_equal(run(args + 0 /* text too */), 0);
  snprintf(args, sizeof args, "--mesh \"%s/c.obj\"", dir);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "centres (Eqs. 56-57)"));
  assert_non_null(strstr(out, "diagnostics:"));
  /* a name ending in .stl: binary STL (float32, each quadrilateral as two
   * triangles): 84 + 50 bytes a triangle, and the same body, whose matrix
   * as triangles is within the panel method's own error at 240 panels
   * (2.0% of the largest entry here; about 8/N) */
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s/c.stl\" --format json", dir);
  assert_int_equal(run(args), 0);
  {
    FILE *f;
    unsigned char head[84];
    long size;
    unsigned long n;
    snprintf(args, sizeof args, "%s/c.stl", dir);
    f = fopen(args, "rb");
    assert_non_null(f);
    assert_int_equal(fread(head, 1, sizeof head, f), sizeof head);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    size = ftell(f);
    fclose(f);
    n = head[80] | (unsigned long)head[81] << 8 | (unsigned long)head[82] << 16 |
        (unsigned long)head[83] << 24;
    assert_int_equal(n, 2 * 196 + 28); /* 224 faces: 196 quadrilaterals, 28 triangles */
    assert_int_equal(size, 84 + 50 * (long)n);
  }
  snprintf(args, sizeof args, "--mesh \"%s/c.stl\" --format json", dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_mat6(&B, &A, 0.03);
}

/* The mesh from standard input (a pipe), from a FIFO, and the refusals of
 * what is not a mesh: a directory, a NUL byte in a number, two bodies one
 * inside the other (exit 1, with the reason). */
static void test_mesh_sources(void **state)
{
  char args[8192];
  pfam_mat6 A, B;
  (void)state;
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s/s.obj\" --format json", dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &A);
  snprintf(args, sizeof args, "--mesh - --format json < \"%s/s.obj\"", dir);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  snprintf(args, sizeof args, "--mesh - --format json --symmetry < \"%s/s.obj\"", dir);
  assert_int_equal(run(args), 0);
  {
    /* a FIFO, fed by a child of this test once pfam-panel opens it */
    char fifo[4096], obj[4096];
    pid_t pid;
    int st;
    snprintf(fifo, sizeof fifo, "%s/s.fifo", dir);
    snprintf(obj, sizeof obj, "%s/s.obj", dir);
    (void)remove(fifo);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
      FILE *in = fopen(obj, "rb"), *to = fopen(fifo, "wb");
      int ch;
      if (in == NULL || to == NULL)
        _exit(1);
      while ((ch = getc(in)) != EOF)
        putc(ch, to);
      _exit(fclose(to) == 0 ? 0 : 1);
    }
    snprintf(args, sizeof args, "--mesh \"%s\" --format json", fifo);
    assert_int_equal(run(args), 0);
    assert_int_equal(waitpid(pid, &st, 0), pid);
    pfamt_json_matrix(out, "A", &B);
    assert_memory_equal(&A, &B, sizeof A);
    (void)remove(fifo);
  }

  { /* the input named before the library's line */
    char line[8192];
    snprintf(args, sizeof args, "--mesh \"%s\"", dir);
    snprintf(line, sizeof line,
             "pfam-panel: %s: PFAM_EIO: path: cannot read %s: it is a directory" EIO_WORDS "\n",
             dir, dir);
    expect(args, 1, line);
  }
  expect("--mesh - < /dev/null", 1,
         "pfam-panel: standard input: PFAM_EMESH: stream: no vertices in the input" EMESH_WORDS
         "\n");
  /* an arc tighter than t/2: the canopy is refused for what it is, not for
   * the malformed faces its mesh would have */
  expect("--canopy --span 0.29 --thickness 0.15 --half-angle 1.5707963 --panels 480", 1,
         "pfam-panel: PFAM_EDOM: span: the arc's radius (b - t)/(2 sin Theta) = "
         "0.07000000000000002 is not above t/2 = 0.075: the sections would meet on the x axis "
         "through the confluence point" EDOM_WORDS "\n");
  assert_int_equal(run("--mesh - --coarse - --richardson"), 2);
  {
    char path[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/nul.obj", dir);
    f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite("v 0.5\0 1 2\n", 1, 12, f), 12);
    fclose(f);
    snprintf(args, sizeof args, "--mesh - < \"%s\"", path);
    expect(args, 1,
           "pfam-panel: standard input: PFAM_EMESH: stream: line 1: a vertex needs three numbers, "
           "got '0.5\\x00'" EMESH_WORDS "\n");
  }
  expect(
      "--canopy --panels 240 --max-iterations 2 --tolerance 1e-12", 1,
      "pfam-panel: canopy: PFAM_ECONVERGE: GMRES did not reach the tolerance 1e-12 in 2 "
      "iterations (raise the iteration limit, or use the dense method's LU solver)" ECONVERGE_WORDS
      "\n");
  assert_int_equal(run("--canopy --max-iterations 0"), 2);
}

/* The unit cube as its first ntri of 12 outward triangles, written by
 * hand as OBJ (kind 0), ASCII STL (1) or binary STL with a "solid" header
 * (2); coordinates 0 and 1, exact in float32 (1.0 is 0x3F800000). */
static void write_cube(const char *path, int kind, int ntri)
{
  static const int v[8][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1},
                              {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}};
  static const int f[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                               {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  FILE *o = fopen(path, "wb");
  int i, k, j;
  assert_non_null(o);
  if (kind == 0)
    for (i = 0; i < 8; ++i)
      fprintf(o, "v %d %d %d\n", v[i][0], v[i][1], v[i][2]);
  if (kind == 1)
    fprintf(o, "solid cube\n");
  if (kind == 2) {
    fprintf(o, "%-80s", "solid cube (binary all the same)");
    for (i = 0; i < 4; ++i) /* the count, little-endian */
      putc(i == 0 ? ntri : 0, o);
  }
  for (i = 0; i < ntri; ++i) {
    if (kind == 0)
      fprintf(o, "f %d %d %d\n", f[i][0] + 1, f[i][1] + 1, f[i][2] + 1);
    if (kind == 1)
      fprintf(o, "facet normal 0 0 0\n  outer loop\n");
    for (j = 0; kind == 2 && j < 12; ++j) /* the normal, 0: not used */
      putc(0, o);
    for (k = 0; k < 3 && kind != 0; ++k) {
      const int *p = v[f[i][k]];
      if (kind == 1)
        fprintf(o, "    vertex %d %d %d\n", p[0], p[1], p[2]);
      for (j = 0; kind == 2 && j < 3; ++j) {
        putc(0, o);
        putc(0, o);
        putc(p[j] ? 0x80 : 0, o);
        putc(p[j] ? 0x3F : 0, o);
      }
    }
    if (kind == 1)
      fprintf(o, "  endloop\nendfacet\n");
    if (kind == 2) {
      putc(0, o);
      putc(0, o);
    }
  }
  if (kind == 1)
    fprintf(o, "endsolid\n");
  assert_int_equal(fclose(o), 0);
}

/* --mesh reads OBJ, ASCII STL and binary STL by their content, whatever
 * their names, and prints the same matrix for the cube bit for bit (the
 * same triangles in the same order make the same panels), from a file and
 * from standard input. An STL with a triangle missing is refused, exit 1,
 * with the open edge. */
static void test_stl_mesh(void **state)
{
  char path[3][4096], args[8192];
  pfam_mat6 A, B;
  int k;
  (void)state;
  snprintf(path[0], sizeof path[0], "%s/cube.obj", dir);
  snprintf(path[1], sizeof path[1], "%s/cube-ascii.stl", dir);
  snprintf(path[2], sizeof path[2], "%s/cube-binary.obj", dir); /* the name does not decide */
  for (k = 0; k < 3; ++k)
    write_cube(path[k], k, 12);
  snprintf(args, sizeof args, "--mesh \"%s\" --format json", path[0]);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &A);
  assert_true(A.m[0][0] > 0.0);
  for (k = 1; k < 3; ++k) {
    snprintf(args, sizeof args, "--mesh \"%s\" --format json", path[k]);
    assert_int_equal(run(args), 0);
    pfamt_json_matrix(out, "A", &B);
    assert_memory_equal(&A, &B, sizeof A);
    snprintf(args, sizeof args, "--mesh - --format json < \"%s\"", path[k]);
    assert_int_equal(run(args), 0);
    pfamt_json_matrix(out, "A", &B);
    assert_memory_equal(&A, &B, sizeof A);
  }
  for (k = 1; k < 3; ++k) {
    write_cube(path[k], k, 11);
    char line[8192];
    snprintf(args, sizeof args, "--mesh \"%s\"", path[k]);
    /* the vertices numbered from 1 in the order the triangles use them */
    snprintf(line, sizeof line,
             "pfam-panel: %s: PFAM_EMESH: path: the STL surface is not watertight after welding "
             "vertices within 1.2e-07: edge 2-3 (at 0, 0.5, 1) is used by one face only (3 open "
             "edges in all)" EMESH_WORDS "\n",
             path[k]);
    expect(args, 1, line);
  }
}

/* --richardson with meshes that are not a refinement of one body: refused
 * with the reason, exit status 1, nothing printed on standard output. */
static void test_richardson_refusals(void **state)
{
  char args[8192];
  (void)state;
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s/r1.obj\"", dir);
  assert_int_equal(run(args), 0);
  snprintf(args, sizeof args, "--canopy --panels 1000 --write-mesh \"%s/r2.obj\"", dir);
  assert_int_equal(run(args), 0);
  snprintf(args, sizeof args, "--canopy --panels 240 --thickness 0.8 --write-mesh \"%s/r3.obj\"",
           dir);
  assert_int_equal(run(args), 0);
  /* the same mesh twice */
  snprintf(args, sizeof args, "--mesh \"%s/r2.obj\" --richardson --coarse \"%s/r2.obj\"", dir, dir);
  expect(args, 1,
         "pfam-panel: Richardson extrapolation: PFAM_EDOM: n1: n1 = 896 is above 2/3 of n2 = 896: "
         "the extrapolation would amplify the difference of the two results more than "
         "twofold" EDOM_WORDS "\n");
  /* coarse and fine swapped */
  snprintf(args, sizeof args, "--mesh \"%s/r1.obj\" --richardson --coarse \"%s/r2.obj\"", dir, dir);
  expect(args, 1,
         "pfam-panel: Richardson extrapolation: PFAM_EDOM: n1: n1 = 896 is above 2/3 of n2 = 224: "
         "the extrapolation would amplify the difference of the two results more than "
         "twofold" EDOM_WORDS "\n");
  /* two bodies: a thick canopy as the "coarse" mesh of a thin one */
  snprintf(args, sizeof args, "--mesh \"%s/r2.obj\" --richardson --coarse \"%s/r3.obj\"", dir, dir);
  assert_int_equal(run(args), 1);
  assert_string_equal(out, "");
  {
    const char *lead = "pfam-panel: Richardson extrapolation: PFAM_EDOM: A1: m11 differs between "
                       "the two results by more than 25% of the largest translational mass (";
    assert_true(strncmp(err, lead, strlen(lead)) == 0);
  }
  assert_non_null(strstr(err, "): two bodies, or a mesh far too coarse" EDOM_WORDS "\n"));
  /* and a real refinement works */
  snprintf(args, sizeof args, "--mesh \"%s/r2.obj\" --richardson --coarse \"%s/r1.obj\"", dir, dir);
  assert_int_equal(run(args), 0);
}

/* A cylinder whose ends are each one 64-sided face (as CAD exports write
 * them): the ends become long slivers much larger than the wall's panels,
 * and pfam-panel says so (the answer is that of those panels, 10% off). */
static void test_coarse_somewhere(void **state)
{
  char path[4096], args[8192];
  FILE *f;
  int k, j;
  (void)state;
  snprintf(path, sizeof path, "%s/cylinder.obj", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  for (j = 0; j <= 16; ++j)
    for (k = 0; k < 64; ++k)
      fprintf(f, "v %.17g %.17g %.17g\n", 0.5 * cos(6.283185307179586 * k / 64),
              0.5 * sin(6.283185307179586 * k / 64), j / 16.0 - 0.5);
  for (j = 0; j < 16; ++j)
    for (k = 0; k < 64; ++k)
      fprintf(f, "f %d %d %d %d\n", j * 64 + k + 1, j * 64 + (k + 1) % 64 + 1,
              (j + 1) * 64 + (k + 1) % 64 + 1, (j + 1) * 64 + k + 1);
  fprintf(f, "f");
  for (k = 63; k >= 0; --k)
    fprintf(f, " %d", k + 1);
  fprintf(f, "\nf");
  for (k = 0; k < 64; ++k)
    fprintf(f, " %d", 16 * 64 + k + 1);
  fprintf(f, "\n");
  assert_int_equal(fclose(f), 0);
  snprintf(args, sizeof args, "--mesh \"%s\" --format json", path);
  assert_int_equal(run(args), 0);
  assert_true(pfamt_json_number(out, "size_ratio") > 8.0);
  assert_non_null(strstr(err, "warning: the largest panel is"));
  assert_non_null(strstr(err, "refine the mesh where they are"));
  /* a mesh refined everywhere says nothing */
  assert_int_equal(run("--canopy --panels 480 --format json"), 0);
  assert_true(pfamt_json_number(out, "size_ratio") < 3.0);
  assert_null(strstr(err, "warning"));
}

static void test_richardson(void **state)
{
  pfam_mat6 A, F, C;
  (void)state;
  assert_int_equal(run("--canopy --panels 480 --symmetry --richardson --format json"), 0);
  assert_true(pfamt_json_object(out));
  pfamt_json_matrix(out, "A", &A);
  pfamt_json_matrix(out, "A_fine", &F);
  pfamt_json_matrix(out, "A_coarse", &C);
  assert_true(pfamt_json_number(out, "panels_coarse") < pfamt_json_number(out, "panels"));
  /* the extrapolation goes beyond the fine result, away from the coarse */
  assert_true((A.m[0][0] - F.m[0][0]) * (F.m[0][0] - C.m[0][0]) > 0.0);
  /* the csv's matrix is the extrapolated one, and says so */
  {
    char js[sizeof out];
    memcpy(js, out, sizeof out);
    assert_int_equal(run("--canopy --panels 480 --symmetry --richardson --format csv"), 0);
    csv_check(out, js, "canopy", 1, "A");
  }
}

static void test_bad_meshes(void **state)
{
  char args[8192], path[4096], line[16384];
  FILE *f;
  (void)state;
  snprintf(path, sizeof path, "%s/open.obj", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  /* a unit cube without its top face */
  fputs("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
        "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
        f);
  fclose(f);
  /* the vertices and faces numbered from 1, as the file numbers them: its
   * v5 (0, 0, 1) and v6 (1, 0, 1), its second face */
  snprintf(args, sizeof args, "--mesh \"%s\"", path);
  snprintf(line, sizeof line,
           "pfam-panel: %s: PFAM_EMESH: mesh: edge 5-6 is used by face 2 only: the mesh is not "
           "closed" EMESH_WORDS "\n",
           path);
  expect(args, 1, line);

  snprintf(path, sizeof path, "%s/garbled.obj", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  fputs("v 0 0 0\nv 1 0\n", f);
  fclose(f);
  snprintf(args, sizeof args, "--mesh \"%s\"", path);
  snprintf(line, sizeof line,
           "pfam-panel: %s: PFAM_EMESH: path: line 2: a vertex needs three numbers, got "
           "''" EMESH_WORDS "\n",
           path);
  expect(args, 1, line);

  snprintf(args, sizeof args, "--mesh \"%s/missing.obj\"", dir);
  snprintf(line, sizeof line,
           "pfam-panel: %s/missing.obj: PFAM_EIO: path: cannot open %s/missing.obj: %s" EIO_WORDS
           "\n",
           dir, dir, strerror(ENOENT));
  expect(args, 1, line);
}

static void test_usage_and_values(void **state)
{
  const char *usage[] = {"",
                         "--canopy --mesh x.obj",
                         "--bogus",
                         "--canopy --panels 3",
                         "--canopy --solver cholesky",
                         "--canopy --format xml",
                         "--canopy --panels",
                         "--mesh x.obj --richardson",
                         "--canopy --coarse y.obj",
                         "--canopy --panels 200 --richardson",
                         "--canopy --ref 0x10,0,0",
                         "--canopy --format SDF",
                         "--canopy --format sdf --mesh-axes flu",
                         "--mesh x.obj --format sdf --mesh-axes up",
                         "--canopy --panels 100 --panels=200"};
  const char *values[] = {
      "--canopy --panels 100 --density 0", "--canopy --panels 100 --exact-diameters 3",
      "--canopy --panels 100 --thickness 2", "--canopy --panels 100 --tolerance 0",
      "--canopy --panels 200 --tolerance 1"};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof usage / sizeof usage[0]; ++i)
    if (run(usage[i]) != 2) {
      print_error("'%s' did not give exit status 2\n", usage[i]);
      fail();
    }
  for (i = 0; i < sizeof values / sizeof values[0]; ++i) {
    if (run(values[i]) != 1) {
      print_error("'%s' did not give exit status 1\n", values[i]);
      fail();
    }
    assert_string_equal(out, "");
  }
  assert_int_equal(run("--help"), 0);
  assert_non_null(strstr(out, "usage:"));
}

/* ---- output that cannot be written ------------------------------------ */

/* the first bytes of a file, NUL terminated */
static const char *head(const char *path)
{
  static char buf[256];
  FILE *f = fopen(path, "rb");
  size_t k;
  assert_non_null(f);
  k = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[k] = '\0';
  return buf;
}

/* Runs a shell script (no single quotes in it); returns the exit status. */
static int sh(const char *script)
{
  char args[8200];
  snprintf(args, sizeof args, "-c '%s'", script);
  return pfamt_run("/bin/sh", args, dir, "pfam-panel-sh", out, sizeof out, err, sizeof err);
}

static void test_stdout_errors(void **state)
{
  const char *args[] = {"--canopy --panels 100", "--canopy --panels 100 --format json",
                        "--canopy --panels 100 --format csv",
                        "--canopy --panels 100 --format sdf --density 1.225", "--help"};
  char script[8192];
  (void)state;
  pfamt_assert_stdout_full(prog, "pfam-panel", args, sizeof args / sizeof args[0], dir, out,
                           sizeof out, err, sizeof err);
  snprintf(script, sizeof script, "exec \"%s\" --canopy --panels 100 >&-", prog);
  assert_int_equal(sh(script), 1);
  assert_non_null(strstr(err, "pfam-panel: error writing standard output: "));
}

/* --write-mesh: the library writes a temporary and renames it; the program
 * reports a failure with the file's name, and exit status 1. */
static void test_write_mesh_errors(void **state)
{
  char d[4096], script[8192], args[8192], msg[8192], mesh[4200];
  FILE *f;
  (void)state;
  pfamt_fresh_dir(dir, "wmesh", d, sizeof d);
  snprintf(mesh, sizeof mesh, "%s/m.obj", d);

  /* a folder that does not exist */
  snprintf(args, sizeof args, "--canopy --panels 100 --write-mesh \"%s/no/m.obj\"", d);
  assert_int_equal(run(args), 1);
  snprintf(msg, sizeof msg,
           "pfam-panel: PFAM_EIO: path: cannot write %s/no/m.obj: %s" EIO_WORDS "\n", d,
           strerror(ENOENT));
  assert_string_equal(err, msg);
  assert_string_equal(out, "");
  assert_int_equal(pfamt_dir_entries(d, ""), 0);

  /* a directory */
  snprintf(args, sizeof args, "--canopy --panels 100 --write-mesh \"%s\"", d);
  assert_int_equal(run(args), 1);
  snprintf(msg, sizeof msg, "pfam-panel: PFAM_EIO: path: cannot write %s: %s" EIO_WORDS "\n", d,
           strerror(EISDIR));
  assert_string_equal(err, msg);
  assert_int_equal(pfamt_dir_entries(d, ""), 0);

  /* a full disk (a file size limit of 2 KiB): the older file stays whole */
  f = fopen(mesh, "w");
  assert_non_null(f);
  fputs("# older\n", f);
  assert_int_equal(fclose(f), 0);
  snprintf(script, sizeof script,
           "trap \"\" XFSZ; ulimit -f 4; exec \"%s\" --canopy --panels 400 --write-mesh \"%s\"",
           prog, mesh);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-panel: PFAM_EIO: path: cannot write %s: %s" EIO_WORDS "\n", mesh,
           strerror(EFBIG));
  assert_string_equal(err, msg);
  assert_string_equal(out, "");
  assert_string_equal(head(mesh), "# older\n");
  assert_int_equal(pfamt_dir_entries(d, ""), 1); /* no temporary left */

  /* written, then stdout fails: exit 1, the mesh whole and readable */
  snprintf(script, sizeof script,
           "exec \"%s\" --canopy --panels 100 --write-mesh \"%s\" >/dev/full", prog, mesh);
  assert_int_equal(sh(script), 1);
  assert_non_null(strstr(err, "error writing standard output"));
  assert_true(strncmp(head(mesh), "# parafoil_am ", 14) == 0);
  snprintf(args, sizeof args, "--mesh \"%s\" --format json", mesh);
  assert_int_equal(run(args), 0);
  assert_true(pfamt_json_object(out));
  assert_int_equal(pfamt_dir_entries(d, ""), 1);
}

/* Every numeric flag at huge, tiny, negative, NaN and infinite values: exit
 * status 0 with a JSON document of finite numbers, 1 with the library's
 * line (the status, the member at fault and why; "canopy: " first for a
 * mesh or a result the solve rejects, its faces numbered from 1), or 2 (a
 * usage error). */
static void test_edge_values(void **state)
{
  static const struct {
    const char *args;
    int status;
    const char *why;
  } cases[] = {
      {"--panels 1e300", 2, "--panels wants a whole number"},
      {"--panels 4.9e-324", 2, "--panels wants a whole number"},
      {"--panels -16", 2, "--panels wants a whole number"},
      {"--panels nan", 2, "--panels wants a whole number"},
      {"--panels inf", 2, "--panels wants a whole number"},
      {"--panels 100.5", 2, "--panels wants a whole number"},
      {"--density 1e300", 0, NULL},
      {"--density 1e-300", 0, NULL},
      {"--density 4.9e-324", 1, "canopy: PFAM_EDOM: the matrix underflows: "},
      {"--density -1", 1, "canopy: PFAM_EDOM: rho: the density -1 is not positive"},
      {"--density nan", 1, "canopy: PFAM_ENONFINITE: rho: the density is NaN or infinite"},
      {"--density -inf", 1, "canopy: PFAM_ENONFINITE: rho: the density is NaN or infinite"},
      {"--tolerance 1e300", 1,
       "PFAM_EDOM: options.tolerance: the tolerance 1e+300 is not in (0, 1e-3]"},
      {"--tolerance -1", 1, "PFAM_EDOM: options.tolerance: the tolerance -1 is not in (0, 1e-3]"},
      {"--tolerance nan", 1,
       "PFAM_ENONFINITE: options.tolerance: the tolerance is NaN or infinite"},
      {"--tolerance inf", 1,
       "PFAM_ENONFINITE: options.tolerance: the tolerance is NaN or infinite"},
      {"--exact-diameters 1e300", 0, NULL},
      {"--exact-diameters inf", 0, NULL},
      {"--exact-diameters 4.9e-324", 1, "PFAM_EDOM: options.exact_diameters: exact_diameters 4.9"},
      {"--exact-diameters -inf", 1,
       "PFAM_EDOM: options.exact_diameters: exact_diameters -inf is below 7"},
      {"--exact-diameters nan", 1,
       "PFAM_ENONFINITE: options.exact_diameters: exact_diameters is NaN"},
      {"--ref 1e300,0,0", 1, "canopy: PFAM_EDOM: the matrix overflows at the reference point"},
      {"--ref 0,1e-300,0", 0, NULL},
      {"--ref 0,inf,0", 1, "canopy: PFAM_ENONFINITE: ref: the reference point is NaN or infinite"},
      {"--chord 1e300", 1,
       "canopy: PFAM_EMESH: mesh: face 1 (vertices 1 2 12 11) is degenerate: its vertices 2 and "
       "12 coincide"},
      {"--chord 1e-300", 1,
       "PFAM_EDOM: thickness: thickness = 0.15 is more than the chord, 1e-300"},
      {"--chord inf", 1, "PFAM_ENONFINITE: chord: chord = inf"},
      {"--thickness 1e300", 1, "PFAM_EDOM: span: b = 3 is not more than the thickness, 1e+300"},
      {"--thickness 1e-300", 1,
       "canopy: PFAM_EMESH: mesh: face 101 (vertices 111 2 1) is degenerate: its area is zero"},
      {"--thickness -1", 1, "PFAM_EDOM: thickness: thickness = -1 is not > 0"},
      {"--radius 1e300", 1,
       "canopy: PFAM_EMESH: mesh: component 1 (120 faces from face 1) encloses no volume"},
      {"--radius 1e-300", 1,
       "PFAM_EDOM: span: b - t = 2.85 is more than 2 R = 2e-300 (beyond the semicircle)"},
      {"--radius nan", 1, "PFAM_ENONFINITE: arc_radius: arc_radius = nan"},
      {"--half-angle 1e300", 1,
       "PFAM_EDOM: arc_half_angle: arc_half_angle = 1e+300 is not in (0, pi/2]"},
      {"--half-angle 1e-300", 1,
       "canopy: PFAM_EMESH: mesh: component 1 (120 faces from face 1) encloses no volume"},
      {"--half-angle -1", 1, "PFAM_EDOM: arc_half_angle: arc_half_angle = -1 is not in (0, pi/2]"},
      {"--half-angle-deg inf", 1, "PFAM_ENONFINITE: arc_half_angle: arc_half_angle = inf"},
      {"--kA 1e300", 0, NULL},
      {"--kA -inf", 1, "PFAM_ENONFINITE: k_A: k_A = -inf"},
      {"--kB 4.9e-324", 0, NULL},
      {"--kB 0", 1, "PFAM_EDOM: k_B: k_B = 0 is not > 0"},
      {"--span -1", 1, "PFAM_EDOM: span: b = -1 is not more than the thickness, 0.15"},
      {"--span nan", 1, "PFAM_ENONFINITE: span: span = nan"},
  };
  char args[1024];
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    int st;
    snprintf(args, sizeof args, "--canopy %s %s --format json", /* an option is given once */
             strncmp(cases[i].args, "--panels ", 9) == 0 ? "" : "--panels 100", cases[i].args);
    st = run(args);
    if (st != cases[i].status) {
      print_error("'%s': exit status %d, want %d\n%s\n", cases[i].args, st, cases[i].status, err);
      fail();
    }
    if (st == 0) {
      if (!pfamt_json_object(out)) {
        print_error("'%s': not a JSON object of finite numbers:\n%s\n", cases[i].args, out);
        fail();
      }
      assert_non_null(strstr(out, "\"parametric\":[["));
    } else {
      assert_string_equal(out, "");
      if (strncmp(err, "pfam-panel: ", 12) != 0 || strstr(err, cases[i].why) == NULL ||
          strstr(err, "runtime error") != NULL) {
        print_error("'%s': want the message '%s', got:\n%s\n", cases[i].args, cases[i].why, err);
        fail();
      }
    }
  }
  /* a canopy the panel method takes but the parametric model does not (a
   * k_A that makes m11 vanish; the panel method does not use k_A): the
   * comparison is left out, and stderr says why */
  assert_int_equal(run("--canopy --panels 100 --kA 4.9e-324 --format json"), 0);
  assert_true(pfamt_json_object(out));
  assert_null(strstr(out, "\"parametric\":"));
  assert_non_null(strstr(out, "\"warnings\":[\"no parametric comparison: terms.m: terms.m[0] = 0 "
                              "is not > 0\"]"));
  assert_string_equal(err, "pfam-panel: no parametric comparison: terms.m: terms.m[0] = 0 is not > "
                           "0\n");
}

/* ---- the traps at the door ------------------------------------------- */

/* A copy of the OBJ file from with every vertex (x, y, z) written as
 * (f x, sy y, sz z) to 17 digits. */
static void transform_obj(const char *from, const char *to, double f, double sy, double sz)
{
  FILE *in = fopen(from, "r"), *o = fopen(to, "w");
  char line[512];
  assert_non_null(in);
  assert_non_null(o);
  while (fgets(line, sizeof line, in) != NULL) {
    double x, y, z;
    if (sscanf(line, "v %lf %lf %lf", &x, &y, &z) == 3)
      fprintf(o, "v %.17g %.17g %.17g\n", f * x, sy * y * f, sz * z * f);
    else
      fputs(line, o);
  }
  fclose(in);
  assert_int_equal(fclose(o), 0);
}

/* the largest |A_ij - B_ij| over the largest |B_ij| */
static double rel_diff(const pfam_mat6 *A, const pfam_mat6 *B)
{
  double d = 0.0, m = 0.0;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      d = fmax(d, fabs(A->m[i][j] - B->m[i][j]));
      m = fmax(m, fabs(B->m[i][j]));
    }
  return d / m;
}

/* --mesh-unit: the paper's canopy written in millimetres and read with
 * --mesh-unit mm is the canopy in metres: the same matrix to rounding
 * (1e-12: the coordinates are scaled twice, the solver's result does not
 * depend on the scale otherwise), about the same point with --ref in the
 * file's millimetres, echoed in metres; read without a unit it is a body
 * 1000 times larger (A11 10^9 times, to 1e-12), and every report says its
 * lengths are the file's own. sdf needs the unit; with it the element is
 * that of the metre file. The factors: a unit cube in each unit has the
 * volume and the box of the unit in metres (1e-15). */
static void test_mesh_unit(void **state)
{
  static const struct {
    const char *name;
    double metres;
  } units[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048}};
  char m_path[4096], mm_path[4096], cube[4096], args[8192], js[sizeof out];
  pfam_mat6 A, B, L, M;
  double ref[3], box_m[6];
  size_t u;
  (void)state;
  snprintf(m_path, sizeof m_path, "%s/unit_m.obj", dir);
  snprintf(mm_path, sizeof mm_path, "%s/unit_mm.obj", dir);
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s\"", m_path);
  assert_int_equal(run(args), 0);
  transform_obj(m_path, mm_path, 1000.0, 1.0, 1.0);

  snprintf(args, sizeof args, "--mesh \"%s\" --ref 0.1,0,-0.5 --density 1.225 --format json",
           m_path);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &A);
  assert_non_null(strstr(out, "\"length_unit\":\"file\""));
  numbers_after(out, "min", box_m, 3);
  numbers_after(out, "max", box_m + 3, 3);
  snprintf(args, sizeof args,
           "--mesh \"%s\" --mesh-unit mm --ref 100,0,-500 --density 1.225 --format json", mm_path);
  assert_int_equal(run(args), 0);
  memcpy(js, out, sizeof out);
  pfamt_json_matrix(js, "A", &B);
  assert_true(rel_diff(&B, &A) < 1e-12);
  assert_non_null(strstr(js, "\"length_unit\":\"m\",\"mesh_unit\":\"mm\""));
  numbers_after(js, "reference_point", ref, 3);
  assert_rel(ref[0], 0.1, 1e-15);
  assert_true(ref[1] == 0.0);
  assert_rel(ref[2], -0.5, 1e-15);
  { /* the box in metres: the metre file's, to the rounding of the scaling */
    double box[6];
    int j;
    numbers_after(js, "min", box, 3);
    numbers_after(js, "max", box + 3, 3);
    for (j = 0; j < 6; ++j)
      assert_true(fabs(box[j] - box_m[j]) <= 1e-15 * 3.0);
    assert_true(box_m[4] > 1.4 && box_m[4] < 1.5); /* inside b/2: the caps lean in */
  }
  /* without the unit: the file's millimetres, a body 1000 times larger */
  snprintf(args, sizeof args, "--mesh \"%s\" --ref 100,0,-500 --density 1.225 --format json",
           mm_path);
  assert_int_equal(run(args), 0);
  pfamt_json_matrix(out, "A", &B);
  assert_rel(B.m[0][0], 1e9 * A.m[0][0], 1e-12);
  assert_non_null(strstr(out, "\"length_unit\":\"file\""));
  assert_null(strstr(out, "mesh_unit"));
  snprintf(args, sizeof args, "--mesh \"%s\"", mm_path);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "\nlengths in the mesh file's own unit (--mesh-unit turns them "
                              "into metres)\n"));
  snprintf(args, sizeof args, "--mesh \"%s\" --mesh-unit mm", mm_path);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "\nlengths in m (the file's mm, turned into metres)\n"));
  snprintf(args, sizeof args, "--mesh \"%s\" --format csv", mm_path);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, ",file,,")); /* length_unit, then mesh_axes not given */
  /* sdf: refused without the unit, and with it the metre file's element */
  snprintf(args, sizeof args, "--mesh \"%s\" --mesh-axes frd --density 1.225 --format sdf",
           mm_path);
  assert_int_equal(run(args), 2);
  assert_string_equal(out, "");
  assert_non_null(strstr(err, "pfam-panel: --format sdf with --mesh needs --mesh-unit "
                              "m|cm|mm|in|ft: SDFormat is in metres"));
  snprintf(args, sizeof args,
           "--mesh \"%s\" --mesh-unit mm --mesh-axes frd --density 1.225 --format sdf", mm_path);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "The mesh's coordinates were in mm, turned into metres."));
  sdf_matrix(out, &L);
  snprintf(args, sizeof args,
           "--mesh \"%s\" --mesh-unit m --mesh-axes frd --density 1.225 "
           "--format sdf",
           m_path);
  assert_int_equal(run(args), 0);
  sdf_matrix(out, &M);
  assert_true(rel_diff(&L, &M) < 1e-12);
  assert_true(M.m[0][0] > 0.05 && M.m[0][0] < 0.08); /* kg: 0.0734 at 1.225 kg/m^3 */

  snprintf(cube, sizeof cube, "%s/unit_cube.obj", dir);
  write_cube(cube, 0, 12);
  for (u = 0; u < sizeof units / sizeof units[0]; ++u) {
    const double f = units[u].metres;
    double lo[3], hi[3];
    int j;
    snprintf(args, sizeof args, "--mesh \"%s\" --mesh-unit %s --format json", cube, units[u].name);
    assert_int_equal(run(args), 0);
    assert_rel(pfamt_json_number(strstr(out, "enclosed_air"), "volume"), f * f * f, 1e-14);
    numbers_after(out, "min", lo, 3);
    numbers_after(out, "max", hi, 3);
    for (j = 0; j < 3; ++j) {
      assert_true(lo[j] == 0.0);
      assert_true(hi[j] == f);
    }
  }
  /* the sdf comment's box: from the link origin in the link frame (y and
   * z turned for frd) */
  snprintf(args, sizeof args,
           "--mesh \"%s\" --mesh-unit cm --mesh-axes frd --ref 0.5,0.5,0 "
           "--density 1.225 --format sdf",
           cube);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "About (0.005, 0.005, 0) m in the mesh's coordinates"));
  assert_non_null(strstr(out, "The body spans x -0.005 to 0.005, y -0.005 to 0.005, z -0.01 to 0 "
                              "m\n"));
}

/* A z-up mesh (the canopy turned 180 degrees about x, as CAD draws it)
 * read as frd puts the canopy below the confluence point: its centres
 * would be a_pc = -2.36, a_rc = -0.184. They are left out, in every format,
 * with a warning that names --mesh-axes flu, and exit status 0 (the matrix
 * stands). With --mesh-axes flu they are the frd mesh's, to the solver's
 * tolerance (1e-8); with --mesh-axes frd on it, the warning says to check
 * the axes. */
static void test_centres_upside_down(void **state)
{
  char path[4096], turned[4096], args[8192];
  double pc, rc;
  (void)state;
  snprintf(path, sizeof path, "%s/up.obj", dir);
  snprintf(turned, sizeof turned, "%s/up_flu.obj", dir);
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s\"", path);
  assert_int_equal(run(args), 0);
  transform_obj(path, turned, 1.0, -1.0, -1.0);
  snprintf(args, sizeof args, "--mesh \"%s\" --format json", path);
  assert_int_equal(run(args), 0);
  pc = pfamt_json_number(out, "a_pc");
  rc = pfamt_json_number(out, "a_rc");
  assert_true(pc > 2.0 && rc > 0.1);
  assert_non_null(strstr(out, "\"mesh_axes\":null"));

  snprintf(args, sizeof args, "--mesh \"%s\" --format json", turned);
  assert_int_equal(run(args), 0);
  assert_true(pfamt_json_object(out));
  assert_null(strstr(out, "\"a_pc\""));
  assert_non_null(strstr(err, "pfam-panel: warning: no centres: a_pc = -2.3"));
  assert_non_null(strstr(err, "would be below the origin (heights with z down), where a "
                              "canopy's are above its confluence point: the mesh is upside down "
                              "as frd; a z-up mesh wants --mesh-axes flu\n"));
  assert_non_null(strstr(out, "\"warnings\":[\"warning: no centres: a_pc = -2.3"));
  snprintf(args, sizeof args, "--mesh \"%s\" --format csv", turned);
  assert_int_equal(run(args), 0);
  {
    const char *p = strchr(out, '\n');
    int k;
    assert_non_null(p);
    for (k = 0; k < 7; ++k) /* past source ... ref_z */
      p = strchr(p + 1, ',');
    assert_true(strncmp(p, ",,,", 3) == 0); /* a_pc and a_rc empty */
  }
  snprintf(args, sizeof args, "--mesh \"%s\"", turned);
  assert_int_equal(run(args), 0);
  assert_null(strstr(out, "centres (Eqs. 56-57)"));
  assert_non_null(strstr(out, "mesh axes: not given; the centres take frd"));

  snprintf(args, sizeof args, "--mesh \"%s\" --mesh-axes flu --format json", turned);
  assert_int_equal(run(args), 0);
  assert_rel(pfamt_json_number(out, "a_pc"), pc, 1e-8);
  assert_rel(pfamt_json_number(out, "a_rc"), rc, 1e-8);
  assert_non_null(strstr(out, "\"mesh_axes\":\"flu\""));
  assert_string_equal(err, "");
  snprintf(args, sizeof args, "--mesh \"%s\" --mesh-axes frd --format json", turned);
  assert_int_equal(run(args), 0);
  assert_null(strstr(out, "\"a_pc\""));
  assert_non_null(strstr(err, "check --mesh-axes, and that the origin is the confluence point"));
  /* the frd mesh with its axes given: the same centres as without */
  snprintf(args, sizeof args, "--mesh \"%s\" --mesh-axes frd --format json", path);
  assert_int_equal(run(args), 0);
  assert_true(pfamt_json_number(out, "a_pc") == pc);
}

/* All three of --span, --radius and --half-angle (5% apart at most): the
 * mesh is on the arc R = (b - t)/(2 sin Theta) = 2.484 that spans b, not
 * on R = 2.5. That canopy is the one echoed, in json, csv, text and sdf,
 * the parametric model is compared on it (the run with R derived gives
 * the same numbers, bit for bit), and stderr says R was replaced. Two
 * flags, R derived to rounding, say nothing. */
static void test_canopy_solved(void **state)
{
  const double Rm = (0.5 * 3.0 - 0.5 * 0.15) / sin(0.611);
  char js[sizeof out];
  pfam_mat6 A, B, P, Q;
  pfam_canopy c;
  pfam_terms t;
  const double o[3] = {0, 0, 0};
  (void)state;
  assert_int_equal(run("--canopy --span 3 --radius 2.5 --half-angle 0.611 --panels 240 "
                       "--format json"),
                   0);
  memcpy(js, out, sizeof out);
  assert_true(pfamt_json_number(strstr(js, "\"canopy\":"), "arc_radius") == Rm);
  assert_true(pfamt_json_number(js, "mesh_arc_radius") == Rm);
  assert_string_equal(err, "pfam-panel: warning: R = 2.484 from b and Theta (2.5 given): the "
                           "canopy is meshed on the arc that spans b, and every report shows "
                           "that one\n");
  assert_non_null(strstr(js, "\"warnings\":[\"warning: R = 2.484 from b and Theta (2.5 given)"));
  pfamt_json_matrix(js, "A", &A);
  pfamt_json_matrix(js, "parametric", &P);
  assert_status(pfam_canopy_make(3.0, 1.0, 0.15, Rm, 0.611, &c, NULL), PFAM_OK);
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.0, o, &Q, NULL), PFAM_OK);
  assert_memory_equal(&P, &Q, sizeof P);
  assert_int_equal(run("--canopy --span 3 --half-angle 0.611 --panels 240 --format json"), 0);
  assert_string_equal(err, "");
  pfamt_json_matrix(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  pfamt_json_matrix(out, "parametric", &Q);
  assert_memory_equal(&P, &Q, sizeof P);
  assert_int_equal(run("--canopy --span 3 --radius 2.5 --half-angle 0.611 --panels 240 "
                       "--format csv"),
                   0);
  csv_check(out, js, "canopy", 0, "A");
  assert_int_equal(run("--canopy --span 3 --radius 2.5 --half-angle 0.611 --panels 240"), 0);
  assert_non_null(strstr(out, "  arc radius R       2.48393\n"));
  assert_non_null(strstr(out, "warnings and notes (also on stderr):\n  warning: R = 2.484"));
  assert_int_equal(run("--canopy --span 3 --radius 2.5 --half-angle 0.611 --panels 240 "
                       "--format sdf --density 1.225"),
                   0);
  assert_non_null(strstr(out, "arc radius 2.48393365, arc half-angle 0.611 rad."));
  /* R and Theta given, the span derived: R stays, nothing said */
  assert_int_equal(run("--canopy --radius 2.5 --half-angle 0.611 --panels 240 --format json"), 0);
  assert_true(pfamt_json_number(strstr(out, "\"canopy\":"), "arc_radius") == 2.5);
  assert_string_equal(err, "");
}

/* Options the chosen input or method does not use are usage errors (exit
 * 2, one message naming the option, nothing on stdout): geometry flags
 * and --panels with --mesh, --mesh-unit and --mesh-axes with --canopy,
 * GMRES's with LU, the fast method's with dense or LU; sdf without a
 * density. With --method auto the fast method's options are taken, and
 * when dense runs a warning says they went unused (json: "method":"dense"
 * and the warning; text: the dense line says so). */
static void test_unused_options(void **state)
{
  static const struct {
    const char *args, *why;
  } cases[] = {
      {"--mesh x.obj --span 3", "--span goes with --canopy: a --mesh is solved as its file has it"},
      {"--mesh x.obj --kA 0.9", "--kA goes with --canopy"},
      {"--mesh x.obj --hstar arc", "--hstar goes with --canopy"},
      {"--mesh x.obj --panels 100", "--panels goes with --canopy"},
      {"--canopy --mesh-unit mm", "--mesh-unit goes with --mesh"},
      {"--canopy --mesh-axes frd", "--mesh-axes goes with --mesh"},
      /* the unit's name refused in pfam_length_unit's words */
      {"--mesh x.obj --mesh-unit km", "pfam-panel: --mesh-unit: PFAM_EINVAL: name: km is not m, "
                                      "cm, mm, in or ft" EINVAL_WORDS "; see --help\n"},
      {"--canopy --solver lu --tolerance 1e-8", "--tolerance goes with --solver gmres: LU does "
                                                "not iterate"},
      {"--canopy --solver lu --max-iterations 5", "--max-iterations goes with --solver gmres"},
      {"--canopy --method dense --far-tolerance 1e-3", "--far-tolerance goes with --method fast "
                                                       "or auto"},
      {"--canopy --solver lu --threads 2", "--threads goes with --method fast or auto"},
      {"--canopy --engine dense-lu --tolerance 1e-8", "--tolerance goes with --engine auto, "
                                                      "dense-gmres or fast: LU does not iterate"},
      {"--canopy --engine dense-lu --max-iterations 5", "--max-iterations goes with --engine "
                                                        "auto, dense-gmres or fast"},
      {"--canopy --engine dense-gmres --far-tolerance 1e-3", "--far-tolerance goes with --engine "
                                                             "fast or auto: the dense engines "
                                                             "have no far field"},
      {"--canopy --engine dense-lu --threads 2", "--threads goes with --engine fast or auto"},
      {"--canopy --format sdf", "--format sdf needs --density RHO in kg/m^3 (sea-level air is "
                                "1.225)"},
      {"--mesh x.obj --format sdf --mesh-unit m --mesh-axes frd", "--format sdf needs --density"},
      {"--mesh x.obj --format sdf --density 1 --mesh-axes flu", "needs --mesh-unit"},
      {"--mesh x.obj --format sdf --density 1 --mesh-unit mm", "needs --mesh-axes frd|flu"},
      /* an empty name: not a file to read or write ("pfam-panel: : PFAM_EIO: path: cannot
       * open : No such file or directory") */
      {"--mesh ''", "pfam-panel: --mesh wants a file name, or - for standard input; see --help\n"},
      {"--mesh=", "pfam-panel: --mesh wants a file name, or - for standard input; see --help\n"},
      {"--mesh x.obj --richardson --coarse ''", "pfam-panel: --coarse wants a file name, or - "
                                                "for standard input; see --help\n"},
      {"--canopy --write-mesh ''", "pfam-panel: --write-mesh wants a file name; see --help\n"},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    if (run(cases[i].args) != 2 || strncmp(err, "pfam-panel: ", 12) != 0 ||
        strstr(err, cases[i].why) == NULL) {
      print_error("'%s': want exit status 2 and '%s', got\n%s\n", cases[i].args, cases[i].why, err);
      fail();
    }
    assert_string_equal(out, "");
  }
  assert_int_equal(run("--canopy --panels 240 --far-tolerance 1e-4 --threads 2 --format json"), 0);
  assert_non_null(strstr(out, "\"method\":\"dense\""));
  assert_non_null(strstr(err, "pfam-panel: warning: --far-tolerance and --threads not used: "
                              "--method auto chose the dense method for 224 unknowns (the fast "
                              "one runs from 2000)\n"));
  assert_non_null(strstr(out, "\"warnings\":[\"warning: --far-tolerance and --threads not used"));
  assert_int_equal(run("--canopy --panels 240 --threads 2"), 0);
  assert_non_null(strstr(out, "  dense method (auto's choice: the fast method's options are not "
                              "used)\n"));
  /* the same warning for --engine auto, in its words */
  assert_int_equal(run("--canopy --panels 240 --engine auto --threads 2 --format json"), 0);
  assert_string_equal(err, "pfam-panel: warning: --threads not used: --engine auto chose the "
                           "dense-gmres engine for 224 unknowns (the fast one runs from 2000)\n");
  /* taken where they count: fast, and auto without them */
  assert_int_equal(run("--canopy --panels 240 --method fast --threads 2 --format json"), 0);
  assert_non_null(strstr(out, "\"method\":\"fast\""));
  assert_string_equal(err, "");
  assert_int_equal(run("--canopy --panels 240 --format json"), 0);
  assert_non_null(strstr(out, "\"warnings\":[]}"));
  assert_string_equal(err, "");
}

/* --engine, and --method with --solver, the same choice: each pair gives
 * the other's matrix bit for bit (the same engine runs), and the json
 * names it ("method" dense or fast, "engine" the one that ran). Auto runs
 * dense-gmres below 2000 unknowns (240 panels, and 2100 with the symmetry
 * plane: 1050) and fast from them (2100). Conflicts are usage errors. */
static void test_engines(void **state)
{
  static const struct {
    const char *a, *b, *method, *engine;
  } same[] = {
      {"", "--engine auto", "dense", "dense-gmres"},
      {"--method auto --solver gmres", "--engine dense-gmres", "dense", "dense-gmres"},
      {"--method dense", "--engine dense-gmres", "dense", "dense-gmres"},
      {"--solver lu", "--engine dense-lu", "dense", "dense-lu"},
      {"--method dense --solver lu", "--method auto --solver lu", "dense", "dense-lu"},
      {"--method fast", "--engine fast", "fast", "fast"},
  };
  char args[512], want[64];
  pfam_mat6 A, B;
  size_t i;
  (void)state;
  for (i = 0; i < sizeof same / sizeof same[0]; ++i) {
    snprintf(args, sizeof args, "--canopy --panels 240 %s --format json", same[i].a);
    assert_int_equal(run(args), 0);
    pfamt_json_matrix(out, "A", &A);
    snprintf(want, sizeof want, "\"method\":\"%s\",\"engine\":\"%s\"", same[i].method,
             same[i].engine);
    assert_non_null(strstr(out, want));
    snprintf(args, sizeof args, "--canopy --panels 240 %s --format json", same[i].b);
    assert_int_equal(run(args), 0);
    pfamt_json_matrix(out, "A", &B);
    assert_non_null(strstr(out, want));
    assert_memory_equal(&A, &B, sizeof A);
  }
  assert_int_equal(run("--canopy --panels 240 --engine dense-lu --format json"), 0);
  assert_true(pfamt_json_number(out, "iterations") == 0);
  assert_int_equal(run("--canopy --panels 2100 --format json"), 0);
  assert_non_null(strstr(out, "\"method\":\"fast\",\"engine\":\"fast\""));
  assert_true(pfamt_json_number(out, "unknowns") == 2100);
  assert_int_equal(run("--canopy --panels 2100 --symmetry --format json"), 0);
  assert_non_null(strstr(out, "\"method\":\"dense\",\"engine\":\"dense-gmres\""));
  assert_true(pfamt_json_number(out, "unknowns") == 1050);

  expect("--canopy --engine gmres", 2,
         "pfam-panel: --engine wants auto, dense-gmres, dense-lu or fast, got 'gmres'; see "
         "--help\n");
  expect("--canopy --engine fast --method fast", 2,
         "pfam-panel: --method and --engine are one choice: give --engine, or --method and "
         "--solver; see --help\n");
  expect("--canopy --solver lu --engine dense-lu", 2,
         "pfam-panel: --solver and --engine are one choice: give --engine, or --method and "
         "--solver; see --help\n");
  expect("--canopy --method fast --solver lu", 2,
         "pfam-panel: --solver lu goes with --method dense or auto: the fast method solves with "
         "GMRES, and has no matrix to factor; see --help\n");
  expect("--canopy --engine dense-lu --engine fast", 2,
         "pfam-panel: --engine given twice; see --help\n");
  assert_int_equal(run("--help"), 0);
  assert_non_null(strstr(out, "  --engine E  "));
  assert_non_null(strstr(out, "  --method dense|fast|auto  --solver gmres|lu\n"));
}

/* --richardson's coarse canopy mesh has half the resolution each way,
 * rounded up to even, and half the rings of each cap (at least 1): about
 * N panels are n = 2 round(sqrt(N / 1.2) / 2) faces around and along and
 * n / 10 rings (mesh_shapes.h), n (n + 2 rings) faces. 540: n = 22, 2
 * rings, 572 faces; coarse 12, 1: 168. 1733: n = 38, 3 rings, 1672;
 * coarse 20, 1: 440. The fine result is the run without --richardson bit
 * for bit, and A the extrapolation (N2 A2 - N1 A1) / (N2 - N1) of the two
 * printed (to rounding, 1e-13 of the largest entry). */
static void test_richardson_resolution(void **state)
{
  static const struct {
    int panels, fine, coarse;
  } cases[] = {{540, 572, 168}, {1733, 1672, 440}};
  char args[256], js[sizeof out];
  pfam_mat6 A, F, C, P;
  size_t k;
  int i, j;
  (void)state;
  for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    double big = 0.0, n1, n2;
    snprintf(args, sizeof args, "--canopy --panels %d --symmetry --richardson --format json",
             cases[k].panels);
    assert_int_equal(run(args), 0);
    memcpy(js, out, sizeof out);
    assert_true(pfamt_json_number(js, "panels") == cases[k].fine);
    assert_true(pfamt_json_number(js, "panels_coarse") == cases[k].coarse);
    pfamt_json_matrix(js, "A", &A);
    pfamt_json_matrix(js, "A_fine", &F);
    pfamt_json_matrix(js, "A_coarse", &C);
    snprintf(args, sizeof args, "--canopy --panels %d --symmetry --format json", cases[k].panels);
    assert_int_equal(run(args), 0);
    pfamt_json_matrix(out, "A", &P);
    assert_memory_equal(&F, &P, sizeof F);
    n1 = cases[k].coarse;
    n2 = cases[k].fine;
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        big = fmax(big, fabs(A.m[i][j]));
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        assert_true(fabs(A.m[i][j] - (n2 * F.m[i][j] - n1 * C.m[i][j]) / (n2 - n1)) <= 1e-13 * big);
  }
}

/* The STL reader's notes and refusals at the door: a cube with a
 * triangle of zero area (two corners equal) reads, and stderr (and json's
 * warnings) count the triangle dropped; a cube 2^20 from the origin in
 * float32 (spacing 0.125 there, 1/8 of its size) is refused, exit 1,
 * nothing on stdout. */
static void test_stl_at_the_door(void **state)
{
  char path[4096], args[8192];
  FILE *f;
  int i, k, j;
  (void)state;
  snprintf(path, sizeof path, "%s/cube-sliver.stl", dir);
  write_cube(path, 1, 12);
  f = fopen(path, "a");
  assert_non_null(f);
  fputs("solid sliver\nfacet normal 0 0 0\nouter loop\nvertex 0.5 0 0\nvertex 0.5 0 0\n"
        "vertex 1 0 0\nendloop\nendfacet\nendsolid\n",
        f);
  assert_int_equal(fclose(f), 0);
  snprintf(args, sizeof args, "--mesh \"%s\" --format json", path);
  assert_int_equal(run(args), 0);
  assert_true(pfamt_json_number(out, "panels") == 12);
  assert_non_null(strstr(err, "cube-sliver.stl: STL: 1 of its 13 triangles dropped, enclosing "
                              "nothing: 1 of zero area in the file, 0 collapsed by welding "
                              "vertices within 1.2e-07\n"));
  assert_non_null(strstr(out, "\"warnings\":[\"note: "));

  snprintf(path, sizeof path, "%s/cube-far.stl", dir);
  f = fopen(path, "wb");
  assert_non_null(f);
  {
    static const int v[8][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1},
                                {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}};
    static const int fc[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                                  {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
    fprintf(f, "%-80s", "cube far away");
    for (i = 0; i < 4; ++i)
      putc(i == 0 ? 12 : 0, f);
    for (i = 0; i < 12; ++i) {
      for (j = 0; j < 12; ++j)
        putc(0, f);
      for (k = 0; k < 3; ++k)
        for (j = 0; j < 3; ++j) { /* 2^20 + v, exact in float32, little-endian */
          const float x = (float)(1048576.0 + v[fc[i][k]][j]);
          unsigned char b[4];
          uint32_t u;
          int q;
          memcpy(&u, &x, sizeof u);
          for (q = 0; q < 4; ++q)
            b[q] = (unsigned char)(u >> (8 * q));
          fwrite(b, 1, 4, f);
        }
      putc(0, f);
      putc(0, f);
    }
  }
  assert_int_equal(fclose(f), 0);
  snprintf(args, sizeof args, "--mesh \"%s\"", path);
  assert_int_equal(run(args), 1);
  assert_string_equal(out, "");
  assert_non_null(strstr(err, "binary STL: float32 holds coordinates as far out as 1.05e+06 only "
                              "to 0.12, 0.12 of the body's size 1 (more than 2^-14)"));
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_canopy_json),
      cmocka_unit_test(test_sections),
      cmocka_unit_test(test_write_and_read_mesh),
      cmocka_unit_test(test_richardson),
      cmocka_unit_test(test_bad_meshes),
      cmocka_unit_test(test_usage_and_values),
      cmocka_unit_test(test_stdout_errors),
      cmocka_unit_test(test_write_mesh_errors),
      cmocka_unit_test(test_edge_values),
      cmocka_unit_test(test_mesh_sources),
      cmocka_unit_test(test_richardson_refusals),
      cmocka_unit_test(test_coarse_somewhere),
      cmocka_unit_test(test_csv_and_sdf),
      cmocka_unit_test(test_sdf_ref),
      cmocka_unit_test(test_mesh_axes),
      cmocka_unit_test(test_enclosed_air),
      cmocka_unit_test(test_stl_mesh),
      cmocka_unit_test(test_mesh_unit),
      cmocka_unit_test(test_centres_upside_down),
      cmocka_unit_test(test_canopy_solved),
      cmocka_unit_test(test_unused_options),
      cmocka_unit_test(test_engines),
      cmocka_unit_test(test_richardson_resolution),
      cmocka_unit_test(test_stl_at_the_door),
  };
  if (argc != 3) {
    fprintf(stderr, "usage: test_panel_cli PFAM_PANEL SCRATCH_DIR\n");
    return 2;
  }
  prog = argv[1];
  dir = argv[2];
  return cmocka_run_group_tests_name("panel_cli", tests, NULL, NULL);
}
