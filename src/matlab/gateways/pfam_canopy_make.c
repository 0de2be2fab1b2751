/* c = pfam_canopy_make(span, chord, thickness, arc_radius, arc_half_angle)
 * (help pfam_canopy_make; canopy.h) */
#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_canopy_make";
  static const char *const names[5] = {"span", "chord", "thickness", "arc_radius",
                                       "arc_half_angle"};
  double x[5];
  pfam_canopy c;
  int i;
  if (!pfamx_nargs(fn, nlhs, nrhs, 5, 5, 1))
    return;
  for (i = 0; i < 5; ++i)
    if (!pfamx_scalar(fn, prhs[i], i + 1, names[i], &x[i]))
      return;
  c = pfam_canopy_make(x[0], x[1], x[2], x[3], x[4]);
  plhs[0] = pfamx_from_canopy(&c);
}
