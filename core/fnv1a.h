// FNV-1a, 64 bits: the hash of the decomposition cache's keys and of the files a corpus object
// was made from.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace graspsim {

class Fnv1a {
 public:
  void Bytes(const void* data, size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      hash_ ^= p[i];
      hash_ *= kPrime;
    }
  }
  template <typename T>
  void Value(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    Bytes(&v, sizeof(T));
  }
  std::uint64_t hash() const { return hash_; }

 private:
  static constexpr std::uint64_t kOffset = 14695981039346656037ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t hash_{kOffset};
};

}  // namespace graspsim
