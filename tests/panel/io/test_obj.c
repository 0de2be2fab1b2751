/*
 * test_obj.c: the Wavefront OBJ reader and writer, against what users feed
 * them: every face syntax, long numbers and large faces, files that are not
 * meshes (a directory, NUL bytes, garbage), pipes and FIFOs, a host
 * program's comma-decimal locale, and a disk that fills up during a write.
 *
 * argv[1]: a scratch directory.
 */
#include <errno.h>
#include <float.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <dirent.h>
#include <unistd.h>

#include "mesh_support.h"
#include "pfam_test.h"

static const char *scratch = ".";

static void assert_same_mesh(const pfam_mesh *a, const pfam_mesh *b)
{
  size_t i;
  assert_int_equal(a->nv, b->nv);
  assert_int_equal(a->nf, b->nf);
  assert_memory_equal(a->v, b->v, a->nv * sizeof a->v[0]); /* bit for bit */
  for (i = 0; i < a->nf; ++i)
    assert_memory_equal(a->f[i], b->f[i], sizeof a->f[i]);
}

/* Written and read back, every double comes back bit for bit: 17
 * significant digits round-trip through a correctly rounded strtod. The
 * values include subnormals, the extremes, negative zero and numbers whose
 * shortest form needs all 17 digits. */
static void test_round_trip(void **state)
{
  char path[4096];
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh m, r;
  const double special[] = {DBL_MIN,
                            -DBL_MAX,
                            DBL_MAX,
                            4.9406564584124654e-324,
                            -0.0,
                            0.1,
                            1.0 / 3.0,
                            2.0 / 3.0,
                            9007199254740993.0,
                            1e-310,
                            123456789.123456789,
                            -2.2250738585072009e-308};
  size_t i;
  uint64_t x = 88172645463325252ULL;
  (void)state;
  /* triangles, which the reader keeps as they are (it may split a
   * quadrilateral of random vertices) */
  assert_status(pfam_mesh_alloc(100, 98, &m, NULL), PFAM_OK);
  for (i = 0; i < m.nf; ++i) {
    m.f[i][0] = (int32_t)i;
    m.f[i][1] = (int32_t)i + 1;
    m.f[i][2] = (int32_t)i + 2;
    m.f[i][3] = -1;
  }
  for (i = 0; i < m.nv; ++i) { /* pseudo-random finite bit patterns */
    int j;
    for (j = 0; j < 3; ++j) {
      double d;
      do {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        memcpy(&d, &x, sizeof d);
      } while (!isfinite(d));
      m.v[i][j] = d;
    }
  }
  for (i = 0; i < sizeof special / sizeof special[0]; ++i)
    m.v[i / 3][i % 3] = special[i];
  snprintf(path, sizeof path, "%s/roundtrip.obj", scratch);
  assert_status(pfam_mesh_write_file(&m, path, PFAM_MESH_OBJ, NULL), PFAM_OK);
  assert_status(pfam_mesh_read_file(path, &pfamt_as_obj, &r, NULL, &why), PFAM_OK);
  assert_same_mesh(&r, &m);
  assert_true(signbit(r.v[1][1])); /* -0 stays negative */
  pfam_mesh_free(&r);
  pfam_mesh_free(&m);
}

/* The reader's syntax: every face form, relative indices, ignored
 * statements, fans of large faces, numbers of any length. */
