/*
 * report.h: the 6x6 matrix as the example programs print it, shared so that
 * pfam-print and pfam-panel show the same table and the same JSON.
 */
#ifndef PFAMP_REPORT_H
#define PFAMP_REPORT_H

#include <parafoil_am/parafoil_am.h>

/* An aligned table, rows and columns labelled u v w p q r (%12.6g); a
 * negative zero shows as 0, here and in the JSON. */
void pfamp_report_matrix_text(const pfam_mat6 *A);
/* A JSON array of 6 rows of 6 numbers at 17 significant digits, no newline. */
void pfamp_report_matrix_json(const pfam_mat6 *A);

/* The canopy, every field: a labelled block of lines, and a JSON object
 * (17 digits, no newline). */
void pfamp_report_canopy_text(const pfam_canopy *c);
void pfamp_report_canopy_json(const pfam_canopy *c);

/* One number as CSV and SDF print it: 17 significant digits (round trip),
 * "0" for a negative zero, "nan"/"inf" never (callers print finite values).
 * The programs never call setlocale, so the decimal point is '.'. */
void pfamp_report_number(double x);

/* The 36 entries as CSV fields, each preceded by a comma: the header
 * ",A11,A12,...,A66" (the paper's 1-based indices, row by row) and the
 * values, A.m[0][0] first. */
void pfamp_report_matrix_csv_header(void);
void pfamp_report_matrix_csv(const pfam_mat6 *A);

/* A matrix in the library's body axes (x forward, y right, z down) turned
 * into Gazebo's link frame (x forward, y left, z up), the same axes turned
 * 180 degrees about x: out = T A T^T, T = diag(1, -1, -1, 1, -1, -1), so
 * A_ij changes sign where exactly one of i, j is v, w, q or r (1, 2, 4, 5).
 * out may be A. */
void pfamp_report_link_frame(const pfam_mat6 *A, pfam_mat6 *out);

/* SDFormat's <fluid_added_mass> element (SDFormat 1.10 and later), for
 * <inertial>: the 21 upper-triangle entries of A, already in the link
 * frame, as <xx> <xy> <xz> <xp> <xq> <xr> <yy> ... <rr>, one a line,
 * the element at column 0 and its entries indented by two spaces. */
void pfamp_report_sdf_element(const pfam_mat6 *A_link);

/* The usage error of a physical format (sdf) without --density, the same
 * words in pfam-print and pfam-panel: SDFormat is SI, and no density is
 * assumed for it. */
extern const char pfamp_report_density_needed[];

/* s as a JSON string, quoted and escaped (RFC 8259), no newline. */
void pfamp_report_json_string(const char *s);

/* The canopy's lengths and arc for the comment of an SDF block, "     " at
 * the head of each line, no "--" (XML comments forbid it): span, chord,
 * thickness, R and Theta, in metres, radians. */
void pfamp_report_sdf_canopy(const pfam_canopy *c);

#endif /* PFAMP_REPORT_H */
