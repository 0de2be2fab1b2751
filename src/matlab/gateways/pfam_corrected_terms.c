/* t = pfam_corrected_terms(c) (help pfam_corrected_terms; terms.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_corrected_terms";
  pfam_canopy c;
  pfam_terms t;
  pfam_status s;
  if (!pfamx_nargs(fn, nlhs, nrhs, 1, 1, 1) || !pfamx_canopy(fn, prhs[0], 1, "c", &c))
    return;
  s = pfam_corrected_terms(&c, &t);
  if (s != PFAM_OK) {
    pfamx_fail_corrected(fn, s, &c);
    return;
  }
  plhs[0] = pfamx_from_terms(&t);
}
