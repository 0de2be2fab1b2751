/*
 * output.c: pfam_mesh_write_file and pfam_mesh_write_stream, in either
 * format (obj.c, stl.c write the bytes): the arguments checked before a
 * byte is written, and files replaced whole.
 */
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io_internal.h"

/* The mesh can be written: arrays present, every face's indices in range,
 * and for STL every coordinate within float32's range. */
static pfam_status check_writable(const pfam_mesh *m, pfam_mesh_format format, pfam_diag *diag)
{
  const long base = pfami_base(diag);
  size_t i;
  if (m->v == NULL || m->f == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "mesh", "the mesh has no %s array",
                          m->v == NULL ? "vertex" : "face");
  if (format != PFAM_MESH_AUTO && format != PFAM_MESH_OBJ && format != PFAM_MESH_STL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "format",
                          "%d is not PFAM_MESH_AUTO, PFAM_MESH_OBJ or PFAM_MESH_STL", (int)format);
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    const int k = pfami_face_size(f);
    int a;
    for (a = 0; a < k; ++a)
      if (f[a] < 0 || (size_t)f[a] >= m->nv)
        return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                              "face %zu refers to vertex %ld, but there are %zu", i + (size_t)base,
                              f[a] + base, m->nv);
  }
  if (format == PFAM_MESH_STL)
    for (i = 0; i < m->nv; ++i) {
      int j;
      for (j = 0; j < 3; ++j) {
        const double x = m->v[i][j];
        if (!isfinite(x))
          return pfam_diag_fail(diag, PFAM_ENONFINITE, "mesh",
                                "vertex %zu has a NaN or infinite coordinate", i + (size_t)base);
        if (fabs(x) > (double)FLT_MAX)
          return pfam_diag_fail(diag, PFAM_EDOM, "mesh",
                                "vertex %zu's coordinate %g is beyond float32's range (STL)",
                                i + (size_t)base, x);
      }
    }
  return PFAM_OK;
}

/* The bytes of m in the format (AUTO: OBJ) to f. */
static pfam_status write_to(const pfam_mesh *m, FILE *f, const char *field, const char *name,
                            pfam_mesh_format format, pfam_diag *diag)
{
  return format == PFAM_MESH_STL ? pfami_write_stl(m, f, field, name, diag)
                                 : pfami_write_obj(m, f, field, name, diag);
}

pfam_status pfam_mesh_write_stream(const pfam_mesh *m, FILE *stream, pfam_mesh_format format,
                                   pfam_diag *diag)
{
  const int saved = errno; /* status.h: errno is left as it was */
  pfam_status st;
  if (m == NULL)
    return pfami_fail_null(diag, "m");
  if (stream == NULL)
    return pfami_fail_null(diag, "stream");
  if ((st = check_writable(m, format, diag)) != PFAM_OK)
    return st;
  st = write_to(m, stream, "stream", "the stream", format, diag);
  errno = saved;
  return st;
}

/* path ends in ".stl", in any case */
static int stl_name(const char *path)
{
  const size_t n = strlen(path);
  return n >= 4 && path[n - 4] == '.' && (path[n - 3] | 0x20) == 's' &&
         (path[n - 2] | 0x20) == 't' && (path[n - 1] | 0x20) == 'l';
}

/* A new file beside path, "path.tmp-PID-K" for the first K free, created
 * exclusively ("wx": a file left by another writer is never reused) with
 * the mode a plain fopen() gives (0666 less the umask). NULL when no such
 * file can be made (a missing folder, say), errno set. */
static FILE *temp_beside(const char *path, char *name, size_t cap)
{
  unsigned k;
  for (k = 0;; ++k) {
    FILE *f;
    (void)snprintf(name, cap, "%s.tmp-%ld-%u", path, (long)getpid(), k);
    errno = 0;
    f = fopen(name, "wx");
    if (f != NULL || errno != EEXIST || k == 999)
      return f;
  }
}

/*
 * To a temporary file beside path, then renamed over it, so that a failure
 * (a full disk, say) leaves no partial file and an older file at path
 * intact. A path that exists and is not a regular file (a FIFO, a device,
 * a symbolic link such as /dev/stdout) is written directly, so that it
 * stays what it is.
 */
static pfam_status write_file(const pfam_mesh *m, const char *path, pfam_mesh_format format,
                              pfam_diag *diag)
{
  struct stat sb;
  char *tmp = NULL;
  int direct;
  FILE *f;
  pfam_status st;
  if (m == NULL)
    return pfami_fail_null(diag, "m");
  if (path == NULL)
    return pfami_fail_null(diag, "path");
  if ((st = check_writable(m, format, diag)) != PFAM_OK)
    return st;
  if (format == PFAM_MESH_AUTO)
    format = stl_name(path) ? PFAM_MESH_STL : PFAM_MESH_OBJ;
  if (format == PFAM_MESH_STL && (st = check_writable(m, format, diag)) != PFAM_OK)
    return st;
  if (path[0] == '\0') /* no file: its temporary would go to the working folder */
    return pfam_diag_fail(diag, PFAM_EIO, "path", "cannot write to an empty path");
  direct = lstat(path, &sb) == 0 && !S_ISREG(sb.st_mode);
  if (!direct) {
    const size_t cap = strlen(path) + 48;
    tmp = malloc(cap);
    if (tmp == NULL)
      return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                            "out of memory for the name of %s's temporary file", path);
    f = temp_beside(path, tmp, cap);
  } else {
    errno = 0;
    f = fopen(path, format == PFAM_MESH_STL ? "wb" : "w");
  }
  if (f == NULL) {
    const int e = errno;
    free(tmp);
    return pfam_diag_fail(diag, PFAM_EIO, "path", "cannot write %s: %s", path,
                          e != 0 ? strerror(e) : "cannot open it");
  }
  st = write_to(m, f, "path", path, format, diag);
  errno = 0;
  if (fclose(f) != 0 && st == PFAM_OK) {
    const int e = errno;
    st = pfam_diag_fail(diag, PFAM_EIO, "path", "cannot write %s: %s", path,
                        e != 0 ? strerror(e) : "close failed");
  }
  if (tmp != NULL) {
    errno = 0;
    if (st == PFAM_OK && rename(tmp, path) != 0) {
      const int e = errno;
      st = pfam_diag_fail(diag, PFAM_EIO, "path", "cannot write %s: renaming %s over it: %s", path,
                          tmp, e != 0 ? strerror(e) : "rename failed");
    }
    if (st != PFAM_OK)
      (void)remove(tmp);
    free(tmp);
  }
  return st;
}

pfam_status pfam_mesh_write_file(const pfam_mesh *m, const char *path, pfam_mesh_format format,
                                 pfam_diag *diag)
{
  const int saved = errno; /* status.h: errno is left as it was; the system's words are in diag */
  const pfam_status st = write_file(m, path, format, diag);
  errno = saved;
  return st;
}
