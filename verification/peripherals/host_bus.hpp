// The host side of target/hal/hal.hpp (issue 5): a bus of simulated peripherals, each
// answering the register words of its address range, and a simulated clock in microseconds
// that hal::delay_us and the firmware loop advance. The firmware runs against whichever
// bus is current (one per thread), so tests and `mpo firmware-run` build their own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mpo::sim {

class Peripheral {
 public:
  virtual ~Peripheral() = default;
  virtual std::string name() const = 0;
  // offset: the word offset from the peripheral's base address.
  virtual uint16_t read(uint32_t offset) = 0;
  virtual void write(uint32_t offset, uint16_t value, bool eallow) = 0;
  // The simulated time moved on by `us` microseconds.
  virtual void elapse_us(uint64_t us) { (void)us; }
};

// One entry of the bus's trace (issue 18: the start-up sequence checked in order): a
// register write or read with the EALLOW state it happened in, or a CPU-core operation of
// target/hal/cpu.hpp by name.
struct BusEvent {
  enum Kind { write, read, cpu };
  Kind kind;
  uint32_t address;   // write, read
  uint16_t value;     // write, read
  bool eallow;
  std::string operation;  // cpu: "disable_interrupts", "copy_ramfuncs", "run_from_ram begin", ...
};

class HostBus {
 public:
  HostBus();
  ~HostBus();
  HostBus(const HostBus&) = delete;
  HostBus& operator=(const HostBus&) = delete;

  // `p` answers [base, base + words); it must outlive the bus. Overlaps throw.
  void attach(uint32_t base, uint32_t words, Peripheral* p);

  uint16_t read(uint32_t address);
  void write(uint32_t address, uint16_t value);
  void set_eallow(bool on) { eallow_ = on; }
  bool eallow() const { return eallow_; }
  void elapse_us(uint64_t us);
  uint64_t now_us() const { return now_us_; }

  // Recording every access and CPU operation from now on (off by default: the loop's
  // millions of accesses are not kept).
  void record_trace(bool on) { recording_ = on; }
  const std::vector<BusEvent>& trace() const { return trace_; }
  void cpu_operation(const std::string& name);

  // The bus the HAL calls of this thread go to: the most recently constructed one alive.
  static HostBus& current();

 private:
  struct Mapping {
    uint32_t base, words;
    Peripheral* peripheral;
  };
  Mapping& find(uint32_t address);

  std::vector<Mapping> map_;
  bool eallow_ = false;
  uint64_t now_us_ = 0;
  bool recording_ = false;
  std::vector<BusEvent> trace_;
  HostBus* previous_ = nullptr;
};

}  // namespace mpo::sim
