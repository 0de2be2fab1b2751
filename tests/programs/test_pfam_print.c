/*
 * test_pfam_print.c: pfam-print, run as a user would run it.
 *
 * argv[1]: the pfam-print executable; argv[2]: a scratch directory.
 * Every number printed in JSON, CSV and SDF (17 significant digits) must read
 * back as exactly the double the library computes for the same inputs. The
 * SDF element is checked against SDFormat's layout (the 21 names of its
 * <fluid_added_mass>, in the order of the SDFormat 1.10 specification,
 * inertial.sdf) and against T A T^T computed here from the JSON. Output
 * that cannot be written gives exit status 1; edge values of every numeric
 * flag give a clear status, never a NaN.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pfam_test.h"

static const char *prog, *dir;
static char out[65536], err[65536];

/* Runs pfam-print with args; returns its exit status. */
static int run(const char *args)
{
  return pfamt_run(prog, args, dir, "pfam-print", out, sizeof out, err, sizeof err);
}

/* The canopy pfam-print uses with no geometry flag: the paper's span and
 * half-angle, the radius derived from b = 2 R sin(Theta) + t. */
static pfam_canopy default_canopy(void)
{
  pfam_canopy c;
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &c, NULL), PFAM_OK);
  return c;
}

/* the eight terms of a json output, bit for bit */
static void json_terms(const char *s, const pfam_terms *t)
{
  assert_true(pfamt_json_number(s, "m11") == t->m[0]);
  assert_true(pfamt_json_number(s, "m22") == t->m[1]);
  assert_true(pfamt_json_number(s, "m33") == t->m[2]);
  assert_true(pfamt_json_number(s, "I11") == t->I[0]);
  assert_true(pfamt_json_number(s, "I22") == t->I[1]);
  assert_true(pfamt_json_number(s, "I33") == t->I[2]);
  assert_true(pfamt_json_number(s, "a_pc") == t->a_pc);
  assert_true(pfamt_json_number(s, "a_rc") == t->a_rc);
}

/* The entry names of SDFormat's <fluid_added_mass>, as its specification
 * (sdf/1.10/inertial.sdf) lists them: the upper triangle, row by row, of
 * the matrix in the order x y z p q r. */
static const char *const sdf_names[21] = {"xx", "xy", "xz", "xp", "xq", "xr", "yy",
                                          "yz", "yp", "yq", "yr", "zz", "zp", "zq",
                                          "zr", "pp", "pq", "pr", "qq", "qr", "rr"};

/* Reads an SDF document of comments and one <fluid_added_mass> element
 * holding leaf elements of numbers: every tag balanced, each comment free
 * of "--", nothing but white space outside the element. The leaves' names
 * go to names (in order) and their numbers to v; returns how many, or -1
 * for a document that is not of that form. */
static int sdf_read(const char *s, char names[][16], double v[], int cap)
{
  const char *p = s;
  int n = 0, roots = 0;
  for (;;) {
    while (*p == ' ' || *p == '\n')
      ++p;
    if (*p == '\0')
      return roots == 1 ? n : -1;
    if (strncmp(p, "<!--", 4) == 0) {
      const char *e = strstr(p + 4, "--");
      if (e == NULL || e[2] != '>')
        return -1; /* "--" inside a comment, or no end */
      p = e + 3;
      continue;
    }
    if (strncmp(p, "<fluid_added_mass>", 18) != 0 || roots++ > 0)
      return -1;
    p += 18;
    for (;;) {
      char name[16], close[24], *end;
      size_t k = 0;
      while (*p == ' ' || *p == '\n')
        ++p;
      if (strncmp(p, "</fluid_added_mass>", 19) == 0) {
        p += 19;
        break;
      }
      if (*p++ != '<')
        return -1;
      while (*p >= 'a' && *p <= 'z' && k + 1 < sizeof name)
        name[k++] = *p++;
      name[k] = '\0';
      if (k == 0 || *p++ != '>' || n >= cap)
        return -1;
      v[n] = strtod(p, &end);
      if (end == p)
        return -1;
      snprintf(close, sizeof close, "</%s>", name);
      if (strncmp(end, close, strlen(close)) != 0)
        return -1; /* unbalanced, or more than a number inside */
      p = end + strlen(close);
      memcpy(names[n++], name, k + 1);
    }
  }
}

/* The matrix of an SDF element whose entries are exactly sdf_names[], in
 * order; fails the test otherwise. */
static void sdf_matrix(const char *s, pfam_mat6 *L)
{
  char names[32][16];
  double v[32];
  int i, j, k = 0;
  assert_int_equal(sdf_read(s, names, v, 32), 21);
  for (i = 0; i < 6; ++i)
    for (j = i; j < 6; ++j, ++k) {
      assert_string_equal(names[k], sdf_names[k]);
      L->m[i][j] = L->m[j][i] = v[k];
    }
}

/* T A T^T with T = diag(1, -1, -1, 1, -1, -1), entry by entry: the
 * components v, w, q, r (1, 2, 4, 5) point the other way in the link frame
 * (x forward, y left, z up), which is the body frame turned 180 degrees
 * about x. Written as the matrix product, not as the sign rule. */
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

static void expect(pfam_canopy c, int flat, double rho, const double o[3], pfam_terms *t,
                   pfam_mat6 *A)
{
  assert_status(flat ? pfam_flat_terms(&c, t, NULL) : pfam_arched_terms(&c, t, NULL), PFAM_OK);
  assert_status(pfam_matrix(t, rho, o, A, NULL), PFAM_OK);
}

static void test_default_table(void **state)
{
  pfam_canopy c = default_canopy();
  const double o[3] = {0, 0, 0};
  pfam_terms t;
  pfam_mat6 A;
  char cell[64];
  const char *row;
  (void)state;
  assert_int_equal(run(""), 0);
  assert_string_equal(err, "");
  expect(c, 0, 1.0, o, &t, &A);
  assert_non_null(strstr(out, "arched-wing model"));
  row = strstr(out, "\n  u ");
  assert_non_null(row);
  snprintf(cell, sizeof cell, " %12.6g", A.m[0][0]);
  assert_non_null(strstr(row, cell));
  snprintf(cell, sizeof cell, " %12.6g", A.m[0][4]);
  assert_non_null(strstr(row, cell));
  snprintf(cell, sizeof cell, "a_pc %-12.6g", t.a_pc);
  assert_non_null(strstr(out, cell));
}

static void test_json(void **state)
{
  pfam_canopy c;
  const double o[3] = {0.1, -0.2, 0.3};
  pfam_terms t;
  pfam_mat6 A;
  const char *p;
  int i, j;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(4.0, 1.2, 0.2, 0.5, &c, NULL), PFAM_OK);
  c.hstar = PFAM_HSTAR_ARC;
  c.k_A = 0.848;
  assert_int_equal(run("--span 4 --chord=1.2 --thickness 0.2 --half-angle 0.5 "
                       "--hstar arc --kA 0.848 --density 1.225 --ref 0.1,-0.2,0.3 --format json"),
                   0);
  assert_true(pfamt_json_object(out));
  expect(c, 0, 1.225, o, &t, &A);
  assert_non_null(strstr(out, "\"model\":\"barrows\""));
  assert_non_null(strstr(out, "\"hstar\":\"arc\""));
  json_terms(out, &t);
  assert_true(pfamt_json_number(out, "density") == 1.225);
  assert_true(pfamt_json_number(out, "k_A") == 0.848);
  p = strstr(out, "\"A\":[");
  assert_non_null(p);
  p += 5;
  for (i = 0; i < 6; ++i) {
    assert_true(*p == '[');
    ++p;
    for (j = 0; j < 6; ++j) {
      char *end;
      double v = strtod(p, &end);
      assert_true(v == A.m[i][j]);
      p = end + 1; /* ',' or ']' */
    }
    if (*p == ',')
      ++p;
  }
}

