// Geometry layer: areas, derivatives, front sides, bounds and normal cones of
// every shape type, polygon triangulation, frames.
//
// The reference quadrature here is Golub–Welsch (eigenvalues of the Jacobi
// matrix), deliberately not the Newton-built rule inside quad.cpp, so that the
// area checks do not share code with what they check.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "geometry/cone.h"
#include "geometry/disk.h"
#include "geometry/frame.h"
#include "geometry/polygon.h"
#include "geometry/quad.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/surface.h"
#include "geometry/triangle.h"

namespace vfs {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- helpers

struct Rule {
  std::vector<double> x, w;  // on [-1, 1]
};

Rule golub_welsch(int n) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) j(k, k - 1) = j(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(j);
  Rule r;
  for (int i = 0; i < n; ++i) {
    r.x.push_back(es.eigenvalues()(i));
    r.w.push_back(2.0 * es.eigenvectors()(0, i) * es.eigenvectors()(0, i));
  }
  return r;
}

// ∫∫ |x_u × x_v| over `box`, composite tensor Gauss (split × split cells of
// n × n points).
double numeric_area(const Shape& s, const ParamBox& box, int n = 30, int split = 4) {
  static const Rule r = golub_welsch(30);
  const Rule rule = n == 30 ? r : golub_welsch(n);
  const double hu = box.du() / split, hv = box.dv() / split;
  long double sum = 0;
  for (int a = 0; a < split; ++a)
    for (int b = 0; b < split; ++b)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double u = box.u0 + hu * (a + 0.5 * (1 + rule.x[i]));
          const double v = box.v0 + hv * (b + 0.5 * (1 + rule.x[j]));
          const SurfacePoint p = s.eval(u, v);
          sum += rule.w[i] * rule.w[j] * p.xu.cross(p.xv).norm();
        }
  return double(sum * 0.25 * hu * hv);
}
double numeric_area(const Shape& s) { return numeric_area(s, s.domain()); }

double angle(const Vec3& a, const Vec3& b) {
  const Vec3 ua = a.normalized(), ub = b.normalized();
  return 2.0 * std::atan2((ua - ub).norm(), (ua + ub).norm());
}

// Non-trivial rotated frames.
Frame tilted() { return make_frame(Vec3(1, 2, -0.5), Vec3(0.3, -1, 0.2)); }
Frame tilted2() { return make_frame(Vec3(-0.4, 0.1, 0.9), std::nullopt); }

// A rotation (and its use on points) to put planar test figures in 3-D.
struct Placement {
  Frame f = tilted();
  Vec3 o = Vec3(0.7, -1.3, 2.1);
  Vec3 operator()(double x, double y, double z = 0) const {
    return o + x * f.e1 + y * f.e2 + z * f.axis;
  }
};

// A named shape for the parametrised checks.
struct Case {
  std::string name;
  std::shared_ptr<const Shape> shape;
};

std::vector<Case> all_shapes() {
  const Placement P;
  const Frame F = tilted(), G = tilted2();
  const Vec3 c(0.4, -0.2, 1.5);
  std::vector<Case> v;
  v.push_back({"rectangle", std::make_shared<Rectangle>(P(0, 0), P(2, 0.5) - P(0, 0),
                                                        P(-0.3, 1.5) - P(0, 0))});
  v.push_back({"triangle", std::make_shared<Triangle>(P(0, 0), P(3, 0.2), P(1, 2))});
  v.push_back({"quad_planar", std::make_shared<Quad>(std::array<Vec3, 4>{
                                  P(0, 0), P(4, 0), P(3, 2), P(1, 2.5)})});
  v.push_back({"quad_twisted", std::make_shared<Quad>(std::array<Vec3, 4>{
                                   P(0, 0, 0), P(2, 0, 0.7), P(2.2, 1.8, -0.4), P(0.1, 2, 0.5)})});
  v.push_back({"disk", std::make_shared<Disk>(c, F, 2.0, 0.0, 0.0, 2 * kPi)});
  v.push_back({"annulus_sector", std::make_shared<Disk>(c, G, 2.0, 0.5, -0.7, 2.4)});
  v.push_back({"sphere", std::make_shared<Sphere>(c, F, 1.3, 0.0, kPi, 0.0, 2 * kPi)});
  v.push_back({"sphere_zone", std::make_shared<Sphere>(c, G, 0.8, 0.4, 2.2, -1.0, 3.5)});
  v.push_back({"cylinder", std::make_shared<Cone>(c, F, 2.5, 0.9, 0.9, 0.0, 2 * kPi)});
  v.push_back({"cylinder_part", std::make_shared<Cone>(c, G, 1.5, 0.6, 0.6, 0.5, 4.0)});
  v.push_back({"frustum", std::make_shared<Cone>(c, F, 1.7, 1.2, 0.4, -2.0, 2.5)});
  v.push_back({"cone_apex", std::make_shared<Cone>(c, G, 1.1, 0.8, 0.0, 0.0, 2 * kPi)});
  v.push_back({"cone_inverted", std::make_shared<Cone>(c, F, 1.1, 0.0, 0.7, 1.0, 2.0)});
  return v;
}

