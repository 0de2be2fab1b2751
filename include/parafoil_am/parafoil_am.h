/**
 * @file parafoil_am.h
 * @brief Umbrella header: includes the whole public API of libparafoil_am.
 *
 * libparafoil_am computes the apparent (added) mass of parafoil canopies
 * after Barrows (2002): the flat-wing terms, the arch corrections, the roll
 * and pitch centres, the 6x6 apparent-mass matrix about any point, and the
 * equations of motion with real and apparent mass.
 *
 * Every function is pure: no global state, no heap, reentrant and
 * thread-safe. All inputs are checked before any output is written, so on
 * error every output is left untouched.
 */
#ifndef PARAFOIL_AM_H
#define PARAFOIL_AM_H

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "version.h"
#include "types.h"
#include "canopy.h"
#include "terms.h"
#include "matrix.h"
#include "dynamics.h"
#include "ellipsoid.h"
#include "air.h"

#endif /* PARAFOIL_AM_H */
