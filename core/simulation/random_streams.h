#pragma once
// Independent random streams derived from one seed, so that each part of the simulation
// (motion, tracker noise, outliers, image texture) draws its own numbers: changing the noise
// settings leaves the true motion unchanged, and frames can be rendered in any order or on
// any thread with the same result.
#include <cstdint>
#include <random>

namespace uscal {

enum class RandomStream : uint64_t {
  kMotion = 1,
  kTrackerNoise = 2,
  kOutliers = 3,
  kDropouts = 4,
  kTexture = 5,
  kFrameImage = 6,  // combined with the frame index
  kOperator = 7,    // the reaction times of an operator who follows advice
};

// SplitMix64 finaliser (Steele, Lea, Flood 2014): well-mixed seeds from similar inputs.
inline uint64_t MixSeed(uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

inline std::mt19937_64 MakeStream(uint64_t seed, RandomStream stream, uint64_t index = 0) {
  return std::mt19937_64(
      MixSeed(MixSeed(MixSeed(seed) ^ static_cast<uint64_t>(stream)) ^ index));
}

}  // namespace uscal
