/**
 * @file defs.h
 * @brief Export, attribute and linkage macros shared by every public header.
 *
 * Nothing here is part of the numerical API; it only decides how the
 * declarations are seen by the compiler and the linker.
 */
#ifndef PARAFOIL_AM_DEFS_H
#define PARAFOIL_AM_DEFS_H

/**
 * @def PFAM_API
 * Marks a public symbol. The shared library is built with hidden visibility,
 * so only declarations carrying this macro are exported.
 */
#if defined(_WIN32) && defined(PFAM_SHARED)
#  if defined(PFAM_BUILDING)
#    define PFAM_API __declspec(dllexport)
#  else
#    define PFAM_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define PFAM_API __attribute__((visibility("default")))
#else
#  define PFAM_API
#endif

/**
 * @def PFAM_NODISCARD
 * Placed on every function whose status must be checked: ignoring it would
 * read outputs that were left untouched by a failed call.
 */
#if defined(__GNUC__) || defined(__clang__)
#  define PFAM_NODISCARD __attribute__((warn_unused_result))
#else
#  define PFAM_NODISCARD
#endif

/** @cond INTERNAL */
#ifdef __cplusplus
#  define PFAM_BEGIN_DECLS extern "C" {
#  define PFAM_END_DECLS }
#else
#  define PFAM_BEGIN_DECLS
#  define PFAM_END_DECLS
#endif
/** @endcond */

#endif /* PARAFOIL_AM_DEFS_H */