// A torus patch that only uses Shape's fallback bounds and normal_cone.
class Torus final : public Shape {
 public:
  Torus(const Frame& f, double big, double small) : f_(f), a_(big), b_(small) {}
  ParamBox domain() const override { return {0.2, 5.0, -2.5, 2.0}; }
  SurfacePoint eval(double u, double v) const override {
    const Vec3 r = std::cos(u) * f_.e1 + std::sin(u) * f_.e2;
    const Vec3 t = -std::sin(u) * f_.e1 + std::cos(u) * f_.e2;
    const double rho = a_ + b_ * std::cos(v);
    return {Vec3(1, 2, 3) + rho * r + b_ * std::sin(v) * f_.axis, rho * t,
            -b_ * std::sin(v) * r + b_ * std::cos(v) * f_.axis};
  }
  double area() const override { return 0; }
  bool blocks_segment(const Vec3&, const Vec3&) const override { return false; }  // unused here

 private:
  Frame f_;
  double a_, b_;
};

template <class F>
void expect_throw_with(F&& f, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument mentioning '" << words << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- frames

TEST(Frame, OrthonormalRightHanded) {
  for (const Vec3& a : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, -3, 0), Vec3(1, 2, -0.5),
                        Vec3(1e-3, 0, -1), Vec3(1, 1, 1)}) {
    for (const auto& ref : {std::optional<Vec3>(), std::optional<Vec3>(Vec3(0.3, -1, 0.2))}) {
      const Frame f = make_frame(a, ref);
      EXPECT_NEAR(f.e1.norm(), 1, 1e-15);
      EXPECT_NEAR(f.e2.norm(), 1, 1e-15);
      EXPECT_NEAR(f.e1.dot(f.e2), 0, 1e-15);
      EXPECT_NEAR(f.e1.dot(f.axis), 0, 1e-15);
      EXPECT_LT((f.e1.cross(f.e2) - f.axis).norm(), 1e-15);
      EXPECT_LT((f.axis - a.normalized()).norm(), 1e-15);
    }
  }
}