static void test_flat_and_degrees(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.0);
  const double o[3] = {0, 0, 0};
  pfam_terms t;
  pfam_mat6 A;
  (void)state;
  assert_int_equal(run("--flat --format json"), 0);
  assert_true(pfamt_json_object(out));
  assert_non_null(strstr(out, "\"model\":\"flat\""));
  expect(c, 1, 1.0, o, &t, &A);
  assert_true(pfamt_json_number(out, "m11") == t.m[0]);
  assert_true(pfamt_json_number(out, "arc_half_angle") == 0.0);

  assert_int_equal(run("--half-angle-deg 90 --radius 1.5 --format json"), 0);
  assert_rel(pfamt_json_number(out, "arc_half_angle"), 1.5707963267948966, TOL_2EPS);
}

/* --model: barrows (= arched), flat, lissaman-brown (corrected: below) */
static void test_models(void **state)
{
  pfam_canopy c = default_canopy();
  pfam_terms t;
  (void)state;
  assert_int_equal(run("--model lissaman-brown --format json"), 0);
  assert_true(pfamt_json_object(out));
  assert_non_null(strstr(out, "\"model\":\"lissaman-brown\""));
  assert_status(pfam_lissaman_brown_terms(&c, &t, NULL), PFAM_OK);
  assert_true(pfamt_json_number(out, "m22") == t.m[1]);
  assert_true(pfamt_json_number(out, "a_rc") == t.a_rc);
  assert_int_equal(run("--model lissaman-brown"), 0);
  assert_non_null(strstr(out, "Lissaman and Brown (1993)"));
  assert_int_equal(run("--model ellipsoid"), 2);
}

/* the corrected model's terms for canopy c, and its matrix about o */
static void expect_corrected(pfam_canopy c, double rho, const double o[3], pfam_terms *t,
                             pfam_mat6 *A)
{
  assert_status(pfam_corrected_terms(&c, t, NULL), PFAM_OK);
  assert_status(pfam_matrix(t, rho, o, A, NULL), PFAM_OK);
}

/* --model corrected on the default canopy (b/c = 3, t/c = 0.15, Theta = 35
 * deg: inside the fitted box), in every format: the numbers are
 * pfam_corrected_terms' and pfam_matrix's of them, bit for bit in json, csv
 * and sdf (17 digits) and to the printed 6 digits in text. */
static void test_corrected(void **state)
{
  pfam_canopy c = default_canopy();
  const double o[3] = {0.1, -0.2, 0.3};
  pfam_terms t, ta;
  pfam_mat6 A, J, L, W;
  char cell[64], *p;
  int i, j;
  (void)state;
  expect_corrected(c, 1.225, o, &t, &A);
  /* the model is not Barrows' own: at least one term differs */
  assert_status(pfam_arched_terms(&c, &ta, NULL), PFAM_OK);
  assert_true(t.m[1] != ta.m[1]);

  assert_int_equal(run("--model corrected --density 1.225 --ref 0.1,-0.2,0.3 --format json"), 0);
  assert_string_equal(err, "");
  assert_true(pfamt_json_object(out));
  assert_non_null(strstr(out, "{\"model\":\"corrected\","));
  json_terms(out, &t);
  pfamt_json_matrix(out, "A", &J);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      assert_true(J.m[i][j] == A.m[i][j] + 0.0); /* -0 prints as 0 */

  /* csv: the model's name, then m11 ... a_rc after the 13 columns before */
  assert_int_equal(run("--model corrected --density 1.225 --ref 0.1,-0.2,0.3 --format csv"), 0);
  assert_string_equal(err, "");
  p = strchr(out, '\n');
  assert_non_null(p);
  assert_true(strncmp(p + 1, "corrected,", 10) == 0);
  for (i = 0; i < 13; ++i)
    p = strchr(p + 1, ',');
  ++p;
  {
    const double want[8] = {t.m[0], t.m[1], t.m[2], t.I[0], t.I[1], t.I[2], t.a_pc, t.a_rc};
    for (i = 0; i < 8; ++i) {
      char *end;
      assert_true(strtod(p, &end) == want[i]);
      assert_true(*end == ',');
      p = end + 1;
    }
    for (i = 0; i < 36; ++i) {
      char *end;
      assert_true(strtod(p, &end) == A.m[i / 6][i % 6] + 0.0);
      p = end + 1;
    }
  }

  /* sdf: T A T^T of the same matrix, and the model's title in the comment */
  assert_int_equal(run("--model corrected --density 1.225 --ref 0.1,-0.2,0.3 --format sdf"), 0);
  assert_string_equal(err, "");
  assert_non_null(strstr(out, "pfam-print: corrected model (Barrows 2002 with factors fitted "
                              "to the panel method), density 1.225 kg/m^3."));
  sdf_matrix(out, &L);
  link_frame(&A, &W);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      assert_true(L.m[i][j] == W.m[i][j] + 0.0);

  /* text: the title, the terms and the matrix to the printed digits */
  assert_int_equal(run("--model corrected --density 1.225 --ref 0.1,-0.2,0.3"), 0);
  assert_string_equal(err, "");
  assert_non_null(strstr(out, ": corrected model (Barrows 2002 with factors fitted to the panel "
                              "method) (--model corrected)\n"));
  assert_non_null(strstr(out, "(k_A, k_B and h* are checked but not used: the fit replaces"));
  snprintf(cell, sizeof cell, "m11  %-12.6g m22  %-12.6g m33  %.6g\n", t.m[0], t.m[1], t.m[2]);
  assert_non_null(strstr(out, cell));
  snprintf(cell, sizeof cell, "I11  %-12.6g I22  %-12.6g I33  %.6g\n", t.I[0], t.I[1], t.I[2]);
  assert_non_null(strstr(out, cell));
  snprintf(cell, sizeof cell, "a_pc %-12.6g a_rc %-12.6g", t.a_pc, t.a_rc);
  assert_non_null(strstr(out, cell));
  p = strstr(out, "\n  v ");
  assert_non_null(p);
  snprintf(cell, sizeof cell, " %12.6g", A.m[1][3]);
  assert_non_null(strstr(p, cell));

  /* the box's edges are inside: b/c = 2 and 6, t/c = 0.08 and 0.25,
   * Theta = 0 (a flat wing with R = 0) and 60 deg */
  {
    static const char *const inside[] = {
        "--span 2 --chord 1 --thickness 0.15 --half-angle-deg 35",
        "--span 6 --chord 1 --thickness 0.15 --half-angle-deg 35",
        "--span 3 --chord 1 --thickness 0.08 --half-angle-deg 35",
        "--span 3 --chord 1 --thickness 0.25 --half-angle-deg 35",
        "--half-angle 0 --radius 0",
        "--half-angle-deg 60",
    };
    size_t k;
    for (k = 0; k < sizeof inside / sizeof inside[0]; ++k) {
      char args[256];
      snprintf(args, sizeof args, "--model corrected %s --format json", inside[k]);
      if (run(args) != 0) {
        print_error("'%s': %s\n", args, err);
        fail();
      }
      assert_true(pfamt_json_object(out));
    }
  }
}

