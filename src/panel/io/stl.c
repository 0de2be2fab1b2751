/*
 * stl.c: STL meshes, binary and ASCII, as CAD programs export them.
 *
 * Reference: the StereoLithography Interface Specification (3D Systems,
 * 1989). A binary file is an 80-byte header (free text, which often begins
 * with "solid"), a uint32 count of triangles and, for each triangle, twelve
 * float32 (the facet normal, then three vertices) and a 2-byte attribute,
 * all little-endian: 84 + 50 count bytes. An ASCII file is
 *   solid [name]
 *     facet normal ni nj nk
 *       outer loop
 *         vertex x y z      (three times)
 *       endloop
 *     endfacet               (for each triangle)
 *   endsolid [name]
 * Here keywords are read in any case, with any white space and line ends
 * between them; several solids may follow one another, a name may be
 * missing or differ between "solid" and "endsolid", and a last "endsolid"
 * may be missing.
 *
 * An STL file gives each triangle vertices of its own, so that each
 * vertex of a closed surface is written about six times; the copies are
 * welded here (weld() below), and a surface that is not closed once they
 * are is refused, naming an open edge. Facet normals are read and not used:
 * the winding (counter-clockwise seen from outside, as for OBJ) decides
 * which side is out, as exporters write it; a file wound the other way has
 * its normals disagree with its winding, and pfam_mesh_check() reports it
 * as wound inward.
 */
#include <errno.h>
#include <stdlib.h>

#include "io_internal.h"

/* The binary format's numbers are IEEE 754 binary32. */
typedef char
    pfami_assert_float32[(sizeof(float) == 4 && FLT_MANT_DIG == 24 && FLT_MAX_EXP == 128) ? 1 : -1];

/*
 * Vertices are welded within WELD times the largest side L of the bounding
 * box of all the file's vertices. A binary STL holds float32, whose numbers
 * near a coordinate x are 2^-23 |x| apart (FLT_EPSILON |x|): two
 * computations of one vertex that an exporter rounds to neighbouring
 * float32 differ by FLT_EPSILON |x| <= FLT_EPSILON L for a body about the
 * origin, and no mesh stored as float32 can tell apart vertices closer than
 * that. It is far above the rounding of an ASCII file's decimal numbers
 * (1e-16 of them for 17 digits), and far below the edges of any mesh the
 * solver can use (2^28 faces on a sphere have edges of 1e-4 L).
 */
#define WELD ((double)FLT_EPSILON)

/*
 * A binary STL whose float32 coordinates are more than COARSE times the
 * body's size L apart is refused. Float32 holds a coordinate x to its
 * spacing there, 2^-23 |x| or less: for a body about the origin that is
 * 2^-23 L or less, but a body far from the origin (a part placed in a
 * large assembly, a site in map coordinates) is held only to the spacing
 * at its farthest coordinate, s, whatever its size. Rounding to it moves
 * every vertex by up to s/2 and collapses the triangles smaller than s
 * (which the welding then drops): the body is another one. Measured on the
 * paper's canopy (2952 triangles, L = 3) moved 10 to 10^5 along (1, 1, 1),
 * the matrix moves by up to 2.1 times s/L, and 24 triangles collapse at
 * s/L = 2.6e-3 (10^5 away); at the bound, 2^-14 = 6.1e-5 (a body 512 to
 * 1024 of its sizes from the origin), it moves by up to about 1.2e-4 of its
 * largest entry, 3% of the panel method's own error at the paper's 1920
 * panels (about 8/N). The welding's drops change the body by at most the
 * weld tolerance, 2^-23 L, below that.
 */
#define COARSE 0x1p-14

/* ---- reading the formats ---------------------------------------------------- */

