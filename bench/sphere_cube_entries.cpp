// Per-entry check of validation/cases/sphere_to_cube_face.yaml (or, with
// CASE = square, sphere_to_square_centered_seed.yaml) with every grid × N
// (docs/accuracy.md, "acc-8"): each sphere-patch ↔ face-patch
// entry against the long-double reference of
// tests/sphere_patch_polygon_reference.h (the reverse entries by
// reciprocity with exact areas); prints the entries whose error is above
// `frac` × their estimate, then the count and the worst error/estimate.
// Not part of the CMake build (build/ configured first):
//   g++ -O2 -std=c++20 -fopenmp -I. -I/usr/include/eigen3 -I/usr/include/hdf5/serial \
//     -DVFSOLVE_VALIDATION_DIR='"validation"' bench/sphere_cube_entries.cpp build/libvfsolve_core.a -lyaml-cpp -lfmt \
//     -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -ltinyobjloader_double -o /tmp/sphere_cube_entries
//   /tmp/sphere_cube_entries N TOL [REFERENCE_TOL=1e-11] [FRAC=1] [CASE=cube|square]
// (from the source folder; the rows' check against 1 means something only
// for the cube, an enclosure).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "io/scene.h"
#include "solver/compute.h"
#include "tests/sphere_in_cube_case.h"
#include "tests/sphere_patch_polygon_reference.h"

using namespace vfs;
using reference::LDv;
using LD = long double;

int main(int argc, char** argv) {
  if (argc < 3) return std::fprintf(stderr, "usage: %s N TOL [REFERENCE_TOL] [FRAC]\n", argv[0]), 2;
  const int N = std::atoi(argv[1]);
  const double tol = std::atof(argv[2]);
  const LD ref_tol = argc > 3 ? std::strtold(argv[3], nullptr) : 1e-11L;
  const double frac = argc > 4 ? std::atof(argv[4]) : 1.0;
  const bool square = argc > 5 && std::string(argv[5]) == "square";
  Scene scene = load_scene(std::string(VFSOLVE_VALIDATION_DIR) +
                           (square ? "/cases/sphere_to_square_centered_seed.yaml" : "/cases/sphere_to_cube_face.yaml"));
  for (Surface& s : scene.surfaces) s.nu *= N, s.nv *= N;
  ComputeOptions opt;
  opt.solver.tolerance = tol;
  opt.solver.enforce = Enforce::none;
  opt.threads = 1;
  const ViewFactorResult r = compute_view_factors(scene, opt);
  // The case files' numbers (the cube's in tests/sphere_in_cube_case.h; the
  // square's sphere has the default frame, axis z and e1 x).
  namespace cube = reference::sphere_in_cube;
  const LD pi = std::numbers::pi_v<LD>, R = square ? 1.0L : cube::kRadius;
  const LDv c = square ? LDv{0, 0, 6} : cube::kCenter;
  const LDv axis = square ? LDv{0, 0, 1} : cube::kAxis;
  const LDv e1 = square ? LDv{1, 0, 0} : cube::kRef;
  const LDv e2 = reference::cross(axis, e1);
  using Face = cube::Face;
  const Face plate[1] = {{{-3, -3, 0}, {6, 0, 0}, {0, 6, 0}}};
  const Face* faces = square ? plate : cube::kFaces;
  const int nfaces = square ? 1 : 6;
  const LD face_area = square ? 36 : 4;
  int over = 0;
  double worst_err = 0, worst_ratio = 0, worst_row = 0;
  for (int sp = 0; sp < N * N; ++sp) {
    const int i = sp % N, j = sp / N;
    const LD t0 = pi * i / N, t1 = pi * (i + 1) / N, p0 = 2 * pi * j / N, p1 = 2 * pi * (j + 1) / N;
    const LD As = R * R * (p1 - p0) * (std::cos(t0) - std::cos(t1)), Af = face_area / (N * N);
    LD row = 0;
    for (int f = 0; f < nfaces; ++f)
      for (int k = 0; k < N * N; ++k) {
        const LD s0 = LD(k % N) / N, s1 = LD(k % N + 1) / N, q0 = LD(k / N) / N, q1 = LD(k / N + 1) / N;
        const auto at = [&](LD s, LD q) {
          LDv x;
          for (int d = 0; d < 3; ++d) x[d] = faces[f].o[d] + s * faces[f].u[d] + q * faces[f].v[d];
          return x;
        };
        const LD F = reference::sphere_patch_to_polygon(c, R, e1, e2, axis, t0, t1, p0, p1,
                                                        {at(s0, q0), at(s1, q0), at(s1, q1), at(s0, q1)}, ref_tol);
        row += F;
        const int fp = int(r.first_patch[f + 1]) + k;
        const int a[2] = {sp, fp}, b[2] = {fp, sp};
        const LD exact[2] = {F, F * As / Af};
        for (int d = 0; d < 2; ++d) {
          const double err = std::abs(r.view_factors(a[d], b[d]) - double(exact[d]));
          const double est = r.error_estimates(a[d], b[d]);
          worst_err = std::max(worst_err, err), worst_ratio = std::max(worst_ratio, err / est);
          if (err > est) ++over;
          if (err > frac * est)
            std::printf("%3d -> %3d  F %.12f  error %.3g  estimate %.3g\n", a[d], b[d], double(exact[d]), err, est);
        }
      }
    worst_row = std::max(worst_row, double(std::abs(row - 1)));
  }
  std::printf("x %d, tol %g: %d of %d entries above their estimate, worst error %.3g, worst error/estimate %.3g "
              "(reference rows off 1 by at most %.2g)\n",
              N, tol, over, 2 * nfaces * N * N * N * N, worst_err, worst_ratio, worst_row);
}
