/*
 * cli.c: command-line parsing shared by the example programs (cli.h).
 */
#include "cli.h"
#include "failure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char pfamp_cli_canopy_help[] =
    "  --span B            span b, tip caps included    [3]\n"
    "  --chord C           chord c                      [1]\n"
    "  --thickness T       section thickness t          [0.15]\n"
    "  --radius R          arc radius R                 [derived: 2.484]\n"
    "arch:\n"
    "  --half-angle RAD    arc half-angle Theta         [0.611]\n"
    "  --half-angle-deg D  the same in degrees\n"
    "  An arched wing spans its arc and tip caps, b = 2 R sin(Theta) + t: give\n"
    "  two of --span, --radius and --half-angle and the third is derived (all\n"
    "  three must agree to 5% of b); with fewer, the paper's span, then its\n"
    "  half-angle, fill in. A flat wing (--half-angle 0) keeps R [2.5], which\n"
    "  only places its centres.\n"
    "model options:\n"
    "  --kA K              3-D correction k_A           [0.85]\n"
    "  --kB K              3-D correction k_B           [1.0]\n"
    "  --hstar quarter-theta|arc   h* of Eq. 43         [quarter-theta]\n";

void pfamp_cli_init(pfamp_cli *it, int argc, char **argv)
{
  memset(it, 0, sizeof *it);
  it->argc = argc;
  it->argv = argv;
}

/* The length of the name of argument arg, "--flag" of "--flag=VALUE". */
static size_t name_length(const char *arg)
{
  const char *eq = strchr(arg, '=');
  return eq != NULL ? (size_t)(eq - arg) : strlen(arg);
}

/* The setting an option name stands for: the names that set the same
 * value as another map to it, so that giving both is refused as a
 * repeat. */
static const char *setting(const char *name, size_t n)
{
  static const char *const alias[][2] = {{"--half-angle-deg", "--half-angle"},
                                         {"--flat", "--model"}};
  size_t k;
  for (k = 0; k < sizeof alias / sizeof alias[0]; ++k)
    if (strlen(alias[k][0]) == n && strncmp(name, alias[k][0], n) == 0)
      return alias[k][1];
  return NULL;
}

/* 1 if the option names a (n bytes) and b (m bytes) set the same value */
static int same_setting(const char *a, size_t n, const char *b, size_t m)
{
  const char *sa = setting(a, n), *sb = setting(b, m);
  if (sa != NULL) {
    a = sa;
    n = strlen(sa);
  }
  if (sb != NULL) {
    b = sb;
    m = strlen(sb);
  }
  return n == m && strncmp(a, b, n) == 0;
}

int pfamp_cli_next(pfamp_cli *it)
{
  const char *arg, *eq;
  size_t n;
  int k;
  if (++it->i >= it->argc)
    return 0;
  arg = it->argv[it->i];
  if (strncmp(arg, "--", 2) != 0) {
    it->bad = PFAM_CLI_NOT_OPTION;
    return -1;
  }
  eq = strchr(arg, '=');
  n = name_length(arg);
  if (n >= sizeof it->name) {
    it->bad = PFAM_CLI_TOO_LONG;
    return -1;
  }
  memcpy(it->name, arg, n);
  it->name[n] = '\0';
  it->eq = eq != NULL ? eq + 1 : NULL;
  for (k = 0; k < it->nseen; ++k) {
    const char *b = it->argv[it->seen[k]];
    if (same_setting(arg, n, b, name_length(b))) {
      it->bad = PFAM_CLI_TWICE;
      it->first = it->seen[k];
      return -1;
    }
  }
  if (it->nseen == PFAM_CLI_MAX_SEEN) {
    it->bad = PFAM_CLI_TOO_MANY;
    return -1;
  }
  it->seen[it->nseen++] = it->i;
  return 1;
}

int pfamp_cli_bad_argument(const char *prog, const pfamp_cli *it)
{
  const char *arg = it->i < it->argc ? it->argv[it->i] : "";
  switch (it->bad) {
  case PFAM_CLI_TWICE: {
    const char *first = it->argv[it->first];
    const int n = (int)name_length(first);
    if ((size_t)n == strlen(it->name) && strncmp(first, it->name, (size_t)n) == 0)
      fprintf(stderr, "%s: %s given twice; see --help\n", prog, it->name);
    else
      fprintf(stderr, "%s: %s given twice (as %.*s before); see --help\n", prog, it->name, n,
              first);
    break;
  }
  case PFAM_CLI_TOO_LONG:
    fprintf(stderr, "%s: unknown option '%s'; see --help\n", prog, arg);
    break;
  case PFAM_CLI_TOO_MANY:
    fprintf(stderr, "%s: more than %d options; see --help\n", prog, PFAM_CLI_MAX_SEEN);
    break;
  default: fprintf(stderr, "%s: unexpected argument '%s'; see --help\n", prog, arg); break;
  }
  return 2;
}

const char *pfamp_cli_value(pfamp_cli *it)
{
  if (it->eq != NULL)
    return it->eq;
  if (it->i + 1 < it->argc)
    return it->argv[++it->i];
  return NULL;
}

int pfamp_cli_double(const char *s, double *out)
{
  char *end;
  double v;
  if (s == NULL || *s == '\0' || strpbrk(s, "xX") != NULL)
    return 0; /* decimal only: strtod would take 0x10 as 16 */
  v = strtod(s, &end);
  if (end == s || *end != '\0')
    return 0;
  *out = v;
  return 1;
}

