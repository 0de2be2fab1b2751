/*
 * obj.c: Wavefront OBJ meshes ("v" and "f" statements).
 *
 * Reference: the OBJ format as published with Wavefront's Advanced
 * Visualizer (Appendix B1, "Object Files"): "v x y z [w]" vertices,
 * "f v1[/vt1[/vn1]] ..." faces with 1-based (or negative, relative)
 * indices. Everything else is ignored here.
 *
 * Numbers are read and written in the C locale (input.c). Written numbers
 * have 17 significant digits, which round-trip exactly through a correctly
 * rounded strtod.
 */
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io_internal.h"

/* ---- reading ---------------------------------------------------------------- */

static int blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* the next token of [p, end): skips blanks, stops at blanks or end */
static const char *token(const char **p, const char *end, size_t *len)
{
  const char *s = *p, *t;
  while (s < end && blank(*s))
    ++s;
  t = s;
  while (t < end && !blank(*t))
    ++t;
  *p = t;
  *len = (size_t)(t - s);
  return s;
}

static int digit(char c)
{
  return c >= '0' && c <= '9';
}

/* An index at s[*i]: an optional sign and at least one digit. */
static int index_digits(const char *s, size_t len, size_t *i)
{
  size_t d = 0;
  if (*i < len && (s[*i] == '+' || s[*i] == '-'))
    ++*i;
  while (*i < len && digit(s[*i]))
    ++*i, ++d;
  return d > 0;
}

/* The vertex index of a face entry "v", "v/t", "v/t/n" or "v//n", 1-based
 * or negative (relative to the nv vertices read so far): 1 with the
 * 0-based index, 0 for a malformed entry, -1 for one out of range. */
static int vindex(const char *s, size_t len, size_t nv, int32_t *out)
{
  size_t i = 0;
  unsigned long v = 0;
  int big = 0;
  const int neg = len > 0 && s[0] == '-';
  if (!index_digits(s, len, &i))
    return 0;
  if (i < len) { /* the texture and normal indices: checked, not used */
    if (s[i++] != '/')
      return 0;
    if (i < len && s[i] == '/')
      ++i; /* "v//n" */
    else if (!index_digits(s, len, &i) || (i < len && s[i++] != '/'))
      return 0;
    if (i < len || s[len - 1] == '/') {
      if (!index_digits(s, len, &i) || i != len)
        return 0;
    }
  }
  for (i = neg || s[0] == '+' ? 1 : 0; i < len && digit(s[i]); ++i) {
    if (v > PFAMI_MAX_ITEMS)
      big = 1;
    else
      v = 10 * v + (unsigned long)(s[i] - '0');
  }
  if (!big && v == 0)
    return 0;
  if (big || v > nv)
    return -1;
  *out = neg ? (int32_t)(nv - v) : (int32_t)v - 1;
  return 1;
}

/* The statements of one line: a vertex into V, a face (or its fan of
 * triangles) into F; idx and scratch are working space. */
