// The F28335 image's linker command file against the ABI and the chip (issue 18): it must
// place every section the EABI (the ABI toolchain-cl2000.cmake selects) emits and none of
// COFF's names, place the project's own sections where the boot ROM and the start-up need
// them, and its memories must lie where the F28335's memory map has them, without overlaps
// (the C28x's program and data pages are one physical space for M and L SARAM). The map is
// written here from ../shared/specs/f28335-bringup.md sections 1 and 3, and the test checks
// that the fact sheet still states each number it relies on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string source(const std::string& relative) { return read_file(std::string(MPO_SOURCE_DIR) + "/" + relative); }

std::string without_comments(std::string text) {
  for (std::size_t at = text.find("/*"); at != std::string::npos; at = text.find("/*", at)) {
    const std::size_t end = text.find("*/", at);
    text.erase(at, end == std::string::npos ? std::string::npos : end + 2 - at);
  }
  return text;
}

// The block after `keyword` between its braces.
std::string block(const std::string& text, const std::string& keyword) {
  const std::size_t at = text.find(keyword);
  const std::size_t open = text.find('{', at), close = text.find('}', open);
  if (at == std::string::npos || open == std::string::npos || close == std::string::npos) return "";
  return text.substr(open + 1, close - open - 1);
}

struct Memory {
  int page;
  unsigned long origin, length;
};

std::map<std::string, Memory> memories(const std::string& cmd) {
  std::map<std::string, Memory> out;
  std::istringstream in(block(cmd, "MEMORY"));
  const std::regex page_re(R"(^\s*PAGE\s+(\d+)\s*:)");
  const std::regex range_re(R"(^\s*(\w+)\s*:\s*origin\s*=\s*(0x[0-9A-Fa-f]+)\s*,\s*length\s*=\s*(0x[0-9A-Fa-f]+))");
  int page = -1;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, page_re)) page = std::stoi(m[1]);
    if (std::regex_search(line, m, range_re))
      out[m[1]] = Memory{page, std::stoul(m[2], nullptr, 16), std::stoul(m[3], nullptr, 16)};
  }
  return out;
}

// Section name -> the text of its placement ("> FLASHA, PAGE = 0", "LOAD = ..., RUN = ...").
std::map<std::string, std::string> placements(const std::string& cmd) {
  std::map<std::string, std::string> out;
  std::istringstream in(block(cmd, "SECTIONS"));
  const std::regex section_re(R"(^\s*([.\w]+)\s*:\s*(.*)$)");
  std::smatch m;
  std::string last;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, section_re)) {
      last = m[1];
      out[last] = m[2];
    } else if (!last.empty()) {
      out[last] += " " + line;  // a placement continued on the next line
    }
  }
  return out;
}

const std::string kCmd = "target/f28335/F28335.cmd";

TEST(LinkerCommandFile, TheToolchainSelectsTheEabi) {
  const std::string toolchain = source("target/f28335/toolchain-cl2000.cmake");
  ASSERT_FALSE(toolchain.empty());
  EXPECT_NE(toolchain.find("--abi=eabi"), std::string::npos);
  EXPECT_EQ(toolchain.find("--abi=coffabi"), std::string::npos);
}

// SPRACZ7 Table 3-1 (f28335-bringup 1): the EABI's names, and COFF's that it renames.
TEST(LinkerCommandFile, EverySectionTheEabiEmitsIsPlacedAndNoCoffName) {
  const auto placed = placements(without_comments(source(kCmd)));
  ASSERT_FALSE(placed.empty());
  for (const char* eabi : {".text", ".cinit", ".const", ".bss", ".data", ".init_array", ".sysmem", ".stack", ".switch"})
    EXPECT_EQ(placed.count(eabi), 1u) << eabi << " is emitted under the EABI and has no placement";
  for (const char* coff : {".econst", ".ebss", ".pinit", ".esysmem", ".cio"})
    EXPECT_EQ(placed.count(coff), 0u) << coff << " is a COFF name: the EABI never emits it";
  // Initialised and uninitialised data in RAM, code and constants in flash.
  for (const char* ram : {".bss", ".data", ".sysmem", ".stack"})
    EXPECT_NE(placed.at(ram).find("RAM"), std::string::npos) << ram << ": " << placed.at(ram);
  for (const char* flash : {".text", ".cinit", ".const", ".init_array", ".switch"})
    EXPECT_NE(placed.at(flash).find("FLASH"), std::string::npos) << flash << ": " << placed.at(flash);
}

