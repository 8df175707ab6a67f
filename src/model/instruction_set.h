#pragma once
// Run-time choice of the instruction set for the lane kernels (Lanes<K>, simd_lanes.h), so one
// binary built for baseline x86-64 runs everywhere and uses AVX2 or AVX-512 where the CPU has
// them.
//
// RunForInstructionSet(isa, body) calls body() from one of three entry points, each
// [[gnu::flatten]] (everything body calls is inlined into it) and compiled for its target:
//   kAvx512    "avx512f,avx512dq"  (zmm: 8 lanes per instruction; the CPU must have VL as
//              well, for the 4-lane RK4 step's "avx512f,avx512dq,avx512vl" entry point)
//   kAvx2      "avx2"              (ymm: 4 lanes)
//   kBaseline  x86-64 (SSE2)       (xmm: 2 lanes)
// The inlined copies are private to the entry point, so no function compiled for AVX is ever
// called on a CPU without it. No FMA is enabled (-ffp-contract=off in any case): every
// instruction set gives the same bits.

#include <string_view>

namespace adrc {

enum class InstructionSet { kBaseline, kAvx2, kAvx512 };

/// The best instruction set this CPU (and its operating system) supports.
InstructionSet DetectInstructionSet();
/// DetectInstructionSet(), detected once per process.
InstructionSet ThisCpuInstructionSet();
/// True if this CPU can run kernels compiled for `isa`.
bool Supports(InstructionSet isa);
/// "baseline", "avx2", "avx512".
std::string_view InstructionSetName(InstructionSet isa);
/// The lanes per kernel that suit `isa`: 8 for AVX-512, 4 for AVX2, 2 for the baseline.
int NaturalLanes(InstructionSet isa);

namespace instruction_set_detail {

template <typename Body>
[[gnu::flatten, gnu::target("avx512f,avx512dq")]] void RunAvx512(const Body& body) {
  body();
}
/// The AVX-512 entry point with AVX-512VL as well (32 ymm registers for 4-lane kernels), for a
/// kernel whose bits it has been checked to keep: GCC 12 with VL fused a·b − c·d into
/// vfmaddsub in the nominal point's kernel despite -ffp-contract=off (docs/speed.md), so it is
/// not the default. Supports(kAvx512) requires VL.
template <typename Body>
[[gnu::flatten, gnu::target("avx512f,avx512dq,avx512vl")]] void RunAvx512Vl(const Body& body) {
  body();
}
template <typename Body>
[[gnu::flatten, gnu::target("avx2")]] void RunAvx2(const Body& body) {
  body();
}
template <typename Body>
[[gnu::flatten]] void RunBaseline(const Body& body) {
  body();
}

}  // namespace instruction_set_detail

/// body() compiled for `isa`, which the CPU must support (Supports(isa)).
template <typename Body>
void RunForInstructionSet(InstructionSet isa, const Body& body) {
  switch (isa) {
    case InstructionSet::kAvx512:
      instruction_set_detail::RunAvx512(body);
      return;
    case InstructionSet::kAvx2:
      instruction_set_detail::RunAvx2(body);
      return;
    case InstructionSet::kBaseline:
      break;
  }
  instruction_set_detail::RunBaseline(body);
}

}  // namespace adrc
