// Batch certification: a pool of threads over plan files, records released in input order.
#include "ics/certify/batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"

namespace ics::certify {
namespace {
BatchRecord certify_one(const std::string& path, const CertifyOptions& options) {
  BatchRecord r;
  r.file = path;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const io::PlanSpec plan = io::load_plan(path);
    CertifyOptions quiet = options;
    quiet.progress = nullptr;
    const Report rep = certify_plan(plan, quiet);
    r.verdict = to_string(rep.verdict);
    r.criterion = kernel::to_string(rep.criterion);
    r.first_failure = rep.first_failure;
    r.steps = rep.steps.size();
    r.exit_status = exit_status(rep.verdict);
  } catch (const io::InputError& e) {
    r.verdict = "invalid";
    r.error = e.what();  // "field: problem"
    r.exit_status = 2;
  } catch (const std::exception& e) {
    r.verdict = "invalid";
    r.error = e.what();
    r.exit_status = 2;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

int severity(int exit_status) {
  switch (exit_status) {
    case 0: return 0;
    case 3: return 1;
    case 4: return 2;  // undecided: no escape proven, but no cage either
    case 1: return 3;
    default: return 4;
  }
}
}  // namespace

std::vector<BatchRecord> certify_files(const std::vector<std::string>& paths, int threads,
                                       const CertifyOptions& options,
                                       const std::function<void(const BatchRecord&)>& emit) {
  std::vector<BatchRecord> out(paths.size());
  std::vector<char> done(paths.size(), 0);
  std::atomic<size_t> next{0};
  std::mutex lock;
  size_t emitted = 0;
  auto worker = [&] {
    while (true) {
      const size_t i = next++;
      if (i >= paths.size()) return;
      BatchRecord r = certify_one(paths[i], options);
      std::lock_guard<std::mutex> g(lock);
      out[i] = std::move(r);
      done[i] = 1;
      while (emitted < paths.size() && done[emitted]) {
        if (emit) emit(out[emitted]);
        ++emitted;
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(paths.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return out;
}

int batch_exit_status(const std::vector<BatchRecord>& records) {
  int worst = 0;
  for (const auto& r : records)
    if (severity(r.exit_status) > severity(worst)) worst = r.exit_status;
  return worst;
}

}  // namespace ics::certify
