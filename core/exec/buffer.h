// Breach: an owning array in the memory space of an execution backend.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace breach {

template <class Exec, class T>
class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(std::size_t n) { resize(n); }
  ~Buffer() { Exec::release(data_); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&& o) noexcept { swap(o); }
  Buffer& operator=(Buffer&& o) noexcept { swap(o); return *this; }

  void resize(std::size_t n) {
    if (n == size_) return;
    Exec::release(data_);
    data_ = static_cast<T*>(Exec::allocate(n * sizeof(T)));
    size_ = n;
  }
  void swap(Buffer& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
  }
  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  std::size_t bytes() const { return size_ * sizeof(T); }

  void upload(const std::vector<T>& h) {
    resize(h.size());
    Exec::to_device(data_, h.data(), bytes());
  }
  std::vector<T> download() const {
    std::vector<T> h(size_);
    Exec::to_host(h.data(), data_, bytes());
    return h;
  }
  void copy_from(const Buffer& o) {
    resize(o.size_);
    Exec::copy(data_, o.data_, bytes());
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace breach
