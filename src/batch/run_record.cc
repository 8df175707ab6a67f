#include "src/batch/run_record.h"

namespace adrc {

namespace {

// Compares two results field by field of VisitRunRecord.
struct RecordComparer {
  const RunResult& a;
  const RunResult& b;
  bool same = true;
  void Status(std::string_view, auto get) { same = same && get(a) == get(b); }
  void Reason(std::string_view, auto get, auto recorded, const auto&, auto) {
    if (recorded(a) && get(a) != get(b)) same = false;
  }
  void Count(std::string_view, auto get) { same = same && get(a) == get(b); }
  void Array(std::string_view, auto get) {
    for (std::size_t i = 0; i < kRecordArraySize; ++i) {
      if (!(get(a, i) == get(b, i))) same = false;
    }
  }
  void Number(std::string_view, auto get) {
    if (!(get(a) == get(b))) same = false;
  }
};

}  // namespace

bool SameRecord(const RunResult& a, const RunResult& b) {
  RecordComparer compare{a, b};
  VisitRunRecord(compare);
  return compare.same;
}

}  // namespace adrc
