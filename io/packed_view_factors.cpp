#include "io/packed_view_factors.h"

#include <stdexcept>

namespace vfs {

PackedViewFactors::PackedViewFactors(int64_t n, std::shared_ptr<const double[]> upper,
                                     std::vector<double> d, const std::vector<double>& area)
    : n_(n), s_(std::move(upper)), d_(std::move(d)) {
  set_areas(area, bool(s_));
}

PackedViewFactors::PackedViewFactors(int64_t n, std::shared_ptr<const float[]> upper,
                                     std::vector<double> d, const std::vector<double>& area)
    : n_(n), single_(std::move(upper)), d_(std::move(d)) {
  set_areas(area, bool(single_));
}

void PackedViewFactors::set_areas(const std::vector<double>& area, bool has_values) {
  if (int64_t(d_.size()) != n_ || int64_t(area.size()) != n_ || (n_ > 0 && !has_values))
    throw std::invalid_argument("PackedViewFactors: sizes do not match N");
  inv_.resize(area.size());
  for (size_t i = 0; i < area.size(); ++i) inv_[i] = 1.0 / area[i];
}

Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> PackedViewFactors::dense() const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> F(n_, n_);
  if (n_ > 0) rows(0, n_, F.data());
  return F;
}

}  // namespace vfs