static uint32_t le32(const unsigned char *b)
{
  return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

static int space(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/* The text begins (after a UTF-8 byte-order mark and white space) with the
 * word "solid", in any case. */
static int ascii_start(const char *d, size_t len)
{
  size_t i = len >= 3 && memcmp(d, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  while (i < len && space(d[i]))
    ++i;
  return i + 5 <= len && pfami_same_word(d + i, 5, "solid") && (i + 5 == len || space(d[i + 5]));
}

pfami_stl_kind_t pfami_stl_kind(const char *data, size_t len)
{
  if (len >= 84) {
    const uint32_t n = le32((const unsigned char *)data + 80);
    if ((len - 84) % 50 == 0 && (len - 84) / 50 == n)
      return PFAMI_STL_BINARY; /* even when the header begins with "solid" */
    if (memchr(data, '\0', 84) != NULL)
      return PFAMI_STL_BINARY; /* of the wrong size: refused as such */
  }
  return ascii_start(data, len) ? PFAMI_STL_ASCII : PFAMI_NOT_STL;
}

/* ---- welding ------------------------------------------------------------------ */

/* A vertex of the file (its place i in it: 3 per triangle) in its cell
 * c of the welding grid. */
typedef struct cellpt {
  int32_t c[3];
  uint32_t i;
} cellpt;

static int key_cmp(const int32_t a[3], const int32_t b[3])
{
  int j;
  for (j = 0; j < 3; ++j)
    if (a[j] != b[j])
      return a[j] < b[j] ? -1 : 1;
  return 0;
}

static int cellpt_cmp(const void *pa, const void *pb)
{
  const cellpt *a = (const cellpt *)pa, *b = (const cellpt *)pb;
  const int k = key_cmp(a->c, b->c);
  return k != 0 ? k : (a->i > b->i) - (a->i < b->i);
}

/* The cell with key k among the nc sorted keys, or nc. */
static size_t find_key(const int32_t (*key)[3], size_t nc, const int32_t k[3])
{
  size_t lo = 0, hi = nc;
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    const int c = key_cmp(key[mid], k);
    if (c == 0)
      return mid;
    if (c < 0)
      lo = mid + 1;
    else
      hi = mid;
  }
  return nc;
}

/* a before b in the order of x, then y, then z */
static int lex_less(const double a[3], const double b[3])
{
  int j;
  for (j = 0; j < 3; ++j)
    if (a[j] != b[j])
      return a[j] < b[j];
  return 0;
}

typedef struct edge {
  int32_t lo, hi;
} edge;

static int edge_cmp(const void *pa, const void *pb)
{
  const edge *a = (const edge *)pa, *b = (const edge *)pb;
  if (a->lo != b->lo)
    return a->lo < b->lo ? -1 : 1;
  return (a->hi > b->hi) - (a->hi < b->hi);
}

/* PFAM_OK if every edge of the triangles of m is used by at least two of
 * them; else PFAM_EMESH naming the first open edge (by vertex numbers) and
 * counting them. */
static pfam_status watertight(const pfam_mesh *m, double tol, const pfami_parse *ps,
                              pfam_diag *diag)
{
  const size_t ne = 3 * m->nf;
  edge *e = malloc(ne * sizeof *e);
  size_t i, g, open = 0, first = 0;
  if (e == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "STL: out of memory for %zu edges", ne);
  for (i = 0; i < m->nf; ++i) {
    int a;
    for (a = 0; a < 3; ++a) {
      const int32_t p = m->f[i][a], q = m->f[i][(a + 1) % 3];
      e[3 * i + (size_t)a].lo = p < q ? p : q;
      e[3 * i + (size_t)a].hi = p < q ? q : p;
    }
  }
  qsort(e, ne, sizeof *e, edge_cmp);
  for (g = 0; g < ne;) {
    size_t h = g + 1;
    while (h < ne && e[h].lo == e[g].lo && e[h].hi == e[g].hi)
      ++h;
    if (h - g == 1 && open++ == 0)
      first = g;
    g = h;
  }
  if (open > 0) {
    const double *a = m->v[e[first].lo], *b = m->v[e[first].hi];
    const pfam_status st = pfam_diag_fail(
        diag, PFAM_EMESH, ps->field,
        "the STL surface is not watertight after welding vertices within %.2g: edge %ld-%ld "
        "(at %.6g, %.6g, %.6g) is used by one face only (%zu open edges in all)",
        tol, (long)e[first].lo + pfami_base(diag), (long)e[first].hi + pfami_base(diag),
        0.5 * a[0] + 0.5 * b[0], 0.5 * a[1] + 0.5 * b[1], 0.5 * a[2] + 0.5 * b[2], open);
    free(e);
    return st;
  }
  free(e);
  return PFAM_OK;
}

/* The spacing of float32 numbers at x (finite): 2^(e - 23) for |x| in
 * [2^e, 2^(e+1)); 0 for x = 0. */
static double float32_spacing(double x)
{
  int e;
  if (x == 0.0)
    return 0.0;
  (void)frexp(fabs(x), &e); /* |x| = f 2^e, f in [0.5, 1) */
  return ldexp(1.0, e - 1 - (FLT_MANT_DIG - 1));
}

/* The triangle's corners span no area in the file: its cross product is
 * exactly zero (two corners equal, or all three on one line). */
static int zero_area(const double (*p)[3])
{
  const double a[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const double b[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  return a[1] * b[2] - a[2] * b[1] == 0.0 && a[2] * b[0] - a[0] * b[2] == 0.0 &&
         a[0] * b[1] - a[1] * b[0] == 0.0;
}

/*
 * The mesh of nt triangles whose vertices are raw[3t], raw[3t+1],
 * raw[3t+2] (finite), welded:
 * - Each vertex falls in a cell of a grid of side tol = WELD L anchored at
 *   the box's low corner (on the copy scaled by a power of two, so that
 *   the cells do not depend on the units). Cells that touch, across a face,
 *   an edge or a corner, are joined, and the vertices of each set of joined
 *   cells become one: vertices less than tol apart in each coordinate
 *   always merge, and exactly equal ones always fall in one cell; vertices
 *   2 tol or more apart in some coordinate never merge but through others
 *   between them (a chain, which no mesh coarser than tol has). Sorting
 *   makes it O(N log N).
 * - The merged vertex is the first of its copies in the order of x, then
 *   y, then z (-0 read as 0): a copy itself, the same whatever the order of
 *   the triangles. Vertices are numbered in the order the triangles first
 *   use them.
 * - A triangle that has two corners merged encloses nothing and is
 *   dropped: its edges are the same edge, twice or once over, on either
 *   side, so that a closed surface stays closed.
 * - The result must be watertight: every edge used by two faces or more.
 * - float32 (a binary file): the spacing of float32 at the farthest
 *   coordinate must be at most COARSE L.
 * On success ps->dropped and ps->note count the triangles dropped.
 */
/* The welding's state: the grid cells of the vertices and their sets. */
typedef struct welder {
  size_t np, nc;                /* vertices (three a triangle), cells */
  size_t *cell;                 /* the cell of each vertex */
  size_t *parent;               /* the union-find of the cells */
  int32_t (*key)[3];            /* each cell's grid coordinates, sorted */
  double (*rep)[3];             /* each set's merged vertex (at its root) */
  int32_t *vid;                 /* each set's vertex in the mesh, or -1 */
  int32_t nv;                   /* vertices used */
  size_t kept, flat, welded;    /* triangles kept; dropped of zero area, or collapsed */
  double lo[3], half, far, tol; /* the box's low corner, half its largest side, the
                                   farthest coordinate, WELD L */
} welder;

static void welder_free(welder *w)
{
  free(w->cell);
  free(w->key);
  free(w->parent);
  free(w->rep);
  free(w->vid);
}

/* The box of the vertices: its low corner, half its largest side (halves:
 * no overflow near DBL_MAX), the farthest coordinate, and tol. */
static void weld_box(const double (*raw)[3], welder *w)
{
  double hi[3];
  size_t i;
  int j;
  w->half = w->far = w->tol = 0.0;
  if (w->np == 0) /* the readers refuse a file without triangles before */
    return;
  for (j = 0; j < 3; ++j)
    w->lo[j] = hi[j] = raw[0][j];
  for (i = 1; i < w->np; ++i)
    for (j = 0; j < 3; ++j) {
      w->lo[j] = fmin(w->lo[j], raw[i][j]);
      hi[j] = fmax(hi[j], raw[i][j]);
    }
  for (j = 0; j < 3; ++j) {
    w->half = fmax(w->half, 0.5 * hi[j] - 0.5 * w->lo[j]);
    w->far = fmax(w->far, fmax(fabs(w->lo[j]), fabs(hi[j])));
  }
  w->tol = 2.0 * WELD * w->half; /* WELD L, for messages */
}

/* Each vertex's cell, the cells' sets (each joined with its neighbours)
 * and each set's merged vertex. PFAM_ENOMEM with the diag when memory
 * runs out. */
static pfam_status weld_cells(const double (*raw)[3], welder *w, pfam_diag *diag)
{
  const size_t np = w->np;
  cellpt *pt = malloc(np * sizeof *pt);
  double unit;
  size_t i, nc = 0;
  int e, j;
  (void)frexp(w->half, &e);         /* half = f 2^e, f in [0.5, 1), or 0 */
  unit = WELD * ldexp(w->half, -e); /* a cell's side on the scaled copy */
  w->cell = malloc(np * sizeof *w->cell);
  if (pt == NULL || w->cell == NULL) {
    free(pt);
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "STL: out of memory welding %zu vertices", np);
  }
  for (i = 0; i < np; ++i) {
    for (j = 0; j < 3; ++j) {
      const double u = ldexp(0.5 * raw[i][j] - 0.5 * w->lo[j], -e); /* in [0, 1) */
      pt[i].c[j] = unit > 0.0 ? (int32_t)floor(u / unit) : 0;       /* at most 1/WELD */
    }
    pt[i].i = (uint32_t)i;
  }
  qsort(pt, np, sizeof *pt, cellpt_cmp);
  for (i = 0; i < np; ++i)
    nc += i == 0 || key_cmp(pt[i].c, pt[i - 1].c) != 0;
  w->key = malloc(nc * sizeof *w->key);
  w->parent = malloc(nc * sizeof *w->parent);
  w->rep = malloc(nc * sizeof *w->rep);
  w->vid = malloc(nc * sizeof *w->vid);
  if (w->key == NULL || w->parent == NULL || w->rep == NULL || w->vid == NULL) {
    free(pt);
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "STL: out of memory welding %zu vertices", np);
  }
  for (i = 0; i < np; ++i) {
    if (i == 0 || key_cmp(pt[i].c, pt[i - 1].c) != 0) {
      memcpy(w->key[w->nc], pt[i].c, sizeof w->key[w->nc]);
      w->parent[w->nc] = w->nc;
      w->vid[w->nc] = -1;
      for (j = 0; j < 3; ++j)
        w->rep[w->nc][j] = HUGE_VAL;
      ++w->nc;
    }
    w->cell[pt[i].i] = w->nc - 1;
  }
  free(pt);
  /* each cell joined with the 13 of its 26 neighbours that come after it */
  for (i = 0; i < w->nc; ++i) {
    int d;
    for (d = 14; d < 27; ++d) {
      const int32_t k[3] = {w->key[i][0] + d / 9 - 1, w->key[i][1] + d / 3 % 3 - 1,
                            w->key[i][2] + d % 3 - 1};
      const size_t n = find_key((const int32_t(*)[3])w->key, w->nc, k);
      if (n < w->nc)
        pfami_unite(w->parent, i, n);
    }
  }
  for (i = 0; i < np; ++i) {
    double *r = w->rep[pfami_find(w->parent, w->cell[i])];
    if (lex_less(raw[i], r))
      memcpy(r, raw[i], sizeof raw[i]);
  }
  return PFAM_OK;
}

/* Triangle t's three sets; 0 when two of them are one (it is dropped). */
static int weld_corners(welder *w, size_t t, size_t r[3])
{
  int k;
  for (k = 0; k < 3; ++k)
    r[k] = pfami_find(w->parent, w->cell[3 * t + (size_t)k]);
  return !(r[0] == r[1] || r[1] == r[2] || r[2] == r[0]);
}

/* The triangles that stay, and their vertices numbered in order of use. */
static void weld_count(const double (*raw)[3], size_t nt, welder *w)
{
  size_t t;
  for (t = 0; t < nt; ++t) {
    size_t r[3];
    int k;
    if (!weld_corners(w, t, r)) {
      if (zero_area(raw + 3 * t))
        ++w->flat;
      else
        ++w->welded;
      continue;
    }
    ++w->kept;
    for (k = 0; k < 3; ++k)
      if (w->vid[r[k]] < 0)
        w->vid[r[k]] = w->nv++;
  }
}

/* The welded mesh: the sets' vertices and the triangles kept. */
static pfam_status weld_mesh(size_t nt, welder *w, pfam_mesh *m, pfam_diag *diag)
{
  size_t i, t, f = 0;
  int j;
  m->nv = (size_t)w->nv;
  m->nf = w->kept;
  /* zeroed: the analyzer cannot count that every face below is written */
  m->v = calloc(m->nv, sizeof *m->v);
  m->f = calloc(m->nf, sizeof *m->f);
  if (m->v == NULL ||
      m->f == NULL) { /* the status itself: the analyzer cannot see through the call */
    (void)pfam_diag_fail(diag, PFAM_ENOMEM, "", "STL: out of memory for a mesh of %zu faces",
                         w->kept);
    return PFAM_ENOMEM;
  }
  for (i = 0; i < w->nc; ++i)
    if (w->parent[i] == i && w->vid[i] >= 0)
      for (j = 0; j < 3; ++j)
        m->v[w->vid[i]][j] = w->rep[i][j] + 0.0; /* -0 as 0 */
  for (t = 0; t < nt; ++t) {
    size_t r[3];
    int k;
    if (!weld_corners(w, t, r))
      continue;
    for (k = 0; k < 3; ++k)
      m->f[f][k] = w->vid[r[k]];
    m->f[f++][3] = -1;
  }
  return PFAM_OK;
}

static pfam_status weld(const double (*raw)[3], size_t nt, int float32, pfami_parse *ps,
                        pfam_mesh *out, pfam_diag *diag)
{
  welder w;
  pfam_mesh m = {0, 0, NULL, NULL};
  pfam_status st;

  memset(&w, 0, sizeof w);
  w.np = 3 * nt;
  weld_box(raw, &w);
  if ((st = weld_cells(raw, &w, diag)) != PFAM_OK)
    goto out;
  weld_count(raw, nt, &w);
  if (float32 && w.half > 0.0 && float32_spacing(w.far) > COARSE * 2.0 * w.half) {
    const double sp = float32_spacing(w.far);
    char lost[64] = "";
    if (w.flat + w.welded > 0)
      (void)snprintf(lost, sizeof lost, " and collapsed %zu of its %zu triangles",
                     w.flat + w.welded, nt);
    st = pfam_diag_fail(diag, PFAM_EMESH, ps->field,
                        "binary STL: float32 holds coordinates as far out as %.3g only to %.2g, "
                        "%.2g of the body's size %.3g (more than 2^-14): rounding has moved its "
                        "vertices%s; move the body near the origin, or export ASCII",
                        w.far, sp, sp / (2.0 * w.half), 2.0 * w.half, lost);
    goto out;
  }
  if (w.kept == 0) {
    st = pfam_diag_fail(diag, PFAM_EMESH, ps->field,
                        "STL: all %zu triangles collapse when vertices within %.2g are welded "
                        "(each has two corners at one point): no face is left",
                        nt, w.tol);
    goto out;
  }
  if ((st = weld_mesh(nt, &w, &m, diag)) != PFAM_OK)
    goto out;
  st = watertight(&m, w.tol, ps, diag);
  if (st == PFAM_OK && w.flat + w.welded > 0) {
    pfam_diag nd; /* the note, its numbers with '.' as a diag's are */
    memset(&nd, 0, sizeof nd);
    (void)pfam_diag_fail(&nd, PFAM_OK, NULL,
                         "STL: %zu of its %zu triangles dropped, enclosing nothing: %zu of zero "
                         "area in the file, %zu collapsed by welding vertices within %.2g",
                         w.flat + w.welded, nt, w.flat, w.welded, w.tol);
    memcpy(ps->note, nd.message, sizeof ps->note);
    ps->dropped = w.flat + w.welded;
  }
out:
  welder_free(&w);
  if (st == PFAM_OK)
    *out = m;
  else
    pfam_mesh_free(&m);
  return st;
}

/* ---- binary ------------------------------------------------------------------- */

static pfam_status parse_binary(const unsigned char *d, size_t len, pfami_parse *ps, pfam_mesh *out,
                                pfam_diag *diag)
{
  uint32_t n;
  unsigned long long want;
  double(*v)[3];
  size_t t;
  pfam_status st;
  if (len < 84)
    return len == 0 ? pfam_diag_fail(diag, PFAM_EMESH, ps->field, "STL: the input is empty")
                    : pfam_diag_fail(diag, PFAM_EMESH, ps->field,
                                     "STL: %zu bytes, neither an ASCII STL (which begins with "
                                     "'solid') nor a binary one (84 bytes at least)",
                                     len);
  n = le32(d + 80);
  want = 84ULL + 50ULL * n;
  if (want != (unsigned long long)len)
    return pfam_diag_fail(diag, PFAM_EMESH, ps->field,
                          "binary STL: its header counts %lu triangles, which take 84 + 50 x %lu = "
                          "%.17g bytes, but it has %zu (%s, or not an STL file)",
                          (unsigned long)n, (unsigned long)n, (double)want, len,
                          want > (unsigned long long)len ? "truncated"
                                                         : "bytes after the last triangle");
  if (n == 0 || n > PFAMI_MAX_ITEMS)
    return pfam_diag_fail(diag, PFAM_EMESH, ps->field,
                          "binary STL: %lu triangles (at least 1, at most %zu)", (unsigned long)n,
                          PFAMI_MAX_ITEMS);
  v = malloc((size_t)n * 3 * sizeof *v);
  if (v == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "binary STL: out of memory for %lu triangles",
                          (unsigned long)n);
  for (t = 0; t < n; ++t) {
    const unsigned char *p = d + 84 + 50 * t + 12; /* past the normal */
    size_t k;
    for (k = 0; k < 9; ++k) {
      const uint32_t u = le32(p + 4 * k);
      float x;
      if ((u & 0x7F800000UL) == 0x7F800000UL) { /* exponent all ones: Inf or NaN */
        free(v);
        return pfam_diag_fail(
            diag, PFAM_ENONFINITE, ps->field,
            "binary STL, triangle %zu: vertex %zu has a NaN or infinite coordinate", t + 1,
            k / 3 + 1);
      }
      memcpy(&x, &u, sizeof x);
      v[3 * t + k / 3][k % 3] = (double)x;
    }
  }
  st = weld((const double(*)[3])v, n, 1, ps, out, diag);
  free(v);
  return st;
}

/* ---- ASCII -------------------------------------------------------------------- */

/* the text left, and the line it is at (lines end at LF, CR LF or CR) */
typedef struct scan {
  const char *p, *end;
  long line;
} scan;

static const char *word(scan *s, size_t *len)
{
  const char *t;
  while (s->p < s->end && space(*s->p)) {
    if (*s->p == '\n' || (*s->p == '\r' && (s->p + 1 == s->end || s->p[1] != '\n')))
      ++s->line;
    ++s->p;
  }
  t = s->p;
  while (s->p < s->end && !space(*s->p))
    ++s->p;
  *len = (size_t)(s->p - t);
  return t;
}

/* a name after "solid" or "endsolid" */
static void rest_of_line(scan *s)
{
  while (s->p < s->end && *s->p != '\n' && *s->p != '\r')
    ++s->p;
}

static pfam_status unexpected(const scan *s, const char *want, const char *t, size_t len,
                              const char *field, pfam_diag *diag)
{
  char q[PFAMI_QUOTED];
  if (len == 0)
    return pfam_diag_fail(diag, PFAM_EMESH, field,
                          "ASCII STL, line %ld: the text ends where %s should be (truncated?)",
                          s->line, want);
  return pfam_diag_fail(diag, PFAM_EMESH, field, "ASCII STL, line %ld: expected %s, got '%s'",
                        s->line, want, pfami_quoted(t, len, q));
}

static pfam_status expect(scan *s, const char *w, const char *want, const char *field,
                          pfam_diag *diag)
{
  size_t len;
  const char *t = word(s, &len);
  return pfami_same_word(t, len, w) ? PFAM_OK : unexpected(s, want, t, len, field, diag);
}

/* Three numbers; a vertex's must be finite (a normal's are not used). */
static pfam_status numbers(scan *s, int vertex, pfami_grow *scratch, double x[3], const char *field,
                           pfam_diag *diag)
{
  int k;
  for (k = 0; k < 3; ++k) {
    size_t len;
    const char *t = word(s, &len);
    const int r = pfami_number(t, len, scratch, &x[k]);
    if (r < 0)
      return pfam_diag_fail(diag, PFAM_ENOMEM, "", "ASCII STL, line %ld: out of memory", s->line);
    if (r == 0)
      return unexpected(s, "a number", t, len, field, diag);
    if (vertex && !isfinite(x[k])) {
      char q[PFAMI_QUOTED];
      return pfam_diag_fail(diag, PFAM_ENONFINITE, field,
                            "ASCII STL, line %ld: a vertex coordinate is NaN or infinite ('%s')",
                            s->line, pfami_quoted(t, len, q));
    }
  }
  return PFAM_OK;
}

/* The rest of a facet, after "facet", into T. */
static pfam_status facet(scan *s, pfami_grow *T, pfami_grow *scratch, const char *field,
                         pfam_diag *diag)
{
  double tri[9], normal[3];
  pfam_status st;
  size_t len, k;
  const char *t;
  if ((st = expect(s, "normal", "'normal'", field, diag)) != PFAM_OK ||
      (st = numbers(s, 0, scratch, normal, field, diag)) != PFAM_OK ||
      (st = expect(s, "outer", "'outer'", field, diag)) != PFAM_OK ||
      (st = expect(s, "loop", "'loop'", field, diag)) != PFAM_OK)
    return st;
  for (k = 0; k < 3; ++k)
    if ((st = expect(s, "vertex", "'vertex'", field, diag)) != PFAM_OK ||
        (st = numbers(s, 1, scratch, tri + 3 * k, field, diag)) != PFAM_OK)
      return st;
  t = word(s, &len);
  if (pfami_same_word(t, len, "vertex"))
    return pfam_diag_fail(
        diag, PFAM_EMESH, field,
        "ASCII STL, line %ld: a facet of more than three vertices (STL facets are "
        "triangles)",
        s->line);
  if (!pfami_same_word(t, len, "endloop"))
    return unexpected(s, "'endloop'", t, len, field, diag);
  if ((st = expect(s, "endfacet", "'endfacet'", field, diag)) != PFAM_OK)
    return st;
  if (!pfami_push(T, tri))
    return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                          "ASCII STL, line %ld: out of memory (or more than %zu triangles)",
                          s->line, PFAMI_MAX_ITEMS);
  return PFAM_OK;
}

static pfam_status parse_ascii(const char *data, size_t len, pfami_parse *ps, pfam_mesh *out,
                               pfam_diag *diag)
{
  scan s;
  pfami_grow T = {NULL, 0, 0, sizeof(double[9])}, scratch = {NULL, 0, 0, 1};
  pfami_c_locale loc;
  pfam_status st = PFAM_OK;
  size_t wl;
  s.p = data;
  s.end = data + len;
  s.line = 1;
  if (!pfami_c_locale_enter(&loc))
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "ASCII STL: out of memory for the C locale");
  if (len >= 3 && memcmp(s.p, "\xEF\xBB\xBF", 3) == 0)
    s.p += 3; /* a UTF-8 byte-order mark */
  while (st == PFAM_OK) {
    const char *t = word(&s, &wl);
    if (wl == 0)
      break; /* the end (a last "endsolid" may be missing) */
    if (pfami_same_word(t, wl, "facet"))
      st = facet(&s, &T, &scratch, ps->field, diag);
    else if (pfami_same_word(t, wl, "solid") || pfami_same_word(t, wl, "endsolid"))
      rest_of_line(&s); /* the solid's name, if any */
    else
      st = unexpected(&s, "'facet' or 'endsolid'", t, wl, ps->field, diag);
  }
  pfami_c_locale_leave(&loc);
  free(scratch.p);
  if (st == PFAM_OK && T.n == 0)
    st = pfam_diag_fail(diag, PFAM_EMESH, ps->field, "ASCII STL: no facets");
  if (st == PFAM_OK)
    st = weld((const double(*)[3])T.p, T.n, 0, ps, out, diag);
  free(T.p);
  return st;
}

