/* firmware_host_driver.cpp (C++03): firmware_core.hpp over a capture file, records on
 * stdout. Usage: firmware_host_driver CAPTURE */
#include <stdio.h>

#include "firmware_core.hpp"

namespace {

class FileSource {
 public:
  explicit FileSource(FILE* f) : f_(f) {}
  bool next(uint16_t* octet) {
    const int c = fgetc(f_);
    if (c == EOF) return false;
    *octet = static_cast<uint16_t>(c);
    return true;
  }

 private:
  FILE* f_;
};

struct StdoutSink {
  void begin() {}
  void put(char c) { putchar(c); }
  void end() { putchar('\n'); }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: firmware_host_driver CAPTURE\n");
    return 2;
  }
  FILE* f = fopen(argv[1], "rb");
  if (!f) {
    fprintf(stderr, "firmware_host_driver: cannot open %s\n", argv[1]);
    return 1;
  }
  FileSource source(f);
  StdoutSink sink;
  mpo_cross::run_firmware_core(source, sink);
  fclose(f);
  return 0;
}
