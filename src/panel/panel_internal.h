/*
 * panel_internal.h: what the panel module's sources share. Not installed.
 *
 * The module, by file:
 *   why.c        the one way a failure fills the caller's `why`
 *   memory.c     allocation with a byte count (the result's peak memory)
 *   mesh.c       mesh storage
 *   check.c      the closed-surface checks of pfam_mesh_check
 *   intersect.c  crossing faces and nested components
 *   section.c    the canopy's section shapes: ellipse, NACA 4-digit, Clark Y
 *   generate.c   the canopy and ellipsoid meshes
 *   obj.c        Wavefront OBJ reading and writing
 *   input.c      what the readers share; pfam_mesh_read, any format by content
 *   stl.c        STL reading (binary and ASCII), vertices welded
 *   polygon.c    faces of more than three vertices made into panels
 *   geometry.c   flat panels made from faces; face normals and volumes
 *   influence.c  the exact source and doublet integrals of a flat panel
 *   symmetry.c   the mirror check of the plane y = 0
 *   assembly.c   the dense systems and the apparent mass from their solution
 *   linsolve.c   GMRES and LU
 *   solve.c      pfam_panel_solve: options, order of the steps, timing
 *   richardson.c pfam_panel_richardson
 *   expansion.c  Cartesian multipole and local expansions (the fast far field)
 *   tree.c       the k-d tree of points the fast method clusters panels by
 *   threads.c    a parallel loop over pthreads
 *   fast.c       the fast method: near field, far field, preconditioner
 */
#ifndef PFAM_PANEL_INTERNAL_H
#define PFAM_PANEL_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include <unistd.h> /* _POSIX_VERSION */

#if defined(_POSIX_VERSION) && _POSIX_VERSION >= 200809L
#  include <locale.h>
#  define PFAMI_HAVE_USELOCALE 1
#else
#  define PFAMI_HAVE_USELOCALE 0
#endif

#include "../core/internal.h"
#include "parafoil_am/panel.h"

/* An upper bound on vertices and faces that keeps every size computation
 * far from overflow. */
#define PFAMI_MAX_ITEMS ((size_t)1 << 28)

#define PFAMI_FOUR_PI (4.0 * PFAMI_PI)

/* ---- why.c ---------------------------------------------------------------- */

/* Writes the formatted reason into why (PFAM_WHY_LEN bytes) unless it is
 * NULL, and returns s: every failure that has a reason goes through here. */
