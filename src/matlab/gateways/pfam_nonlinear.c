/* [f, g] = pfam_nonlinear(A_o, v, w, flags) (help pfam_nonlinear; dynamics.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_nonlinear";
  pfam_mat6 A;
  double v[3], w[3], f[3], g[3];
  unsigned flags = 0u;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 3, 4, 2) || !pfamx_mat6(fn, prhs[0], 1, "A_o", &A) ||
      !pfamx_vec3(fn, prhs[1], 2, "v", v) || !pfamx_vec3(fn, prhs[2], 3, "w", w) ||
      (nrhs > 3 && !pfamx_flags(fn, prhs[3], 4, "flags", &flags)))
    return;
  s = pfam_nonlinear(&A, v, w, flags, f, g);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_vec3(f);
  if (nlhs > 1)
    plhs[1] = pfamx_from_vec3(g);
}
