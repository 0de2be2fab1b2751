/*
 * input.c: what the mesh readers share (whole streams and files into
 * memory, growable arrays, decimal numbers in the C locale, bytes quoted
 * for a message), and the readers of each source (pfam_mesh_read_file,
 * _stream, _memory), which tell the formats apart by their content.
 *
 * Numbers are read and written in the C locale whatever the caller's
 * locale is (a host program may have set one with a decimal comma): on
 * POSIX through a thread-local uselocale(), which leaves other threads
 * alone.
 */
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "io_internal.h"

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
 * terminal), into a buffer of *len bytes; field and name for messages. */
static pfam_status slurp(FILE *f, const char *field, const char *name, char **buf, size_t *len,
                         pfam_diag *diag)
{
  pfami_grow b = {NULL, 0, 0, 1};
  errno = 0;
  for (;;) {
    size_t got;
    if (!pfami_reserve(&b, b.n + 65536)) {
      free(b.p);
      return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory reading %s (%zu bytes so far)",
                            name, b.n);
    }
    got = fread((char *)b.p + b.n, 1, b.cap - b.n, f);
    b.n += got;
    if (got == 0)
      break;
  }
  if (ferror(f)) {
    const int e = errno;
    free(b.p);
    return pfam_diag_fail(diag, PFAM_EIO, field, "cannot read %s: %s", name,
                          e == EISDIR ? "it is a directory"
                          : e != 0    ? strerror(e)
                                      : "read error");
  }
  *buf = b.p;
  *len = b.n;
  return PFAM_OK;
}

/* ---- options -------------------------------------------------------------- */

pfam_status pfam_mesh_read_options_init(pfam_mesh_read_options *o, size_t size, pfam_diag *diag)
{
  const pfam_status s = pfami_versioned_init(o, size, sizeof *o, "o", diag);
  if (s != PFAM_OK)
    return s;
  o->format = PFAM_MESH_AUTO;
  o->scale = 1.0;
  return PFAM_OK;
}

pfam_status pfam_length_unit(const char *name, double *metres, pfam_diag *diag)
{
  static const struct {
    const char *name;
    double metres;
  } units[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048}};
  size_t i;
  if (name == NULL)
    return pfami_fail_null(diag, "name");
  if (metres == NULL)
    return pfami_fail_null(diag, "metres");
  for (i = 0; i < sizeof units / sizeof units[0]; ++i)
    if (strcmp(name, units[i].name) == 0) {
      *metres = units[i].metres;
      return PFAM_OK;
    }
  {
    char q[PFAMI_QUOTED];
    return pfam_diag_fail(diag, PFAM_EINVAL, "name", "%s is not m, cm, mm, in or ft",
                          pfami_quoted(name, strlen(name), q));
  }
}

/* The options (NULL: the defaults) and the info's size, checked; *format
 * and *scale set. */
