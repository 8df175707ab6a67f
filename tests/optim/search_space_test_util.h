#pragma once
// Shared by the search-space and tune-diagnostics tests: one search dimension, shared by all
// channels, with its bounds and scale.

#include "optim/tuner/search_space.h"

namespace adrc::search_space_test {

inline SearchDimension Dimension(const char* parameter, double lower, double upper, bool log) {
  SearchDimension d;
  d.parameter = parameter;
  d.lower = lower;
  d.upper = upper;
  d.log_scale = log;
  return d;
}

}  // namespace adrc::search_space_test
