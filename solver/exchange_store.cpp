#include "solver/exchange_store.h"

#include <algorithm>
#include <numeric>

#include "solver/huge_pages.h"

namespace vfs {

// Neither array is initialised here: the sink writes every entry of the
// upper triangle (zeros included), so each page is first touched by the
// thread that computes its row, in parallel, rather than all of them by one
// zeroing pass up front — in huge pages.
template <class T>
DenseExchangeOf<T>::DenseExchangeOf(int64_t n)
    : n_(n), S_{n, std::shared_ptr<T[]>(new T[size_t(packed_size(n))])},
      err_(new EstimateCode[size_t(packed_size(n))]) {
  advise_huge_pages(S_.upper.get(), size_t(packed_size(n)) * sizeof(T));
  advise_huge_pages(err_.get(), size_t(packed_size(n)) * sizeof(EstimateCode));
}

template <class T>
UpperRowSink DenseExchangeOf<T>::sink() {
  return [this](int64_t i, std::span<const UpperEntry> upper) {
    EstimateCode* e = err_.get() + index(i, 0);
    T* row = S_.row(i);
    int64_t j = i;
    for (const UpperEntry& u : upper) {
      for (; j < u.j; ++j) row[j] = 0, e[j] = 0;
      row[j] = T(u.exchange);  // float: rounded to nearest
      e[j] = encode_estimate(u.error);
      ++j;
    }
    for (; j < n_; ++j) row[j] = 0, e[j] = 0;
  };
}

template <class T>
void DenseExchangeOf<T>::add_error(int64_t i, int64_t j, double e) {
  EstimateCode& x = err_[index(i, j)];
  x = encode_estimate(decode_estimate(x) + e);
}

template <class T>
ErrorRows DenseExchangeOf<T>::error_rows(const std::vector<double>& area) const {
  // Blocks of about equal triangle area; each sums its rows' mirrored
  // entries into its own column partials, added in block order at the end.
  // The worst is err / min(A_i, A_j), divided as the written estimates are
  // (err / A_i), so that it is their maximum to the bit.
  const auto start = triangle_row_blocks(n_);
  ErrorRows out{std::vector<double>(size_t(n_), 0.0), std::vector<double>(size_t(n_), 0.0)};
  std::vector<double> part(size_t(kTriangleBlocks) * size_t(n_), 0.0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < kTriangleBlocks; ++b) {
    double* col = part.data() + size_t(b) * size_t(n_);
    for (int64_t r = start[b]; r < start[b + 1]; ++r) {
      const EstimateCode* row = err_.get() + index(r, r);
      const double own_area = area[size_t(r)];
      double s = decode_estimate(row[0]), worst = s / own_area;
#pragma omp simd reduction(+ : s) reduction(max : worst)
      for (int64_t j = r + 1; j < n_; ++j) {
        const double e = decode_estimate(row[j - r]);
        s += e;
        col[j] += e;
        worst = std::max(worst, e / std::min(own_area, area[size_t(j)]));
      }
      out.sums[size_t(r)] = s;
      out.worst[size_t(r)] = worst;
    }
  }
  add_block_partials(part, n_, out.sums.data());
  return out;
}

template <class T>
RowSource DenseExchangeOf<T>::error_view_factors(const PackedViewFactors& F, double widen) const {
  RowSource src;
  src.rows = src.cols = n_;
  const int64_t n = n_;
  // Per entry (estimate of S_ij + widen · S_ij d_i d_j + its underflow) / A_i,
  // as multiplications by 1 / A_i (the writer forms N² of them).
  src.fill = [err = err_, n, F, widen](int64_t i0, int64_t i1, double* out) {
    const EstimateCode* e = err.get();
    if (widen == 0) {
      expand_packed_rows(n, i0, i1, out, e, [&](int64_t i, int64_t, int64_t k) {
        return decode_estimate(e[k]) * F.inverse_area(i);
      });
      return;
    }
    F.with_upper([&](const auto* s) {
      expand_packed_rows(n, i0, i1, out, e, [&](int64_t i, int64_t j, int64_t k) {
        const double v = double(s[k]);
        const double moved = widen * F.scaled_exchange(i, j, v) + (v != 0 ? kStoredUnderflow : 0.0);
        return (decode_estimate(e[k]) + moved) * F.inverse_area(i);
      });
    });
  };
  return src;
}

template class DenseExchangeOf<double>;
template class DenseExchangeOf<float>;

UpperRowSink SparseExchange::sink() {
  return [this](int64_t i, std::span<const UpperEntry> upper) {
    rows_[i].assign(upper.begin(), upper.end());
  };
}

ErrorRows SparseExchange::error_rows(const std::vector<double>& area) const {
  const size_t n = size_t(E_.rows());
  ErrorRows out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for_each_upper_error([&](int64_t i, int64_t j, double e) {
    out.sums[size_t(i)] += e;
    if (j != i) out.sums[size_t(j)] += e;
    out.worst[size_t(i)] = std::max(out.worst[size_t(i)], e / std::min(area[size_t(i)], area[size_t(j)]));
  });
  return out;
}

void SparseExchange::finish_assembly() {
  const int64_t n = int64_t(rows_.size());
  // Row lengths of the full matrix: the upper row plus its mirrors.
  std::vector<int64_t> len(n, 0);
  for (int64_t i = 0; i < n; ++i)
    for (const UpperEntry& u : rows_[i]) {
      ++len[i];
      if (u.j != i) ++len[u.j];
    }
  std::vector<int64_t> indptr(n + 1, 0);
  std::partial_sum(len.begin(), len.end(), indptr.begin() + 1);
  const int64_t nnz = indptr[n];
  S_.resize(n, n);
  E_.resize(n, n);
  S_.resizeNonZeros(nnz);
  E_.resizeNonZeros(nnz);
  std::copy(indptr.begin(), indptr.end(), S_.outerIndexPtr());
  std::copy(indptr.begin(), indptr.end(), E_.outerIndexPtr());
  // Filling rows in increasing i puts the mirrored entries (columns i < row)
  // first and in order, then the row's own upper entries: columns sorted.
  std::vector<int64_t> next(indptr.begin(), indptr.end() - 1);
  int64_t* col = S_.innerIndexPtr();
  double* s = S_.valuePtr();
  double* e = E_.valuePtr();
  auto put = [&](int64_t row, int64_t c, const UpperEntry& u) {
    const int64_t k = next[row]++;
    col[k] = c, s[k] = u.exchange, e[k] = u.error;
  };
  for (int64_t i = 0; i < n; ++i) {
    for (const UpperEntry& u : rows_[i]) {
      put(i, u.j, u);
      if (u.j != i) put(u.j, i, u);
    }
    std::vector<UpperEntry>().swap(rows_[i]);  // free as we go: peak O(nnz)
  }
  std::copy(col, col + nnz, E_.innerIndexPtr());
  rows_.clear();
}

void SparseExchange::add_error(int64_t i, int64_t j, double e) {
  E_.coeffRef(i, j) += e;
  if (j != i) E_.coeffRef(j, i) += e;
}

SparseRowMatrix SparseExchange::error_view_factors(const std::vector<double>& area, double widen) const {
  SparseRowMatrix F = E_;
  for (int64_t i = 0; i < F.rows(); ++i)
    for (SparseRowMatrix::InnerIterator it(F, i); it; ++it) {
      it.valueRef() /= area[i];
      if (widen != 0) it.valueRef() += widen * S_.coeff(i, it.col());
    }
  F.prune([](int64_t, int64_t, double v) { return v != 0.0; });
  F.makeCompressed();
  return F;
}

void SparseExchange::drop_zeros() {
  S_.prune([](int64_t, int64_t, double v) { return v != 0.0; });
  S_.makeCompressed();
}

}  // namespace vfs
