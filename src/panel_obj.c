/*
 * panel_obj.c: Wavefront OBJ meshes ("v" and "f" statements).
 *
 * Reference: the OBJ format as published with Wavefront's Advanced
 * Visualizer (Appendix B1, "Object Files"): "v x y z [w]" vertices,
 * "f v1[/vt1[/vn1]] ..." faces with 1-based (or negative, relative)
 * indices. Everything else is ignored here.
 */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdlib.h>

#include "panel_internal.h"

/* growable arrays */
typedef struct grow {
  void *p;
  size_t n, cap, size;
} grow;

static int push(grow *g, const void *item)
{
  if (g->n == g->cap) {
    const size_t cap = g->cap ? 2 * g->cap : 256;
    void *q;
    if (cap > ((size_t)1 << 28))
      return 0;
    q = realloc(g->p, cap * g->size);
    if (q == NULL)
      return 0;
    g->p = q;
    g->cap = cap;
  }
  memcpy((char *)g->p + g->n * g->size, item, g->size);
  ++g->n;
  return 1;
}

/* the next token of [p, end): skips blanks, stops at blanks or end */
static const char *token(const char **p, const char *end, size_t *len)
{
  const char *s = *p, *t;
  while (s < end && (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\f' || *s == '\v'))
    ++s;
  t = s;
  while (t < end && !(*t == ' ' || *t == '\t' || *t == '\r' || *t == '\f' || *t == '\v'))
    ++t;
  *p = t;
  *len = (size_t)(t - s);
  return s;
}

/* a number from a token (copied: the buffer need not be NUL-terminated) */
static int number(const char *s, size_t len, double *out)
{
  char buf[64], *e;
  if (len == 0 || len >= sizeof buf)
    return 0;
  memcpy(buf, s, len);
  buf[len] = '\0';
  errno = 0;
  *out = strtod(buf, &e);
  return *e == '\0';
}

/* the vertex index of a face entry "i", "i/t", "i//n", "i/t/n", 1-based or
 * negative (relative to the nv vertices read so far); 0-based result */
static int vindex(const char *s, size_t len, size_t nv, long *out)
{
  char buf[32], *e;
  long v;
  size_t k = 0;
  while (k < len && s[k] != '/')
    ++k;
  if (k == 0 || k >= sizeof buf)
    return 0;
  memcpy(buf, s, k);
  buf[k] = '\0';
  errno = 0;
  v = strtol(buf, &e, 10);
  if (*e != '\0' || errno == ERANGE || v == 0)
    return 0;
  if (v < 0) {
    if ((unsigned long)(-(v + 1)) >= nv)
      return 0;
    v = (long)nv + v;
  } else {
    if ((unsigned long)v > nv)
      return 0;
    v -= 1;
  }
  *out = v;
  return 1;
}

pfam_status pfam_mesh_parse_obj(const char *text, size_t len, pfam_mesh *out, char *why)
{
  grow V = {NULL, 0, 0, sizeof(double[3])}, F = {NULL, 0, 0, sizeof(long[4])};
  const char *p = text, *end = text + len;
  pfam_status st = PFAM_OK;
  long line = 0;
  pfam_mesh m;

  if ((text == NULL && len > 0) || out == NULL) {
    pfami_why(why, "no input");
    return PFAM_EINVAL;
  }
  while (p < end && st == PFAM_OK) {
    const char *eol = memchr(p, '\n', (size_t)(end - p)), *q = p, *kw;
    size_t kl;
    if (eol == NULL)
      eol = end;
    ++line;
    kw = token(&q, eol, &kl);
    if (kl == 1 && kw[0] == 'v') {
      double xyz[3];
      int k;
      for (k = 0; k < 3; ++k) {
        size_t tl;
        const char *t = token(&q, eol, &tl);
        if (!number(t, tl, &xyz[k])) {
          pfami_why(why, "line %ld: a vertex needs three numbers", line);
          st = PFAM_EMESH;
          break;
        }
        if (!isfinite(xyz[k])) {
          pfami_why(why, "line %ld: a vertex coordinate is NaN or infinite", line);
          st = PFAM_ENONFINITE;
          break;
        }
      }
      if (st == PFAM_OK && !push(&V, xyz)) {
        pfami_why(why, "line %ld: out of memory (or more than 2^28 vertices)", line);
        st = PFAM_ENOMEM;
      }
    } else if (kl == 1 && kw[0] == 'f') {
      long idx[64];
      int k = 0;
      for (;;) {
        size_t tl;
        const char *t = token(&q, eol, &tl);
        if (tl == 0)
          break;
        if (k == 64) {
          pfami_why(why, "line %ld: a face of more than 64 vertices", line);
          st = PFAM_EMESH;
          break;
        }
        if (!vindex(t, tl, V.n, &idx[k])) {
          pfami_why(why, "line %ld: face entry '%.*s' is not a vertex read so far (%zu)", line,
                    (int)(tl < 40 ? tl : 40), t, V.n);
          st = PFAM_EMESH;
          break;
        }
        ++k;
      }
      if (st != PFAM_OK)
        break;
      if (k < 3) {
        pfami_why(why, "line %ld: a face needs at least three vertices", line);
        st = PFAM_EMESH;
        break;
      }
      if (k <= 4) {
        long f[4] = {idx[0], idx[1], idx[2], k == 4 ? idx[3] : -1};
        if (!push(&F, f))
          st = PFAM_ENOMEM;
      } else { /* a fan of triangles */
        int a;
        for (a = 1; a + 1 < k && st == PFAM_OK; ++a) {
          long f[4] = {idx[0], idx[a], idx[a + 1], -1};
          if (!push(&F, f))
            st = PFAM_ENOMEM;
        }
      }
      if (st == PFAM_ENOMEM)
        pfami_why(why, "line %ld: out of memory (or more than 2^28 faces)", line);
    }
    /* anything else (comments, vn, vt, g, o, s, usemtl, mtllib, ...) is ignored */
    p = eol < end ? eol + 1 : end;
  }
  if (st == PFAM_OK && (V.n == 0 || F.n == 0)) {
    pfami_why(why, "no %s in the file", V.n == 0 ? "vertices" : "faces");
    st = PFAM_EMESH;
  }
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

pfam_status pfam_mesh_read_obj(const char *path, pfam_mesh *out, char *why)
{
  FILE *f;
  char *buf;
  long size;
  size_t got;
  pfam_status st;
  if (path == NULL || out == NULL) {
    pfami_why(why, "no file name");
    return PFAM_EINVAL;
  }
  f = fopen(path, "rb");
  if (f == NULL) {
    pfami_why(why, "cannot open %s", path);
    return PFAM_EIO;
  }
  if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
    fclose(f);
    pfami_why(why, "cannot read %s", path);
    return PFAM_EIO;
  }
  buf = malloc((size_t)size + 1);
  if (buf == NULL) {
    fclose(f);
    pfami_why(why, "out of memory for %s (%ld bytes)", path, size);
    return PFAM_ENOMEM;
  }
  got = fread(buf, 1, (size_t)size, f);
  fclose(f);
  if (got != (size_t)size) {
    free(buf);
    pfami_why(why, "cannot read %s", path);
    return PFAM_EIO;
  }
  st = pfam_mesh_parse_obj(buf, got, out, why);
  free(buf);
  return st;
}

pfam_status pfam_mesh_write_obj(const pfam_mesh *m, const char *path)
{
  FILE *f;
  size_t i;
  int ok;
  if (m == NULL || m->v == NULL || m->f == NULL || path == NULL)
    return PFAM_EINVAL;
  f = fopen(path, "w");
  if (f == NULL)
    return PFAM_EIO;
  ok = fprintf(f, "# parafoil_am %s: %zu vertices, %zu faces\n", pfam_version(), m->nv, m->nf) > 0;
  for (i = 0; i < m->nv && ok; ++i)
    ok = fprintf(f, "v %.17g %.17g %.17g\n", m->v[i][0], m->v[i][1], m->v[i][2]) > 0;
  for (i = 0; i < m->nf && ok; ++i) {
    const long *q = m->f[i];
    if (q[3] < 0)
      ok = fprintf(f, "f %ld %ld %ld\n", q[0] + 1, q[1] + 1, q[2] + 1) > 0;
    else
      ok = fprintf(f, "f %ld %ld %ld %ld\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1) > 0;
  }
  if (fclose(f) != 0)
    ok = 0;
  return ok ? PFAM_OK : PFAM_EIO;
}
