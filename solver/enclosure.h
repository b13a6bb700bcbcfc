#pragma once
// Reciprocity and closure: residuals, the enclosure decision, and symmetric
// multiplicative scaling of the exchange areas (DESIGN.md §3).
#include <cstdint>
#include <vector>

#include "io/packed_view_factors.h"
#include "io/result.h"
#include "solver/packed_symmetric.h"

namespace vfs {

struct Residuals {
  double max_reciprocity = 0.0;  // max |A_i F_ij − A_j F_ji| / min(A_i, A_j)
  double max_closure = 0.0;      // max |1 − Σ_j F_ij|
  int worst_reciprocity_row = -1, worst_reciprocity_col = -1;
  int worst_closure_row = -1;
};

// F from exchange areas: F_ij = S_ij / A_i.
RowMatrix view_factors_from_exchange(const RowMatrix& S, const std::vector<double>& area);
// The same in place (dense or sparse), for matrices too large to copy.
void exchange_to_view_factors(RowMatrix& S, const std::vector<double>& area);
void exchange_to_view_factors(SparseRowMatrix& S, const std::vector<double>& area);
// The same, returning Σ_j F_ij per row, summed in that pass.
std::vector<double> exchange_to_view_factors_summed(RowMatrix& S, const std::vector<double>& area);
std::vector<double> exchange_to_view_factors_summed(SparseRowMatrix& S, const std::vector<double>& area);

// Σ_j M_ij per row.
std::vector<double> row_sums(const RowMatrix& M);
std::vector<double> row_sums(const SparseRowMatrix& M);
// Packed (solver/packed_symmetric.h, io/packed_view_factors.h): Σ over the
// whole row from the upper triangle, in fixed blocks (the same for any
// thread count; not the bits of a sum over the mirrored dense row).
std::vector<double> row_sums(const PackedSymmetric& S);
std::vector<double> row_sums(const PackedSymmetricSingle& S);
std::vector<double> row_sums(const PackedViewFactors& F);

// Sparse: reciprocity is checked over the stored entries (and their mirrors).
Residuals residuals(const RowMatrix& F, const std::vector<double>& area);
Residuals residuals(const SparseRowMatrix& F, const std::vector<double>& area);
// The same with Σ_j F_ij already known (as the passes producing F return it).
Residuals residuals(const RowMatrix& F, const std::vector<double>& area,
                    const std::vector<double>& f_sums);
Residuals residuals(const SparseRowMatrix& F, const std::vector<double>& area,
                    const std::vector<double>& f_sums);
Residuals residuals(const PackedViewFactors& F, const std::vector<double>& area,
                    const std::vector<double>& f_sums);

// The share of each row going to the surroundings, 1 − Σ_j F_ij. Negative
// values are kept (a row summing above 1 is an error to see), except those
// within 1e-12 of zero, which are round-off and become 0.
std::vector<double> ambient_factors(const RowMatrix& F);
std::vector<double> ambient_factors(const SparseRowMatrix& F);
std::vector<double> ambient_factors(const std::vector<double>& f_sums);  // from Σ_j F_ij

// Area-weighted per surface: Σ_{i in k} A_i a_i / Σ_{i in k} A_i, the patches
// of surface k being first[k] .. first[k] + count[k] − 1.
std::vector<double> surface_ambient_factors(const std::vector<double>& ambient,
                                            const std::vector<double>& area,
                                            const std::vector<int64_t>& first,
                                            const std::vector<int64_t>& count);

// A scene declared closed whose raw row residual |1 − Σ_j F_ij| exceeds this
// somewhere is refused (an open scene, a flipped surface, a gap): the
// integration cannot be that far off, and scaling would hide the mistake.
inline double closure_refusal_threshold(double tolerance) {
  return tolerance * 100 > 1e-2 ? tolerance * 100 : 1e-2;
}

struct ClosureScaling {
  int iterations = 0;
  double max_relative_change = 0.0;  // of any non-zero entry
  bool converged = false;
};

// Finds d > 0 with Σ_j d_i S_ij d_j = A_i and replaces S by D S D: stays
// symmetric and non-negative, and its zeros stay zero. S must be symmetric
// (dense: its products read the upper triangle only).
ClosureScaling scale_to_closure(RowMatrix& S, const std::vector<double>& area);
ClosureScaling scale_to_closure(SparseRowMatrix& S, const std::vector<double>& area);
// Closure scaling and S → F in one: on return S holds F = diag(1/A) D S D
// and f_sums Σ_j F_ij. `s_sums`: Σ_j S_ij of the S passed in (row_sums), so
// that no product with S is spent on what is known, and the final check is
// read from the pass that writes F. `iterations` counts the passes over S.
ClosureScaling closure_view_factors(RowMatrix& S, const std::vector<double>& area,
                                    const std::vector<double>& s_sums, std::vector<double>& f_sums);
ClosureScaling closure_view_factors(SparseRowMatrix& S, const std::vector<double>& area,
                                    const std::vector<double>& s_sums, std::vector<double>& f_sums);
// The same for packed S, which is not turned into F: on return d holds the
// scaling with F = diag(1/A) D S D (PackedViewFactors(n, S.upper, d, A);
// a double S may have been scaled by earlier rounds, a float one never is:
// it stays as stored, rounded once) and f_sums its row sums.
ClosureScaling closure_scaling(PackedSymmetric& S, const std::vector<double>& area,
                               const std::vector<double>& s_sums, std::vector<double>& f_sums,
                               std::vector<double>& d);
ClosureScaling closure_scaling(PackedSymmetricSingle& S, const std::vector<double>& area,
                               const std::vector<double>& s_sums, std::vector<double>& f_sums,
                               std::vector<double>& d);

}  // namespace vfs
