/**
 * @file mesh_io.h
 * @brief Mesh files: Wavefront OBJ and STL (binary and ASCII) read, OBJ and
 *        binary STL written (libparafoil_am_panel).
 *
 * Index: ::pfam_mesh_format, ::pfam_mesh_read_options,
 * pfam_mesh_read_options_init(), ::pfam_mesh_read_info, pfam_length_unit(),
 * pfam_mesh_read_file(), pfam_mesh_read_stream(), pfam_mesh_read_memory(),
 * pfam_mesh_write_file(), pfam_mesh_write_stream().
 *
 * One reader per source (a file, an open stream, bytes in memory), each
 * taking any format, named or told by content. Numbers are read and written
 * in the C locale whatever the caller's (for the calling thread only), so
 * separate calls may run in separate threads.
 */
#ifndef PARAFOIL_AM_MESH_IO_H
#define PARAFOIL_AM_MESH_IO_H

#include <stddef.h>
#include <stdio.h>

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "mesh.h"

PFAM_BEGIN_DECLS

/**
 * @brief A mesh file's format.
 *
 * ::PFAM_MESH_OBJ, Wavefront OBJ: "v x y z" and "f a b c [d ...]" lines.
 * - Face entries are "v", "v/t", "v//n" or "v/t/n"; negative indices count
 *   back from the last vertex read. A face of any number of vertices above
 *   four is split into a fan of triangles.
 * - Numbers are decimal ([+-]digits[.digits][e[+-]digits], of any length;
 *   "inf" and "nan" are read and refused as ::PFAM_ENONFINITE), read in the
 *   C locale whatever the caller's locale is. Every byte of a number is
 *   checked: "0,5", "0x1p3" and a NUL byte are malformed.
 * - Every other statement (vn, vt, g, o, s, l, usemtl, mtllib, comments)
 *   and any extra number on a "v" line is ignored.
 * - The limits are 2^28 vertices and 2^28 faces (after the fans).
 * - The mesh is not checked: call pfam_mesh_check().
 *
 *
 * ::PFAM_MESH_STL, STL as CAD programs export it:
 * - Binary: an 80-byte header (any bytes: it may begin with "solid"), a
 *   little-endian uint32 count of triangles, and 50 bytes for each (twelve
 *   little-endian IEEE float32, the normal then three vertices, and a
 *   2-byte attribute, ignored); the size must be exactly 84 + 50 count
 *   bytes, so that a truncated file is refused, naming both sizes.
 * - ASCII: "solid [name]", then "facet normal ni nj nk", "outer loop",
 *   three "vertex x y z", "endloop", "endfacet" for each triangle, then
 *   "endsolid [name]". Keywords in any case, any white space and line ends
 *   (LF, CR LF, CR) between them, a UTF-8 byte-order mark, several solids
 *   one after another, names missing or different at "endsolid", and a
 *   last "endsolid" missing are all read. Numbers as for
 *   OBJ: decimal, in the C locale, every byte checked.
 * - Which: a file whose size is 84 + 50 times the count in its bytes 80 to
 *   83 is binary, even if it begins with "solid"; one that begins with
 *   "solid" and has no NUL byte among its first 84 is ASCII; anything else
 *   is taken as binary (and refused if its size does not fit).
 * - Facet normals are not used: as for OBJ, the winding decides the
 *   outside (counter-clockwise seen from outside). A file wound the other
 *   way (its normals then disagree with its winding) reads, and
 *   pfam_mesh_check() reports it as wound inward.
 * - Welding: the file repeats every shared vertex, and the copies are
 *   merged. Vertices less than tol = 2^-23 L apart in each coordinate (L
 *   the largest side of the bounding box of the file's vertices; 2^-23 is
 *   float32's spacing relative to a number, FLT_EPSILON) always merge, and
 *   so exactly equal ones always do; vertices 2 tol or more apart in a
 *   coordinate never merge, but through a chain of others between them.
 *   The merged vertex is the first of its copies in the order of x, then
 *   y, then z, so that the mesh's geometry does not depend on the order of
 *   the triangles; vertices are numbered in the order the triangles first
 *   use them. O(N log N).
 * - A triangle with two corners merged is dropped: it encloses nothing,
 *   and without it a closed surface stays closed. The info's dropped and note
 *   count them ("STL: 2 of its 14 triangles dropped, enclosing nothing: 2
 *   of zero area in the file, 0 collapsed by welding vertices within
 *   1.2e-07").
 * - Binary: float32 holds a coordinate x only to its spacing there,
 *   2^-23 |x| or less. A body far from the origin, whose farthest
 *   coordinate's spacing s is more than 2^-14 L, is refused (::PFAM_EMESH,
 *   naming s, s/L and how many triangles the rounding collapsed): the
 *   rounding has moved its vertices by up to s/2, and its matrix by up to
 *   about 2 s/L (docs/panel.md).
 * - The welded surface must be watertight (every edge used by at least two
 *   triangles); else ::PFAM_EMESH with a reason such as "the STL surface is
 *   not watertight after welding vertices within 1.2e-07: edge 12-57 (at
 *   0.5, 0.25, 1) is used by one face only (34 open edges in all)".
 * - At most 2^28 triangles. Beyond watertightness the mesh is not checked:
 *   call pfam_mesh_check().
 *
 *
 * ::PFAM_MESH_AUTO, read: told by the content, not the name: a binary STL
 * (its size is 84 + 50 times the count in its bytes 80 to 83, or it has a
 * NUL byte among its first 84, which no text file has), an ASCII STL (it
 * begins with the word "solid"), else OBJ; an empty file is read as OBJ
 * (no vertices, refused). Written: STL for a path that ends in ".stl" (any
 * case), else OBJ.
 */
