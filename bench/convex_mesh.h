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

}  // namespace bench
