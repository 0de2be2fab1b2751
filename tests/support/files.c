/*
 * files.c: the tests' files and folders (files.h).
 */
#include "files.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "pfam_test.h"

void pfamt_write_file(const char *path, const void *data, size_t len)
{
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(data, 1, len, f), len);
  assert_int_equal(fclose(f), 0);
}

void pfamt_read_file(const char *path, char *buf, size_t n)
{
  FILE *f = fopen(path, "rb");
  size_t got = 0;
  if (f != NULL) {
    got = fread(buf, 1, n - 1, f);
    fclose(f);
  }
  buf[got] = '\0';
}

void pfamt_fresh_dir(const char *dir, const char *name, char *path, size_t n)
{
  DIR *d;
  struct dirent *e;
  snprintf(path, n, "%s/%s", dir, name);
  if (mkdir(path, 0777) != 0)
    assert_int_equal(errno, EEXIST);
  d = opendir(path);
  assert_non_null(d);
  while ((e = readdir(d)) != NULL) {
    char p[8192];
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
      continue;
    snprintf(p, sizeof p, "%s/%s", path, e->d_name);
    assert_int_equal(remove(p), 0);
  }
  closedir(d);
}

int pfamt_dir_entries(const char *folder, const char *part)
{
  DIR *d = opendir(folder);
  struct dirent *e;
  int n = 0;
  assert_non_null(d);
  while ((e = readdir(d)) != NULL)
    if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0 && strstr(e->d_name, part))
      ++n;
  closedir(d);
  return n;
}