TEST(Frame, DefaultIsDeterministicAndConventional) {
  const Frame z = make_frame(Vec3(0, 0, 2), std::nullopt);
  EXPECT_LT((z.e1 - Vec3(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((z.e2 - Vec3(0, 1, 0)).norm(), 1e-15);
  const Frame a = make_frame(Vec3(1, 2, -0.5), std::nullopt);
  const Frame b = make_frame(Vec3(1, 2, -0.5), std::nullopt);
  EXPECT_EQ(a.e1, b.e1);
  EXPECT_EQ(a.e2, b.e2);
}

TEST(Frame, RefIsProjected) {
  const Frame f = make_frame(Vec3(0, 0, 1), Vec3(1, 1, 5));
  EXPECT_LT((f.e1 - Vec3(1, 1, 0).normalized()).norm(), 1e-15);
}

TEST(Frame, BadInputThrows) {
  EXPECT_THROW(make_frame(Vec3::Zero(), std::nullopt), std::invalid_argument);
  EXPECT_THROW(make_frame(Vec3(0, 0, 1), Vec3(0, 0, -2)), std::invalid_argument);
  EXPECT_THROW(make_frame(Vec3(1, 2, 3), Vec3(2, 4, 6 + 1e-9)), std::invalid_argument);
  EXPECT_THROW(make_frame(Vec3(0, 0, 1), Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(make_frame(Vec3(0, NAN, 1), std::nullopt), std::invalid_argument);
}

// ---------------------------------------------------------------- areas

TEST(Area, MatchesNumericalIntegrationForEveryShape) {
  for (const Case& c : all_shapes()) {
    const double exact = c.shape->area(), num = numeric_area(*c.shape);
    EXPECT_NEAR(exact, num, 1e-12 * num) << c.name;
  }
}

TEST(Area, ClosedForms) {
  const Placement P;
  const Frame F = tilted();
  const Vec3 c(0.4, -0.2, 1.5);
  auto check = [](const Shape& s, double expected, const char* what) {
    EXPECT_NEAR(s.area(), expected, 1e-14 * expected) << what;
    EXPECT_NEAR(numeric_area(s), expected, 1e-12 * expected) << what;
  };
  check(Rectangle(P(0, 0), P(1, 0) - P(0, 0), P(0, 1) - P(0, 0)), 1.0, "unit square");
  check(Rectangle(P(0, 0), P(2, 0) - P(0, 0), P(0.7, 3) - P(0, 0)), 6.0, "parallelogram 2x3");
  check(Disk(c, F, 2.0, 0.0, 0.0, 2 * kPi), 4 * kPi, "disk r=2");
  check(Disk(c, F, 2.0, 0.5, 0.3, 2.1), 0.5 * 1.8 * (4.0 - 0.25), "annulus sector");
  check(Sphere(c, F, 1.3, 0, kPi, 0, 2 * kPi), 4 * kPi * 1.3 * 1.3, "sphere");
  check(Sphere(c, F, 1.3, 0, kPi / 2, 0, 2 * kPi), 2 * kPi * 1.3 * 1.3, "hemisphere");
  check(Sphere(c, F, 2.0, 0.5, 1.5, 1.0, 3.0), 4.0 * 2.0 * (std::cos(0.5) - std::cos(1.5)),
        "sphere zone");
  check(Cone(c, F, 2.5, 0.9, 0.9, 0, 2 * kPi), 2 * kPi * 0.9 * 2.5, "cylinder");
  check(Cone(c, F, 2.5, 0.9, 0.9, 1.0, 2.5), 1.5 * 0.9 * 2.5, "cylinder part");
  check(Cone(c, F, 1.7, 1.2, 0.4, 0, 2 * kPi), kPi * 1.6 * std::hypot(1.7, 0.8), "frustum");
  check(Cone(c, F, 1.1, 0.8, 0.0, 0, 2 * kPi), kPi * 0.8 * std::hypot(1.1, 0.8), "full cone");
  check(Triangle(P(0, 0), P(3, 0), P(0, 4)), 6.0, "3-4-5 triangle");
  check(Quad({P(0, 0), P(4, 0), P(3, 2), P(1, 2)}), 6.0, "planar trapezoid");
  check(Quad({P(0, 0), P(1, 0), P(1, 1), P(0, 1)}), 1.0, "unit square quad");
  // L shape: 2x2 minus 1x1.
  const std::vector<Vec3> L{P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)};
  EXPECT_NEAR(polygon_area(L), 3.0, 1e-14);
}

TEST(Area, NonPlanarQuadAgainstFineIntegration) {
  // Hyperbolic paraboloid z = k s t over the unit square, and a general twist.
  for (double k : {0.3, 2.0, 10.0}) {
    const Quad q({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, k), Vec3(0, 1, 0)});
    EXPECT_FALSE(q.planar());
    const double ref = numeric_area(q, q.domain(), 40, 8);
    EXPECT_NEAR(q.area(), ref, 1e-14 * ref) << k;
    EXPECT_GT(q.area(), 1.0);
  }
  const Placement P;
  const Quad q({P(0, 0, 0), P(2, 0, 0.7), P(2.2, 1.8, -0.4), P(0.1, 2, 0.5)});
  const double ref = numeric_area(q, q.domain(), 40, 8);
  EXPECT_NEAR(q.area(), ref, 1e-14 * ref);
}

TEST(Area, SurfaceSumsItsPieces) {
  const Placement P;
  Surface s;
  for (const auto& t : triangulate_polygon({P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)}))
    s.pieces.push_back(std::make_shared<Triangle>(t[0], t[1], t[2]));
  EXPECT_NEAR(s.area(), 3.0, 1e-14);
  s.nu = 2;
  s.nv = 3;
  EXPECT_EQ(s.patch_count(), int(s.pieces.size()) * 6);
  Surface b;
  b.pieces.push_back(std::make_shared<Sphere>(Vec3::Zero(), tilted(), 2.0, 0, kPi, 0, 2 * kPi));
  EXPECT_NEAR(b.area(), 16 * kPi, 1e-13);
}

// ---------------------------------------------------------------- derivatives

TEST(Derivatives, MatchFiniteDifferences) {
  for (const Case& c : all_shapes()) {
    const ParamBox d = c.shape->domain();
    const double hu = 1e-3 * d.du(), hv = 1e-3 * d.dv();
    for (double a : {0.1, 0.37, 0.5, 0.83})
      for (double b : {0.05, 0.42, 0.91}) {
        const double u = d.u0 + a * d.du(), v = d.v0 + b * d.dv();
        const SurfacePoint p = c.shape->eval(u, v);
        auto x = [&](double uu, double vv) { return c.shape->eval(uu, vv).x; };
        // Fourth-order central differences.
        const Vec3 fu = (-x(u + 2 * hu, v) + 8 * x(u + hu, v) - 8 * x(u - hu, v) + x(u - 2 * hu, v)) /
                        (12 * hu);
        const Vec3 fv = (-x(u, v + 2 * hv) + 8 * x(u, v + hv) - 8 * x(u, v - hv) + x(u, v - 2 * hv)) /
                        (12 * hv);
        const double scale = 1 + p.x.norm();
        EXPECT_LT((fu - p.xu).norm(), 1e-9 * scale) << c.name << " u at " << a << "," << b;
        EXPECT_LT((fv - p.xv).norm(), 1e-9 * scale) << c.name << " v at " << a << "," << b;
      }
  }
}

// ---------------------------------------------------------------- front sides

TEST(FrontNormal, PointsTheDocumentedWay) {
  const Placement P;
  const Frame F = tilted();
  const Vec3 c(0.4, -0.2, 1.5);
  const double tol = 1e-13;

  const Vec3 u = P(2, 0.5) - P(0, 0), v = P(-0.3, 1.5) - P(0, 0);
  const Rectangle rect(P(0, 0), u, v);
  EXPECT_LT((rect.front_normal(0.3, 0.6) - u.cross(v).normalized()).norm(), tol);
  EXPECT_LT((rect.front_normal(0.3, 0.6) - F.axis).norm(), tol);  // CCW in (e1, e2)

  const Triangle tri(P(0, 0), P(3, 0.2), P(1, 2));
  for (double s : {0.0, 0.4, 1.0})  // s = 0 is the collapsed edge
    EXPECT_LT((tri.front_normal(s, 0.3) - F.axis).norm(), tol) << s;

  const Quad quad({P(0, 0), P(4, 0), P(3, 2), P(1, 2.5)});
  EXPECT_LT((quad.front_normal(0.2, 0.7) - F.axis).norm(), tol);
  const Quad twisted({P(0, 0, 0), P(2, 0, 0.7), P(2.2, 1.8, -0.4), P(0.1, 2, 0.5)});
  for (double s : {0.0, 0.5, 1.0})
    for (double t : {0.0, 0.5, 1.0}) EXPECT_GT(twisted.front_normal(s, t).dot(F.axis), 0.3);

  const Disk disk(c, F, 2.0, 0.0, 0.0, 2 * kPi);
  for (double r : {0.0, 1.0, 2.0})  // r = 0 is the centre
    EXPECT_LT((disk.front_normal(r, 1.1) - F.axis).norm(), tol) << r;

  const Sphere sph(c, F, 1.3, 0, kPi, 0, 2 * kPi);
  for (double t : {0.3, 1.5, 2.9})
    for (double p : {0.0, 2.0, 5.0}) {
      const Vec3 out = (sph.eval(t, p).x - c).normalized();
      EXPECT_LT((sph.front_normal(t, p) - out).norm(), tol);
    }
  EXPECT_LT((sph.front_normal(0, 1.0) - F.axis).norm(), 1e-10);   // north pole
  EXPECT_LT((sph.front_normal(kPi, 1.0) + F.axis).norm(), 1e-10);  // south pole

  const Cone cyl(c, F, 2.5, 0.9, 0.9, 0, 2 * kPi);
  for (double h : {0.0, 1.2, 2.5})
    for (double p : {0.3, 3.0}) {
      const Vec3 r = cyl.eval(h, p).x - c;
      const Vec3 away = (r - r.dot(F.axis) * F.axis).normalized();
      EXPECT_LT((cyl.front_normal(h, p) - away).norm(), tol);
    }

  const Cone cone(c, F, 1.1, 0.8, 0.0, 0, 2 * kPi);  // apex at the top
  const double k = -0.8 / 1.1;
  for (double h : {0.0, 0.6, 1.1})  // h = 1.1 is the apex
    for (double p : {0.3, 3.0}) {
      const Vec3 rh = std::cos(p) * F.e1 + std::sin(p) * F.e2;
      const Vec3 expect = (rh - k * F.axis) / std::sqrt(1 + k * k);
      EXPECT_LT((cone.front_normal(h, p) - expect).norm(), 1e-10) << h;
      EXPECT_GT(cone.front_normal(h, p).dot(rh), 0);  // away from the axis
    }
}

TEST(FrontNormal, SurfaceSignCombinesOrientationAndFlip) {
  Surface s;
  s.pieces.push_back(std::make_shared<Cone>(Vec3::Zero(), tilted(), 1, 1, 1, 0, 2 * kPi));
  EXPECT_EQ(s.normal_sign(0), -1.0);
  s.flip = true;
  EXPECT_EQ(s.normal_sign(0), 1.0);
}

// ---------------------------------------------------------------- bounds & cones

// Random sub-boxes of the domain (some degenerate to a line), each sampled on
// a grid including its edges: every point must be inside bounds(box) and
// within extent(dir, box) along a random direction, every front normal
// inside normal_cone(box). `tight`: the extent is the sampled range to
// within the grid's resolution (the analytic shapes).
void check_bounds_and_cones(const Shape& s, const std::string& name, unsigned seed, bool tight = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const ParamBox d = s.domain();
  for (int trial = 0; trial < 40; ++trial) {
    ParamBox box;
    if (trial == 0) {
      box = d;
    } else {
      double a = U(rng), b = U(rng), e = U(rng), f = U(rng);
      if (trial % 3 == 0) a = b = std::min(a, b) * 0.2, e = 0, f = 1;  // touch the boundary
      if (trial % 5 == 0) f = e + 1e-3;                              // a thin box
      box = {d.u0 + std::min(a, b) * d.du(), d.u0 + std::max(a, b) * d.du(),
             d.v0 + std::min(e, f) * d.dv(), d.v0 + std::max(e, f) * d.dv()};
    }
    const Bounds bb = s.bounds(box);
    const NormalCone nc = s.normal_cone(box);
    EXPECT_NEAR(nc.axis.norm(), 1, 1e-14);
    const Vec3 dir = Vec3(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5).normalized();
    const auto [lo, hi] = s.extent(dir, box);
    double seen_lo = 1e300, seen_hi = -1e300;
    const int m = 13;
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= m; ++j) {
        const double u = box.u0 + box.du() * i / m, v = box.v0 + box.dv() * j / m;
        const Vec3 x = s.eval(u, v).x;
        seen_lo = std::min(seen_lo, dir.dot(x)), seen_hi = std::max(seen_hi, dir.dot(x));
        EXPECT_TRUE(lo <= dir.dot(x) && dir.dot(x) <= hi) << name << " trial " << trial << " point outside extent";
        EXPECT_TRUE((x.array() >= bb.lo.array()).all() && (x.array() <= bb.hi.array()).all())
            << name << " trial " << trial << " point outside bounds";
        const Vec3 n = s.front_normal(u, v);
        // Planar shapes report half-angle 0; rounding in n is the only slack.
        EXPECT_LE(angle(n, nc.axis), nc.half_angle + 1e-12)
            << name << " trial " << trial << " normal outside cone";
      }
    // Tight: a finer grid's range reaches the extent to within what a
    // coordinate can move between its points (an arc of 1/64 of the box's
    // span: under 0.2 % of the box's size).
    if (tight) {
      const int f = 64;
      for (int i = 0; i <= f; ++i)
        for (int j = 0; j <= f; ++j) {
          const double x = dir.dot(s.eval(box.u0 + box.du() * i / f, box.v0 + box.dv() * j / f).x);
          seen_lo = std::min(seen_lo, x), seen_hi = std::max(seen_hi, x);
        }
      const double slack = 0.002 * (bb.hi - bb.lo).norm();
      EXPECT_TRUE(seen_lo - lo <= slack && hi - seen_hi <= slack)
          << name << " trial " << trial << ": [" << lo << ", " << hi << "] sampled [" << seen_lo << ", "
          << seen_hi << "]";
    }
  }
}

TEST(BoundsAndCones, ContainSampledPointsAndNormals) {
  unsigned seed = 1;
  for (const Case& c : all_shapes()) check_bounds_and_cones(*c.shape, c.name, seed++);
}

TEST(BoundsAndCones, FallbackImplementationsAreConservative) {
  const Torus t(tilted(), 2.0, 0.7);
  check_bounds_and_cones(t, "torus (fallbacks)", 99, false);
}

TEST(BoundsAndCones, AnalyticOnesAreTight) {
  const Frame F = tilted();
  const Vec3 c(0.4, -0.2, 1.5);
  // Whole sphere: exactly the cube around it.
  const Sphere sph(c, F, 1.3, 0, kPi, 0, 2 * kPi);
  const Bounds b = sph.bounds(sph.domain());
  EXPECT_LT((b.lo - (c - Vec3::Constant(1.3))).norm(), 1e-12);
  EXPECT_LT((b.hi - (c + Vec3::Constant(1.3))).norm(), 1e-12);
  // Whole disk: radius · sqrt(1 − a_k²) in each coordinate.
  const Disk disk(c, F, 2.0, 0.0, 0.0, 2 * kPi);
  const Bounds bd = disk.bounds(disk.domain());
  for (int k = 0; k < 3; ++k) {
    const double ext = 2.0 * std::sqrt(1 - F.axis[k] * F.axis[k]);
    EXPECT_NEAR(bd.hi[k], c[k] + ext, 1e-12);
    EXPECT_NEAR(bd.lo[k], c[k] - ext, 1e-12);
  }
  // Small boxes give small cones, close to the sampled spread.
  const NormalCone ns = sph.normal_cone({1.0, 1.01, 2.0, 2.01});
  EXPECT_LT(ns.half_angle, 0.01);
  EXPECT_GT(ns.half_angle, 0.005);
  const Cone cyl(c, F, 2.5, 0.9, 0.9, 0, 2 * kPi);
  EXPECT_NEAR(cyl.normal_cone({0, 2.5, 1.0, 1.2}).half_angle, 0.1, 1e-11);
  // A full turn of a cylinder spans every direction perpendicular to the axis.
  EXPECT_NEAR(cyl.normal_cone(cyl.domain()).half_angle, kPi, 1e-11);
  // Planar shapes: half-angle 0.
  EXPECT_EQ(disk.normal_cone({0.5, 1.0, 0.2, 0.4}).half_angle, 0.0);
  EXPECT_LT((disk.normal_cone({0.5, 1.0, 0.2, 0.4}).axis - F.axis).norm(), 1e-15);
}

// ---------------------------------------------------------------- polygons

double tri_area(const std::array<Vec3, 3>& t) { return 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm(); }
Vec3 tri_normal(const std::array<Vec3, 3>& t) { return (t[1] - t[0]).cross(t[2] - t[0]); }

void check_triangulation(const std::vector<Vec3>& poly, const Vec3& front, double area) {
  EXPECT_NEAR(polygon_area(poly), area, 1e-13 * area);
  const auto tris = triangulate_polygon(poly);
  EXPECT_EQ(tris.size(), poly.size() - 2);  // no straight vertices in these
  double sum = 0;
  for (const auto& t : tris) {
    sum += tri_area(t);
    EXPECT_GT(tri_normal(t).normalized().dot(front.normalized()), 1 - 1e-12);  // winding kept
    for (const Vec3& p : t) {
      bool found = false;
      for (const Vec3& q : poly) found = found || p == q;
      EXPECT_TRUE(found) << "triangle vertex not a polygon vertex";
    }
    EXPECT_NO_THROW(Triangle(t[0], t[1], t[2]));
  }
  EXPECT_NEAR(sum, area, 1e-13 * area);
}

TEST(Polygon, LShapeTriangulation) {
  const Placement P;
  std::vector<Vec3> L{P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)};
  check_triangulation(L, P.f.axis, 3.0);
  std::reverse(L.begin(), L.end());  // clockwise: the front flips with it
  check_triangulation(L, -P.f.axis, 3.0);
}

