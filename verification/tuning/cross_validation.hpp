// K-fold cross-validation of a tuning (issue 6): the logs, in the order given, are dealt
// into K folds (log i into fold i mod K); each fold is scored with the tuning made on the
// other K - 1, so every log's score comes from a tuning that never saw it.
#pragma once

#include <cstddef>
#include <vector>

namespace mpo::tuning {

struct Fold {
  std::vector<size_t> tune;      // log indices tuned on
  std::vector<size_t> validate;  // log indices scored
};

// std::invalid_argument unless 2 <= k <= log_count.
std::vector<Fold> make_folds(size_t log_count, int k);

}  // namespace mpo::tuning
