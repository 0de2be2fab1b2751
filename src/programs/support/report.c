/*
 * report.c: the 6x6 matrix as the example programs print it (report.h).
 */
#include "report.h"

#include <stdio.h>

static const char *const axis[6] = {"u", "v", "w", "p", "q", "r"};

void pfamp_report_matrix_text(const pfam_mat6 *A)
{
  int i, j;
  printf("      ");
  for (j = 0; j < 6; ++j)
    printf(" %12s", axis[j]);
  printf("\n");
  for (i = 0; i < 6; ++i) {
    printf("  %-3s ", axis[i]);
    for (j = 0; j < 6; ++j)
      printf(" %12.6g", A->m[i][j] + 0.0); /* no "-0" */
    printf("\n");
  }
}

void pfamp_report_matrix_json(const pfam_mat6 *A)
{
  int i, j;
  printf("[");
  for (i = 0; i < 6; ++i) {
    printf("%s[", i ? "," : "");
    for (j = 0; j < 6; ++j)
      printf("%s%.17g", j ? "," : "", A->m[i][j] + 0.0);
    printf("]");
  }
  printf("]");
}

static const char *hstar_name(pfam_hstar h)
{
  return h == PFAM_HSTAR_ARC ? "arc" : "quarter-theta";
}

void pfamp_report_canopy_text(const pfam_canopy *c)
{
  printf("canopy\n");
  printf("  span b             %.6g\n", c->span);
  printf("  chord c            %.6g\n", c->chord);
  printf("  thickness t        %.6g\n", c->thickness);
  printf("  arc radius R       %.6g\n", c->arc_radius);
  printf("  arc half-angle     %.6g rad (%.4g deg)\n", c->arc_half_angle,
         c->arc_half_angle * 180.0 / 3.14159265358979323846);
  printf("  k_A, k_B           %.6g, %.6g\n", c->k_A, c->k_B);
  printf("  h* (Eq. 43)        %s\n", hstar_name(c->hstar));
}

void pfamp_report_canopy_json(const pfam_canopy *c)
{
  printf("{\"span\":%.17g,\"chord\":%.17g,\"thickness\":%.17g,\"arc_radius\":%.17g,"
         "\"arc_half_angle\":%.17g,\"k_A\":%.17g,\"k_B\":%.17g,\"hstar\":\"%s\"}",
         c->span, c->chord, c->thickness, c->arc_radius, c->arc_half_angle, c->k_A, c->k_B,
         hstar_name(c->hstar));
}

void pfamp_report_number(double x)
{
  printf("%.17g", x + 0.0); /* -0 + 0 is +0 */
}

void pfamp_report_matrix_csv_header(void)
{
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      printf(",A%d%d", i + 1, j + 1);
}

void pfamp_report_matrix_csv(const pfam_mat6 *A)
{
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      printf(",");
      pfamp_report_number(A->m[i][j]);
    }
}

void pfamp_report_link_frame(const pfam_mat6 *A, pfam_mat6 *out)
{
  /* v = (u, v, w) and w = (p, q, r) both turn as vectors under the proper
   * rotation diag(1, -1, -1): v' = T3 v, w' = T3 w, and the kinetic energy
   * x^T A x / 2 = x'^T A' x' / 2 gives A' = T A T^T, T^{-1} = T^T = T */
  static const double t[6] = {1.0, -1.0, -1.0, 1.0, -1.0, -1.0};
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      out->m[i][j] = t[i] * t[j] * A->m[i][j] + 0.0;
}

void pfamp_report_sdf_element(const pfam_mat6 *A_link)
{
  static const char name[] = "xyzpqr";
  int i, j;
  printf("<fluid_added_mass>\n");
  for (i = 0; i < 6; ++i)
    for (j = i; j < 6; ++j) {
      printf("  <%c%c>", name[i], name[j]);
      pfamp_report_number(A_link->m[i][j]);
      printf("</%c%c>\n", name[i], name[j]);
    }
  printf("</fluid_added_mass>\n");
}

const char pfamp_report_density_needed[] =
    "--format sdf needs --density RHO in kg/m^3 (sea-level air is 1.225): SDFormat is SI, "
    "and no density is assumed for it";

void pfamp_report_json_string(const char *s)
{
  putchar('"');
  for (; *s != '\0'; ++s) {
    const unsigned char ch = (unsigned char)*s;
    if (ch == '"' || ch == '\\')
      printf("\\%c", ch);
    else if (ch < 0x20)
      printf("\\u%04x", ch);
    else
      putchar(ch);
  }
  putchar('"');
}

void pfamp_report_sdf_canopy(const pfam_canopy *c)
{
  printf("     The canopy, lengths in m: span %.9g, chord %.9g, thickness %.9g,\n", c->span,
         c->chord, c->thickness);
  printf("     arc radius %.9g, arc half-angle %.9g rad.\n", c->arc_radius, c->arc_half_angle);
}
