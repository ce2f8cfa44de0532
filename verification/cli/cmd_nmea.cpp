// mpo nmea FILE [--csv]: the firmware's own NMEA parser (target/gps/) over a raw receiver
// capture, any NMEA 0183 byte stream (issue 5): a tool for engineers checking a receiver.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "target/gps/nmea_parser.hpp"

namespace mpo::cli {

namespace {

std::vector<unsigned char> read_capture(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("nmea: cannot open '" + path + "'");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("nmea: cannot read '" + path + "'");
  return bytes;
}

// hhmmss.sss, as the receiver writes it.
std::string utc_text(const mpo_fw::NmeaFix& fix) {
  if (!fix.has_utc) return "";
  const long ms = fix.utc_ms;
  char text[16];
  std::snprintf(text, sizeof text, "%02ld%02ld%02ld.%03ld", ms / 3600000, ms / 60000 % 60, ms / 1000 % 60, ms % 1000);
  return text;
}

// 1 kn = 1852 m / 3600 s exactly.
double speed_mps(const mpo_fw::NmeaFix& fix) { return fix.speed_centiknots * 0.01 * 1852.0 / 3600.0; }
double course_deg(const mpo_fw::NmeaFix& fix) { return fix.course_centideg * 0.01; }

// The sentence as text, control and non-ASCII octets as \xHH, CR LF as \r \n.
std::string printable(const mpo_fw::NmeaParser& p) {
  std::string s;
  for (unsigned i = 0; i < p.sentence_length(); ++i) {
    const unsigned c = p.sentence()[i];
    char escaped[8];
    if (c == '\r') s += "\\r";
    else if (c == '\n') s += "\\n";
    else if (c >= 0x20 && c <= 0x7E) s += static_cast<char>(c);
    else {
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      s += escaped;
    }
  }
  return s;
}

void print_fix(const mpo_fw::NmeaFix& fix, std::size_t octet, bool csv) {
  char line[160];
  if (csv) {
    std::snprintf(line, sizeof line, "%s,%d,%.3f,%.3f", utc_text(fix).c_str(), fix.valid ? 1 : 0, speed_mps(fix), course_deg(fix));
  } else {
    std::snprintf(line, sizeof line, "fix %s at octet %zu: utc %s, %s, speed %.2f kn (%.3f m/s), course %.2f deg",
                  fix.from_vtg ? "VTG" : "RMC", octet, fix.has_utc ? utc_text(fix).c_str() : "unknown",
                  fix.valid ? "valid" : "not valid", fix.speed_centiknots * 0.01, speed_mps(fix), course_deg(fix));
  }
  std::cout << line << "\n";
}

void print_counters(const mpo_fw::NmeaCounters& c) {
  std::cout << "counters: fixes RMC " << c.fixes_rmc << ", VTG " << c.fixes_vtg << "; ignored sentences " << c.ignored
            << "; garbage octets " << c.garbage_octets << "; line errors framing " << c.line_errors[mpo_fw::nmea_line_framing]
            << ", parity " << c.line_errors[mpo_fw::nmea_line_parity] << ", overrun "
            << c.line_errors[mpo_fw::nmea_line_overrun] << "\nrejected:";
  for (int r = 0; r < mpo_fw::nmea_reject_count; ++r)
    std::cout << " " << mpo_fw::nmea_reject_name(static_cast<mpo_fw::NmeaReject>(r)) << " " << c.rejected[r];
  // Both kinds are accepted; the split says whether the capture kept the receiver's CRs.
  std::cout << "\nline ends: CR LF " << c.terminated_crlf << ", LF " << c.terminated_lf << "\n";
}

void run_nmea(const std::string& path, bool csv) {
  const std::vector<unsigned char> bytes = read_capture(path);
  mpo_fw::NmeaParser parser;
  if (csv) std::cout << "utc,valid,speed_mps,course_deg\n";
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const mpo_fw::NmeaEvent e = parser.feed(bytes[i]);
    if (e == mpo_fw::nmea_event_fix) print_fix(parser.last_fix(), i, csv);
    if (e == mpo_fw::nmea_event_rejected && !csv)
      std::cout << "rejected at octet " << i << " (" << mpo_fw::nmea_reject_name(parser.last_reject()) << "): " << printable(parser)
                << "\n";
  }
  if (!csv) print_counters(parser.counters());
}

}  // namespace

void add_nmea_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("nmea", "run the firmware's NMEA parser over a raw receiver capture");
  auto path = std::make_shared<std::string>();
  auto csv = std::make_shared<bool>(false);
  cmd->add_option("file", *path, "a raw NMEA 0183 byte stream")->required();
  cmd->add_flag("--csv", *csv, "print only the accepted fixes: utc,valid,speed_mps,course_deg");
  cmd->callback([path, csv] { run_nmea(*path, *csv); });
}

}  // namespace mpo::cli
