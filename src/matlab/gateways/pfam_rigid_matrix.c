/* A_o = pfam_rigid_matrix(mass, r_cg, J_cg) (help pfam_rigid_matrix; dynamics.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_rigid_matrix";
  double mass, r[3];
  pfam_mat3 J;
  pfam_mat6 A;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 3, 3, 1) || !pfamx_scalar(fn, prhs[0], 1, "mass", &mass) ||
      !pfamx_vec3(fn, prhs[1], 2, "r_cg", r) || !pfamx_mat3(fn, prhs[2], 3, "J_cg", &J))
    return;
  s = pfam_rigid_matrix(mass, r, &J, &A);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_mat6(&A);
}
