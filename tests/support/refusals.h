/*
 * refusals.h: one refusal of each kind, as the C library words it, for the
 * bindings' tests to compare with: tests/python/pfam_reference.c and
 * tests/matlab/pfam_mex_reference.c print pfam_diag_format's line of each
 * (where = the C function), and the Python package and the MEX functions must
 * raise the same line for the same call. The words themselves are pinned in
 * tests/core/test_canopy.c (test_messages), test_corrected.c
 * (test_box_messages) and test_matrix.c.
 */
#ifndef PFAMT_REFUSALS_H
#define PFAMT_REFUSALS_H

#include <math.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>
#ifdef PFAMT_WITH_PANEL
#  include <parafoil_am/panel.h>
#endif

/* emit(key, line) for each refusal: "member" (a canopy member out of its
 * domain), "span_rule" (a span that does not fit its arc), "box" (outside
 * the corrected model's fitted box), "nan" (a NaN argument), "constructor"
 * (a constructor's own condition) and, with PFAMT_WITH_PANEL (a program
 * linked with the panel module), "mesh" (a cube whose face 3 refers to
 * vertex 99, faces numbered from 0). Returns 0, or 1 when a call did not
 * fail. */
static int pfamt_refusals(void (*emit)(const char *key, const char *line))
{
  const pfam_canopy paper = {3.0, 1.0, 0.15, 2.5, 0.611, 0.85, 1.0, PFAM_HSTAR_QUARTER_THETA};
  pfam_canopy c;
  pfam_terms t;
  pfam_mat6 A;
  pfam_diag d;
  char line[512];
  double o[3] = {0.0, 0.0, 0.0};
  int bad = 0;

  c = paper;
  c.span = -1.0;
  d = (pfam_diag){0};
  bad |= pfam_arched_terms(&c, &t, &d) == PFAM_OK;
  pfam_diag_format(&d, "pfam_arched_terms", line, sizeof line);
  emit("member", line);

  c = paper;
  c.span = 0.1;
  d = (pfam_diag){0};
  bad |= pfam_arched_terms(&c, &t, &d) == PFAM_OK;
  pfam_diag_format(&d, "pfam_arched_terms", line, sizeof line);
  emit("span_rule", line);

  c = paper;
  c.span = 7.2;
  c.arc_half_angle = 0.0;
  d = (pfam_diag){0};
  bad |= pfam_corrected_terms(&c, &t, &d) == PFAM_OK;
  pfam_diag_format(&d, "pfam_corrected_terms", line, sizeof line);
  emit("box", line);

  bad |= pfam_arched_terms(&paper, &t, NULL) != PFAM_OK;
  o[1] = nan("");
  d = (pfam_diag){0};
  bad |= pfam_matrix(&t, 1.225, o, &A, &d) == PFAM_OK;
  pfam_diag_format(&d, "pfam_matrix", line, sizeof line);
  emit("nan", line);

  d = (pfam_diag){0};
  bad |= pfam_canopy_from_span_radius(6.15, 1.0, 0.15, 2.5, &c, &d) == PFAM_OK;
  pfam_diag_format(&d, "pfam_canopy_from_span_radius", line, sizeof line);
  emit("constructor", line);

#ifdef PFAMT_WITH_PANEL
  {
    static const double v[8][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1},
                                   {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}};
    static const int32_t f[12][4] = {{0, 1, 3, -1}, {0, 3, 2, -1}, {4, 6, 7, -1}, {4, 7, 5, -1},
                                     {0, 4, 5, -1}, {0, 5, 1, -1}, {2, 3, 7, -1}, {2, 7, 6, -1},
                                     {0, 2, 6, -1}, {0, 6, 4, -1}, {1, 5, 7, -1}, {1, 7, 3, -1}};
    double vv[8][3];
    int32_t ff[12][4];
    pfam_mesh m;
    memcpy(vv, v, sizeof v);
    memcpy(ff, f, sizeof f);
    ff[3][1] = 99;
    m.nv = 8;
    m.nf = 12;
    m.v = vv;
    m.f = ff;
    d = (pfam_diag){0}; /* index_base 0 */
    bad |= pfam_mesh_check(&m, &d) == PFAM_OK;
    pfam_diag_format(&d, "pfam_mesh_check", line, sizeof line);
    emit("mesh", line);
  }
#endif
  return bad;
}

#endif /* PFAMT_REFUSALS_H */
