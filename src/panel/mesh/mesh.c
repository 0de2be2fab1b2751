/*
 * mesh.c: storage of the panel module's meshes.
 */
#include <stdlib.h>

#include "mesh_internal.h"

pfam_status pfam_mesh_alloc(size_t nv, size_t nf, pfam_mesh *m, pfam_diag *diag)
{
  pfam_mesh r;
  if (m == NULL)
    return pfami_fail_null(diag, "m");
  if (nv == 0 || nv > PFAMI_MAX_ITEMS)
    return pfam_diag_fail(diag, PFAM_EDOM, "nv", "nv = %zu is not in [1, %zu]", nv,
                          PFAMI_MAX_ITEMS);
  if (nf == 0 || nf > PFAMI_MAX_ITEMS)
    return pfam_diag_fail(diag, PFAM_EDOM, "nf", "nf = %zu is not in [1, %zu]", nf,
                          PFAMI_MAX_ITEMS);
  r.nv = nv;
  r.nf = nf;
  r.v = calloc(nv, sizeof *r.v);
  r.f = calloc(nf, sizeof *r.f);
  if (r.v == NULL || r.f == NULL) {
    free(r.v);
    free(r.f);
    return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                          "out of memory for a mesh of %zu vertices and %zu faces", nv, nf);
  }
  *m = r;
  return PFAM_OK;
}

void pfam_mesh_free(pfam_mesh *m)
{
  if (m == NULL)
    return;
  free(m->v);
  free(m->f);
  m->v = NULL;
  m->f = NULL;
  m->nv = m->nf = 0;
}
