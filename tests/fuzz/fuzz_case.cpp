// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: TOML case files (io::parse_case). Bytes after the first NUL, if any, are a
// --set override (key=value), so the override path is fuzzed too.
#include <cstring>
#include <string>
#include <vector>

#include <seakeep/io/case_file.hpp>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const void* nul = std::memchr(text, '\0', size);
  const std::size_t text_size = nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - text) : size;
  const std::string toml(text, text_size);
  std::vector<std::string> overrides;
  if (nul != nullptr) overrides.emplace_back(text + text_size + 1, size - text_size - 1);
  const std::string source = "fuzz.toml";
  seakeep::fuzz::expect_parse_or_located_error(
      source,
      [&] {
        const seakeep::io::Case c = seakeep::io::parse_case(toml, source, overrides);
        // What the reader promises about an accepted case.
        if (!(c.dt > 0.0) || !(c.duration >= c.dt) || c.level < 1 || c.level > 4) {
          seakeep::fuzz::contract_violation("accepted", "a case with invalid time stepping or level");
        }
      },
      [](const seakeep::Error&) { return false; });
  return 0;
}
