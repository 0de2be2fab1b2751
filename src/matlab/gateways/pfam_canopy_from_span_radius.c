/* c = pfam_canopy_from_span_radius(span, chord, thickness, arc_radius)
 * (help pfam_canopy_from_span_radius; canopy.h) */
#include <math.h>

#include "pfam_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char fn[] = "pfam_canopy_from_span_radius";
  static const char *const names[4] = {"span", "chord", "thickness", "arc_radius"};
  double x[4];
  pfam_canopy c;
  pfam_status s;
  int i;
  if (!pfamx_nargs(fn, nlhs, nrhs, 4, 4, 1))
    return;
  for (i = 0; i < 4; ++i)
    if (!pfamx_scalar(fn, prhs[i], i + 1, names[i], &x[i]))
      return;
  s = pfam_canopy_from_span_radius(x[0], x[1], x[2], x[3], &c);
  if (s != PFAM_OK) {
    /* the canopy it would have made, for pfam_canopy_check() to name the
     * member at fault (named only when the check gives the same status) */
    const pfam_canopy would =
        pfam_canopy_make(x[0], x[1], x[2], x[3], asin((x[0] - x[2]) / (2.0 * x[3])));
    pfamx_fail(fn, s, &would);
    return;
  }
  plhs[0] = pfamx_from_canopy(&c);
}
