#include "peripherals/nmea_writer.hpp"

#include <cmath>
#include <cstdio>

namespace mpo::sim {

std::string rmc_sentence(const GpsFixCounts& fix, double time_s) {
  const long centis = std::lround(std::fmod(time_s, 86400.0) * 100.0);
  char body[96];
  std::snprintf(body, sizeof body, "GPRMC,%02ld%02ld%02ld.%02ld,%c,,,,,%ld.%02ld,%ld.%02ld,010100,,,%c", centis / 360000,
                centis / 6000 % 60, centis / 100 % 60, centis % 100, fix.valid ? 'A' : 'V',
                static_cast<long>(fix.speed_centiknots / 100), static_cast<long>(fix.speed_centiknots % 100),
                static_cast<long>(fix.course_centideg / 100), static_cast<long>(fix.course_centideg % 100),
                fix.valid ? 'A' : 'N');
  unsigned x = 0;
  for (const char* c = body; *c; ++c) x ^= static_cast<unsigned char>(*c);
  char sentence[112];
  std::snprintf(sentence, sizeof sentence, "$%s*%02X\r\n", body, x);
  return sentence;
}

}  // namespace mpo::sim
