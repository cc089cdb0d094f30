// Large aligned arrays for the BVH beam query.
#pragma once
#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace haze {

// ---- Storage ------------------------------------------------------------------------
// An uninitialised array of a trivial type, 64-byte aligned; from 4 MiB on, 2 MiB
// aligned and advised to be backed by huge pages.
template <class T>
class BigArray {
 public:
  BigArray() = default;
  explicit BigArray(size_t n) : n_(n) {
    if (n == 0) return;
    size_t bytes = n * sizeof(T);
    if (bytes >= kHugeFrom) {
      bytes = (bytes + kHuge - 1) / kHuge * kHuge;
      p_ = static_cast<T*>(std::aligned_alloc(kHuge, bytes));
      if (!p_) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
      madvise(p_, bytes, MADV_HUGEPAGE);
#endif
    } else {
      p_ = static_cast<T*>(::operator new(bytes, std::align_val_t(64)));
    }
  }
  BigArray(BigArray&& o) noexcept : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)) {}
  BigArray& operator=(BigArray&& o) noexcept {
    if (this != &o) {
      release();
      p_ = std::exchange(o.p_, nullptr);
      n_ = std::exchange(o.n_, 0);
    }
    return *this;
  }
  ~BigArray() { release(); }
  T* data() { return p_; }
  const T* data() const { return p_; }
  size_t size() const { return n_; }
  T& operator[](size_t i) { return p_[i]; }
  const T& operator[](size_t i) const { return p_[i]; }

 private:
  static constexpr size_t kHuge = size_t(2) << 20, kHugeFrom = size_t(4) << 20;
  void release() {
    if (!p_) return;
    if (n_ * sizeof(T) >= kHugeFrom) {
      std::free(p_);
    } else {
      ::operator delete(p_, std::align_val_t(64));
    }
    p_ = nullptr;
    n_ = 0;
  }
  T* p_ = nullptr;
  size_t n_ = 0;
};

}  // namespace haze