/* Outside the fitted box, --model corrected refuses the canopy in every
 * format: exit status 1, nothing on stdout, and a message with the box and
 * the quantity outside it; never an extrapolation. A canopy outside its own
 * domain is refused as for the other models. */
static void test_corrected_outside_box(void **state)
{
  static const char hint[] = "; use --model barrows, or the panel method, pfam-panel\n";
  const double deg = 3.14159265358979323846 / 180.0;
  /* each command line and the canopy it makes: b, c, t and Theta (R
   * derived), or with R given the span derived */
  static const struct {
    const char *args;
    double b, c, t, x;
    int radius_given;
  } cases[] = {
      {"--span 7.2", 7.2, 1.0, 0.15, 0.611, 0},
      {"--span 3 --chord 2", 3.0, 2.0, 0.15, 0.611, 0},
      {"--span 6.1 --chord 1", 6.1, 1.0, 0.15, 0.611, 0},
      {"--thickness 0.3", 3.0, 1.0, 0.3, 0.611, 0},
      {"--thickness 0.05", 3.0, 1.0, 0.05, 0.611, 0},
      {"--half-angle-deg 70", 3.0, 1.0, 0.15, -70.0, 0},
      {"--half-angle 1.5 --radius 1.6", 0.0, 1.0, 0.15, 1.5, 1},
      /* both b/c and t/c outside: b/c is named first, as pfam_corrected_check does */
      {"--span 8 --thickness 0.01", 8.0, 1.0, 0.01, 0.611, 0},
  };
  static const char *const fmt[] = {"", " --format json", " --format csv",
                                    " --format sdf --density 1.225"};
  size_t i, f;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    char args[256], line[1024], want[1100];
    pfam_canopy c;
    pfam_diag d = {0};
    /* the words are the library's: the same line as pfam_diag_format's */
    if (cases[i].radius_given)
      assert_status(pfam_canopy_make(2.0 * 1.6 * sin(1.5) + cases[i].t, cases[i].c, cases[i].t, 1.6,
                                     cases[i].x, &c, NULL),
                    PFAM_OK);
    else
      assert_status(pfam_canopy_from_span_angle(cases[i].b, cases[i].c, cases[i].t,
                                                cases[i].x < 0.0 ? -cases[i].x * deg : cases[i].x,
                                                &c, NULL),
                    PFAM_OK);
    assert_status(pfam_corrected_check(&c, &d), PFAM_EDOM);
    (void)pfam_diag_format(&d, "pfam-print", line, sizeof line);
    snprintf(want, sizeof want, "%s%s", line, hint);
    assert_non_null(strstr(want, "is outside the corrected model's fitted box, b/c in [2, 6], t/c "
                                 "in [0.08, 0.25] and Theta in [0, 60 deg]"));
    for (f = 0; f < sizeof fmt / sizeof fmt[0]; ++f) {
      snprintf(args, sizeof args, "--model corrected %s%s", cases[i].args, fmt[f]);
      if (run(args) != 1 || strcmp(err, want) != 0) {
        print_error("'%s': want exit status 1 and\n%sgot\n%s\n", args, want, err);
        fail();
      }
      assert_string_equal(out, "");
    }
    /* the same canopy with Barrows' model is fine */
    snprintf(args, sizeof args, "--model barrows %s --format json", cases[i].args);
    assert_int_equal(run(args), 0);
  }
  assert_int_equal(run("--model corrected --span 7.2"), 1);
  assert_string_equal(err, "pfam-print: PFAM_EDOM: span: b/c = 7.2 is outside the corrected "
                           "model's fitted box, b/c in [2, 6], t/c in [0.08, 0.25] and Theta in "
                           "[0, 60 deg] (finite input outside the model's domain); use --model "
                           "barrows, or the panel method, pfam-panel\n");
  /* just outside a bound, by more than the 1e-9 the library allows: the
   * ratio is printed to 12 digits, not as the bound itself */
  assert_int_equal(run("--model corrected --span 6.00000001"), 1);
  assert_non_null(strstr(err, "b/c = 6.00000001 is outside"));
  /* within 1e-9 of the bound: inside */
  assert_int_equal(run("--model corrected --span 6.000000001 --format json"), 0);
  /* the canopy's own domain comes first, and is said as for the other models */
  assert_int_equal(run("--model corrected --span -1"), 1);
  assert_string_equal(err, "pfam-print: PFAM_EDOM: span: b = -1 is not more than the thickness, "
                           "0.15 (finite input outside the model's domain)\n");
  assert_int_equal(run("--model corrected --thickness nan"), 1);
  assert_string_equal(err, "pfam-print: PFAM_ENONFINITE: thickness: thickness = nan (NaN or "
                           "infinite input)\n");
  /* k_B, which the model does not use, is refused as an option, not checked */
  assert_int_equal(run("--model corrected --kB nan"), 2);
}

/* Every model name round-trips: --model X prints X in json, csv and text,
 * and what is printed is accepted back by --model with the same result
 * (arched is another name for barrows, which is what is printed). */
static void test_model_names(void **state)
{
  static const struct {
    const char *arg, *printed;
  } names[] = {
      {"--model barrows", "barrows"},
      {"--model flat", "flat"},
      {"--model lissaman-brown", "lissaman-brown"},
      {"--model corrected", "corrected"},
      {"--model arched", "barrows"},
      {"--flat", "flat"},
      {"", "barrows"},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
    char args[256], want[128], first[sizeof out];
    snprintf(args, sizeof args, "%s --format json", names[i].arg);
    assert_int_equal(run(args), 0);
    snprintf(want, sizeof want, "{\"model\":\"%s\",", names[i].printed);
    if (strncmp(out, want, strlen(want)) != 0) {
      print_error("'%s': want %s, got %.60s\n", names[i].arg, want, out);
      fail();
    }
    memcpy(first, out, sizeof out);
    /* fed back, the printed name gives the same document */
    snprintf(args, sizeof args, "--model %s --format json", names[i].printed);
    assert_int_equal(run(args), 0);
    assert_string_equal(out, first);

    snprintf(args, sizeof args, "%s --format csv", names[i].arg);
    assert_int_equal(run(args), 0);
    snprintf(want, sizeof want, "\n%s,", names[i].printed);
    assert_non_null(strstr(out, want));

    assert_int_equal(run(names[i].arg), 0);
    snprintf(want, sizeof want, " (--model %s)\n", names[i].printed);
    assert_non_null(strstr(out, want));
  }
}

/* CSV: one header line of named columns and one data line; every number
 * reads back as the library's double for the same inputs. */
