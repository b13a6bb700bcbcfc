#include "solver/patches.h"

#include "solver/gauss_legendre.h"

namespace vfs {

namespace {

void measure(const Shape& shape, double sign, const ParamBox& box, Patch& p) {
  const SurfacePoint c = shape.eval(0.5 * (box.u0 + box.u1), 0.5 * (box.v0 + box.v1));
  if (shape.affine()) {
    // Constant Jacobian: what 24 × 24 points would sum to, without the 576
    // evaluations per patch (0.14 s of CPU on the cube 40 × 40).
    p.area = c.xu.cross(c.xv).norm() * box.du() * box.dv();
    p.centroid = c.x;
  } else {
    // 24-point Gauss per direction: the parametrisations are smooth on a
    // patch, so area and centroid come out to round-off.
    const GaussRule& g = gauss_legendre(24);
    double area = 0.0;
    Vec3 moment = Vec3::Zero();
    for (int a = 0; a < 24; ++a)
      for (int b = 0; b < 24; ++b) {
        const SurfacePoint s = shape.eval(box.u0 + g.x[a] * box.du(), box.v0 + g.x[b] * box.dv());
        const double dA = g.w[a] * g.w[b] * s.xu.cross(s.xv).norm();
        area += dA;
        moment += dA * s.x;
      }
    area *= box.du() * box.dv();
    moment *= box.du() * box.dv();
    p.area = area;
    p.centroid = area > 0 ? Vec3(moment / area) : c.x;
  }
  const Vec3 n = sign * c.xu.cross(c.xv);
  p.normal = n.norm() > 0 ? Vec3(n.normalized()) : p.region.cone.axis.normalized();
}

}  // namespace

bool surface_sees_itself(const Surface& s) {
  // A mesh's facets lie in many planes (the inside of a box sees itself).
  if (s.type == "mesh") return true;
  bool planar = true;
  for (const auto& piece : s.pieces) planar = planar && piece->planar();
  if (planar) return false;
  const bool convex_type = s.type == "sphere" || s.type == "cylinder" || s.type == "cone";
  return !(convex_type && !s.flip);
}

PatchLayout make_patches(const Scene& scene) {
  PatchLayout out;
  // Which piece and cell every patch is, in order; then the patches (each
  // measured by 24 × 24 points) in parallel, each independent of the others.
  struct Cell { int surface, piece, i, j; };
  std::vector<Cell> cells;
  for (size_t si = 0; si < scene.surfaces.size(); ++si) {
    const Surface& s = scene.surfaces[si];
    out.first_patch.push_back(int(cells.size()));
    out.patch_count.push_back(s.patch_count());
    if (s.blocker) continue;
    for (size_t pi = 0; pi < s.pieces.size(); ++pi)
      for (int j = 0; j < s.nv; ++j)
        for (int i = 0; i < s.nu; ++i) cells.push_back({int(si), int(pi), i, j});
  }
  out.patches.resize(cells.size());
#pragma omp parallel for schedule(static)
  for (size_t k = 0; k < cells.size(); ++k) {
    const Cell& c = cells[k];
    const Surface& s = scene.surfaces[c.surface];
    const Shape& shape = *s.pieces[c.piece];
    const double sign = s.normal_sign(c.piece);
    const ParamBox d = shape.domain();
    const ParamBox box{d.u0 + d.du() * c.i / s.nu, d.u0 + d.du() * (c.i + 1) / s.nu,
                       d.v0 + d.dv() * c.j / s.nv, d.v0 + d.dv() * (c.j + 1) / s.nv};
    Patch& p = out.patches[k];
    p.surface = c.surface;
    p.piece = c.piece;
    p.region = make_region(shape, sign, box);
    measure(shape, sign, box, p);
  }
  return out;
}

}  // namespace vfs
