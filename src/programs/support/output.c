/*
 * output.c: standard output checked, files written all or none (output.h).
 */
#include "output.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

void pfamp_output_init(void)
{
  /* room for a whole report or usage text, so that a failing write is
   * the final fflush, whose errno pfamp_output_stdout can still tell */
  static char buf[1 << 16];
  int fd;
  /* in order, so that open() returns the lowest free number: fd itself */
  for (fd = 0; fd <= 2; ++fd)
    if (fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
      const int got = open("/dev/null", O_RDONLY);
      if (got >= 0 && got != fd)
        close(got);
    }
  (void)setvbuf(stdout, buf, _IOFBF, sizeof buf);
}

int pfamp_output_stdout(const char *prog)
{
  int e = 0;
  if (fflush(stdout) != 0)
    e = errno;
  if (e == 0 && !ferror(stdout))
    return 0;
  /* an earlier write's errno may be long gone; only fflush's is reliable */
  if (e != 0)
    fprintf(stderr, "%s: error writing standard output: %s\n", prog, strerror(e));
  else
    fprintf(stderr, "%s: error writing standard output\n", prog);
  return 1;
}

int pfamp_output_exit(const char *prog, int rc)
{
  const int bad = pfamp_output_stdout(prog);
  return rc == 0 ? bad : rc;
}

/* the state of one file of the set */
typedef struct slot {
  char *tmp;   /* the temporary; NULL once renamed, or for a direct target */
  int direct;  /* exists and is not a regular file: written in place */
  int out;     /* the file standard output goes to: written through stdout */
  int existed; /* a regular file was there: a rename replaces it */
  int placed;  /* renamed into place */
  int done;    /* written for good: in place, or an older file replaced */
  int known;   /* it exists: dev and ino say which file it is */
  dev_t dev;
  ino_t ino;
  char *where; /* it does not exist: the real path it would be created at */
} slot;

/* A new file "path.tmp-XXXXXX", created exclusively with the mode fopen()
 * would give (0666 less the umask). Returns the stream, or NULL with *err. */
static FILE *temp_beside(const char *path, char **name, int *err)
{
  static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  static unsigned counter;
  const size_t len = strlen(path), cap = len + sizeof ".tmp-XXXXXX";
  char *s = malloc(cap);
  struct timespec ts = {0, 0};
  uint64_t x;
  int tries;
  if (s == NULL) {
    *err = ENOMEM;
    return NULL;
  }
  clock_gettime(CLOCK_REALTIME, &ts);
  x = ((uint64_t)getpid() << 32) ^ (uint64_t)ts.tv_sec ^ ((uint64_t)ts.tv_nsec << 20) ^
      (uint64_t)(uintptr_t)s ^ ++counter;
  memcpy(s, path, len);
  memcpy(s + len, ".tmp-", 5);
  for (tries = 0; tries < 100; ++tries) {
    FILE *f;
    int fd, k;
    x = x * 6364136223846793005U + 1442695040888963407U; /* Knuth's MMIX LCG */
    for (k = 0; k < 6; ++k)
      s[len + 5 + (size_t)k] = digits[(x >> (16 + 7 * k)) % 62U];
    s[cap - 1] = '\0';
    fd = open(s, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
      if (errno == EEXIST)
        continue;
      break;
    }
    f = fdopen(fd, "w");
    if (f == NULL) {
      *err = errno;
      close(fd);
      remove(s);
      free(s);
      return NULL;
    }
    *name = s;
    return f;
  }
  *err = errno;
  free(s);
  return NULL;
}

/* Prints the content, then flushes, syncs (a temporary) and closes.
 * Returns 0 or the errno of the first failure. */
static int fill(FILE *f, const pfamp_output_file *file, int sync)
{
  int e = 0;
  errno = 0;
  file->write(f, file->ctx);
  if (ferror(f))
    e = errno != 0 ? errno : EIO;
  if (fflush(f) != 0 && e == 0)
    e = errno;
  if (sync && e == 0 && fsync(fileno(f)) != 0)
    e = errno;
  if (fclose(f) != 0 && e == 0)
    e = errno;
  return e;
}

/* The first n bytes of a, then b, in a new string; NULL without memory. */
static char *concat(const char *a, size_t n, const char *b)
{
  const size_t nb = strlen(b);
  char *r = malloc(n + nb + 1);
  if (r != NULL) {
    memcpy(r, a, n);
    memcpy(r + n, b, nb + 1);
  }
  return r;
}

