#pragma once
// A serial port read on the host (POSIX termios): raw 8N1 at a chosen baud, polled with a
// timeout so that a caller can do periodic work while the line is quiet, and a hang-up (a
// cut cable, a USB adapter pulled, a pseudo-terminal's master closed) told apart from
// silence.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <termios.h>

namespace mpo::verify {

// The termios code of `baud`; empty when termios has no such rate.
std::optional<speed_t> termios_speed(uint32_t baud);
// The rates termios_speed knows, ascending, as "50, 75, ..." for error messages.
std::string supported_bauds();

enum class PortRead {
  data,         // octets were appended
  timeout,      // nothing within the timeout
  interrupted,  // a signal arrived (SIGINT): the caller checks its flag
  closed        // the line hung up: no more data will come
};

class SerialPort {
 public:
  // Opens `device` raw 8N1 at `baud`. Throws std::runtime_error naming the device (and the
  // baud when termios does not support it) with errno's text.
  SerialPort(const std::string& device, uint32_t baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Waits up to timeout_ms for octets and appends what is available to `octets`. Throws
  // std::runtime_error naming the device on an error other than a hang-up.
  PortRead read(std::vector<uint8_t>& octets, int timeout_ms);
  const std::string& device() const { return device_; }

 private:
  void configure(speed_t speed);
  PortRead read_available(std::vector<uint8_t>& octets);
  [[noreturn]] void fail(const std::string& what) const;

  std::string device_;
  int fd_ = -1;
};

}  // namespace mpo::verify
