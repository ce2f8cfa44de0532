#include "tuning/cross_validation.hpp"

#include <stdexcept>
#include <string>

namespace mpo::tuning {

std::vector<Fold> make_folds(size_t log_count, int k) {
  if (k < 2 || static_cast<size_t>(k) > log_count)
    throw std::invalid_argument("cross-validation needs 2 <= folds <= logs (" + std::to_string(log_count) +
                                "), got " + std::to_string(k));
  std::vector<Fold> folds(static_cast<size_t>(k));
  for (size_t i = 0; i < log_count; ++i)
    for (size_t f = 0; f < folds.size(); ++f) (i % folds.size() == f ? folds[f].validate : folds[f].tune).push_back(i);
  return folds;
}

}  // namespace mpo::tuning
