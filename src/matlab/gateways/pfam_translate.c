/* A_q = pfam_translate(A_o, d) (help pfam_translate; matrix.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_translate";
  pfam_mat6 A, Q;
  double d[3];
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 2, 2, 1) || !pfamx_mat6(fn, prhs[0], 1, "A_o", &A) ||
      !pfamx_vec3(fn, prhs[1], 2, "d", d))
    return;
  s = pfam_translate(&A, d, &Q);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_mat6(&Q);
}
