/*
 * input.c: what the mesh readers share (whole streams and files into
 * memory, growable arrays, decimal numbers in the C locale, bytes quoted
 * for a message), and pfam_mesh_read, which tells the formats apart by
 * their content.
 *
 * Numbers are read and written in the C locale whatever the caller's
 * locale is (a host program may have set one with a decimal comma): on
 * POSIX through a thread-local uselocale(), which leaves other threads
 * alone.
 */
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "../panel_internal.h"

/* ---- the C locale for the calling thread ---------------------------------- */

int pfami_c_locale_enter(pfami_c_locale *l)
{
#if PFAMI_HAVE_USELOCALE
  l->c = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
  if (l->c == (locale_t)0)
    return 0;
  l->old = uselocale(l->c);
#else
  l->unused = 0;
#endif
  return 1;
}

void pfami_c_locale_leave(pfami_c_locale *l)
{
#if PFAMI_HAVE_USELOCALE
  uselocale(l->old);
  freelocale(l->c);
#else
  (void)l;
#endif
}

/* ---- growable arrays ------------------------------------------------------ */

int pfami_reserve(pfami_grow *g, size_t n)
{
  if (n > g->cap) {
    size_t cap = g->cap ? g->cap : 64;
    void *q;
    while (cap < n)
      cap *= 2;
    q = cap <= PFAMI_MAX_ITEMS ? realloc(g->p, cap * g->size) : NULL;
    if (q == NULL)
      return 0;
    g->p = q;
    g->cap = cap;
  }
  return 1;
}

int pfami_push(pfami_grow *g, const void *item)
{
  if (!pfami_reserve(g, g->n + 1))
    return 0;
  memcpy((char *)g->p + g->n * g->size, item, g->size);
  ++g->n;
  return 1;
}

/* ---- numbers and tokens --------------------------------------------------- */

static int digit(char c)
{
  return c >= '0' && c <= '9';
}

int pfami_same_word(const char *s, size_t len, const char *w)
{
  size_t i;
  for (i = 0; i < len; ++i)
    if (w[i] == '\0' || (s[i] | 0x20) != w[i])
      return 0;
  return w[len] == '\0';
}

int pfami_number_syntax(const char *s, size_t len)
{
  size_t i = 0, d = 0;
  if (i < len && (s[i] == '+' || s[i] == '-'))
    ++i;
  if (pfami_same_word(s + i, len - i, "inf") || pfami_same_word(s + i, len - i, "infinity") ||
      pfami_same_word(s + i, len - i, "nan"))
    return 1;
  while (i < len && digit(s[i]))
    ++i, ++d;
  if (i < len && s[i] == '.') {
    ++i;
    while (i < len && digit(s[i]))
      ++i, ++d;
  }
  if (d == 0)
    return 0;
  if (i < len && (s[i] == 'e' || s[i] == 'E')) {
    size_t e = 0;
    ++i;
    if (i < len && (s[i] == '+' || s[i] == '-'))
      ++i;
    while (i < len && digit(s[i]))
      ++i, ++e;
    if (e == 0)
      return 0;
  }
  return i == len;
}

int pfami_number(const char *s, size_t len, pfami_grow *scratch, double *out)
{
  char *buf, *e;
  if (len == 0 || !pfami_number_syntax(s, len))
    return 0;
  if (!pfami_reserve(scratch, len + 1))
    return -1;
  buf = scratch->p;
  memcpy(buf, s, len);
  buf[len] = '\0';
  *out = strtod(buf, &e); /* overflow gives +-HUGE_VAL, reported as not finite */
  return e == buf + len;
}

const char *pfami_quoted(const char *t, size_t tl, char out[PFAMI_QUOTED])
{
  size_t i, o = 0;
  for (i = 0; i < tl && i < 24; ++i) {
    const unsigned char ch = (unsigned char)t[i];
    if (ch >= 0x20 && ch < 0x7f)
      out[o++] = (char)ch;
    else
      o += (size_t)sprintf(out + o, "\\x%02x", ch);
  }
  if (tl > 24)
    o += (size_t)sprintf(out + o, "...");
  out[o] = '\0';
  return out;
}

/* ---- whole streams and files ---------------------------------------------- */

/* The whole of a stream, whatever it is (a file, a pipe, a FIFO, a
 * terminal), into a buffer of *len bytes. */
static pfam_status slurp(FILE *f, const char *name, char **buf, size_t *len, char *why)
{
  pfami_grow b = {NULL, 0, 0, 1};
  for (;;) {
    size_t got;
    if (!pfami_reserve(&b, b.n + 65536)) {
      free(b.p);
      return pfami_fail(why, PFAM_ENOMEM, "out of memory reading %s (%zu bytes so far)", name,
                        b.n);
    }
    got = fread((char *)b.p + b.n, 1, b.cap - b.n, f);
    b.n += got;
    if (got == 0)
      break;
  }
  if (ferror(f)) {
    const int e = errno;
    free(b.p);
    return pfami_fail(why, PFAM_EIO, "cannot read %s: %s", name,
                      e == EISDIR ? "it is a directory" : e != 0 ? strerror(e) : "read error");
  }
  *buf = b.p;
  *len = b.n;
  return PFAM_OK;
}

pfam_status pfami_read_stream(FILE *f, const char *name, pfami_parser parse, pfam_mesh *out,
                              char *why)
{
  char *buf = NULL;
  size_t len = 0;
  pfam_status st;
  if (f == NULL || out == NULL)
    return pfami_fail(why, PFAM_EINVAL, "no %s", f == NULL ? "stream" : "mesh to read into");
  if (name == NULL)
    name = "the input";
  errno = 0;
  if ((st = slurp(f, name, &buf, &len, why)) != PFAM_OK)
    return st;
  st = parse(buf, len, out, why);
  free(buf);
  return st;
}

pfam_status pfami_read_path(const char *path, pfami_parser parse, pfam_mesh *out, char *why)
{
  struct stat sb;
  FILE *f;
  pfam_status st;
  if (path == NULL || out == NULL)
    return pfami_fail(why, PFAM_EINVAL, "no %s", path == NULL ? "file name" : "mesh to read into");
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
    return pfami_fail(why, PFAM_EIO, "cannot read %s: it is a directory", path);
  errno = 0;
  f = fopen(path, "rb");
  if (f == NULL)
    return pfami_fail(why, PFAM_EIO, "cannot open %s: %s", path,
                      errno != 0 ? strerror(errno) : "unknown error");
  st = pfami_read_stream(f, path, parse, out, why);
  fclose(f);
  return st;
}

/* ---- any format ----------------------------------------------------------- */

pfam_status pfam_mesh_parse(const char *data, size_t len, pfam_mesh *out, char *why)
{
  if (out == NULL)
    return pfami_fail(why, PFAM_EINVAL, "no mesh to read into");
  if (data == NULL)
    return pfami_fail(why, PFAM_EINVAL, "no input");
  if (pfami_stl_kind(data, len) != PFAMI_NOT_STL)
    return pfam_mesh_parse_stl(data, len, out, why);
  return pfam_mesh_parse_obj(data, len, out, why);
}

pfam_status pfam_mesh_read_stream(FILE *f, const char *name, pfam_mesh *out, char *why)
{
  return pfami_read_stream(f, name, pfam_mesh_parse, out, why);
}

pfam_status pfam_mesh_read(const char *path, pfam_mesh *out, char *why)
{
  return pfami_read_path(path, pfam_mesh_parse, out, why);
}