static void test_csv(void **state)
{
  pfam_canopy c;
  const double o[3] = {0.25, -0.5, -1.0};
  pfam_terms t;
  pfam_mat6 A;
  char header[2048], *p, *nl;
  const char *names[21 + 36 + 11];
  double want[21 + 36 + 11];
  pfam_mat6 Ac, AG;
  double G[3];
  int i, j, k = 0;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(4.0, 1.2, 0.2, 0.5, &c, NULL), PFAM_OK);
  c.hstar = PFAM_HSTAR_ARC;
  assert_int_equal(run("--format csv --span 4 --chord 1.2 --thickness 0.2 --half-angle 0.5 "
                       "--hstar arc --density 1.225 --ref 0.25,-0.5,-1"),
                   0);
  assert_string_equal(err, "");
  expect(c, 0, 1.225, o, &t, &A);
  /* the header: the columns --help lists, then A11 ... A66 row by row */
  snprintf(header, sizeof header, "%s",
           "model,span,chord,thickness,arc_radius,arc_half_angle,k_A,k_B,hstar,density,ref_x,"
           "ref_y,ref_z,m11,m22,m33,I11,I22,I33,a_pc,a_rc");
  for (i = 1; i <= 6; ++i)
    for (j = 1; j <= 6; ++j)
      snprintf(header + strlen(header), sizeof header - strlen(header), ",A%d%d", i, j);
  strcat(header, ",air_volume,air_mass,air_x,air_y,air_z,air_Jxx,air_Jyy,air_Jzz,air_Jxy,"
                 "air_Jxz,air_Jyz\n");
  assert_true(strncmp(out, header, strlen(header)) == 0);
  p = out + strlen(header);
  nl = strchr(p, '\n');
  assert_non_null(nl);
  assert_true(nl[1] == '\0'); /* two lines, no more */
  assert_true(strncmp(p, "barrows,", 8) == 0);
  p += 8;
  {
    const double geo[7] = {c.span,           c.chord, c.thickness, c.arc_radius,
                           c.arc_half_angle, c.k_A,   c.k_B};
    for (i = 0; i < 7; ++i) {
      char *end;
      assert_true(strtod(p, &end) == geo[i]);
      assert_true(*end == ',');
      p = end + 1;
    }
    assert_true(strncmp(p, "arc,", 4) == 0);
    p += 4;
  }
  names[k] = "density", want[k++] = 1.225;
  names[k] = "ref_x", want[k++] = o[0];
  names[k] = "ref_y", want[k++] = o[1];
  names[k] = "ref_z", want[k++] = o[2];
  for (i = 0; i < 3; ++i)
    names[k] = "m", want[k++] = t.m[i];
  for (i = 0; i < 3; ++i)
    names[k] = "I", want[k++] = t.I[i];
  names[k] = "a_pc", want[k++] = t.a_pc;
  names[k] = "a_rc", want[k++] = t.a_rc;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      names[k] = "A", want[k++] = A.m[i][j];
  /* the enclosed air, as --help defines its columns: the air of unit
   * density about c gives the volume and the centroid, about the centroid
   * the inertia per unit density; mass and inertia are those times rho */
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, (const double[3]){0, 0, 0}, &Ac, NULL), PFAM_OK);
  G[0] = Ac.m[1][5] / Ac.m[0][0] + 0.0;
  G[1] = -Ac.m[0][5] / Ac.m[0][0] + 0.0;
  G[2] = Ac.m[0][4] / Ac.m[0][0];
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, G, &AG, NULL), PFAM_OK);
  names[k] = "air_volume", want[k++] = Ac.m[0][0];
  names[k] = "air_mass", want[k++] = 1.225 * Ac.m[0][0];
  for (i = 0; i < 3; ++i)
    names[k] = "air_G", want[k++] = G[i];
  for (i = 0; i < 3; ++i)
    names[k] = "air_J", want[k++] = 1.225 * AG.m[3 + i][3 + i];
  names[k] = "air_Jxy", want[k++] = 1.225 * AG.m[3][4] + 0.0;
  names[k] = "air_Jxz", want[k++] = 1.225 * AG.m[3][5] + 0.0;
  names[k] = "air_Jyz", want[k++] = 1.225 * AG.m[4][5] + 0.0;
  for (i = 0; i < k; ++i) {
    char *end;
    const double v = strtod(p, &end);
    if (end == p || v != want[i] || *end != (i + 1 < k ? ',' : '\n')) {
      print_error("column %d (%s): want %.17g, got '%.30s'\n", i, names[i], want[i], p);
      fail();
    }
    p = end + 1;
  }
  assert_null(strstr(out, "-0,")); /* zeros print as 0 */
}

/* SDF: the 21 entries of SDFormat's <fluid_added_mass>, in its order, each
 * equal to the entry of T A T^T computed here from the JSON of the same
 * run (the link frame is the body frame turned 180 degrees about x); the
 * entries with one index among v w q r are those that change sign, which
 * the paper's wing shows on A15 and A24. */
static void test_sdf(void **state)
{
  const char *const cases[] = {"--density 1", "--ref 0.1,-0.2,0.3 --density 1.225",
                               "--model lissaman-brown --ref 0,0,-2.3 --density 1.1",
                               "--model corrected --ref 0,0,-2.3 --density 1.225",
                               "--flat --ref -0.4,0.7,0.2 --density 0.9"};
  size_t n;
  (void)state;
  for (n = 0; n < sizeof cases / sizeof cases[0]; ++n) {
    char args[256];
    pfam_mat6 A, L, W;
    int i, j, flips = 0;
    snprintf(args, sizeof args, "%s --format json", cases[n]);
    assert_int_equal(run(args), 0);
    pfamt_json_matrix(out, "A", &A);
    snprintf(args, sizeof args, "%s --format sdf", cases[n]);
    assert_int_equal(run(args), 0);
    assert_string_equal(err, "");
    sdf_matrix(out, &L);
    link_frame(&A, &W);
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j) {
        if (L.m[i][j] != W.m[i][j]) {
          print_error("'%s': %s: want %.17g, got %.17g\n", cases[n],
                      sdf_names[i <= j ? i * 6 - i * (i - 1) / 2 + (j - i)
                                       : j * 6 - j * (j - 1) / 2 + (i - j)],
                      W.m[i][j], L.m[i][j]);
          fail();
        }
        if (A.m[i][j] != 0.0 && L.m[i][j] == -A.m[i][j])
          ++flips;
      }
    assert_true(flips > 0);
    assert_null(strstr(out, "-0<")); /* a zero that changed sign prints as 0 */
  }
  /* the paper's wing about c: A15 = -m11 a_pc, A24 = m22 a_rc (Eq. 29)
   * become xq = +m11 a_pc and yp = -m22 a_rc */
  {
    pfam_canopy c = default_canopy();
    const double o[3] = {0, 0, 0};
    pfam_terms t;
    pfam_mat6 A, L;
    expect(c, 0, 1.0, o, &t, &A);
    assert_int_equal(run("--format sdf --density 1"), 0);
    sdf_matrix(out, &L);
    assert_rel(L.m[0][4], t.m[0] * t.a_pc, TOL_2EPS);
    assert_rel(L.m[1][3], -t.m[1] * t.a_rc, TOL_2EPS);
    assert_true(L.m[0][4] > 0.0 && A.m[0][4] < 0.0);
    assert_non_null(strstr(out, "<!-- parafoil_am "));
    assert_non_null(strstr(out, "About O = (0, 0, 0)"));
  }
}

