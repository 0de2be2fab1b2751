/*
 * cli.h: command-line parsing shared by the example programs: the
 * "--flag VALUE" / "--flag=VALUE" iterator, strict number parsing, and the
 * canopy geometry flags common to pfam-print and pfam-sim.
 */
#ifndef PFAMP_CLI_H
#define PFAMP_CLI_H

#include <stdio.h>

#include <parafoil_am/parafoil_am.h>

/* The options an iteration remembers, to refuse one given twice: more
 * than any program has (an unknown option ends the parse at once). */
#define PFAM_CLI_MAX_SEEN 64

/* Why pfamp_cli_next returned -1. */
typedef enum pfamp_cli_bad {
  PFAM_CLI_NOT_OPTION, /* an argument that does not start with "--" */
  PFAM_CLI_TOO_LONG,   /* a name longer than pfamp_cli.name holds */
  PFAM_CLI_TWICE,      /* an option given before (it->name), under this name or another */
  PFAM_CLI_TOO_MANY    /* more than PFAM_CLI_MAX_SEEN different options */
} pfamp_cli_bad;

typedef struct pfamp_cli {
  int argc;
  char **argv;
  int i;                       /* index of the current argument */
  char name[64];               /* "--flag" */
  const char *eq;              /* value after '=', or NULL */
  pfamp_cli_bad bad;           /* after a -1 from pfamp_cli_next */
  int first;                   /* for PFAM_CLI_TWICE: the index of the earlier one */
  int seen[PFAM_CLI_MAX_SEEN]; /* the indices of the options so far */
  int nseen;
} pfamp_cli;

/* Starts an iteration over argv[1..argc-1]. */
void pfamp_cli_init(pfamp_cli *it, int argc, char **argv);
/* Advances to the next option. Returns 1 with it->name set, 0 at the end,
 * -1 (it->bad says why) for an argument that is not an option, a name too
 * long, or an option given twice: a second value would silently replace
 * the first. Two names for one setting count as the same option
 * (--half-angle and --half-angle-deg; --flat and --model). */
int pfamp_cli_next(pfamp_cli *it);
/* The usage error for pfamp_cli_next's -1: "prog: --span given twice; see
 * --help" (or "unexpected argument 'x'", "unknown option '...'") on
 * stderr. Returns 2. */
int pfamp_cli_bad_argument(const char *prog, const pfamp_cli *it);
/* The value of the current option (after '=' or the next argument), or
 * NULL if there is none. */
const char *pfamp_cli_value(pfamp_cli *it);

/* A whole string as one double ("nan" and "inf" parse: the library rejects
 * them with its own status). Returns 1 on success. */
int pfamp_cli_double(const char *s, double *out);
/* "X,Y,Z" as three doubles. Returns 1 on success. */
int pfamp_cli_vec3(const char *s, double out[3]);

/* The output formats of pfam-print and pfam-panel. */
typedef enum pfamp_cli_format {
  PFAMP_FORMAT_TEXT,
  PFAMP_FORMAT_JSON,
  PFAMP_FORMAT_CSV,
  PFAMP_FORMAT_SDF
} pfamp_cli_format;
/* --format's value: text, json, csv or sdf. Returns 1 on success. */
int pfamp_cli_format_parse(const char *s, pfamp_cli_format *out);

/* A canopy from the command line: the flags given, and which of the three
 * quantities that are tied together (b = 2 R sin(Theta) + t) were given;
 * also whether the thickness was (pfam-panel's sections may set it). */
typedef struct pfamp_cli_canopy {
  pfam_canopy c;
  int span, radius, angle; /* given on the command line */
  int thickness;           /* --thickness given */
} pfamp_cli_canopy;

/* The paper's wing, nothing given yet. */
void pfamp_cli_canopy_init(pfamp_cli_canopy *cc);

/* If name is a canopy flag (--span --chord --thickness --radius
 * --half-angle --half-angle-deg --kA --kB --hstar), parses val into cc and
 * returns 1, or -1 if val is malformed; returns 0 for any other name. */
int pfamp_cli_canopy_flag(const char *name, const char *val, pfamp_cli_canopy *cc);

/* The rule for span, radius and half-angle, once every flag is parsed:
 * - a flat wing (half-angle 0) takes the span and radius as they are;
 * - two given: the third is derived from b = 2 R sin(Theta) + t;
 * - all three given: they must agree to PFAM_SPAN_RTOL of b;
 * - fewer than two: the paper's span (3), then its half-angle (0.611),
 *   fill in, and the third is derived.
 * Returns 0, or 1 (the exit status) after the library's refusal of the
 * derivation or of the span rule on stderr (pfamp_fail); the canopy's
 * other faults are for the model's own call to name. */
int pfamp_cli_canopy_finish(const char *prog, pfamp_cli_canopy *cc);

/* A usage error, in one line on stderr: "prog: " and the formatted message
 * (one %s for arg), then "; see --help" (the help is not repeated: the
 * line that says what is wrong would scroll away). The message names the
 * option. Returns 2, the usage exit status. */
int pfamp_cli_usage_line(const char *prog, const char *fmt, const char *arg);
/* The usage error for a malformed value of option name: "prog: NAME wants
 * a number, got 'VAL'; see --help" (for --hstar: quarter-theta or arc).
 * Returns 2. */
int pfamp_cli_bad_value(const char *prog, const char *name, const char *val);

/* Help text for the canopy flags, after a heading line of the program's
 * own that says their unit ("geometry (any consistent length unit):"). */
extern const char pfamp_cli_canopy_help[];

#endif /* PFAMP_CLI_H */
