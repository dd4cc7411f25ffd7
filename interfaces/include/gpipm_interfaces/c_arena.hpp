#ifndef GPIPM_INTERFACES__C_ARENA_HPP_
#define GPIPM_INTERFACES__C_ARENA_HPP_

#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace gpipm {

// Scratch storage that lives as long as a borrowed C sample: the parts of a C sample that
// cannot point into the C++ message (arrays of nested C structs, char* arrays for
// sequence<string>, bool arrays for sequence<boolean>). Everything is freed by the destructor.
class CArena {
 public:
  CArena() = default;
  CArena(const CArena&) = delete;
  CArena& operator=(const CArena&) = delete;
  CArena(CArena&&) noexcept = default;
  CArena& operator=(CArena&&) noexcept = default;
  ~CArena() = default;

  // n value-initialised (zeroed) elements, or nullptr when n == 0.
  template <class T>
  T* alloc_array(std::size_t n) {
    // Only C data lives here: nothing would run its destructor otherwise.
    static_assert(std::is_trivially_destructible_v<T>, "CArena holds C types only");
    if (n == 0) {
      return nullptr;
    }
    std::unique_ptr<T[]> block(new T[n]());
    T* data = block.get();
    blocks_.emplace_back(block.release(), &destroy<T>);
    return data;
  }

  // Number of arrays handed out so far (a message made only of scalars, strings and primitive
  // sequences needs none).
  std::size_t block_count() const noexcept { return blocks_.size(); }

  // Frees everything; pointers handed out before become invalid.
  void clear() noexcept { blocks_.clear(); }

 private:
  template <class T>
  static void destroy(void* block) {
    delete[] static_cast<T*>(block);
  }

  std::vector<std::unique_ptr<void, void (*)(void*)>> blocks_;
};

}  // namespace gpipm

#endif  // GPIPM_INTERFACES__C_ARENA_HPP_