/* --ref moves the SDF element as a rigid body would: the element about
 * O = d (body axes) equals the one about c moved by pfam_translate in the
 * link frame to T3 d = (d_x, -d_y, -d_z), which is where O lies in the link
 * frame's axes. */
static void test_sdf_ref(void **state)
{
  const double d[3] = {0.3, -0.45, -1.6};
  const double d_link[3] = {0.3, 0.45, 1.6};
  pfam_mat6 L0, Ld, M;
  (void)state;
  assert_int_equal(run("--format sdf --density 1.225"), 0);
  sdf_matrix(out, &L0);
  assert_int_equal(run("--format sdf --density 1.225 --ref 0.3,-0.45,-1.6"), 0);
  sdf_matrix(out, &Ld);
  assert_non_null(strstr(out, "About O = (0.3, -0.45, -1.6) m from the confluence point"));
  assert_status(pfam_translate(&L0, d_link, &M, NULL), PFAM_OK);
  assert_mat6(&Ld, &M, TOL_256EPS);
  /* and moved the wrong way (by d itself, ignoring the turn) it differs */
  assert_status(pfam_translate(&L0, d, &M, NULL), PFAM_OK);
  assert_true(fabs(M.m[0][4] - Ld.m[0][4]) > 0.1 * fabs(Ld.m[0][4]));
}

/* The SDF reader of these tests refuses what is not of the form it checks */
/* The air the canopy encloses, at the density of the apparent mass: its
 * volume against Pappus's theorem for the torus segment and its two
 * half-ellipsoid caps, V = pi a h 2 R Theta + (4/3) pi a h^2 with a = c/2,
 * h = t/2 (b - t in place of 2 R Theta for the flat wing), to 1e-13; the
 * flat wing's centroid at height R above c (docs/conventions.md), the
 * arched one's on the z axis between the arc's chord and its crown; the
 * 6x6 about O the rigid body of that mass, centroid and inertia
 * (pfam_rigid_matrix, 1e-13); json, csv, text and the sdf comment showing
 * the same numbers. */
static void test_enclosed_air(void **state)
{
  static const struct {
    const char *args;
    double b, c, t, R, th; /* the canopy the program uses */
  } cases[] = {
      {"", 3.0, 1.0, 0.15, 2.85 / (2.0 * 0.5736868215480125), 0.611},
      {"--flat --radius 2.5", 3.0, 1.0, 0.15, 2.5, 0.0},
      {"--span 4 --chord 1.2 --thickness 0.2 --half-angle 0.9", 4.0, 1.2, 0.2,
       3.8 / (2.0 * 0.78332690962748341), 0.9},
  };
  const double rho = 1.225, o[3] = {0.1, -0.2, 0.3};
  size_t n;
  (void)state;
  for (n = 0; n < sizeof cases / sizeof cases[0]; ++n) {
    const double pi = 3.14159265358979323846, a = 0.5 * cases[n].c, h = 0.5 * cases[n].t;
    const double len = cases[n].th > 0.0 ? 2.0 * cases[n].R * cases[n].th : cases[n].b - cases[n].t;
    const double V = pi * a * h * len + 4.0 / 3.0 * pi * a * h * h;
    char args[512], js[sizeof out], cell[512];
    const char *e, *p;
    double vol, mass, G[3], r[3];
    pfam_mat3 J;
    pfam_mat6 A, R6;
    int i, j;
    snprintf(args, sizeof args, "%s --density 1.225 --ref 0.1,-0.2,0.3 --format json",
             cases[n].args);
    assert_int_equal(run(args), 0);
    assert_true(pfamt_json_object(out));
    memcpy(js, out, sizeof out);
    e = strstr(js, "\"enclosed_air\":{");
    assert_non_null(e);
    vol = pfamt_json_number(e, "volume");
    mass = pfamt_json_number(e, "mass");
    assert_rel(vol, V, 1e-13);
    assert_rel(mass, rho * vol, TOL_2EPS);
    p = strstr(e, "\"centroid\":[");
    assert_non_null(p);
    p += strlen("\"centroid\":[");
    for (i = 0; i < 3; ++i) {
      char *end;
      G[i] = strtod(p, &end);
      p = end + 1;
    }
    assert_true(G[0] == 0.0 && G[1] == 0.0);
    if (cases[n].th == 0.0)
      assert_rel(G[2], -cases[n].R, TOL_16EPS);
    else
      assert_true(-G[2] > cases[n].R * cos(cases[n].th) && -G[2] < cases[n].R + h);
    p = strstr(e, "\"J_centroid\":[");
    assert_non_null(p);
    p += strlen("\"J_centroid\":[");
    for (i = 0; i < 3; ++i) {
      ++p; /* [ */
      for (j = 0; j < 3; ++j) {
        char *end;
        J.m[i][j] = strtod(p, &end);
        p = end + 1;
      }
      ++p; /* , or ] */
    }
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j)
        assert_true(i == j ? J.m[i][j] > 0.0 : J.m[i][j] == 0.0); /* the canopy's symmetry */
    pfamt_json_matrix(e, "A", &A);
    for (i = 0; i < 3; ++i)
      r[i] = G[i] - o[i];
    assert_status(pfam_rigid_matrix(mass, r, &J, &R6, NULL), PFAM_OK);
    assert_mat6(&A, &R6, 1e-13);

    /* csv: the same numbers, in its last eleven columns */
    snprintf(args, sizeof args, "%s --density 1.225 --ref 0.1,-0.2,0.3 --format csv",
             cases[n].args);
    assert_int_equal(run(args), 0);
    {
      const double want[11] = {vol,       mass,      G[0],      G[1],      G[2],     J.m[0][0],
                               J.m[1][1], J.m[2][2], J.m[0][1], J.m[0][2], J.m[1][2]};
      int commas = 0;
      p = strchr(out, '\n') + 1;
      for (; commas < 21 + 36; ++p)
        commas += *p == ',';
      for (i = 0; i < 11; ++i) {
        char *end;
        assert_true(strtod(p, &end) == want[i]);
        assert_true(*end == (i < 10 ? ',' : '\n'));
        p = end + 1;
      }
    }
    /* text */
    snprintf(args, sizeof args, "%s --density 1.225 --ref 0.1,-0.2,0.3", cases[n].args);
    assert_int_equal(run(args), 0);
    assert_non_null(strstr(out, "enclosed air (real mass"));
    snprintf(cell, sizeof cell, "volume %-12.6g mass %-12.6g at density 1.225", vol, mass);
    assert_non_null(strstr(out, cell));
    assert_null(strstr(out, "-0 "));
    /* the sdf comment: the centroid from the link origin, in the link frame */
    snprintf(args, sizeof args, "%s --density 1.225 --ref 0.1,-0.2,0.3 --format sdf",
             cases[n].args);
    assert_int_equal(run(args), 0);
    snprintf(cell, sizeof cell,
             "mass %.9g, volume %.9g, centroid (%.9g, %.9g, %.9g)\n"
             "     from the link origin in the link frame",
             mass, vol, r[0] + 0.0, -r[1] + 0.0, -r[2] + 0.0);
    assert_non_null(strstr(out, cell));
    assert_true(-r[2] > 0.0); /* above the origin: z up */
  }
  /* an arc of radius 0.07 below t/2 = 0.075: the parametric matrix exists,
   * the body does not (its sections cross the axis through c). The matrix
   * is printed without the air, in every format, and stderr says why. */
  {
    static const char *const fmt[] = {"json", "csv", "sdf", "text"};
    const char *tail;
    size_t f;
    for (f = 0; f < 4; ++f) {
      char args[256];
      snprintf(args, sizeof args, "--half-angle 1.5 --radius 0.07 --format %s%s", fmt[f],
               f == 2 ? " --density 1" : "");
      assert_int_equal(run(args), 0);
      assert_non_null(strstr(err, "pfam-print: no enclosed air: span: the arc's radius (b - t)/(2 "
                                  "sin Theta) = 0.07 is below t/2 = 0.075"));
      assert_null(strstr(out, "nan"));
    }
    assert_int_equal(run("--half-angle 1.5 --radius 0.07 --format json"), 0);
    assert_true(pfamt_json_object(out));
    assert_non_null(strstr(out, "\"A\":[["));
    assert_null(strstr(out, "enclosed_air"));
    assert_int_equal(run("--half-angle 1.5 --radius 0.07 --format csv"), 0);
    tail = out + strlen(out) - 12;
    assert_string_equal(tail, ",,,,,,,,,,,\n"); /* the eleven air columns, empty */
    assert_int_equal(run("--half-angle 1.5 --radius 0.07 --format sdf --density 1"), 0);
    assert_non_null(strstr(out, "No enclosed air for this canopy"));
    {
      pfam_mat6 L;
      sdf_matrix(out, &L);
      assert_true(L.m[2][2] > 0.0);
    }
    assert_int_equal(run("--half-angle 1.5 --radius 0.07"), 0);
    assert_non_null(strstr(out, "enclosed air: none for this canopy"));
  }
  /* the canopy has air, which overflows at this density: the report says
   * that, not "none for this canopy" */
  assert_int_equal(run("--density 1e308"), 0);
  assert_non_null(strstr(out, "\nenclosed air: none: the enclosed air's inertia about o overflows "
                              "double precision (the inputs are finite, but too large or too far "
                              "apart in size for it) (finite input outside the model's domain)\n"));
  assert_null(strstr(out, "for this canopy"));
  assert_int_equal(run("--density 1e308 --format sdf"), 0);
  assert_non_null(strstr(out, "     No enclosed air: the enclosed air's inertia about o overflows "
                              "double precision (the inputs are finite, but too large or too far "
                              "apart in size for it). -->\n<fluid_added_mass>\n"));
  assert_null(strstr(out, "for this canopy"));
}

