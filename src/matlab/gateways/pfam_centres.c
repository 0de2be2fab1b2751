/* [a_pc, a_rc] = pfam_centres(A_c) (help pfam_centres; matrix.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_centres";
  pfam_mat6 A;
  double pc, rc;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 1, 1, 2) || !pfamx_mat6(fn, prhs[0], 1, "A_c", &A))
    return;
  s = pfam_centres(&A, &pc, &rc);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = mxCreateDoubleScalar(pc);
  if (nlhs > 1)
    plhs[1] = mxCreateDoubleScalar(rc);
}
