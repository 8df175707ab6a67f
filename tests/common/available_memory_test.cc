// The available memory: MemAvailable parsed from a /proc/meminfo text, this machine's figure
// is positive, and byte counts print in decimal units.
#include "src/common/available_memory.h"

#include <gtest/gtest.h>

namespace adrc {
namespace {

TEST(AvailableMemory, ParsesMemAvailableInKibibytes) {
  const std::string meminfo =
      "MemTotal:       24684028 kB\nMemFree:        22610032 kB\n"
      "MemAvailable:   23783788 kB\nBuffers:          120 kB\n";
  EXPECT_EQ(ParseMemAvailable(meminfo), std::optional<std::uint64_t>(23783788ULL * 1024));
  EXPECT_FALSE(ParseMemAvailable("MemTotal: 1 kB\n").has_value());
}

TEST(AvailableMemory, ThisMachineHasSome) {
  const std::optional<AvailableMemory> m = QueryAvailableMemory();
  ASSERT_TRUE(m.has_value());
  EXPECT_GT(m->bytes, 1000000u);
  EXPECT_FALSE(m->source.empty());
}

TEST(AvailableMemory, FormatsBytesInDecimalUnits) {
  EXPECT_EQ(FormatBytes(512), "512 bytes");
  EXPECT_EQ(FormatBytes(1500), "1.50 kB");
  EXPECT_EQ(FormatBytes(830'000'000), "830 MB");
  EXPECT_EQ(FormatBytes(58'300'000'000ULL), "58.3 GB");
}

}  // namespace
}  // namespace adrc
