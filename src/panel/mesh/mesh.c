/*
 * mesh.c: storage of the panel module's meshes.
 */
#include <stdlib.h>

#include "../panel_internal.h"

pfam_status pfam_mesh_alloc(size_t nv, size_t nf, pfam_mesh *m)
{
  pfam_mesh r;
  if (m == NULL)
    return PFAM_EINVAL;
  if (nv == 0 || nf == 0 || nv > PFAMI_MAX_ITEMS || nf > PFAMI_MAX_ITEMS)
    return PFAM_EDOM;
  r.nv = nv;
  r.nf = nf;
  r.v = calloc(nv, sizeof *r.v);
  r.f = calloc(nf, sizeof *r.f);
  if (r.v == NULL || r.f == NULL) {
    free(r.v);
    free(r.f);
    return PFAM_ENOMEM;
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