TEST(Polygon, NonConvexShapes) {
  const Placement P;
  // A star: 7 points, radii 1 and 0.4.
  std::vector<Vec3> star;
  double area = 0;
  for (int i = 0; i < 14; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, a = 0.3 + kPi * i / 7;
    star.push_back(P(r * std::cos(a), r * std::sin(a)));
  }
  area = 7 * 1.0 * 0.4 * std::sin(kPi / 7);  // 14 triangles from the centre
  check_triangulation(star, P.f.axis, area);
  // A comb: teeth of width 1, gaps of width 1, height 3 on a base of height 1.
  const std::vector<Vec3> comb{P(0, 0), P(7, 0), P(7, 4), P(6, 4), P(6, 1), P(5, 1),
                               P(5, 4), P(4, 4), P(4, 1), P(3, 1), P(3, 4), P(2, 4),
                               P(2, 1), P(1, 1), P(1, 4), P(0, 4)};
  check_triangulation(comb, P.f.axis, 7 + 4 * 3);
  // A spiral-ish hook (deeply non-convex).
  check_triangulation({P(0, 0), P(5, 0), P(5, 5), P(1, 5), P(1, 2), P(3, 2), P(3, 3), P(2, 3),
                       P(2, 4), P(4, 4), P(4, 1), P(0, 1)},
                      P.f.axis, 15.0);
}

