// How far the far-field rule's a-priori bound C · M · ρ^(−2n)
// (solver/far_field.cpp) is from the actual Gauss error, measured: for
// facing pairs of quads at δ = 2 gap / h ≥ 6 it prints the largest
// |Q_n − Q_ref| / (M ρ^(−2n)) for Gauss orders n = 1..4, with M the
// one-point value alone and with the grazing floor (each cosine c counted
// as at least c + k √(1 − c²) of the cosine-free bound), over
//   random: random orientations and tilts, skewed and unequal
//           parallelograms (and twisted bilinear quads, reported apart);
//   cube:   squares of a grid on two faces of a cube (perpendicular and
//           parallel), the grazing pairs along a shared edge included.
// The reference is a Gauss product of order 12 on each quad, in long
// double (tests/quad_pair_reference.h, as the far-field tests use it).
// Independent of the solver.
//   far_rule_ratios [k]        k: the grazing floor's weight, default 0.3
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "tests/quad_pair_reference.h"

namespace {

using namespace vfs;
using V = std::array<double, 3>;
V operator+(V a, V b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V operator-(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V operator*(double s, V a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(V a) { return std::sqrt(dot(a, a)); }

struct Quad { V o, u, v, w; };  // x(s, t) = o + s u + t v + s t w, s, t in [0, 1]
// The corners of q for the reference (tests/quad_pair_reference.h).
reference::QuadCorners corners_of(const Quad& q) {
  return {q.o, q.o + q.u, q.o + q.u + q.v + q.w, q.o + q.v};
}

// A F at Gauss order n on each quad; false if some pair does not face.
bool exchange(const Quad& a, const Quad& b, int n, double& out) {
  const reference::LD s = reference::quad_pair_exchange(corners_of(a), corners_of(b), n);
  out = double(s);
  return s >= 0;
}

struct Worst { double one[4] = {}, floored[4] = {}; long pairs = 0; };

// One pair: the rule's δ, ρ as in solver/far_field.cpp (bounding spheres
// about the parameter centre, h the longest side).
void measure(const Quad& A, const Quad& B, double k, Worst& worst) {
  auto centre = [](const Quad& q) { return q.o + 0.5 * q.u + 0.5 * q.v + 0.25 * q.w; };
  auto radius = [](const Quad& q, V c) {
    const V corners[4] = {q.o, q.o + q.u, q.o + q.v, q.o + q.u + q.v + q.w};
    double r = 0;
    for (const V& x : corners) r = std::max(r, norm(x - c));
    return r;
  };
  auto longest = [](const Quad& q) {
    return std::max({norm(q.u), norm(q.v), norm(q.u + q.w), norm(q.v + q.w)});
  };
  const V ca = centre(A), cb = centre(B);
  const double dc = norm(cb - ca), gap = dc - radius(A, ca) - radius(B, cb);
  const double delta = 2 * gap / std::max(longest(A), longest(B));
  if (delta < 6) return;
  double ref, one;
  if (!exchange(A, B, 12, ref) || !exchange(A, B, 1, one)) return;
  const double rho = delta + std::sqrt(1 + delta * delta), rho2 = rho * rho;
  const V line = (1 / dc) * (cb - ca);
  const V na = cross(A.u + 0.5 * A.w, A.v + 0.5 * A.w), nb = cross(B.u + 0.5 * B.w, B.v + 0.5 * B.w);
  const double cosa = std::fabs(dot(na, line)) / norm(na), cosb = std::fabs(dot(nb, line)) / norm(nb);
  const double bound = norm(na) * norm(nb) / (M_PI * dc * dc);
  const double fa = std::min(1.0, cosa + k * std::sqrt(1 - cosa * cosa));
  const double fb = std::min(1.0, cosb + k * std::sqrt(1 - cosb * cosb));
  const double floored = std::max(one, bound * fa * fb);
  ++worst.pairs;
  for (int n = 1; n <= 4; ++n) {
    const double scale = std::pow(rho2, -n);
    if (scale < 1e-12) continue;  // below the reference's round-off
    double q;
    exchange(A, B, n, q);
    const double e = std::fabs(q - ref);
    worst.one[n - 1] = std::max(worst.one[n - 1], e / (one * scale));
    worst.floored[n - 1] = std::max(worst.floored[n - 1], e / (floored * scale));
  }
}

void print(const char* what, const Worst& w) {
  std::printf("%-16s %6ld pairs   one-point M: %6.1f %6.1f %6.1f %6.1f   floored M: %6.1f %6.1f %6.1f %6.1f\n", what,
              w.pairs, w.one[0], w.one[1], w.one[2], w.one[3], w.floored[0], w.floored[1], w.floored[2],
              w.floored[3]);
}

}  // namespace

int main(int argc, char** argv) {
  const double k = argc > 1 ? std::atof(argv[1]) : 0.3;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  auto unit = [&] {
    for (;;) {
      const V v{U(rng), U(rng), U(rng)};
      if (norm(v) > 0.1 && norm(v) < 1) return (1 / norm(v)) * v;
    }
  };
  Worst planar, twisted, cube;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool bilinear = trial % 3 == 0;
    auto quad = [&](V c, V n, double size) {
      V a = unit();
      a = a - dot(a, n) * n, a = (1 / norm(a)) * a;
      const V b = cross(n, a);
      const V u = size * a, v = (size * (1 + 0.5 * U(rng))) * (b + (0.3 * U(rng)) * a);
      const V w = bilinear ? (0.3 * size) * unit() : V{0, 0, 0};
      return Quad{c - 0.5 * u - 0.5 * v - 0.25 * w, u, v, w};
    };
    const double D = std::exp(std::log(4.5) + (std::log(200.0) - std::log(4.5)) * (0.5 + 0.5 * U(rng)));
    const V dir = unit();
    auto tilt = [&](V axis) {  // cosine to the line of centres from 0.05 to 1
      const double c = 0.05 + 0.95 * (0.5 + 0.5 * U(rng));
      const V side = cross(unit(), axis);
      return c * axis + std::sqrt(1 - c * c) * ((1 / norm(side)) * side);
    };
    const V na = tilt(dir), nb = tilt(-1.0 * dir);
    const double sb = trial % 4 == 3 ? 0.25 + 3 * (0.5 + 0.5 * U(rng)) : 1.0;
    measure(quad({0, 0, 0}, na, 1), quad(D * dir, nb, sb), k, bilinear ? twisted : planar);
  }
  // Unit squares on the floor (x, y, 0) and on the wall x = 0 or the lid.
  for (int ix = 0; ix < 12; ++ix)
    for (int iz = 0; iz < 12; ++iz)
      for (int iy = 0; iy < 60; ++iy)
        for (int lid = 0; lid < 2; ++lid) {
          const double x0 = 0.5 + ix, z1 = 0.5 + iz, dy = iy;
          const Quad A{{x0 - 0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
          const Quad B = lid ? Quad{{x0 - 0.5 + 0.37 * dy, dy - 0.5, z1 + 2}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}}
                             : Quad{{0, dy - 0.5, z1 - 0.5}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
          measure(A, B, k, cube);
        }
  std::printf("largest |Q_n - Q_ref| / (M rho^(-2n)), n = 1..4 (the rule multiplies by 40); floor weight k = %g\n", k);
  print("random planar", planar);
  print("random twisted", twisted);
  print("cube-like", cube);
}
