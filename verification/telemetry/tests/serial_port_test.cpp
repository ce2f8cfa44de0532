// The serial port on a pseudo-terminal: the baud table, octets passed through raw (no
// CR/LF or flow-control translation), a timeout on a quiet line and a hang-up told apart.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "cli_test_support.hpp"
#include "serial_port.hpp"

namespace {

using mpo::clitest::PseudoTerminal;
using mpo::verify::PortRead;
using mpo::verify::SerialPort;

TEST(SerialPort, KnowsTheTermiosRatesOnly) {
  EXPECT_EQ(mpo::verify::termios_speed(115200), B115200);
  EXPECT_EQ(mpo::verify::termios_speed(38400), B38400);
  EXPECT_FALSE(mpo::verify::termios_speed(0));  // B0 hangs the line up
  EXPECT_FALSE(mpo::verify::termios_speed(12345));
}

TEST(SerialPort, ReadsEveryOctetRawThenTimesOutThenSeesTheHangUp) {
  PseudoTerminal pty;
  SerialPort port(pty.slave_path(), 115200);
  std::vector<uint8_t> sent;
  for (int i = 0; i < 256; ++i) sent.push_back(static_cast<uint8_t>(i));  // ^C, ^S, CR, ... included
  pty.write(sent);
  std::vector<uint8_t> got;
  while (got.size() < sent.size()) ASSERT_EQ(port.read(got, 1000), PortRead::data);
  EXPECT_EQ(got, sent);
  EXPECT_EQ(port.read(got, 20), PortRead::timeout);
  pty.cut();
  EXPECT_EQ(port.read(got, 1000), PortRead::closed);
}

TEST(SerialPort, AnUnsupportedBaudIsRefusedNamingTheDeviceAndTheBaud) {
  try {
    SerialPort port("/dev/ttyS99", 12345);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("serial port /dev/ttyS99: baud 12345 is not a rate termios supports (50, 75,", 0),
              0u)
        << e.what();
  }
}

}  // namespace