TEST(Polygon, StraightVerticesAreHandled) {
  const Placement P;
  const std::vector<Vec3> sq{P(0, 0), P(1, 0), P(2, 0), P(2, 1), P(2, 2), P(1, 2), P(0, 2), P(0, 1)};
  double sum = 0;
  for (const auto& t : triangulate_polygon(sq)) {
    sum += tri_area(t);
    EXPECT_GT(tri_normal(t).dot(P.f.axis), 0);
  }
  EXPECT_NEAR(sum, 4.0, 1e-13);
}

TEST(Polygon, ManyVerticesRandomStarShaped) {
  // Star-shaped about the centre with random radii at sorted angles: simple,
  // strongly non-convex. Area from the fan about the centre.
  const Placement P;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.2, 1.0);
  for (int n : {5, 50, 400}) {
    std::vector<Vec3> poly;
    std::vector<double> r(n);
    for (double& x : r) x = U(rng);
    double area = 0;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      poly.push_back(P(r[i] * std::cos(a), r[i] * std::sin(a)));
      area += 0.5 * r[i] * r[(i + 1) % n] * std::sin(2 * kPi / n);
    }
    const auto tris = triangulate_polygon(poly);
    double sum = 0;
    for (const auto& t : tris) {
      sum += tri_area(t);
      EXPECT_GT(tri_normal(t).dot(P.f.axis), 0) << n;
    }
    EXPECT_EQ(int(tris.size()), n - 2);
    EXPECT_NEAR(sum, area, 1e-12 * area) << n;
    EXPECT_NEAR(polygon_area(poly), area, 1e-12 * area) << n;
  }
}

