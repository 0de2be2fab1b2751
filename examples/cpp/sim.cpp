// pfam-cpp-sim: a C++17 simulator loop over the installed libparafoil_am.
//
// A rigid canopy and payload in free flight with a simple linear drag on the
// air-relative velocity and rate damping, in a steady wind, with the Barrows
// apparent mass; fixed-step RK4 on [v; w; wind] for 20 s (the earth-fixed
// wind turns in the body: d(wind)/dt = -w x wind). It shows the embedding:
// matrices built once, pfam_accelerations in the derivative. The check at
// the end: the air-relative motion is the same as in still air (Galilean
// invariance), to rounding.
#include <array>
#include <cmath>
#include <cstdio>

#include "pfam.hpp"

namespace {

using pfam::vec3;

struct state {
  vec3 v, w, wind; // body axes
};

vec3 cross(const vec3 &a, const vec3 &b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct vehicle {
  pfam::mat6 A_real, A_app;
  double drag;

  state derivative(const state &s) const
  {
    vec3 f{}, g{};
    for (int i = 0; i < 3; ++i) {
      f[i] = -drag * (s.v[i] - s.wind[i]);
      g[i] = -2.0 * s.w[i];
    }
    const pfam::rates r =
        pfam::accelerations(A_real, A_app, s.v, s.w, s.wind, f, g, /*omit_munk=*/false);
    const vec3 wxW = cross(s.w, s.wind);
    return {r.dv, r.dw, {-wxW[0], -wxW[1], -wxW[2]}};
  }
};

state add(const state &a, const state &b, double h)
{
  state r{};
  for (int i = 0; i < 3; ++i) {
    r.v[i] = a.v[i] + h * b.v[i];
    r.w[i] = a.w[i] + h * b.w[i];
    r.wind[i] = a.wind[i] + h * b.wind[i];
  }
  return r;
}

state rk4(const vehicle &veh, const state &s, double h)
{
  const state k1 = veh.derivative(s), k2 = veh.derivative(add(s, k1, h / 2)),
              k3 = veh.derivative(add(s, k2, h / 2)), k4 = veh.derivative(add(s, k3, h));
  state r{};
  for (int i = 0; i < 3; ++i) {
    r.v[i] = s.v[i] + h / 6 * (k1.v[i] + 2 * k2.v[i] + 2 * k3.v[i] + k4.v[i]);
    r.w[i] = s.w[i] + h / 6 * (k1.w[i] + 2 * k2.w[i] + 2 * k3.w[i] + k4.w[i]);
    r.wind[i] = s.wind[i] + h / 6 * (k1.wind[i] + 2 * k2.wind[i] + 2 * k3.wind[i] + k4.wind[i]);
  }
  return r;
}

state run(const vec3 &wind)
{
  const pfam_canopy c = pfam::canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  const pfam_terms t = pfam::arched_terms(c);
  vehicle veh{pfam::rigid_matrix(9.2, {0.0, 0.0, 0.0}, {{{8.0, 0, 0}, {0, 7.5, 0}, {0, 0, 1.2}}}),
              pfam::matrix(t, 1.225, {0.0, 0.0, -0.05}), 4.0};
  state s{{9.0 + wind[0], wind[1], 2.0 + wind[2]}, {0.1, -0.05, 0.2}, wind};
  for (int n = 0; n < 4000; ++n)
    s = rk4(veh, s, 0.005);
  return s;
}

} // namespace

int main()
{
  try {
    const vec3 wind{3.0, -2.0, 0.5};
    const state still = run({0.0, 0.0, 0.0}), windy = run(wind);
    double worst = 0.0, scale = 0.0;
    for (int i = 0; i < 3; ++i) {
      worst = std::fmax(worst, std::fabs((windy.v[i] - windy.wind[i]) - still.v[i]));
      worst = std::fmax(worst, std::fabs(windy.w[i] - still.w[i]));
      scale = std::fmax(scale, std::fabs(still.v[i]));
    }
    std::printf("pfam-cpp-sim: parafoil_am %s; after 20 s: v = (%.4f, %.4f, %.4f) m/s, "
                "w = (%.4f, %.4f, %.4f) rad/s\n",
                pfam_version(), still.v[0], still.v[1], still.v[2], still.w[0], still.w[1],
                still.w[2]);
    std::printf("  air-relative motion with a (%g, %g, %g) m/s wind against still air: "
                "largest difference %.2e\n",
                wind[0], wind[1], wind[2], worst);
    if (!(worst <= 1e-9 * (1.0 + scale))) {
      std::fprintf(stderr, "pfam-cpp-sim: Galilean invariance violated\n");
      return 1;
    }
    return 0;
  } catch (const pfam::error &e) {
    std::fprintf(stderr, "pfam-cpp-sim: %s\n", e.what());
    return 1;
  }
}
