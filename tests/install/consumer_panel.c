/*
 * consumer_panel.c: a program outside the project that uses the installed
 * panel module. The sphere's apparent mass is (2/3) pi r^3; 768 panels give
 * it within 1%.
 */
#include <math.h>
#include <stdio.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

int main(void)
{
  const double ax[3] = {1.0, 1.0, 1.0}, ref[3] = {0.0, 0.0, 0.0};
  const double exact = 2.0 / 3.0 * 3.14159265358979323846;
  pfam_mesh m = {0, 0, NULL, NULL};
  pfam_panel_result r;
  pfam_diag d = {0};
  char line[512];
  if (pfam_mesh_ellipsoid(ax, 1, 32, 24, &m, &d) != PFAM_OK ||
      pfam_panel_result_init(&r, sizeof r, &d) != PFAM_OK ||
      pfam_panel_solve(&m, ref, 1.0, NULL, &r, &d) != PFAM_OK) {
    pfam_diag_format(&d, "consumer_panel", line, sizeof line);
    fprintf(stderr, "%s\n", line);
    pfam_mesh_free(&m);
    return 1;
  }
  pfam_mesh_free(&m);
  if (fabs(r.A.m[0][0] / exact - 1.0) > 0.01)
    return 1;
  printf("consumer_panel: %zu panels, sphere m11 = %.5f (exact %.5f)\n", r.panels, r.A.m[0][0],
         exact);
  return 0;
}
