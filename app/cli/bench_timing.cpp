#include "app/cli/bench_timing.h"

#include <cstdint>
#include <ctime>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace uscal::cli {

double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

// SSE2's sum of absolute differences adds 16 bytes per instruction (a plain byte loop widened
// to 64 bits is limited by the widening, at half this speed, not by memory).
namespace {
std::atomic<uint64_t> g_byte_sum{0};
}  // namespace

void ReadEveryPixel(const GrayImage& image) {
  const uint8_t* p = image.data();
  const size_t n = image.size_bytes();
  size_t i = 0;
  uint64_t sum = 0;
#if defined(__SSE2__)
  __m128i wide = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16) {
    const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
    wide = _mm_add_epi64(wide, _mm_sad_epu8(bytes, _mm_setzero_si128()));
  }
  sum = static_cast<uint64_t>(_mm_cvtsi128_si64(wide)) +
        static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(wide, wide)));
#endif
  for (; i < n; ++i) sum += p[i];
  g_byte_sum += sum;
}

}  // namespace uscal::cli