static void test_sdf_reader(void **state)
{
  char names[32][16];
  double v[32];
  (void)state;
  assert_int_equal(
      sdf_read("<fluid_added_mass>\n  <xx>1</xx>\n</fluid_added_mass>\n", names, v, 32), 1);
  assert_int_equal(sdf_read("<fluid_added_mass><xx>1</xy></fluid_added_mass>", names, v, 32), -1);
  assert_int_equal(sdf_read("<fluid_added_mass><xx>1</xx>", names, v, 32), -1);
  assert_int_equal(sdf_read("<!-- a -- b --><fluid_added_mass></fluid_added_mass>", names, v, 32),
                   -1);
  assert_int_equal(sdf_read("<fluid_added_mass><xx>1 2</xx></fluid_added_mass>", names, v, 32), -1);
  assert_int_equal(sdf_read("<fluid_added_mass></fluid_added_mass><fluid_added_mass>"
                            "</fluid_added_mass>",
                            names, v, 32),
                   -1);
}

/* Span, radius and half-angle: any two give the third (b = 2 R sin(Theta)
 * + t); all three must agree to 5% of b, or the program says which
 * relation fails, with both values; with fewer than two the paper's span,
 * then its half-angle, fill in. A flat wing keeps its radius. */
static void test_geometry_rule(void **state)
{
  static const struct {
    const char *args;
    double b, R, th; /* what the canopy must be */
  } cases[] = {
      {"", 3.0, 2.85 / (2.0 * 0.5736868215480125), 0.611},
      {"--span 4", 4.0, 3.85 / (2.0 * 0.5736868215480125), 0.611},
      {"--half-angle 0.5", 3.0, 2.85 / (2.0 * 0.479425538604203), 0.5},
      {"--radius 2.5", 3.0, 2.5, 0.60650585521308698},
      {"--radius 2.5 --half-angle 0.611", 2.0 * 2.5 * 0.5736868215480125 + 0.15, 2.5, 0.611},
      {"--span 3 --radius 2.5 --half-angle 0.611", 3.0, 2.5, 0.611}, /* 3.018: within 5% */
      {"--span 3 --radius 2.5", 3.0, 2.5, 0.60650585521308698},
      {"--half-angle-deg 90 --radius 1.5", 3.15, 1.5, 1.5707963267948966},
      {"--half-angle 0 --radius 0", 3.0, 0.0, 0.0},
      {"--flat --radius 7", 3.0, 7.0, 0.0},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    char args[256];
    snprintf(args, sizeof args, "%s --format json", cases[i].args);
    if (run(args) != 0) {
      print_error("'%s': %s\n", cases[i].args, err);
      fail();
    }
    assert_rel(pfamt_json_number(out, "span"), cases[i].b, TOL_16EPS);
    assert_rel_floor(pfamt_json_number(out, "arc_radius"), cases[i].R, TOL_16EPS, 1e-300);
    assert_rel_floor(pfamt_json_number(out, "arc_half_angle"), cases[i].th, TOL_16EPS, 1e-300);
  }
  /* three that disagree: the relation and both values said, nothing printed */
  assert_int_equal(run("--span 3 --radius 2.5 --half-angle 0.4"), 1);
  assert_string_equal(out, "");
  assert_string_equal(err, "pfam-print: PFAM_EDOM: span: b = 3 does not fit 2 R sin(Theta) + t = "
                           "2.097 within 5% (finite input outside the model's domain); give two "
                           "of --span, --radius and --half-angle and the third is derived\n");
  /* the example of a wing described inconsistently: a tiny arc on R = 2.5 */
  assert_int_equal(run("--span 3 --radius 2.5 --half-angle 1e-12"), 1);
  assert_non_null(strstr(err, "does not fit 2 R sin(Theta) + t"));
  /* a span wider than the semicircle of the radius */
  assert_int_equal(run("--span 10 --radius 2"), 1);
  assert_non_null(strstr(err, "span: b - t = 9.85 is more than 2 R = 4 (beyond the semicircle)"));
  /* a half-angle so small that the radius is beyond double precision */
  assert_int_equal(run("--half-angle 4.9e-324"), 1);
  assert_non_null(strstr(err, "arc_half_angle: arc_half_angle = 4.94065645841247e-324 gives an arc "
                              "radius (b - t)/(2 sin Theta) beyond the largest double"));
  /* and a consistent tiny arc is a nearly flat wing: m22 within 1e-6 of the
   * flat wing's */
  assert_int_equal(run("--half-angle 1e-9 --format json"), 0);
  {
    const double m22 = pfamt_json_number(out, "m22");
    assert_int_equal(run("--flat --format json"), 0);
    assert_rel(m22, pfamt_json_number(out, "m22"), 1e-6);
  }
}