static void test_syntax(void **state)
{
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh r;
  (void)state;
  { /* a tetrahedron with every face syntax, a quad split, comments, normals */
    static const char txt[] = "# tetra\nmtllib x.mtl\no t\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                              "v 0 0 1 1.0\nvn 0 0 1\nvt 0 0\ng a\ns off\nl 1 2\n"
                              "f 1 3 2\r\nf 1/1 2/1 4/1\nf -3//1 -2//1 -1//1\nf 1/1/1 4/1/1 3/1/1";
    assert_status(pfam_mesh_read_memory(txt, sizeof txt - 1, NULL, &pfamt_as_obj, &r, NULL, &why),
                  PFAM_OK);
    assert_int_equal(r.nv, 4);
    assert_int_equal(r.nf, 4);
    assert_true(r.f[2][0] == 1 && r.f[2][1] == 2 && r.f[2][2] == 3 && r.f[2][3] < 0);
    assert_status(pfam_mesh_check(&r, &why), PFAM_OK);
    pfam_mesh_free(&r);
  }
  { /* what editors and exporters write: a byte-order mark, CR LF and lone
     * CR line ends, comments after statements, lines continued with a
     * backslash (one with blanks after it), a w and a colour after the
     * coordinates, every number form */
    static const char txt[] = "\xEF\xBB\xBF"
                              "v 0 0 0 # the origin\r\nv 1.e0 0 0 1.0\rv 0 +.1e1 0 "
                              "0.5 0.5 0.5\nv 0 0 \\  \n  1.\nf 1 3 2 # bottom\nf 1 2 \\\n 4\n"
                              "f 2 3 4\r\nf 3 1 4";
    assert_status(pfam_mesh_read_memory(txt, sizeof txt - 1, NULL, &pfamt_as_obj, &r, NULL, &why),
                  PFAM_OK);
    assert_int_equal(r.nv, 4);
    assert_int_equal(r.nf, 4);
    assert_true(r.v[0][0] == 0.0 && r.v[1][0] == 1.0 && r.v[2][1] == 1.0 && r.v[3][2] == 1.0);
    assert_true(r.f[1][0] == 0 && r.f[1][1] == 1 && r.f[1][2] == 3);
    assert_status(pfam_mesh_check(&r, &why), PFAM_OK);
    pfam_mesh_free(&r);
  }
  { /* polygons become triangles that cover them, wound as they are, none of
     * zero area: a convex pentagon, a non-convex (L-shaped) hexagon written
     * from each of its vertices, a pentagon with a straight corner, a dart
     * quadrilateral; a convex quadrilateral stays one face */
    static const char *const txt[] = {
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nf 1 2 3 4 5\n",
        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n",
        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 4 5 6 1 2 3\n",
        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 5 6 1 2 3 4\n",
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 2 3 4 5 1\n",
        "v 0 0 0\nv 2 1 0\nv 0 2 0\nv 0.5 1 0\nf 1 2 3 4\n",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"};
    static const double area[] = {1.25, 3.0, 3.0, 3.0, 2.0, 1.5, 1.0};
    static const size_t faces[] = {3, 4, 4, 4, 3, 2, 1};
    size_t c, i;
    for (c = 0; c < sizeof txt / sizeof txt[0]; ++c) {
      double sum = 0.0;
      assert_status(
          pfam_mesh_read_memory(txt[c], strlen(txt[c]), NULL, &pfamt_as_obj, &r, NULL, &why),
          PFAM_OK);
      assert_int_equal(r.nf, faces[c]);
      for (i = 0; i < r.nf; ++i) {
        const int32_t *f = r.f[i];
        const int k = f[3] < 0 ? 3 : 4;
        double a = 0.0;
        int j;
        for (j = 0; j < k; ++j) /* the shoelace formula, z = 0 */
          a +=
              0.5 * (r.v[f[j]][0] * r.v[f[(j + 1) % k]][1] - r.v[f[(j + 1) % k]][0] * r.v[f[j]][1]);
        assert_true(a > 1e-3); /* counter-clockwise, as written; not a sliver */
        sum += a;
      }
      assert_rel(sum, area[c], TOL_16EPS);
      pfam_mesh_free(&r);
    }
  }
  { /* a non-convex face of 10 001 vertices is beyond what is split */
    char *txt = malloc(64 * 10001 + 80000), *p;
    int k;
    assert_non_null(txt);
    p = txt;
    for (k = 0; k < 10001; ++k) {
      const double rad = k % 2 == 0 ? 1.0 : 0.5;
      p += sprintf(p, "v %.17g %.17g 0\n", rad * cos(2 * 3.141592653589793 * k / 10001.0),
                   rad * sin(2 * 3.141592653589793 * k / 10001.0));
    }
    p += sprintf(p, "f");
    for (k = 0; k < 10001; ++k)
      p += sprintf(p, " %d", k + 1);
    p += sprintf(p, "\n");
    assert_status(
        pfam_mesh_read_memory(txt, (size_t)(p - txt), NULL, &pfamt_as_obj, &r, NULL, &why),
        PFAM_EMESH);
    assert_non_null(strstr(why.message, "more vertices than can be split (10000)"));
    free(txt);
  }
  { /* a quadrilateral whose edges cross is kept as written, for the mesh
     * check to refuse with its own reason */
    static const char bow[] = "v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n";
    assert_status(pfam_mesh_read_memory(bow, sizeof bow - 1, NULL, &pfamt_as_obj, &r, NULL, &why),
                  PFAM_OK);
    assert_int_equal(r.nf, 1);
    assert_true(r.f[0][0] == 0 && r.f[0][1] == 1 && r.f[0][2] == 2 && r.f[0][3] == 3);
    pfam_mesh_free(&r);
    assert_null(r.v); /* pfam_mesh_free zeroes the struct */
    assert_null(r.f);
    assert_int_equal(r.nv, 0);
    assert_int_equal(r.nf, 0);
  }
  { /* polygons that are not simple, or have no area, are refused */
    static const char *const txt[] = {
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0.5 2 0\nf 1 2 3 4 5\n",
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 4 0 0\nf 1 2 3 4 5\n",
        /* a pentagram: every corner convex, and it winds twice */
        ("v 1 0 0\nv -0.809 0.588 0\nv 0.309 -0.951 0\nv 0.309 0.951 0\nv -0.809 -0.588 0\n"
         "f 1 2 3 4 5\n")};
    size_t c;
    for (c = 0; c < 3; ++c) {
      pfamt_fill(&r, sizeof r);
      assert_status(
          pfam_mesh_read_memory(txt[c], strlen(txt[c]), NULL, &pfamt_as_obj, &r, NULL, &why),
          PFAM_EMESH);
      assert_non_null(
          strstr(why.message, "line 6: a face of 5 vertices cannot be made into panels"));
      assert_untouched(&r);
    }
  }
  { /* no limit on the vertices of a face: a 1000-gon is 998 triangles */
    char *txt = malloc(64 * 1000 + 8000), *p;
    int k;
    assert_non_null(txt);
    p = txt;
    for (k = 0; k < 1000; ++k)
      p += sprintf(p, "v %.17g %.17g 0\n", cos(2 * 3.141592653589793 * k / 1000.0),
                   sin(2 * 3.141592653589793 * k / 1000.0));
    p += sprintf(p, "f");
    for (k = 0; k < 1000; ++k)
      p += sprintf(p, " %d", k + 1);
    p += sprintf(p, "\n");
    assert_status(
        pfam_mesh_read_memory(txt, (size_t)(p - txt), NULL, &pfamt_as_obj, &r, NULL, &why),
        PFAM_OK);
    assert_int_equal(r.nf, 998);
    {
      double sum = 0.0; /* they cover the 1000-gon, of area 500 sin(2 pi / 1000) */
      size_t i;
      for (i = 0; i < r.nf; ++i) {
        const double *a = r.v[r.f[i][0]], *b = r.v[r.f[i][1]], *c = r.v[r.f[i][2]];
        const double t2 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        assert_true(t2 > 0.0);
        sum += 0.5 * t2;
      }
      assert_rel(sum, 500.0 * sin(2.0 * 3.141592653589793 / 1000.0), 1e-13);
    }
    pfam_mesh_free(&r);
    free(txt);
  }
  { /* no limit on the length of a number: 400 digits, read as strtod reads them */
    char txt[1024], *p = txt;
    int k;
    p += sprintf(p, "v 0.");
    for (k = 0; k < 400; ++k)
      *p++ = (char)('0' + (k * 7) % 10);
    p += sprintf(p, "e-3 -1e+2 +.5\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    assert_status(
        pfam_mesh_read_memory(txt, (size_t)(p - txt), NULL, &pfamt_as_obj, &r, NULL, &why),
        PFAM_OK);
    assert_true(r.v[0][0] == strtod(txt + 2, NULL));
    assert_true(r.v[0][1] == -100.0 && r.v[0][2] == 0.5);
    pfam_mesh_free(&r);
  }
}

/* What is not a mesh is refused with its line, and the output untouched. */
static void test_not_meshes(void **state)
{
  static const struct {
    const char *text;
    size_t len; /* 0: strlen */
    const char *needle;
    pfam_status s;
  } bad[] = {
      {"v 1 2\n", 0, "line 1: a vertex needs three numbers", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", 0, "line 4: face entry '9' is not a vertex read",
       PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1/2/3\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/x\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/-\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3//x\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1/\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 /3\n", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 0, "at least three", PFAM_EMESH},
      {"v 0 0 0\nv nan 0 0\n", 0, "line 2", PFAM_ENONFINITE},
      {"v 0 0 inf\n", 0, "line 1", PFAM_ENONFINITE},
      {"v 0 0 1e999\n", 0, "line 1", PFAM_ENONFINITE},
      {"v 0 0 0\nf 1 1x 1\n", 0, "line 2", PFAM_EMESH},
      {"v 0 0 0,5\n", 0, "line 1", PFAM_EMESH}, /* a decimal comma */
      {"v 0 0 0 abc\n", 0, "line 1: a vertex line holds 'abc', not a number", PFAM_EMESH},
      {"v 0 0 0\n\nv 1 \\\n 2\n", 0, "line 3: a vertex needs three numbers", PFAM_EMESH},
      {"v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 9\r", 0, "line 4", PFAM_EMESH},
      {"v 0 0 0.123456789012345678901234567x\n", 0, "got '0.1234567890123456789012...'",
       PFAM_EMESH},
      {"v 0 0 0x1p3\n", 0, "line 1", PFAM_EMESH},
      {"v 0 0 1e\n", 0, "line 1", PFAM_EMESH},
      {"v 0 0 .\n", 0, "line 1", PFAM_EMESH},
      {"v 0 0 0.5\0 1\n", 13, "line 1", PFAM_EMESH}, /* a NUL byte inside a number */
      {"v 0 0 0.5\0\n", 11, "line 1", PFAM_EMESH},
      {"v 0 0 \0\n", 8, "line 1", PFAM_EMESH},
      {"# nothing\n", 0, "no vertices", PFAM_EMESH},
      {"v 0 0 0\n", 0, "no faces", PFAM_EMESH},
      {"", 0, "no vertices", PFAM_EMESH},
      {"\x89PNG\r\n\x1a\n", 0, "no vertices", PFAM_EMESH},
  };
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh r;
  size_t k;
  (void)state;
  for (k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    const size_t len = bad[k].len ? bad[k].len : strlen(bad[k].text);
    pfamt_fill(&r, sizeof r);
    why.message[0] = '\0';
    if (pfam_mesh_read_memory(bad[k].text, len, NULL, &pfamt_as_obj, &r, NULL, &why) != bad[k].s ||
        strstr(why.message, bad[k].needle) == NULL) {
      print_error("case %zu: want %d '%s', got '%s'\n", k, (int)bad[k].s, bad[k].needle,
                  why.message);
      fail();
    }
    assert_untouched(&r);
  }
  /* NULL is refused before any pointer arithmetic on it */
  assert_status(pfam_mesh_read_memory(NULL, 100, NULL, &pfamt_as_obj, &r, NULL, &why), PFAM_EINVAL);
  assert_status(pfam_mesh_read_memory(NULL, 0, NULL, &pfamt_as_obj, &r, NULL, &why), PFAM_EINVAL);
  assert_status(pfam_mesh_read_memory("v", 1, NULL, &pfamt_as_obj, NULL, NULL, &why), PFAM_EINVAL);
  assert_status(pfam_mesh_read_file(NULL, &pfamt_as_obj, &r, NULL, &why), PFAM_EINVAL);
  assert_status(pfam_mesh_read_stream(NULL, "x", &pfamt_as_obj, &r, NULL, &why), PFAM_EINVAL);
  assert_untouched(&r);
}

/* Files: a directory is an I/O error, as is a missing file; a pipe and a
 * FIFO are read to their end. */
static void test_files_and_streams(void **state)
{
  static const char tetra[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                              "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  char path[4096];
  pfam_diag why = PFAMT_DIAG1;
  pfam_mesh r;
  int fd[2];
  pid_t pid;
  int st;
  (void)state;
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_mesh_read_file(scratch, &pfamt_as_obj, &r, NULL, &why), PFAM_EIO);
  assert_non_null(strstr(why.message, "it is a directory"));
  snprintf(path, sizeof path, "%s/does-not-exist/none.obj", scratch);
  assert_status(pfam_mesh_read_file(path, &pfamt_as_obj, &r, NULL, &why), PFAM_EIO);
  assert_non_null(strstr(why.message, "cannot open"));
  /* an empty path is named as one ("cannot open : No such file ...") */
  assert_status(pfam_mesh_read_file("", &pfamt_as_obj, &r, NULL, &why), PFAM_EIO);
  assert_string_equal(why.field, "path");
  assert_string_equal(why.message, "cannot read an empty path");
  {
    FILE *d = fopen(scratch, "rb"); /* a directory, opened as a stream */
    if (d != NULL) {
      assert_status(pfam_mesh_read_stream(d, NULL, &pfamt_as_obj, &r, NULL, &why), PFAM_EIO);
      assert_non_null(strstr(why.message, "cannot read the input"));
      fclose(d);
    }
  }
  assert_untouched(&r);

  /* a pipe, written by a child in pieces */
  assert_int_equal(pipe(fd), 0);
  pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    size_t k;
    close(fd[0]);
    for (k = 0; k < sizeof tetra - 1; k += 7)
      if (write(fd[1], tetra + k, sizeof tetra - 1 - k < 7 ? sizeof tetra - 1 - k : 7) < 0)
        _exit(1);
    _exit(0);
  }
  close(fd[1]);
  {
    FILE *f = fdopen(fd[0], "rb");
    assert_non_null(f);
    assert_status(pfam_mesh_read_stream(f, "the pipe", &pfamt_as_obj, &r, NULL, &why), PFAM_OK);
    fclose(f);
  }
  assert_int_equal(waitpid(pid, &st, 0), pid);
  assert_int_equal(r.nf, 4);
  assert_status(pfam_mesh_check(&r, &why), PFAM_OK);
  pfam_mesh_free(&r);

  /* a FIFO, by its path */
  snprintf(path, sizeof path, "%s/mesh.fifo", scratch);
  (void)remove(path);
  assert_int_equal(mkfifo(path, 0600), 0);
  pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    FILE *f = fopen(path, "wb");
    if (f == NULL || fputs(tetra, f) < 0 || fclose(f) != 0)
      _exit(1);
    _exit(0);
  }
  assert_status(pfam_mesh_read_file(path, &pfamt_as_obj, &r, NULL, &why), PFAM_OK);
  assert_int_equal(waitpid(pid, &st, 0), pid);
  assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  assert_int_equal(r.nv, 4);
  pfam_mesh_free(&r);
  (void)remove(path);
}

