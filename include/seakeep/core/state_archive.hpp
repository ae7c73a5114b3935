// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The binary state of a run for checkpoint and restart: each layer writes its own state into named
/// sections of one archive (StateWriter) and reads it back in the same order (StateReader); the
/// driver stores the archive atomically (write_file_atomically). Values are raw native-endian bytes
/// (a checkpoint is read back on the machine that wrote it; the file header records the byte order),
/// so a restored double is bit for bit the one saved.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include <seakeep/core/error.hpp>
#include <seakeep/core/types.hpp>

namespace seakeep {

/// A checkpoint that cannot be used: truncated, another format, another case or version, or a
/// state that does not fit the run being resumed. The message says which and what was expected.
class CheckpointError : public Error {
 public:
  using Error::Error;
};

/// Appends typed values to an in-memory archive.
class StateWriter {
 public:
  /// Starts a named section (checked by StateReader::section, so a reader out of step fails loudly).
  void section(std::string_view name);
  void put(std::int64_t value);                                ///< an integer (counts, steps, enums)
  void put(double value);                                      ///< a number, bit for bit
  void put(std::string_view text);                             ///< a string (names, nested archives)
  void put(const Eigen::Ref<const Eigen::MatrixXd>& matrix);  ///< a matrix or vector with its shape
  void put(const Eigen::Ref<const Eigen::MatrixXf>& matrix);  ///< a single-precision matrix with its shape
  void put(const std::vector<double>& values);                ///< a list of numbers
  void put(const std::vector<Vec6>& values);                  ///< a list of 6-vectors (a 6 × n matrix)
  /// The archive so far.
  [[nodiscard]] const std::string& bytes() const noexcept { return bytes_; }

 private:
  void raw(const void* data, std::size_t size);
  std::string bytes_;
};

/// Reads an archive written by StateWriter; every read checks the remaining length and throws
/// CheckpointError naming `what` (e.g. the file) when the archive is short or out of step.
class StateReader {
 public:
  /// Reads `bytes` (kept by reference: they must outlive the reader); `what` names it in messages.
  StateReader(std::string_view bytes, std::string what);
  /// Reads a section marker and checks its name.
  void section(std::string_view name);
  std::int64_t get_int();                 ///< the next integer
  double get_double();                    ///< the next number
  std::string get_string();               ///< the next string
  Eigen::MatrixXd get_matrix();           ///< the next matrix, any shape
  Eigen::MatrixXf get_matrix_single();    ///< the next single-precision matrix
  std::vector<double> get_doubles();      ///< the next list of numbers
  /// The next list of 6-vectors (put(const std::vector<Vec6>&)); `name` in the message of a matrix
  /// that is not 6 × n.
  std::vector<Vec6> get_vec6s(std::string_view name);
  /// Reads an integer and checks it equals `expected` (`name` and both values in the message).
  void expect(std::string_view name, std::int64_t expected);
  /// Reads a double and checks it equals `expected` bit for bit.
  void expect(std::string_view name, double expected);
  /// Reads a matrix and checks its shape.
  Eigen::MatrixXd get_matrix(std::string_view name, Index rows, Index cols);
  /// Whether every byte has been read (a longer archive is another version's).
  [[nodiscard]] bool at_end() const noexcept { return position_ == bytes_.size(); }
  /// The name given to the constructor, for messages.
  [[nodiscard]] const std::string& what() const noexcept { return what_; }

 private:
  void raw(void* data, std::size_t size);
  std::string_view bytes_;
  std::size_t position_ = 0;
  std::string what_;
};

/// Writes `bytes` to `path` through `path.tmp` (written, flushed to disk, then renamed over `path`), so a
/// reader, or a run killed half-way through the write, never sees half a file.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// The whole content of a file (CheckpointError naming it when it cannot be read).
std::string read_file_bytes(const std::string& path);

/// 64-bit FNV-1a hash of `text` (a fingerprint, not a cryptographic hash).
std::uint64_t fingerprint(std::string_view text, std::uint64_t seed = 14695981039346656037ull);

}  // namespace seakeep