TEST(Polygon, BadPolygonsThrow) {
  const Placement P;
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(1, 0)}); }, "fewer than 3");
  // Non-coplanar: one vertex of the L lifted by 1e-6 of its size.
  expect_throw_with([&] {
    triangulate_polygon({P(0, 0), P(2, 0), P(2, 1), P(1, 1, 3e-6), P(1, 2), P(0, 2)});
  }, "not coplanar");
  // ... but rounding-sized noise is accepted.
  EXPECT_NO_THROW(triangulate_polygon({P(0, 0), P(2, 0), P(2, 1), P(1, 1, 1e-13), P(1, 2), P(0, 2)}));
  // Bow tie (symmetric: zero net area) and an asymmetric crossing.
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(1, 1), P(1, 0), P(0, 1)}); },
                    "self-intersecting");
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(3, 0), P(3, 2), P(1, -1), P(0, 2)}); },
                    "self-intersecting");
  // A vertex touching another edge.
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(2, 0), P(2, 2), P(1, 0), P(0, 2)}); },
                    "self-intersecting");
  // A spike that doubles back.
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(2, 0), P(1, 0), P(1, 1)}); },
                    "self-intersecting");
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(1, 0), P(1, 0), P(0, 1)}); }, "repeated");
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(1, 0), P(3, 0)}); }, "collinear");
  expect_throw_with([&] { triangulate_polygon({P(0, 0), P(1, 0), P(NAN, 0)}); }, "finite");
}