/* A host program that set a comma-decimal locale still reads "0.5" and
 * writes "0.5". Skipped, with a message, where no such locale is installed;
 * with PFAM_REQUIRE_LOCALE set (as in CI) its absence is a failure. */
static void test_locale(void **state)
{
  static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8",
                                      "de_DE",       "fr_FR",      "ru_RU.UTF-8", "nl_NL.UTF-8"};
  static const char txt[] = "v 0.5 -1.25 3e-1\nv 1.5 0 0\nv 0 2.5 0\nv 0 0 1\n"
                            "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  char *old = setlocale(LC_ALL, NULL), saved[256], path[4096], buf[4096];
  pfam_diag why = PFAMT_DIAG1;
  const char *got = NULL;
  pfam_mesh r, back;
  size_t k, n;
  FILE *f;
  (void)state;
  snprintf(saved, sizeof saved, "%s", old != NULL ? old : "C");
  for (k = 0; k < sizeof names / sizeof names[0] && got == NULL; ++k) {
    got = setlocale(LC_ALL, names[k]);
    if (got != NULL) {
      char probe[16];
      snprintf(probe, sizeof probe, "%.1f", 0.5);
      if (strcmp(probe, "0,5") != 0) /* not a comma locale after all */
        got = NULL;
    }
  }
  if (got == NULL) {
    setlocale(LC_ALL, saved);
    if (getenv("PFAM_REQUIRE_LOCALE") != NULL)
      fail_msg("no comma-decimal locale is installed (e.g. localedef -i de_DE -f UTF-8 "
               "de_DE.UTF-8)");
    print_message("test_locale: no comma-decimal locale installed, skipped\n");
    skip();
  }
  assert_status(pfam_mesh_read_memory(txt, sizeof txt - 1, NULL, &pfamt_as_obj, &r, NULL, &why),
                PFAM_OK);
  assert_true(r.v[0][0] == 0.5 && r.v[0][1] == -1.25 && r.v[0][2] == 0.3);
  snprintf(path, sizeof path, "%s/locale.obj", scratch);
  assert_status(pfam_mesh_write_file(&r, path, PFAM_MESH_OBJ, NULL), PFAM_OK);
  f = fopen(path, "rb");
  assert_non_null(f);
  n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  assert_non_null(strstr(buf, "v 0.5 -1.25 0.29999999999999999\n"));
  {
    const char *line; /* no decimal comma on any vertex line */
    for (line = strstr(buf, "\nv "); line != NULL; line = strstr(line + 1, "\nv ")) {
      const char *eol = strchr(line + 1, '\n');
      assert_true(eol == NULL || memchr(line, ',', (size_t)(eol - line)) == NULL);
    }
  }
  assert_status(pfam_mesh_read_file(path, &pfamt_as_obj, &back, NULL, &why), PFAM_OK);
  assert_same_mesh(&back, &r);
  {
    char probe[16]; /* and the caller's locale is as it was */
    snprintf(probe, sizeof probe, "%.1f", 0.5);
    assert_string_equal(probe, "0,5");
  }
  pfam_mesh_free(&r);
  pfam_mesh_free(&back);
  setlocale(LC_ALL, saved);
}

