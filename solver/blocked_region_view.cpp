#include "solver/blocked_region_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/gauss_legendre.h"

namespace vfs {
namespace {

constexpr int kLineSamples = 24;  // predicate samples per line
constexpr int kScanLines = 32;    // lines scanned for changes in u
constexpr int kBisections = 52;   // to round-off of a unit interval

struct Hidden {
  const Vec3& p;
  const Vec3& m;
  const Region& q;
  const Occluders& occ;
  const std::vector<int>& cand;
  RayCount& count;

  // Does p see (u, v) through a blocker, both facing? Also the kernel there.
  bool at(double u, double v, double* kernel = nullptr) const {
    const SurfacePoint s = q.shape->eval(u, v);
    const Vec3 r = s.x - p;
    const double c1 = m.dot(r), c2 = -(q.sign * s.xu.cross(s.xv)).dot(r);
    if (!(c1 > 0 && c2 > 0)) return false;
    if (kernel) {
      ++count.evaluations;
      const double r2 = r.squaredNorm();
      *kernel = c1 * c2 / (std::numbers::pi * r2 * r2);
      return true;
    }
    ++count.rays;
    return occ.blocked(p, s.x, cand);
  }
};

// Hidden intervals of the line u: transitions to round-off, plus the state
// at v0.
struct Line {
  std::vector<double> cuts;  // transitions, increasing
  bool first = false;        // hidden at v0
};

Line scan(const Hidden& H, double u, const std::vector<double>& hints) {
  const ParamBox& b = H.q.box;
  thread_local std::vector<double> ts;
  thread_local std::vector<char> st;
  ts.clear();
  for (int k = 0; k <= kLineSamples; ++k) ts.push_back(b.v0 + b.dv() * k / kLineSamples);
  for (double h : hints)
    if (h > b.v0 && h < b.v1) ts.push_back(h);
  std::sort(ts.begin(), ts.end());
  const int n = int(ts.size());
  st.resize(n);
  for (int k = 0; k < n; ++k) st[k] = H.at(u, ts[k]);
  Line line;
  line.first = st[0];
  for (int k = 0; k + 1 < n; ++k) {
    if (st[k] == st[k + 1]) continue;
    double lo = ts[k], hi = ts[k + 1];
    for (int it = 0; it < kBisections && hi - lo > 1e-15 * b.dv(); ++it) {
      const double mid = 0.5 * (lo + hi);
      (H.at(u, mid) == st[k] ? lo : hi) = mid;
    }
    line.cuts.push_back(0.5 * (lo + hi));
  }
  return line;
}

// Midpoints of the hidden and visible runs of a line: where a nearby line
// has its (maybe narrower) runs.
// Kept sorted and thinned (nearer than 1e-4 of the line: one is enough).
void add_hints(const Line& l, const ParamBox& b, std::vector<double>& hints) {
  auto add = [&](double h) {
    const auto it = std::lower_bound(hints.begin(), hints.end(), h);
    const double gap = 1e-4 * b.dv();
    if ((it != hints.end() && *it - h < gap) || (it != hints.begin() && h - *(it - 1) < gap)) return;
    hints.insert(it, h);
  };
  double prev = b.v0;
  for (double c : l.cuts) {
    add(0.5 * (prev + c));
    prev = c;
  }
  if (!l.cuts.empty()) add(0.5 * (prev + b.v1));
}

double line_integral(const Hidden& H, double u, const Line& l, const GaussRule& rule) {
  const ParamBox& b = H.q.box;
  double total = 0.0, start = b.v0;
  bool hidden = l.first;
  auto piece = [&](double va, double vb) {
    double s = 0.0;
    for (size_t k = 0; k < rule.x.size(); ++k) {
      double f;
      if (H.at(u, va + rule.x[k] * (vb - va), &f)) s += rule.w[k] * f;
    }
    return s * (vb - va);
  };
  for (double c : l.cuts) {
    if (hidden) total += piece(start, c);
    start = c, hidden = !hidden;
  }
  if (hidden) total += piece(start, b.v1);
  return total;
}

// Two lines of one transition structure (cut count and state at v0).
inline bool same(const Line& x, const Line& y) { return x.cuts.size() == y.cuts.size() && x.first == y.first; }

inline double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }
inline double smoothstep_slope(double t) { return 6.0 * t * (1.0 - t); }

// Bisects in u between a line `lo` of structure `llo` and a line `hi` of
// another structure for the place where the structure changes; on return
// [lo, hi] brackets it to round-off with the structures of both ends, whose
// hints join `hints`. Returns the midpoint.
double bisect_change(const Hidden& H, double& lo, Line& llo, double& hi, Line& lhi,
                     std::vector<double>& hints) {
  const ParamBox& b = H.q.box;
  std::vector<double> h;
  for (int it = 0; it < kBisections && hi - lo > 1e-14 * b.du(); ++it) {
    const double mid = 0.5 * (lo + hi);
    h.clear();
    add_hints(llo, b, h);
    add_hints(lhi, b, h);
    const Line lm = scan(H, mid, h);
    if (same(lm, llo)) lo = mid, llo = lm;
    else hi = mid, lhi = lm;
  }
  add_hints(llo, b, hints);
  add_hints(lhi, b, hints);
  return 0.5 * (lo + hi);
}

}  // namespace