static pfam_status parse_line(const char *p, const char *eol, long line, pfami_grow *V,
                              pfami_grow *F, pfami_grow *idx, pfami_grow *scratch,
                              const char *field, pfam_diag *diag)
{
  size_t kl;
  char q[PFAMI_QUOTED];
  const char *kw, *hash = memchr(p, '#', (size_t)(eol - p));
  if (hash != NULL)
    eol = hash; /* a comment to the end of the line */
  kw = token(&p, eol, &kl);
  if (kl == 1 && kw[0] == 'v') {
    double xyz[3];
    int k;
    for (k = 0; k < 3; ++k) {
      size_t tl;
      const char *t = token(&p, eol, &tl);
      const int r = pfami_number(t, tl, scratch, &xyz[k]);
      if (r < 0)
        return pfam_diag_fail(diag, PFAM_ENOMEM, "", "line %ld: out of memory", line);
      if (r == 0)
        return pfam_diag_fail(diag, PFAM_EMESH, field,
                              "line %ld: a vertex needs three numbers, got '%s'", line,
                              pfami_quoted(t, tl, q));
      if (!isfinite(xyz[k]))
        return pfam_diag_fail(diag, PFAM_ENONFINITE, field,
                              "line %ld: a vertex coordinate is NaN or infinite ('%s')", line,
                              pfami_quoted(t, tl, q));
    }
    for (;;) { /* a w, or a colour: numbers too, and ignored */
      size_t tl;
      const char *t = token(&p, eol, &tl);
      if (tl == 0)
        break;
      if (!pfami_number_syntax(t, tl))
        return pfam_diag_fail(diag, PFAM_EMESH, field,
                              "line %ld: a vertex line holds '%s', not a number", line,
                              pfami_quoted(t, tl, q));
    }
    if (!pfami_push(V, xyz))
      return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                            "line %ld: out of memory (or more than %zu vertices)", line,
                            PFAMI_MAX_ITEMS);
  } else if (kl == 1 && kw[0] == 'f') {
    const int32_t *ix;
    size_t k;
    idx->n = 0;
    for (;;) {
      size_t tl;
      const char *t = token(&p, eol, &tl);
      int32_t v = 0;
      int r;
      if (tl == 0)
        break;
      r = vindex(t, tl, V->n, &v);
      if (r <= 0)
        return pfam_diag_fail(diag, PFAM_EMESH, field,
                              r < 0 ? "line %ld: face entry '%s' is not a vertex read so far (%zu)"
                                    : "line %ld: face entry '%s' is not a vertex index (%zu read)",
                              line, pfami_quoted(t, tl, q), V->n);
      if (!pfami_push(idx, &v))
        return pfam_diag_fail(diag, PFAM_ENOMEM, "", "line %ld: out of memory", line);
    }
    k = idx->n;
    ix = idx->p;
    if (k < 3)
      return pfam_diag_fail(diag, PFAM_EMESH, field,
                            "line %ld: a face needs at least three vertices", line);
    if (k == 3) {
      const int32_t f[4] = {ix[0], ix[1], ix[2], -1};
      if (!pfami_push(F, f))
        return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                              "line %ld: out of memory (or more than %zu faces)", line,
                              PFAMI_MAX_ITEMS);
    } else {
      const char *reason = "";
      size_t made = 0;
      pfam_status st;
      if (!pfami_reserve(F, F->n + k - 2))
        return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                              "line %ld: out of memory (or more than %zu faces)", line,
                              PFAMI_MAX_ITEMS);
      st = pfami_polygon_split((const double(*)[3])V->p, ix, k, (int32_t(*)[4])F->p + F->n, &made,
                               &reason);
      if (st == PFAM_ENOMEM)
        return pfam_diag_fail(diag, st, "", "line %ld: out of memory", line);
      if (st != PFAM_OK && k == 4) {
        /* a quadrilateral that cannot be split stays as written, for the
         * mesh check to name what is wrong with it */
        memcpy((int32_t(*)[4])F->p + F->n, ix, 4 * sizeof *ix);
        made = 1;
      } else if (st != PFAM_OK) {
        return pfam_diag_fail(diag, st, field,
                              "line %ld: a face of %zu vertices cannot be made into panels: %s",
                              line, k, reason);
      }
      F->n += made;
    }
  }
  /* anything else (comments, vn, vt, g, o, s, l, usemtl, mtllib, ...) is ignored */
  return PFAM_OK;
}

/* Lines end at LF, CR LF or a lone CR. */
static const char *line_end(const char *p, const char *end)
{
  while (p < end && *p != '\n' && *p != '\r')
    ++p;
  return p;
}

static const char *next_line(const char *eol, const char *end)
{
  if (eol < end && *eol == '\r')
    ++eol;
  if (eol < end && *eol == '\n')
    ++eol;
  return eol;
}

/* A line whose last character other than a blank is a backslash goes on
 * in the next one. */
static int continued(const char *p, const char *eol)
{
  while (eol > p && blank(eol[-1]))
    --eol;
  return eol > p && eol[-1] == '\\';
}

static int append(pfami_grow *g, const void *s, size_t n)
{
  if (!pfami_reserve(g, g->n + n + 1))
    return 0;
  memcpy((char *)g->p + g->n, s, n);
  g->n += n;
  return 1;
}

