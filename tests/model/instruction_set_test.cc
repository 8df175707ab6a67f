// The run-time choice of instruction set (src/model/instruction_set.h): the baseline is always
// supported; Supports() agrees with the CPU flags Linux reports in /proc/cpuinfo (avx2;
// avx512f and avx512dq); DetectInstructionSet() is the best supported one; names and natural
// lane counts; RunForInstructionSet runs its body exactly once for every supported set.
#include "src/model/instruction_set.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace adrc {
namespace {

// The "flags" of the first processor in /proc/cpuinfo (empty if there is none).
std::set<std::string> CpuFlags() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::set<std::string> flags;
    for (std::string w; words >> w;) flags.insert(w);
    return flags;
  }
  return {};
}

TEST(InstructionSet, SupportsAgreesWithTheCpuFlags) {
  EXPECT_TRUE(Supports(InstructionSet::kBaseline));
  const std::set<std::string> flags = CpuFlags();
  if (flags.empty()) GTEST_SKIP() << "no /proc/cpuinfo flags";
  EXPECT_EQ(Supports(InstructionSet::kAvx2), flags.count("avx2") == 1);
  EXPECT_EQ(Supports(InstructionSet::kAvx512),
            flags.count("avx512f") == 1 && flags.count("avx512dq") == 1);
}

TEST(InstructionSet, DetectIsTheBestSupported) {
  const InstructionSet best = DetectInstructionSet();
  EXPECT_TRUE(Supports(best));
  if (Supports(InstructionSet::kAvx512)) {
    EXPECT_EQ(best, InstructionSet::kAvx512);
  } else if (Supports(InstructionSet::kAvx2)) {
    EXPECT_EQ(best, InstructionSet::kAvx2);
  } else {
    EXPECT_EQ(best, InstructionSet::kBaseline);
  }
}

TEST(InstructionSet, NamesAndNaturalLanes) {
  EXPECT_EQ(InstructionSetName(InstructionSet::kBaseline), "baseline");
  EXPECT_EQ(InstructionSetName(InstructionSet::kAvx2), "avx2");
  EXPECT_EQ(InstructionSetName(InstructionSet::kAvx512), "avx512");
  EXPECT_EQ(NaturalLanes(InstructionSet::kBaseline), 2);
  EXPECT_EQ(NaturalLanes(InstructionSet::kAvx2), 4);
  EXPECT_EQ(NaturalLanes(InstructionSet::kAvx512), 8);
}

TEST(InstructionSet, RunForInstructionSetRunsTheBodyOnce) {
  for (InstructionSet isa :
       {InstructionSet::kBaseline, InstructionSet::kAvx2, InstructionSet::kAvx512}) {
    if (!Supports(isa)) continue;
    int calls = 0;
    RunForInstructionSet(isa, [&] { ++calls; });
    EXPECT_EQ(calls, 1) << InstructionSetName(isa);
  }
}

}  // namespace
}  // namespace adrc