/* Usage errors: exit 2, one line on stderr, nothing on stdout. */
static void test_usage_errors(void **state)
{
  const char *bad[] = {"--bogus",
                       "--span",
                       "--span 3x",
                       "--span ''",
                       "--ref 1,2",
                       "--ref 1,2,3,4",
                       "--format xml",
                       "--hstar half",
                       "extra",
                       "--flat=1",
                       "--density 1e",
                       "--format SDF",
                       "--format",
                       "--model arched-wing",
                       "--model Corrected",
                       "--span 3 --span=4",
                       "--flat --model barrows"};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    if (run(bad[i]) != 2) {
      print_error("'%s' did not give exit status 2\n", bad[i]);
      fail();
    }
    assert_string_equal(out, "");
    assert_non_null(strstr(err, "; see --help\n"));
  }
  assert_int_equal(run("--help"), 0);
  assert_non_null(strstr(out, "usage:"));
}

/* Values the library rejects: exit 1, its line (strerror's text, the field
 * and what is wrong). */
static void test_rejected_values(void **state)
{
  static const struct {
    const char *args, *name;
    pfam_status s;
  } bad[] = {
      {"--span -1", "span", PFAM_EDOM},
      {"--thickness nan", "thickness", PFAM_ENONFINITE},
      {"--thickness 2", "thickness", PFAM_EDOM},
      {"--half-angle 2", "arc_half_angle", PFAM_EDOM},
      {"--kB 0", "k_B", PFAM_EDOM},
      {"--density 0", "rho: rho = 0 is not > 0", PFAM_EDOM},
      {"--density inf", "rho: rho = inf", PFAM_ENONFINITE},
      {"--ref 0,nan,0", "o: o[1] = nan", PFAM_ENONFINITE},
      {"--radius 0", "arc_radius", PFAM_EDOM},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    if (run(bad[i].args) != 1) {
      print_error("'%s' did not give exit status 1\n", bad[i].args);
      fail();
    }
    assert_string_equal(out, "");
    assert_non_null(strstr(err, bad[i].name));
    assert_non_null(strstr(err, pfam_strerror(bad[i].s)));
  }
}

/* Runs a shell script (no single quotes in it); returns the exit status. */
static int sh(const char *script)
{
  char args[8200];
  snprintf(args, sizeof args, "-c '%s'", script);
  return pfamt_run("/bin/sh", args, dir, "pfam-print-sh", out, sizeof out, err, sizeof err);
}

/* Standard output that cannot be written, in every format and for --help:
 * exit status 1 and the reason on stderr. */
static void test_stdout_errors(void **state)
{
  const char *args[] = {"",
                        "--format json",
                        "--format csv",
                        "--format sdf --density 1.225",
                        "--model lissaman-brown",
                        "--model corrected --format sdf --density 1.225",
                        "--help"};
  char script[8192], msg[256];
  (void)state;
  pfamt_assert_stdout_full(prog, "pfam-print", args, sizeof args / sizeof args[0], dir, out,
                           sizeof out, err, sizeof err);
  /* a closed stdout */
  snprintf(script, sizeof script, "exec \"%s\" --format json >&-", prog);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-print: error writing standard output: %s\n", strerror(EBADF));
  assert_string_equal(err, msg);
  /* a usage error stays 2 */
  snprintf(script, sizeof script, "exec \"%s\" --bogus >/dev/full", prog);
  assert_int_equal(sh(script), 2);
}

/* Every numeric flag at huge, tiny, negative, NaN and infinite values: exit
 * status 0 with a JSON document of finite numbers (pfamt_json_object takes
 * no nan or inf), or 1 with the input named, or "out of range" where the
 * library finds the result so (its terms or its matrix). */
static void test_edge_values(void **state)
{
  static const struct {
    const char *args;
    int status;
    const char *why;
  } cases[] = {
      /* the library's words: its field and what is wrong */
      {"--span 1e300", 1, "overflows double precision"},
      {"--span 1e-300", 1, "span: b = 1e-300 is not more than the thickness, 0.15"},
      {"--span -1", 1, "span: b = -1 is not more than the thickness"},
      {"--span -inf", 1, "span: span = -inf"},
      {"--chord 1e300", 1, "overflows double precision"},
      {"--chord 4.9e-324", 1, "thickness: thickness = 0.15 is more than the chord"},
      {"--chord nan", 1, "chord: chord = nan"},
      {"--thickness 1e300", 1, "span: b = 3 is not more than the thickness, 1e+300"},
      {"--thickness 1e-300", 1, "terms.m: terms.m[0] = 0 is not > 0"}, /* t^2 underflows */
      {"--thickness inf", 1, "thickness: thickness = inf"},
      {"--radius 1e300", 1, "overflows double precision"},
      {"--radius 4.9e-324", 1, "is more than 2 R"},
      {"--radius -1", 1, "arc_radius: arc_radius = -1 is not > 0"},
      {"--half-angle 1e300", 1, "arc_half_angle: arc_half_angle = 1e+300 is not in (0, pi/2]"},
      {"--half-angle 4.9e-324", 1, "beyond the largest double"},
      {"--half-angle -inf", 1, "arc_half_angle: arc_half_angle = -inf"},
      {"--half-angle-deg 1e300", 1, "arc_half_angle: arc_half_angle"},
      {"--half-angle-deg 1e-300", 1, "overflows double precision"}, /* R = 1e302 */
      {"--half-angle-deg nan", 1, "arc_half_angle: arc_half_angle = nan"},
      {"--kA 1e300", 0, NULL},
      {"--kA 4.9e-324", 1, "terms.m: terms.m[0] = 0 is not > 0"}, /* m11 underflows */
      {"--kA -1", 1, "k_A: k_A = -1 is not > 0"},
      {"--kB 1e300", 0, NULL},
      {"--kB 4.9e-324", 0, NULL},
      {"--kB inf", 1, "k_B: k_B = inf"},
      {"--density 1e300", 0, NULL},
      /* a matrix of zeros once, with exit 0: its masses underflow */
      {"--density 4.9e-324", 1, "rho: the apparent mass underflows"},
      {"--density -1", 1, "rho: rho = -1 is not > 0"},
      {"--density -inf", 1, "rho: rho = -inf"},
      {"--ref 1e300,0,0", 1, "overflows double precision"},
      {"--ref 0,0,-1e300", 1, "overflows double precision"},
      {"--ref 4.9e-324,4.9e-324,4.9e-324", 0, NULL},
      {"--ref 0,inf,0", 1, "o: o[1] = inf"},
      {"--model flat --span 1e300", 1, "overflows double precision"},
      {"--model lissaman-brown --span 1e-300", 1, "span: b = 1e-300"},
      {"--model lissaman-brown --density 1e300", 0, NULL},
      {"--model corrected --span 1e300", 1, "is outside the corrected model's fitted box"},
      {"--model corrected --chord 1e300", 1, "is outside the corrected model's fitted box"},
      {"--model corrected --chord nan", 1, "chord: chord = nan"},
      {"--model corrected --density 1e300", 0, NULL},
      {"--model corrected --density 4.9e-324", 1, "rho: the apparent mass underflows"},
      {"--model corrected --ref 1e300,0,0", 1, "overflows double precision"},
  };
  char args[1024];
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    int st;
    snprintf(args, sizeof args, "%s --format json", cases[i].args);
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
      assert_string_equal(err, "");
      /* the text, CSV and SDF formats of the same values print no NaN either */
      {
        static const char *const fmt[] = {"", " --format csv", " --format sdf"};
        size_t f;
        for (f = 0; f < 3; ++f) { /* sdf needs a density */
          snprintf(args, sizeof args, "%s%s%s", cases[i].args, fmt[f],
                   f == 2 && strstr(cases[i].args, "--density") == NULL ? " --density 1" : "");
          assert_int_equal(run(args), 0);
          assert_null(strstr(out, "nan"));
          assert_null(strstr(out, "inf"));
        }
      }
    } else {
      assert_string_equal(out, "");
      if (strncmp(err, "pfam-print: ", 12) != 0 || strstr(err, cases[i].why) == NULL ||
          strstr(err, "runtime error") != NULL) {
        print_error("'%s': want the message '%s', got:\n%s\n", cases[i].args, cases[i].why, err);
        fail();
      }
    }
  }
}

