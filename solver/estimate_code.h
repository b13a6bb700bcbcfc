#pragma once
// Error estimates stored in 16 bits: the top half of a float32, rounded
// up (bfloat16 rounded towards +∞). An estimate is an upper bound, so it
// may only grow: a stored estimate is at most 2⁻⁷ (0.8 %) above the
// computed one, never below it, with float32's range. The dense store
// keeps N²/2 of them while the matrix fills; at 2 bytes instead of 4 the
// process touches (and the kernel zeroes) N² bytes less.
#include <bit>
#include <cstdint>

namespace vfs {

using EstimateCode = uint16_t;

// The smallest code whose value is ≥ e, for e ≥ 0 (beyond float32: +∞;
// NaN stays NaN). Two round-ups, each monotone: to the float32 at or
// above e (the next float's bits are one more), then to the 16-bit code
// at or above that float.
inline EstimateCode encode_estimate(double e) {
  const float f = float(e);
  const uint32_t u = std::bit_cast<uint32_t>(f) + (double(f) < e ? 1u : 0u);
  return EstimateCode((u + 0xffffu) >> 16);
}

inline double decode_estimate(EstimateCode c) {
  return double(std::bit_cast<float>(uint32_t(c) << 16));
}

}  // namespace vfs
