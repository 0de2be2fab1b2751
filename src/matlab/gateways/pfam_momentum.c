/* [p, h] = pfam_momentum(A_o, v, w) (help pfam_momentum; dynamics.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_momentum";
  pfam_mat6 A;
  double v[3], w[3], p[3], h[3];
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 3, 3, 2) || !pfamx_mat6(fn, prhs[0], 1, "A_o", &A) ||
      !pfamx_vec3(fn, prhs[1], 2, "v", v) || !pfamx_vec3(fn, prhs[2], 3, "w", w))
    return;
  s = pfam_momentum(&A, v, w, p, h);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_vec3(p);
  if (nlhs > 1)
    plhs[1] = pfamx_from_vec3(h);
}