/* SDFormat is SI: --format sdf without --density is a usage error (exit
 * 2, nothing on stdout) naming --density and sea-level air's 1.225
 * kg/m^3, never a block at density 1; given, the comment states the
 * density with its unit and the canopy's lengths (the extents of its
 * body), the radius the one the model used. */
static void test_sdf_density(void **state)
{
  const pfam_canopy c = default_canopy();
  char want[256];
  (void)state;
  assert_int_equal(run("--format sdf"), 2);
  assert_string_equal(out, "");
  assert_non_null(strstr(err, "pfam-print: --format sdf needs --density RHO in kg/m^3 (sea-level "
                              "air is 1.225)"));
  assert_int_equal(run("--model corrected --format sdf"), 2);
  assert_int_equal(run("--format sdf --density 1.225"), 0);
  assert_non_null(strstr(out, "arched-wing model, density 1.225 kg/m^3.\n"));
  snprintf(want, sizeof want,
           "     The canopy, lengths in m: span 3, chord 1, thickness 0.15,\n"
           "     arc radius %.9g, arc half-angle 0.611 rad.\n",
           c.arc_radius);
  assert_non_null(strstr(out, want));
  assert_non_null(strstr(out, "arc radius 2.48393365,"));
  /* the other formats keep their default of 1, and say it */
  assert_int_equal(run("--format json"), 0);
  assert_true(pfamt_json_number(out, "density") == 1.0);
  assert_int_equal(run(""), 0);
  assert_non_null(strstr(out, "density 1; state order"));
}

/* An option the chosen model does not use (terms.h) is a usage error
 * naming it: k_A, k_B and h* for the corrected model, k_A and k_B for
 * Lissaman-Brown, h* and a half-angle other than 0 for the flat wing. What
 * a model does use stays accepted, and json lists, for every model, the
 * canopy members it ignores. */
static void test_unused_options(void **state)
{
  static const struct {
    const char *args, *why;
  } refused[] = {
      {"--model corrected --kA 0.5", "--kA is not used by the corrected model: its fitted "
                                     "factors replace k_A, k_B and h*"},
      {"--model corrected --kB 1", "--kB is not used by the corrected model"},
      {"--model corrected --hstar arc", "--hstar is not used by the corrected model"},
      {"--model corrected --hstar quarter-theta", "--hstar is not used by the corrected model"},
      {"--model lissaman-brown --kA 0.9", "--kA is not used by the Lissaman-Brown model"},
      {"--model lissaman-brown --kB 0.339", "--kB is not used by the Lissaman-Brown model"},
      {"--flat --hstar arc", "--hstar is not used by the flat model"},
      {"--model flat --half-angle 0.3", "--half-angle is not used by the flat model, which sets "
                                        "Theta to 0"},
      {"--flat --half-angle-deg 10", "--half-angle is not used by the flat model"},
  };
  static const struct {
    const char *args, *unused;
  } taken[] = {
      {"", "\"unused\":[],"},
      {"--hstar arc --kA 0.9 --kB 1.1", "\"unused\":[],"},
      {"--model lissaman-brown --hstar arc", "\"unused\":[\"k_A\",\"k_B\"],"},
      {"--flat --kA 0.9 --kB 1.1 --radius 2", "\"unused\":[\"arc_half_angle\",\"hstar\"],"},
      {"--flat --half-angle 0", "\"unused\":[\"arc_half_angle\",\"hstar\"],"},
      {"--model corrected", "\"unused\":[\"k_A\",\"k_B\",\"hstar\"],"},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof refused / sizeof refused[0]; ++i) {
    char args[256];
    snprintf(args, sizeof args, "%s --format json", refused[i].args);
    if (run(args) != 2 || strstr(err, refused[i].why) == NULL ||
        strncmp(err, "pfam-print: ", 12) != 0) {
      print_error("'%s': want exit status 2 and '%s', got\n%s\n", args, refused[i].why, err);
      fail();
    }
    assert_string_equal(out, "");
  }
  for (i = 0; i < sizeof taken / sizeof taken[0]; ++i) {
    char args[256];
    snprintf(args, sizeof args, "%s --format json", taken[i].args);
    assert_int_equal(run(args), 0);
    assert_true(pfamt_json_object(out));
    if (strstr(out, taken[i].unused) == NULL) {
      print_error("'%s': want %s in\n%s\n", args, taken[i].unused, out);
      fail();
    }
  }
  /* the given k_A is the one used */
  assert_int_equal(run("--flat --kA 0.5 --format json"), 0);
  assert_true(pfamt_json_number(out, "k_A") == 0.5);
  assert_int_equal(run("--model lissaman-brown"), 0);
  assert_non_null(strstr(out, "(k_A and k_B are checked but not used: the model's constants "
                              "stand for them)"));
  assert_int_equal(run("--flat"), 0);
  assert_non_null(strstr(out, "(h* is not used: it is the arch's)"));
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_default_table),
      cmocka_unit_test(test_json),
      cmocka_unit_test(test_flat_and_degrees),
      cmocka_unit_test(test_models),
      cmocka_unit_test(test_corrected),
      cmocka_unit_test(test_corrected_outside_box),
      cmocka_unit_test(test_csv),
      cmocka_unit_test(test_geometry_rule),
      cmocka_unit_test(test_model_names),
      cmocka_unit_test(test_sdf),
      cmocka_unit_test(test_sdf_ref),
      cmocka_unit_test(test_sdf_reader),
      cmocka_unit_test(test_enclosed_air),
      cmocka_unit_test(test_usage_errors),
      cmocka_unit_test(test_rejected_values),
      cmocka_unit_test(test_stdout_errors),
      cmocka_unit_test(test_edge_values),
      cmocka_unit_test(test_sdf_density),
      cmocka_unit_test(test_unused_options),
  };
  if (argc != 3) {
    fprintf(stderr, "usage: test_cli PFAM_PRINT SCRATCH_DIR\n");
    return 2;
  }
  prog = argv[1];
  dir = argv[2];
  return cmocka_run_group_tests_name("cli", tests, NULL, NULL);
}
