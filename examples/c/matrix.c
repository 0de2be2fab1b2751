/* examples/c/matrix.c: the terms and the 6x6 apparent-mass matrix of the
 * paper's arched wing (Barrows 2002, Table 2), in sea-level air.
 *
 * Build it against the installed package (docs/c.md):
 *   cc matrix.c $(pkg-config --cflags --libs parafoil_am) -o matrix && ./matrix
 */
#include <stdio.h>

#include <parafoil_am/parafoil_am.h>

int main(void)
{
  const double o[3] = {0.0, 0.0, 0.0}; /* O = the confluence point */
  pfam_canopy c;
  pfam_terms t;
  pfam_mat6 A;
  pfam_diag d = {0}; /* why a call failed, if one does */
  char line[512];

  /* b = 3, c = 1, t = 0.15, R = 2.5, Theta = 0.611 rad, with the paper's
   * k_A = 0.85, k_B = 1 and h* = Theta/4; 1.225 kg/m^3 */
  if (pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, &d) != PFAM_OK ||
      pfam_arched_terms(&c, &t, &d) != PFAM_OK || pfam_matrix(&t, 1.225, o, &A, &d) != PFAM_OK) {
    pfam_diag_format(&d, "matrix", line, sizeof line);
    fprintf(stderr, "%s\n", line);
    return 1;
  }
  printf("a_pc = %.4f, a_rc = %.4f, A15 = %.5f\n", t.a_pc, t.a_rc, A.m[0][4]);
  return 0;
}
