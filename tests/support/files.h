/*
 * files.h: the files and folders the tests make (POSIX: compile with
 * _POSIX_C_SOURCE=200809L).
 */
#ifndef PFAMT_FILES_H
#define PFAMT_FILES_H

#include <stddef.h>

/* path's whole content written, asserting that every byte went */
void pfamt_write_file(const char *path, const void *data, size_t len);
/* path read back, NUL-terminated, into buf (n bytes); a missing file reads
 * as empty */
void pfamt_read_file(const char *path, char *buf, size_t n);
/* An empty folder dir/name (emptied if it is there: the folders the tests
 * make hold files only), its path in path (n bytes). */
void pfamt_fresh_dir(const char *dir, const char *name, char *path, size_t n);
/* The entries of folder whose name contains part ("" for all). */
int pfamt_dir_entries(const char *folder, const char *part);

#endif /* PFAMT_FILES_H */
