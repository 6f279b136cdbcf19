// rangecast/detail/config.hpp: what every rangecast header needs before
// anything else: the refusal of compiler flags that silently break
// enclosures, and the few compiler attributes the library uses.
#pragma once

// -ffast-math and its parts let the compiler assume there is no NaN or
// infinity (so the checks that turn them into "entire" vanish), reassociate
// or re-round operations (so an outward-rounded bound may land inside the
// true range) and ignore the sign of zero (which the bit-level next_up
// relies on). Any of them can turn "may hold a root" into "no root".
#if defined(__FAST_MATH__)
#error                                                                                             \
    "rangecast: built with -ffast-math (or -Ofast), which drops NaN and infinity checks and re-rounds floating-point operations: interval and affine enclosures would no longer enclose. Build the code that includes rangecast without it."
#elif defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error                                                                                             \
    "rangecast: built with -ffinite-math-only, which removes the checks that turn NaN and infinity into 'entire': an overflow could then exclude a root. Build the code that includes rangecast without it."
#elif defined(__ASSOCIATIVE_MATH__) || defined(__RECIPROCAL_MATH__)
#error                                                                                             \
    "rangecast: built with -fassociative-math or -freciprocal-math, which re-round floating-point operations behind the outward rounding's back: enclosures would no longer enclose. Build the code that includes rangecast without them."
#elif defined(__NO_SIGNED_ZEROS__)
#error                                                                                             \
    "rangecast: built with -fno-signed-zeros, which breaks the bit-level next_up/next_down at zero that outward rounding relies on. Build the code that includes rangecast without it."
#endif

// Cold paths (verification, sign tests, refinement) stay out of line, so
// that each surface costs one copy of them per point type, not one per
// call site: this halves the compile time of a render without slowing it.
#if defined(_MSC_VER) && !defined(__clang__)
#define RANGECAST_NOINLINE __declspec(noinline)
#else
#define RANGECAST_NOINLINE __attribute__((noinline))
#endif

// The few-instruction operations of the number types are always inlined: a
// call would make the caller spill every live bound to the stack and read
// each interval back as one 16-byte load from two 8-byte stores, a store
// forwarding stall per operation (measured: twice the time of an evaluation).
#if defined(_MSC_VER) && !defined(__clang__)
#define RANGECAST_INLINE __forceinline
#else
#define RANGECAST_INLINE inline __attribute__((always_inline))
#endif

// A few fixed-lane loops (the pixel stage's rays and shading) are compiled
// twice on x86-64, for the build's flags and for AVX2, and run the AVX2
// copy where the CPU has it (detail::avx2_dispatch): the default build, for
// any x86-64, then gets AVX2's registers there (most steps four doubles an
// instruction instead of SSE2's two; the square roots stay two). AVX2
// without FMA: both copies round every operation alike, bit for bit.
// Not where the build already targets AVX2, nor under MSVC's ABI (clang-cl
// links no CPU-model runtime), nor with RANGECAST_NO_DISPATCH defined. Like
// -m flags, that must be alike in every translation unit: the copies are
// inline functions.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(__AVX2__) &&      \
    !defined(_MSC_VER) && !defined(RANGECAST_NO_DISPATCH)
#define RANGECAST_AVX2_DISPATCH 1
#define RANGECAST_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define RANGECAST_AVX2_DISPATCH 0
#endif

namespace rangecast::detail {

/// Whether the dispatched loops run their AVX2 copy: where the CPU has
/// AVX2 (asked once). Tests turn it off, between renders, to check the
/// other copy against it; nothing else writes it.
inline bool& avx2_dispatch() noexcept {
#if RANGECAST_AVX2_DISPATCH
  // __builtin_cpu_init first: a static constructor may get here before the
  // runtime has asked the CPU (it would read "no").
  static bool on = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
#else
  static bool on = false;
#endif
  return on;
}

/// Runs the dispatched loops' AVX2 copy or not while it lives (tests and
/// benchmarks comparing the copies), then puts the CPU's answer back, also
/// when what ran in between threw.
class dispatch_to {
public:
  explicit dispatch_to(bool avx2) noexcept : saved_(avx2_dispatch()) { avx2_dispatch() = avx2; }
  ~dispatch_to() { avx2_dispatch() = saved_; }
  dispatch_to(const dispatch_to&) = delete;
  dispatch_to& operator=(const dispatch_to&) = delete;

private:
  bool saved_;
};

#if RANGECAST_AVX2_DISPATCH
/// Kernel (an always-inlined function) compiled into this AVX2 copy.
template <auto Kernel, class... A>
RANGECAST_TARGET_AVX2 void avx2_copy(A&... a) {
  Kernel(a...);
}
#endif

/// Kernel(a...), in its AVX2 copy where avx2_dispatch() says so.
template <auto Kernel, class... A>
inline void dispatched(A&... a) {
#if RANGECAST_AVX2_DISPATCH
  if (avx2_dispatch()) return avx2_copy<Kernel>(a...);
#endif
  Kernel(a...);
}

/// How many inclusions on this thread dropped part of an operand's range
/// because the function has no real value there (sqrt below 0). The result
/// then encloses f only where f is defined: f is not continuous on the
/// piece, and a sign change in it proves no root. The root search compares
/// it before and after each evaluation; nothing else reads it.
inline thread_local unsigned domain_clips = 0;

} // namespace rangecast::detail
