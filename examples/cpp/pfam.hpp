// pfam.hpp: a thin header-only C++17 adaptor over libparafoil_am.
//
// std::array in and out, exceptions instead of status codes: a pfam::error
// carries the library's own line for the failure (pfam_diag_format's).
// Everything is inline over the C API; nothing here allocates but the
// exception's message.
#ifndef PFAM_HPP
#define PFAM_HPP

#include <array>
#include <stdexcept>
#include <string>

#include <parafoil_am/parafoil_am.h>

namespace pfam {

using vec3 = std::array<double, 3>;
using mat3 = std::array<vec3, 3>;
using mat6 = std::array<std::array<double, 6>, 6>;

/// A status other than PFAM_OK: what() is pfam_diag_format's line, e.g.
/// "pfam_canopy_make: PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + t
/// = 3.018 within 5% (finite input outside the model's domain)"; field is
/// the member or argument at fault ("" for none).
class error : public std::runtime_error {
public:
  error(const pfam_diag &d, const char *where)
      : std::runtime_error(format(d, where)), status(d.status), field(d.field)
  {
  }
  pfam_status status;
  std::string field;

private:
  static std::string format(const pfam_diag &d, const char *where)
  {
    char line[PFAM_DIAG_FIELD_LEN + PFAM_DIAG_MESSAGE_LEN + 160];
    pfam_diag_format(&d, where, line, sizeof line);
    return line;
  }
};

/// Runs a call that takes a pfam_diag * last, and throws its reason.
template <class F> inline void check(const char *where, F &&call)
{
  pfam_diag d{};
  if (call(&d) != PFAM_OK)
    throw error(d, where);
}

/// A checked canopy with the paper's model constants (pfam_canopy_make).
inline pfam_canopy canopy(double span, double chord, double thickness, double arc_radius,
                          double arc_half_angle)
{
  pfam_canopy c{};
  check("pfam_canopy_make", [&](pfam_diag *d) {
    return pfam_canopy_make(span, chord, thickness, arc_radius, arc_half_angle, &c, d);
  });
  return c;
}

inline mat6 to_array(const pfam_mat6 &m)
{
  mat6 a{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      a[i][j] = m.m[i][j];
  return a;
}

inline pfam_mat6 to_c(const mat6 &a)
{
  pfam_mat6 m{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      m.m[i][j] = a[i][j];
  return m;
}

inline pfam_terms arched_terms(const pfam_canopy &c)
{
  pfam_terms t{};
  check("pfam_arched_terms", [&](pfam_diag *d) { return pfam_arched_terms(&c, &t, d); });
  return t;
}

inline mat6 matrix(const pfam_terms &t, double rho, const vec3 &o)
{
  pfam_mat6 m{};
  check("pfam_matrix", [&](pfam_diag *d) { return pfam_matrix(&t, rho, o.data(), &m, d); });
  return to_array(m);
}

inline mat6 rigid_matrix(double mass, const vec3 &r_cg, const mat3 &J)
{
  pfam_mat3 j{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      j.m[a][b] = J[a][b];
  pfam_mat6 m{};
  check("pfam_rigid_matrix",
        [&](pfam_diag *d) { return pfam_rigid_matrix(mass, r_cg.data(), &j, &m, d); });
  return to_array(m);
}

struct rates {
  vec3 dv, dw;
};

inline rates accelerations(const mat6 &A_real, const mat6 &A_app, const vec3 &v, const vec3 &w,
                           const vec3 &wind, const vec3 &f, const vec3 &g, bool omit_munk)
{
  const pfam_mat6 R = to_c(A_real), A = to_c(A_app);
  rates r{};
  check("pfam_accelerations", [&](pfam_diag *d) {
    return pfam_accelerations(&R, &A, v.data(), w.data(), wind.data(), f.data(), g.data(),
                              omit_munk ? PFAM_OMIT_MUNK : 0u, r.dv.data(), r.dw.data(), d);
  });
  return r;
}

} // namespace pfam

#endif // PFAM_HPP