pfam_status pfami_parse_obj(const char *text, size_t len, pfami_parse *ps, pfam_mesh *out,
                            pfam_diag *diag)
{
  pfami_grow V = {NULL, 0, 0, sizeof(double[3])}, F = {NULL, 0, 0, sizeof(int32_t[4])};
  pfami_grow idx = {NULL, 0, 0, sizeof(int32_t)}, scratch = {NULL, 0, 0, 1};
  pfami_grow joined = {NULL, 0, 0, 1};
  const char *p, *end;
  pfam_status st = PFAM_OK;
  long line = 0;
  pfami_c_locale loc;
  pfam_mesh m;
  const char *field = ps->field;

  if (!pfami_c_locale_enter(&loc))
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for the C locale");
  p = text;
  end = text + len;
  if (len >= 3 && memcmp(p, "\xEF\xBB\xBF", 3) == 0)
    p += 3; /* a UTF-8 byte-order mark */
  while (p < end && st == PFAM_OK) {
    const char *eol = line_end(p, end);
    const long first = ++line;
    if (!continued(p, eol)) {
      st = parse_line(p, eol, first, &V, &F, &idx, &scratch, field, diag);
    } else { /* lines ending in a backslash, joined */
      joined.n = 0;
      while (st == PFAM_OK && continued(p, eol)) {
        const char *bs = eol;
        while (bs[-1] != '\\')
          --bs;
        if (!append(&joined, p, (size_t)(bs - 1 - p)) || !append(&joined, " ", 1))
          st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "line %ld: out of memory", line);
        p = next_line(eol, end);
        eol = line_end(p, end);
        ++line;
      }
      if (st == PFAM_OK && !append(&joined, p, (size_t)(eol - p)))
        st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "line %ld: out of memory", line);
      if (st == PFAM_OK)
        st = parse_line(joined.p, (const char *)joined.p + joined.n, first, &V, &F, &idx, &scratch,
                        field, diag);
    }
    p = next_line(eol, end);
  }
  pfami_c_locale_leave(&loc);
  free(idx.p);
  free(scratch.p);
  free(joined.p);
  if (st == PFAM_OK && (V.n == 0 || F.n == 0))
    st = pfam_diag_fail(diag, PFAM_EMESH, field, "no %s in the input",
                        V.n == 0 ? "vertices" : "faces");
  if (st != PFAM_OK) {
    free(V.p);
    free(F.p);
    return st;
  }
  m.nv = V.n;
  m.nf = F.n;
  m.v = V.p;
  m.f = F.p;
  *out = m;
  return PFAM_OK;
}

/* ---- writing ---------------------------------------------------------------- */

pfam_status pfami_write_obj(const pfam_mesh *m, FILE *f, const char *field, const char *name,
                            pfam_diag *diag)
{
  pfami_c_locale loc;
  size_t i;
  int ok;
  if (!pfami_c_locale_enter(&loc))
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for the C locale");
  errno = 0;
  ok = fprintf(f, "# parafoil_am %s: %zu vertices, %zu faces\n", pfam_version(), m->nv, m->nf) > 0;
  for (i = 0; i < m->nv && ok; ++i)
    ok = fprintf(f, "v %.17g %.17g %.17g\n", m->v[i][0], m->v[i][1], m->v[i][2]) > 0;
  for (i = 0; i < m->nf && ok; ++i) {
    const int32_t *q = m->f[i];
    if (q[3] < 0)
      ok = fprintf(f, "f %ld %ld %ld\n", (long)q[0] + 1, (long)q[1] + 1, (long)q[2] + 1) > 0;
    else
      ok = fprintf(f, "f %ld %ld %ld %ld\n", (long)q[0] + 1, (long)q[1] + 1, (long)q[2] + 1,
                   (long)q[3] + 1) > 0;
  }
  pfami_c_locale_leave(&loc);
  if (fflush(f) != 0 || ferror(f))
    ok = 0;
  if (!ok) {
    const int e = errno;
    return pfam_diag_fail(diag, PFAM_EIO, field, "cannot write %s: %s", name,
                          e != 0 ? strerror(e) : "write error");
  }
  return PFAM_OK;
}
