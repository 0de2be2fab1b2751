/*
 * report.h: the 6x6 matrix as the example programs print it, shared so that
 * pfam-print and pfam-panel show the same table and the same JSON.
 */
#ifndef PFAM_REPORT_H
#define PFAM_REPORT_H

#include <parafoil_am/parafoil_am.h>

/* An aligned table, rows and columns labelled u v w p q r (%12.6g). */
void pfam_report_matrix_text(const pfam_mat6 *A);
/* A JSON array of 6 rows of 6 numbers at 17 significant digits, no newline. */
void pfam_report_matrix_json(const pfam_mat6 *A);

/* The canopy, every field: a labelled block of lines, and a JSON object
 * (17 digits, no newline). */
void pfam_report_canopy_text(const pfam_canopy *c);
void pfam_report_canopy_json(const pfam_canopy *c);

#endif /* PFAM_REPORT_H */
