// SPDX-License-Identifier: Apache-2.0
#include <seakeep/core/state_archive.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <unistd.h>

namespace seakeep {

namespace {
// Tags before each value, so that a reader out of step with the writer fails at the first value.
enum Tag : char { tag_section = 'S', tag_int = 'I', tag_double = 'D', tag_string = 'T', tag_matrix = 'M',
                  tag_matrix_single = 'F', tag_doubles = 'V' };
}  // namespace

void StateWriter::raw(const void* data, std::size_t size) {
  bytes_.append(static_cast<const char*>(data), size);
}

void StateWriter::section(std::string_view name) {
  bytes_.push_back(tag_section);
  const auto n = static_cast<std::int64_t>(name.size());
  raw(&n, sizeof n);
  raw(name.data(), name.size());
}

void StateWriter::put(std::int64_t value) {
  bytes_.push_back(tag_int);
  raw(&value, sizeof value);
}

void StateWriter::put(double value) {
  bytes_.push_back(tag_double);
  raw(&value, sizeof value);
}

void StateWriter::put(std::string_view text) {
  bytes_.push_back(tag_string);
  const auto n = static_cast<std::int64_t>(text.size());
  raw(&n, sizeof n);
  raw(text.data(), text.size());
}

void StateWriter::put(const Eigen::Ref<const Eigen::MatrixXd>& matrix) {
  bytes_.push_back(tag_matrix);
  const std::int64_t shape[2] = {matrix.rows(), matrix.cols()};
  raw(shape, sizeof shape);
  for (Index j = 0; j < matrix.cols(); ++j) {
    for (Index i = 0; i < matrix.rows(); ++i) {
      const double v = matrix(i, j);
      raw(&v, sizeof v);
    }
  }
}

void StateWriter::put(const Eigen::Ref<const Eigen::MatrixXf>& matrix) {
  bytes_.push_back(tag_matrix_single);
  const std::int64_t shape[2] = {matrix.rows(), matrix.cols()};
  raw(shape, sizeof shape);
  for (Index j = 0; j < matrix.cols(); ++j) {
    for (Index i = 0; i < matrix.rows(); ++i) {
      const float v = matrix(i, j);
      raw(&v, sizeof v);
    }
  }
}

void StateWriter::put(const std::vector<double>& values) {
  bytes_.push_back(tag_doubles);
  const auto n = static_cast<std::int64_t>(values.size());
  raw(&n, sizeof n);
  if (!values.empty()) raw(values.data(), values.size() * sizeof(double));
}

void StateWriter::put(const std::vector<Vec6>& values) {
  Eigen::MatrixXd m(6, static_cast<Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) m.col(static_cast<Index>(i)) = values[i];
  put(m);
}

StateReader::StateReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

void StateReader::raw(void* data, std::size_t size) {
  if (bytes_.size() - position_ < size) {
    throw CheckpointError(fmt::format("{}: the checkpoint is truncated ({} bytes, read past byte {}); it cannot be "
                                      "resumed: run without --resume",
                                      what_, bytes_.size(), position_));
  }
  std::memcpy(data, bytes_.data() + position_, size);
  position_ += size;
}

namespace {
const char* tag_name(char t) {
  switch (t) {
    case tag_section: return "a section";
    case tag_int: return "an integer";
    case tag_double: return "a number";
    case tag_string: return "a string";
    case tag_matrix: return "a matrix";
    case tag_matrix_single: return "a single-precision matrix";
    case tag_doubles: return "a list of numbers";
    default: return "an unknown value";
  }
}
}  // namespace

#define SEAKEEP_READ_TAG(expected)                                                                             \
  do {                                                                                                         \
    char tag = 0;                                                                                              \
    raw(&tag, 1);                                                                                              \
    if (tag != (expected)) {                                                                                   \
      throw CheckpointError(fmt::format("{}: the checkpoint holds {} at byte {} where {} was expected (a file " \
                                        "of another seakeep version or not a checkpoint)",                     \
                                        what_, tag_name(tag), position_ - 1, tag_name(expected)));             \
    }                                                                                                          \
  } while (false)

void StateReader::section(std::string_view name) {
  SEAKEEP_READ_TAG(tag_section);
  std::int64_t n = 0;
  raw(&n, sizeof n);
  if (n < 0 || static_cast<std::size_t>(n) > bytes_.size() - position_) {
    throw CheckpointError(fmt::format("{}: a section name of {} bytes at byte {}: not a seakeep checkpoint", what_, n,
                                      position_));
  }
  std::string found(static_cast<std::size_t>(n), '\0');
  raw(found.data(), found.size());
  if (found != name) {
    throw CheckpointError(fmt::format("{}: the checkpoint has section '{}' where '{}' was expected (another seakeep "
                                      "version or force level)",
                                      what_, found, name));
  }
}

std::int64_t StateReader::get_int() {
  SEAKEEP_READ_TAG(tag_int);
  std::int64_t v = 0;
  raw(&v, sizeof v);
  return v;
}

double StateReader::get_double() {
  SEAKEEP_READ_TAG(tag_double);
  double v = 0;
  raw(&v, sizeof v);
  return v;
}

std::string StateReader::get_string() {
  SEAKEEP_READ_TAG(tag_string);
  std::int64_t n = 0;
  raw(&n, sizeof n);
  if (n < 0 || static_cast<std::size_t>(n) > bytes_.size() - position_) {
    throw CheckpointError(fmt::format("{}: a string of {} bytes at byte {}: the checkpoint is truncated or damaged", what_, n, position_));
  }
  std::string s(static_cast<std::size_t>(n), '\0');
  raw(s.data(), s.size());
  return s;
}

Eigen::MatrixXd StateReader::get_matrix() {
  SEAKEEP_READ_TAG(tag_matrix);
  std::int64_t shape[2] = {0, 0};
  raw(shape, sizeof shape);
  if (shape[0] < 0 || shape[1] < 0 ||
      (shape[0] > 0 && static_cast<std::size_t>(shape[1]) > (bytes_.size() - position_) / 8 / static_cast<std::size_t>(shape[0]))) {
    throw CheckpointError(fmt::format("{}: a {} × {} matrix at byte {}: the checkpoint is truncated or damaged", what_,
                                      shape[0], shape[1], position_));
  }
  Eigen::MatrixXd m(shape[0], shape[1]);
  if (m.size() > 0) raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
  return m;
}

Eigen::MatrixXf StateReader::get_matrix_single() {
  SEAKEEP_READ_TAG(tag_matrix_single);
  std::int64_t shape[2] = {0, 0};
  raw(shape, sizeof shape);
  if (shape[0] < 0 || shape[1] < 0 ||
      (shape[0] > 0 && static_cast<std::size_t>(shape[1]) > (bytes_.size() - position_) / 4 / static_cast<std::size_t>(shape[0]))) {
    throw CheckpointError(fmt::format("{}: a {} × {} matrix at byte {}: the checkpoint is truncated or damaged", what_,
                                      shape[0], shape[1], position_));
  }
  Eigen::MatrixXf m(shape[0], shape[1]);
  if (m.size() > 0) raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
  return m;
}

std::vector<double> StateReader::get_doubles() {
  SEAKEEP_READ_TAG(tag_doubles);
  std::int64_t n = 0;
  raw(&n, sizeof n);
  if (n < 0 || static_cast<std::size_t>(n) > (bytes_.size() - position_) / sizeof(double)) {
    throw CheckpointError(fmt::format("{}: a list of {} numbers at byte {}: the checkpoint is truncated or damaged",
                                      what_, n, position_));
  }
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) raw(v.data(), v.size() * sizeof(double));
  return v;
}

