// Checkpoint/restart (DESIGN §3): a binary archive of named sections, written atomically
// (temp file, fsync, rename) so a crash never leaves a half-written "latest". A restarted run
// reads exactly the bytes it wrote, so it continues bit-for-bit.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace pfdem {

// Types stored byte for byte: trivially copyable ones and plain aggregates of them such as
// Eigen fixed-size vectors (standard layout, no pointers).
template <typename T>
inline constexpr bool is_plain_data_v = std::is_trivially_copyable_v<T> || std::is_standard_layout_v<T>;

class CheckpointWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(is_plain_data_v<T>);
    append(&value, sizeof(T));
  }
  template <typename T, typename Allocator>
  void put_vector(const std::vector<T, Allocator>& v) {
    static_assert(is_plain_data_v<T>);
    put<uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<uint64_t>(s.size());
    append(s.data(), s.size());
  }
  // Writes the archive to `file` atomically; throws RuntimeFailure on I/O errors.
  void commit(const std::filesystem::path& file) const;

 private:
  void append(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    buffer_.insert(buffer_.end(), p, p + bytes);
  }
  std::vector<unsigned char> buffer_;
};

class CheckpointReader {
 public:
  // Reads a checkpoint file, or `<dir>/latest.chk` when given a folder. Throws InputError when
  // missing or not a pfdem checkpoint.
  explicit CheckpointReader(const std::filesystem::path& file_or_dir);
  template <typename T>
  T get() {
    static_assert(is_plain_data_v<T>);
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <typename T>
  std::vector<T> get_vector() {
    std::vector<T> v(get<uint64_t>());
    take(v.data(), v.size() * sizeof(T));
    return v;
  }
  std::string get_string() {
    std::string s(get<uint64_t>(), '\0');
    take(s.data(), s.size());
    return s;
  }
  const std::filesystem::path& file() const { return file_; }
  // True when every byte has been read (a section appended by a later version is absent).
  bool at_end() const { return pos_ == buffer_.size(); }

 private:
  void take(void* out, size_t bytes);
  std::filesystem::path file_;
  std::vector<unsigned char> buffer_;
  size_t pos_ = 0;
};

// SIGINT/SIGTERM set a flag that long loops poll, so they can write a checkpoint and stop.
void install_stop_handlers();
bool stop_requested();
void request_stop();  // for tests
void clear_stop_request();

}  // namespace pfdem
