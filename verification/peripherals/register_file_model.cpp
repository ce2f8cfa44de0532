#include "peripherals/register_file_model.hpp"

namespace mpo::sim {

RegisterFileModel::RegisterFileModel(std::string name, uint32_t words, uint32_t protected_from)
    : name_(std::move(name)), words_(words, 0), protected_from_(protected_from) {}

void RegisterFileModel::write(uint32_t offset, uint16_t value, bool eallow) {
  if (offset >= protected_from_ && !eallow) {
    ++unprotected_writes_;
    return;
  }
  words_.at(offset) = value;
}

}  // namespace mpo::sim
