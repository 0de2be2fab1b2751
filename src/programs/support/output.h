/*
 * output.h: output the example programs never lose silently. Standard
 * output is checked before a successful exit; files are written to a
 * temporary beside the target and renamed into place, all of a set or none.
 * POSIX (open, rename, fsync): compile with _POSIX_C_SOURCE=200809L.
 */
#ifndef PFAMP_OUTPUT_H
#define PFAMP_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

/* Call first in main: a closed descriptor 0, 1 or 2 is opened read-only on
 * /dev/null, so that no file opened later takes its number (stdout's
 * buffer would land in it) and writes to a closed stdout fail visibly. */
void pfamp_output_init(void);

/* Flushes standard output and checks its error flag. Returns 0 if every
 * write reached it; otherwise prints "prog: error writing standard output"
 * with the reason to stderr and returns 1, the output-error exit status. */
int pfamp_output_stdout(const char *prog);

/* The exit status of a run that got to its end with status rc: rc, or 1
 * if rc is 0 and standard output failed. */
int pfamp_output_exit(const char *prog, int rc);

/* One output file: its path and the function that prints its content (the
 * stream's error flag is checked afterwards, so it need not check). */
typedef struct pfamp_output_file {
  const char *path;
  void (*write)(FILE *f, const void *ctx);
  const void *ctx;
} pfamp_output_file;

/*
 * Writes n files as a set: all of them or none. Each target that is a
 * regular file or does not exist gets a temporary "PATH.tmp-XXXXXX" beside
 * it (mode 0666 less the umask), written, flushed, synced and closed; only
 * when every file has been written are the temporaries renamed into place,
 * new targets first. Any failure before the renames leaves the targets as
 * they were and no temporary behind. A target that exists and is not a
 * regular file (a FIFO, a device, a symbolic link such as /dev/stdout) is
 * written directly, after the temporaries, and cannot be taken back; the
 * file standard output goes to is written through stdout itself; a
 * directory is an error. Two targets that are one file are an error
 * ("given twice", or "the same file as PATH" for two names of it): the
 * second would replace the first. Existing files are compared by device
 * and inode, new ones by where they would be created (the real path of
 * the folder, and the name; a dangling symbolic link followed), so "x"
 * and "./x" are one file before x exists as well as after.
 * The residual window: a rename that fails after an earlier one succeeded
 * (only a concurrent change to the folder makes a rename beside a written
 * temporary fail). A new target already placed is then removed again; an
 * existing one that was already replaced stays replaced, and the message
 * says so.
 * Returns 0, or 1 (the exit status) with "prog: cannot write PATH: reason"
 * on stderr.
 */
int pfamp_output_files(const char *prog, const pfamp_output_file *files, size_t n);

/* The checks of pfamp_output_files, before a long computation: the targets
 * (two names of one file, a directory, a folder that does not exist or
 * cannot be written, which a temporary created and removed at once
 * finds). Writes nothing else and opens no target; a FIFO or a device is
 * not checked. Returns 0, or 1 with pfamp_output_files's message. */
int pfamp_output_check(const char *prog, const pfamp_output_file *files, size_t n);

/* Prints lead and the paths to stdout ("a", "a and b", "a, b and c");
 * nothing at all when n is 0. */
void pfamp_output_print_names(const char *lead, const pfamp_output_file *files, size_t n);

#endif /* PFAMP_OUTPUT_H */
