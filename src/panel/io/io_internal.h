/*
 * io/io_internal.h: the mesh files' internal functions (what the readers
 * share, the formats' parsers and writers). Not installed.
 */
#ifndef PFAM_PANEL_IO_INTERNAL_H
#define PFAM_PANEL_IO_INTERNAL_H

#include <unistd.h> /* _POSIX_VERSION */

#if defined(_POSIX_VERSION) && _POSIX_VERSION >= 200809L
#  include <locale.h>
#  define PFAMI_HAVE_USELOCALE 1
#else
#  define PFAMI_HAVE_USELOCALE 0
#endif

#include "../panel_internal.h"
#include "../mesh/mesh_internal.h" /* polygons (OBJ), the quadrilaterals' split (STL) */

/* ---- input.c -------------------------------------------------------------- */

/* The C locale for numbers, for the calling thread only: enter() returns 0
 * when it cannot be had (out of memory); leave() restores the thread's own. */
typedef struct pfami_c_locale {
#if PFAMI_HAVE_USELOCALE
  locale_t c, old;
#else
  int unused;
#endif
} pfami_c_locale;

PFAMI_HIDDEN int pfami_c_locale_enter(pfami_c_locale *l);
PFAMI_HIDDEN void pfami_c_locale_leave(pfami_c_locale *l);

/* A growable array of n items of `size` bytes (room for cap), at most
 * PFAMI_MAX_ITEMS; reserve() and push() return 0 when memory runs out, the
 * array as it was. */
typedef struct pfami_grow {
  void *p;
  size_t n, cap, size;
} pfami_grow;

PFAMI_HIDDEN int pfami_reserve(pfami_grow *g, size_t n);
PFAMI_HIDDEN int pfami_push(pfami_grow *g, const void *item);

/* s[0, len) is the word w (lower case) in any case. */
PFAMI_HIDDEN int pfami_same_word(const char *s, size_t len, const char *w);

/* A decimal number, [+-](d+[.d*]|.d+)([eE][+-]d+), or inf, infinity or nan
 * in any case; every byte of the token is checked (a NUL is not a number). */
PFAMI_HIDDEN int pfami_number_syntax(const char *s, size_t len);

/* The number of a token, read in the current locale (enter the C locale
 * first); scratch holds its NUL-terminated copy (the buffer need not be
 * terminated, and a token has no length limit). Returns 1 on success, 0 for
 * a token that is not a number, -1 out of memory. */
PFAMI_HIDDEN int pfami_number(const char *s, size_t len, pfami_grow *scratch, double *out);

/* Up to 24 bytes of a token for a message, with anything unprintable (a
 * NUL, say) shown as \xNN. */
#define PFAMI_QUOTED 100
PFAMI_HIDDEN const char *pfami_quoted(const char *t, size_t tl, char out[PFAMI_QUOTED]);

/* What a parser is told and tells beside the mesh: the argument its bytes
 * came through, the field of its failures ("path", "f" or "data"); on
 * success, the triangles it dropped and a note for a person ("" if none). */
typedef struct pfami_parse {
  const char *field;
  size_t dropped;
  char note[PFAM_DIAG_MESSAGE_LEN];
} pfami_parse;

/* ---- obj.c ---------------------------------------------------------------- */

/* The OBJ text data[0, len) into out (ps->field names the input in
 * failures). */
PFAMI_HIDDEN pfam_status pfami_parse_obj(const char *data, size_t len, pfami_parse *ps,
                                         pfam_mesh *out, pfam_diag *diag);
/* m (its faces' indices in range) as OBJ to f, flushed; field (the
 * argument, "path" or "f") and name (the file, or "the stream") in the
 * messages of its failures. */
PFAMI_HIDDEN pfam_status pfami_write_obj(const pfam_mesh *m, FILE *f, const char *field,
                                         const char *name, pfam_diag *diag);

/* ---- stl.c ---------------------------------------------------------------- */

/* What a buffer holds, by its content: a binary STL (its size fits its
 * triangle count, or it has a NUL byte among the first 84, which no text
 * file has), an ASCII STL (it begins with the word "solid"), or neither. */
typedef enum pfami_stl_kind_t { PFAMI_NOT_STL, PFAMI_STL_ASCII, PFAMI_STL_BINARY } pfami_stl_kind_t;
PFAMI_HIDDEN pfami_stl_kind_t pfami_stl_kind(const char *data, size_t len);

/* The STL (binary or ASCII, by its content) data[0, len) into out, welded;
 * ps->dropped and ps->note count the triangles dropped. */
PFAMI_HIDDEN pfam_status pfami_parse_stl(const char *data, size_t len, pfami_parse *ps,
                                         pfam_mesh *out, pfam_diag *diag);
/* m (its faces' indices in range) as binary STL to f, flushed: float32,
 * each quadrilateral as the two triangles of pfami_face_triangles; name as
 * for pfami_write_obj. */
PFAMI_HIDDEN pfam_status pfami_write_stl(const pfam_mesh *m, FILE *f, const char *field,
                                         const char *name, pfam_diag *diag);

#endif /* PFAM_PANEL_IO_INTERNAL_H */