int pfamp_cli_format_parse(const char *s, pfamp_cli_format *out)
{
  static const char *const names[4] = {"text", "json", "csv", "sdf"};
  int k;
  for (k = 0; k < 4; ++k)
    if (strcmp(s, names[k]) == 0) {
      *out = (pfamp_cli_format)k;
      return 1;
    }
  return 0;
}

int pfamp_cli_vec3(const char *s, double out[3])
{
  char buf[256], *p, *q;
  double v[3];
  size_t len;
  int i;
  if (s == NULL || (len = strlen(s)) >= sizeof buf)
    return 0;
  memcpy(buf, s, len + 1);
  p = buf;
  for (i = 0; i < 3; ++i) {
    q = strchr(p, ',');
    if ((i < 2) != (q != NULL))
      return 0;
    if (q != NULL)
      *q = '\0';
    if (!pfamp_cli_double(p, &v[i]))
      return 0;
    p = q != NULL ? q + 1 : p;
  }
  memcpy(out, v, sizeof v);
  return 1;
}

int pfamp_cli_usage_line(const char *prog, const char *fmt, const char *arg)
{
  fprintf(stderr, "%s: ", prog);
  fprintf(stderr, fmt, arg);
  fprintf(stderr, "; see --help\n");
  return 2;
}

int pfamp_cli_bad_value(const char *prog, const char *name, const char *val)
{
  fprintf(stderr, "%s: %s wants %s, got '%s'; see --help\n", prog, name,
          strcmp(name, "--hstar") == 0 ? "quarter-theta or arc" : "a number",
          val != NULL ? val : "");
  return 2;
}

void pfamp_cli_canopy_init(pfamp_cli_canopy *cc)
{
  /* the paper's wing (b, c, t, R, Theta) with its constants */
  const pfam_canopy paper = {3.0, 1.0, 0.15, 2.5, 0.611, 0.85, 1.0, PFAM_HSTAR_QUARTER_THETA};
  cc->c = paper;
  cc->span = cc->radius = cc->angle = cc->thickness = 0;
}

int pfamp_cli_canopy_flag(const char *name, const char *val, pfamp_cli_canopy *cc)
{
  pfam_canopy *c = &cc->c;
  double *target = NULL;
  if (strcmp(name, "--hstar") == 0) {
    if (val != NULL && strcmp(val, "quarter-theta") == 0)
      c->hstar = PFAM_HSTAR_QUARTER_THETA;
    else if (val != NULL && strcmp(val, "arc") == 0)
      c->hstar = PFAM_HSTAR_ARC;
    else
      return -1;
    return 1;
  }
  if (strcmp(name, "--span") == 0) {
    target = &c->span;
    cc->span = 1;
  } else if (strcmp(name, "--chord") == 0) {
    target = &c->chord;
  } else if (strcmp(name, "--thickness") == 0) {
    target = &c->thickness;
    cc->thickness = 1;
  } else if (strcmp(name, "--radius") == 0) {
    target = &c->arc_radius;
    cc->radius = 1;
  } else if (strcmp(name, "--half-angle") == 0 || strcmp(name, "--half-angle-deg") == 0) {
    target = &c->arc_half_angle;
    cc->angle = 1;
  } else if (strcmp(name, "--kA") == 0) {
    target = &c->k_A;
  } else if (strcmp(name, "--kB") == 0) {
    target = &c->k_B;
  } else {
    return 0;
  }
  if (!pfamp_cli_double(val, target))
    return -1;
  if (strcmp(name, "--half-angle-deg") == 0)
    *target *= 3.14159265358979323846 / 180.0;
  return 1;
}

int pfamp_cli_canopy_finish(const char *prog, pfamp_cli_canopy *cc)
{
  pfam_canopy *c = &cc->c, made;
  pfam_diag d = {0};
  if (cc->angle && c->arc_half_angle == 0.0)
    return 0; /* a flat wing: no arc to fit */
  if (cc->span && cc->radius && cc->angle) {
    /* the span rule, b = 2 R sin(Theta) + t, in the library's words; any
     * other fault is for the model's own call to name */
    if (pfam_canopy_check(c, &d) == PFAM_EDOM && strcmp(d.field, "span") == 0 &&
        strstr(d.message, "does not fit") != NULL)
      return pfamp_fail(prog, &d,
                        "give two of --span, --radius and --half-angle and the third is derived");
    return 0;
  }
  if (!cc->span && !(cc->radius && cc->angle))
    cc->span = 1; /* the paper's span, 3, as initialised */
  if (cc->span + cc->radius + cc->angle < 2)
    cc->angle = 1; /* and its half-angle, 0.611 */
  if (!cc->radius) {
    if (pfam_canopy_from_span_angle(c->span, c->chord, c->thickness, c->arc_half_angle, &made,
                                    &d) != PFAM_OK)
      return pfamp_fail(prog, &d, NULL);
    c->arc_radius = made.arc_radius;
  } else if (!cc->angle) {
    if (pfam_canopy_from_span_radius(c->span, c->chord, c->thickness, c->arc_radius, &made, &d) !=
        PFAM_OK)
      return pfamp_fail(prog, &d, NULL);
    c->arc_half_angle = made.arc_half_angle;
  } else {
    c->span = 2.0 * c->arc_radius * sin(c->arc_half_angle) + c->thickness;
  }
  return 0;
}