/* After test_locale, pass or fail: the C locale again. */
static int back_to_c(void **state)
{
  (void)state;
  setlocale(LC_ALL, "C");
  return 0;
}

/* The number of files in dir whose name starts with prefix. */
static int files_named(const char *dir, const char *prefix)
{
  DIR *d = opendir(dir);
  struct dirent *e;
  int n = 0;
  assert_non_null(d);
  while ((e = readdir(d)) != NULL)
    n += strncmp(e->d_name, prefix, strlen(prefix)) == 0;
  closedir(d);
  return n;
}

/* The writer never leaves a partial file: with the file size limited (a
 * full disk, as the writer sees it), the write fails with EIO, the older
 * file is intact and no temporary file is left; to a missing folder, to a
 * directory and to /dev/full it fails too. To a FIFO-like path that is not
 * a regular file it writes directly. */
static void test_writer_failures(void **state)
{
  char dir[2048], path[4096], buf[64];
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 32, 24);
  FILE *f;
  pid_t pid;
  int st;
  size_t n;
  (void)state;
  /* a folder of this run's own: an earlier run that was killed mid-write
   * may have left a temporary file in a shared one */
  snprintf(dir, sizeof dir, "%s/writer-%ld", scratch, (long)getpid());
  (void)mkdir(dir, 0700);
  snprintf(path, sizeof path, "%s/mesh.obj", dir);
  pfamt_write_file(path, "old contents\n", 13);
  pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    struct rlimit rl;
    rl.rlim_cur = rl.rlim_max = 4096; /* the mesh needs about 50 kB */
    signal(SIGXFSZ, SIG_IGN);
    if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
      _exit(3);
    _exit(pfam_mesh_write_file(&m, path, PFAM_MESH_OBJ, NULL) == PFAM_EIO ? 0 : 1);
  }
  assert_int_equal(waitpid(pid, &st, 0), pid);
  assert_true(WIFEXITED(st));
  assert_int_equal(WEXITSTATUS(st), 0);
  f = fopen(path, "rb");
  assert_non_null(f);
  n = fread(buf, 1, sizeof buf, f);
  fclose(f);
  assert_int_equal(n, 13);
  assert_memory_equal(buf, "old contents\n", 13);
  assert_int_equal(files_named(dir, "mesh.obj.tmp"), 0);

  /* and the same write with room succeeds, replacing the file */
  assert_status(pfam_mesh_write_file(&m, path, PFAM_MESH_OBJ, NULL), PFAM_OK);
  assert_int_equal(files_named(dir, "mesh.obj"), 1);
  {
    pfam_mesh r;
    assert_status(pfam_mesh_read_file(path, &pfamt_as_obj, &r, NULL, NULL), PFAM_OK);
    assert_same_mesh(&r, &m);
    pfam_mesh_free(&r);
  }

  /* a temporary file left by another writer is not reused */
  {
    char stale[4200];
    snprintf(path, sizeof path, "%s/mesh.obj", dir);
    snprintf(stale, sizeof stale, "%s.tmp-%ld-0", path, (long)getpid());
    pfamt_write_file(stale, "another writer's\n", 17);
    assert_status(pfam_mesh_write_file(&m, path, PFAM_MESH_OBJ, NULL), PFAM_OK);
    f = fopen(stale, "rb");
    assert_non_null(f);
    n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    assert_int_equal(n, 17);
    assert_int_equal(remove(stale), 0);
    assert_int_equal(files_named(dir, "mesh.obj.tmp"), 0);
  }
  snprintf(path, sizeof path, "%s/no-such-folder/mesh.obj", dir);
  assert_status(pfam_mesh_write_file(&m, path, PFAM_MESH_OBJ, NULL), PFAM_EIO);
  /* an empty path, refused before a temporary is made in the working folder
   * ("cannot write : renaming .tmp-PID-0 over it: No such file ...") */
  {
    pfam_diag why = PFAMT_DIAG1;
    assert_status(pfam_mesh_write_file(&m, "", PFAM_MESH_AUTO, &why), PFAM_EIO);
    assert_string_equal(why.field, "path");
    assert_string_equal(why.message, "cannot write to an empty path");
  }
  assert_status(pfam_mesh_write_file(&m, dir, PFAM_MESH_OBJ, NULL), PFAM_EIO); /* a directory */
  assert_status(pfam_mesh_write_file(&m, "/dev/full", PFAM_MESH_OBJ, NULL), PFAM_EIO);
  assert_status(pfam_mesh_write_file(&m, "/dev/null", PFAM_MESH_OBJ, NULL),
                PFAM_OK); /* not replaced */
  {
    struct stat sb;
    assert_int_equal(stat("/dev/null", &sb), 0);
    assert_true(S_ISCHR(sb.st_mode));
  }
  f = fopen("/dev/full", "w");
  assert_non_null(f);
  assert_status(pfam_mesh_write_stream(&m, f, PFAM_MESH_OBJ, NULL), PFAM_EIO);
  fclose(f);
  assert_status(pfam_mesh_write_stream(&m, NULL, PFAM_MESH_OBJ, NULL), PFAM_EINVAL);
  assert_status(pfam_mesh_write_file(NULL, path, PFAM_MESH_OBJ, NULL), PFAM_EINVAL);
  assert_status(pfam_mesh_write_file(&m, NULL, PFAM_MESH_OBJ, NULL), PFAM_EINVAL);
  pfam_mesh_free(&m);
  snprintf(path, sizeof path, "%s/mesh.obj", dir);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(dir), 0); /* nothing else was left in it */
}