/* ---- the parser --------------------------------------------------------------- */

pfam_status pfami_parse_stl(const char *data, size_t len, pfami_parse *ps, pfam_mesh *out,
                            pfam_diag *diag)
{
  if (pfami_stl_kind(data, len) == PFAMI_STL_ASCII)
    return parse_ascii(data, len, ps, out, diag);
  return parse_binary((const unsigned char *)data, len, ps, out, diag);
}

/* ---- writing (binary) ------------------------------------------------------------ */

static void put_le32(unsigned char *b, uint32_t u)
{
  b[0] = (unsigned char)(u & 0xFFU);
  b[1] = (unsigned char)(u >> 8 & 0xFFU);
  b[2] = (unsigned char)(u >> 16 & 0xFFU);
  b[3] = (unsigned char)(u >> 24 & 0xFFU);
}

static void put_float(unsigned char *b, double x)
{
  const float f = (float)x; /* rounded to nearest, as a CAD program's export */
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  put_le32(b, u);
}

/*
 * The binary format (the StereoLithography Interface Specification, 3D
 * Systems, 1989): an 80-byte header, the little-endian uint32 count, then
 * for each triangle its unit normal (from its float32 corners' cross
 * product, in double; zero for a triangle of no area there), its three
 * vertices, all float32, and a zero attribute. The header does not begin
 * with "solid", so that no reader takes the file for ASCII.
 */
