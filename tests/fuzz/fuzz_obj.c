/*
 * fuzz_obj: libFuzzer harness over the panel module's OBJ reader, mesh check
 * and, for small closed meshes, the solver.
 *
 * Invariants, each a trap when broken: documented statuses only; on error
 * the mesh struct is untouched; a parsed mesh has indices in range (the check
 * accepts or rejects it without crashing); a solved mesh gives a finite,
 * symmetric matrix. ASan and UBSan watch everything else, LeakSanitizer the
 * frees.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include <parafoil_am/panel.h>

#define CHECK(c)                                                                                   \
  do {                                                                                             \
    if (!(c))                                                                                      \
      __builtin_trap();                                                                            \
  } while (0)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  pfam_mesh m, before;
  char why[PFAM_WHY_LEN];
  pfam_status s;
  size_t i;
  memset(&m, 0x5A, sizeof m);
  before = m;
  s = pfam_mesh_parse_obj((const char *)data, size, &m, why);
  CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ENONFINITE || s == PFAM_ENOMEM);
  if (s != PFAM_OK) {
    CHECK(memcmp(&m, &before, sizeof m) == 0);
    CHECK(memchr(why, '\0', sizeof why) != NULL);
    return 0;
  }
  CHECK(m.nv > 0 && m.nf > 0);
  for (i = 0; i < m.nf; ++i) {
    int k;
    for (k = 0; k < (m.f[i][3] < 0 ? 3 : 4); ++k)
      CHECK(m.f[i][k] >= 0 && (size_t)m.f[i][k] < m.nv);
  }
  s = pfam_mesh_check(&m, why);
  CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ENONFINITE || s == PFAM_ENOMEM);
  if (s == PFAM_OK && m.nf <= 200) {
    const double ref[3] = {0.0, 0.0, 0.0};
    pfam_panel_result r;
    int a, b;
    s = pfam_panel_solve(&m, ref, 1.0, NULL, &r, why);
    CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ECONVERGE || s == PFAM_EDOM ||
          s == PFAM_ENOMEM);
    if (s == PFAM_OK)
      for (a = 0; a < 6; ++a)
        for (b = 0; b < 6; ++b)
          CHECK(isfinite(r.A.m[a][b]) && r.A.m[a][b] == r.A.m[b][a]);
  }
  pfam_mesh_free(&m);
  return 0;
}