// ---------------------------------------------------------------- quads

TEST(Quad, PlanarDetection) {
  const Placement P;
  EXPECT_TRUE(Quad({P(0, 0), P(4, 0), P(3, 2), P(1, 2.5)}).planar());
  EXPECT_FALSE(Quad({P(0, 0), P(4, 0), P(3, 2, 1e-6), P(1, 2.5)}).planar());
  EXPECT_TRUE(Quad({P(0, 0), P(4, 0), P(3, 2), P(1, 2.5)}).normal_cone({0, 1, 0, 1}).half_angle == 0);
}

TEST(Quad, PlanarAreaIsPolygonArea) {
  const Placement P;
  const std::vector<Vec3> v{P(0, 0), P(4, 0.3), P(3, 2), P(1, 2.5)};
  EXPECT_NEAR(Quad({v[0], v[1], v[2], v[3]}).area(), polygon_area(v), 1e-14 * polygon_area(v));
}

// ---------------------------------------------------------------- bad input

TEST(Validation, DegenerateShapesThrow) {
  const Frame F = tilted();
  const Vec3 c = Vec3::Zero();
  EXPECT_THROW(Rectangle(c, Vec3(1, 0, 0), Vec3(2, 0, 0)), std::invalid_argument);
  EXPECT_THROW(Rectangle(c, Vec3(1, 0, 0), Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(Triangle(c, Vec3(1, 0, 0), Vec3(3, 0, 0)), std::invalid_argument);
  EXPECT_THROW(Disk(c, F, 0.0, 0.0, 0, 1), std::invalid_argument);
  EXPECT_THROW(Disk(c, F, 1.0, 1.0, 0, 1), std::invalid_argument);
  EXPECT_THROW(Disk(c, F, 1.0, 0.0, 1, 0.5), std::invalid_argument);
  EXPECT_THROW(Disk(c, F, 1.0, 0.0, 0, 7), std::invalid_argument);
  EXPECT_NO_THROW(Disk(c, F, 1.0, 0.0, -kPi, kPi));
  EXPECT_THROW(Sphere(c, F, -1.0, 0, kPi, 0, 1), std::invalid_argument);
  EXPECT_THROW(Sphere(c, F, 1.0, 0, 3.5, 0, 1), std::invalid_argument);
  EXPECT_THROW(Sphere(c, F, 1.0, 1, 1, 0, 1), std::invalid_argument);
  EXPECT_NO_THROW(Sphere(c, F, 1.0, 0, 180.0 * kPi / 180.0, 0, 360.0 * kPi / 180.0));
  EXPECT_THROW(Cone(c, F, 1.0, 0.0, 0.0, 0, 1), std::invalid_argument);
  EXPECT_THROW(Cone(c, F, 0.0, 1.0, 1.0, 0, 1), std::invalid_argument);
  EXPECT_THROW(Cone(c, F, 1.0, -1.0, 1.0, 0, 1), std::invalid_argument);
  Frame left = F;
  left.e2 = -left.e2;
  EXPECT_THROW(Sphere(c, left, 1.0, 0, kPi, 0, 1), std::invalid_argument);
  // Quads whose bilinear map collapses or folds over.
  EXPECT_THROW(Quad({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)}),
               std::invalid_argument);
  EXPECT_THROW(Quad({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0, 2, 0)}),
               std::invalid_argument);  // dart: non-convex planar
  EXPECT_THROW(Quad({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}),
               std::invalid_argument);  // bow tie
}

}  // namespace
}  // namespace vfs