PFAMI_HIDDEN pfam_status pfami_fail(char *why, pfam_status s, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* "face 12 (vertices 3 4 9 8)": a face named so that it can be found in
 * the user's file whatever the numbering (a reader may split polygons). */
#define PFAMI_FACE_NAME 112
PFAMI_HIDDEN const char *pfami_face_name(const pfam_mesh *m, size_t i, char buf[PFAMI_FACE_NAME]);

/* A section ready to evaluate (section.c): its mean line and its thickness
 * form, of maximum 1, at x from the leading edge over the chord. */
#define PFAMI_CLARKY_N 17 /* the Clark Y's stations */
typedef struct pfami_section {
  pfam_section_kind kind;
  int plain;         /* the paper's ellipse without camber: pfam_mesh_canopy's own expressions */
  double m, p;       /* the NACA mean line (ELLIPSE, NACA4): its maximum and where; m = 0: none */
  double form_scale; /* 1 / the thickness form's own maximum */
  double mean_scale; /* Clark Y: the camber over its published mean line's maximum */
  double u[PFAMI_CLARKY_N];                   /* Clark Y: sqrt of the stations */
  double th[PFAMI_CLARKY_N], th2[PFAMI_CLARKY_N]; /* its thickness: values, spline's y'' */
  double mn[PFAMI_CLARKY_N], mn2[PFAMI_CLARKY_N]; /* its mean line: values, spline's y'' */
} pfami_section;
/* The statuses of pfam_mesh_canopy_section() for s alone. */
PFAMI_HIDDEN pfam_status pfami_section_check(const pfam_section *s);
/* S from s, which pfami_section_check() accepts. */
PFAMI_HIDDEN void pfami_section_init(const pfam_section *s, pfami_section *S);
/* The mean line's height over the chord and the thickness form (maximum 1)
 * at x in [0, 1] from the leading edge. */
PFAMI_HIDDEN void pfami_section_at(const pfami_section *S, double x, double *mean, double *form);

/* ---- memory.c ------------------------------------------------------------- */

/* Allocation with a running total, for the peak-memory diagnostic. */
typedef struct pfami_arena {
  size_t bytes, peak;
} pfami_arena;

/* count * size zeroed bytes (count > 0), or NULL; give() takes back what
 * take() gave, with the same count and size. */
PFAMI_HIDDEN void *pfami_take(pfami_arena *a, size_t count, size_t size);
PFAMI_HIDDEN void pfami_give(pfami_arena *a, void *p, size_t count, size_t size);

/* ---- geometry.c ----------------------------------------------------------- */

/* A flat panel: the face projected onto its mean plane. */
typedef struct pfami_panel {
  int nv;          /* 3 or 4 */
  double v[4][3];  /* vertices, counter-clockwise about n */
  double t[4][3];  /* unit edge directions v[k] -> v[k+1] */
  double u[4][3];  /* t x n: in-plane normals pointing out of the panel */
  double n[3];     /* unit normal, out of the body */
  double c[3];     /* centroid: the collocation point */
  double area;
  double diam;     /* largest vertex-to-vertex distance */
} pfami_panel;

/* Two points at the same place, by value (so 0 and -0 agree; the mesh's
 * coordinates are finite) */
static inline int pfami_same_point(const double a[3], const double b[3])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* 3 for a triangle (f[3] < 0), else 4 */
static inline int pfami_face_size(const long f[4])
{
  return f[3] < 0 ? 3 : 4;
}

/* Newell's normal (twice the vector area) of face f, formed from its
 * vertices relative to the first one, so that it is as accurate far from
 * the origin as near it. */
PFAMI_HIDDEN void pfami_newell(const pfam_mesh *m, const long f[4], double out[3]);

/* Builds the flat panel of face i of a mesh that passed pfam_mesh_check
 * (every face has an area, every edge a length). */
PFAMI_HIDDEN void pfami_panel_make(const pfam_mesh *m, size_t i, pfami_panel *p);

/* The mirror image of p in the plane y = 0, wound so that its normal still
 * points out of the (mirrored) body. */
PFAMI_HIDDEN void pfami_panel_mirror(const pfami_panel *p, pfami_panel *out);

/* The triangles of face f, as vertex indices: one for a triangle, two for
 * a quadrilateral, split along its shorter diagonal (the same split
 * whichever vertex the face starts from; ties go to the diagonal with the
 * smaller vertex index). Returns the count. */
PFAMI_HIDDEN int pfami_face_triangles(const pfam_mesh *m, const long f[4], long tri[2][3]);

/* Six times the volume enclosed by the faces [0, nf) listed in idx (all
 * faces when idx is NULL), positive for outward normals: a tetrahedron
 * from the point o over each triangle of pfami_face_triangles(). */
PFAMI_HIDDEN double pfami_volume6(const pfam_mesh *m, const size_t *idx, size_t nf,
                                  const double o[3]);

/* The frame in which a mesh has unit size: the centre c of the bounding
 * box of the vertices its faces use (with c[1] = 0 if keep_y), and e with
 * the box's largest side between 2^(e-2) and 2^(e-1). Every geometric test
 * and the solver work on the copy (v - c) 2^-e (pfami_unit_copy), which is
 * exact but for the one rounding of the subtraction, so that they do not
 * depend on where the body lies or on its units. */
PFAMI_HIDDEN void pfami_unit_frame(const pfam_mesh *m, int keep_y, double c[3], int *e);
PFAMI_HIDDEN void pfami_unit_copy(const pfam_mesh *m, const double c[3], int e, double (*v)[3]);

/* ---- input.c -------------------------------------------------------------- */

/* The C locale for numbers, for the calling thread only: enter() returns 0
 * when it cannot be had (out of memory); leave() restores the thread's own. */
typedef struct pfami_c_locale {
#if PFAMI_HAVE_USELOCALE
  locale_t c, old;
#else
  int unused;
#endif
} pfami_c_locale;

PFAMI_HIDDEN int pfami_c_locale_enter(pfami_c_locale *l);
PFAMI_HIDDEN void pfami_c_locale_leave(pfami_c_locale *l);

/* A growable array of n items of `size` bytes (room for cap), at most
 * PFAMI_MAX_ITEMS; reserve() and push() return 0 when memory runs out, the
 * array as it was. */
typedef struct pfami_grow {
  void *p;
  size_t n, cap, size;
} pfami_grow;

PFAMI_HIDDEN int pfami_reserve(pfami_grow *g, size_t n);
PFAMI_HIDDEN int pfami_push(pfami_grow *g, const void *item);

/* s[0, len) is the word w (lower case) in any case. */
PFAMI_HIDDEN int pfami_same_word(const char *s, size_t len, const char *w);

/* A decimal number, [+-](d+[.d*]|.d+)([eE][+-]d+), or inf, infinity or nan
 * in any case; every byte of the token is checked (a NUL is not a number). */
PFAMI_HIDDEN int pfami_number_syntax(const char *s, size_t len);

/* The number of a token, read in the current locale (enter the C locale
 * first); scratch holds its NUL-terminated copy (the buffer need not be
 * terminated, and a token has no length limit). Returns 1 on success, 0 for
 * a token that is not a number, -1 out of memory. */
PFAMI_HIDDEN int pfami_number(const char *s, size_t len, pfami_grow *scratch, double *out);

/* Up to 24 bytes of a token for a message, with anything unprintable (a
 * NUL, say) shown as \xNN. */
#define PFAMI_QUOTED 100
PFAMI_HIDDEN const char *pfami_quoted(const char *t, size_t tl, char out[PFAMI_QUOTED]);

/* A parser of a whole file in memory, as pfam_mesh_parse_obj(). */
typedef pfam_status (*pfami_parser)(const char *data, size_t len, pfam_mesh *out, char *why);

/* The whole of stream f (a file, a pipe, a FIFO; `name` in messages, NULL
 * for "the input"), or of the file at path (a directory is PFAM_EIO), given
 * to parse. */
PFAMI_HIDDEN pfam_status pfami_read_stream(FILE *f, const char *name, pfami_parser parse,
                                           pfam_mesh *out, char *why);
PFAMI_HIDDEN pfam_status pfami_read_path(const char *path, pfami_parser parse, pfam_mesh *out,
                                         char *why);

/* ---- stl.c ---------------------------------------------------------------- */

/* What a buffer holds, by its content: a binary STL (its size fits its
 * triangle count, or it has a NUL byte among the first 84, which no text
 * file has), an ASCII STL (it begins with the word "solid"), or neither. */
typedef enum pfami_stl_kind_t { PFAMI_NOT_STL, PFAMI_STL_ASCII, PFAMI_STL_BINARY } pfami_stl_kind_t;
PFAMI_HIDDEN pfami_stl_kind_t pfami_stl_kind(const char *data, size_t len);

/* ---- polygon.c ------------------------------------------------------------ */

/* The most vertices of a non-convex face that can be split (ear clipping
 * costs O(k^2) for one; a convex one costs O(k) and has no limit). */
#define PFAMI_MAX_NONCONVEX 10000

/* The faces of polygon ix[0..k), k >= 4, of vertices v: itself for a
 * convex quadrilateral, else k - 2 triangles by ear clipping in its plane;
 * out has room for k - 2 faces, *nout is set. PFAM_EMESH, with *reason,
 * for a polygon that has no area or is not simple; PFAM_ENOMEM. */
PFAMI_HIDDEN pfam_status pfami_polygon_split(const double (*v)[3], const long *ix, size_t k,
                                             long (*out)[4], size_t *nout, const char **reason);

/* ---- influence.c ---------------------------------------------------------- */

/* Exact source and doublet integrals of panel p at x (docs/panel.md):
 * *S = int dS/|x - x'|, *D = int n.(x - x')/|x - x'|^3 dS (the solid angle). */
PFAMI_HIDDEN void pfami_panel_influence(const pfami_panel *p, const double x[3], double *S,
                                        double *D);

/* S and D of panel p at x as both methods use them: exact within
 * sqrt(far2) panel diameters; beyond, those of a source and a normal dipole
 * of the panel's area at its centroid (the first terms of their multipole
 * expansions, in error by about (diameter / distance)^2 relative). Inline:
 * the dense assembly calls it N^2 times. */
static inline void pfami_influence(const pfami_panel *p, const double x[3], double far2,
                                   double *S, double *D)
{
  const double dx = x[0] - p->c[0], dy = x[1] - p->c[1], dz = x[2] - p->c[2];
  const double r2 = dx * dx + dy * dy + dz * dz;
  if (r2 > far2 * p->diam * p->diam) {
    const double r = sqrt(r2);
    *S = p->area / r;
    *D = p->area * (dx * p->n[0] + dy * p->n[1] + dz * p->n[2]) / (r2 * r);
  } else {
    pfami_panel_influence(p, x, S, D);
  }
}

/* ---- union-find (check.c's components, stl.c's welding) ----------------- */

/* The root of i, halving the path on the way. */
static inline size_t pfami_find(size_t *parent, size_t i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/* Joins the sets of a and b; the smaller root stays the root, so that the
 * result does not depend on the order of the joins. */
static inline void pfami_unite(size_t *parent, size_t a, size_t b)
{
  a = pfami_find(parent, a);
  b = pfami_find(parent, b);
  if (a < b)
    parent[b] = a;
  else if (b < a)
    parent[a] = b;
}

/* ---- check.c, intersect.c ------------------------------------------------ */

/* The connected components of a mesh's faces (joined across edges). */
typedef struct pfami_components {
  size_t n;      /* how many */
  size_t *comp;  /* the 0-based component of each face */
  size_t *first; /* the first face of each component */
} pfami_components;

PFAMI_HIDDEN void pfami_components_free(pfami_components *cs);

/* On the unit-size copy mn of a closed, outward mesh: no two faces cross
 * or overlap (a bounding-volume hierarchy keeps it O(N log N)), and no
 * component lies inside another (a winding number). */
PFAMI_HIDDEN pfam_status pfami_check_crossings(const pfam_mesh *mn, const pfami_components *cs,
                                               char *why);

/* Triangles s and t (vertex coordinates, and vertex indices to tell shared
 * vertices) cross or overlap: 0 for neighbours across an edge, and for
 * triangles that meet only at a shared vertex. Distances under 1e-10 count
 * as contact (the mesh has unit size). */
PFAMI_HIDDEN int pfami_triangles_meet(const double *const s[3], const long is[3],
                                      const double *const t[3], const long it[3]);

/* ---- symmetry.c ----------------------------------------------------------- */

/* Checks that mesh m is its own mirror image in the plane y = 0 and copies
 * the panels P (of m, or of its unit-size copy) at y > 0 into H (room for
 * n), setting *nh. */
PFAMI_HIDDEN pfam_status pfami_half_of(const pfam_mesh *m, const pfami_panel *P, size_t n,
                                       pfami_panel *H, size_t *nh, char *why);

/* ---- assembly.c ----------------------------------------------------------- */

/*
 * The dense linear systems of the six unit motions. Whole body: one system
 * of n unknowns with six right-hand sides. With the plane y = 0: two
 * systems of n (half the panels) unknowns, the symmetric motions u, w, q
 * and the antisymmetric v, p, r, three right-hand sides each.
 */
typedef struct pfami_problem {
  size_t n;     /* unknowns per system */
  int half;     /* 0: the whole body, 1: half of it with the plane y = 0 */
  int nsys;     /* systems: 1 or 2 */
  int nrhs;     /* right-hand sides per system: 6 or 3 */
  double *M[2]; /* the matrices, n x n, row-major */
  double *B;    /* right-hand sides, 6 columns of n */
  double *X;    /* solutions, 6 columns of n */
  double *bd;   /* the boundary data of the six motions, 6 per panel */
} pfami_problem;

PFAMI_HIDDEN pfam_status pfami_problem_alloc(pfami_arena *a, size_t n, int half,
                                             pfami_problem *pb);
PFAMI_HIDDEN void pfami_problem_free(pfami_arena *a, pfami_problem *pb);

/* Fills the matrices and right-hand sides for the panels P about ref
 * (which must lie in the plane y = 0 for a half problem). */
PFAMI_HIDDEN void pfami_assemble(const pfami_panel *P, const double ref[3],
                                 const pfam_panel_options *o, pfami_problem *pb);

/* The boundary data dphi/dn of the six unit motions at panel p, about ref. */
PFAMI_HIDDEN void pfami_motions(const pfami_panel *p, const double ref[3], double b[6]);

/* The right-hand-side columns in the order of the motions: in order for
 * the whole body; u, w, q then v, p, r for the half (the symmetric system,
 * then the antisymmetric one). */
PFAMI_HIDDEN extern const int pfami_motion_of[2][6];

/* A_kl = -rho sum_i phi_k,i b_l,i area_i from the solutions (not yet
 * symmetrised). */
PFAMI_HIDDEN void pfami_added_mass(const pfami_problem *pb, const pfami_panel *P, double rho,
                                   pfam_mat6 *A);

/* ---- linsolve.c ----------------------------------------------------------- */

/* A linear operator for GMRES: y_r = A x_r for the na vectors x[r] of
 * length n, of the right-hand-side columns cols[r] (an operator may treat
 * columns differently: the symmetric and antisymmetric systems); precond,
 * if not NULL, applies the inverse of a right preconditioner the same way. */
typedef struct pfami_operator {
  size_t n;
  void (*apply)(void *ctx, int na, const int *cols, double *const *x, double *const *y);
  void (*precond)(void *ctx, int na, const int *cols, double *const *x, double *const *y);
  void *ctx;
} pfami_operator;

/* a dense n x n row-major matrix as an operator */
typedef struct pfami_dense {
  const double *M;
  size_t n;
} pfami_dense;

/* Solves A X = B for nr <= 6 right-hand sides (columns of op->n) by GMRES
 * to the tolerance of o, adding the iterations to *iters. */
PFAMI_HIDDEN pfam_status pfami_gmres(pfami_arena *a, const pfami_operator *op, int nr,
                                     const double *B, double *X, const pfam_panel_options *o,
                                     int *iters, char *why);

/* Solves M X = B for nr right-hand sides (columns of n) with the solver of
 * o; LU overwrites M and B. Adds GMRES iterations to *iters. */
PFAMI_HIDDEN pfam_status pfami_linsolve(pfami_arena *a, double *M, size_t n, int nr, double *B,
                                        double *X, const pfam_panel_options *o, int *iters,
                                        char *why);

/* ---- expansion.c ---------------------------------------------------------- */

#define PFAMI_MAX_ORDER 8
#define PFAMI_MAX_COEF 165  /* multi-indices of order <= PFAMI_MAX_ORDER */
#define PFAMI_MAX_COEF2 969 /* ... of order <= 2 PFAMI_MAX_ORDER */
#define PFAMI_LANES 6       /* vectors carried by every expansion */

typedef struct pfami_recurrence {
  int one[3], two[3]; /* indices of a_(m - e_d), a_(m - 2 e_d), or -1 */
  double c1, c2;      /* (2|m| - 1)/|m| and (|m| - 1)/|m| */
} pfami_recurrence;

typedef struct pfami_term {
  int out, in, a; /* coefficient indices, and the index of the factor */
  double c;       /* the constant factor */
} pfami_term;

/* The tables of the expansions of order p (expansion.c). */
typedef struct pfami_expansion {
  int p, nc, nc2; /* order, coefficients of order <= p and <= 2p */
  int (*k)[3];    /* the multi-indices, nc2 of them */
  int index[2 * PFAMI_MAX_ORDER + 1][2 * PFAMI_MAX_ORDER + 1][2 * PFAMI_MAX_ORDER + 1];
  pfami_recurrence *rec;
  pfami_term *m2l, *shift;
  int n_m2l, n_shift;
} pfami_expansion;

PFAMI_HIDDEN pfam_status pfami_expansion_make(pfami_arena *ar, int p, pfami_expansion *out);
PFAMI_HIDDEN void pfami_expansion_free(pfami_arena *ar, pfami_expansion *e);
/* h^k for the first nc multi-indices */
PFAMI_HIDDEN void pfami_expansion_powers(const pfami_expansion *e, const double h[3], int nc,
                                         double *pw);
/* Adds to the moments M a panel at h from the centre, of area `area`
 * with strengths w[PFAMI_LANES]: sources if nrm is NULL, else normal
 * dipoles of unit normal nrm. */
PFAMI_HIDDEN void pfami_p2m(const pfami_expansion *e, const double h[3], double area,
                            const double *nrm, const double *w, double *M);
/* M2M (up != 0; d = old centre - new centre) or L2L (up == 0; d = new
 * centre - old centre), added to out */
PFAMI_HIDDEN void pfami_shift(const pfami_expansion *e, const double d[3], int up,
                              const double *in, double *out);
/* Adds to L (about w) the field of M (about z), R = w - z */
PFAMI_HIDDEN void pfami_m2l(const pfami_expansion *e, const double R[3], const double *M,
                            double *L);
/* Adds to phi[PFAMI_LANES] the local expansion L at h from its centre */
PFAMI_HIDDEN void pfami_l2p(const pfami_expansion *e, const double h[3], const double *L,
                            double *phi);


/* ---- tree.c --------------------------------------------------------------- */

/* Median splits halve the points: a tree of PFAMI_MAX_ITEMS points is at
 * most 29 deep. */
#define PFAMI_MAX_DEPTH 40
/* The most points in a leaf of the fast method's trees. */
#define PFAMI_FAST_LEAF 64

typedef struct pfami_node {
  size_t lo, hi;     /* the points perm[lo..hi) */
  long child[2];     /* -1 for a leaf */
  long parent;       /* -1 for the root */
  int depth;
  double c[3];       /* centre of the bounding box */
  double r;          /* largest distance of a point from c */
  double diam;       /* largest panel diameter below (sources), else 0 */
} pfami_node;

typedef struct pfami_tree {
  size_t n, nn, cap; /* points, nodes, room for nodes */
  size_t *perm;      /* tree order -> point */
  size_t *pos;       /* point -> tree order */
  pfami_node *node;  /* node 0 is the root; children after parents */
  int depth;         /* the deepest node's depth */
  size_t at[PFAMI_MAX_DEPTH + 2]; /* the nodes of depth d: [at[d], at[d + 1]) */
} pfami_tree;

/* The k-d tree of points x[n] (n >= 1): split at the median of the longest
 * side of the bounding box until at most `leaf` points remain; diam[n]
 * (may be NULL) the panel diameters. */
PFAMI_HIDDEN pfam_status pfami_tree_build(pfami_arena *ar, const double (*x)[3],
                                          const double *diam, size_t n, size_t leaf,
                                          pfami_tree *t);
PFAMI_HIDDEN void pfami_tree_free(pfami_arena *ar, pfami_tree *t);

/* ---- threads.c ------------------------------------------------------------ */

/* Calls fn(ctx, i) for every i in [0, n) on up to `threads` threads (the
 * caller's among them), each i exactly once; the order is not fixed, so fn
 * must write only what belongs to i. Runs on the calling thread alone when
 * threads <= 1 or a thread cannot be started. */
PFAMI_HIDDEN void pfami_parallel(int threads, size_t n, void (*fn)(void *ctx, size_t i),
                                 void *ctx);
/* The processors online (at least 1, at most 64). */
PFAMI_HIDDEN int pfami_processors(void);

/* ---- fast.c --------------------------------------------------------------- */

/* The expansion order p and opening angle theta that keep the far field's
 * error in the matrix below tol (relative to its largest entry). */
PFAMI_HIDDEN void pfami_fast_params(double tol, int *p, double *theta);

/* The fast method's solve of the problem of panels P (n of them; with
 * half, the half at y > 0 of a symmetric body) about the origin, with
 * expansions of order p (<= PFAMI_MAX_ORDER) and opening angle theta: A as
 * pfami_added_mass gives it, and the diagnostics in res (iterations,
 * unknowns, times, far_order, opening_angle). */
PFAMI_HIDDEN pfam_status pfami_fast_solve(pfami_arena *ar, const pfami_panel *P, size_t n,
                                          int half, const pfam_panel_options *o, int p,
                                          double theta, pfam_mat6 *A, pfam_panel_result *res,
                                          char *why);

/* LU with partial pivoting of the m x m row-major block a, in place (Golub
 * and Van Loan, Alg. 3.4.1), pivots in piv[m]; a singular block is marked
 * (piv[0] = m) and block_solve then leaves b as it is: the identity, for a
 * preconditioner. */
PFAMI_HIDDEN void pfami_block_lu(double *a, size_t m, size_t *piv);
/* b = A^-1 b with the factors of pfami_block_lu */
PFAMI_HIDDEN void pfami_block_solve(const double *a, size_t m, const size_t *piv, double *b);

/* ---- solve.c -------------------------------------------------------------- */

/* Monotonic wall-clock seconds. */
PFAMI_HIDDEN double pfami_now(void);

/* PFAM_OK if the symmetric matrix A of a solve over `panels` panels at GMRES
 * tolerance tol is positive semi-definite within the method's own error;
 * else PFAM_ENOTSPD with the eigenvalues in why. */
PFAMI_HIDDEN pfam_status pfami_check_psd(const pfam_mat6 *A, size_t panels, double tol,
                                         char *why);

/* The progress callback, if there is one. */
static inline void pfami_progress(const pfam_panel_options *o, const char *stage, double f)
{
  if (o->progress != NULL)
    o->progress(o->progress_ctx, stage, f);
}

#endif /* PFAM_PANEL_INTERNAL_H */
