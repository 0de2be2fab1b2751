/* A_o = pfam_enclosed_air_matrix(c, rho, o) (help pfam_enclosed_air_matrix; air.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_enclosed_air_matrix";
  pfam_canopy c;
  double rho, o[3];
  pfam_mat6 A;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 3, 3, 1) || !pfamx_canopy(fn, prhs[0], 1, "c", &c) ||
      !pfamx_scalar(fn, prhs[1], 2, "rho", &rho) || !pfamx_vec3(fn, prhs[2], 3, "o", o))
    return;
  s = pfam_enclosed_air_matrix(&c, rho, o, &A);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, &c);
    return;
  }
  plhs[0] = pfamx_from_mat6(&A);
}
