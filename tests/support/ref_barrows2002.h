/*
 * ref_barrows2002.h: reference data from T. M. Barrows, "Apparent Mass of
 * Parafoils with Spanwise Camber", J. Aircraft 39(3), 2002.
 *
 * Source of every number below: Table 1 (flat wing) and Table 2 (arched
 * wing) of the paper, as printed, with the geometry of the text: b = 3,
 * c = 1, t = 0.15 (Fig. 3), R = 2.5 (Eq. 41), Theta = 0.611 rad (Eq. 42).
 * "VSAERO" columns are potential-flow panel results (reference data, not
 * outputs of the formulas); "Approximation" columns are the paper's own
 * evaluation of its formulas.
 *
 * half_unit is half a unit in the last printed digit: the tolerance for
 * reproducing a printed approximation.
 */
#ifndef REF_BARROWS2002_H
#define REF_BARROWS2002_H

#define REF_SPAN 3.0
#define REF_CHORD 1.0
#define REF_THICKNESS 0.15
#define REF_ARC_RADIUS 2.5
#define REF_ARC_HALF_ANGLE 0.611

typedef struct ref_row {
  const char *term;
  double vsaero; /* the paper's panel-code value */
  double approx; /* the paper's approximation */
  double half_unit;
} ref_row;

/* Index order in both tables: m11, m22, m33, I11, I22, I33, then a_pc, a_rc. */
enum { REF_M11, REF_M22, REF_M33, REF_I11, REF_I22, REF_I33, REF_APC, REF_ARC };

/* Table 1: panel code values vs approximation, flat wing. */
static const ref_row ref_table1[6] = {
    {"m_f11", 0.0466, 0.0449, 0.00005}, {"m_f22", 0.0176, 0.0177, 0.00005},
    {"m_f33", 1.94, 1.77, 0.005},       {"I_f11", 1.041, 1.11, 0.005},
    {"I_f22", 0.0646, 0.0693, 0.00005}, {"I_f33", 0.0257, 0.0334, 0.00005},
};

/* Table 2: panel code values vs approximation, arched wing. */
static const ref_row ref_table2[8] = {
    {"m11", 0.0503, 0.0478, 0.00005}, {"m22", 0.206, 0.221, 0.0005},
    {"m33", 1.90, 1.77, 0.005},       {"I11", 0.104, 0.100, 0.0005},
    {"I22", 0.0624, 0.0693, 0.00005}, {"I33", 0.0379, 0.0395, 0.00005},
    {"a_pc", 2.38, 2.35, 0.005},      {"a_rc", 0.172, 0.215, 0.0005},
};

#endif /* REF_BARROWS2002_H */