pfam_status pfami_write_stl(const pfam_mesh *m, FILE *f, const char *field, const char *name,
                            pfam_diag *diag)
{
  unsigned char hdr[84], rec[50];
  size_t i, nt = 0;
  int ok;
  for (i = 0; i < m->nf; ++i)
    nt += pfami_face_size(m->f[i]) == 3 ? 1 : 2;
  if (nt > 0xFFFFFFFFUL)
    return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                          "%zu triangles do not fit a binary STL's count (at most 2^32 - 1)", nt);
  memset(hdr, 0, sizeof hdr);
  (void)snprintf((char *)hdr, 80, "parafoil_am %s binary STL, %zu triangles", pfam_version(), nt);
  put_le32(hdr + 80, (uint32_t)nt);
  errno = 0;
  ok = fwrite(hdr, 1, sizeof hdr, f) == sizeof hdr;
  for (i = 0; i < m->nf && ok; ++i) {
    int32_t tri[2][3];
    const int n = pfami_face_triangles(m, m->f[i], tri);
    int t;
    for (t = 0; t < n && ok; ++t) {
      double p[3][3], a[3], b[3], nn[3], len;
      int k, j;
      for (k = 0; k < 3; ++k)
        for (j = 0; j < 3; ++j)
          p[k][j] = (double)(float)m->v[tri[t][k]][j];
      for (j = 0; j < 3; ++j) {
        a[j] = p[1][j] - p[0][j];
        b[j] = p[2][j] - p[0][j];
      }
      pfami_cross(a, b, nn);
      len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      memset(rec, 0, sizeof rec);
      for (j = 0; j < 3; ++j)
        put_float(rec + (size_t)(4 * j), len > 0.0 && isfinite(len) ? nn[j] / len : 0.0);
      for (k = 0; k < 3; ++k)
        for (j = 0; j < 3; ++j)
          put_float(rec + (size_t)(12 + 12 * k + 4 * j), p[k][j]);
      ok = fwrite(rec, 1, sizeof rec, f) == sizeof rec;
    }
  }
  if (fflush(f) != 0 || ferror(f))
    ok = 0;
  if (!ok) {
    const int e = errno;
    return pfam_diag_fail(diag, PFAM_EIO, field, "cannot write %s: %s", name,
                          e != 0 ? strerror(e) : "write error");
  }
  return PFAM_OK;
}
