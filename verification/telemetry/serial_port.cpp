#include "serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mpo::verify {

namespace {

struct Rate {
  uint32_t baud;
  speed_t speed;
};

// B0 (hang up) is left out: it is not a rate. The rates above 38400 are not in POSIX.
const Rate kRates[] = {
    {50, B50},       {75, B75},       {110, B110},     {134, B134},     {150, B150},   {200, B200},
    {300, B300},     {600, B600},     {1200, B1200},   {1800, B1800},   {2400, B2400}, {4800, B4800},
    {9600, B9600},   {19200, B19200}, {38400, B38400},
#ifdef B57600
    {57600, B57600},
#endif
#ifdef B115200
    {115200, B115200},
#endif
#ifdef B230400
    {230400, B230400},
#endif
#ifdef B460800
    {460800, B460800},
#endif
#ifdef B500000
    {500000, B500000},
#endif
#ifdef B576000
    {576000, B576000},
#endif
#ifdef B921600
    {921600, B921600},
#endif
#ifdef B1000000
    {1000000, B1000000},
#endif
#ifdef B1152000
    {1152000, B1152000},
#endif
#ifdef B1500000
    {1500000, B1500000},
#endif
#ifdef B2000000
    {2000000, B2000000},
#endif
#ifdef B2500000
    {2500000, B2500000},
#endif
#ifdef B3000000
    {3000000, B3000000},
#endif
#ifdef B3500000
    {3500000, B3500000},
#endif
#ifdef B4000000
    {4000000, B4000000},
#endif
};

constexpr std::size_t kReadChunk = 4096;

}  // namespace

std::optional<speed_t> termios_speed(uint32_t baud) {
  for (const Rate& r : kRates)
    if (r.baud == baud) return r.speed;
  return std::nullopt;
}

std::string supported_bauds() {
  std::string list;
  for (const Rate& r : kRates) list += (list.empty() ? "" : ", ") + std::to_string(r.baud);
  return list;
}

SerialPort::SerialPort(const std::string& device, uint32_t baud) : device_(device) {
  const std::optional<speed_t> speed = termios_speed(baud);
  if (!speed) {
    throw std::runtime_error("serial port " + device + ": baud " + std::to_string(baud) +
                             " is not a rate termios supports (" + supported_bauds() + ")");
  }
  // O_NONBLOCK: without it the open of a port with modem control waits for carrier detect.
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail("cannot open");
  try {
    configure(*speed);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SerialPort::~SerialPort() { ::close(fd_); }

void SerialPort::configure(speed_t speed) {
  termios t{};
  if (tcgetattr(fd_, &t) != 0) fail("is not a serial port");
  cfmakeraw(&t);  // 8N1, no echo, no line editing, no CR/LF or flow-control translation
  t.c_cflag |= CLOCAL | CREAD;  // ignore modem lines, enable the receiver
  if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0) fail("cannot set the baud");
  if (tcsetattr(fd_, TCSANOW, &t) != 0) fail("cannot configure raw mode");
}

PortRead SerialPort::read(std::vector<uint8_t>& octets, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready < 0 && errno == EINTR) return PortRead::interrupted;
  if (ready < 0) fail("poll failed");
  if (ready == 0) return PortRead::timeout;
  if (p.revents & POLLNVAL) fail("poll failed");
  // POLLHUP or POLLERR: read() tells the remaining octets from the hang-up itself.
  return read_available(octets);
}

PortRead SerialPort::read_available(std::vector<uint8_t>& octets) {
  uint8_t chunk[kReadChunk];
  const ssize_t n = ::read(fd_, chunk, sizeof chunk);
  if (n > 0) {
    octets.insert(octets.end(), chunk, chunk + n);
    return PortRead::data;
  }
  if (n == 0 || errno == EIO) return PortRead::closed;  // EIO: a terminal that hung up
  if (errno == EINTR) return PortRead::interrupted;
  if (errno == EAGAIN || errno == EWOULDBLOCK) return PortRead::timeout;
  fail("read failed");
}

void SerialPort::fail(const std::string& what) const {
  throw std::runtime_error("serial port " + device_ + ": " + what + ": " + std::strerror(errno));
}

}  // namespace mpo::verify
