// tests/sanitizer.hpp: how the randomized tests scale down under the
// sanitizers.
#pragma once

namespace rctest {

/// What the randomized loops divide their case counts by: 4 under
/// AddressSanitizer, whose build (-O0, the cheapest to compile) runs them
/// ten times slower; 1 otherwise. The release build runs every case; the
/// sanitizers look for memory errors and undefined behaviour, which a
/// quarter of the cases reach as well.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr long sanitizer_divisor = 4;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr long sanitizer_divisor = 4;
#else
inline constexpr long sanitizer_divisor = 1;
#endif
#else
inline constexpr long sanitizer_divisor = 1;
#endif

} // namespace rctest
