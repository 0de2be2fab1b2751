/* [dv, dw] = pfam_accelerations(A_real, A_app, v, w, wind, f_ext, g_ext, flags)
 * (help pfam_accelerations; dynamics.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_accelerations";
  static const char *const names[5] = {"v", "w", "wind", "f_ext", "g_ext"};
  pfam_mat6 Ar, Aa;
  double x[5][3], dv[3], dw[3];
  unsigned flags = 0u;
  pfam_status s;
  int i;
  if (!pfamx_nargs(fn, nlhs, nrhs, 7, 8, 2) || !pfamx_mat6(fn, prhs[0], 1, "A_real", &Ar) ||
      !pfamx_mat6(fn, prhs[1], 2, "A_app", &Aa))
    return;
  for (i = 0; i < 5; ++i)
    if (!pfamx_vec3(fn, prhs[2 + i], 3 + i, names[i], x[i]))
      return;
  if (nrhs > 7 && !pfamx_flags(fn, prhs[7], 8, "flags", &flags))
    return;
  s = pfam_accelerations(&Ar, &Aa, x[0], x[1], x[2], x[3], x[4], flags, dv, dw);
  if (s != PFAM_OK) {
    pfamx_fail(fn, s, NULL);
    return;
  }
  plhs[0] = pfamx_from_vec3(dv);
  if (nlhs > 1)
    plhs[1] = pfamx_from_vec3(dw);
}
