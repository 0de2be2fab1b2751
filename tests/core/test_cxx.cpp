// test_cxx.cpp: the public headers compile as C++ and link from C++.
#include <parafoil_am/parafoil_am.h>

#include <cmath>
#include <cstdio>
#include <cstring>

int main()
{
  const pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t;
  pfam_mat6 A, B;
  const double o[3] = {0.0, 0.0, 0.0}, d[3] = {0.0, 0.0, -2.0};
  double pc = 0.0, rc = 0.0;

  if (pfam_arched_terms(&c, &t) != PFAM_OK || pfam_matrix(&t, 1.0, o, &A) != PFAM_OK ||
      pfam_translate(&A, d, &B) != PFAM_OK || pfam_centres(&A, &pc, &rc) != PFAM_OK) {
    std::fprintf(stderr, "a call failed\n");
    return 1;
  }
  // Eqs. 56-57 give back the centres put in
  if (std::fabs(pc - t.a_pc) > 1e-14 || std::fabs(rc - t.a_rc) > 1e-14) {
    std::fprintf(stderr, "centres %.17g %.17g, want %.17g %.17g\n", pc, rc, t.a_pc, t.a_rc);
    return 1;
  }
  if (std::strcmp(pfam_strerror(PFAM_EDOM), "finite input outside the model's domain") != 0)
    return 1;
  std::printf("C++ consumer: parafoil_am %s, A_o[0][4] = %.6g\n", pfam_version(), A.m[0][4]);
  return 0;
}
