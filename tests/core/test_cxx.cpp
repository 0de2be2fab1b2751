// test_cxx.cpp: the public headers compile as C++ and link from C++.
#include <parafoil_am/parafoil_am.h>

#include <cmath>
#include <cstdio>
#include <cstring>

int main()
{
  pfam_canopy c;
  pfam_terms t;
  pfam_mat6 A, B;
  pfam_diag diag;
  const double o[3] = {0.0, 0.0, 0.0}, d[3] = {0.0, 0.0, -2.0};
  double pc = 0.0, rc = 0.0;
  char line[512];

  std::memset(&diag, 0, sizeof diag);
  if (pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, &diag) != PFAM_OK ||
      pfam_arched_terms(&c, &t, &diag) != PFAM_OK ||
      pfam_matrix(&t, 1.0, o, &A, &diag) != PFAM_OK ||
      pfam_translate(&A, d, &B, &diag) != PFAM_OK || pfam_centres(&A, &pc, &rc, &diag) != PFAM_OK) {
    pfam_diag_format(&diag, "test_cxx", line, sizeof line);
    std::fprintf(stderr, "%s\n", line);
    return 1;
  }
  // Eqs. 56-57 give back the centres put in
  if (std::fabs(pc - t.a_pc) > 1e-14 || std::fabs(rc - t.a_rc) > 1e-14) {
    std::fprintf(stderr, "centres %.17g %.17g, want %.17g %.17g\n", pc, rc, t.a_pc, t.a_rc);
    return 1;
  }
  if (std::strcmp(pfam_strerror(PFAM_EDOM), "finite input outside the model's domain") != 0)
    return 1;
  // the diag from C++: a refusal's line
  if (pfam_canopy_make(9.0, 1.0, 0.15, 2.5, 0.611, &c, &diag) != PFAM_EDOM)
    return 1;
  pfam_diag_format(&diag, "pfam_canopy_make", line, sizeof line);
  if (std::strcmp(line, "pfam_canopy_make: PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + "
                        "t = 3.018 within 5% (finite input outside the model's domain)") != 0) {
    std::fprintf(stderr, "got: %s\n", line);
    return 1;
  }
  std::printf("C++ consumer: parafoil_am %s, A_o[0][4] = %.6g\n", pfam_version(), A.m[0][4]);
  return 0;
}
