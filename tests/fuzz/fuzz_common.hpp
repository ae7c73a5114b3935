// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared harness of the parser fuzz targets. The contract (docs/robustness.md): every input either
// parses or throws a seakeep::Error that says where (an InputError naming the file, or for the
// checks after parsing an error naming the panel or station); any other exception is a bug and
// aborts, so libFuzzer records the input as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include <unistd.h>

#include <seakeep/core/error.hpp>

namespace seakeep::fuzz {

/// A per-process scratch file (the readers take paths); /dev/shm when there is one.
inline std::string scratch_path(const char* extension) {
  const char* dir = std::getenv("SEAKEEP_FUZZ_TMP");
  if (dir == nullptr) dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(dir) + "/seakeep_fuzz_" + std::to_string(getpid()) + extension;
}

inline void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
}

[[noreturn]] inline void contract_violation(const char* kind, const char* what) {
  std::fprintf(stderr, "fuzz contract violation: %s: %s\n", kind, what);
  std::abort();
}

/// Runs `parse`; a seakeep::InputError must name `file` (its location), any other seakeep::Error
/// must satisfy `located` (e.g. name a panel or station); every other exception aborts.
template <class Parse, class Located>
void expect_parse_or_located_error(const std::string& file, Parse&& parse, Located&& located) {
  try {
    parse();
  } catch (const InputError& e) {
    if (e.file() != file || e.line() < 0) contract_violation("InputError without the file's location", e.what());
  } catch (const Error& e) {
    if (!located(e)) contract_violation("seakeep::Error without a location", e.what());
  } catch (const std::exception& e) {
    contract_violation("exception that is not a seakeep::Error", e.what());
  } catch (...) {
    contract_violation("non-standard exception", "?");
  }
}

}  // namespace seakeep::fuzz
