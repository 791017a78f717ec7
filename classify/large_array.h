#pragma once
// An uninitialized array for per-voxel derived data (gradients, normalized magnitudes, scratch
// codes). Large arrays are mapped with transparent huge pages (Linux madvise), because the
// first touch of fresh memory, one page fault per 4 KiB page, can cost more than the work that
// fills it (measured: 256 MiB took 1.8 s in 4 KiB pages and 70 ms in 2 MiB pages, see
// docs/histograms.md). The elements are not initialized: the producer writes every one, in
// parallel, so that the first touch is spread over the threads as well.
#include <cstddef>
#include <cstring>
#include <span>
#include <type_traits>
#include <utility>

namespace tfwb {

namespace detail {
void* allocate_large(std::size_t bytes, std::size_t& mapped_bytes);  // throws std::bad_alloc
void free_large(void* data, std::size_t mapped_bytes);
}  // namespace detail

template <class T>
class LargeArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  LargeArray() = default;
  explicit LargeArray(std::size_t size) : size_(size) {
    if (size_) data_ = static_cast<T*>(detail::allocate_large(size_ * sizeof(T), mapped_));
  }
  LargeArray(const LargeArray& other) : LargeArray(other.size_) {
    if (size_) std::memcpy(static_cast<void*>(data_), other.data_, size_ * sizeof(T));
  }
  LargeArray(LargeArray&& other) noexcept { swap(other); }
  LargeArray& operator=(LargeArray other) noexcept {
    swap(other);
    return *this;
  }
  ~LargeArray() {
    if (data_) detail::free_large(data_, mapped_);
  }

  void swap(LargeArray& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(mapped_, other.mapped_);
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  operator std::span<T>() { return {data_, size_}; }
  operator std::span<const T>() const { return {data_, size_}; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t mapped_ = 0;  // 0: from operator new
};

}  // namespace tfwb
