// pfam.hpp: a thin header-only C++17 adaptor over libparafoil_am.
//
// std::array in and out, exceptions instead of status codes: a refusal
// throws pfam::error, whose what() is the library's own line
// (pfam_diag_format). Everything is inline over the C API; nothing here
// allocates but the exception's message.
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

/// A status other than PFAM_OK: what() is the library's line, field() the
/// member or argument at fault ("" for none), message() what is wrong.
class error : public std::runtime_error {
public:
  error(const pfam_diag &d, const char *where)
      : std::runtime_error(line(d, where)), status(d.status), diag(d)
  {
  }
  std::string field() const
  {
    return diag.field;
  }
  std::string message() const
  {
    return diag.message;
  }
  pfam_status status;
  pfam_diag diag;

private:
  static std::string line(const pfam_diag &d, const char *where)
  {
    char buf[PFAM_DIAG_FIELD_LEN + PFAM_DIAG_MESSAGE_LEN + 128];
    pfam_diag_format(&d, where, buf, sizeof buf);
    return buf;
  }
};

/// Throws the error of a call that returned s and filled d.
inline void check(pfam_status s, const pfam_diag &d, const char *where)
{
  if (s != PFAM_OK)
    throw error(d, where);
}

/// The paper's constants on a canopy of span, chord, thickness, radius and
/// half-angle, checked (pfam_canopy_make).
inline pfam_canopy canopy(double b, double c, double t, double R, double theta)
{
  pfam_canopy out{};
  pfam_diag d{};
  check(pfam_canopy_make(b, c, t, R, theta, &out, &d), d, "pfam_canopy_make");
  return out;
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
  pfam_diag d{};
  check(pfam_arched_terms(&c, &t, &d), d, "pfam_arched_terms");
  return t;
}

inline mat6 matrix(const pfam_terms &t, double rho, const vec3 &o)
{
  pfam_mat6 m{};
  pfam_diag d{};
  check(pfam_matrix(&t, rho, o.data(), &m, &d), d, "pfam_matrix");
  return to_array(m);
}

inline mat6 rigid_matrix(double mass, const vec3 &r_cg, const mat3 &J)
{
  pfam_mat3 j{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      j.m[a][b] = J[a][b];
  pfam_mat6 m{};
  pfam_diag d{};
  check(pfam_rigid_matrix(mass, r_cg.data(), &j, &m, &d), d, "pfam_rigid_matrix");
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
  pfam_diag d{};
  check(pfam_accelerations(&R, &A, v.data(), w.data(), wind.data(), f.data(), g.data(),
                           omit_munk ? PFAM_OMIT_MUNK : 0u, r.dv.data(), r.dw.data(), &d),
        d, "pfam_accelerations");
  return r;
}

} // namespace pfam

#endif // PFAM_HPP
