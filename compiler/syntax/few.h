// A list that keeps its first element in place: the syntax tree's lists that
// almost always hold one element (a condition's attribute tests, a test's
// path, an attribute's tests). As std::vector each was a heap node of its
// own, three per condition; a large base has a hundred thousand conditions,
// and walking or freeing nodes scattered over the heap, not their bytes, was
// what made its front end grow faster than the base (cache misses).
//
// The interface is the subset of std::vector the front end uses. Elements
// are contiguous: in place while there is at most one (and no list was ever
// grown), else in one heap buffer. Growing may move elements, as a vector's
// does.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <new>
#include <utility>

namespace norm {

template <class T>
class Few {
 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;

  Few() noexcept {}
  Few(std::initializer_list<T> init) {
    reserve(init.size());
    for (const T& v : init) emplace_back(v);
  }
  Few(const Few& o) {
    reserve(o.size_);
    for (const T& v : o) emplace_back(v);
  }
  Few(Few&& o) noexcept { take(std::move(o)); }
  Few& operator=(const Few& o) {
    if (this != &o) {
      Few copy(o);
      release();
      take(std::move(copy));
    }
    return *this;
  }
  Few& operator=(Few&& o) noexcept {
    if (this != &o) {
      release();
      take(std::move(o));
    }
    return *this;
  }
  ~Few() { release(); }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t capacity() const { return heap_ ? cap_ : 1; }
  T* data() { return heap_ ? heap_ : local(); }
  const T* data() const { return heap_ ? heap_ : local(); }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }
  T& front() { return data()[0]; }
  const T& front() const { return data()[0]; }
  T& back() { return data()[size_ - 1]; }
  const T& back() const { return data()[size_ - 1]; }

  template <class... Args>
  T& emplace_back(Args&&... args) {
    if (size_ < capacity()) return *::new (data() + size_++) T(std::forward<Args>(args)...);
    // Built in the new buffer before the old elements move, so that an
    // argument that refers to one of them is still valid.
    std::size_t cap = size_ < 2 ? 4 : 2 * size_;
    T* fresh = static_cast<T*>(::operator new(cap * sizeof(T), std::align_val_t(alignof(T))));
    ::new (fresh + size_) T(std::forward<Args>(args)...);
    move_into(fresh, cap);
    return heap_[size_++];
  }
  void push_back(const T& v) { emplace_back(v); }
  void push_back(T&& v) { emplace_back(std::move(v)); }
  void pop_back() { data()[--size_].~T(); }
  T* erase(const T* pos) {
    T* at = begin() + (pos - begin());
    std::move(at + 1, end(), at);
    pop_back();
    return at;
  }
  void clear() {
    std::destroy(begin(), end());
    size_ = 0;
  }
  void reserve(std::size_t n) {
    if (n <= capacity()) return;
    T* fresh = static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(alignof(T))));
    move_into(fresh, n);
  }

  friend bool operator==(const Few& a, const Few& b) {
    if (a.size_ != b.size_) return false;
    for (std::size_t i = 0; i < a.size_; ++i)
      if (!(a[i] == b[i])) return false;
    return true;
  }

 private:
  T* local() { return std::launder(reinterpret_cast<T*>(one_)); }
  const T* local() const { return std::launder(reinterpret_cast<const T*>(one_)); }

  // Moves the elements into `fresh` (capacity `cap`) and frees the old buffer.
  void move_into(T* fresh, std::size_t cap) {
    T* old = data();
    for (std::size_t i = 0; i < size_; ++i) {
      ::new (fresh + i) T(std::move(old[i]));
      old[i].~T();
    }
    if (heap_) ::operator delete(heap_, std::align_val_t(alignof(T)));
    heap_ = fresh;
    cap_ = static_cast<std::uint32_t>(cap);
  }
  void release() {
    clear();
    if (heap_) ::operator delete(heap_, std::align_val_t(alignof(T)));
    heap_ = nullptr;
  }
  // Takes o's elements, leaving o empty; this one holds none.
  void take(Few&& o) noexcept {
    if (o.heap_) {
      heap_ = std::exchange(o.heap_, nullptr);
      cap_ = o.cap_;
      size_ = std::exchange(o.size_, 0);
    } else if (o.size_ == 1) {
      ::new (local()) T(std::move(*o.local()));
      size_ = 1;
      o.clear();
    }
  }

  T* heap_ = nullptr;
  std::uint32_t size_ = 0;
  std::uint32_t cap_ = 0;  // of heap_
  alignas(T) unsigned char one_[sizeof(T)];
};

}  // namespace norm