void StateReader::expect(std::string_view name, std::int64_t expected) {
  const std::int64_t found = get_int();
  if (found != expected) {
    throw CheckpointError(fmt::format("{}: the checkpoint was written for {} = {}, this run has {} = {}: it belongs to "
                                      "another run",
                                      what_, name, found, name, expected));
  }
}

void StateReader::expect(std::string_view name, double expected) {
  const double found = get_double();
  if (std::memcmp(&found, &expected, sizeof found) != 0) {
    throw CheckpointError(fmt::format("{}: the checkpoint was written for {} = {}, this run has {} = {}: it belongs to "
                                      "another run",
                                      what_, name, found, name, expected));
  }
}

Eigen::MatrixXd StateReader::get_matrix(std::string_view name, Index rows, Index cols) {
  Eigen::MatrixXd m = get_matrix();
  if (m.rows() != rows || m.cols() != cols) {
    throw CheckpointError(fmt::format("{}: {} in the checkpoint is {} × {}, this run needs {} × {}: it belongs to "
                                      "another run (mesh or length)",
                                      what_, name, m.rows(), m.cols(), rows, cols));
  }
  return m;
}

std::vector<Vec6> StateReader::get_vec6s(std::string_view name) {
  const Eigen::MatrixXd m = get_matrix();
  if (m.rows() != 6 && m.cols() > 0) throw CheckpointError(fmt::format("{}: {} has {} rows, expected 6", what_, name, m.rows()));
  std::vector<Vec6> values(static_cast<std::size_t>(m.cols()));
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = m.col(static_cast<Index>(i));
  return values;
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw Error(fmt::format("cannot write {}: {}", tmp, std::strerror(errno)));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0 &&
                       ::fsync(fileno(f)) == 0;
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    std::remove(tmp.c_str());
    throw Error(fmt::format("cannot write {}: {}", tmp, std::strerror(saved)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(fmt::format("cannot rename {} to {}: {}", tmp, path, ec.message()));
}

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::uint64_t fingerprint(std::string_view text, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace seakeep
