/* A = pfam_ellipsoid_matrix(semi_axes, rho) (help pfam_ellipsoid_matrix; ellipsoid.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_ellipsoid_matrix";
  double ax[3], rho;
  pfam_mat6 A;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 2, 2, 1) || !pfamx_vec3(fn, prhs[0], 1, "semi_axes", ax) ||
      !pfamx_scalar(fn, prhs[1], 2, "rho", &rho))
    return;
  s = pfam_ellipsoid_matrix(ax, rho, &A);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_mat6(&A);
}
