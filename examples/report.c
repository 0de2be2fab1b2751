/*
 * report.c: the 6x6 matrix as the example programs print it (report.h).
 */
#include "report.h"

#include <stdio.h>

static const char *const axis[6] = {"u", "v", "w", "p", "q", "r"};

void pfam_report_matrix_text(const pfam_mat6 *A)
{
  int i, j;
  printf("      ");
  for (j = 0; j < 6; ++j)
    printf(" %12s", axis[j]);
  printf("\n");
  for (i = 0; i < 6; ++i) {
    printf("  %-3s ", axis[i]);
    for (j = 0; j < 6; ++j)
      printf(" %12.6g", A->m[i][j]);
    printf("\n");
  }
}

void pfam_report_matrix_json(const pfam_mat6 *A)
{
  int i, j;
  printf("[");
  for (i = 0; i < 6; ++i) {
    printf("%s[", i ? "," : "");
    for (j = 0; j < 6; ++j)
      printf("%s%.17g", j ? "," : "", A->m[i][j]);
    printf("]");
  }
  printf("]");
}
