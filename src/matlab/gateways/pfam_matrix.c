/* A_o = pfam_matrix(t, rho, o) (help pfam_matrix; matrix.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_matrix";
  pfam_terms t;
  double rho, o[3];
  pfam_mat6 A;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 3, 3, 1) || !pfamx_terms(fn, prhs[0], 1, "t", &t) ||
      !pfamx_scalar(fn, prhs[1], 2, "rho", &rho) || !pfamx_vec3(fn, prhs[2], 3, "o", o))
    return;
  s = pfam_matrix(&t, rho, o, &A);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_mat6(&A);
}
