#pragma once
// The inside of a UV sphere as an ASCII STL (full double precision): a
// closed convex polyhedron of 4 m (m − 1) triangles wound to face inwards,
// every facet seeing every other one, for timing the start-up checks that
// compare pieces (solver/visibility.h) on a large mesh.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <fmt/format.h>

namespace bench {

// Writes the sphere of radius 1 with `m` latitude bands and 2m meridians to
// `path`; returns the number of facets.
inline long write_inward_sphere_stl(const std::string& path, int m) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  const int k = 2 * m;
  auto point = [&](int band, int meridian) {
    const double t = std::numbers::pi * band / m, p = 2 * std::numbers::pi * meridian / k;
    return fmt::format("{:.17g} {:.17g} {:.17g}", std::sin(t) * std::cos(p), std::sin(t) * std::sin(p),
                       std::cos(t));
  };
  long facets = 0;
  // a, b, c counter-clockwise seen from inside: the winding's normal points inwards.
  auto facet = [&](const std::string& a, const std::string& b, const std::string& c) {
    fmt::print(f, "facet normal 0 0 0\nouter loop\nvertex {}\nvertex {}\nvertex {}\nendloop\nendfacet\n", a, b, c);
    ++facets;
  };
  std::fputs("solid sphere\n", f);
  for (int band = 0; band < m; ++band)
    for (int j = 0; j < k; ++j) {
      const std::string p00 = point(band, j), p01 = point(band, j + 1), p10 = point(band + 1, j),
                        p11 = point(band + 1, j + 1);
      if (band > 0) facet(p00, p01, p10);           // not at the north pole
      if (band < m - 1) facet(p01, p11, p10);       // not at the south pole
    }
  std::fputs("endsolid sphere\n", f);
  std::fclose(f);
  return facets;
}

// Writes the inside of the unit cube, each face k × k squares of two
// triangles (12 k² facets, many coplanar), to `path`; returns the facets.
inline long write_inward_box_stl(const std::string& path, int k) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  long facets = 0;
  auto facet = [&](const double* a, const double* b, const double* c) {
    fmt::print(f, "facet normal 0 0 0\nouter loop\nvertex {:.17g} {:.17g} {:.17g}\nvertex {:.17g} {:.17g} {:.17g}\n"
               "vertex {:.17g} {:.17g} {:.17g}\nendloop\nendfacet\n", a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]);
    ++facets;
  };
  std::fputs("solid box\n", f);
  // Face: origin o, edge directions u, v with u × v pointing inwards.
  const double faces[6][3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}},
                                 {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                 {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}};
  for (const auto& face : faces)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        double p[4][3];
        for (int c = 0; c < 4; ++c) {
          const double s = double(i + (c & 1)) / k, t = double(j + (c >> 1)) / k;
          for (int d = 0; d < 3; ++d) p[c][d] = face[0][d] + s * face[1][d] + t * face[2][d];
        }
        facet(p[0], p[1], p[3]);
        facet(p[0], p[3], p[2]);
      }
  std::fputs("endsolid box\n", f);
  std::fclose(f);
  return facets;
}

}  // namespace bench
