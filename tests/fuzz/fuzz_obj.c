/*
 * fuzz_obj: libFuzzer harness over the panel module's OBJ reader and
 * writer, its mesh check and, for small meshes, its solver.
 *
 * Invariants, each a trap when broken:
 * - documented statuses only, and on error the output untouched and the
 *   diag holding the status and a terminated, non-empty message; on
 *   success the diag untouched;
 * - a parsed mesh has its indices in range, and written then read back it
 *   is the same mesh bit for bit;
 * - the solver gives the mesh check's own verdict on a mesh the check
 *   refuses, and keeps the precedence of status.h: a NaN density before a
 *   bad mesh (ENONFINITE), a negative one before it too (EDOM);
 * - a solved mesh gives a finite, exactly symmetric matrix with a positive
 *   translational diagonal, positive semi-definite within the method's
 *   stated error (its smallest eigenvalue, by Jacobi rotations here, at
 *   least -max(8/N, 30 tol) of the largest).
 * ASan and UBSan watch everything else, LeakSanitizer the frees.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/panel.h>

#include "fuzz_support.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* the smallest and largest eigenvalues of a symmetric 6x6 matrix */
static void extremes(const pfam_mat6 *A, double *lo, double *hi)
{
  double a[6][6];
  int sweep, p, q, k;
  memcpy(a, A->m, sizeof a);
  for (sweep = 0; sweep < 60; ++sweep)
    for (p = 0; p < 5; ++p)
      for (q = p + 1; q < 6; ++q) {
        double th, t, c, s;
        if (a[p][q] == 0.0)
          continue;
        th = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        t = (th >= 0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
        c = 1.0 / sqrt(t * t + 1.0);
        s = t * c;
        for (k = 0; k < 6; ++k) {
          const double x = a[k][p], y = a[k][q];
          a[k][p] = c * x - s * y;
          a[k][q] = s * x + c * y;
        }
        for (k = 0; k < 6; ++k) {
          const double x = a[p][k], y = a[q][k];
          a[p][k] = c * x - s * y;
          a[q][k] = s * x + c * y;
        }
      }
  *lo = *hi = a[0][0];
  for (k = 1; k < 6; ++k) {
    *lo = fmin(*lo, a[k][k]);
    *hi = fmax(*hi, a[k][k]);
  }
}

/* the OBJ reader alone, as before the readers were one */
static const pfam_mesh_read_options as_obj = {sizeof(pfam_mesh_read_options), PFAM_MESH_OBJ, 1.0};

static void round_trip(const pfam_mesh *m)
{
  char *buf = NULL;
  size_t len = 0, i;
  FILE *f = open_memstream(&buf, &len);
  pfam_mesh r;
  CHECK(f != NULL);
  CHECK(pfam_mesh_write_stream(m, f, PFAM_MESH_OBJ, NULL) == PFAM_OK);
  fclose(f);
  CHECK(pfam_mesh_read_memory(buf, len, NULL, &as_obj, &r, NULL, NULL) == PFAM_OK);
  CHECK(r.nv == m->nv && r.nf == m->nf);
  CHECK(memcmp(r.v, m->v, m->nv * sizeof m->v[0]) == 0);
  for (i = 0; i < m->nf; ++i)
    CHECK(memcmp(r.f[i], m->f[i], sizeof m->f[i]) == 0);
  pfam_mesh_free(&r);
  free(buf);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const double ref[3] = {0.0, 0.0, 0.0};
  pfam_mesh m, before;
  pfam_panel_result r, rb;
  pfam_diag why, why2;
  pfam_status s, c;
  size_t i;
  memset(&m, 0x5A, sizeof m);
  before = m;
  diag_arm(&why);
  s = pfam_mesh_read_memory(data, size, NULL, &as_obj, &m, NULL, &why);
  CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ENONFINITE || s == PFAM_ENOMEM);
  diag_after(&why, s);
  if (s != PFAM_OK) {
    CHECK(memcmp(&m, &before, sizeof m) == 0);
    return 0;
  }
  CHECK(m.nv > 0 && m.nf > 0);
  for (i = 0; i < m.nf; ++i) {
    int k;
    for (k = 0; k < (m.f[i][3] < 0 ? 3 : 4); ++k)
      CHECK(m.f[i][k] >= 0 && (size_t)m.f[i][k] < m.nv);
  }
  if (m.nv <= 2000)
    round_trip(&m);
  diag_arm(&why);
  c = pfam_mesh_check(&m, &why);
  CHECK(c == PFAM_OK || c == PFAM_EMESH || c == PFAM_ENOMEM);
  diag_after(&why, c);
  if (m.nf <= 200) {
    memset(&r, 0x5A, sizeof r); /* a size above 1.0's: an output's bytes beyond are not read */
    rb = r;
    diag_arm(&why2);
    s = pfam_panel_solve(&m, ref, 1.0, NULL, &r, &why2);
    diag_after(&why2, s);
    if (c != PFAM_OK) {
      CHECK(s == c && strcmp(why.message, why2.message) == 0); /* the check's own verdict */
      CHECK(pfam_panel_solve(&m, ref, NAN, NULL, &r, NULL) == PFAM_ENONFINITE);
      CHECK(pfam_panel_solve(&m, ref, -1.0, NULL, &r, NULL) == PFAM_EDOM);
      CHECK(memcmp(&r, &rb, sizeof r) == 0);
    } else {
      CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ECONVERGE || s == PFAM_EDOM ||
            s == PFAM_ENOTSPD || s == PFAM_ENOMEM);
      if (s == PFAM_OK) {
        pfam_panel_options o;
        double lo, hi;
        int a, b;
        CHECK(pfam_panel_options_init(&o, sizeof o, NULL) == PFAM_OK);
        for (a = 0; a < 6; ++a)
          for (b = 0; b < 6; ++b)
            CHECK(isfinite(r.A.m[a][b]) && r.A.m[a][b] == r.A.m[b][a]);
        for (a = 0; a < 3; ++a)
          CHECK(r.A.m[a][a] > 0.0);
        extremes(&r.A, &lo, &hi);
        CHECK(lo >= -1.0001 * fmax(8.0 / (double)m.nf, 30.0 * o.tolerance) * hi);
      } else {
        CHECK(memcmp(&r, &rb, sizeof r) == 0);
      }
    }
  }
  pfam_mesh_free(&m);
  return 0;
}
