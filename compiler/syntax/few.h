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
#include <stdexcept>
#include <type_traits>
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
  // Delegating, so that a copy that throws part way is destroyed.
  Few(std::initializer_list<T> init) : Few() {
    reserve(init.size());
    for (const T& v : init) emplace_back(v);
  }
  Few(const Few& o) : Few() {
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

  // As std::vector's: if the element's constructor throws, the list is
  // as it was.
  template <class... Args>
  T& emplace_back(Args&&... args) {
    if (size_ < capacity()) {
      T* at = ::new (static_cast<void*>(data() + size_)) T(std::forward<Args>(args)...);
      ++size_;
      return *at;
    }
    // Built in the new buffer before the old elements move, so that an
    // argument that refers to one of them is still valid.
    std::size_t cap = size_ < 2 ? 4 : 2 * std::size_t{size_};
    T* fresh = allocate(cap);
    try {
      ::new (static_cast<void*>(fresh + size_)) T(std::forward<Args>(args)...);
    } catch (...) {
      deallocate(fresh);
      throw;
    }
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
    move_into(allocate(n), n);
  }

  friend bool operator==(const Few& a, const Few& b) {
    if (a.size_ != b.size_) return false;
    for (std::size_t i = 0; i < a.size_; ++i)
      if (!(a[i] == b[i])) return false;
    return true;
  }

 private:
  // The in-place element, laundered only while one lives there.
  T* local() { return size_ ? std::launder(reinterpret_cast<T*>(one_)) : reinterpret_cast<T*>(one_); }
  const T* local() const {
    return size_ ? std::launder(reinterpret_cast<const T*>(one_)) : reinterpret_cast<const T*>(one_);
  }

  static T* allocate(std::size_t n) {
    if (n > 0xffffffffu) throw std::length_error("norm::Few: more than 2^32 - 1 elements");
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(alignof(T))));
  }
  static void deallocate(T* p) { ::operator delete(p, std::align_val_t(alignof(T))); }

  // Moves the elements into `fresh` (capacity `cap`) and frees the old
  // buffer; the moves cannot throw, so nothing is left half moved.
  void move_into(T* fresh, std::size_t cap) {
    static_assert(std::is_nothrow_move_constructible_v<T>);
    T* old = data();
    for (std::size_t i = 0; i < size_; ++i) {
      ::new (static_cast<void*>(fresh + i)) T(std::move(old[i]));
      old[i].~T();
    }
    if (heap_) deallocate(heap_);
    heap_ = fresh;
    cap_ = static_cast<std::uint32_t>(cap);
  }
  void release() {
    clear();
    if (heap_) deallocate(heap_);
    heap_ = nullptr;
  }
  // Takes o's elements, leaving o empty; this one holds none. An element
  // in place moves (a vector's stay where they are).
  void take(Few&& o) noexcept {
    static_assert(std::is_nothrow_move_constructible_v<T>);
    if (o.heap_) {
      heap_ = std::exchange(o.heap_, nullptr);
      cap_ = o.cap_;
      size_ = std::exchange(o.size_, 0);
    } else if (o.size_ == 1) {
      ::new (static_cast<void*>(one_)) T(std::move(*o.local()));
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