/* The file a path that does not exist would create, as the real path of
 * its folder and its name, so that "x", "./x" and "sub/../x" compare
 * equal; a dangling symbolic link is followed to the file its target
 * names. NULL when that cannot be told (a folder that does not exist, a
 * name that ends in '/', a loop of links): writing it then fails on its
 * own. */
static char *where_new(const char *path)
{
  char *p = concat(path, strlen(path), ""), *dir = NULL, *real = NULL, *r = NULL;
  const char *slash, *name;
  int hops;
  for (hops = 0; p != NULL; ++hops) {
    struct stat sb;
    char target[4096], *q;
    ssize_t k;
    if (lstat(p, &sb) != 0 || !S_ISLNK(sb.st_mode))
      break;
    k = hops < 40 ? readlink(p, target, sizeof target - 1) : -1;
    if (k < 0 || (size_t)k >= sizeof target - 1)
      goto out;
    target[k] = '\0';
    slash = strrchr(p, '/');
    /* a relative target is relative to the link's folder */
    q = target[0] == '/' || slash == NULL ? concat(target, strlen(target), "")
                                          : concat(p, (size_t)(slash - p) + 1, target);
    free(p);
    p = q;
  }
  if (p == NULL)
    goto out;
  slash = strrchr(p, '/');
  name = slash != NULL ? slash + 1 : p;
  if (*name == '\0' || strcmp(name, ".") == 0 || strcmp(name, "..") == 0)
    goto out;
  dir = slash == NULL ? concat(".", 1, "") : concat(p, slash == p ? 1 : (size_t)(slash - p), "");
  if (dir == NULL || (real = realpath(dir, NULL)) == NULL)
    goto out;
  r = concat(real, strlen(real), strcmp(real, "/") == 0 ? "" : "/");
  if (r != NULL) {
    char *t = concat(r, strlen(r), name);
    free(r);
    r = t;
  }
out:
  free(p);
  free(dir);
  free(real);
  return r;
}

/* Checks the targets before anything is written. Returns 0, or the errno
 * (EEXIST: the same file twice) with *bad the index of the file at fault
 * and *first that of the file it repeats. */
static int classify(const pfamp_output_file *files, size_t n, slot *s, size_t *bad, size_t *first)
{
  struct stat so;
  const int have_out = fstat(STDOUT_FILENO, &so) == 0;
  size_t i, j;
  for (i = 0; i < n; ++i) {
    const char *p = files[i].path;
    struct stat sb;
    int link;
    *bad = i;
    if (p == NULL || p[0] == '\0')
      return ENOENT;
    for (j = 0; j < i; ++j)
      if (strcmp(files[j].path, p) == 0) {
        *first = j;
        return EEXIST;
      }
    if (stat(p, &sb) != 0 && errno == ENOENT) {
      /* new (or a dangling link): the same file as another new target if
       * it would be created at the same real path */
      s[i].where = where_new(p);
      for (j = 0; j < i && s[i].where != NULL; ++j)
        if (s[j].where != NULL && strcmp(s[j].where, s[i].where) == 0) {
          *first = j;
          return EEXIST;
        }
    }
    if (lstat(p, &sb) != 0) {
      if (errno != ENOENT)
        return errno;
      continue; /* new: a temporary, renamed to p */
    }
    /* a link is written through, never replaced by the rename (think of
     * /dev/stdout); a dangling one has its target created by fopen() */
    link = S_ISLNK(sb.st_mode);
    s[i].direct = 1;
    if (link && stat(p, &sb) != 0)
      continue;
    if (S_ISDIR(sb.st_mode))
      return EISDIR;
    s[i].direct = link || !S_ISREG(sb.st_mode);
    s[i].existed = !s[i].direct;
    s[i].known = 1;
    s[i].dev = sb.st_dev;
    s[i].ino = sb.st_ino;
    /* /dev/stdout, or `--csv x > x`: a second stream on it would write over
     * the first, and a rename would cut it off from stdout */
    if (have_out && so.st_dev == sb.st_dev && so.st_ino == sb.st_ino) {
      s[i].direct = 1;
      s[i].existed = 0;
      s[i].out = 1;
    }
    /* the same file under two names: the second would replace the first */
    for (j = 0; j < i; ++j)
      if (s[j].known && s[j].dev == sb.st_dev && s[j].ino == sb.st_ino) {
        *first = j;
        return EEXIST;
      }
  }
  return 0;
}

/* The message for a failure at file i, then the files of the set written
 * all the same: in place, or replaced before a later rename failed. */
