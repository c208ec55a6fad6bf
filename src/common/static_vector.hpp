// A vector with its capacity fixed at compile time: sized at run time from
// the limb (how many links, how many paddles), stored inline, so that the
// 1 kHz loop reads, copies and resizes it without touching the heap.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace limbmpc {

template <class T, std::size_t Capacity>
class StaticVector {
 public:
  StaticVector() = default;
  explicit StaticVector(std::size_t n, const T& value = T()) { assign(n, value); }

  static constexpr std::size_t capacity() { return Capacity; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  // Throws std::length_error beyond the capacity (a limb larger than the
  // build supports is refused when it is read, never here in a loop).
  void resize(std::size_t n, const T& value = T()) {
    check(n);
    for (std::size_t k = size_; k < n; ++k) items_[k] = value;
    size_ = n;
  }
  void assign(std::size_t n, const T& value) {
    check(n);
    for (std::size_t k = 0; k < n; ++k) items_[k] = value;
    size_ = n;
  }
  void push_back(const T& value) {
    check(size_ + 1);
    items_[size_++] = value;
  }
  void clear() { size_ = 0; }

  T& operator[](std::size_t k) { return items_[k]; }
  const T& operator[](std::size_t k) const { return items_[k]; }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }
  T& back() { return items_[size_ - 1]; }
  const T& back() const { return items_[size_ - 1]; }

 private:
  static void check(std::size_t n) {
    if (n > Capacity)
      throw std::length_error("at most " + std::to_string(Capacity) + " entries, not " + std::to_string(n));
  }
  std::array<T, Capacity> items_{};
  std::size_t size_ = 0;
};

}  // namespace limbmpc
