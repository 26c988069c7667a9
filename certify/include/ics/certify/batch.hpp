// Certification of many plan files on a pool of threads, results in input order.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ics/certify/certify.hpp"

namespace ics::certify {

/// One plan's outcome.
struct BatchRecord {
  std::string file;
  std::string verdict;               ///< certified, critical, undecided, refuted, or invalid (the file could not be read)
  std::string criterion;             ///< the criterion that decided ("ics", "complete"; empty when invalid)
  std::optional<int> first_failure;  ///< the first step not proven caged
  size_t steps = 0;
  double seconds = 0.0;              ///< reading and certifying, wall clock
  std::string error;                 ///< for invalid: the one-line message
  int exit_status = 0;               ///< of `ics certify` on this plan alone: 0, 3, 1, 4, 2
};

/// Certifies every file with `threads` workers (each plan on one thread: CORE's pools and
/// MPFI's precision are thread-local). `emit` is called once per file, in input order, as soon
/// as the file and all before it are done (under a lock; keep it short).
std::vector<BatchRecord> certify_files(const std::vector<std::string>& paths, int threads,
                                       const CertifyOptions& options = {},
                                       const std::function<void(const BatchRecord&)>& emit = {});

/// The exit status of a batch: its worst record (invalid > refuted > undecided > critical > certified).
int batch_exit_status(const std::vector<BatchRecord>& records);

}  // namespace ics::certify