/* errno is left as it was (status.h): the system's words go into the diag,
 * not into errno, on success and on failure alike (the writers left 0 on
 * success, ENOENT or ENOSPC on failure; read_file ENOENT or 0). */
static void test_errno_kept(void **state)
{
  char dir[2048], path[4096], missing[4096];
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 16, 12), r;
  pfam_diag why = PFAMT_DIAG1;
  FILE *f;
  (void)state;
  snprintf(dir, sizeof dir, "%s/errno-%ld", scratch, (long)getpid());
  (void)mkdir(dir, 0700);
  snprintf(path, sizeof path, "%s/m.obj", dir);
  snprintf(missing, sizeof missing, "%s/no-such-folder/m.obj", dir);
#define KEPT(call, status)                                                                         \
  do {                                                                                             \
    errno = 1234;                                                                                  \
    assert_status(call, status);                                                                   \
    assert_int_equal(errno, 1234);                                                                 \
  } while (0)
  KEPT(pfam_mesh_write_file(&m, path, PFAM_MESH_AUTO, &why), PFAM_OK);
  KEPT(pfam_mesh_write_file(&m, missing, PFAM_MESH_AUTO, &why), PFAM_EIO);
  KEPT(pfam_mesh_read_file(path, &pfamt_as_obj, &r, NULL, &why), PFAM_OK);
  pfam_mesh_free(&r);
  KEPT(pfam_mesh_read_file(missing, &pfamt_as_obj, &r, NULL, &why), PFAM_EIO);
  f = fopen(path, "rb");
  assert_non_null(f);
  KEPT(pfam_mesh_read_stream(f, "m.obj", &pfamt_as_obj, &r, NULL, &why), PFAM_OK);
  fclose(f);
  pfam_mesh_free(&r);
  f = fopen("/dev/full", "wb");
  if (f != NULL) {
    KEPT(pfam_mesh_write_file(&m, "/dev/full", PFAM_MESH_OBJ, &why), PFAM_EIO);
    KEPT(pfam_mesh_write_stream(&m, f, PFAM_MESH_OBJ, &why), PFAM_EIO);
    assert_non_null(strstr(why.message, strerror(ENOSPC))); /* the words, in the diag */
    fclose(f);
  }
#undef KEPT
  (void)remove(path);
  (void)rmdir(dir);
  pfam_mesh_free(&m);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_round_trip),
      cmocka_unit_test(test_syntax),
      cmocka_unit_test(test_not_meshes),
      cmocka_unit_test(test_files_and_streams),
      cmocka_unit_test_teardown(test_locale, back_to_c),
      cmocka_unit_test(test_writer_failures),
      cmocka_unit_test(test_errno_kept),
  };
  if (argc > 1)
    scratch = argv[1];
  return cmocka_run_group_tests_name("obj", tests, NULL, NULL);
}