double blocked_view_of_region(const Vec3& p, const Vec3& m, const Region& q, const Occluders& occ,
                              const std::vector<int>& candidates, int order, RayCount& count) {
  const Hidden H{p, m, q, occ, candidates, count};
  const ParamBox& b = q.box;
  // Scan lines; wherever the transition count changes between neighbours,
  // bisect in u for the place.
  std::vector<double> hints, us{b.u0, b.u1};
  std::vector<Line> lines;
  std::vector<double> scan_u;
  for (int k = 0; k <= kScanLines; ++k) {
    // Off the box edges by a hair: a pole or an apex line is degenerate.
    const double t = std::clamp(double(k) / kScanLines, 1e-9, 1 - 1e-9);
    scan_u.push_back(b.u0 + t * b.du());
    lines.push_back(scan(H, scan_u.back(), hints));
    add_hints(lines.back(), b, hints);
  }
  // A second pass with every hint, so that no scanned line misses a run.
  for (int k = 0; k <= kScanLines; ++k) lines[k] = scan(H, scan_u[k], hints);
  bool any = false;
  for (const Line& l : lines) any = any || l.first || !l.cuts.empty();
  if (!any) return 0.0;
  for (int k = 0; k < kScanLines; ++k) {
    // Bisect for the first change after `lo`; while the state reached is
    // not yet that of the next scanned line, look for the next change.
    double lo = scan_u[k];
    Line llo = lines[k];
    for (int changes = 0; !same(llo, lines[k + 1]) && changes < 8; ++changes) {
      double hi = scan_u[k + 1];
      Line lhi = lines[k + 1];
      us.push_back(bisect_change(H, lo, llo, hi, lhi, hints));
      lo = hi, llo = lhi;
    }
  }
  std::sort(us.begin(), us.end());
  const GaussRule& rule = gauss_legendre(order);
  // Each u-interval through s(t); its Gauss lines must all show the
  // transition structure of the interval (a change missed between two
  // scanned lines shows up here): else bisect for it and redo the interval.
  double total = 0.0;
  std::vector<Line> gl(order);
  for (size_t i = 0; i + 1 < us.size(); ++i) {
    const double ua = us[i], ub = us[i + 1];
    if (ub - ua <= 0) continue;
    auto u_at = [&](int a) { return ua + smoothstep(rule.x[a]) * (ub - ua); };
    for (int a = 0; a < order; ++a) gl[a] = scan(H, u_at(a), hints);
    int odd = -1;
    for (int a = 0; a + 1 < order && odd < 0 && us.size() < 64; ++a)
      if (!same(gl[a], gl[a + 1])) odd = a;
    if (odd >= 0) {
      double lo = u_at(odd), hi = u_at(odd + 1);
      Line llo = gl[odd], lhi = gl[odd + 1];
      us.insert(us.begin() + i + 1, bisect_change(H, lo, llo, hi, lhi, hints));
      --i;  // redo [ua, new breakpoint]
      continue;
    }
    for (int a = 0; a < order; ++a) {
      const double wu = rule.w[a] * smoothstep_slope(rule.x[a]) * (ub - ua);
      total += wu * line_integral(H, u_at(a), gl[a], rule);
    }
  }
  return total;
}

}  // namespace vfs