static pfam_status read_args(const pfam_mesh_read_options *opt, const pfam_mesh_read_info *info,
                             pfam_mesh_format *format, double *scale, pfam_diag *diag)
{
  pfam_status st;
  *format = PFAM_MESH_AUTO;
  *scale = 1.0;
  if (info != NULL && info->size < sizeof *info)
    return pfam_diag_fail(diag, PFAM_EINVAL, "info.size",
                          "%zu bytes is smaller than this version's struct (%zu): set it to "
                          "sizeof the struct",
                          info->size, sizeof *info);
  if (opt == NULL)
    return PFAM_OK;
  if ((st = pfami_check_size(opt, opt->size, sizeof *opt, "options.size", diag)) != PFAM_OK)
    return st;
  if (opt->format != PFAM_MESH_AUTO && opt->format != PFAM_MESH_OBJ && opt->format != PFAM_MESH_STL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "options.format",
                          "%d is not PFAM_MESH_AUTO, PFAM_MESH_OBJ or PFAM_MESH_STL",
                          (int)opt->format);
  if (!isfinite(opt->scale))
    return pfam_diag_fail(diag, PFAM_ENONFINITE, "options.scale", "scale = %g", opt->scale);
  if (!(opt->scale > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "options.scale", "scale = %g is not positive",
                          opt->scale);
  *format = opt->format;
  *scale = opt->scale;
  return PFAM_OK;
}

/* data[0, len) in the format asked for (AUTO: by content), scaled. */
static pfam_status parse_any(const char *data, size_t len, const char *field,
                             pfam_mesh_format format, double scale, pfam_mesh *out,
                             pfam_mesh_read_info *info, pfam_diag *diag)
{
  pfami_parse ps;
  pfam_mesh m;
  pfam_status st;
  ps.field = field;
  ps.dropped = 0;
  ps.note[0] = '\0';
  if (format == PFAM_MESH_AUTO)
    format = pfami_stl_kind(data, len) != PFAMI_NOT_STL ? PFAM_MESH_STL : PFAM_MESH_OBJ;
  st = format == PFAM_MESH_STL ? pfami_parse_stl(data, len, &ps, &m, diag)
                               : pfami_parse_obj(data, len, &ps, &m, diag);
  if (st != PFAM_OK)
    return st;
  if (scale != 1.0) {
    size_t i;
    int j;
    for (i = 0; i < m.nv; ++i)
      for (j = 0; j < 3; ++j) {
        const double x = m.v[i][j];
        m.v[i][j] *= scale;
        if (!isfinite(m.v[i][j])) {
          st = pfam_diag_fail(diag, PFAM_EDOM, "options.scale",
                              "vertex %zu's coordinate %g times the scale %g overflows",
                              i + (size_t)pfami_base(diag), x, scale);
          pfam_mesh_free(&m);
          return st;
        }
      }
  }
  if (info != NULL) { /* the 1.0 members; a later version's are not ours */
    info->format = format;
    info->dropped = ps.dropped;
    memcpy(info->note, ps.note, sizeof info->note);
  }
  *out = m;
  return PFAM_OK;
}

/* ---- the readers ------------------------------------------------------------ */

static pfam_status read_stream(FILE *f, const char *field, const char *name,
                               const pfam_mesh_read_options *opt, pfam_mesh *out,
                               pfam_mesh_read_info *info, pfam_diag *diag)
{
  pfam_mesh_format format;
  double scale;
  char *buf = NULL;
  size_t len = 0;
  pfam_status st;
  if ((st = read_args(opt, info, &format, &scale, diag)) != PFAM_OK)
    return st;
  if ((st = slurp(f, field, name, &buf, &len, diag)) != PFAM_OK)
    return st;
  st = parse_any(buf, len, field, format, scale, out, info, diag);
  free(buf);
  return st;
}

pfam_status pfam_mesh_read_stream(FILE *stream, const char *name, const pfam_mesh_read_options *opt,
                                  pfam_mesh *out, pfam_mesh_read_info *info, pfam_diag *diag)
{
  const int saved = errno; /* status.h: errno is left as it was */
  pfam_status st;
  if (stream == NULL)
    return pfami_fail_null(diag, "stream");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  st = read_stream(stream, "stream", name != NULL ? name : "the input", opt, out, info, diag);
  errno = saved;
  return st;
}

static pfam_status read_file(const char *path, const pfam_mesh_read_options *opt, pfam_mesh *out,
                             pfam_mesh_read_info *info, pfam_diag *diag)
{
  struct stat sb;
  pfam_mesh_format format;
  double scale;
  FILE *f;
  pfam_status st;
  if (path == NULL)
    return pfami_fail_null(diag, "path");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  if ((st = read_args(opt, info, &format, &scale, diag)) != PFAM_OK)
    return st;
  if (path[0] == '\0')
    return pfam_diag_fail(diag, PFAM_EIO, "path", "cannot read an empty path");
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
    return pfam_diag_fail(diag, PFAM_EIO, "path", "cannot read %s: it is a directory", path);
  errno = 0;
  f = fopen(path, "rb");
  if (f == NULL)
    return pfam_diag_fail(diag, PFAM_EIO, "path", "cannot open %s: %s", path,
                          errno != 0 ? strerror(errno) : "unknown error");
  st = read_stream(f, "path", path, opt, out, info, diag);
  fclose(f);
  return st;
}

pfam_status pfam_mesh_read_file(const char *path, const pfam_mesh_read_options *opt, pfam_mesh *out,
                                pfam_mesh_read_info *info, pfam_diag *diag)
{
  const int saved = errno; /* status.h: errno is left as it was; the system's words are in diag */
  const pfam_status st = read_file(path, opt, out, info, diag);
  errno = saved;
  return st;
}

pfam_status pfam_mesh_read_memory(const void *data, size_t len, const char *name,
                                  const pfam_mesh_read_options *opt, pfam_mesh *out,
                                  pfam_mesh_read_info *info, pfam_diag *diag)
{
  pfam_mesh_format format;
  double scale;
  pfam_status st;
  (void)name; /* the bytes' own messages name lines and triangles */
  if (data == NULL)
    return pfami_fail_null(diag, "data");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  if ((st = read_args(opt, info, &format, &scale, diag)) != PFAM_OK)
    return st;
  return parse_any((const char *)data, len, "data", format, scale, out, info, diag);
}