typedef enum pfam_mesh_format {
  PFAM_MESH_AUTO = 0, /**< read: by content; write: by the path's ending */
  PFAM_MESH_OBJ = 1,  /**< Wavefront OBJ */
  PFAM_MESH_STL = 2   /**< STL: read binary or ASCII; written binary (float32) */
} pfam_mesh_format;

/**
 * @brief How a mesh file is read. Versioned: fill it with
 *        pfam_mesh_read_options_init(), then set what differs.
 */
typedef struct pfam_mesh_read_options {
  size_t size;             /**< sizeof the struct as the caller compiled it (set by init) */
  pfam_mesh_format format; /**< the format, or ::PFAM_MESH_AUTO (the default): by content */
  double scale;            /**< every coordinate is multiplied by it as it is read, > 0 and
                                finite: the length of the file's unit in the caller's
                                (pfam_length_unit(): 0.001 for a file in millimetres read
                                in metres); default 1 */
} pfam_mesh_read_options;

/**
 * @brief Fill read options with the defaults: ::PFAM_MESH_AUTO, scale 1.
 *
 * @param[out] o     the options.
 * @param[in]  size  sizeof *o, as the caller compiled it: a later version's
 *                   larger struct has its further members zeroed.
 * @param[out] diag  optional: on failure, why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL  @p o is NULL, or @p size is smaller than this
 *                      version's struct.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_options_init(pfam_mesh_read_options *o,
                                                                size_t size, pfam_diag *diag);

/** @brief What a reader found beside the mesh (optional output; versioned). */
typedef struct pfam_mesh_read_info {
  size_t size;                      /**< sizeof the struct as the caller compiled it: set it
                                         before the call (`info.size = sizeof info`) */
  pfam_mesh_format format;          /**< the format read: ::PFAM_MESH_OBJ or ::PFAM_MESH_STL */
  size_t dropped;                   /**< STL: triangles dropped, enclosing nothing (zero area in
                                         the file, or collapsed by the welding); 0 for OBJ */
  char note[PFAM_DIAG_MESSAGE_LEN]; /**< "" or a note a person should see, the triangles
                                         dropped ("STL: 2 of its 14 triangles dropped,
                                         enclosing nothing: ...") */
} pfam_mesh_read_info;

