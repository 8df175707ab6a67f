#include "src/batch/gathering_evaluator.h"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

namespace adrc {

struct GatheringEvaluator::Request {
  const Scenario* base;
  std::span<const ControllerConfig> configs;
  std::span<const PerturbationSample> runs;
  const BatchOptions* options;
  std::vector<std::vector<RunResult>> results;
  std::exception_ptr error;
  bool done = false;
};

class GatheringEvaluator::ClientEvaluator final : public RunEvaluator {
 public:
  ClientEvaluator(GatheringEvaluator& owner, int k) : owner_(owner), k_(k) {}

 protected:
  std::vector<std::vector<RunResult>> Evaluate(const Scenario& base,
                                               std::span<const ControllerConfig> configs,
                                               std::span<const PerturbationSample> runs,
                                               const BatchOptions& options) const override {
    Request r{&base, configs, runs, &options, {}, nullptr, false};
    return owner_.Submit(k_, &r);
  }

 private:
  GatheringEvaluator& owner_;
  int k_;
};

namespace {

// Whether requests a and b can share one batch (the header's contract).
bool SameRuns(std::span<const PerturbationSample> a, std::span<const PerturbationSample> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].index != b[i].index || a[i].seed != b[i].seed) return false;
  }
  return true;
}

bool Alone(const BatchOptions& o) { return o.progress || o.trace; }

}  // namespace

namespace {
int NonNegative(int clients) {
  if (clients < 0) throw std::invalid_argument("GatheringEvaluator: clients < 0");
  return clients;
}
}  // namespace

GatheringEvaluator::GatheringEvaluator(const RunEvaluator& inner, int clients)
    : inner_(inner),
      waiting_(static_cast<std::size_t>(NonNegative(clients)), nullptr),
      in_(static_cast<std::size_t>(clients), 1),
      active_(clients) {
  for (int k = 0; k < clients; ++k) clients_.push_back(std::make_unique<ClientEvaluator>(*this, k));
}

GatheringEvaluator::~GatheringEvaluator() = default;

const RunEvaluator& GatheringEvaluator::Client(int k) const {
  return *clients_.at(static_cast<std::size_t>(k));
}

void GatheringEvaluator::Leave(int k) {
  std::lock_guard<std::mutex> lock(mutex_);
  char& in = in_.at(static_cast<std::size_t>(k));
  if (!in) return;
  in = 0;
  --active_;
  changed_.notify_all();
}

std::vector<std::vector<RunResult>> GatheringEvaluator::Submit(int k, Request* request) {
  std::unique_lock<std::mutex> lock(mutex_);
  waiting_[static_cast<std::size_t>(k)] = request;
  changed_.notify_all();
  changed_.wait(lock, [request] { return request->done; });
  if (request->error) std::rethrow_exception(request->error);
  return std::move(request->results);
}

void GatheringEvaluator::RunGroup(const std::vector<Request*>& group) {
  const Request& first = *group.front();
  try {
    if (group.size() == 1) {
      group.front()->results = inner_.Run(*first.base, first.configs, first.runs, *first.options);
      return;
    }
    std::vector<ControllerConfig> configs;
    for (const Request* r : group)
      configs.insert(configs.end(), r->configs.begin(), r->configs.end());
    std::vector<std::vector<RunResult>> rows =
        inner_.Run(*first.base, configs, first.runs, *first.options);
    if (rows.size() != configs.size())
      throw std::logic_error("GatheringEvaluator: the inner evaluator returned another row count");
    std::size_t row = 0;
    for (Request* r : group) {
      for (std::size_t c = 0; c < r->configs.size(); ++c)
        r->results.push_back(std::move(rows[row++]));
    }
  } catch (...) {
    for (Request* r : group) r->error = std::current_exception();
  }
}

void GatheringEvaluator::Serve() {
  for (;;) {
    std::vector<Request*> pending;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] {
        int n = 0;
        for (const Request* r : waiting_) n += r != nullptr;
        return n == active_;
      });
      if (active_ == 0) return;
      for (Request*& r : waiting_) {
        if (r != nullptr) pending.push_back(r);
        r = nullptr;
      }
    }
    try {
      RunPending(pending);
    } catch (...) {  // (only an allocation failure while grouping): every client hears of it
      for (Request* r : pending) {
        if (!r->error) r->error = std::current_exception();
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    for (Request* r : pending) r->done = true;
    changed_.notify_all();
  }
}

void GatheringEvaluator::RunPending(const std::vector<Request*>& pending) {
  // Groups in client order, each one batch.
  std::vector<std::vector<Request*>> groups;
  for (Request* r : pending) {
    auto same = [r](const std::vector<Request*>& g) {
      const Request& f = *g.front();
      return !Alone(*r->options) && !Alone(*f.options) && SameRuns(r->runs, f.runs) &&
             r->options->threads == f.options->threads && r->options->lanes == f.options->lanes &&
             r->options->stop == f.options->stop;
    };
    auto it = std::find_if(groups.begin(), groups.end(), same);
    if (it == groups.end()) {
      groups.push_back({r});
    } else {
      it->push_back(r);
    }
  }
  for (const std::vector<Request*>& g : groups) {
    RunGroup(g);
    ++batches_;
    for (const Request* r : g) candidates_ += static_cast<long>(r->configs.size());
  }
}

}  // namespace adrc