TEST(LinkerCommandFile, TheProjectsSectionsAreDefinedWherePlacedAndUsed) {
  const auto placed = placements(without_comments(source(kCmd)));
  // The boot ROM's branch target, and the file that fills it.
  ASSERT_EQ(placed.count("codestart"), 1u);
  EXPECT_NE(placed.at("codestart").find("BEGIN"), std::string::npos);
  EXPECT_NE(source("target/f28335/code_start.asm").find(".sect   \"codestart\""), std::string::npos);
  // ramfuncs loads in flash, runs in L0-L3, with the symbols the copy reads.
  ASSERT_EQ(placed.count("ramfuncs"), 1u);
  const std::string& ramfuncs = placed.at("ramfuncs");
  EXPECT_NE(ramfuncs.find("LOAD = FLASHA"), std::string::npos) << ramfuncs;
  EXPECT_NE(ramfuncs.find("RUN = RAML0L3"), std::string::npos) << ramfuncs;
  const std::string hal = source("target/f28335/hal_f28335.cpp");
  for (const char* symbol : {"RamfuncsLoadStart", "RamfuncsLoadEnd", "RamfuncsRunStart"}) {
    EXPECT_NE(ramfuncs.find(symbol), std::string::npos) << symbol;
    EXPECT_NE(hal.find(symbol), std::string::npos) << symbol << " is not what the copy reads";
  }
  EXPECT_NE(source("target/startup/device_init.cpp").find("#pragma CODE_SECTION(\"ramfuncs\")"), std::string::npos);
  // The heap is empty (the firmware allocates nothing); the stack fits its memory, below
  // 0x10000 (the C28x's SP is 16 bits); its size is checked against the measured need by
  // cross_firmware_stack.
  const std::string cmd = without_comments(source(kCmd));
  EXPECT_NE(cmd.find("-heap 0x0"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(cmd, m, std::regex(R"(-stack\s+(0x[0-9A-Fa-f]+))")));
  const unsigned long stack = std::stoul(m[1], nullptr, 16);
  const auto memory = memories(cmd);
  std::smatch where;
  ASSERT_TRUE(std::regex_search(placed.at(".stack"), where, std::regex(R"(>\s*(\w+))")));
  const Memory& stack_memory = memory.at(where[1]);
  EXPECT_EQ(stack_memory.page, 1);
  EXPECT_LE(stack, stack_memory.length) << "the stack does not fit " << where[1];
  EXPECT_LE(stack_memory.origin + stack_memory.length, 0x10000UL) << "the stack must lie below 0x10000";
}

// The F28335's memory map (f28335-bringup 1 and 3): each memory of the linker file inside
// its region, the boot ROM's fixed words exactly where it reads them, and no two memories
// sharing a word.
TEST(LinkerCommandFile, MemoriesMatchTheF28335MemoryMap) {
  const auto memory = memories(without_comments(source(kCmd)));
  ASSERT_FALSE(memory.empty());
  struct Region {
    const char* memory;
    int page;
    unsigned long from, to;  // [from, to) the memory must lie in
    bool exact;              // the memory must be the whole region
  };
  const std::vector<Region> map = {
      {"RAML0L3", 0, 0x8000, 0xC000, false},     // L0-L3 at 0x8000, 0x9000, 0xA000, 0xB000, 4K each
      {"FLASHHB", 0, 0x300000, 0x340000, false}, // flash sectors H..A, 0x300000-0x33FFFF
      {"FLASHA", 0, 0x300000, 0x33FF80, false},  // ... below the CSM's reserved words
      {"CSM_RSVD", 0, 0x33FF80, 0x33FFF6, true}, // 0x33FF80-F5: zero when the CSM is used
      {"BEGIN", 0, 0x33FFF6, 0x33FFF8, true},    // the boot-to-flash branch, two words
      {"CSM_PWL", 0, 0x33FFF8, 0x340000, true},  // the password, 0x33FFF8-FFFF
      {"RESET", 0, 0x3FFFC0, 0x3FFFC2, true},    // the reset vector
      {"BOOT_RSVD", 1, 0x0000, 0x0050, true},    // the boot ROM's stack, 0x0000-0x004F
      {"RAMM0M1", 1, 0x0050, 0x0800, false},     // M0 0x0000 and M1 0x0400, 1K each
      {"RAML4", 1, 0xC000, 0x10000, false},      // L4-L7 0xC000-0xFFFF: the stack in L4,
      {"RAML5L7", 1, 0xC000, 0x10000, false}};   // the data in L5-L7
  for (const Region& r : map) {
    ASSERT_EQ(memory.count(r.memory), 1u) << r.memory;
    const Memory& m = memory.at(r.memory);
    EXPECT_EQ(m.page, r.page) << r.memory;
    EXPECT_GE(m.origin, r.from) << r.memory;
    EXPECT_LE(m.origin + m.length, r.to) << r.memory;
    if (r.exact) {
      EXPECT_EQ(m.length, r.to - r.from) << r.memory;
    }
  }
  EXPECT_EQ(memory.size(), map.size()) << "a memory the map above does not place";
  for (auto a = memory.begin(); a != memory.end(); ++a)
    for (auto b = std::next(a); b != memory.end(); ++b)
      EXPECT_TRUE(a->second.origin + a->second.length <= b->second.origin ||
                  b->second.origin + b->second.length <= a->second.origin)
          << a->first << " overlaps " << b->first;
}

// The numbers above are the fact sheet's: if it changes, this test says so.
TEST(LinkerCommandFile, TheFactSheetStillStatesTheMap) {
  const std::string specs = read_file(std::string(MPO_SHARED_SPECS_DIR) + "/f28335-bringup.md");
  if (specs.empty()) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") {
      FAIL() << MPO_SHARED_SPECS_DIR << "/f28335-bringup.md is missing in CI";
    }
    GTEST_SKIP() << "../shared/specs is not beside the project";
  }
  for (const char* fact : {"0x33FFF6", "0x33FF80-F5", "0x33FFF8-FFFF", "M0 0x0000", "0x0000-0x004F", "M1 0x0400 (1K)",
                           "L0-L3 at 0x8000, 0x9000, 0xA000, 0xB000 (4K each)", "L4-L7 0xC000-0xFFFF",
                           "0x300000-0x33FFFF", "reset vector 0x3FFFC0", "`.pinit` ->\n  `.init_array`",
                           "`.econst` -> `.const`, `.ebss` -> `.bss`, new `.data`"})
    EXPECT_NE(specs.find(fact), std::string::npos) << "the fact sheet no longer says: " << fact;
}

}  // namespace
