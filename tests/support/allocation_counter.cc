// Interposes the C allocation functions for the test executable. libstdc++'s operator new
// and Eigen's aligned allocator both end in malloc/posix_memalign, so counting here sees
// every heap allocation. The real work is forwarded to glibc's __libc_* entry points.
//
// Under AddressSanitizer (the sanitizer build, ROBODYN_SANITIZE) ASan owns malloc, so the
// counter listens to its allocation hook instead of interposing: the zero-allocation tests
// keep asserting the same thing there.
#include "allocation_counter.h"

#if defined(__SANITIZE_ADDRESS__)
#define ROBODYN_COUNT_WITH_ASAN_HOOKS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROBODYN_COUNT_WITH_ASAN_HOOKS 1
#endif
#endif

#include <cerrno>
#include <cstdlib>
#include <cstring>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
// Plain thread_local PODs: no dynamic initialization, safe to touch inside malloc.
thread_local std::size_t t_allocations = 0;
thread_local bool t_active = false;

inline void note() {
  if (t_active) ++t_allocations;
}
}  // namespace

#if defined(ROBODYN_COUNT_WITH_ASAN_HOOKS)
// Declared here rather than through <sanitizer/allocator_interface.h>: clang ships that
// header, GCC 12 does not, but both sanitizer runtimes export the function.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void on_malloc(const volatile void*, std::size_t) { note(); }
void on_free(const volatile void*) {}
// Installed before main (a static initializer), so every test sees it.
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
extern "C" {
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif

namespace robodyn::testing {

AllocationCounter::AllocationCounter() : start_(t_allocations), was_active_(t_active) {
  t_active = true;
}
AllocationCounter::~AllocationCounter() { t_active = was_active_; }
std::size_t AllocationCounter::count() const { return t_allocations - start_; }

}  // namespace robodyn::testing
