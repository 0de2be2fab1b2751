// pfam.hpp: a thin header-only C++17 adaptor over libparafoil_am.
//
// std::array in and out, exceptions instead of status codes. Everything is
// inline over the C API; nothing here allocates.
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

/// A status other than PFAM_OK, with pfam_strerror's text.
class error : public std::runtime_error {
public:
  error(pfam_status s, const char *where)
      : std::runtime_error(std::string(where) + ": " + pfam_strerror(s)), status(s)
  {
  }
  pfam_status status;
};

inline void check(pfam_status s, const char *where)
{
  if (s != PFAM_OK)
    throw error(s, where);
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
  check(pfam_arched_terms(&c, &t), "pfam_arched_terms");
  return t;
}

inline mat6 matrix(const pfam_terms &t, double rho, const vec3 &o)
{
  pfam_mat6 m{};
  check(pfam_matrix(&t, rho, o.data(), &m), "pfam_matrix");
  return to_array(m);
}

inline mat6 rigid_matrix(double mass, const vec3 &r_cg, const mat3 &J)
{
  pfam_mat3 j{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      j.m[a][b] = J[a][b];
  pfam_mat6 m{};
  check(pfam_rigid_matrix(mass, r_cg.data(), &j, &m), "pfam_rigid_matrix");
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
  check(pfam_accelerations(&R, &A, v.data(), w.data(), wind.data(), f.data(), g.data(),
                           omit_munk ? PFAM_OMIT_MUNK : 0u, r.dv.data(), r.dw.data()),
        "pfam_accelerations");
  return r;
}

} // namespace pfam

#endif // PFAM_HPP
