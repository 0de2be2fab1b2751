/**
 * @file types.h
 * @brief Fixed-size matrix types.
 *
 * Matrices are wrapped in structs because ISO C before C23 warns when a plain
 * `double[6][6]` is passed to a `const double[6][6]` parameter; the struct
 * keeps full const-correctness and can be copied by assignment.
 */
#ifndef PARAFOIL_AM_TYPES_H
#define PARAFOIL_AM_TYPES_H

/**
 * @brief A 6x6 matrix, row-major.
 *
 * As a generalized inertia it acts on the state [v; omega]: rows and
 * columns 0-2 are translation (x, y, z), 3-5 are rotation (roll, pitch, yaw).
 */
typedef struct pfam_mat6 {
  double m[6][6]; /**< m[row][column] */
} pfam_mat6;

/** @brief A 3x3 matrix, row-major. */
typedef struct pfam_mat3 {
  double m[3][3]; /**< m[row][column] */
} pfam_mat3;

#endif /* PARAFOIL_AM_TYPES_H */
