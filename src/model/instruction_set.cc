#include "src/model/instruction_set.h"

namespace adrc {

bool Supports(InstructionSet isa) {
  // libgcc's CPU model also checks that the operating system saves the AVX / AVX-512 state.
  switch (isa) {
    case InstructionSet::kAvx512:
      // VL too: the 4-lane RK4 step has an AVX-512VL entry point (src/sim/plant_lanes.cc).
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl");
    case InstructionSet::kAvx2:
      return __builtin_cpu_supports("avx2");
    case InstructionSet::kBaseline:
      return true;
  }
  return false;
}

InstructionSet DetectInstructionSet() {
  __builtin_cpu_init();  // also when called from a static initializer before libgcc's
  if (Supports(InstructionSet::kAvx512)) return InstructionSet::kAvx512;
  if (Supports(InstructionSet::kAvx2)) return InstructionSet::kAvx2;
  return InstructionSet::kBaseline;
}

InstructionSet ThisCpuInstructionSet() {
  static const InstructionSet isa = DetectInstructionSet();
  return isa;
}

std::string_view InstructionSetName(InstructionSet isa) {
  switch (isa) {
    case InstructionSet::kAvx512:
      return "avx512";
    case InstructionSet::kAvx2:
      return "avx2";
    case InstructionSet::kBaseline:
      return "baseline";
  }
  return "unknown";
}

int NaturalLanes(InstructionSet isa) {
  switch (isa) {
    case InstructionSet::kAvx512:
      return 8;
    case InstructionSet::kAvx2:
      return 4;
    case InstructionSet::kBaseline:
      return 2;
  }
  return 2;
}

}  // namespace adrc
