#pragma once
// Helpers shared by the io tests: small valid files to break, and checks that a reader's
// failure is one clear line.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <random>
#include <string>

#include "core/data/tracked_frame.h"

namespace uscal::testing {

// A sequence of `frames` frames of width x height with seeded random pixels, two transforms
// (one INVALID on odd frames), timestamps, frame numbers and one free field per frame.
TrackedSequence MakeTestSequence(int width, int height, int frames, unsigned seed);

// Expects every pixel, pose, status, timestamp and field of the two sequences to be equal.
void ExpectSameSequence(const TrackedSequence& expected, const TrackedSequence& actual);

// A rigid pose: a uniformly random rotation and a translation within +-`max_translation_mm`.
Eigen::Matrix4d RandomRigidPose(std::mt19937_64& random, double max_translation_mm);

// Writes `content` to `path` as it is (no atomic write: tests need broken files).
void WriteBytes(const std::string& path, const std::string& content);

// Runs `read` and expects an InputError whose message is one line that contains `path` and
// `expected_words`.
void ExpectInputError(const std::function<void()>& read, const std::string& path,
                      const std::string& expected_words);

}  // namespace uscal::testing
