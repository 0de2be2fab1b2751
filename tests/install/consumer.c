/*
 * consumer.c: a program outside the project that uses an installed
 * parafoil_am, built by CI through find_package, through pkg-config and
 * through add_subdirectory. Exits non-zero unless the numbers are right.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>

int main(void)
{
  const double o[3] = {0.0, 0.0, 0.0};
  pfam_canopy c;
  pfam_terms t;
  pfam_mat6 A;
  pfam_diag d = {0};
  char want[32], line[512];

  if (pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, &d) != PFAM_OK ||
      pfam_arched_terms(&c, &t, &d) != PFAM_OK || pfam_matrix(&t, 1.0, o, &A, &d) != PFAM_OK) {
    (void)pfam_diag_format(&d, "consumer", line, sizeof line);
    fprintf(stderr, "%s\n", line);
    return 1;
  }
  /* Eq. 45: J_c11 = R^2 m_f22 = 6.25 pi 0.0225 / 4 */
  if (fabs(A.m[3][3] - 6.25 * 3.14159265358979323846 * 0.0225 / 4.0) > 1e-15)
    return 1;
  snprintf(want, sizeof want, "%d.%d.%d", PFAM_VERSION_MAJOR, PFAM_VERSION_MINOR,
           PFAM_VERSION_PATCH);
  if (strcmp(want, pfam_version()) != 0)
    return 1;
  /* a refusal, in the library's words through the installed headers */
  if (pfam_canopy_make(9.0, 1.0, 0.15, 2.5, 0.611, &c, &d) != PFAM_EDOM ||
      strcmp(d.field, "span") != 0)
    return 1;
  printf("consumer: parafoil_am %s, J_c11 = %.6f\n", pfam_version(), A.m[3][3]);
  return 0;
}