static void report(const char *prog, const pfamp_output_file *files, const slot *s, size_t n,
                   size_t i, const char *why)
{
  size_t j, kept = 0;
  for (j = 0; j < n; ++j)
    kept += s[j].done != 0;
  fprintf(stderr, "%s: cannot write %s: %s%s\n", prog, files[i].path, why,
          n > 1 && kept == 0 ? " (no file written)" : "");
  for (j = 0; j < n; ++j)
    if (s[j].done)
      fprintf(stderr, "%s: %s was written: the set is incomplete\n", prog, files[j].path);
}

/* Writes the set, or with check_only only checks it (pfamp_output_check). */
static int output_files(const char *prog, const pfamp_output_file *files, size_t n, int check_only)
{
  slot *s;
  size_t i, j, bad = 0, first = 0;
  int e, pass, rc = 1;
  if (n == 0)
    return 0;
  s = calloc(n, sizeof *s);
  if (s == NULL) {
    fprintf(stderr, "%s: out of memory\n", prog);
    return 1;
  }
  if ((e = classify(files, n, s, &bad, &first)) != 0) {
    if (e == EEXIST && strcmp(files[first].path, files[bad].path) != 0) {
      /* two names for one file: the second would replace the first */
      const char *lead = "the same file as ";
      const size_t len = strlen(lead) + strlen(files[first].path) + 1;
      char *why = malloc(len);
      if (why != NULL)
        (void)snprintf(why, len, "%s%s", lead, files[first].path);
      report(prog, files, s, n, bad, why != NULL ? why : "the same file as another");
      free(why);
    } else {
      report(prog, files, s, n, bad, e == EEXIST ? "given twice" : strerror(e));
    }
    goto out;
  }
  if (check_only) { /* a temporary beside each target that will have one */
    for (i = 0; i < n; ++i) {
      FILE *f;
      if (s[i].direct)
        continue;
      e = 0;
      f = temp_beside(files[i].path, &s[i].tmp, &e);
      if (f == NULL) {
        report(prog, files, s, n, i, strerror(e != 0 ? e : EIO));
        goto out;
      }
      fclose(f); /* removed below */
    }
    rc = 0;
    goto out;
  }
  /* the temporaries first, then the targets written in place: a failure
   * among the temporaries leaves every target as it was */
  for (pass = 0; pass < 2; ++pass)
    for (i = 0; i < n; ++i) {
      FILE *f;
      if (s[i].direct != pass)
        continue;
      e = 0;
      if (s[i].out) {
        errno = 0;
        files[i].write(stdout, files[i].ctx);
        if (fflush(stdout) != 0 || ferror(stdout))
          e = errno != 0 ? errno : EIO;
      } else {
        f = pass == 0 ? temp_beside(files[i].path, &s[i].tmp, &e) : fopen(files[i].path, "w");
        if (f == NULL && e == 0)
          e = errno;
        if (f != NULL)
          e = fill(f, &files[i], pass == 0);
      }
      if (e != 0) {
        report(prog, files, s, n, i, strerror(e));
        goto out;
      }
      s[i].done = pass == 1;
    }
  /* new targets first: if a later rename fails they can be removed again */
  for (pass = 0; pass < 2; ++pass)
    for (i = 0; i < n; ++i) {
      if (s[i].direct || s[i].existed != pass)
        continue;
      if (rename(s[i].tmp, files[i].path) == 0) {
        free(s[i].tmp);
        s[i].tmp = NULL;
        s[i].placed = 1;
        s[i].done = s[i].existed; /* an older file is gone for good */
        continue;
      }
      e = errno;
      for (j = 0; j < n; ++j)
        if (s[j].placed && !s[j].existed && remove(files[j].path) != 0)
          s[j].done = 1;
      report(prog, files, s, n, i, strerror(e));
      goto out;
    }
  rc = 0;
out:
  for (i = 0; i < n; ++i) {
    if (s[i].tmp != NULL) {
      remove(s[i].tmp);
      free(s[i].tmp);
    }
    free(s[i].where);
  }
  free(s);
  return rc;
}

int pfamp_output_files(const char *prog, const pfamp_output_file *files, size_t n)
{
  return output_files(prog, files, n, 0);
}

int pfamp_output_check(const char *prog, const pfamp_output_file *files, size_t n)
{
  return output_files(prog, files, n, 1);
}

void pfamp_output_print_names(const char *lead, const pfamp_output_file *files, size_t n)
{
  size_t i;
  for (i = 0; i < n; ++i)
    printf("%s%s", i == 0 ? lead : i + 1 == n ? " and " : ", ", files[i].path);
}