/**
 * @brief The length of a unit in metres, by its name: "m" 1, "cm" 0.01,
 *        "mm" 0.001, "in" 0.0254, "ft" 0.3048.
 *
 * For ::pfam_mesh_read_options::scale, to read a file in metres.
 *
 * @param[in]  name    the unit's name, NUL-terminated, lower case.
 * @param[out] metres  its length in metres; untouched on failure.
 * @param[out] diag    optional: on failure, why ("furlong is not m, cm, mm,
 *                     in or ft").
 * @retval PFAM_OK
 * @retval PFAM_EINVAL  a pointer is NULL, or the name is none of the five.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_length_unit(const char *name, double *metres,
                                                     pfam_diag *diag);

/**
 * @brief Read a mesh file (::pfam_mesh_format says what each format holds).
 *
 * @param[in]  path  the file; any readable file, including a FIFO.
 * @param[in]  opt   the options, or NULL for the defaults.
 * @param[out] out   the mesh; release with pfam_mesh_free(). Untouched on
 *                   failure.
 * @param[out] info  optional (may be NULL): what the reader found; its size
 *                   set by the caller. Written on success only.
 * @param[out] diag  optional: on failure, the field ("path", "options.scale",
 *                   ...) and the reason, with the line (OBJ, ASCII STL) or
 *                   triangle (binary STL) at fault, numbered from 1.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, the options' size or format is
 *                          wrong, or the info's size is smaller than the
 *                          1.0 struct's.
 * @retval PFAM_EDOM        the options' scale is not > 0, or a coordinate
 *                          times it overflows.
 * @retval PFAM_EIO         the file cannot be opened or read (a directory,
 *                          say, or an empty path).
 * @retval PFAM_ENONFINITE  a coordinate is NaN or infinite (or overflows), or
 *                          the options' scale is.
 * @retval PFAM_EMESH       the file is malformed, empty, beyond a limit, or
 *                          (STL) not watertight or too far from the origin
 *                          for its float32 (see ::pfam_mesh_format).
 * @retval PFAM_ENOMEM
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_file(const char *path,
                                                        const pfam_mesh_read_options *opt,
                                                        pfam_mesh *out, pfam_mesh_read_info *info,
                                                        pfam_diag *diag);

/**
 * @brief As pfam_mesh_read_file(), from an open stream, read to its end.
 *
 * @param[in]  stream the stream: a file, a pipe, a FIFO or stdin (opened in
 *                   binary mode where that differs).
 * @param[in]  name  what to call it in messages, or NULL ("the input").
 * @param[in]  opt   the options, or NULL for the defaults.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] info  optional: what the reader found.
 * @param[out] diag  optional: on failure, why.
 * @return the statuses of pfam_mesh_read_file().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_stream(FILE *stream, const char *name,
                                                          const pfam_mesh_read_options *opt,
                                                          pfam_mesh *out, pfam_mesh_read_info *info,
                                                          pfam_diag *diag);

/**
 * @brief As pfam_mesh_read_file(), from the bytes of a file in memory.
 *
 * @param[in]  data  the bytes (no terminating NUL needed); not NULL, even
 *                   when @p len is 0.
 * @param[in]  len   their number.
 * @param[in]  name  what to call them in messages, or NULL ("the input").
 * @param[in]  opt   the options, or NULL for the defaults.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] info  optional: what the reader found.
 * @param[out] diag  optional: on failure, why.
 * @return the statuses of pfam_mesh_read_file() but ::PFAM_EIO.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_memory(const void *data, size_t len,
                                                          const char *name,
                                                          const pfam_mesh_read_options *opt,
                                                          pfam_mesh *out, pfam_mesh_read_info *info,
                                                          pfam_diag *diag);

/**
 * @brief Write a mesh as OBJ or binary STL.
 *
 * OBJ numbers have 17 significant digits in the C locale, so that reading
 * the file back gives the same doubles bit for bit; STL is float32 (CAD's
 * own), each quadrilateral as the two triangles of its shorter diagonal
 * (pfam_mesh_check()'s split). The file is written to a temporary beside
 * @p path ("PATH.tmp-PID-K", created exclusively), then renamed over it: a
 * failure (a full disk, say) leaves no partial file, and an older file at
 * @p path as it was. A path that exists and is not a regular file (a FIFO,
 * a device, a symbolic link such as /dev/stdout) is written directly.
 *
 * @param[in]  m       the mesh (its faces' indices in range).
 * @param[in]  path    the file to write.
 * @param[in]  format  ::PFAM_MESH_OBJ, ::PFAM_MESH_STL, or ::PFAM_MESH_AUTO:
 *                     STL for a path ending in ".stl", else OBJ.
 * @param[out] diag    optional: on failure, the field and the reason (with
 *                     the system's words for an I/O error: "cannot write
 *                     out.obj: No space left on device").
 * @retval PFAM_OK      success.
 * @retval PFAM_EINVAL  a pointer is NULL, or the format is unknown.
 * @retval PFAM_ENONFINITE  STL: a coordinate is NaN or infinite (nothing is
 *                          written).
 * @retval PFAM_EDOM    STL: a coordinate is beyond float32's range (nothing is
 *                      written).
 * @retval PFAM_EMESH   a face's index is out of range (nothing is written).
 * @retval PFAM_ENOMEM  no memory for the temporary file's name or the C
 *                      locale.
 * @retval PFAM_EIO     the file cannot be written (nothing is left behind),
 *                      or @p path is empty.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_write_file(const pfam_mesh *m, const char *path,
                                                         pfam_mesh_format format, pfam_diag *diag);

/**
 * @brief As pfam_mesh_write_file(), to an open stream, flushed.
 * @param[in]  m       the mesh.
 * @param[in]  stream  the stream.
 * @param[in]  format  ::PFAM_MESH_OBJ or ::PFAM_MESH_STL (::PFAM_MESH_AUTO is OBJ).
 * @param[out] diag    optional: on failure, why.
 * @return the statuses of pfam_mesh_write_file().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_write_stream(const pfam_mesh *m, FILE *stream,
                                                           pfam_mesh_format format,
                                                           pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_MESH_IO_H */
