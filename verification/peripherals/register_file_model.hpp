// Peripheral frames that only hold what is written (issue 18): the PIE's control registers
// and vector table, the flash wait-state registers, GPIO control and data. The start-up
// test reads back what the firmware left there and, from the bus's trace, in which order
// and under which EALLOW state it was written. Words written without EALLOW where the frame
// is protected are dropped and counted, as the chip ignores them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "peripherals/host_bus.hpp"

namespace mpo::sim {

class RegisterFileModel : public Peripheral {
 public:
  // `protected_from`: the first offset of the EALLOW-protected part (words past the end:
  // none protected).
  RegisterFileModel(std::string name, uint32_t words, uint32_t protected_from);
  std::string name() const override { return name_; }
  uint16_t read(uint32_t offset) override { return words_.at(offset); }
  void write(uint32_t offset, uint16_t value, bool eallow) override;

  uint16_t word(uint32_t offset) const { return words_.at(offset); }
  uint64_t unprotected_writes() const { return unprotected_writes_; }

 private:
  std::string name_;
  std::vector<uint16_t> words_;
  uint32_t protected_from_;
  uint64_t unprotected_writes_ = 0;
};

}  // namespace mpo::sim
