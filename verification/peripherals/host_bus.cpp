#include "peripherals/host_bus.hpp"

#include <cstdio>
#include <stdexcept>

namespace mpo::sim {

namespace {
thread_local HostBus* g_current = nullptr;

std::string hex(uint32_t address) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(address));
  return text;
}
}  // namespace

HostBus::HostBus() : previous_(g_current) { g_current = this; }
HostBus::~HostBus() { g_current = previous_; }

HostBus& HostBus::current() {
  if (!g_current) throw std::logic_error("host HAL: no simulated bus (construct an mpo::sim::HostBus first)");
  return *g_current;
}

void HostBus::attach(uint32_t base, uint32_t words, Peripheral* p) {
  for (const Mapping& m : map_)
    if (base < m.base + m.words && m.base < base + words)
      throw std::logic_error("host bus: " + p->name() + " at " + hex(base) + " overlaps " + m.peripheral->name());
  map_.push_back({base, words, p});
}

HostBus::Mapping& HostBus::find(uint32_t address) {
  for (Mapping& m : map_)
    if (address >= m.base && address < m.base + m.words) return m;
  throw std::logic_error("host bus: no simulated peripheral at " + hex(address));
}

uint16_t HostBus::read(uint32_t address) {
  Mapping& m = find(address);
  const uint16_t value = m.peripheral->read(address - m.base);
  if (recording_) trace_.push_back({BusEvent::read, address, value, eallow_, ""});
  return value;
}

void HostBus::write(uint32_t address, uint16_t value) {
  Mapping& m = find(address);
  if (recording_) trace_.push_back({BusEvent::write, address, value, eallow_, ""});
  m.peripheral->write(address - m.base, value, eallow_);
}

void HostBus::cpu_operation(const std::string& name) {
  if (recording_) trace_.push_back({BusEvent::cpu, 0, 0, eallow_, name});
}

void HostBus::elapse_us(uint64_t us) {
  now_us_ += us;
  for (Mapping& m : map_) m.peripheral->elapse_us(us);
}

}  // namespace mpo::sim
